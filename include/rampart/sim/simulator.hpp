/** @file
 * The simulator: a robot cluster in a world, implementing the planner's robot and sensor
 * interfaces.
 *
 * Time advances only in WaitFor(), in ticks of 1/20 s (SMORES-EP modules take commands at about 20
 * Hz, paper §III-B). A behaviour is a queue of primitives (turn, straight, act) executed tick by
 * tick; the physics of each tick decide success (docs/simulation.md):
 *  - inclines up to 12 degrees are driven by any cluster; steeper up to 45 degrees only by 3 or
 * more modules (the wedge's rubber incline, §III-B), and only with the ramp's rise within 15
 * degrees of the robot's heading (the wedge's funnelled side walls); steeper is a wall;
 *  - steps up to 15 mm are driven over; higher ones need ClimbLedge and the cluster's ledge limit
 *    (4 or more modules: 80 mm; 2-3: 40 mm), else the robot stops ("a ledge too high stops the
 * robot");
 *  - drops deeper than 15 mm stop the robot unless it is descending a ledge (at most 120 mm);
 *  - gaps narrower than the wheels' 30 mm span are rolled over;
 *  - a piece or rigid structure that is not supported under its centre of mass falls; a bridge (a
 *    structure resting on two supports with nothing under its middle) longer than 480 mm collapses
 * when the robot drives onto it (§III-B). Odometry drifts (per-run scale errors and a random walk);
 * the estimate is corrected where the downward camera re-observes tags (perception::TagLandmarks),
 * so the robot never knows its true pose.
 *
 * Same scenario and seed => the same run, bit for bit: every random draw comes from a forked stream
 * of the scenario's seed (rampart::Rng::Fork), one stream per component.
 */
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rampart/common/random.hpp"
#include "rampart/planner/robot_interface.hpp"
#include "rampart/planner/sensor_interface.hpp"
#include "rampart/sim/render.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/world.hpp"

namespace rampart::perception {
class TagDetector;
class TagLandmarks;
}  // namespace rampart::perception

namespace rampart::sim {

namespace internal {
/** One step of a behaviour. */
struct Primitive {
  enum class Kind { kGoTo, kTurn, kStraight, kAct };
  Kind kind = Kind::kAct;
  Position2 waypoint{0, 0};  ///< kGoTo: where to drive (estimated frame)
  double target_yaw = 0.0;   ///< kTurn: heading to reach by the estimate
  double remaining_m = 0.0;  ///< kStraight: distance left by odometry (negative: backwards)
  double speed_mps = 0.08;
  bool ledge_up = false;    ///< kStraight: may climb a ledge within the cluster's limit
  bool ledge_down = false;  ///< kStraight: may descend a ledge
  std::array<double, 12> recent_rise{};  ///< kStraight: small rises of the last ticks
  std::size_t recent_next = 0;
  double remaining_s = 0.0;  ///< kAct: time left
  bool begun = false;
  std::function<bool()> begin;  ///< kAct: checks and starts; false = the behaviour failed
  std::function<void()> end;    ///< kAct: the effect, when the time is up
};
}  // namespace internal

/** A fault that happened. */
struct FaultEvent {
  double time_s = 0.0;
  FaultKind kind = FaultKind::kMissedDetection;
  std::string detail;
};

/** Something the physics decided (a structure fell, a bridge collapsed), or a scripted world
 * event (Scenario::world_events), for logs; not a fault. */
struct PhysicsEvent {
  double time_s = 0.0;
  std::string what;
};

/** Speeds and durations of the behaviours (SMORES-EP-like; docs/simulation.md). */
struct BehaviourTiming {
  double drive_speed_mps = 0.08;
  double climb_speed_mps = 0.04;
  double turn_rate_radps = 0.6;
  double pick_up_s = 12.0;
  double place_s = 12.0;
  double attach_s = 8.0;           ///< magnet engagement on a drawer front
  double reconfigure_s = 45.0;     ///< a sequence of dock/undock steps
  double ledge_climb_s = 10.0;     ///< extra time to lift the front over a ledge
  double localise_period_s = 1.5;  ///< tag-based drift correction while moving
};

class Simulator final : public planner::RobotInterface, public planner::SensorInterface {
 public:
  /** @param seed overrides the scenario's seed when given. */
  explicit Simulator(const Scenario& scenario, std::optional<std::uint64_t> seed = std::nullopt);
  ~Simulator() override;
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // --- planner::RobotInterface ---------------------------------------------------------------
  void Start(const planner::BehaviourCommand& command) override;
  planner::BehaviourStatus Poll() const override { return status_; }
  void Cancel() override;
  void WaitFor(double duration_s) override;
  double Now() const override { return time_s_; }
  planner::PoseEstimate EstimatedPose() const override;
  planner::RobotState State() const override;

  // --- planner::SensorInterface --------------------------------------------------------------
  planner::RgbdFrame CaptureFront() override;
  planner::DownFrame CaptureDown() override;

  // --- ground truth: for tests, logs and viewers; never for the planner ------------------------
  const World& world() const { return world_; }
  const Scenario& scenario() const { return scenario_; }
  Pose2 TruePose() const { return pose_; }
  double TrueZ() const { return z_; }
  bool fallen() const { return fallen_; }
  /**
   * Whether the robot's true position (the origin of its body frame, TruePose()) lies inside
   * @p label's rectangle and on the surface it is painted on: its true height TrueZ() within
   * @p height_tolerance_m of the label's. The world's own judgement of "the robot is in the goal
   * zone", for confirming a planner's verdict (docs/simulation.md, "Ground truth").
   */
  bool RobotInside(const Label& label, double height_tolerance_m = 0.03) const;
  const std::vector<FaultEvent>& faults() const { return faults_; }
  const std::vector<PhysicsEvent>& events() const { return events_; }
  /** The scripted world events that happened (Scenario::world_events), in order. */
  const std::vector<PhysicsEvent>& world_changes() const { return world_changes_; }
  /** Ticks simulated so far. */
  std::int64_t ticks() const { return ticks_; }
  /** Down-camera frames processed for drift correction, and corrections applied. */
  int localisation_frames() const { return localisation_frames_; }
  int corrections() const { return corrections_; }
  /** A hash of the whole state (time, poses, estimate, pieces, drawers, faults): equal runs, equal
   * hashes. */
  std::uint64_t StateHash() const;

  BehaviourTiming& timing() { return timing_; }
  /** Turns tag-based drift correction on or off (on by default). */
  void set_localisation(bool on) { localisation_on_ = on; }

  /** Ledge a cluster of @p modules can climb, metres. */
  static double LedgeClimbLimit(int modules);

 private:
  using Primitive = internal::Primitive;
  void Tick();
  void Fail(planner::FailureReason reason, std::string message);
  void Succeed();
  bool StepStraight(Primitive& p, double dt);
  bool StepTurn(Primitive& p, double dt);
  void MoveOdometry(double ds_true, double dyaw_true);
  double WheelSupport(const Position2& p) const;
  void QueueGoTo(const Pose2& target_est);
  void DoPickUp(int tag_id);
  void DoPlace(const Pose2& target_est);
  void DoOpenDrawer(double pull_m, int drawer);
  void UpdateCarried();
  void SettleAssembly(int assembly);
  void JoinAbutting(int assembly);
  void SnapToNeighbour(int assembly, double z_offset);
  void Localise();
  bool Fault(FaultKind kind, double* magnitude = nullptr);
  void LogFault(FaultKind kind, std::string detail);
  Eigen::Isometry3d PerturbedEstimate(const Eigen::Isometry3d& T, const char* camera);
  // scripted faults (Scenario::script)
  void ApplySetupScript();
  void ScriptLift(int assembly);
  Pose2 ScriptPlacement(const Pose2& robot_after);
  void ScriptDrive(bool turn);
  void ApplyScriptedSlip();
  void ScriptCommand(const planner::BehaviourCommand& command);
  void StartGlare(int entry, const std::string& when);
  // scripted world events (Scenario::world_events, scripted_faults.cpp)
  void ScheduleWorldEvents(bool drive);
  void ApplyWorldEvents();
  bool ObjectClear(int object) const;
  void ScriptGlare(RenderEffects* fx);
  void StartFramePose(int entry, const std::string& when);
  Eigen::Isometry3d ScriptFramePose(const Eigen::Isometry3d& reported);
  bool MoveAssemblyClear(int assembly, const Position2& pivot, const Position2& move,
                         double turn_rad, double* fraction);
  RenderEffects FrameEffects(bool front, int width, int height);

  Scenario scenario_;
  World world_;
  BehaviourTiming timing_;
  Rng rng_motion_, rng_sensor_, rng_fault_, rng_place_;

  double time_s_ = 0.0;
  std::int64_t ticks_ = 0;
  // the truth
  Pose2 pose_;
  double z_ = 0.0;
  std::string configuration_;
  int modules_ = 3;
  int carried_assembly_ = -1;
  std::vector<Pose2> carried_offsets_;  ///< per piece, in the robot frame (when carried)
  std::optional<Pose2> carried_at_;     ///< robot pose the carried pieces were last moved to
  bool fallen_ = false;
  // the estimate
  Pose2 est_pose_;
  double est_z_bias_ = 0.0;
  Eigen::Matrix3d est_cov_ = Eigen::Matrix3d::Zero();
  double odo_scale_err_ = 0.0, odo_yaw_scale_err_ = 0.0;
  // hardware faults for the run
  bool encoder_fault_ = false;
  double encoder_bias_m_ = 0.0, encoder_bias_rad_ = 0.0;
  /** perception.camera_miscalibration: where the front camera truly is in the frame the robot
   * believes it at (identity without the fault). */
  Eigen::Isometry3d front_mount_error_ = Eigen::Isometry3d::Identity();
  // the running behaviour
  planner::BehaviourStatus status_;
  std::deque<Primitive> queue_;
  std::optional<double> lost_command_at_s_;
  std::optional<double> slip_at_s_;
  // scripted faults: lifts and placements so far per piece, drives (and commands) so far per script
  // entry, the scripted slip pending in the running drive (its entry), the scripted loss pending
  // in the running behaviour (its entry), and the frames of glare left per entry
  std::vector<int> script_lifts_, script_placements_, script_drives_, script_glare_frames_;
  std::vector<int> script_pose_frames_;  ///< front frames left to a kFramePose entry
  std::optional<double> script_slip_at_s_;
  int script_slip_entry_ = -1;
  std::optional<double> script_lost_at_s_;
  int script_lost_entry_ = -1;
  double script_lost_from_z_ = 0.0;   ///< the robot's height as the scripted command started
  Position2 script_lost_from_{0, 0};  ///< and where it stood
  /** Per world event: when it happens (once known), and whether it has. */
  std::vector<std::optional<double>> world_event_at_s_;
  std::vector<bool> world_event_done_;
  std::vector<int> world_event_drives_;  // drives counted for each world event
  double since_localise_s_ = 0.0;
  bool localisation_on_ = true;
  int localisation_frames_ = 0;
  std::optional<Pose2> last_localised_;  ///< true pose at the last look (to skip needless looks)
  std::int64_t world_version_ = 0, last_localised_version_ = -1;
  int corrections_ = 0;
  std::vector<bool> overlong_bridge_;  ///< per assembly id
  int next_assembly_ = 0;

  std::unique_ptr<perception::TagDetector> tag_detector_;
  std::unique_ptr<perception::TagLandmarks> landmarks_;
  std::vector<FaultEvent> faults_;
  std::vector<PhysicsEvent> events_;
  std::vector<PhysicsEvent> world_changes_;
};

}  // namespace rampart::sim
