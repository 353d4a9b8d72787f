/** @file
 * The mission executor (paper §III-C): synthesizes the task's controller, steps it on the sensed
 * propositions and carries out the actions of each state. Each action is resolved against the
 * design library: a behaviour of the current configuration, else a reconfiguration, else
 * environment augmentation — characterize the robot's own map (§III-A), pick the feature whose two
 * regions connect the robot's region to the goal's, choose a structure by the pieces seen, the
 * configuration and the distance from the build point to the goal, run its assembly plan (each
 * construction action resolved the same way), treat the two regions as connected and go on. When
 * nothing can help the mission ends "cannot be completed" with the reason.
 *
 * The executor talks to the robot only through RobotInterface and SensorInterface: it never reads
 * a world's ground truth.
 */
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rampart/characterize/search.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/library/structure.hpp"
#include "rampart/planner/belief.hpp"
#include "rampart/planner/bindings.hpp"
#include "rampart/planner/navigation.hpp"
#include "rampart/planner/robot_interface.hpp"
#include "rampart/planner/sensor_interface.hpp"
#include "rampart/synth/spec.hpp"
#include "rampart/synth/strategy.hpp"
#include "rampart/task/task.hpp"
#include "rampart/terrain/regions.hpp"

namespace rampart::planner {

/** How a mission ended. */
enum class Outcome { kCompleted, kCannotComplete, kFailed };
const char* OutcomeName(Outcome o);

/**
 * Why a mission ended: one value for each situation the executor ends a mission in, beside the
 * outcome it ends with (MissionResult::end_reason; the mission log's verdict `code`,
 * EndReasonName). The reason text (MissionResult::reason) gives the particulars.
 */
enum class EndReason {
  kDone,                     ///< completed: the controller reached a state meeting the task's goals
  kUnrealizable,             ///< cannot complete: the task's specification has no controller
  kNoInitialState,           ///< failed: the controller has no initial state for the sensed start
  kAssumptionsViolated,      ///< failed: the sensed propositions violate the task's assumptions
  kNoProgress,               ///< failed: the controller made no progress in its step bound
  kTimeLimit,                ///< failed: the simulated time limit was reached
  kFell,                     ///< failed: the robot fell (or the structure under it collapsed)
  kNoBehaviour,              ///< cannot complete: no behaviour or reconfiguration serves an action
  kReconfigurationFailed,    ///< failed: a reconfiguration to the needed configuration failed
  kTurnFailed,               ///< failed: a turn in place failed (looking around, facing a goal)
  kDriveFailed,              ///< failed: a drive failed and no re-plan was left
  kGoalNotFound,             ///< failed: exploring never saw the goal's zone or label
  kGoalUnknown,              ///< failed: a go-to goal's zone is not in the belief
  kNotInZone,                ///< failed: at the zone's estimated centre but outside its extent
  kGoalUnreachable,          ///< cannot complete: no driveable way and no structure helps
  kNoSite,                   ///< cannot complete: no site on the feature fits the chosen structure
  kNoStanceAtPiece,          ///< failed: no free stance from which the arm reaches a piece
  kPieceUnreachable,         ///< failed: no path reached a piece's stance in the re-plans allowed
  kPickFailed,               ///< failed: picking a piece up failed
  kPlaceStanceUnreachable,   ///< failed: no path reached a placing stance in the re-plans allowed
  kPlaceFailed,              ///< failed: the place behaviour failed
  kPlacementOutOfTolerance,  ///< failed: a piece stayed off its target after the corrections
  kStructureFellApart,       ///< failed: the assembled structure does not hold together
  kStructureNotPlaced,       ///< failed: the structure could not be set on its feature
  kFootUnreachable,         ///< failed: no path reached the foot of a structure or a ledge to climb
  kTraverseFailed,          ///< failed: crossing the bridge or climbing the ramp failed
  kClimbFailed,             ///< failed: climbing a ledge unaided failed
  kLabelUnknown,            ///< failed: the drawers' label is not in the belief
  kDrawerFrontUnreachable,  ///< failed: no path reached the drawers' front
  kOpenDrawerFailed,        ///< failed: the drawer could not be pulled open
  kDrawerNotOpened,         ///< cannot complete: climbing onto a drawer the mission never opened
  kNoLedge,                 ///< cannot complete: the drawer makes no ledge on the map to climb onto
  kNoAugmentation,  ///< cannot complete: no structure (nor an unaided climb) serves the ledge
  /** failed: the planner declared the mission completed and the world's check contradicts it
   * (set by the caller that checks against the world, not by the executor) */
  kContradictedByWorld,
};
/** Every EndReason, in declaration order. */
inline constexpr EndReason kEndReasons[] = {
    EndReason::kDone,
    EndReason::kUnrealizable,
    EndReason::kNoInitialState,
    EndReason::kAssumptionsViolated,
    EndReason::kNoProgress,
    EndReason::kTimeLimit,
    EndReason::kFell,
    EndReason::kNoBehaviour,
    EndReason::kReconfigurationFailed,
    EndReason::kTurnFailed,
    EndReason::kDriveFailed,
    EndReason::kGoalNotFound,
    EndReason::kGoalUnknown,
    EndReason::kNotInZone,
    EndReason::kGoalUnreachable,
    EndReason::kNoSite,
    EndReason::kNoStanceAtPiece,
    EndReason::kPieceUnreachable,
    EndReason::kPickFailed,
    EndReason::kPlaceStanceUnreachable,
    EndReason::kPlaceFailed,
    EndReason::kPlacementOutOfTolerance,
    EndReason::kStructureFellApart,
    EndReason::kStructureNotPlaced,
    EndReason::kFootUnreachable,
    EndReason::kTraverseFailed,
    EndReason::kClimbFailed,
    EndReason::kLabelUnknown,
    EndReason::kDrawerFrontUnreachable,
    EndReason::kOpenDrawerFailed,
    EndReason::kDrawerNotOpened,
    EndReason::kNoLedge,
    EndReason::kNoAugmentation,
    EndReason::kContradictedByWorld,
};
static_assert(std::size(kEndReasons) ==
                  static_cast<std::size_t>(EndReason::kContradictedByWorld) + 1,
              "kEndReasons lists every EndReason");
/** @p r's stable snake_case name ("time_limit", "no_site", ...): the mission log's verdict code. */
const char* EndReasonName(EndReason r);

/** One line of what the mission did, as it happens. */
struct MissionEvent {
  double t_s = 0;
  /** controller, action, behaviour, reconfiguration, perception, structure_decision, structure,
   * piece, recovery, verdict, note */
  std::string kind;
  std::string summary;
  std::string name;    ///< action / behaviour / structure / piece name
  std::string status;  ///< started, completed, failed; or a phase (picked_up, placed, crossed, …)
  std::string detail;  ///< extra (reason, configuration, …)
  int state = -1;      ///< controller state
  int characterization = -1;  ///< structure_decision: index into MissionResult::characterizations
  int feature = -1;           ///< structure_decision: index into its features
  std::vector<int> tags;      ///< structure_decision: the pieces chosen; piece: the piece
};

/** A characterization the executor ran at a decision, kept for pictures and the log. */
struct CharacterizationSnapshot {
  double t_s = 0;
  std::string caption;
  map::ElevationMap map;
  terrain::RegionMap regions;
  characterize::Characterization result;
  std::int32_t robot_region = terrain::kNoRegion, goal_region = terrain::kNoRegion;
  int chosen_feature = -1;  ///< index into result.features, or -1
};

/** A structure built. */
struct BuiltStructure {
  std::string design;   ///< e.g. "bridge-240"
  std::string kind;     ///< bridge / ramp
  std::string feature;  ///< template name
  int characterization = -1;
  int feature_index = -1;
  std::vector<int> tags;  ///< pieces used, in the structure's order
  Pose2 pose;             ///< where it was placed (the feature's pose)
  double z_m = 0;
  double t_decided_s = 0, t_placed_s = 0;
  bool used = false;       ///< crossed or climbed
  int assembly_plan = -1;  ///< index into MissionResult::assembly_plans, once its assembly began
};

/** A structure's assembly plan as it ran (paper §III-C: A_n, a controller of construction
 * actions, synthesized from library::Structure::AssemblyPlan()). Its state moves on when the
 * construction action it names is done and confirmed by perception. */
struct AssemblyPlanLog {
  int structure = -1;  ///< index into MissionResult::structures
  synth::Specification spec;
  synth::Strategy strategy;
  std::vector<std::pair<double, int>> states;  ///< (t, state entered)
  bool complete = false;                       ///< reached `complete`
};

struct MissionOptions {
  bool recovery = true;          ///< re-perceive and retry failed behaviours
  int max_retries = 3;           ///< per behaviour
  int max_explorations = 4;      ///< exploration moves per goal
  double time_limit_s = 1800.0;  ///< simulated time limit
  characterize::SearchOptions search;
  BeliefOptions belief;
  NavigationOptions navigation;
  /** Recoveries and corrections (the policy registry's kind names, RecoveryKindNames: e.g.
   * `trial_set_down`) refused whatever their cap, as with recovery off for those alone: to
   * measure what one policy does (`rampart run --without KIND`). Confirmations are always on.
   * @pre every name is one of RecoveryKindNames() (RunMission throws std::invalid_argument). */
  std::vector<std::string> without;
  /** Called after every command period of simulated motion (for timeline samples). */
  std::function<void(double t_s)> on_tick;
  /** Called for every event as it happens (the CLI prints them). */
  std::function<void(const MissionEvent&)> on_event;
};

/**
 * What the mission starts from: the task compiled by rampart::task (actions the design library
 * can never satisfy already forbidden, CompileOptions::impossible_actions), the bindings of its
 * propositions, the robot design library, the structure library (the shipped structures; the
 * executor adds DesignRamp/DesignBridge structures generated for the sizes it measures) and the
 * templates characterization searches for.
 */
struct MissionSetup {
  task::CompiledTask task;
  Bindings bindings;
  library::DesignLibrary library;
  library::StructureLibrary structures;
  std::vector<characterize::Template> templates;
  /** The augmentation modules the robot owns: tag id -> kind (not where they are). */
  std::map<int, PieceKind> known_tags;
};

/**
 * Loads what a mission needs from files: the task (compiled against @p library's impossible
 * actions), the bindings node of the scenario file @p scenario_source, the shipped structures and
 * templates. @throws InputError (file:line:col) for a bad task or bindings.
 */
MissionSetup LoadMissionSetup(const std::filesystem::path& task_file, const YAML::Node& bindings,
                              const std::string& scenario_source, library::DesignLibrary library);

/** The kind names of the registry's recoveries and corrections (docs/planner.md, "The policy
 * registry"), in the table's order: what MissionOptions::without may name. */
std::vector<std::string> RecoveryKindNames();

/** A synthesized task controller (robotics initial semantics, as LTLMoP ran slugs). */
struct TaskController {
  synth::Specification spec;
  std::optional<synth::Strategy> strategy;
  bool realizable = false;
  std::string explanation;  ///< unrealizable: why (synth::Explain)
};

/** Synthesizes @p task's specification; an unrealizable one gets synth::Explain's text. */
TaskController SynthesizeTask(const task::CompiledTask& task);

/** A change of the sensed propositions that a skill's checkpoint found while it carried an action
 * (docs/planner.md, "Sensing during skills"): the inputs differed from those the controller last
 * stepped on. */
struct SensingChange {
  double t_s = 0;
  std::string action;                ///< the action the skill carried
  std::string checkpoint;            ///< where in the skill (e.g. "go_to: before a drive leg")
  std::vector<std::string> changed;  ///< "green_seen became true", in the task's sensor order
  bool preempted = false;            ///< the controller's successor no longer asks for the action
};

struct MissionResult {
  Outcome outcome = Outcome::kFailed;
  EndReason end_reason = EndReason::kDone;  ///< why it ended (the situation; reason: particulars)
  std::string reason;
  /** For a failed run: what failed as the robot saw it (perception, navigation, hardware, setup).
   */
  std::string failure_category;
  double t_s = 0;
  TaskController controller;
  std::vector<MissionEvent> events;
  std::vector<CharacterizationSnapshot> characterizations;
  std::vector<BuiltStructure> structures;
  std::vector<std::string> reconfigurations;  ///< "Car->Arm", …
  std::map<std::string, int> recoveries;      ///< by kind: retry_pickup, retry_place, replan, …
  map::ElevationMap final_map;
  std::vector<std::pair<double, int>> controller_states;  ///< (t, state)
  std::vector<AssemblyPlanLog> assembly_plans;            ///< in the order they ran
  std::vector<SensingChange> sensing_changes;             ///< found at the skills' checkpoints
};

/** Runs the mission to its end (completed, cannot be completed, failed) within the time limit. */
MissionResult RunMission(RobotInterface& robot, SensorInterface& sensors, const MissionSetup& setup,
                         const MissionOptions& options = {});

}  // namespace rampart::planner
