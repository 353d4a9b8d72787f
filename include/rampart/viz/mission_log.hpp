/** @file
 * The mission log: everything one mission did, written as `mission.json` for the web viewer (web/)
 * and for any other tool. The format is specified by docs/mission-log.schema.json (JSON Schema) and
 * described field by field in docs/mission-log.md; this header is its C++ data model and writer.
 *
 * Units and frames: metres, radians, seconds of mission time; the world frame has z up; yaw is
 * measured from world +x, counter-clockwise. A Pose3 is (x, y, z, roll, pitch, yaw) with R =
 * Rz(yaw) Ry(pitch) Rx(roll). Maps are embedded as size, resolution, origin (lower-left corner of
 * cell (0, 0)) and base64 of their cells, row-major by iy (index iy * size_x + ix), as ElevationMap
 * stores them.
 *
 * The planner fills a MissionLog as the mission runs and calls WriteMissionLog (or
 * WriteViewerDirectory) at the end; the Make*Event helpers fill the fields the schema requires for
 * each kind of event.
 */
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rampart/common/geometry.hpp"
#include "rampart/map/elevation_map.hpp"

namespace rampart::viz {

/** The value of the log's "format" field. */
inline constexpr const char* kMissionLogFormat = "rampart-mission";
/** The version of the format this code writes and the viewer reads. */
inline constexpr int kMissionLogVersion = 1;

/** The deepest nesting of JSON arrays and objects a mission log may have. The logs rampart writes
 * nest fewer than ten levels; writing a log back out (the viewer directory) recurses once per
 * level, so ReadMissionLog refuses deeper files before parsing them. */
inline constexpr int kMaxMissionLogDepth = 1000;

/** A pose in the world frame: metres and radians, R = Rz(yaw) Ry(pitch) Rx(roll). */
struct Pose3 {
  double x_m = 0, y_m = 0, z_m = 0;
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;

  /** A planar pose lifted to height @p z_m, level. */
  static Pose3 FromPose2(const Pose2& p, double z_m = 0.0) {
    return {p.x(), p.y(), z_m, 0, 0, p.yaw()};
  }
};

/** How a map's heights are embedded. */
enum class HeightEncoding {
  kFloat32,  ///< little-endian float32, NaN unknown: exact
  kUint16,   ///< little-endian uint16 q, 0 unknown, h = offset + (q - 1) * scale: half the size,
             ///< error <= scale/2
};

/** An elevation map at one moment: the world's ground truth or the robot's fused map. */
struct LogMap {
  enum class Source { kWorld, kRobot };
  std::string id;  ///< unique among the log's maps
  Source source = Source::kRobot;
  double t_s = 0;  ///< mission time the map describes
  std::string label;
  map::ElevationMap map;
  HeightEncoding encoding = HeightEncoding::kUint16;
  /** Layers of @p map to embed besides heights (e.g. map::kVarianceLayer), always as float32. */
  std::vector<std::string> layers;
};

/** A traversable (or not) region of a characterized map. */
struct LogRegion {
  int id = 0;  ///< >= 0, the value stored in the region layer's cells
  bool traversable = true;
  std::size_t cells = 0;
  std::optional<double> height_m;  ///< mean height, if known
  std::string label;
};

/** A characterized feature (paper §III-A): a template matched at a pose, linking two regions. */
struct LogFeature {
  std::string id;             ///< unique within the log
  std::string template_name;  ///< e.g. "gap", "ledge"
  Pose2 pose;                 ///< template centre; its +x crosses from regions[0] to regions[1]
  std::optional<double> z_m;  ///< height at which to draw it
  std::optional<std::array<double, 2>> size_m;  ///< [length along +x, width]
  double log_likelihood = 0;       ///< log P = sum over the template's M cells of log l_i(h)
  double log_threshold = 0;        ///< log alpha^M
  std::optional<int> score_cells;  ///< M
  std::array<int, 2> regions{0, 0};
  std::optional<std::array<Pose2, 2>>
      ends;                          ///< the two end poses (as the authors' service gave them)
  std::vector<std::uint32_t> cells;  ///< linear indices (iy*size_x+ix) into the characterized map
};

/** One run of characterization over a map: the per-cell regions and the features found. */
struct LogCharacterization {
  std::string id;
  double t_s = 0;
  std::string map_id;  ///< a LogMap::id; the region layer has that map's shape
  std::vector<std::int32_t> region_of_cell;  ///< one per cell, -1 = no region
  std::vector<LogRegion> regions;
  std::optional<int> robot_region, goal_region;
  std::vector<LogFeature> features;
};

/** A static object of the world (tables, labels, the goal zone, …). */
struct LogWorldObject {
  std::string id;
  std::string kind;  ///< floor, table, desk, drawer, wall, box, label, goal_zone or other
  std::string label;
  Pose3 pose;  ///< centre of the bottom face
  std::array<double, 3> size_m{0, 0, 0};
  std::string color;  ///< "#rrggbb" or empty
};

/** A robot module. */
struct LogModule {
  std::string id;
  std::string kind = "smores";  ///< "smores" or "sensor"
  std::array<double, 3> size_m{0.08, 0.08, 0.08};
};

/** A configuration of the cluster: each module's pose in the cluster's body frame. */
struct LogConfiguration {
  struct Placement {
    std::string module;
    Pose3 offset;
  };
  std::string name;
  std::vector<Placement> modules;
  std::vector<std::string> behaviours;
};

/** An augmentation module: a block or a wedge (paper §II-B). */
struct LogPiece {
  enum class Kind { kBlock, kWedge };
  std::string id;
  Kind kind = Kind::kBlock;
  std::array<double, 3> size_m{0.08, 0.08, 0.08};
  std::vector<int> tags;  ///< AprilTag ids on its faces
};

/** A synthesized controller (finite state automaton): the task's or a structure's assembly plan. */
struct LogController {
  struct Proposition {
    std::string name;
    bool input = false;  ///< sensed (environment) if true, else an action (system) proposition
  };
  struct State {
    int id = 0;
    std::optional<int> rank;
    std::string label;
    std::vector<std::string> true_propositions;  ///< the rest are false
    std::vector<int> successors;
  };
  std::string id;
  std::string label;
  bool assembly = false;  ///< kind "assembly" (a structure's plan) instead of "task"
  std::vector<Proposition> propositions;
  std::vector<int> initial;
  std::vector<State> states;
};

/** A structure the planner chose, built and placed. */
struct LogStructure {
  std::string id;
  std::string kind;  ///< "bridge", "ramp", …
  std::string library_entry;
  std::string characterization, feature;  ///< what it augments (ids; may be empty)
  std::vector<std::string> pieces;
  std::string assembly_plan;  ///< a LogController::id, or empty
  std::optional<Pose3> placed_pose;
  std::optional<double> t_decided_s, t_placed_s;
};

/** The robot at one moment. */
struct LogSample {
  struct ModulePose {
    std::string id;
    Pose3 pose;  ///< module centre
  };
  struct ControllerAt {
    std::string controller;
    int state = 0;
  };
  struct PieceAt {
    enum class State { kFree, kCarried, kPlaced };
    std::string id;
    Pose3 pose;  ///< centre of the bottom face
    State state = State::kFree;
    std::string structure;  ///< id of the structure it belongs to, or empty
  };
  double t_s = 0;
  Pose3 pose;  ///< true pose of the cluster's body frame
  std::optional<Pose3> believed_pose;
  std::string configuration;
  std::vector<ModulePose> modules;
  std::vector<ControllerAt> controllers;  ///< running controllers, outermost first
  std::optional<std::string> action, behaviour;
  std::vector<std::string> carried;
  std::vector<PieceAt> pieces;
};

/** Kinds of events; each requires its own fields (see the Make*Event helpers). */
enum class EventKind {
  kControllerState,
  kAction,
  kBehaviour,
  kReconfiguration,
  kPerception,
  kStructureDecision,
  kStructure,
  kPiece,
  kFault,
  kRecovery,
  kVerdict,
  kNote,
};

/** Status of an action, behaviour or reconfiguration event. */
enum class EventStatus { kStarted, kCompleted, kFailed, kPreempted };

/** One thing that happened. @p fields holds the kind's fields (see docs/mission-log.md). */
struct LogEvent {
  double t_s = 0;
  EventKind kind = EventKind::kNote;
  std::string summary;  ///< one line for a person
  nlohmann::json fields = nlohmann::json::object();
};

/** A controller (LogController::id) moved to @p state. */
LogEvent MakeControllerStateEvent(double t_s, const std::string& controller, int state,
                                  std::string summary);
/** An action started, completed or failed. */
LogEvent MakeActionEvent(double t_s, const std::string& action, EventStatus status,
                         std::string summary);
/** The library behaviour of @p configuration carrying out @p action (empty: none). */
LogEvent MakeBehaviourEvent(double t_s, const std::string& behaviour,
                            const std::string& configuration, const std::string& action,
                            EventStatus status, std::string summary);
/** A reconfiguration from one configuration to another. */
LogEvent MakeReconfigurationEvent(double t_s, const std::string& from, const std::string& to,
                                  EventStatus status, std::string summary);
/** @p what is one of map_fused, characterized, detected, lost. */
LogEvent MakePerceptionEvent(double t_s, const std::string& what, std::string summary);
/** The choice of @p structure over @p feature (may be empty) from @p pieces, and why (paper
 * §III-C). */
LogEvent MakeStructureDecisionEvent(double t_s, const std::string& structure,
                                    const std::string& feature,
                                    const std::vector<std::string>& pieces,
                                    const std::string& reason, std::string summary);
/** @p phase: assembly_started, assembled, placed, crossed, climbed or failed. */
LogEvent MakeStructureEvent(double t_s, const std::string& structure, const std::string& phase,
                            std::string summary);
/** @p phase: picked_up, attached, placed or dropped. */
LogEvent MakePieceEvent(double t_s, const std::string& piece, const std::string& phase,
                        std::string summary);
/** @p category: perception, navigation, hardware or setup (the paper's Table I). */
LogEvent MakeFaultEvent(double t_s, const std::string& category, const std::string& fault,
                        std::string summary);
/** What was done about a fault (@p action: e.g. "re-perceive and retry pickUpBlock"). */
LogEvent MakeRecoveryEvent(double t_s, const std::string& action, std::string summary);

/**
 * The world's ground truth set against a verdict: for each goal of the task that the world can
 * check (in simulation: the robot's true pose inside the goal zone, a drawer truly open), whether
 * it holds. A mission the planner declared completed whose checks do not all hold is a failed run
 * (category perception: the robot believed something the world contradicts).
 */
struct LogWorldCheck {
  struct Check {
    std::string goal;    ///< the task's goal, as written ("visit pink zone")
    std::string what;    ///< what was checked ("robot_in_zone", "drawer_open", …)
    bool holds = false;  ///< the world agrees
    std::string detail;  ///< the measured truth, for a person
  };
  std::string
      claimed;  ///< the planner's outcome before the check: completed, cannot_complete, failed
  std::vector<Check> checks;
  std::vector<std::string> unchecked;  ///< goals the world cannot check (e.g. "find pink zone")
  /** True when a check failed. */
  bool contradicted() const {
    for (const auto& c : checks) {
      if (!c.holds) return true;
    }
    return false;
  }
};

/** How the mission ended. */
struct LogVerdict {
  enum class Outcome { kCompleted, kCannotComplete, kFailed };
  Outcome outcome = Outcome::kCompleted;
  std::string reason;
  double t_s = 0;
  std::string category;  ///< success, perception, navigation, hardware, setup, or empty
  std::optional<LogWorldCheck> world_check;  ///< the world's confirmation, when it was checked
  /** The scenario's stated answer (`expect:`, a generated world's), when it has one. */
  struct Expectation {
    bool feasible = true;  ///< complete (true) or cannot (false)
    std::string reason;
  };
  std::optional<Expectation> expectation;
  /**
   * The verdict against the world (kVerdictJudgements): `completed` (confirmed by the world's
   * check), `false_completed` (claimed, contradicted by the world's check), `confirmed_cannot`
   * (the world's answer is cannot too), `false_cannot` (gave up where the world's answer is
   * complete), `cannot_unchecked` (no answer stated), `expectation_wrong` (completed and
   * confirmed where the stated answer was cannot), `failed` (no verdict: the run failed); empty
   * when not judged.
   */
  std::string judgement;
  /** Why it ended: planner::EndReasonName of the mission's EndReason ("done", "time_limit",
   * ...); empty when not known. */
  std::string code;
};

/** Every value LogVerdict::judgement takes. */
inline constexpr const char* kVerdictJudgements[] = {
    "completed",         "false_completed", "confirmed_cannot", "false_cannot", "cannot_unchecked",
    "expectation_wrong", "failed"};

/**
 * A picture written beside the log (hooks for the headless C++ renders: the characterized map at
 * each decision, paper Figure 4 style, and the key-moment strip, Figures 7 and 8 style).
 */
struct LogPicture {
  enum class Kind { kCharacterizedMap, kKeyMoment };
  Kind kind = Kind::kKeyMoment;
  std::string path;  ///< relative to the log's directory
  std::optional<double> t_s;
  std::string caption;
  std::string characterization;  ///< id, for kCharacterizedMap
};

/** The whole mission. */
struct MissionLog {
  std::string generator_program = "rampart";
  std::string generator_version;  ///< defaults to RAMPART_VERSION when empty
  std::string created_utc;        ///< ISO 8601, or empty

  std::string name;  ///< required
  std::string scenario;
  std::optional<std::int64_t> seed;
  std::string task;
  std::optional<double> time_limit_s;

  std::string world_map;  ///< id of the LogMap with the world's ground truth, or empty
  std::vector<LogWorldObject> objects;
  std::vector<LogMap> maps;
  std::vector<LogCharacterization> characterizations;
  std::string robot_name;
  std::vector<LogModule> modules;
  std::vector<LogConfiguration> configurations;
  std::vector<LogPiece> pieces;
  std::vector<LogController> controllers;
  std::vector<LogStructure> structures;
  std::vector<LogSample> timeline;
  std::vector<LogEvent> events;
  std::optional<LogVerdict> verdict;
  std::vector<LogPicture> pictures;
};

/**
 * Where each module of @p configuration is when the cluster's body frame is at @p body: module
 * centre = body ∘ offset (R = Rz(yaw) Ry(pitch) Rx(roll)), in the configuration's order.
 */
std::vector<LogSample::ModulePose> ModulePosesIn(const LogConfiguration& configuration,
                                                 const Pose3& body);

/**
 * The configuration a sample's `configuration` names, or nullptr: the name itself, or during a
 * reconfiguration ("Arm->Snake") the one it leaves until it is done.
 */
const LogConfiguration* ConfigurationNamed(const MissionLog& log, const std::string& name);

/**
 * What is inconsistent in @p log: unknown ids referenced (maps, modules, pieces, controllers,
 * states, structures), duplicate ids, region layers or feature cells that do not fit their map,
 * times that decrease, a missing name or module. Empty when the log is consistent.
 */
std::vector<std::string> CheckMissionLog(const MissionLog& log);

/**
 * The log as JSON in format version 1. A timeline sample without module poses gets them from its
 * configuration (ModulePosesIn), so that every written log shows the robot's modules.
 * @throws InternalError listing the problems when CheckMissionLog finds any (the planner filled it
 * wrong).
 */
nlohmann::json MissionLogToJson(const MissionLog& log);

/** Writes MissionLogToJson(@p log) to @p path atomically. */
void WriteMissionLog(const std::filesystem::path& path, const MissionLog& log);

/** The file:// loadable form of a log: `window.RAMPART_MISSION = {…};`. */
std::string MissionScript(const nlohmann::json& log);

/**
 * Reads a mission log and checks its format and version (not the whole schema).
 * @throws InputError naming @p path if it is missing, not JSON (e.g. truncated), nested deeper
 * than kMaxMissionLogDepth, not a rampart mission log, or of another version.
 */
nlohmann::json ReadMissionLog(const std::filesystem::path& path);

/**
 * Where the built web viewer is: $RAMPART_WEB_DIR if set, else `share/rampart/web` beside the
 * running program or library (RelocatedDataDir: build/share/rampart/web in a build tree,
 * PREFIX/share/rampart/web when installed, wherever the prefix was moved). A directory counts only
 * if it holds index.html.
 * @throws InputError saying where it looked and how to build the viewer when none is found.
 */
std::filesystem::path FindViewerAssets();

/** As FindViewerAssets, but nullopt instead of an error when the built viewer is not found (a
 * caller that then writes only mission.json should say so). */
std::optional<std::filesystem::path> LocateViewerAssets();

/**
 * Writes @p dir as a self-contained viewer: the page and its assets copied from @p assets, the log
 * as dir/mission.json and as dir/mission.js (which the page reads also from file://). Each file is
 * written atomically; files of other names already in @p dir are left alone.
 * @throws InputError if @p assets holds no index.html or @p dir cannot be written.
 */
void WriteViewerDirectory(const std::filesystem::path& dir, const nlohmann::json& log,
                          const std::filesystem::path& assets);
/** As above, with MissionLogToJson(@p log) and the assets from FindViewerAssets(). */
void WriteViewerDirectory(const std::filesystem::path& dir, const MissionLog& log);

}  // namespace rampart::viz
