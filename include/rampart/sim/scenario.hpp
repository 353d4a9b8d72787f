/** @file
 * Scenarios: a YAML file describing a world, the robot, its sensors, faults and a seed.
 *
 * @code{.yaml}
 *   name: experiment2
 *   seed: 7
 *   task: ../tasks/experiment2.task        # relative to this file; must exist (not interpreted
 * here) library: ../library/smores.yaml        # robot design library; must exist (not interpreted
 * here) structures: ../library/structures.yaml # optional; must exist if given time_limit_s: 1800
 *   world:
 *     floor_color: [185, 185, 180]
 *     objects:
 *       - {type: table, name: left, center: [0, 0], size: [0.9, 0.6, 0.74]}
 *       - {type: wedge, name: w1, center: [0.2, 0.1], yaw_deg: 90, tag: 1}   # rests on the table
 *       - {type: block, name: b1, center: [0.2, -0.1], tag: 3}
 *       - {type: box, center: [2, 0], size: [0.3, 0.3, 0.3], color: [90, 90, 200]}
 *       - {type: wall, center: [0, 2], size: [4, 0.05, 0.5]}
 *       - {type: desk, name: drawers, center: [1.5, 0], size: [0.45, 0.4, 0.7], yaw_deg: 180,
 *          drawers: [{bottom: 0.03, height: 0.14, contents: 0.12}, {bottom: 0.19, height: 0.14}]}
 *       - {type: label, color: pink, center: [1.27, 0, 0.6], size: [0.1, 0.06], facing_deg: 180}
 *       - {type: goal_zone, color: pink, center: [1.0, 0], size: [0.2, 0.2]}
 *   robot: {pose: [-0.2, 0, 0], configuration: Car, modules: 3}
 *   materials: [w1, b1]
 *   sensors: {front: {width: 320, height: 240}, odometry: {scale_sigma: 0.01}}
 *   faults:
 *     - {kind: perception.missed_detection, probability: 0.02}
 *   script:                               # stated errors at stated points (ScriptedFault)
 *     - {kind: displace_piece, piece: w1, when: setup, move: [0.05, 0, 20]}
 *     - {kind: camera_mount, along: 0.05, yaw_deg: 0}
 *     - {kind: arm_bias, along: 0.03, yaw_deg: 8}
 *     - {kind: wheel_slip, drive: 2, move: [0.1, 0, 5]}
 *     - {kind: lost_command, command: climbRamp, reversing: true, n: 1, after_s: 1.0}
 *     - {kind: lost_command, command: crossBridge, n: 1, above_m: 0.06}
 *     - {kind: lost_command, command: crossBridge, n: 1, after_m: 0.55}
 *     - {kind: missed_detection, piece: w1, when: placement, n: 1, frames: 20}
 *   world_events:                         # the world changes while the robot works (WorldEvent)
 *     - {kind: appear, object: pink_zone, drive: 1, after_s: 5}
 *     - {kind: appear, object: a_label, at_s: 40}
 *   expect: cannot                        # the world's answer (generated worlds state it)
 *   expect_reason: "no bridge of at most 480 mm rests 2 cm on each side of the 0.600 m gap"
 * @endcode
 *
 * Every problem is an InputError naming the file and line: unknown keys or object types, negative
 * or zero sizes, overlapping solids, a robot starting inside a solid, a missing task or library
 * file, an unknown fault kind, a probability outside [0, 1], a script entry naming no piece of the
 * world or a count below 1.
 */
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rampart/common/error.hpp"
#include "rampart/common/geometry.hpp"
#include "rampart/planner/types.hpp"
#include "rampart/sim/world.hpp"

namespace rampart::sim {

/** The paper's failure categories (Table I). */
enum class FaultCategory { kPerception, kNavigation, kHardware, kSetup };

/** Faults the simulator can inject; each belongs to one category. */
enum class FaultKind {
  kMissedDetection,        ///< perception: a label or tag in view is washed out (glare) in a frame
  kFalseDetection,         ///< perception: a spurious patch of a label colour appears in a frame
  kFeaturePoseError,       ///< perception: a frame's camera pose is off (calibration/sync error)
  kDrift,                  ///< navigation: a behaviour's odometry slips beyond tolerance
  kEncoderMiscalibration,  ///< hardware: the arm's encoders are off for the run; placements err
  kLostCommand,            ///< hardware: a wireless command is lost and the behaviour aborts
  kMisplacedObject,        ///< setup: a piece starts away from where the scenario says
  kCameraMiscalibration,   ///< perception: the front camera's mounting is off for the run
};

/** "perception.missed_detection" and so on. */
const char* FaultKindName(FaultKind kind);
FaultCategory CategoryOf(FaultKind kind);
const char* FaultCategoryName(FaultCategory category);

/**
 * The paper's Table I category of a failed run, diagnosed as its authors diagnosed theirs (§V,
 * Table I; docs/planner.md). @p seen is what the robot saw failing ("hardware", "navigation",
 * "perception"); @p injected the categories of the faults the simulator injected, in order.
 * - @p seen, when a fault of that category was injected or none was injected at all;
 * - else "setup" when the set-up was wrong (a piece misplaced before the start): the run was not
 *   the trial the scenario specifies, the first thing an experimenter would name;
 * - else the category of the last fault injected before the end (the proximate cause).
 */
std::string DiagnoseFailure(const std::string& seen, const std::vector<std::string>& injected);

struct FaultSpec {
  FaultKind kind = FaultKind::kMissedDetection;
  double probability = 0.0;  ///< per frame / per behaviour / per run, see docs/simulation.md
  double magnitude = 1.0;    ///< scales the fault's effect (1 = the default size)
  /** setup.misplaced_object: the piece stays on the surface it stands on and clear of the
   * furniture (`on_its_surface: true`; SetDownAlongMove), as an experimenter's misplacement;
   * false (the default): the drawn move may carry it over a table's edge, and it falls. */
  bool on_its_surface = false;
};

/** The front RGB-D camera (Orbbec Astra Mini: 60 x 49.5 degree field of view, 0.6 - 5 m, 640 x
 * 480). */
struct FrontCameraSpec {
  int width = 640;
  int height = 480;
  double hfov_rad = 1.0471975511965976;  ///< 60 degrees
  double pitch_down_rad = 0.0;           ///< optical axis below horizontal (level by default)
  double mount_height_m = 0.05;          ///< above the robot's ground
  double mount_forward_m = 0.045;
  planner::DepthNoiseModel noise;  ///< Astra-like structured-light model
  double color_noise = 2.0;        ///< standard deviation of colour noise, 8-bit levels
};

/** The downward webcam on the 40 cm stem: its footprint on the robot's ground is 1 m wide and 0.75
 * m deep, starting at the front of the sensor module. */
struct DownCameraSpec {
  int width = 640;
  int height = 480;
  double footprint_width_m = 1.0;
  double footprint_depth_m = 0.75;
  double color_noise = 2.0;
  int supersample = 2;  ///< rays per pixel side (anti-aliasing, as a real sensor integrates light)
};

/** Odometry drift: per-run scale errors plus a random walk per metre driven and per radian turned.
 */
struct OdometrySpec {
  double scale_sigma = 0.01;            ///< std of the distance scale error (fraction)
  double yaw_scale_sigma = 0.01;        ///< std of the turn scale error (fraction)
  double xy_noise_per_sqrt_m = 0.004;   ///< std of the position random walk, m per sqrt(m) driven
  double yaw_noise_per_sqrt_m = 0.004;  ///< std of the heading random walk, rad per sqrt(m)
  double correction_gain = 0.7;         ///< weight of a tag re-observation in the pose correction
};

struct SensorSpec {
  FrontCameraSpec front;
  DownCameraSpec down;
  OdometrySpec odometry;
};

struct RobotSpec {
  Pose2 pose;        ///< true start pose
  double z_m = 0.0;  ///< height of the ground it starts on (computed if not given)
  std::string configuration = "Car";
  int modules = 3;
  SourceLocation where;
};

/**
 * A scripted fault (`script:` in a scenario, docs/simulation.md "Scripted faults"): a stated error
 * applied at a stated point of the run, whatever the seed and the fault rates, drawing nothing
 * from the random streams (the random faults and the noise of a seed run as without it).
 */
struct ScriptedFault {
  enum class Kind {
    kDisplacePiece,    ///< a piece (with what its magnets hold) moved by `move`, at `when`
    kCameraMount,      ///< the front camera's mounting off by `along_m` and `yaw_rad` for the run
    kWheelSlip,        ///< the wheels slip by `move` (robot frame), unseen by odometry, on a drive
                       ///< (or, with `turn`, on a turn in place)
    kLostCommand,      ///< the `n`-th behaviour command named `command` is lost `after_s` into it
    kMissedDetection,  ///< a piece's tag washed out in the `frames` frames after `when`
    kFramePose,        ///< the `frames` front frames after `when` report a pose turned off
    kArmBias,          ///< the arm's encoders off for the run: every placement errs by `along_m`
                       ///< and `yaw_rad` (as hardware.encoder_miscalibration)
  };
  enum class When {
    kSetup,      ///< before the start, as a set-up error (not into another solid)
    kPlacement,  ///< where the arm sets the piece's structure down, its `n`-th placement
    kLift,       ///< just before its `n`-th lift, as if the approach had pushed it
  };  // kMissedDetection, kFramePose: kSetup (from the start) or kPlacement (after it) only
  Kind kind = Kind::kDisplacePiece;
  When when = When::kSetup;
  /** kDisplacePiece, kMissedDetection, kFramePose (kPlacement): index into WorldModel::pieces */
  int piece = -1;
  /** the n-th placement or lift of the piece, the n-th drive, the n-th command (from 1) */
  int n = 1;
  Position2 move_m{0, 0};  ///< kDisplacePiece: world frame; kWheelSlip: along, left of the robot
  double turn_rad = 0.0;   ///< kDisplacePiece: about the piece's centre; kWheelSlip: heading
  /** kCameraMount: the robot believes its front camera this far further along its optical axis
   * than it is (positive: it maps surfaces too far, "mounted long") and turned this much about
   * the camera's vertical, for the whole run (as perception.camera_miscalibration). kArmBias:
   * every placement lands this much further along the placed (reference) piece's own x axis than
   * the arm was sent, for the whole run. */
  double along_m = 0.0;
  /** kCameraMount; kFramePose: the reported pose turned about world z; kArmBias: every placed
   * piece lands turned this much more than the arm was sent */
  double yaw_rad = 0.0;
  /** kFramePose: the reported pose turned about the camera's own horizontal axis (positive: the
   * optical axis believed tilted up, so that far surfaces are mapped high, as
   * perception.feature_pose_error does at random) */
  double pitch_rad = 0.0;
  std::vector<int> carrying;  ///< kWheelSlip: count only drives carrying all of these pieces
  bool on_turn = false;       ///< kWheelSlip: `n` counts turns in place (`turn:`), not drives
  /** kWheelSlip: this long into the drive (at its end if shorter); kLostCommand: this long into
   * the behaviour (a behaviour that ends sooner is not affected) */
  double after_s = 0.5;
  /** kLostCommand: lost only once the robot also stands this high (m) above where the command
   * started (on a structure it climbs or crosses), after after_s; 0: at after_s */
  double above_m = 0.0;
  /** kLostCommand: lost only once the robot has also come this far (m, straight) from where the
   * command started, after after_s; 0: at after_s */
  double after_m = 0.0;
  /** kLostCommand: the command's name (planner::CommandName: drive, climbRamp, crossBridge,
   * climbLedge, descendLedge, pickUp, place, openDrawer, reconfigure, turn) */
  std::string command;
  bool reversing = false;  ///< kLostCommand: count only climbRamp / crossBridge driven backwards
  /** kMissedDetection: how many frames (front and down) the glare lasts; kFramePose: how many
   * front frames report the turned pose */
  int frames = 0;
  SourceLocation where;  ///< the entry in the scenario
};

/**
 * A scripted world event (`world_events:` in a scenario, docs/simulation.md "World events"): the
 * world changes at a stated point of the run, drawing nothing from the random streams. Not a
 * fault: nothing errs, the world itself changes while the robot works.
 */
struct WorldEvent {
  enum class Kind {
    /** the label or goal zone `object`, absent until then, is painted where declared; or the box
     * or wall `object`, absent until then, is set down where declared once nothing is in its way
     * (Simulator: no piece overlaps its footprint, and it is 2 cm clear of the robot's body) */
    kAppear,
  };
  Kind kind = Kind::kAppear;
  int label = -1;   ///< index into WorldModel::labels, or -1
  int object = -1;  ///< a box or wall: its scenario object (Solid::object), or -1
  /** When: at this simulated time (s), or (drive > 0) `after_s` into the `drive`-th drive command
   * (planner::DriveAlongPath, counted from 1, counting only drives carrying all of `carrying` if
   * given; at its end if it is shorter). */
  std::optional<double> at_s;
  int drive = 0;
  double after_s = 0.0;
  std::vector<int> carrying;  ///< indices into WorldModel::pieces
  SourceLocation where;       ///< the entry in the scenario
};

/**
 * The world's own answer to its task (`expect:` and `expect_reason:`), stated by a generated world
 * (rampart/sim/generate.hpp, docs/generated-worlds.md) from its true geometry and materials:
 * whether the task can be completed, and why. `rampart run/batch` set the planner's verdict
 * against it (a "cannot" where the world says complete is a false "cannot").
 */
struct Expectation {
  bool feasible = true;  ///< `expect: complete` (true) or `expect: cannot` (false)
  std::string reason;    ///< `expect_reason:`, may be empty
  SourceLocation where;  ///< the `expect:` entry
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::uint64_t seed = 1;
  std::filesystem::path task_file;     ///< resolved; exists (interpreted by the task module)
  std::filesystem::path library_file;  ///< resolved; exists (interpreted by the library module)
  std::optional<std::filesystem::path> structures_file;
  double time_limit_s = 1800.0;
  WorldModel world;
  RobotSpec robot;
  std::vector<std::string> materials;  ///< names of the pieces the robot starts with
  SensorSpec sensors;
  std::vector<FaultSpec> faults;
  std::vector<ScriptedFault> script;     ///< `script:`, in the order given
  std::vector<WorldEvent> world_events;  ///< `world_events:`, in the order given
  /** The `bindings:` node (the task's propositions to perception and skills), interpreted by the
   * planner (rampart/planner/bindings.hpp); null when absent. */
  YAML::Node bindings;
  /** `expect:` / `expect_reason:`; absent in hand-written scenarios that do not state it. */
  std::optional<Expectation> expect;
};

/** Loads and validates a scenario. @throws InputError naming file:line for any problem. */
Scenario LoadScenario(const std::filesystem::path& path);
/** The same from text; relative files resolve against @p base_dir. */
Scenario ParseScenario(const std::string& text, const std::string& source,
                       const std::filesystem::path& base_dir);

/** Multiplies the probability of every fault of @p scenario by @p scale, clamped to 1:
 * p' = min(1, scale p). 0 injects no fault (the sensor and odometry noise are not faults and stay
 * as they are; every fault draw is still made, so the other random streams are unchanged), 1 leaves
 * the scenario's rates. Magnitudes are not changed. For calibration (`rampart run/batch
 * --fault-scale S`, docs/simulation.md).
 * @throws InputError when @p scale is negative or not finite, naming @p what (e.g. the flag). */
void ScaleFaultRates(Scenario& scenario, double scale, const std::string& what = "fault scale");

}  // namespace rampart::sim
