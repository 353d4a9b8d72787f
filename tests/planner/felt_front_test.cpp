// The planner's model of where a drive that stopped at a drop felt the edge (kFeltFront_m) against
// the simulator's wheels: the robot drives straight at the edge of Experiment II's near table
// (x = 0) and stops by itself there.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/constants_internal.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/simulator.hpp"
#include "support/test_support.hpp"

namespace rampart::planner {
namespace {

TEST(FeltFront, ADriveStoppedAtADropHasTheEdgeWhereThePlannerTakesIt) {
  sim::Scenario s = sim::LoadScenario(testing::SourceDir() / "data/scenarios/experiment2.yaml");
  s.faults.clear();
  for (const double yaw_deg : {0.0, 25.0}) {
    sim::Simulator robot(s, 1);
    const double yaw = yaw_deg * kPi / 180.0;
    const BehaviourStatus st = robot.RunToCompletion(CrossBridge{Pose2(-0.40, 0.0, yaw), 1.0});
    ASSERT_EQ(st.failure, FailureReason::kDropAhead) << st.message;
    // the edge along the robot's heading from where it stopped
    const Pose2 p = robot.TruePose();
    const double to_edge = (0.0 - p.x()) / std::cos(p.yaw());
    EXPECT_NEAR(to_edge, internal::kFeltFront_m, 0.004) << yaw_deg << " deg";
  }
}

}  // namespace
}  // namespace rampart::planner
