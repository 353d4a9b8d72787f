// The registration check (`reject_frame`, docs/planner.md) on a scripted situation. The check is
// off by default and `rampart run` has no switch for it, so the mission runs in process
// (rampart::sim_mission, as `rampart run` sets it up) with MissionOptions::belief asking for it:
// a shipped world with no random fault (the sensor and odometry noise only) and one stated error
// (`script:`, docs/simulation.md "Scripted faults").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rampart/planner/mission.hpp"
#include "rampart/sim/mission_setup.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/simulator.hpp"
#include "scripted_run.hpp"

namespace rampart {
namespace {

struct InProcessRun {
  planner::MissionResult result;
  bool in_zone = false;       ///< the robot truly inside the world's goal zone at the end
  int faults = 0;             ///< faults logged, every one of them scripted
  double scripted_at_s = -1;  ///< when the first scripted fault began
};

/** Runs @p shipped with `script:` @p entries, every random fault off, recovery on and the
 * registration check as @p check_registration says. */
InProcessRun RunInProcess(const std::string& shipped, const std::string& entries,
                          bool check_registration) {
  sim::Scenario scenario =
      sim::LoadScenario(testing::WriteScripted(shipped, {entries, "", ""}, testing::TempDir()));
  sim::ScaleFaultRates(scenario, 0.0);
  const planner::MissionSetup setup = sim::MissionSetupFor(scenario);
  planner::MissionOptions options = sim::MissionOptionsFor(scenario);
  options.belief.check_registration = check_registration;
  sim::Simulator robot(scenario);
  InProcessRun r;
  r.result = planner::RunMission(robot, robot, setup, options);
  for (const sim::Label& l : scenario.world.labels)
    if (l.is_goal_zone) r.in_zone = robot.RobotInside(l);
  for (const sim::FaultEvent& f : robot.faults()) {
    EXPECT_EQ(f.detail.rfind("scripted: ", 0), 0u) << f.detail;
    if (r.faults++ == 0) r.scripted_at_s = f.time_s;
  }
  return r;
}

/** The times of the recovery events of @p kind. */
std::vector<double> RecoveryTimes(const planner::MissionResult& r, const std::string& kind) {
  std::vector<double> out;
  for (const planner::MissionEvent& e : r.events)
    if (e.kind == "recovery" && e.summary.rfind("recovery (" + kind + ")", 0) == 0)
      out.push_back(e.t_s);
  return out;
}

int Counted(const planner::MissionResult& r, const std::string& kind) {
  const auto it = r.recoveries.find(kind);
  return it == r.recoveries.end() ? 0 : it->second;
}

// Experiment II, the 20 front frames after the first wedge is set down report the camera 3 deg
// pitched up (as perception.feature_pose_error): each tilts the tables it sees, the far one
// centimetres high. With the registration check, a frame that disagrees with the map's cells
// fused twice or more (more than 8 % of at least 150 by more than 5 cm) is not fused
// (reject_frame, counted as the belief rejects it); none is rejected before the error begins, nor
// in the same world with a camera as mounted. The bridge is built and crossed and the robot truly
// ends in the zone, as it does with the check off, where no frame is rejected.
TEST(ScriptedRegistration, PitchedFramesAreNotFusedWithTheCheckOn) {
  const std::string script =
      "  - {kind: frame_pose, piece: wedge_b, when: placement, n: 1, frames: 20, pitch_deg: "
      "3.0}\n";
  const InProcessRun on = RunInProcess("experiment2.yaml", script, true);
  EXPECT_EQ(on.faults, 1);
  const std::vector<double> rejected = RecoveryTimes(on.result, "reject_frame");
  ASSERT_GE(rejected.size(), 1u);
  for (const double t : rejected) EXPECT_GE(t, on.scripted_at_s) << "a frame before the error";
  EXPECT_EQ(Counted(on.result, "reject_frame"), static_cast<int>(rejected.size()));
  EXPECT_EQ(on.result.outcome, planner::Outcome::kCompleted) << on.result.reason;
  EXPECT_TRUE(on.in_zone);

  // no error: the check rejects no frame of Experiment II (the bridge built and crossed)
  const InProcessRun plain =
      RunInProcess("experiment2.yaml", "  - {kind: camera_mount, along: 0.0}\n", true);
  EXPECT_TRUE(RecoveryTimes(plain.result, "reject_frame").empty());
  EXPECT_EQ(plain.result.outcome, planner::Outcome::kCompleted) << plain.result.reason;

  // the check off (the default): the same frames are fused, none is rejected
  const InProcessRun off = RunInProcess("experiment2.yaml", script, false);
  EXPECT_EQ(off.faults, 1);
  EXPECT_TRUE(RecoveryTimes(off.result, "reject_frame").empty());
  EXPECT_EQ(Counted(off.result, "reject_frame"), 0);
  EXPECT_EQ(off.result.outcome, planner::Outcome::kCompleted) << off.result.reason;
  EXPECT_TRUE(off.in_zone);
}

}  // namespace
}  // namespace rampart
