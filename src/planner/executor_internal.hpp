/** @file
 * The mission executor (internal to the planner): the class whose members carry out the task
 * controller's actions, declared here by part; each part's members are defined in the file its
 * section names (src/planner/). The structures it builds (Design), the goals it carries out
 * (TaskGoal) and the drawers' sightings (DrawerSighting) are plain values.
 */
#pragma once

#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "planner/assembly_plan_internal.hpp"
#include "planner/constants_internal.hpp"
#include "planner/crossing_internal.hpp"
#include "planner/gap_perception_internal.hpp"
#include "planner/recovery_internal.hpp"
#include "planner/relocalize_internal.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/common/units.hpp"
#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/synth/synthesis.hpp"

namespace rampart::planner::internal {

/** A structure as the executor builds it: pieces in the feature's frame (x from the robot's
 * region to the goal's, origin at the feature's pose), from a library::Structure. */
struct Design {
  std::string name;     ///< the structure library's name (bridge-160, ramp-160, ...)
  std::string kind;     ///< "bridge" or "ramp"
  double length_m = 0;  ///< along x
  double incline_deg = 45;
  std::string use_action;  ///< crossBridge / climbRamp (the structure's traverse action)
  bool generated = false;  ///< by DesignRamp/DesignBridge for the measured size
  struct Piece {
    PieceKind kind = PieceKind::kBlock;
    Pose2 pose;     ///< centre of the bottom face; a wedge rises along its +x
    int level = 0;  ///< 0 on the ground, 1 on a block, ...
  };
  std::vector<Piece> pieces;     ///< as the library structure's pieces (same indices)
  library::Structure structure;  ///< the library's (or generated) structure: its assembly plan
  int Count(PieceKind k) const {
    int n = 0;
    for (const Piece& p : pieces) n += p.kind == k ? 1 : 0;
    return n;
  }
};

inline Design FromLibrary(const library::Structure& st, bool generated) {
  Design d;
  d.name = st.name;
  d.kind = st.kind == library::StructureKind::kBridge ? "bridge" : "ramp";
  d.length_m = st.length_m;
  d.incline_deg = st.incline_rad * 180.0 / kPi;
  d.use_action = st.placement.traverse_action;
  d.generated = generated;
  d.structure = st;
  const double rise = st.geometry.block_side_m;
  for (const library::Piece& p : st.pieces) {
    Design::Piece q;
    q.kind = p.kind == library::PieceKind::kWedge ? PieceKind::kWedge : PieceKind::kBlock;
    q.pose = st.placement.structure_in_feature * Pose2(p.x_m, p.y_m, p.yaw_rad);
    q.level = static_cast<int>(std::lround(p.z_m / rise));
    d.pieces.push_back(q);
  }
  return d;
}

/** "Block", "Wedge": the construction actions are pickUpBlock, placeWedge, ... (library). */
/** The height of a seen piece's base: its tag's height less the tag's height above the base (a
 * block's top 8 cm, a wedge's mid-incline 4 cm). */
inline double PieceBaseZ(const SeenPiece& p) {
  return p.z_top_m - (p.kind == PieceKind::kBlock ? 0.08 : 0.04);
}

inline std::string ActionNoun(PieceKind k) { return k == PieceKind::kWedge ? "Wedge" : "Block"; }

inline library::ActionRequirement Requirement(const std::string& property) {
  library::ActionRequirement r;
  r.action = property;
  r.properties = {property};
  return r;
}

/** Whether feature @p f, of a template of kind @p kind, is a way from region @p from to region
 * @p to: a gap either way, a ledge only from its bottom (its first end). */
inline bool FeatureLeads(const characterize::Feature& f, const std::string& kind, std::int32_t from,
                         std::int32_t to) {
  const bool forward = f.first_region == from && f.second_region == to;
  const bool backward = f.first_region == to && f.second_region == from;
  return forward || (backward && kind != "ledge");
}

inline library::Environment Env(const std::string& type, const std::string& parameter = {},
                                double value = 0) {
  library::Environment e;
  e.type = library::Value::Word(type);
  if (!parameter.empty()) e.parameters[parameter] = library::Value::Number(value);
  return e;
}

/** A Boolean formula's value on @p a (current values; tasks have Boolean variables only). */
inline bool Evaluate(const synth::Formula& f, const synth::Specification& spec,
                     const synth::Assignment& a) {
  using K = synth::Formula::Kind;
  switch (f.kind()) {
    case K::kTrue:
      return true;
    case K::kFalse:
      return false;
    case K::kVar: {
      const auto it = a.find(spec.variable(f.var()).name);
      return it != a.end() && it->second != 0;
    }
    case K::kNot:
      return !Evaluate(f.lhs(), spec, a);
    case K::kAnd:
      return Evaluate(f.lhs(), spec, a) && Evaluate(f.rhs(), spec, a);
    case K::kOr:
      return Evaluate(f.lhs(), spec, a) || Evaluate(f.rhs(), spec, a);
    case K::kXor:
      return Evaluate(f.lhs(), spec, a) != Evaluate(f.rhs(), spec, a);
    case K::kImplies:
      return !Evaluate(f.lhs(), spec, a) || Evaluate(f.rhs(), spec, a);
    case K::kIff:
      return Evaluate(f.lhs(), spec, a) == Evaluate(f.rhs(), spec, a);
    case K::kCompare:
      return false;
  }
  return false;
}

/** What a bound action is about: a coloured zone or label, the task's action proposition. */
struct TaskGoal {
  std::string color = "pink";
  bool zone = true;    ///< on a horizontal surface (else a label on a vertical face)
  std::string action;  ///< the task's action proposition
};

/** The drawers (Experiment I) as seen in fresh frames: the label and their fronts' normal. */
struct DrawerSighting {
  Position2 label;         ///< world, estimate
  double front_yaw = 0.0;  ///< the fronts' normal, from the viewer into them
  Position2 front_point;   ///< a point on the fronts' line (the label projected onto it)
};

/** How the mission ends, wherever in the executor it does: returned up to RunMission, which
 * makes it the verdict. The category (MissionResult::failure_category) is kept for a failure. */
struct [[nodiscard]] Ending {
  Outcome outcome = Outcome::kFailed;
  EndReason code = EndReason::kDone;
  std::string reason;
  std::string category;
  /** Not the mission's end: the skill carrying the controller's action stopped at a checkpoint
   * because the controller, under the inputs sensed there, no longer asks for that action
   * (Executor::Checkpoint). It unwinds the skill as an Ending does; Executor::Run takes it and
   * steps the controller. Never reaches RunMission. */
  bool preempted = false;
};

/** What a step that may end the mission returns: nothing (go on) or the Ending. */
class [[nodiscard]] MaybeEnd {
 public:
  MaybeEnd() = default;
  MaybeEnd(Ending e) : end_(std::move(e)) {}  // NOLINT(google-explicit-constructor)
  bool ended() const { return end_.has_value(); }
  Ending ending() && { return std::move(*end_); }

 private:
  std::optional<Ending> end_;
};

/** What a function that may end the mission returns: its value (go on) or the Ending. */
template <class T>
class [[nodiscard]] Result {
 public:
  Result() requires std::is_default_constructible_v<T> : value_(std::in_place) {}
  Result(Ending e) : end_(std::move(e)) {}  // NOLINT(google-explicit-constructor)
  template <class U>
  requires(!std::is_same_v<std::remove_cvref_t<U>, Ending> &&
           !std::is_same_v<std::remove_cvref_t<U>, Result> && std::is_constructible_v<T, U&&>)
      Result(U&& v)
      : value_(std::in_place, std::forward<U>(v)) {}  // NOLINT
  bool ended() const { return end_.has_value(); }
  Ending ending() && { return std::move(*end_); }
  /** @pre !ended() */
  T value() && { return std::move(*value_); }

 private:
  std::optional<Ending> end_;
  std::optional<T> value_;
};

/** A reference or the Ending. */
template <class T>
class [[nodiscard]] Result<T&> {
 public:
  Result(T& v) : value_(&v) {}              // NOLINT(google-explicit-constructor)
  Result(Ending e) : end_(std::move(e)) {}  // NOLINT(google-explicit-constructor)
  bool ended() const { return end_.has_value(); }
  Ending ending() && { return std::move(*end_); }
  /** @pre !ended() */
  T& value() && { return *value_; }

 private:
  std::optional<Ending> end_;
  T* value_ = nullptr;
};

#define RAMPART_END_CAT2(a, b) a##b
#define RAMPART_END_CAT(a, b) RAMPART_END_CAT2(a, b)

/** Returns the Ending from the enclosing function when @p expr (a MaybeEnd or Result) ends the
 * mission. */
#define RAMPART_RETURN_IF_ENDED(...)                                 \
  do {                                                               \
    if (auto rampart_ended_ = (__VA_ARGS__); rampart_ended_.ended()) \
      return std::move(rampart_ended_).ending();                     \
  } while (false)

/** `lhs = ` the value of `expr` (a Result), or returns its Ending from the enclosing function.
 * Several statements (a temporary named by the line): not for an unbraced if's body. */
#define RAMPART_ASSIGN_OR_END(lhs, ...) \
  RAMPART_ASSIGN_OR_END_(RAMPART_END_CAT(rampart_result_, __LINE__), lhs, __VA_ARGS__)
#define RAMPART_ASSIGN_OR_END_(tmp, lhs, ...)      \
  auto tmp = (__VA_ARGS__);                        \
  if (tmp.ended()) return std::move(tmp).ending(); \
  lhs = std::move(tmp).value()

inline const char* CategoryOfFailure(FailureReason r) {
  switch (r) {
    case FailureReason::kLostCommand:
    case FailureReason::kPlacementBlocked:
    case FailureReason::kStructureCollapsed:
    case FailureReason::kFell:
      return "hardware";
    case FailureReason::kNothingInReach:
    case FailureReason::kTooSteep:
      return "navigation";
    case FailureReason::kBlockedByLedge:
    case FailureReason::kDropAhead:
      return "navigation";
    default:
      return "hardware";
  }
}

/** Why the augmentation planner (Choose) found nothing to build: a typed reason for the
 * decisions that depend on it, and the text for the log and the verdict. */
struct NoPlan {
  enum class Why {
    kRegionUnknown,  ///< the robot's or the goal's region is not on the map
    kNoFeature,      ///< no feature links the robot's region to the goal's
    kNoStructure,    ///< features link them, but no structure fits or can be built there
    kSameRegion,     ///< the robot stands in the goal's region: nothing lies between to augment
  };
  Why why = Why::kNoStructure;
  /** A gap feature whose two sides meet on the map along its axis (less than a cell apart):
   * whatever matched the template, nothing lies there to bridge. */
  bool sides_meet = false;
  std::string text;
  /** With sides_meet: the first such feature's axis (its pose squared to the edges), where the
   * gap is looked at again in fresh frames (ChooseAndBuild). */
  std::optional<Pose2> meet_axis;
  /** Nothing on the map looks like what lies between the regions: no feature, or only gaps
   * whose sides meet (frames of wrong poses may have blurred the edges). */
  bool NoFeatureSeen() const {
    return why == Why::kNoFeature || why == Why::kSameRegion || sides_meet;
  }
};

class Executor {
 public:
  Executor(RobotInterface& robot, SensorInterface& sensors, const MissionSetup& setup,
           const MissionOptions& options, MissionResult& result)
      : robot_(robot),
        sensors_(sensors),
        setup_(setup),
        options_(options),
        result_(result),
        belief_(robot.EstimatedPose().pose, setup.known_tags, BeliefFor(options, setup)),
        budget_(options, result.recoveries) {
    felt_.assign(belief_.map().num_cells(), 0);
    configuration_ = robot.State().configuration;
    modules_ = robot.State().module_count;
  }

  MaybeEnd Run();
  const Belief& belief() const { return belief_; }

 private:
  // --- values passed between the parts
  /** How a drive (DriveTo) ended: at its goal; no path to it (or none reached it in its tries);
   * stopped on the way by a drop, a ledge or a slope too steep (the edge felt). */
  enum class Reach { kArrived, kNoPath, kStopped };
  /** A structure and feature chosen by the augmentation planner (Choose). */
  struct Plan {
    const Design* design = nullptr;  ///< into designs_
    int feature = -1;
    Pose2 pose;  ///< the structure's frame: x from the robot's region to the goal's
    std::vector<int> tags;
    double score = 0;
    /** No structure: the configuration (or one the library reconfigures to) climbs this ledge
     * of size_m unaided (design is then nullptr). */
    bool unaided = false;
    double size_m = 0;
    /** recalibrate_camera before building took the gap this much narrower than measured (a
     * camera bias read against the felt edge): sight_gap checks it against the fresh frames */
    double narrowed_m = 0;
  };

  /** A structure Build placed on its feature, as UseStructure needs it to cross or climb it
   * (and to set it down again); the belief's StructureLink of the same index says where it
   * lies. */
  struct PlacedStructure {
    std::size_t si = 0;  ///< into result_.structures
    Plan plan;
    int near_tag = -1;  ///< the piece it is lifted by
    int ref_tag = -1;   ///< the piece its frame is fitted to
    Pose2 axis;         ///< its axis as built, in its frame
    Pose2 ref_built;    ///< ref_tag's pose as built, in its frame
    double x_min = 0;   ///< its near piece's centre along its axis
    bool single = false;
  };

  /** When a re-perceived placement teaches the arm's bias: always; only when it landed off
   * target (a piece that abuts a seen neighbour was pulled flush by the magnets, which hides the
   * arm's error); never. */
  enum class Learn { kAlways, kIfOff, kNever };

  /** What a placement's re-perception found. */
  struct PlaceCheck {
    bool landed = false;  ///< within tolerance of the target (or not seen: cannot be checked)
    bool seen = false;    ///< the piece was re-perceived after its release
    /** The estimate's drift the placed pieces showed from the stance (RetargetAtStance, beyond
     * kRetargetMax_m and agreed by two or more of them): what maps the frame the placement was
     * planned in onto the present one (identity when none was taken). */
    Pose2 drift;
  };
  /** Where a released piece must lie as the look after its release shows its neighbour (PlaceAt's
   * confirm in one frame), and within what. */
  struct SameLookTarget {
    Pose2 target;
    double tol_m = kJoinTol_m;
  };

  /** A gap feature measured wider than any structure of the pieces serves (the last Choose). */
  struct UnbridgedGap {
    Pose2 pose;  ///< its axis, origin at the measured gap's middle
    double width_m = 0;
  };

  /** A characterization that showed the drawer's ledge when no structure could be built on it
   * (pieces missing), with the drawers' reference as it stood then (recovery `earlier_ledge`). */
  struct EarlierLedge {
    int snap = -1;
    Position2 goal;
    double rise = 0;         ///< the ledge's height on it, m
    std::size_t pieces = 0;  ///< pieces the belief held then
    std::optional<DrawerSighting> ref;
    std::optional<Position2> normal, normal_at_ref, relocalized_label;
  };

  /** The mission's end with @p o for @p code (returned up to RunMission). */
  static Ending End(Outcome o, EndReason code, std::string reason, std::string category = {}) {
    return Ending{o, code, std::move(reason), std::move(category)};
  }

  // --- controller executor: the task controller stepped from the sensed propositions
  // (executor.cpp)
  void Emit(std::string kind, std::string summary, std::string name = {}, std::string status = {},
            std::string detail = {}, int state = -1);
  void EmitEvent(MissionEvent e);
  MaybeEnd CheckTime();
  bool Sensed(const std::string& name);
  /** Every sensor proposition of the task as Sensed says now. */
  synth::Assignment SensedInputs();
  static TaskGoal GoalOf(const std::string& action, const ActionBinding& b);
  MaybeEnd Carry(const std::string& action);
  /** A skill's checkpoint (docs/planner.md, "Sensing during skills"), @p where naming it: the
   * sensor propositions are evaluated on the belief; when they differ from those the controller
   * last stepped on, the controller is asked (StrategyStepper::Peek, not committed) for its
   * successor under them, and when that successor does not ask for the action being carried the
   * skill stops here: a preempted Ending. Nothing happens while the robot holds a piece (the skill
   * goes on until it has set its load down), nor outside Run's Carry. */
  MaybeEnd Checkpoint(const char* where);

  // --- recovery budget (recovery.cpp): the kinds and their caps are the policy registry's
  // (recovery_policies_internal.hpp)
  bool CanRecover(RecoveryKind kind) const;
  /** Takes a recovery of @p kind when CanRecover, logged with @p why. The kind replan goes
   * through RecoverReplan (its look around may end the mission). */
  bool Recover(RecoveryKind kind, const std::string& why);
  /** Logs a recovery of @p kind taken: "recovery (name): @p why". */
  void EmitRecovery(RecoveryKind kind, const std::string& why);
  /** A confirmation step of the normal loop (look after or before acting), on whether or not
   * recovery is: logged as perception "confirm (@p kind's name): @p why". */
  void Confirm(ConfirmKind kind, const std::string& why);
  /** A correction of the normal loop (look and plan again, place from another stance, place
   * again): with recovery on, the recovery @p kind (its budget and cap); with recovery off, taken
   * while @p within_bound (the caller's count against its kReplans, kPlaceCorrections, ...),
   * logged as a note "correction (kind): why" (RecoveryBudget::Correct). */
  bool Correct(RecoveryKind kind, const std::string& why, bool within_bound);
  /** Recover("replan", @p why), then (when taken) a look around to re-perceive before planning
   * again. */
  Result<bool> RecoverReplan(const std::string& why);
  /** Correct("replan", @p why, @p within_bound), then (when taken) a look around to re-perceive
   * before planning again. */
  Result<bool> CorrectReplan(const std::string& why, bool within_bound);
  /** Whether piece @p tag, seen off its target after its release (attempt @p attempt, from 0),
   * is picked up and placed again (Correct "retry_place", kPlaceCorrections). */
  bool PlaceAgain(int attempt, int tag);

  // --- action resolution and motion: behaviours resolved against the design library (resolve.cpp)
  Result<BehaviourStatus> Execute(const BehaviourCommand& cmd, const std::string& behaviour,
                                  const std::string& action);
  Result<const library::Behaviour&> Ensure(const library::ActionRequirement& req,
                                           const library::Environment& env,
                                           const std::string& action);
  Result<const library::Behaviour&> Ensure(const std::string& property, const std::string& env_type,
                                           const std::string& action);
  NavGrid Grid(const map::ElevationMap& m, int ignore_tag = -1) const;
  NavGrid Grid(const map::ElevationMap& m, const std::vector<int>& ignore_tags) const;
  Result<Reach> DriveTo(const Position2& goal, double tol, std::optional<double> yaw,
                        const std::string& action, int ignore_tag = -1);
  bool IsFree(const Position2& p) const;
  bool IsStandable(const Position2& p) const;
  Result<bool> StepOntoFreeGround(const NavGrid& g, const Position2& here, const std::string& what,
                                  const std::string& action);

  // --- belief updates: observe, look around, characterize, working map (perceive.cpp)
  static BeliefOptions BeliefFor(const MissionOptions& o, const MissionSetup& setup);
  void Observe();
  MaybeEnd LookAround(int steps);
  void CorrectFeltDrop();
  map::ElevationMap WorkingMap() const;
  void FeelEdge(bool step_up);
  int Characterize(const std::string& caption, const Position2& goal,
                   const map::ElevationMap* fresh = nullptr,
                   std::optional<double> min_region_area_m2 = std::nullopt);
  static std::int32_t RegionAlongGround(const map::ElevationMap& m, const terrain::RegionMap& r,
                                        const Position2& p, double z, double radius);
  static std::int32_t RegionNear(const terrain::RegionMap& r, const Position2& p, double radius,
                                 std::optional<double> level = std::nullopt);
  map::ElevationMap FreshFrontMap(int frames, bool own_ground);
  MaybeEnd Reperceive(const Position2& goal);
  Result<int> FreshCharacterization(const Position2& goal);
  std::optional<double> FeltNearEdge(const Pose2& axis, double near_edge_m) const;
  std::optional<double> CameraNearEdge(const map::ElevationMap& m, const Pose2& axis,
                                       double lateral_m) const;
  std::optional<CameraAxisBias> CameraBiasAgainst(const map::ElevationMap& m, const Pose2& axis,
                                                  double felt_m,
                                                  std::size_t* lines = nullptr) const;
  map::ElevationMap CorrectedWorkingMap(const map::ElevationMap& corrected) const;

  // --- augmentation planner: structure and feature (augmentation.cpp)
  static double FeatureSize(const std::string& name);
  std::optional<Plan> Choose(int snap_index, const Position2& goal, NoPlan* why);
  std::optional<Plan> ChooseFor(int snap_index, const Position2& goal, std::int32_t target,
                                NoPlan* why);
  std::optional<Pose2> ChooseSite(const Design& d, const Pose2& feature, std::string* why) const;
  bool SiteFor(const Design& d, const std::vector<int>& tags, const Pose2& feature,
               std::string* why) const;
  static std::optional<Pose2> FitDesign(const Design& d, const std::vector<int>& tags,
                                        const std::map<int, Pose2>& poses);
  Result<bool> ChooseAndBuild(int snap, const Position2& goal, NoPlan* why);

  // --- gap measuring: edges, side room, remeasure (gap_edges.cpp)
  std::pair<std::optional<double>, std::optional<double>> GapEdges(
      const CharacterizationSnapshot& s, const Pose2& axis, double lateral_m,
      std::int32_t target) const;
  Pose2 SquareToEdges(const CharacterizationSnapshot& s, Pose2 axis, std::int32_t target) const;
  double GapExtent(const CharacterizationSnapshot& s, const Pose2& axis, std::int32_t target,
                   double sign) const;
  std::optional<std::pair<Pose2, double>> AwayFromSideEdges(const CharacterizationSnapshot& s,
                                                            const Pose2& pose, std::int32_t target,
                                                            const std::string& name);
  std::optional<std::pair<double, double>> MeasureGap(const CharacterizationSnapshot& s,
                                                      const Pose2& axis, std::int32_t target) const;
  Result<std::optional<int>> RemeasureGap(const Plan& plan, int snap, const Position2& goal);
  Pose2 AlongFeltEdge(const Plan& plan);
  Result<std::optional<map::ElevationMap>> LookAtGap(const Pose2& feature, ConfirmKind kind,
                                                     int& count, const std::string& reason,
                                                     const char* drive_label,
                                                     const char* unreached);

  // --- gap measuring: the gap seen again around a released or held bridge (gap_sight.cpp)
  double FreshAlongTolerance(double uncalibrated_m) const;
  Result<std::optional<Pose2>> RelookGap(const Design& d, const Pose2& lies, const Pose2& feature,
                                         double camera_shift_m);
  Result<std::optional<Pose2>> SightGap(const Design& d, const Pose2& feature, double width_m,
                                        double narrowed_m, double camera_shift_m, bool felt);

  // --- gap measuring: front camera recalibration (gap_camera.cpp)
  Result<bool> RecalibrateCamera(int snap, const Position2& goal, const std::string& color);
  int RecalibrateBeforeBuilding(int snap, const Position2& goal, Plan* plan);
  bool FeltAndFreshBeforeBuilding(int snap, const Position2& goal, Plan* plan);
  int ShortCameraBeforeBuilding(int snap, const Position2& goal, const CameraAxisBias& est,
                                Plan* plan);
  Result<std::optional<int>> LearnCameraBias(int snap, const Pose2& gap_pose, double felt);

  // --- assembly executor: pick up and place pieces (assembly_pieces.cpp)
  bool OnRobotsGround(const SeenPiece& p) const;
  bool WithinArmsLift(const SeenPiece& p) const;
  int Available(PieceKind k) const;
  bool AssignPieces(const Design& d, std::vector<int>* tags) const;
  MaybeEnd PickUp(int tag, const std::string& action);
  void ClearUnder(int tag);
  static BehaviourCommand PickUpCmd(int tag);
  Pose2 RetargetAtStance(const Pose2& target, const std::vector<int>& anchors,
                         const std::vector<int>& placed = {},
                         std::optional<Pose2>* drift = nullptr);
  Pose2 ArmBias() const;
  Result<PlaceCheck> PlaceAt(int ref_tag, Pose2 target, Pose2 stance, const std::string& action,
                             const std::vector<int>& carried_tags, double tol_m = kPlaceTol_m,
                             double tol_rad = kPlaceTolRad, Learn learn = Learn::kAlways,
                             std::optional<Pose2> blocked_step = std::nullopt,
                             const std::function<std::optional<std::string>()>& joint = {},
                             const std::vector<int>& anchors = {},
                             const std::function<std::optional<SameLookTarget>()>& seen_target = {},
                             std::optional<int> sight_first = std::nullopt,
                             const std::vector<int>& placed = {});
  std::optional<std::string> JoinedNeighbour(const Design& d, const Pose2& site, std::size_t j,
                                             int tag_j, std::size_t k, int tag,
                                             double since_s) const;
  bool DraggedNeighbour(const Design& d, const Pose2& target, std::size_t j, int tag_j,
                        std::size_t k, int tag);
  Result<PlaceCheck> PlaceJoinedPair(const Design& d, const Pose2& site, std::size_t j,
                                     std::size_t k, const std::vector<int>& tags,
                                     const Pose2& stance, const std::string& kind);
  std::optional<Pose2> TurnedPlaceStance(const Pose2& target, const Pose2& stance,
                                         const NavGrid& g) const;

  // --- assembly executor: joints, lifts, rejoin, replacement (assembly_joints.cpp)
  std::optional<Pose2> AssembledSite(const Design& d, const std::vector<int>& tags) const;
  MaybeEnd RelookPieces(const Design& d, const std::vector<int>& tags);
  std::optional<StandingSubset> PartlyAssembled(const Design& d,
                                                const std::vector<int>& tags) const;
  static int CoveringTag(const Design& d, std::size_t k, const std::vector<int>& tags);
  static std::vector<int> RestsOn(const Design& d);
  static double TopSetBack(const Design& d, const std::vector<int>& tags, const Pose2& axis,
                           const std::map<int, Pose2>& as_built);
  std::optional<Pose2> LayerSeenNow(const Design& d, const Pose2& site, std::size_t j,
                                    const std::vector<std::size_t>& placed,
                                    const std::vector<int>& tags) const;
  static std::optional<std::size_t> PlacedNeighbour(const Design& d, std::size_t k,
                                                    const std::vector<std::size_t>& placed);
  Pose2 AgainstNeighbour(const Design& d, const Pose2& site, std::size_t j, int tag_j,
                         std::size_t k, bool as_designed = false,
                         double spare_m = kMagnetSpare_m) const;
  Result<std::vector<int>> LeftBehind(const std::vector<int>& tags, int near_tag,
                                      const Pose2& frame, const std::map<int, Pose2>& as_built,
                                      std::set<int>& doubted);
  MaybeEnd Rejoin(const Design& d, const std::vector<int>& tags, const std::vector<int>& left,
                  const Pose2& frame, const std::map<int, Pose2>& as_built);
  std::optional<Pose2> FitFresh(const Design& d, const std::vector<int>& tags) const;
  Result<std::optional<Pose2>> ReplaceRamp(const Design& d, const Plan& plan, int near_tag,
                                           int ref_tag, const Pose2& axis,
                                           const Pose2& ref_in_structure, double x_min,
                                           FailureReason why,
                                           std::optional<Position2> felt_step = std::nullopt,
                                           double stopped_above_foot_m = 0.0);
  Result<std::optional<Pose2>> ReplaceBridge(const Design& d, const Plan& plan, int near_tag,
                                             int ref_tag, const Pose2& lies, const Pose2& stopped,
                                             double foot_z);
  /** Confirmation `ramp_at_ledge` (ramp_at_ledge.cpp): the ramp @p d of @p plan, released and
   * lying at @p lies (its design frame), is judged by its bottom layer's tags: riding its ledge,
   * it is set back (lifted by @p near_tag, placed by @p ref_tag) so that its top lies
   * kRampShort_m short of the edge fitted beside it in fresh frames. @returns where it lies
   * after a correction, or nullopt when it was left as it lies. */
  Result<std::optional<Pose2>> ConfirmRampAtLedge(const Design& d, const Plan& plan, int near_tag,
                                                  int ref_tag, Pose2 lies);

  // --- assembly executor: the structure built, carried, placed and used (assembly.cpp)
  MaybeEnd Build(Plan& plan, int snap, const Position2& goal);
  /** Starts @p d's assembly plan for structure @p si: logged (result_.assembly_plans, an event
   * "assembly_plan" started) at its initial state. */
  AssemblyPlanRun StartAssemblyPlan(const Design& d, std::size_t si);
  /** The action @p run is at is done (@p how: confirmed, or found standing): the plan moves on,
   * logged. @pre the action is @p action for piece slot @p k. */
  void AssemblyStepDone(AssemblyPlanRun& run, const Design& d, std::size_t si,
                        const std::string& action, std::size_t k, const std::string& how);

  // --- crossing: climb, cross, back off (crossing.cpp)
  Result<std::optional<double>> ReachFoot(const Pose2& lies, double x_min,
                                          const std::string& action);
  MaybeEnd BackOff(const Pose2& start, double foot_z, const std::string& action);
  MaybeEnd BackOffBridge(const Pose2& start, double foot_z, const library::Behaviour& b,
                         const std::string& action);
  MaybeEnd BackDownRamp(const Pose2& start, double foot_z, const std::string& action);
  MaybeEnd ClimbUnaided(const Plan& plan, int snap);
  bool PastFarEnd(const Design& d, const Pose2& lies, double x_min, double foot_z) const;
  MaybeEnd UseStructure(std::size_t i, const std::optional<std::string>& goal_color);
  Result<bool> UseJoinedWay(const std::string& action,
                            const std::optional<std::string>& goal_color);

  // --- drawer relocalization (drawers.cpp)
  std::vector<Position2> SightLandmark(const Eigen::Vector3d& near);
  std::optional<DrawerSighting> SightDrawers(const Eigen::Vector3d& near);
  Result<std::optional<DrawerSighting>> SightDrawersFacingLabel(const Eigen::Vector3d& near);
  Result<std::optional<DrawerSighting>> SightFarDrawers(const Eigen::Vector3d& near);
  Result<std::optional<Pose2>> RelocalizeLedge(const Pose2& mapped);
  Result<std::optional<Pose2>> RelookLedge(const Pose2& mapped, double height_m);

  // --- skill explore/find (skills/explore.cpp)
  MaybeEnd CircleKnownPieces();
  MaybeEnd ViewPieceBumps(bool all);
  MaybeEnd FindMaterial(bool all = false);
  MaybeEnd Find(const TaskGoal& g);
  std::optional<std::string> HiddenSurfacesUnclimbable();

  // --- skill go_to/visit: zone approach (skills/go_to.cpp)
  MaybeEnd ResightZone(const std::string& color, const Pose2& lies, const Design& d);
  static double ZoneMargin(const SeenLabel& l);
  bool ConfirmZone(const TaskGoal& g, const SeenLabel& l);
  Result<bool> SeeZoneWhole(const std::string& color, const Position2& guess,
                            const std::string& action);
  Result<Reach> ApproachZone(const TaskGoal& g);
  /** What ResolveWay decided: the characterization it made, whether it built (or climbed),
   * and if not, why nothing could be built. */
  struct WayResolution {
    int snap = -1;
    bool built = false;
    NoPlan why;
  };
  Result<WayResolution> ResolveWay(const TaskGoal& g, const Position2& goal,
                                   const std::string& caption, bool stopped);
  MaybeEnd Visit(const TaskGoal& g);

  // --- skill open_drawer (skills/open_drawer.cpp)
  Result<SeenLabel> DrawerLabel(const std::string& action);
  Position2 TowardLabel(const SeenLabel& l) const;
  MaybeEnd ApproachDrawerFront(const std::string& action);
  MaybeEnd OpenDrawerSkill(const std::string& action, const library::ActionRequirement& req,
                           const BoundObject& drawer);
  Result<bool> FeelDrawerFront(const std::string& action);
  void ForgetSwept(const SeenLabel& l, double pull);
  void FillDrawerShadow(const SeenLabel& l, const Position2& dir);

  // --- skill climb_onto (skills/climb_onto.cpp)
  MaybeEnd ClimbOnto(const std::string& action, const library::ActionRequirement& req,
                     const BoundObject& drawer);
  int LedgeFeaturesToGoal(const CharacterizationSnapshot& s) const;
  Result<int> SecondLook(const SeenLabel& l, const Position2& dir, int round, Position2* goal,
                         std::optional<double> min_region_area_m2 = std::nullopt);

  // --- skill inspect (skills/inspect.cpp)
  MaybeEnd Inspect(const std::string& action, const library::ActionRequirement& req,
                   const BoundObject& drawer);

  // --- state
  /** What Run carries while a skill runs: the controller, the action and the inputs it was
   * asked for under (and the last inputs a checkpoint saw). */
  struct Carried {
    const synth::StrategyStepper* stepper = nullptr;
    std::string action;
    synth::Assignment stepped_on;
    synth::Assignment last_seen;
  };
  std::optional<Carried> carried_;
  RobotInterface& robot_;
  SensorInterface& sensors_;
  const MissionSetup& setup_;
  const MissionOptions& options_;
  MissionResult& result_;
  Belief belief_;
  RecoveryBudget budget_;  ///< the recoveries taken (result_.recoveries), each kind capped
  std::vector<std::uint8_t> felt_;
  std::string configuration_;
  int modules_ = 3;
  std::set<std::string> done_;
  std::deque<Design> designs_;    ///< the structures considered (Plan::design points here)
  std::set<std::string> viewed_;  ///< the zones (by colour) re-estimated from their viewpoint
  std::map<int, double> opened_;  ///< drawer (from the floor) -> how far it was pulled, m
  bool inspected_ = false;
  int explored_for_material_ = 0;        ///< Visit's explorations for unseen pieces
  std::vector<Position2> viewed_bumps_;  ///< ViewPieceBumps: bumps looked at (once each)
  /** The last characterization of Visit put the robot and the goal in one region */
  bool goal_in_robots_region_ = false;
  int same_region_approaches_ = 0;         ///< approaches again for that, before re-perceiving
  std::optional<std::string> goal_color_;  ///< the zone Visit goes to while it builds
  std::vector<Pose2> felt_drops_;          ///< the estimate where each drive stopped at a drop
  /// the last felt drop while the robot still stands there (only turned since): felt_drops_'s index
  std::optional<std::size_t> felt_standing_;
  int remeasured_ = 0;                   ///< gaps measured again before building
  std::vector<UnbridgedGap> unbridged_;  ///< filled by Choose
  int relooked_gap_ = 0;                 ///< relook_gap recoveries so far
  int sighted_gap_ = 0;                  ///< sight_gap recoveries so far
  int ramp_at_ledge_ = 0;                ///< ramp_at_ledge re-placements so far
  /** The drift far_label measured (since the reference sighting ledge_ref_), by which it moved
   * the map; later relocalizations look for the drawers where it put them. */
  std::optional<Pose2> far_drift_;
  std::optional<map::ElevationMap> gap_look_;  ///< remeasure_gap's fresh map, this choice
  std::optional<double> camera_bias_m_;  ///< the front camera's bias along its axis, as learnt
  bool camera_agrees_ = false;  ///< the fresh look put the near edge within 1.5 cm of the felt one
  double fresh_wider_m_ = 0.0;  ///< while re-choosing: the widest gap measured on the fresh map
  std::optional<double> min_gap_m_;         ///< while re-choosing: the gap's width measured before
  std::optional<Position2> drawer_normal_;  ///< unit, from the robot into the drawers' front
  /** The label as sighted from kDrawerView_m before the drawer being opened is approached, in
   * the estimate's frame then; cleared once it is open. */
  std::optional<Position2> approach_label_;
  std::optional<Position2> normal_at_ref_;  ///< drawer_normal_ as at the sighting ledge_ref_
  /** The drawers' label where the map that located a ledge put it (world, estimate): a landmark
   * fixed in the world by which a drift of the estimate since then shows (Experiment I). */
  std::optional<Eigen::Vector3d> ledge_landmark_;
  /** The drawers as seen from kDrawerView_m when the ledge was mapped (Experiment I). */
  std::optional<DrawerSighting> ledge_ref_;
  /** While climb_onto chooses: the drawers' normal, along which its ledge is climbed. */
  std::optional<double> climb_yaw_;
  /** The label where the last relocalization saw it (the current estimate's frame). */
  std::optional<Position2> relocalized_label_;
  double ledge_pull_ = 0;  ///< how far the drawer whose ledge is climbed was pulled out, m
  double ramp_short_m_ = kRampShort_m;   ///< how far short of its ledge a ramp's top is set
  std::optional<Pose2> ramp_ledge_;      ///< the ledge the carried ramp was last set against
  bool felt_ledge_ = false;              ///< the ramp was set back by a felt step (felt_ledge)
  double ramp_longer_ = 0;               ///< the carried ramp as built beyond its design, m
  int confirm_zone_ = 0;                 ///< confirm_zone recoveries so far
  int zone_whole_views_ = 0;             ///< see_zone_whole stances tried so far
  std::vector<PlacedStructure> placed_;  ///< Build's structures, as belief_.links()
  bool crossed_bridge_ = false;          ///< a bridge was crossed (straight_to_zone's trigger)
  int second_looks_ = 0;                 ///< second looks at an open drawer so far
  std::optional<EarlierLedge> earlier_ledge_;
  double look_sense_ = 1.0;  ///< direction of the next look-around (alternates)
  Pose2 place_bias_;         ///< the arm's placement error in the target's frame, as observed
  Pose2 last_command_;
  int bias_samples_ = 0;
};

}  // namespace rampart::planner::internal
