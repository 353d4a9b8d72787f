/** @file
 * The robot as the planner sees it: behaviours it can be commanded to run, their status, its own
 * pose estimate and its configuration. The simulator (rampart::sim) implements it today; a
 * SMORES-EP backend over WiFi could implement it later. The planner never includes the simulator
 * (DESIGN.md).
 *
 * A reactive executor drives it like this (paper §III-C: the controller reacts to the sensed
 * environment while behaviours run):
 * @code
 *   robot.Start(planner::DriveAlongPath{{{0.5, 0.0}, {0.9, 0.2}}});
 *   planner::BehaviourStatus status = robot.Poll();
 *   while (status.running()) {
 *     robot.WaitFor(0.05);          // one command period (about 20 Hz on SMORES-EP)
 *     status = robot.Poll();
 *     if (SomethingChanged()) robot.Cancel();
 *   }
 *   if (status.failed()) Handle(status.failure, status.message);
 * @endcode
 *
 * Every pose and position in a command is in the world frame of the robot's own estimate
 * (EstimatedPose()), never the simulator's ground truth: a robot whose estimate has drifted carries
 * out the command where it believes the target is.
 */
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rampart/common/geometry.hpp"
#include "rampart/planner/types.hpp"

namespace rampart::planner {

/** Drive (differential drive on flat ground) through @p waypoints in order, ending at the last one,
 * then turn to @p final_yaw_rad if given. Slopes up to 45° and small bumps are driven over subject
 * to the physics (a ramp needs three or more modules); a ledge or a drop stops the robot. */
struct DriveAlongPath {
  std::vector<Position2> waypoints;  ///< world frame, metres
  std::optional<double> final_yaw_rad;
  double speed_mps = 0.08;  ///< cruise speed
};

/** Drive straight up a ramp: from the foot pose @p start (facing up the incline) forward by
 * @p distance_m. Needs a cluster of three or more modules; an incline steeper than 45° or a ramp
 * misplaced beyond its tolerance stops the robot (paper §III-B). */
struct ClimbRamp {
  Pose2 start;
  double distance_m = 0.3;
};

/** Cross a bridge: from @p start (facing across the gap) forward by @p distance_m. A bridge longer
 * than 480 mm cannot carry three modules at its centre and collapses (paper §III-B). */
struct CrossBridge {
  Pose2 start;
  double distance_m = 0.4;
};

/** Climb up (or, for DescendLedge, down) a ledge straight ahead: from @p start forward by
 * @p distance_m, within the configuration's ledge limits. */
struct ClimbLedge {
  Pose2 start;
  double distance_m = 0.2;
};
struct DescendLedge {
  Pose2 start;
  double distance_m = 0.2;
};

/** Pick up the block or wedge bearing AprilTag @p tag_id by its steel grasp point. The piece must
 * be in reach (in front of the robot, as the downward camera sees it); the behaviour servos on the
 * tag. */
struct PickUp {
  int tag_id = -1;
};

/** Place the carried piece with its centre at @p target (world frame; the piece's +x axis, along
 * which a wedge rises, along target.yaw()). Touching faces with magnets join pieces into one rigid
 * structure. Placement error grows with encoder mis-calibration.
 *
 * A carried structure (pieces joined by their magnets) keeps its shape and is placed by its
 * **reference piece: the carried piece with the lowest AprilTag id** (whichever piece was grasped);
 * @p target is that piece's centre and heading, and the others follow at their offsets from it.
 * (Untagged pieces are a reference only when no carried piece has a tag: then the first declared.)
 * docs/simulation.md, "Placing a structure". */
struct Place {
  Pose2 target;
};

/** Attach magnetically to a drawer front straight ahead (within reach) and pull it open.
 * @p drawer says which: the drawer's rank among the desk's fronts counted from the lowest (1 = the
 * lowest), as a task names it (`open_drawer: N`); the command fails with kNothingInReach, naming
 * the drawer, when that front is not in the arm's reach from where the robot stands (the arm grips
 * fronts that reach into 2-18 cm above the robot's ground) or is already pulled out as far as it
 * goes. 0: the lowest closed front in reach. */
struct OpenDrawer {
  double pull_m = 0.25;  ///< how far to pull, metres
  int drawer = 0;        ///< 1-based rank from the lowest front; 0: the lowest closed one in reach
};

/** Reconfigure the cluster into @p configuration (a name from the design library; the simulator
 * does not interpret it). Costs time: a sequence of dock and undock steps. */
struct Reconfigure {
  std::string configuration;
};

/** Turn in place to face @p yaw_rad (world frame). */
struct TurnInPlace {
  double yaw_rad = 0.0;
};

/** Any command the robot accepts. */
using BehaviourCommand =
    std::variant<DriveAlongPath, ClimbRamp, CrossBridge, ClimbLedge, DescendLedge, PickUp, Place,
                 OpenDrawer, Reconfigure, TurnInPlace>;

/** Short lower-case name of a command's kind ("drive", "climbRamp", …), for logs. */
const char* CommandName(const BehaviourCommand& command);

/** Why a behaviour failed: what the robot itself can tell (a stall, a fall, a missing object), not
 * a ground-truth diagnosis. */
enum class FailureReason {
  kNone,
  kBlockedByLedge,      ///< a step too high for the configuration stopped the robot
  kDropAhead,           ///< an edge too deep to drive down: the robot stopped at it
  kTooSteep,            ///< an incline steeper than the configuration can drive
  kTooFewModules,       ///< the behaviour needs a larger cluster (a ramp needs 3 or more modules)
  kFell,                ///< the robot fell (off a structure that gave way, off an edge)
  kStructureCollapsed,  ///< a bridge or ramp gave way under the robot
  kNothingInReach,      ///< no piece with that tag / no drawer within reach
  kNotCarrying,         ///< Place without a carried piece
  kAlreadyCarrying,     ///< PickUp while carrying
  kPlacementBlocked,    ///< the target is occupied by a solid
  kLostCommand,         ///< a wireless command was lost and the behaviour aborted
  kCancelled,           ///< Cancel() was called
  kInvalidCommand,      ///< the command's arguments were out of range
  kTimeLimit,           ///< the run's simulated time limit was reached
};

const char* FailureReasonName(FailureReason reason);

/** The state of the current (or last) behaviour. */
struct BehaviourStatus {
  enum class State { kIdle, kRunning, kSucceeded, kFailed };
  State state = State::kIdle;
  FailureReason failure = FailureReason::kNone;
  std::string message;  ///< human-readable detail, e.g. "ledge of 0.150 m ahead; limit 0.060 m"
  double started_s = 0.0;
  double finished_s = 0.0;

  bool running() const { return state == State::kRunning; }
  bool succeeded() const { return state == State::kSucceeded; }
  bool failed() const { return state == State::kFailed; }
};

/** What the robot knows of itself. */
struct RobotState {
  std::string configuration;  ///< current configuration name
  int module_count = 0;       ///< SMORES-EP modules in the cluster
  int carried_tag = -1;       ///< tag id of the carried piece, -1 if none
};

/**
 * The abstract robot. Implementations are single-threaded: call from one thread.
 *
 * Contract:
 *  - Start() begins a behaviour and returns at once. @pre !Poll().running(): a Start() while a
 *    behaviour runs is ignored and the running one goes on (Cancel() it first to replace it).
 *    Arguments out of range end the new behaviour at once with kInvalidCommand.
 *  - Poll() reports the current behaviour's state; once it is kSucceeded or kFailed it stays so
 * until the next Start().
 *  - WaitFor(dt) lets dt seconds pass (a hardware backend sleeps; the simulator advances its
 * world).
 *  - Now() is the robot's clock, seconds since the run began.
 */
class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  virtual void Start(const BehaviourCommand& command) = 0;
  virtual BehaviourStatus Poll() const = 0;
  /** Stops the running behaviour (it ends kFailed with kCancelled); no effect when idle. */
  virtual void Cancel() = 0;
  virtual void WaitFor(double duration_s) = 0;
  virtual double Now() const = 0;

  /** Runs @p command to completion (Start, then WaitFor in command periods until it ends). */
  BehaviourStatus RunToCompletion(const BehaviourCommand& command, double period_s = 0.05) {
    Start(command);
    BehaviourStatus status = Poll();
    while (status.running()) {
      WaitFor(period_s);
      status = Poll();
    }
    return status;
  }

  /** The robot's own pose estimate (odometry with drift, corrected where it re-observes tags). */
  virtual PoseEstimate EstimatedPose() const = 0;
  virtual RobotState State() const = 0;
};

}  // namespace rampart::planner
