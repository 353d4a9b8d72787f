#include "rampart/planner/mission.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <set>
#include <string_view>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/common/units.hpp"
#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "rampart/planner/crossing.hpp"
#include "rampart/planner/gap_perception.hpp"
#include "rampart/planner/relocalize.hpp"
#include "rampart/synth/synthesis.hpp"

namespace rampart::planner {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kCannotComplete:
      return "cannot be completed";
    case Outcome::kFailed:
      return "failed";
  }
  return "?";
}

TaskController SynthesizeTask(const task::CompiledTask& task) {
  TaskController c;
  c.spec = task.spec;
  synth::SynthesisOptions opt;
  opt.semantics = synth::InitSemantics::kRobotics;  // LTLMoP's --sysInitRoboticsSemantics
  synth::SynthesisResult r = synth::Synthesize(c.spec, opt);
  c.realizable = r.realizable;
  if (r.realizable) {
    c.strategy = std::move(r.strategy);
  } else {
    c.explanation = synth::Explain(c.spec, opt, 10.0).text;
  }
  return c;
}

MissionSetup LoadMissionSetup(const std::filesystem::path& task_file, const YAML::Node& bindings,
                              const std::string& scenario_source, library::DesignLibrary library) {
  MissionSetup setup;
  task::CompileOptions o;
  const std::string text = ReadFileToString(task_file);
  o.impossible_actions = library.ImpossibleActions(task::DeclaredActions(text, task_file.string()));
  setup.task = task::CompileTask(text, task_file.string(), o);
  setup.bindings = ParseBindings(bindings, scenario_source, setup.task);
  setup.templates = characterize::LoadShippedTemplates();
  setup.structures = library::StructureLibrary::LoadShipped(library.pieces());
  setup.library = std::move(library);
  return setup;
}

namespace {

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
  std::vector<Piece> pieces;  ///< in the library's assembly order
  int Count(PieceKind k) const {
    int n = 0;
    for (const Piece& p : pieces) n += p.kind == k ? 1 : 0;
    return n;
  }
};

Design FromLibrary(const library::Structure& st, bool generated) {
  Design d;
  d.name = st.name;
  d.kind = st.kind == library::StructureKind::kBridge ? "bridge" : "ramp";
  d.length_m = st.length_m;
  d.incline_deg = st.incline_rad * 180.0 / kPi;
  d.use_action = st.placement.traverse_action;
  d.generated = generated;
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
std::string ActionNoun(PieceKind k) { return k == PieceKind::kWedge ? "Wedge" : "Block"; }

library::ActionRequirement Requirement(const std::string& property) {
  library::ActionRequirement r;
  r.action = property;
  r.properties = {property};
  return r;
}

library::Environment Env(const std::string& type, const std::string& parameter = {},
                         double value = 0) {
  library::Environment e;
  e.type = library::Value::Word(type);
  if (!parameter.empty()) e.parameters[parameter] = library::Value::Number(value);
  return e;
}

/** A Boolean formula's value on @p a (current values; tasks have Boolean variables only). */
bool Evaluate(const synth::Formula& f, const synth::Specification& spec,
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

constexpr double kStance_m = 0.30;  // the arm works on targets this far ahead (reach 0.035-0.445)
// "visit ZONE" is done when the robot's centre is inside the zone's perceived extent shrunk by this
// on every side (at most a quarter of the extent's smaller side, so a small zone has an inside)
constexpr double kInZoneMargin_m = 0.03;
constexpr double kZoneViewpoint_m = 0.8;
/** straight_to_zone: a zone nearer than this is not seen again from where the robot stands (the
 * front camera's minimum range), and it must lie this near the robot's level (on its table). */
constexpr double kZoneBlind_m = 0.6;
constexpr double kZoneLevel_m = 0.03;
// confirm_zone: at most this many zones taken from the downward camera a mission
constexpr int kConfirmZoneViews = 2;
// confirm_zone: the weight of a downward sighting in the zone's extent (SeenLabel::extent_weight):
// 1/sigma^2 with sigma 2 mm, the camera looking straight down from 0.47 m (its 40 cm stem on the
// 7 cm sensor body) at 1.6 mm a pixel
constexpr double kDownZoneWeight = 1.0 / (0.002 * 0.002);
// resight_zone tries at most this many viewpoints before crossing
constexpr std::size_t kZoneResightViews = 3;
// the arm opens a drawer whose front is 2.5-17 cm ahead of the robot's pose (sensor module front)
constexpr double kDrawerReach_m = 0.11;  // re-estimate a far zone from this far (min range 0.6 m)
// recovery feel_front: the robot edges at most this far ahead to meet a drawer front not in reach
constexpr double kFeelFront_m = 0.20;
constexpr double kPlaceTol_m = 0.03;   // a placed piece farther than this from its target is redone
constexpr double kPlaceTolRad = 0.21;  // 12 degrees
constexpr double kJoinTol_m = 0.020;  // a piece of a structure must abut its neighbour this closely
constexpr double kJoinTolRad = 0.14;  // 8 degrees
constexpr double kRampBackOff_m = 0.01;  // a ramp refused by its ledge is set this much back
constexpr double kLooseTol_m = 0.05;     // against a neighbour that could not be seen
// accept_joint: a piece seen this close to flush against its seen neighbour was joined by the
// magnets (their pull reaches 2 cm; each of the two sightings errs by up to 2 cm)
constexpr double kJointSeenTol_m = 0.04;
constexpr double kFeltFront_m = 0.05;     // a drive stopped at a drop: the edge this far ahead
constexpr double kMagnetSpare_m = 0.003;  // a piece is sent this far off flush (magnets close it)
constexpr double kLedgeRoom_m = 0.25;     // a platform's top must continue this far beside the ramp
constexpr double kLedgeView_m = 0.90;     // a platform's ledge is looked at again from this far
constexpr int kLedgeViewFrames = 6;       // fresh frames fused for that look
constexpr double kLedgeRelookMax_m =
    0.12;                            // a fresh edge farther than this from the map's is not taken
constexpr double kGapView_m = 0.80;  // a gap is looked at again from this far before its middle
constexpr int kGapViewFrames = 6;    // fresh frames fused for that look
constexpr double kGapRemeasureTol_m = 0.02;
// a front camera mounted off along its axis (up to 5 cm as the simulator's per-run fault
// models it) reads a gap's far edge off by as much: recalibrate_camera re-measures a gap wider
// than the pieces serve only when they serve one this much narrower
constexpr double kCameraDoubt_m = 0.08;
// recalibrate_camera before building: a bridge that would rest less than this beyond the
// library's minimum support on each side of the gap as measured is at its limit, where a camera
// mounted long (a gap read up to 5 cm wide) sets it half that too far
constexpr double kTightSupport_m = 0.01;
// relook_gap: a released bridge is off the gap seen again when turned this much from its normal
// (the arm sets a bridge 5-6 deg off its target, and a 3 deg mounting yaw of the front camera
// turns the gap it sees by as much: seed 22 measured 8 deg and crossed) or its middle is
// this far from the gap's along it (the camera's 5 cm mounting error along its axis moves the
// gap it sees by as much, the pieces' tags, on the other camera, not)
constexpr double kRelookGapTurn = 10.0 * kPi / 180.0;
constexpr double kRelookGapAlong_m = 0.065;
// sight_gap: the gap seen again before the release, holding the bridge, moves the target only
// when it is turned or shifted along its axis this much from the mapped one (less is the fit's
// noise)
constexpr double kSightGapTurn = 5.0 * kPi / 180.0;
constexpr double kSightGapAlong_m = 0.065;
// sight_gap: a fit this much wider or narrower than the gap mapped, or its middle this far from
// the target, is another edge (a table's far end), not the gap
constexpr double kSightGapWidth_m = 0.06;
constexpr double kSightGapFar_m = 0.20;
// sight_gap: a gap seen this much narrower than the working map measured it
constexpr double kSightGapNarrower_m = 0.04;
constexpr double kSightGapRms_m = 0.015;
constexpr double kSightGapDisagree = 5.0 * kPi / 180.0;
constexpr double kGapSideSearch_m = 0.50;  // gap_side_room: how far beside the axis it looks
// look_behind: at most this many looks (a mission) at a lifted structure's piece whose joint is
// in doubt, from its tag's side; a piece seen this near where it lay (and nearer than where the
// lift carried it) stayed behind
constexpr int kLookBehinds = 2;
constexpr double kMagnetPullRad = 10.0 * kPi / 180.0;  // magnets square a piece this far turned
constexpr double kLookBehind_m = 0.06;
constexpr double kGapDoubt_m = 0.06;  // looks that disagree: the gap may be this much wider  // the
                                      // fresh look decides when wider by more
constexpr double kRunUp_m = 0.20;     // a crossing or climb starts this far before the near end
// where else it may start when that start is out of reach (recovery: alternative_stance)
constexpr std::array<double, 3> kAlternativeRunUps_m = {0.26, 0.32, 0.14};
// pieces already standing as a design's (paper §V-A: the ramp fetched assembled) agree with it
// this closely: the pieces are seen in frames minutes apart, between which the pose estimate
// drifts by 2-4 cm (Experiment I: 3.0-4.2 cm between the ramp's two wedges in 5 of 20 seeds),
// while a piece truly a slot away is 8 cm off
constexpr double kAssembledTol_m = 0.05;
/** Recovery `relook_pieces`: the pieces of a structure that does not stand as designed on the
 * map are looked at again from this far before their centre (m; the downward camera's footprint
 * is 1 m x 0.75 m in front of the module). */
constexpr double kRelook_m = 0.45;
constexpr double kAssembledTolRad = 0.26;  // 15 degrees
constexpr double kDrawerView_m = 1.0;  // the drawers are looked at from this far (depth >= 0.6 m)
constexpr double kMaxDrift_m = 0.45;   // a label seen farther than this from the map's is another
constexpr double kMaxDriftRad = 0.40;  // ... and fronts turned more than 23 degrees, others
/** Recovery `turned_fronts`: the fronts, fitted around the label within kMaxDrift_m, are the
 * drawers' up to this turn from their reference sighting (45 degrees). */
constexpr double kMaxTurnedFrontsRad = 0.785;
/** Recovery `far_label`: the drawers' label is looked for up to this far from the map's (m),
 * turning in place by these (rad, about the heading), and its fronts accepted up to this turn
 * from their reference sighting (50 degrees). */
constexpr double kFarLabel_m = 1.0;
constexpr double kFarLabelYaws[] = {0.0, 0.45, -0.45, 0.9, -0.9};
constexpr double kFarLabelTurnRad = 0.87;
constexpr double kRampShort_m = 0.015;  // a ramp's top is set this far short of its ledge
/** A climb stopped by a step: the face the wheels met is this far ahead of the pose (the sensor
 * module's front half-length 3.5 cm, the 1.5 cm the wheels span ahead of it, the 0.5 cm probe and
 * about a tick of travel; Experiment I seed 21: stopped at x 1.415 facing the drawer at 1.48). */
constexpr double kStepFront_m = 0.06;
constexpr double kMaxRampShort_m = 0.15;           // felt_ledge: a ramp's top never further back
constexpr double kBlockSide_m = 0.08;              // a block's side (paper: 80 mm cubes)
constexpr double kSecondLook_m[2] = {1.25, 1.45};  // the drawer looked at again from these
/** Recovery `relook_drawer`: the smallest region its fresh map keeps (m^2). An open drawer's top
 * is 0.25 m x 0.45 m: the slope's baseline and the footprint's erosion (terrain::SegmentRegions)
 * take 5 of its 12-13 cells from each end, leaving 2-3 x 12-16 cells, 0.0096-0.019 m^2, on both
 * sides of the terrain's default 0.01 m^2 by the grid's phase alone (seeds 48, 125: 24 cells). */
constexpr double kDrawerRegionArea_m2 = 0.005;

/** The drawers (Experiment I) as seen in fresh frames: the label and their fronts' normal. */
struct DrawerSighting {
  Position2 label;         ///< world, estimate
  double front_yaw = 0.0;  ///< the fronts' normal, from the viewer into them
  Position2 front_point;   ///< a point on the fronts' line (the label projected onto it)
};

/** Ends the mission from deep inside the executor. */
struct MissionEnd {
  Outcome outcome;
  std::string reason;
  std::string category;
};

const char* CategoryOfFailure(FailureReason r) {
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

class Executor {
 public:
  Executor(RobotInterface& robot, SensorInterface& sensors, const MissionSetup& setup,
           const MissionOptions& options, MissionResult& result)
      : robot_(robot),
        sensors_(sensors),
        setup_(setup),
        options_(options),
        result_(result),
        belief_(robot.EstimatedPose().pose, setup.known_tags, BeliefFor(options)) {
    felt_.assign(belief_.map().num_cells(), 0);
    configuration_ = robot.State().configuration;
    modules_ = robot.State().module_count;
  }

  void Run();
  const Belief& belief() const { return belief_; }

 private:
  // --- logging ---------------------------------------------------------------------------------
  void Emit(std::string kind, std::string summary, std::string name = {}, std::string status = {},
            std::string detail = {}, int state = -1) {
    MissionEvent e{robot_.Now(),
                   std::move(kind),
                   std::move(summary),
                   std::move(name),
                   std::move(status),
                   std::move(detail),
                   state,
                   -1,
                   -1,
                   {}};
    EmitEvent(std::move(e));
  }
  void EmitEvent(MissionEvent e) {
    if (options_.on_event) options_.on_event(e);
    result_.events.push_back(std::move(e));
  }
  [[noreturn]] void End(Outcome o, std::string reason, std::string category = {}) {
    throw MissionEnd{o, std::move(reason), std::move(category)};
  }
  void CheckTime() {
    if (robot_.Now() >= options_.time_limit_s) {
      End(Outcome::kFailed, fmt::format("time limit of {:.0f} s reached", options_.time_limit_s),
          "navigation");
    }
  }
  /** Whether a recovery of @p kind would be accepted now (recovery on, under its cap), without
   * taking it: a recovery that only acts through another (felt_ledge through replace_ramp) is
   * logged only when that one will act. */
  bool CanRecover(const std::string& kind) const {
    if (!options_.recovery) return false;
    const auto it = result_.recoveries.find(kind);
    return it == result_.recoveries.end() || it->second < options_.max_retries * 4;
  }
  bool Recover(const std::string& kind, const std::string& why) {
    if (!CanRecover(kind)) return false;
    int& n = result_.recoveries[kind];
    ++n;
    Emit("recovery", fmt::format("recovery ({}): {}", kind, why), kind);
    if (kind == "replan") LookAround(6);  // re-perceive before planning again
    return true;
  }

  // --- robot -----------------------------------------------------------------------------------
  BehaviourStatus Execute(const BehaviourCommand& cmd, const std::string& behaviour,
                          const std::string& action) {
    CheckTime();
    // the robot leaves where it felt the last drop (felt_edge_corrected)
    if (!std::holds_alternative<TurnInPlace>(cmd)) felt_standing_.reset();
    Emit("behaviour", fmt::format("{} ({}) in {}", behaviour, CommandName(cmd), configuration_),
         behaviour, "started", action);
    robot_.Start(cmd);
    BehaviourStatus st = robot_.Poll();
    double next_tick = robot_.Now();
    while (st.running()) {
      robot_.WaitFor(0.05);
      st = robot_.Poll();
      if (robot_.Now() >= next_tick) {
        belief_.MarkFootprint(robot_.EstimatedPose());
        if (options_.on_tick) options_.on_tick(robot_.Now());
        next_tick = robot_.Now() + 0.25;
      }
    }
    belief_.MarkFootprint(robot_.EstimatedPose());
    if (options_.on_tick) options_.on_tick(robot_.Now());
    if (st.succeeded()) {
      Emit("behaviour", fmt::format("{} done", behaviour), behaviour, "completed", action);
    } else {
      Emit("behaviour",
           fmt::format("{} failed: {} ({})", behaviour, FailureReasonName(st.failure), st.message),
           behaviour, "failed", st.message);
      if (st.failure == FailureReason::kTimeLimit) {
        End(Outcome::kFailed, fmt::format("time limit of {:.0f} s reached", options_.time_limit_s),
            "navigation");
      }
      if (st.failure == FailureReason::kFell || st.failure == FailureReason::kStructureCollapsed) {
        End(Outcome::kFailed, fmt::format("the robot fell: {}", st.message), "hardware");
      }
    }
    return st;
  }

  /** Makes sure the robot is in a configuration with a behaviour satisfying @p req in @p env
   * (paper §III-C, library::DesignLibrary::Resolve: a behaviour of the current configuration, else
   * the cheapest chain of reconfigurations); none → "cannot be completed" with the library's
   * reason. */
  const library::Behaviour& Ensure(const library::ActionRequirement& req,
                                   const library::Environment& env, const std::string& action) {
    const library::Resolution r = setup_.library.Resolve(configuration_, req, env);
    if (r.kind == library::Resolution::Kind::kBehaviour) return *r.behaviour;
    if (r.kind == library::Resolution::Kind::kReconfigure) {
      for (const library::Reconfiguration* step : r.path) {
        Emit("reconfiguration",
             fmt::format("reconfigure {} -> {}: {} needs {} ({})", configuration_, step->to, action,
                         r.behaviour->name, r.behaviour->configuration),
             step->to, "started", configuration_);
        for (int attempt = 0;; ++attempt) {
          const BehaviourStatus st = Execute(Reconfigure{step->to}, "reconfigure", action);
          if (st.succeeded()) break;
          if (!Recover("retry_reconfigure", st.message) || attempt > options_.max_retries) {
            End(Outcome::kFailed,
                fmt::format("reconfiguration to {} failed: {}", step->to, st.message),
                CategoryOfFailure(st.failure));
          }
        }
        result_.reconfigurations.push_back(configuration_ + "->" + step->to);
        Emit("reconfiguration", fmt::format("now {}", step->to), step->to, "completed",
             configuration_);
        configuration_ = step->to;
      }
      return *r.behaviour;
    }
    End(Outcome::kCannotComplete, fmt::format("no behaviour for action {} in environment {}: {}",
                                              action, env.ToString(), r.reason));
  }
  const library::Behaviour& Ensure(const std::string& property, const std::string& env_type,
                                   const std::string& action) {
    return Ensure(Requirement(property), Env(env_type), action);
  }

  // --- perception ------------------------------------------------------------------------------
  /** The belief's settings: the registration check is recovery (never on without it; on with
   * it only when MissionOptions::belief asks: with recovery alone it rejected frames of a world
   * that changed as a structure was built, and taller-ledge then failed). */
  static BeliefOptions BeliefFor(const MissionOptions& o) {
    BeliefOptions b = o.belief;
    b.check_registration = b.check_registration && o.recovery;
    return b;
  }

  void Observe() {
    const int rejected = belief_.rejected_frames();
    belief_.Observe(sensors_, robot_.EstimatedPose());
    if (belief_.rejected_frames() > rejected) {
      ++result_.recoveries["reject_frame"];
      const FrameAgreement& a = belief_.last_agreement();
      Emit("recovery",
           fmt::format("recovery (reject_frame): a frame disagrees with the map in {} of {} "
                       "cells ({:.0f} %): not fused",
                       a.disagree, a.overlap, 100 * a.Share()),
           "reject_frame");
    }
  }

  /** Turns a full circle in @p steps, observing at each. Successive look-arounds turn in
   * alternate directions: a turn's scale error (a per-run odometry error) then cancels instead of
   * adding up over many circles where no tag corrects the heading. */
  void LookAround(int steps) {
    const double yaw0 = robot_.EstimatedPose().pose.yaw();
    const double sense = look_sense_;
    look_sense_ = -look_sense_;
    Ensure("drive", "flat", "look around");
    for (int k = 0; k < steps; ++k) {
      Observe();
      const BehaviourStatus st =
          Execute(TurnInPlace{yaw0 + sense * 2 * kPi * (k + 1) / steps}, "turn", "look around");
      if (!st.succeeded() && !Recover("retry_turn", st.message)) {
        End(Outcome::kFailed, "could not turn to look around: " + st.message,
            CategoryOfFailure(st.failure));
      }
    }
    Observe();
    CorrectFeltDrop();
    Emit("perception",
         fmt::format("looked around: {} map cells known, {} pieces seen", belief_.KnownCells(),
                     belief_.pieces().size()),
         "map_fused");
  }

  /** Recovery (`felt_edge_corrected`): a look-around where the robot stopped at a drop, turning in
   * place only, corrected the estimate's position by 2-15 cm along its heading (a tag came into
   * view): the drop was felt where the robot truly stood, so the felt edge moves with the estimate
   * (CorrectedFeltDrop, crossing.hpp). Seed 150 of Experiment II: a wheel slip unseen by
   * odometry 4 s before the stop left the estimate 6 cm off; the felt near edge, 5 cm short,
   * outweighed the camera's (1 cm off) and the bridge was set 5 cm short: its far half fell into
   * the gap at the release. Once per felt drop (the next look-around there finds the estimate
   * as corrected). */
  void CorrectFeltDrop() {
    if (!felt_standing_) return;
    const std::size_t i = *felt_standing_;
    felt_standing_.reset();
    const Pose2 was = felt_drops_[i];
    const Position2 now = robot_.EstimatedPose().pose.translation();
    const std::optional<Pose2> moved = CorrectedFeltDrop(was, now);
    if (!moved ||
        !Recover("felt_edge_corrected",
                 fmt::format("the estimate moved {:.3f} m while the robot looked around where it "
                             "felt a drop at {:.2f}, {:.2f} (a tag corrected it): the felt edge "
                             "moves with it to {:.2f}, {:.2f}",
                             (now - was.translation()).norm(), was.x(), was.y(), moved->x(),
                             moved->y())))
      return;
    felt_drops_[i] = *moved;
  }

  map::ElevationMap WorkingMap() const {
    map::ElevationMap m = belief_.map();
    ForgetFeltDrops(m, felt_);
    return Inpaint(m, options_.navigation.inpaint_radius_m, options_.navigation.inpaint_flatness_m);
  }

  NavGrid Grid(const map::ElevationMap& m, int ignore_tag = -1) const {
    return Grid(m, std::vector<int>{ignore_tag});
  }
  NavGrid Grid(const map::ElevationMap& m, const std::vector<int>& ignore_tags) const {
    std::vector<std::uint8_t> blocked = felt_;
    // seen pieces are obstacles
    for (const auto& [tag, p] : belief_.pieces()) {
      // a placed structure is terrain now: the map has its heights (level checks block it)
      if (p.carried || p.used ||
          std::find(ignore_tags.begin(), ignore_tags.end(), tag) != ignore_tags.end())
        continue;
      const map::Index c = m.UncheckedIndexAt(p.pose.translation());
      const int r = static_cast<int>(std::ceil(0.06 / m.resolution()));
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const map::Index i(c.x() + dx, c.y() + dy);
          if (!m.IsInside(i) || dx * dx + dy * dy > r * r) continue;
          blocked[m.LinearIndex(i.x(), i.y())] = 1;
        }
      }
    }
    return BuildNavGrid(m, robot_.EstimatedPose().z_m, blocked, options_.navigation);
  }

  void FeelEdge(bool step_up) {
    // the robot stopped at an edge or a step: the cells just ahead are not driveable
    const Pose2 p = robot_.EstimatedPose().pose;
    const map::ElevationMap& m = belief_.map();
    for (double ax = 0.05; ax <= 0.13; ax += 0.01) {
      for (double ay = -0.10; ay <= 0.10; ay += 0.01) {
        const auto i = m.IndexAt(p * Position2(ax, ay));
        if (i) felt_[m.LinearIndex(i->x(), i->y())] = step_up ? 2 : 1;
      }
    }
    if (!step_up) {
      felt_drops_.push_back(p);
      felt_standing_ = felt_drops_.size() - 1;
    }
    Emit("perception", "felt an edge ahead: marked it not driveable", "detected");
  }

  enum class Reach { kArrived, kNoPath, kStopped };

  /** Drives to within @p tol of @p goal (then turns to @p yaw if given). */
  Reach DriveTo(const Position2& goal, double tol, std::optional<double> yaw,
                const std::string& action, int ignore_tag = -1) {
    for (int attempt = 0; attempt < 6; ++attempt) {
      const PoseEstimate est = robot_.EstimatedPose();
      if ((est.pose.translation() - goal).norm() <= tol) {
        if (yaw && std::abs(AngleDifference(*yaw, est.pose.yaw())) > 0.03) {
          Ensure("drive", "flat", action);
          const BehaviourStatus st = Execute(TurnInPlace{*yaw}, "turn", action);
          if (!st.succeeded()) {
            if (!Recover("retry_turn", st.message)) {
              End(Outcome::kFailed, "turn failed: " + st.message, CategoryOfFailure(st.failure));
            }
            continue;
          }
        }
        return Reach::kArrived;
      }
      const map::ElevationMap m = WorkingMap();
      const NavGrid g = Grid(m, ignore_tag);
      const auto path = PlanPath(g, est.pose.translation(), goal, std::max(0.02, tol * 0.8),
                                 options_.navigation.unknown_cost);
      if (!path) return Reach::kNoPath;
      const library::Behaviour& b = Ensure("drive", "flat", action);
      DriveAlongPath cmd;
      cmd.waypoints = *path;
      cmd.final_yaw_rad = yaw;
      const BehaviourStatus st = Execute(cmd, b.name, action);
      if (st.succeeded()) continue;
      if (st.failure == FailureReason::kDropAhead || st.failure == FailureReason::kBlockedByLedge ||
          st.failure == FailureReason::kTooSteep) {
        FeelEdge(st.failure != FailureReason::kDropAhead);
        Observe();
        return Reach::kStopped;
      }
      if (!Recover("replan",
                   fmt::format("drive failed ({}); re-plan from the new estimate", st.message))) {
        End(Outcome::kFailed, "drive failed: " + st.message, CategoryOfFailure(st.failure));
      }
      Observe();
    }
    return Reach::kNoPath;
  }

  // --- characterization ------------------------------------------------------------------------
  /** Characterizes the working map (or @p fresh, a map of fresh frames) for @p goal; regions
   * smaller than @p min_region_area_m2 (the terrain default: 0.01 m^2) are dropped. @returns the
   * snapshot's index. */
  int Characterize(const std::string& caption, const Position2& goal,
                   const map::ElevationMap* fresh = nullptr,
                   std::optional<double> min_region_area_m2 = std::nullopt) {
    CharacterizationSnapshot snap;
    snap.t_s = robot_.Now();
    snap.caption = caption;
    if (fresh) {
      snap.map = *fresh;
      ForgetFeltDrops(snap.map, felt_);
      snap.map = Inpaint(snap.map, options_.navigation.inpaint_radius_m,
                         options_.navigation.inpaint_flatness_m);
    } else {
      snap.map = WorkingMap();
    }
    terrain::RobotCapability cap;
    if (min_region_area_m2) cap.min_region_area_m2 = *min_region_area_m2;
    snap.regions = terrain::SegmentRegions(snap.map, cap);
    if (!snap.regions.regions.empty()) {
      snap.result =
          characterize::Characterize(snap.map, snap.regions, setup_.templates, options_.search);
    }
    snap.robot_region = RegionNear(snap.regions, robot_.EstimatedPose().pose.translation(), 0.08);
    if (snap.robot_region == terrain::kNoRegion) {
      // the floor right around the robot is nearer than the camera's minimum range (a raised
      // camera sees it from further still): the nearest region level with the robot's ground
      // the region the ground under the robot leads to (its trail, level with it), not merely
      // the nearest: at a gap's edge the far table is nearer than the robot's own table's
      // region, which starts where the camera's minimum range let it see
      snap.robot_region =
          RegionAlongGround(snap.map, snap.regions, robot_.EstimatedPose().pose.translation(),
                            robot_.EstimatedPose().z_m, 0.9);
    }
    if (snap.robot_region == terrain::kNoRegion) {
      snap.robot_region = RegionNear(snap.regions, robot_.EstimatedPose().pose.translation(), 0.9,
                                     robot_.EstimatedPose().z_m);
    }
    snap.goal_region = RegionNear(snap.regions, goal, 0.15);
    // a map of a few fresh frames holds the far side only where their rays met it densely
    if (fresh && snap.goal_region == terrain::kNoRegion)
      snap.goal_region = RegionNear(snap.regions, goal, 0.45);
    Emit("perception",
         fmt::format("characterized the map: {} regions, {} features ({} groups); robot in "
                     "region {}, goal in region {}",
                     snap.regions.regions.size(), snap.result.features.size(),
                     snap.result.groups.size(), snap.robot_region, snap.goal_region),
         "characterized");
    result_.characterizations.push_back(std::move(snap));
    return static_cast<int>(result_.characterizations.size()) - 1;
  }

  /** The first region reached from @p p over known cells of @p m level with @p z (within 3 cm),
   * breadth first, within @p radius; kNoRegion if none. */
  static std::int32_t RegionAlongGround(const map::ElevationMap& m, const terrain::RegionMap& r,
                                        const Position2& p, double z, double radius) {
    const auto start = m.IndexAt(p);
    if (!start) return terrain::kNoRegion;
    const int n = static_cast<int>(std::ceil(radius / m.resolution()));
    std::vector<std::uint8_t> seen(m.num_cells(), 0);
    std::deque<map::Index> open{*start};
    seen[m.LinearIndex(start->x(), start->y())] = 1;
    while (!open.empty()) {
      const map::Index c = open.front();
      open.pop_front();
      const std::int32_t id = r.RegionAt(c.x(), c.y());
      if (id != terrain::kNoRegion && std::abs(r.regions[id].height_m - z) <= 0.03) return id;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const map::Index q(c.x() + dx, c.y() + dy);
        if (!m.IsInside(q) || std::abs(q.x() - start->x()) > n || std::abs(q.y() - start->y()) > n)
          continue;
        const std::size_t i = m.LinearIndex(q.x(), q.y());
        if (seen[i] || !std::isfinite(m.at(q)) || std::abs(m.at(q) - z) > 0.03) continue;
        seen[i] = 1;
        open.push_back(q);
      }
    }
    return terrain::kNoRegion;
  }

  /** The region nearest @p p within @p radius; with @p level, only regions whose height is
   * within 3 cm of it. */
  static std::int32_t RegionNear(const terrain::RegionMap& r, const Position2& p, double radius,
                                 std::optional<double> level = std::nullopt) {
    std::int32_t best = terrain::kNoRegion;
    double best_d = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(std::ceil(radius / r.resolution_m));
    const int cx = static_cast<int>(std::floor((p.x() - r.origin_m.x()) / r.resolution_m));
    const int cy = static_cast<int>(std::floor((p.y() - r.origin_m.y()) / r.resolution_m));
    for (int dy = -n; dy <= n; ++dy) {
      for (int dx = -n; dx <= n; ++dx) {
        const std::int32_t id = r.RegionAt(cx + dx, cy + dy);
        if (id == terrain::kNoRegion) continue;
        if (level && std::abs(r.regions[id].height_m - *level) > 0.03) continue;
        const double d = std::hypot(dx, dy);
        if (d < best_d) {
          best_d = d;
          best = id;
        }
      }
    }
    return best;
  }

  /** Size of the environment a feature stands for: the template's nominal size, from its name
   * ("gap-160": 0.160 m), else the middle of its structure's range. */
  static double FeatureSize(const std::string& name) {
    const auto dash = name.rfind('-');
    if (dash == std::string::npos) return 0;
    try {
      return std::stod(name.substr(dash + 1)) / 1000.0;
    } catch (const std::exception&) {
      return 0;
    }
  }

  // --- augmentation ----------------------------------------------------------------------------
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

  /** Chooses feature and structure (paper §III-C: by the augmentation modules seen, the
   * configuration, and the distance from the build point to the goal). */
  /** Chooses feature and structure towards the goal's region; when no feature links the robot's
   * region to it (a task that needs two structures: a ramp onto a platform, then a bridge), a
   * structure onto a region a feature links the robot's to, whose feature lies nearer the goal
   * than the robot: the next round goes on from there. */
  std::optional<Plan> Choose(int snap_index, const Position2& goal, std::string* why) {
    const CharacterizationSnapshot& s = result_.characterizations[snap_index];
    unbridged_.clear();
    std::optional<Plan> best = ChooseFor(snap_index, goal, s.goal_region, why);
    if (best || s.robot_region == terrain::kNoRegion) return best;
    const double here = (robot_.EstimatedPose().pose.translation() - goal).norm();
    std::set<std::int32_t> tried;
    for (const characterize::FeatureGroup& group : s.result.groups) {
      const characterize::Feature& f = s.result.features[group.members.front()];
      if (f.first_region != s.robot_region || f.second_region == s.goal_region ||
          f.second_region == s.robot_region || tried.count(f.second_region))
        continue;
      if ((f.pose.translation() - goal).norm() > here - 0.2) continue;
      // only a climb onto a platform (a ledge up to a region well above the robot's): a gap to a
      // region of the robot's level is as often a gap in the map as in the world
      if (setup_.templates[f.template_index].kind != "ledge" ||
          s.regions.regions[f.second_region].height_m - s.regions.regions[s.robot_region].height_m <
              0.08)
        continue;
      tried.insert(f.second_region);
      std::string w;
      std::optional<Plan> p = ChooseFor(snap_index, goal, f.second_region, &w);
      if (p && (!best || p->score < best->score)) {
        best = p;
        Emit("note", fmt::format("no structure reaches the goal's region {} from the robot's {}: "
                                 "first onto region {}, towards the goal",
                                 s.goal_region, s.robot_region, f.second_region));
      }
    }
    return best;
  }

  std::optional<Plan> ChooseFor(int snap_index, const Position2& goal, std::int32_t target,
                                std::string* why) {
    const CharacterizationSnapshot& s = result_.characterizations[snap_index];
    std::optional<Plan> best;
    std::vector<std::string> reasons;
    if (s.robot_region == terrain::kNoRegion || target == terrain::kNoRegion) {
      *why = "the robot's or the goal's region is not known on the map";
      return std::nullopt;
    }
    bool any_feature = false;
    // one feature per group of equivalent ones (same template, same regions): its best match
    for (const characterize::FeatureGroup& group : s.result.groups) {
      const std::size_t fi = group.members.front();
      const characterize::Feature& f = s.result.features[fi];
      const bool forward = f.first_region == s.robot_region && f.second_region == target;
      const bool backward = f.first_region == target && f.second_region == s.robot_region;
      if (!forward && !backward) continue;
      const characterize::Template& t = setup_.templates[f.template_index];
      // a ledge can only be climbed from its bottom
      if (t.kind == "ledge" && !forward) continue;
      any_feature = true;
      Pose2 pose(f.pose.translation(), forward ? f.pose.yaw() : f.pose.yaw() + kPi);
      double size = FeatureSize(f.template_name);
      if (t.kind == "gap") {
        // measure the gap on the map along the feature's axis: from the last known cell level
        // with the robot's side to the first known cell level with the goal's side
        // the template's best match may cross the gap obliquely (its cells fit a diagonal as
        // well): turn the axis to where the gap is narrowest, i.e. across its edges
        const double yaw0 = pose.yaw();
        double best_width = std::numeric_limits<double>::infinity();
        Pose2 across = pose;
        for (int k = -9; k <= 9; ++k) {
          const Pose2 axis(pose.translation(), pose.yaw() + k * 5.0 * kPi / 180.0);
          const auto w = MeasureGap(s, axis, target);
          if (w && w->first < best_width - 1e-9) {
            best_width = w->first;
            across = axis;
          }
        }
        pose = across;
        // then square it to the edges the map shows (a line fit to each edge, finer than the
        // 5 degree steps), so that the structure crosses the gap the shortest way
        pose = SquareToEdges(s, pose, target);
        if (const auto m = MeasureGap(s, pose, target)) {
          Emit("perception",
               fmt::format("{} measured {:.3f} m wide along its axis, turned {:.1f} deg square to "
                           "its edges (template nominal {:.3f} m)",
                           f.template_name, m->first, AngleDifference(pose.yaw(), yaw0) * 180 / kPi,
                           size),
               "detected");
          if (m->first < s.map.resolution()) {
            // the two sides meet on the map along the axis: whatever matched the template, no
            // gap lies there to bridge (a structure generator would refuse a width of 0)
            reasons.push_back(
                fmt::format("the gap of {} at {} measures {:.2f} m on the map: no "
                            "gap to bridge there",
                            f.template_name, pose.ToString(), m->first));
            continue;
          }
          size = m->first;
          pose = Pose2(pose * Position2(m->second, 0.0), pose.yaw());
          fresh_wider_m_ = std::max(fresh_wider_m_, m->first);
          // recovery: a bridge set near where the tables' side edges end is set off them by the
          // estimate's drift, and the crossing leaves its side
          if (const auto slid = AwayFromSideEdges(s, pose, target, f.template_name)) {
            pose = slid->first;
            size = std::max(size, slid->second);
          }
          if (min_gap_m_ && *min_gap_m_ > size) {
            // a fresh look never narrows the gap measured before: a bridge chosen too short
            // falls in, one chosen longer still rests on both sides
            Emit("perception",
                 fmt::format("{} taken {:.3f} m wide, as measured before", f.template_name,
                             *min_gap_m_),
                 "detected");
            size = *min_gap_m_;
          }
        } else {
          // the template's nominal size is only the middle of a range: a bridge chosen by it may
          // be as long as the gap and fall in
          reasons.push_back(fmt::format("the gap of {} at {} could not be measured on the map",
                                        f.template_name, pose.ToString()));
          continue;
        }
      }
      if (t.kind == "ledge" && target >= 0 && s.robot_region >= 0) {
        // the ledge's height on the map: the goal region's level above the robot's
        const double h =
            s.regions.regions[target].height_m - s.regions.regions[s.robot_region].height_m;
        Emit("perception",
             fmt::format("{} measured {:.3f} m high (template nominal {:.3f} m)", f.template_name,
                         h, size),
             "detected");
        size = h;
        const double top = s.regions.regions[target].height_m;
        // the best match may meet the edge obliquely: FitLedgeEdge fits a line to the edge where
        // parallel rays across it first meet the top and turns the axis square to it; first_top
        // is its central ray alone, for a drawer's axis the fit may not turn
        auto first_top = [&](const Pose2& ray) { return FirstTopAlong(s.map, ray, top, 0.50); };
        // slide along the edge to in front of the goal, where the edge continues there, then fit
        Pose2 across = pose;
        const double lateral = std::clamp((pose.Inverse() * goal).y(), -0.6, 0.6);
        // a platform's ledge (no landmark: not a drawer) is climbed where its top continues
        // kLedgeRoom_m to each side (RoomOnTop): slid to its corner nearest the goal, the robot
        // climbed into that corner, with the drop 3-10 cm ahead and beside it, and found no way
        // round to the pieces lying there
        std::optional<Pose2> cornered;
        for (double fr : {1.0, 0.75, 0.5, 0.25, 0.0}) {
          const Pose2 at = pose * Pose2(0.0, fr * lateral, 0.0);
          if (const auto e = FitLedgeEdge(s.map, at, top)) {
            if (!ledge_landmark_ && !RoomOnTop(s.map, *e, top)) {
              if (!cornered) cornered = e;
              continue;
            }
            across = *e;
            cornered.reset();
            break;
          }
        }
        if (cornered) across = *cornered;
        if (climb_yaw_) {
          // a drawer is climbed square to the fronts, into its open end in front of the goal
          // (not at its side, which the best match may meet as well): the axis along the fronts'
          // normal through the goal, turned by the edge's fit only within 8 degrees
          const Pose2 at(goal, *climb_yaw_);
          const std::optional<Pose2> e = FitLedgeEdge(s.map, at, top);
          if (e && std::abs(AngleDifference(e->yaw(), *climb_yaw_)) <= DegToRad(8)) {
            across = *e;
          } else if (const auto x = first_top(at * Pose2(-0.25, 0.0, 0.0))) {
            across = Pose2(at * Position2(*x - 0.25 + s.map.resolution() / 2, 0.0), at.yaw());
          }
        }
        if (across.translation() != pose.translation()) {
          Emit("perception",
               fmt::format("{} edge at {} (best match {})", f.template_name, across.ToString(),
                           pose.ToString()),
               "detected");
          pose = across;
        }
      }
      // can the robot do it unaided (library, paper §III-C)? then no structure is needed here
      const library::Environment here =
          t.kind == "gap" ? Env("gap", "width_m", size) : Env("ledge", "height_m", size);
      const library::Resolution r = setup_.library.Resolve(
          configuration_, Requirement(t.kind == "gap" ? "cross" : "climb"), here);
      if (r.kind != library::Resolution::Kind::kNone) {
        // a ledge the library climbs (climbUpLedge): climbed unaided, preferred to any structure
        if (t.kind == "ledge") {
          const double score = (pose.translation() - goal).norm() - 1.0 - 0.1 * f.score +
                               (r.kind == library::Resolution::Kind::kReconfigure ? 0.5 : 0.0);
          if (!best || score < best->score)
            best = Plan{nullptr, static_cast<int>(fi), pose, {}, score, true, size};
        } else {
          reasons.push_back(fmt::format(
              "the library crosses the {:.3f} m gap of {} unaided, which the executor does not "
              "do yet",
              size, f.template_name));
        }
        continue;
      }
      // structures for a feature of this size from the pieces seen: the library's, and one
      // generated for the measured size (DesignRamp / DesignBridge)
      library::Materials have;
      have.blocks = Available(PieceKind::kBlock);
      have.wedges = Available(PieceKind::kWedge);
      have.geometry = setup_.library.pieces();
      std::vector<const Design*> candidates;
      for (const library::Structure* st : setup_.structures.CandidatesFor(t.kind, size, have))
        candidates.push_back(&designs_.emplace_back(FromLibrary(*st, false)));
      try {
        const library::Structure g =
            t.kind == "gap" ? library::DesignBridge(size, have) : library::DesignRamp(size, have);
        candidates.push_back(&designs_.emplace_back(FromLibrary(g, true)));
      } catch (const InputError& e) {
        reasons.push_back(fmt::format(
            "no {} can be generated for {:.3f} m from {} wedges and {} "
            "blocks: {}",
            t.kind == "gap" ? "bridge" : "ramp", size, have.wedges, have.blocks, e.what()));
      }
      // a measured gap no structure of the pieces serves: recalibrate_camera may measure it again
      if (t.kind == "gap" && candidates.empty()) unbridged_.push_back(UnbridgedGap{pose, size});
      for (const Design* dp : candidates) {
        const Design& d = *dp;
        // a bridge must rest on both sides: its length beyond the measured gap, shared by the
        // two edges, at least the library's minimum support (a bridge as long as the gap falls).
        // CandidatesFor and DesignBridge already keep to it; this checks what they offered.
        if (d.kind == "bridge" && t.kind == "gap" &&
            (d.length_m - size) / 2 < library::kMinBridgeSupport_m - 1e-9) {
          reasons.push_back(fmt::format(
              "{} ({:.3f} m long) would rest {:.3f} m on each side of "
              "the {:.3f} m gap, less than {:.3f} m",
              d.name, d.length_m, (d.length_m - size) / 2, size, library::kMinBridgeSupport_m));
          continue;
        }
        // the configuration must be able to use it
        const library::Environment use_env = d.kind == "bridge"
                                                 ? Env("bridge", "length_m", d.length_m)
                                                 : Env("ramp", "incline_deg", d.incline_deg);
        const library::Resolution ur =
            setup_.library.Resolve(configuration_, Requirement(d.use_action), use_env);
        if (ur.kind == library::Resolution::Kind::kNone) {
          reasons.push_back(fmt::format("{}: {}", d.name, ur.reason));
          continue;
        }
        std::vector<int> tags;
        if (!AssignPieces(d, &tags)) {
          reasons.push_back(fmt::format("{} needs {} wedges and {} blocks; seen {} and {}", d.name,
                                        d.Count(PieceKind::kWedge), d.Count(PieceKind::kBlock),
                                        Available(PieceKind::kWedge),
                                        Available(PieceKind::kBlock)));
          continue;
        }
        // an assembly site where every piece and stance of the plan is on ground the robot can
        // stand on, and a stance from which to place the structure on the feature
        std::string no_site;
        if (!SiteFor(d, tags, pose, &no_site)) {
          reasons.push_back(no_site);
          continue;
        }
        // build point: where the structure goes; its distance to the goal, plus the carrying
        const double to_goal = (pose.translation() - goal).norm();
        double carry = 0;
        for (int tag : tags)
          carry += (belief_.pieces().at(tag).pose.translation() - pose.translation()).norm();
        // a generated structure equal in pieces to a library one loses the tie to it
        const double score = to_goal + 0.25 * carry +
                             (ur.kind == library::Resolution::Kind::kReconfigure ? 0.5 : 0) +
                             0.01 * static_cast<double>(d.pieces.size()) - 0.1 * f.score +
                             (d.generated ? 0.001 : 0.0);
        if (!best || score < best->score)
          best = Plan{&d, static_cast<int>(fi), pose, tags, score, false, size};
      }
    }
    if (!best) {
      if (!any_feature) {
        std::vector<std::string> names;
        for (const characterize::Template& t : setup_.templates) names.push_back(t.name);
        *why = fmt::format(
            "no feature links the robot's region {} to the goal's region {}: none of the "
            "templates ({}) matches what lies between them, so no structure of the library "
            "applies",
            s.robot_region, target, fmt::join(names, ", "));
      } else {
        *why = reasons.empty()
                   ? "no structure of the library fits the features found"
                   : fmt::format("no structure can be built: {}", fmt::join(reasons, "; "));
      }
    }
    return best;
  }

  /** Whether the top of a ledge whose edge lies at @p edge (x toward the top, at @p top_z on
   * @p m) continues kLedgeRoom_m to each side of it as one straight edge: rays every 5 cm up to
   * kLedgeRoom_m beside the edge's origin, from 0.25 m before it, meet a known cell within 3 cm
   * of the top within 4 cm of where the central ray does (FitLedgeEdge's test). A corner fails
   * (the rays past it meet nothing, or the other face far off), and so does a second platform
   * of the same height beyond a gap whose edge is in line (the rays across the gap meet
   * nothing). The first 0.4 m of the top beyond the edge must show nothing standing on it. */
  static bool RoomOnTop(const map::ElevationMap& m, const Pose2& edge, double top_z) {
    auto first_top = [&](double side) {
      return FirstTopAlong(m, edge * Pose2(-0.25, side, 0.0), top_z, 0.50);
    };
    const std::optional<double> mid = first_top(0.0);
    if (!mid) return false;
    for (double o = 0.05; o <= kLedgeRoom_m + 1e-9; o += 0.05) {
      for (const double side : {-o, o}) {
        const std::optional<double> x = first_top(side);
        if (!x || std::abs(*x - *mid) > 0.04) return false;
      }
    }
    // and the way the climb lands on is clear: no known cell of the top's first 0.4 m, 10 cm to
    // either side of the axis, stands 4 cm above it (a piece lying there: the bridge's wedge
    // on platform A stopped the climb as a 0.08 m ledge)
    for (double x = 0.0; x <= 0.40 + 1e-9; x += m.resolution()) {
      for (double y = -0.10; y <= 0.10 + 1e-9; y += m.resolution()) {
        const auto i = m.IndexAt(edge * Position2(*mid - 0.25 + x, y));
        if (!i) continue;
        const float z = m.at(*i);
        if (std::isfinite(z) && z > top_z + 0.04) return false;
      }
    }
    return true;
  }

  /** Where the gap's two edges cross the line @p lateral_m to the side of @p axis (along its x):
   * the last cell level with the robot's ground before the gap and the first level with the
   * region @p target's after it (either may be missing). */
  std::pair<std::optional<double>, std::optional<double>> GapEdges(
      const CharacterizationSnapshot& s, const Pose2& axis, double lateral_m,
      std::int32_t target) const {
    const map::ElevationMap& m = s.map;
    const double z0 = robot_.EstimatedPose().z_m;
    const double zg = target >= 0 ? s.regions.regions[target].height_m : z0;
    auto level = [&](double x, double z) {
      const auto i = m.IndexAt(axis * Position2(x, lateral_m));
      if (!i) return false;
      if (felt_[m.LinearIndex(i->x(), i->y())]) return false;
      const float h = m.at(*i);
      return std::isfinite(h) && std::abs(h - z) < 0.03;
    };
    const double step = m.resolution() / 2;
    std::optional<double> x0, x1;
    for (double x = 0; x > -0.6 && !x0; x -= step) {
      if (level(x, z0)) x0 = x;
    }
    for (double x = 0; x < 0.6 && !x1; x += step) {
      if (level(x, zg)) x1 = x;
    }
    return {x0, x1};
  }

  /** @p axis turned so that its x is square to the gap's edges. Each edge's slope is fitted
   * (least squares, outliers dropped) to where it crosses lines beside the axis, within 16 cm
   * of it; an edge counts when it was found on at least 6 lines spanning 10 cm or more and fits
   * a straight line within 8 mm RMS (the robot's own side is often known only along the strip it
   * drove). Turned by at most 45 degrees, else left as it is. */
  Pose2 SquareToEdges(const CharacterizationSnapshot& s, Pose2 axis, std::int32_t target) const {
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<double> l0, e0, l1, e1;
      for (double lat = -0.16; lat <= 0.16 + 1e-9; lat += 0.02) {
        const auto [x0, x1] = GapEdges(s, axis, lat, target);
        if (x0) {
          l0.push_back(lat);
          e0.push_back(*x0);
        }
        if (x1) {
          l1.push_back(lat);
          e1.push_back(*x1);
        }
      }
      const auto b0 = FitEdgeSlope(l0, e0), b1 = FitEdgeSlope(l1, e1);
      if (!b0 && !b1) return axis;
      const double b = b0 && b1 ? 0.5 * (*b0 + *b1) : b0 ? *b0 : *b1;
      // an edge crossing (x(l), l) runs along (dx/dl, 1): its normal is turned by -atan(dx/dl)
      const double turn = -std::atan(b);
      if (std::abs(turn) > kPi / 4) return axis;
      axis = Pose2(axis.translation(), axis.yaw() + turn);
    }
    return axis;
  }

  /** How far the gap across @p axis continues toward the side @p sign (+1: +y, -1: -y) of it:
   * the largest lateral offset, in 2 cm steps up to kGapSideSearch_m, up to which the far edge is
   * found within 4 cm (and 5 % of the offset, for a turn of 3 deg) of where it crosses the axis
   * (one line missing is a hole, two are the end). It ends there only when the far side does:
   * beyond it, 2-8 cm further out and up to 10 cm past the far edge, no cell of the map is level
   * with the far side (there the table's side, or nothing seen past it); else (the edge is only
   * ragged or turned there on the map, seed 27's first map) kGapSideSearch_m. */
  double GapExtent(const CharacterizationSnapshot& s, const Pose2& axis, std::int32_t target,
                   double sign) const {
    const std::optional<double> f0 = GapEdges(s, axis, 0.0, target).second;
    if (!f0) return 0.0;
    double extent = 0.0;
    int missed = 0;
    for (double lat = 0.02; lat <= kGapSideSearch_m + 1e-9; lat += 0.02) {
      const std::optional<double> f = GapEdges(s, axis, sign * lat, target).second;
      if (f && std::abs(*f - *f0) < 0.04 + 0.05 * lat) {
        extent = lat;
        missed = 0;
      } else if (++missed >= 2) {
        break;
      }
    }
    if (extent >= kGapSideSearch_m - 1e-9) return kGapSideSearch_m;
    const map::ElevationMap& m = s.map;
    const double zg = target >= 0 ? s.regions.regions[target].height_m : robot_.EstimatedPose().z_m;
    int level = 0;
    for (double o = extent + 0.02; o <= extent + 0.08 + 1e-9; o += m.resolution() / 2) {
      for (double x = *f0; x <= *f0 + 0.10 + 1e-9; x += m.resolution() / 2) {
        const auto i = m.IndexAt(axis * Position2(x, sign * o));
        if (!i) continue;
        const float h = m.at(*i);
        if (!std::isfinite(h)) continue;
        level += std::abs(h - zg) < 0.03 ? 1 : 0;
      }
    }
    return level == 0 ? extent : kGapSideSearch_m;
  }

  /** Recovery (`gap_side_room`): the gap feature at @p pose (its middle, squared to the edges) is
   * slid along the edges to keep kGapSideRoom_m between the bridge's axis and where the gap ends
   * to either side (SideRoomShift, crossing.hpp), when the gap is measured there as well (within
   * 5 cm of its width). @returns the slid pose and the width measured there, or nullopt. */
  std::optional<std::pair<Pose2, double>> AwayFromSideEdges(const CharacterizationSnapshot& s,
                                                            const Pose2& pose, std::int32_t target,
                                                            const std::string& name) {
    if (!CanRecover("gap_side_room")) return std::nullopt;
    const auto m0 = MeasureGap(s, pose, target);
    if (!m0) return std::nullopt;
    const double neg = GapExtent(s, pose, target, -1.0), pos = GapExtent(s, pose, target, 1.0);
    const double shift = SideRoomShift(neg, pos);
    if (shift == 0.0) return std::nullopt;
    const Pose2 slid = pose * Pose2(0.0, shift, 0.0);
    // the far edge where the bridge goes; the near one there, else where it crosses the axis (the
    // axis is square to the edges; a fresh map from 0.8 m knows the robot's table only near it)
    const auto [n, f] = GapEdges(s, slid, 0.0, target);
    const std::optional<double> n0 = GapEdges(s, pose, 0.0, target).first;
    if (!f || (!n && !n0)) return std::nullopt;
    const double near = n ? *n : *n0, width = *f - near;
    if (std::abs(width - m0->first) > 0.05) return std::nullopt;
    if (!Recover(
            "gap_side_room",
            fmt::format("the {} at {} lies {:.2f} m and {:.2f} m from where the gap ends to "
                        "either side: slide it {:+.2f} m along the edges ({:.3f} m wide there)",
                        name, pose.ToString(), neg, pos, shift, width)))
      return std::nullopt;
    return std::make_pair(Pose2(slid * Position2(0.5 * (near + *f), 0.0), slid.yaw()), width);
  }

  /** Width of the gap along @p axis and the offset of its middle from the axis origin. */
  std::optional<std::pair<double, double>> MeasureGap(const CharacterizationSnapshot& s,
                                                      const Pose2& axis,
                                                      std::int32_t target) const {
    const auto [x0, x1] = GapEdges(s, axis, 0.0, target);
    if (!x0 || !x1) return std::nullopt;
    return std::make_pair(*x1 - *x0, 0.5 * (*x0 + *x1));
  }

  /** The piece rests on the robot's ground (or, a wedge, on a block that does): the arm can
   * reach it from where the robot drives. A tag's height above its piece's base: a block's top
   * 8 cm, a wedge's mid-incline 4 cm. */
  bool OnRobotsGround(const SeenPiece& p) const {
    const double base = p.z_top_m - (p.kind == PieceKind::kBlock ? 0.08 : 0.04);
    const double z = robot_.EstimatedPose().z_m;
    return std::abs(base - z) < 0.03 ||
           (p.kind == PieceKind::kWedge && std::abs(base - 0.08 - z) < 0.03);
  }

  int Available(PieceKind k) const {
    int n = 0;
    for (const auto& [tag, p] : belief_.pieces())
      n += (p.kind == k && !p.used && OnRobotsGround(p)) ? 1 : 0;
    return n;
  }

  /** Assigns seen, unused pieces to the design's slots; the lowest tag goes to the slot nearest
   * the robot (the simulator places a joined structure by its lowest-tagged piece). */
  bool AssignPieces(const Design& d, std::vector<int>* tags) const {
    std::vector<int> wedges, blocks;
    for (const auto& [tag, p] : belief_.pieces()) {
      if (p.used || !OnRobotsGround(p)) continue;
      (p.kind == PieceKind::kWedge ? wedges : blocks).push_back(tag);
    }
    if (static_cast<int>(wedges.size()) < d.Count(PieceKind::kWedge) ||
        static_cast<int>(blocks.size()) < d.Count(PieceKind::kBlock))
      return false;
    std::sort(wedges.begin(), wedges.end());
    std::sort(blocks.begin(), blocks.end());
    // slots in order of increasing x (nearest the robot's side first)
    std::vector<std::size_t> order(d.pieces.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return d.pieces[a].pose.x() < d.pieces[b].pose.x();
    });
    tags->assign(d.pieces.size(), -1);
    std::size_t wi = 0, bi = 0;
    for (std::size_t k : order) {
      (*tags)[k] = d.pieces[k].kind == PieceKind::kWedge ? wedges[wi++] : blocks[bi++];
    }
    return true;
  }

  void PickUp(int tag, const std::string& action) {
    for (int attempt = 0;; ++attempt) {
      const SeenPiece p = belief_.pieces().at(tag);
      // stand kStance_m from it, facing it, on the side nearest the robot that has room
      const Position2 here = robot_.EstimatedPose().pose.translation();
      std::optional<Pose2> stance;
      double best = std::numeric_limits<double>::infinity();
      const map::ElevationMap m = WorkingMap();
      const NavGrid g = Grid(m, tag);
      for (int k = 0; k < 16; ++k) {
        const double a = 2 * kPi * k / 16;
        const Position2 s = p.pose.translation() + kStance_m * Position2(std::cos(a), std::sin(a));
        const auto idx = m.IndexAt(s);
        if (!idx || g.At(idx->x(), idx->y()) == NavCell::kBlocked) continue;
        double cost = 0;
        if (!PlanPath(g, here, s, 0.02, options_.navigation.unknown_cost, &cost)) continue;
        // prefer standing where the map is known: an unknown stance may be off the table
        int unknown = 0;
        const int r = static_cast<int>(std::ceil(0.10 / m.resolution()));
        for (int dy = -r; dy <= r; ++dy) {
          for (int dx = -r; dx <= r; ++dx) {
            const int x = idx->x() + dx, y = idx->y() + dy;
            if (dx * dx + dy * dy > r * r) continue;
            if (x < 0 || y < 0 || x >= g.size_x || y >= g.size_y || g.At(x, y) == NavCell::kUnknown)
              ++unknown;
          }
        }
        cost += 0.02 * unknown;
        if (cost < best) {
          best = cost;
          const Position2 d = p.pose.translation() - s;
          stance = Pose2(s, std::atan2(d.y(), d.x()));
        }
      }
      if (!stance) {
        // recovery: hemmed in by inflated obstacles (a table's edge, a piece): step out onto the
        // nearest free ground, look again, and search for a stance from there
        if (attempt < 2 && StepOntoFreeGround(g, here, fmt::format("piece {}", tag), action))
          continue;
        End(Outcome::kFailed, fmt::format("no room to reach piece {}", tag), "navigation");
      }
      if (DriveTo(stance->translation(), 0.02, stance->yaw(), action, tag) != Reach::kArrived) {
        if (!Recover("replan", fmt::format("could not reach piece {}", tag)) ||
            attempt >= options_.max_retries)
          End(Outcome::kFailed, fmt::format("could not reach piece {}", tag), "navigation");
        continue;
      }
      Observe();  // re-perceive the piece before grasping
      const library::Behaviour& b = Ensure(action, "flat", action);
      const BehaviourStatus st = Execute(PickUpCmd(tag), b.name, action);
      // a behaviour that failed after the grasp still holds the piece: the robot knows what it
      // carries
      if (st.succeeded() || robot_.State().carried_tag >= 0) {
        belief_.mutable_pieces()[tag].carried = true;
        ClearUnder(tag);
        EmitEvent({robot_.Now(),
                   "piece",
                   fmt::format("picked up {} {}", PieceKindName(p.kind), tag),
                   std::to_string(tag),
                   "picked_up",
                   "",
                   -1,
                   -1,
                   -1,
                   {tag}});
        return;
      }
      if (!Recover("retry_pickup", st.message) || attempt >= options_.max_retries) {
        End(Outcome::kFailed, fmt::format("pick-up of piece {} failed: {}", tag, st.message),
            st.failure == FailureReason::kNothingInReach ? "perception"
                                                         : CategoryOfFailure(st.failure));
      }
      Observe();
    }
  }
  /** The robot lifted piece @p tag: where it stood is now the ground it stood on. */
  void ClearUnder(int tag) {
    const SeenPiece& p = belief_.pieces().at(tag);
    map::ElevationMap& m = belief_.mutable_map();
    const float z = static_cast<float>(robot_.EstimatedPose().z_m);
    const map::Index c = m.UncheckedIndexAt(p.pose.translation());
    const int r = static_cast<int>(std::ceil(0.07 / m.resolution()));
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const map::Index i(c.x() + dx, c.y() + dy);
        if (m.IsInside(i) && dx * dx + dy * dy <= r * r && std::isfinite(m.at(i))) m.at(i) = z;
      }
    }
    // a step felt where the piece stood was the piece
    const int rf = static_cast<int>(std::ceil(0.16 / m.resolution()));
    for (int dy = -rf; dy <= rf; ++dy) {
      for (int dx = -rf; dx <= rf; ++dx) {
        const map::Index i(c.x() + dx, c.y() + dy);
        if (m.IsInside(i) && dx * dx + dy * dy <= rf * rf &&
            felt_[m.LinearIndex(i.x(), i.y())] == 2)
          felt_[m.LinearIndex(i.x(), i.y())] = 0;
      }
    }
  }
  static BehaviourCommand PickUpCmd(int tag) {
    planner::PickUp c;
    c.tag_id = tag;
    return c;
  }

  /** When a re-perceived placement teaches the arm's bias: always; only when it landed off
   * target (a piece that abuts a seen neighbour was pulled flush by the magnets, which hides the
   * arm's error); never. */
  enum class Learn { kAlways, kIfOff, kNever };

  /** What a placement's re-perception found. */
  struct PlaceCheck {
    bool landed = false;  ///< within tolerance of the target (or not seen: cannot be checked)
    bool seen = false;    ///< the piece was re-perceived after its release
  };

  /** Places the carried piece (or structure) so that the piece @p ref_tag lands on @p target,
   * standing at @p stance. @returns landed false when it did not land within tolerance (after
   * which the caller re-picks). With a @p blocked_step (a ramp against its ledge), a placement the
   * target's solid refused (the structure would go into the ledge: the robot's estimate has
   * drifted toward it) is retried with the target moved by that step each time. */
  PlaceCheck PlaceAt(int ref_tag, Pose2 target, Pose2 stance, const std::string& action,
                     const std::vector<int>& carried_tags, double tol_m = kPlaceTol_m,
                     double tol_rad = kPlaceTolRad, Learn learn = Learn::kAlways,
                     std::optional<Pose2> blocked_step = std::nullopt,
                     const std::function<std::optional<std::string>()>& joint = {}) {
    int turned_stances = 0;  // turned_stance recoveries of this placement
    for (int attempt = 0;; ++attempt) {
      // the arm reaches 0.035-0.445 m ahead: a stance up to 6 cm off still places the piece
      Reach reach = DriveTo(stance.translation(), 0.02, stance.yaw(), action);
      if (reach == Reach::kNoPath)
        reach = DriveTo(stance.translation(), 0.06, stance.yaw(), action);
      if (reach != Reach::kArrived) {
        const map::ElevationMap m = WorkingMap();
        const NavGrid g = Grid(m);
        const auto i = m.IndexAt(stance.translation());
        const char* cls = !i                                          ? "outside the map"
                          : g.At(i->x(), i->y()) == NavCell::kBlocked ? "blocked"
                          : g.At(i->x(), i->y()) == NavCell::kUnknown ? "unknown"
                                                                      : "free";
        const std::string why = fmt::format(
            "could not reach the placing stance {} (its cell is {})", stance.ToString(), cls);
        // recovery: the arm places wherever the target lies ahead of it, so a stance as far from
        // the target on another bearing, facing it, serves as well
        if (turned_stances < 2 && std::string_view(cls) != "free") {
          if (const std::optional<Pose2> alt = TurnedPlaceStance(target, stance, g)) {
            if (Recover("turned_stance", why + fmt::format(": place from {} instead, as far "
                                                           "from the target, facing it",
                                                           alt->ToString()))) {
              ++turned_stances;
              stance = *alt;
              continue;
            }
          }
        }
        if (!Recover("replan", why) || attempt >= options_.max_retries)
          End(Outcome::kFailed, why, "navigation");
        continue;
      }
      const library::Behaviour& b = Ensure(action, "flat", action);
      planner::Place cmd;
      // what the last placements taught about the arm's bias (recovery: mis-calibrated encoders
      // put every piece off by the same amount)
      cmd.target = target * place_bias_.Inverse();
      last_command_ = cmd.target;
      const BehaviourStatus st = Execute(cmd, b.name, action);
      if (st.succeeded()) break;
      if (robot_.State().carried_tag < 0) break;  // released before the failure: it is down
      if (!Recover("retry_place", st.message) || attempt >= options_.max_retries) {
        End(Outcome::kFailed, fmt::format("placing failed: {}", st.message),
            CategoryOfFailure(st.failure));
      }
      if (blocked_step && st.failure == FailureReason::kPlacementBlocked) {
        // the stance moves with the target: the arm's reach from it stays the same
        const Pose2 moved = target * *blocked_step;
        stance = moved * target.Inverse() * stance;
        target = moved;
        Emit("note",
             fmt::format("the target was in the way: placing at {} instead", target.ToString()));
      }
      Observe();
    }
    for (int tag : carried_tags) belief_.mutable_pieces()[tag].carried = false;
    // re-perceive: where did it land? (a missed detection is retried with fresh frames)
    Observe();
    auto fresh = [&] {
      const auto it = belief_.pieces().find(ref_tag);
      return it != belief_.pieces().end() && robot_.Now() - it->second.seen_s <= 0.5;
    };
    for (int look = 0; look < 2 && !fresh(); ++look) Observe();
    if (!fresh()) {
      // its tag faces away (a wedge's incline seen from behind) or is hidden: the best estimate
      // of where it is is where it was sent, moved by the arm's bias learnt so far
      SeenPiece& s = belief_.mutable_pieces()[ref_tag];
      s.pose = last_command_ * place_bias_;
      s.sightings = 0;
      Emit("perception",
           fmt::format("placed piece {} not seen afterwards; taken to be at {}", ref_tag,
                       s.pose.ToString()),
           "lost");
      return {true, false};  // cannot check; go on
    }
    const auto it = belief_.pieces().find(ref_tag);
    const double err = (it->second.pose.translation() - target.translation()).norm();
    double yerr = std::abs(AngleDifference(it->second.pose.yaw(), target.yaw()));
    if (it->second.kind == PieceKind::kBlock)
      yerr = std::abs(std::remainder(it->second.pose.yaw() - target.yaw(), kPi / 2));
    bool landed = err <= tol_m && yerr <= tol_rad;
    // recovery (accept_joint): off its target but flush against its neighbour as seen now; where
    // it stands the magnets put it, not the arm, so nothing is learnt from it
    const std::optional<std::string> joined =
        !landed && options_.recovery && joint ? joint() : std::nullopt;
    if (options_.recovery && !joined &&
        (learn == Learn::kAlways || (learn == Learn::kIfOff && !landed))) {
      // learn the arm's bias from where the piece landed relative to where it was sent
      Pose2 observed = it->second.pose;
      if (it->second.kind == PieceKind::kBlock) {
        const double d = std::remainder(observed.yaw() - last_command_.yaw(), kPi / 2);
        observed = Pose2(observed.translation(), last_command_.yaw() + d);
      }
      const Pose2 e = last_command_.Inverse() * observed;
      // an error this large is no encoder bias (a piece pulled by another's magnets, a
      // structure set down by another piece than thought): not learnt
      if (e.translation().norm() <= 0.06 && std::abs(e.yaw()) <= 0.35) {
        const double w = 1.0 / (++bias_samples_);
        place_bias_ = Pose2(place_bias_.x() + w * (e.x() - place_bias_.x()),
                            place_bias_.y() + w * (e.y() - place_bias_.y()),
                            place_bias_.yaw() + w * AngleDifference(e.yaw(), place_bias_.yaw()));
      }
    }
    EmitEvent({robot_.Now(),
               "piece",
               fmt::format("placed {} at {} (error {:.3f} m, {:.1f} deg)", ref_tag,
                           it->second.pose.ToString(), err, yerr * 180 / kPi),
               std::to_string(ref_tag),
               "placed",
               "",
               -1,
               -1,
               -1,
               {ref_tag}});
    if (joined) landed = Recover("accept_joint", *joined);
    return {landed, true};
  }

  /** For recovery `accept_joint`: piece @p tag of slot @p k of @p d, placed against its neighbour
   * (slot @p j, piece @p tag_j) and seen off its target, abuts that neighbour as last seen (at
   * or after @p since_s: the caller passes 0, any sighting, when this piece was never picked up
   * again, else the time of its last pick-up, which may have dragged the neighbour along) flush
   * within kJointSeenTol_m and kPlaceTolRad (AbutsFlush): the magnets pulled it there, and the
   * two sightings' errors, or a target set against a sighting since drifted, put it off. Picking it
   * up again would lift the neighbour with it (joined), and the pair is set down by its lowest tag:
   * a piece further on each time (Exp. II seeds 50, 70, 80, 118: the block 1-3 cm or 9-10 degrees
   * off, then 7-9 cm off four times). A joint that did not hold is caught when the structure is
   * lifted (`rejoin`). @returns the recovery's reason, or nullopt (the neighbour's sighting too
   * old, or the piece not flush against it). */
  std::optional<std::string> JoinedNeighbour(const Design& d, const Pose2& site, std::size_t j,
                                             int tag_j, std::size_t k, int tag,
                                             double since_s) const {
    const SeenPiece& n = belief_.pieces().at(tag_j);
    const SeenPiece& p = belief_.pieces().at(tag);
    if (n.sightings == 0 || n.inferred || n.seen_s < since_s) return std::nullopt;
    const Pose2 flush = AgainstNeighbour(d, site, j, tag_j, k, false, 0.0);
    if (!AbutsFlush(p.pose, flush, p.kind == PieceKind::kBlock, kJointSeenTol_m, kPlaceTolRad))
      return std::nullopt;
    return fmt::format(
        "piece {} landed off its target but {:.3f} m from flush against piece {} as seen now: "
        "the magnets joined them; it stays",
        tag, (p.pose.translation() - flush.translation()).norm(), tag_j);
  }

  /** Recovery (`carry_joined`): piece @p tag of slot @p k, picked up again from against its
   * placed neighbour (slot @p j, piece @p tag_j, the lower tag) and sent to @p target, is seen
   * where the neighbour's slot puts it with the neighbour at @p target (within kJointSeenTol_m):
   * the magnets had joined them, the pair came along, and it was set down by its lowest tag, the
   * neighbour's (planner::Place), a piece further on (Exp. II seeds 145, 151: the block set 5 cm
   * off a far wedge whose tag faced away, then 9-10 cm off three times, the wedge moved along
   * each time). @returns whether the pair is to be placed as one from now on (PlaceJoinedPair);
   * false with recovery off, for a neighbour of a higher tag, or where the piece is not. */
  bool DraggedNeighbour(const Design& d, const Pose2& target, std::size_t j, int tag_j,
                        std::size_t k, int tag) {
    if (tag_j > tag) return false;
    const SeenPiece& p = belief_.pieces().at(tag);
    const Pose2 rel = d.pieces[j].pose.Inverse() * d.pieces[k].pose;
    const Position2 expect = (target * rel).translation();
    const double off = (p.pose.translation() - expect).norm();
    if (off > kJointSeenTol_m) return false;
    return Recover("carry_joined",
                   fmt::format("piece {} came down {:.3f} m from where piece {} set at its target "
                               "would hold it: the two are joined and were set down by piece {}; "
                               "place the pair by piece {} at its own slot",
                               tag, off, tag_j, tag_j, tag_j));
  }

  /** For recovery `carry_joined`: places the carried pair of slots @p k and @p j (joined, @p j's
   * the lower tag, by which the pair goes down) with piece @p j at its slot of the site @p site,
   * from @p stance, and checks it within kLooseTol_m and piece @p k flush against it within
   * kJointSeenTol_m (AbutsFlush; an unseen piece @p k is taken to be where the joint holds it).
   * Nothing is learnt of the arm's bias (the pair was grasped by the other piece). */
  PlaceCheck PlaceJoinedPair(const Design& d, const Pose2& site, std::size_t j, std::size_t k,
                             const std::vector<int>& tags, const Pose2& stance,
                             const std::string& kind) {
    const int tag_j = tags[j], tag = tags[k];
    belief_.mutable_pieces()[tag_j].carried = true;
    const Design::Piece& pj = d.pieces[j];
    const Pose2 target_j =
        site * Pose2(pj.pose.x() + 0.003 * pj.pose.x() / 0.08, pj.pose.y(), pj.pose.yaw());
    const PlaceCheck cj = PlaceAt(tag_j, target_j, stance, "place" + kind, {tag, tag_j},
                                  kLooseTol_m, kPlaceTolRad, Learn::kNever);
    if (!cj.landed) return {false, cj.seen};
    const SeenPiece& p = belief_.pieces().at(tag);
    const Pose2 flush = AgainstNeighbour(d, site, j, tag_j, k, false, 0.0);
    if (robot_.Now() - p.seen_s > 0.5) {
      SeenPiece& s = belief_.mutable_pieces()[tag];
      s.pose = flush;
      s.sightings = 0;
      return {true, false};
    }
    const bool ok =
        AbutsFlush(p.pose, flush, p.kind == PieceKind::kBlock, kJointSeenTol_m, kPlaceTolRad);
    return {ok, true};
  }

  /** The site frame in which the seen pieces @p tags already stand as the design's pieces (within
   * kAssembledTol_m and kAssembledTolRad, a block's yaw modulo 90), or nullopt. */
  std::optional<Pose2> AssembledSite(const Design& d, const std::vector<int>& tags) const {
    std::vector<SlotAndSighting> slots;
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      const auto it = belief_.pieces().find(tags[k]);
      if (it == belief_.pieces().end()) return std::nullopt;
      slots.push_back({d.pieces[k].pose, it->second.pose, d.pieces[k].kind == PieceKind::kBlock});
    }
    return StandsAsDesigned(slots, kAssembledTol_m, kAssembledTolRad);
  }

  /** Recovery (`relook_pieces`, Experiment I): a structure with a block inferred under a wedge
   * (SeenPiece::inferred: fetched assembled) whose pieces do not stand as designed on the map
   * (AssembledSite) may only have been seen minutes apart, with the estimate's drift between
   * (7 cm at seed 43), and the inferred block keeps the pose of the sighting it was inferred from.
   * The robot looks at the pieces again, all in the same downward frames, from kRelook_m before
   * their centre (toward it from where it is, else turned by up to 70 degrees), and moves each
   * inferred block under its wedge as seen now (Belief::FollowHiddenBlocks). Once a mission. */
  void RelookPieces(const Design& d, const std::vector<int>& tags) {
    if (!options_.recovery || relooked_ || d.pieces.size() < 2) return;
    bool inferred = false;
    Position2 c(0, 0);
    for (int tag : tags) {
      const auto it = belief_.pieces().find(tag);
      if (it == belief_.pieces().end() || it->second.carried || it->second.used) return;
      inferred |= it->second.inferred;
      c += it->second.pose.translation();
    }
    c /= static_cast<double>(tags.size());
    if (!inferred || AssembledSite(d, tags)) return;
    if (!Recover("relook_pieces",
                 fmt::format("the {}'s pieces do not stand as designed on the map (a block "
                             "inferred under a wedge; sightings minutes apart): look at them "
                             "again from {:.2f} m before {:.2f}, {:.2f}",
                             d.name, kRelook_m, c.x(), c.y())))
      return;
    relooked_ = true;
    Position2 dir = c - robot_.EstimatedPose().pose.translation();
    dir = dir.norm() > 1e-6 ? Position2(dir / dir.norm()) : Position2(1, 0);
    const double a0 = std::atan2(dir.y(), dir.x());
    bool arrived = false;
    for (const double turn : {0.0, 0.6, -0.6, 1.2, -1.2}) {
      const double a = a0 + turn;
      const Position2 view = c - kRelook_m * Position2(std::cos(a), std::sin(a));
      if (!IsStandable(view)) continue;
      if (DriveTo(view, 0.05, a, "look at the pieces") == Reach::kArrived) {
        arrived = true;
        break;
      }
    }
    for (int k = 0; k < 3 && arrived; ++k) Observe();
    const int moved = belief_.FollowHiddenBlocks(robot_.EstimatedPose().z_m);
    std::vector<std::string> poses;
    for (int tag : tags) {
      const SeenPiece& p = belief_.pieces().at(tag);
      poses.push_back(fmt::format("{} {}{} z {:.3f}", tag, p.pose.ToString(),
                                  p.inferred ? " (inferred)" : "", p.z_top_m));
    }
    Emit("perception",
         fmt::format("looked at the {}'s pieces again{}: {}; {} inferred block(s) moved under "
                     "their wedge; {}",
                     d.name, arrived ? "" : " (no viewpoint reached: the last sightings)",
                     fmt::join(poses, ", "), moved,
                     AssembledSite(d, tags) ? "they stand as designed" : "still not as designed"),
         "detected");
  }

  /** The largest part of design @p d whose seen pieces @p tags already stand as the design's
   * among themselves, each with the piece it rests on (LargestStandingSubset, within
   * kAssembledTol_m and kAssembledTolRad), when the whole does not (AssembledSite), or nullopt.
   * Recovery (`partial_assembly`): a set-up fault moved one piece of a ramp fetched assembled —
   * its low wedge 10-20 cm away — while the block and the wedge on it stayed; assembling from
   * scratch picked up the block with the wedge still on it and then lifted all three to place
   * that wedge, 8-9 cm off its target every time. In a design with nothing stacked (a bridge),
   * pieces count when seen joined by their magnets (within kJoinTol_m of flush): a set-up fault
   * left a bridge's block against its first wedge, and lifting the block to place it lifted the
   * wedge too (Exp. II seed 40). */
  std::optional<StandingSubset> PartlyAssembled(const Design& d,
                                                const std::vector<int>& tags) const {
    if (!options_.recovery || d.pieces.size() < 3) return std::nullopt;
    std::vector<SlotAndSighting> slots;
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      const auto it = belief_.pieces().find(tags[k]);
      if (it == belief_.pieces().end()) return std::nullopt;
      slots.push_back({d.pieces[k].pose, it->second.pose, d.pieces[k].kind == PieceKind::kBlock});
    }
    // in a design with nothing stacked (a bridge), pieces seen this close to flush were joined
    // by their magnets (SeenJoined): the only evidence that they stand together
    const std::vector<int> rests_on = RestsOn(d);
    const bool flat = std::all_of(rests_on.begin(), rests_on.end(), [](int r) { return r < 0; });
    return LargestStandingSubset(slots, rests_on, kAssembledTol_m, kAssembledTolRad,
                                 flat ? kJoinTol_m : -1.0);
  }

  /** The tag of the piece of @p tags standing on slot @p k of @p d, or -1. */
  static int CoveringTag(const Design& d, std::size_t k, const std::vector<int>& tags) {
    const std::vector<int> rests_on = RestsOn(d);
    for (std::size_t j = 0; j < rests_on.size() && j < tags.size(); ++j)
      if (rests_on[j] == static_cast<int>(k)) return tags[j];
    return -1;
  }

  /** For each slot of @p d, the slot it stands on (one level down, centred within 2 cm), or -1
   * for the ground. */
  static std::vector<int> RestsOn(const Design& d) {
    std::vector<int> rests_on;
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      int below = -1;
      for (std::size_t j = 0; j < d.pieces.size(); ++j) {
        if (d.pieces[j].level == d.pieces[k].level - 1 &&
            (d.pieces[j].pose.translation() - d.pieces[k].pose.translation()).norm() < 0.02)
          below = static_cast<int>(j);
      }
      rests_on.push_back(below);
    }
    return rests_on;
  }

  /** Where to assemble @p d for the feature at @p feature (ChooseAssemblySite on the current
   * map and grid). @returns nullopt with @p why when no candidate site fits. */
  std::optional<Pose2> ChooseSite(const Design& d, const Pose2& feature, std::string* why) const {
    const map::ElevationMap m = WorkingMap();
    std::vector<Position2> slots;
    for (const Design::Piece& p : d.pieces) slots.push_back(p.pose.translation());
    return ChooseAssemblySite(m, Grid(m), slots, d.length_m, feature, kStance_m, d.name, why);
  }

  /** Whether design @p d from pieces @p tags can be built for the feature at @p feature: its
   * pieces already stand assembled, or ChooseSite finds an assembly site; and the stance from
   * which the structure is placed on the feature is not blocked. Else false with @p why. */
  bool SiteFor(const Design& d, const std::vector<int>& tags, const Pose2& feature,
               std::string* why) const {
    double x_min = 1e9;
    for (const Design::Piece& p : d.pieces) x_min = std::min(x_min, p.pose.x());
    if (d.pieces.size() > 1 && !AssembledSite(d, tags) && !PartlyAssembled(d, tags) &&
        !ChooseSite(d, feature, why))
      return false;
    // by then the pieces of @p tags have been lifted: their cells are the ground they lay on
    map::ElevationMap m = WorkingMap();
    const float z = static_cast<float>(robot_.EstimatedPose().z_m);
    for (int tag : tags) {
      const auto it = belief_.pieces().find(tag);
      if (it == belief_.pieces().end()) continue;
      const map::Index c = m.UncheckedIndexAt(it->second.pose.translation());
      const int r = static_cast<int>(std::ceil(0.07 / m.resolution()));
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const map::Index i(c.x() + dx, c.y() + dy);
          if (m.IsInside(i) && dx * dx + dy * dy <= r * r && std::isfinite(m.at(i))) m.at(i) = z;
        }
      }
    }
    const NavGrid g = Grid(m, tags);
    const Pose2 stance = feature * Pose2(x_min - kStance_m, 0, 0);
    const auto i = m.IndexAt(stance.translation());
    if (!i || g.At(i->x(), i->y()) == NavCell::kBlocked) {
      // with recovery the structure may be placed from a turned stance (turned_stance), when
      // one is free and reached
      const Pose2 target = feature * Pose2(x_min, 0, 0);
      if (options_.recovery && TurnedPlaceStance(target, stance, g)) return true;
      *why = fmt::format("{}: the stance {} from which it would be placed on the feature is {}",
                         d.name, stance.ToString(), i ? "blocked" : "off the map");
      return false;
    }
    return true;
  }

  /** The slot already placed that slot @p k of @p d joins (the nearest one, beside or under it),
   * if any. */
  static std::optional<std::size_t> PlacedNeighbour(const Design& d, std::size_t k,
                                                    const std::vector<std::size_t>& placed) {
    std::optional<std::size_t> best;
    double best_d = 0.09;  // 80 mm pieces: a neighbour's centre is one side length away
    for (const std::size_t j : placed) {
      const double dz = 0.08 * (d.pieces[k].level - d.pieces[j].level);
      const double dist =
          std::hypot((d.pieces[k].pose.translation() - d.pieces[j].pose.translation()).norm(), dz);
      if (dist <= best_d) {
        best_d = dist;
        best = j;
      }
    }
    return best;
  }

  /** Where slot @p k goes so that it abuts slot @p j (piece @p tag_j) where the robot last saw
   * that piece, with 3 mm to spare for the magnets to close. A block, square under quarter turns,
   * is sent in the quarter turn nearest its neighbour's heading, so that an arm error fixed in
   * the gripper's frame (mis-calibrated encoders) moves both pieces alike (unless
   * @p as_designed: then its yaw is the design's). */
  Pose2 AgainstNeighbour(const Design& d, const Pose2& site, std::size_t j, int tag_j,
                         std::size_t k, bool as_designed = false,
                         double spare_m = kMagnetSpare_m) const {
    const SeenPiece& n = belief_.pieces().at(tag_j);
    return AbuttingTarget(n.pose, n.kind == PieceKind::kBlock, site.yaw() + d.pieces[j].pose.yaw(),
                          d.pieces[j].pose.Inverse() * d.pieces[k].pose,
                          d.pieces[k].kind == PieceKind::kBlock, as_designed, spare_m);
  }

  /** The frame of structure @p d as it lies, fitted to the pieces in @p poses (tag -> pose, any
   * common frame): FitStructureFrame. */
  static std::optional<Pose2> FitDesign(const Design& d, const std::vector<int>& tags,
                                        const std::map<int, Pose2>& poses) {
    std::vector<SlotSighting> sightings;
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      const auto it = poses.find(tags[k]);
      if (it == poses.end()) continue;
      sightings.push_back({d.pieces[k].pose, it->second, d.pieces[k].kind == PieceKind::kBlock});
    }
    return FitStructureFrame(sightings);
  }

  /** After lifting a structure by @p near_tag: turns a little and looks, and @returns the pieces
   * of @p tags still lying where they were (the joint to them did not hold); the pieces that came
   * along turned with the robot. A piece whose tag cannot be seen from here is not listed, unless
   * it is in @p doubted (its joint could not be confirmed when it was made) and recovery
   * `look_behind` looks at it from its tag's side; a piece looked at leaves @p doubted. */
  std::vector<int> LeftBehind(const std::vector<int>& tags, int near_tag, const Pose2& frame,
                              const std::map<int, Pose2>& as_built, std::set<int>& doubted) {
    Ensure("drive", "flat", "check the lift");
    const Pose2 lifted_at = robot_.EstimatedPose().pose;
    const double yaw = lifted_at.yaw();
    const BehaviourStatus st = Execute(TurnInPlace{yaw + 0.35}, "turn", "check the lift");
    if (!st.succeeded()) return {};
    std::vector<int> left;
    for (int look = 0; look < 2; ++look) {
      Observe();
      for (int tag : tags) {
        if (tag == near_tag || std::count(left.begin(), left.end(), tag)) continue;
        const SeenPiece& p = belief_.pieces().at(tag);
        if (robot_.Now() - p.seen_s > 0.5) continue;
        if ((p.pose.translation() - (frame * as_built.at(tag)).translation()).norm() < 0.03)
          left.push_back(tag);
      }
    }
    if (!left.empty() || !options_.recovery) return left;
    // recovery (look_behind): a wedge whose joint is in doubt (a piece set against it, unseen,
    // landed farther from flush than the magnets pull: Exp. II seed 188's block, 3.1 cm and 6 deg
    // off, did not join the far wedge, and the bridge went onto the gap without it) and whose tag,
    // on its incline, faces away from the lift was not seen: it is looked at from that side
    for (int tag : tags) {
      if (tag == near_tag || !doubted.count(tag) || looked_behind_ >= kLookBehinds) continue;
      const SeenPiece& p = belief_.pieces().at(tag);
      if (p.kind != PieceKind::kWedge || robot_.Now() - p.seen_s <= 0.5) continue;
      const Pose2 before = frame * as_built.at(tag);
      const Pose2 view = InclineViewpoint(before, kStance_m);
      if (!IsStandable(view.translation())) continue;
      if (!Recover("look_behind",
                   fmt::format("piece {}'s tag was not in view after the lift: look at it from "
                               "{} to tell whether it came along",
                               tag, view.ToString())))
        break;
      ++looked_behind_;
      doubted.erase(tag);  // looked at once: seen or not, it is not looked at again
      if (DriveTo(view.translation(), 0.05, view.yaw(), "check the lift") != Reach::kArrived)
        continue;
      for (int look = 0; look < 2; ++look) Observe();
      const SeenPiece& q = belief_.pieces().at(tag);
      const bool fresh = robot_.Now() - q.seen_s <= 0.5;
      const bool stayed = fresh && StayedWhereItLay(q.pose, before, lifted_at,
                                                    robot_.EstimatedPose().pose, kLookBehind_m);
      Emit("note", fmt::format("piece {} {}", tag,
                               !fresh   ? "not seen from there either: taken to have come along"
                               : stayed ? "still lies where it was: it stayed behind"
                                        : "not where it was: it came along"));
      if (stayed) left.push_back(tag);
    }
    return left;
  }

  /** Sets the carried part of a structure (@p tags but @p left) down against the part that
   * stayed behind: one carried piece beside a piece left behind goes against it as the robot
   * sees it now, the rest of the carried part moves with it rigidly. */
  void Rejoin(const Design& d, const std::vector<int>& tags, const std::vector<int>& left,
              const Pose2& frame, const std::map<int, Pose2>& as_built) {
    std::vector<int> carried;
    std::vector<std::size_t> left_slots;
    for (std::size_t k = 0; k < tags.size(); ++k) {
      if (std::count(left.begin(), left.end(), tags[k])) {
        left_slots.push_back(k);
      } else {
        carried.push_back(tags[k]);
      }
    }
    for (int tag : carried) {
      belief_.mutable_pieces()[tag].carried = true;
      ClearUnder(tag);
    }
    auto slot = [&](int tag) {
      return static_cast<std::size_t>(std::find(tags.begin(), tags.end(), tag) - tags.begin());
    };
    std::optional<Pose2> move;
    for (int c : carried) {
      if (const auto l = PlacedNeighbour(d, slot(c), left_slots)) {
        const Pose2 desired = AgainstNeighbour(d, frame, *l, tags[*l], slot(c), true);
        move = desired * (frame * as_built.at(c)).Inverse();
        break;
      }
    }
    const int ref = *std::min_element(carried.begin(), carried.end());
    const Pose2 now = frame * as_built.at(ref);
    const Pose2 target = move ? *move * now : now;
    const Pose2 stance = frame * Pose2(d.pieces[slot(ref)].pose.x() - kStance_m, 0, 0);
    PlaceAt(ref, target, stance, "placeStructure", carried, kJoinTol_m, kJoinTolRad, Learn::kIfOff);
  }

  /** The frame of structure @p d as it lies, fitted to its pieces seen in the last half second
   * (two or more, or a wedge, whose heading is whole), or nullopt. */
  std::optional<Pose2> FitFresh(const Design& d, const std::vector<int>& tags) const {
    std::map<int, Pose2> fresh;
    bool wedge_seen = false;
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      const SeenPiece& p = belief_.pieces().at(tags[k]);
      if (robot_.Now() - p.seen_s > 0.5 || p.sightings == 0) continue;
      fresh[tags[k]] = p.pose;
      wedge_seen = wedge_seen || d.pieces[k].kind == PieceKind::kWedge;
    }
    if (fresh.size() < 2 && !wedge_seen) return std::nullopt;
    return FitDesign(d, tags, fresh);
  }

  /** Drives to the foot of a placed structure lying at @p lies (its near piece's centre at
   * @p x_min along its axis), facing along it, from where the robot starts onto it: 20 cm before
   * its near end. When that start cannot be reached on the robot's map (its cell blocked: the
   * robot's own footprint, an edge felt there, a piece seen near it), recovery tries starts
   * further back and nearer along the same axis (`alternative_stance`). @returns the run-up (the
   * start's distance before the near end) of the start reached, or nullopt. */
  std::optional<double> ReachFoot(const Pose2& lies, double x_min, const std::string& action) {
    const Pose2 nominal = lies * Pose2(x_min - 0.04 - kRunUp_m, 0, 0);
    if (DriveTo(nominal.translation(), 0.02, nominal.yaw(), action) == Reach::kArrived)
      return kRunUp_m;
    for (const double run_up : kAlternativeRunUps_m) {
      const Pose2 start = lies * Pose2(x_min - 0.04 - run_up, 0, 0);
      if (!Recover("alternative_stance",
                   fmt::format("the start {} before the structure is out of reach; try {} "
                               "({:.2f} m before it)",
                               nominal.ToString(), start.ToString(), run_up)))
        return std::nullopt;
      if (DriveTo(start.translation(), 0.02, start.yaw(), action) == Reach::kArrived) return run_up;
    }
    return std::nullopt;
  }

  /** After a crossing or climb stopped on the structure: drives straight back to @p start, the
   * way it came (the cells of a structure are not level ground on the robot's map, so no path is
   * planned over them), when the robot stands above the ground @p foot_z of the structure's foot.
   * Recovery (`back_off`). */
  void BackOff(const Pose2& start, double foot_z, const std::string& action) {
    const PoseEstimate est = robot_.EstimatedPose();
    if (est.z_m - foot_z <= options_.navigation.level_tolerance_m) return;  // DriveTo plans
    if (!Recover("back_off", fmt::format("stopped on the structure {:.3f} m above its foot; back "
                                         "down to {}",
                                         est.z_m - foot_z, start.ToString())))
      return;
    Ensure("drive", "flat", action);
    DriveAlongPath cmd;
    cmd.waypoints = {start.translation()};
    cmd.final_yaw_rad = start.yaw();
    const BehaviourStatus st = Execute(cmd, "drive", action);
    if (!st.succeeded() && st.failure != FailureReason::kDropAhead &&
        st.failure != FailureReason::kBlockedByLedge)
      Observe();
  }

  /** After a crossing stopped on a bridge: reverses straight back along the robot's heading by
   * how far it came from @p start, when it stands above the ground @p foot_z of the bridge's
   * foot (recovery `back_off`). A drive to @p start would first turn in place on the bridge's
   * 8 cm top, and the wheels met its edge there (seed 9: a wheel slip of 4 deg during the
   * crossing stopped it at the bridge's side; turned round on the block it read a 5.5 cm drop
   * at the wedge and never got off). */
  void BackOffBridge(const Pose2& start, double foot_z, const library::Behaviour& b,
                     const std::string& action) {
    const PoseEstimate est = robot_.EstimatedPose();
    if (est.z_m - foot_z <= options_.navigation.level_tolerance_m) return;  // DriveTo plans
    const Position2 heading(std::cos(est.pose.yaw()), std::sin(est.pose.yaw()));
    const double back = std::max(0.0, (est.pose.translation() - start.translation()).dot(heading));
    if (!Recover("back_off", fmt::format("stopped on the bridge {:.3f} m above its foot; reverse "
                                         "{:.2f} m along it toward {}",
                                         est.z_m - foot_z, back, start.ToString())))
      return;
    const BehaviourStatus st = Execute(CrossBridge{est.pose, -back}, b.name, action);
    if (!st.succeeded()) Observe();
  }

  /** After a climb stopped on a ramp: reverses straight down it to @p start, facing up the ramp
   * as it was (turned round on a ramp's top, the robot reads the way down as a drop and stops),
   * when it stands above the ground @p foot_z of the ramp's foot. Recovery (`back_off`). */
  void BackDownRamp(const Pose2& start, double foot_z, const std::string& action) {
    const PoseEstimate est = robot_.EstimatedPose();
    if (est.z_m - foot_z <= options_.navigation.level_tolerance_m) return;  // DriveTo plans
    const double back = (est.pose.translation() - start.translation()).norm();
    if (!Recover("back_off", fmt::format("stopped on the ramp {:.3f} m above its foot; reverse "
                                         "{:.2f} m down it to {}",
                                         est.z_m - foot_z, back, start.ToString())))
      return;
    const library::Behaviour& b =
        Ensure(Requirement(action), Env("ramp", "incline_deg", 45.0), action);
    BehaviourStatus st = Execute(ClimbRamp{est.pose, -back}, b.name, action);
    // recovery: a command lost on the way down left the robot on the ramp (seeds 131, 135: the
    // ramp was then to be lifted from on top of it, "no room to reach piece 11"); reverse the
    // rest of the way from where it now is, at most max_retries times
    for (int attempt = 0; !st.succeeded() && st.failure == FailureReason::kLostCommand &&
                          attempt < options_.max_retries;
         ++attempt) {
      const PoseEstimate now = robot_.EstimatedPose();
      if (now.z_m - foot_z <= options_.navigation.level_tolerance_m) break;
      const double rest = (now.pose.translation() - start.translation()).norm();
      if (!Recover("retry_back_off", fmt::format("{} on the way down, {:.3f} m above the foot: "
                                                 "reverse the remaining {:.2f} m",
                                                 st.message, now.z_m - foot_z, rest)))
        break;
      st = Execute(ClimbRamp{now.pose, -rest}, b.name, action);
    }
    if (!st.succeeded()) Observe();
  }

  /** The landmark (the drawers' label) seen now, in three fresh front frames (not the belief's
   * mean of all its sightings): its blob within 0.3 m of @p near in each frame that shows it. */
  std::vector<Position2> SightLandmark(const Eigen::Vector3d& near) {
    std::vector<Position2> seen;
    const perception::ColorClass pink = perception::PinkClass();
    for (int k = 0; k < 3; ++k) {
      const RgbdFrame f = sensors_.CaptureFront();
      for (const perception::Blob& b :
           perception::DetectBlobs(f, {pink}, options_.belief.min_blob_px)) {
        if (!b.position_world ||
            (b.position_world->head<2>() - near.head<2>()).norm() > kMaxDrift_m)
          continue;
        seen.push_back(b.position_world->head<2>());
        break;
      }
    }
    return seen;
  }

  /** The drawers seen now in up to three fresh front frames: the label's blob within 0.3 m of
   * @p near and the line of the fronts around it (depth pixels 0.24-0.68 m up, above the open
   * lowest drawer and below the desk's top, within 0.22 m of the label: FitFrontLine). @returns
   * the per-axis median of the label's positions and the median of the fronts' normals, from
   * frames that showed both (at least two), else nullopt. */
  std::optional<DrawerSighting> SightDrawers(const Eigen::Vector3d& near) {
    std::vector<Position2> labels;
    std::vector<double> yaws, offsets;
    const perception::ColorClass pink = perception::PinkClass();
    for (int k = 0; k < 3; ++k) {
      const RgbdFrame f = sensors_.CaptureFront();
      std::optional<Position2> label;
      for (const perception::Blob& b :
           perception::DetectBlobs(f, {pink}, options_.belief.min_blob_px)) {
        if (!b.position_world ||
            (b.position_world->head<2>() - near.head<2>()).norm() > kMaxDrift_m)
          continue;
        label = b.position_world->head<2>();
        break;
      }
      if (!label) continue;
      std::vector<Position2> pts;
      for (int v = 0; v < f.depth.height; v += 2) {
        for (int u = 0; u < f.depth.width; u += 2) {
          const float d = f.depth.at(u, v);
          if (!std::isfinite(d) || d <= 0) continue;
          const Eigen::Vector3d w = f.world_from_camera * (d * f.intrinsics.Ray(u, v));
          if (w.z() < 0.24 || w.z() > 0.68 || (w.head<2>() - *label).norm() > 0.22) continue;
          pts.push_back(w.head<2>());
        }
      }
      const Position2 toward = *label - f.world_from_camera.translation().head<2>();
      const std::optional<FrontLine> line = FitFrontLine(pts, toward, 40, 0.2);
      if (!line || line->rms_m > 0.01) continue;
      labels.push_back(*label);
      yaws.push_back(std::atan2(line->normal.y(), line->normal.x()));
      offsets.push_back((*label - line->point).dot(line->normal));  // label before the line
    }
    if (labels.size() < 2) return std::nullopt;
    const std::optional<Position2> median = LandmarkDrift(Position2(0, 0), labels, 2, 0.0, 1e9);
    if (!median) return std::nullopt;
    std::sort(offsets.begin(), offsets.end());
    const double yaw = MedianHeading(yaws);
    const Position2 n(std::cos(yaw), std::sin(yaw));
    return DrawerSighting{*median, yaw, *median - offsets[offsets.size() / 2] * n};
  }

  /** Recovery (`face_label`, Experiment I): the drawers' fronts were not seen around the label
   * from the relocalization's viewpoint, reached by an estimate that drifted (seed 118: 26 cm
   * and 14 degrees after a lost command; the label alone then moved the ledge, not turned it,
   * and the ramp went beside the drawer four times). When the label itself is seen (two of
   * three fresh frames), the robot turns to face it where it appears and sights the drawers
   * again (SightDrawers): the fronts' line then gives the heading as well. Once per
   * relocalization. @returns the sighting, or nullopt. */
  std::optional<DrawerSighting> SightDrawersFacingLabel(const Eigen::Vector3d& near) {
    if (!options_.recovery) return std::nullopt;
    const std::optional<Position2> label =
        LandmarkDrift(Position2(0, 0), SightLandmark(near), 2, 0.0, 1e9);
    if (!label) return std::nullopt;
    const Position2 d = *label - robot_.EstimatedPose().pose.translation();
    const double yaw = std::atan2(d.y(), d.x());
    if (!Recover("face_label",
                 fmt::format("the drawers' fronts not seen around the label at {:.3f}, {:.3f}: "
                             "turn {:+.1f} deg to face it and look again",
                             label->x(), label->y(),
                             RadToDeg(AngleDifference(yaw, robot_.EstimatedPose().pose.yaw())))))
      return std::nullopt;
    Ensure("drive", "flat", "placeStructure");
    const BehaviourStatus st = Execute(TurnInPlace{yaw}, "turn", "placeStructure");
    if (!st.succeeded()) return std::nullopt;
    return SightDrawers(Eigen::Vector3d(label->x(), label->y(), near.z()));
  }

  /** Recovery (`far_label`, Experiment I): neither the drawers nor their label were seen within
   * kMaxDrift_m of the map's label @p near from the relocalization's viewpoint: the estimate
   * drifted further than that (seeds 74, 125: a wheel slip of 20 deg unseen by odometry, or a
   * lost command, left it 54-56 cm and 18-38 deg off while the ramp was carried; the label was
   * then at the edge of the camera's view or out of it, and the ramp was set by the map, in the
   * middle of the floor). The robot turns in place to kFarLabelYaws about its heading, looking
   * in three fresh frames each time for a pink label at the label's height (within 0.1 m)
   * within kFarLabel_m of the map's; seen in two of them (FarLabelSeen), it faces it and sights
   * the drawers around it (SightDrawers): the label and the fronts, turned at most
   * kFarLabelTurnRad from their reference sighting, give the drift. Twice a mission.
   * @returns the sighting, or nullopt. */
  std::optional<DrawerSighting> SightFarDrawers(const Eigen::Vector3d& near) {
    if (!options_.recovery || far_labels_ >= 2 || !ledge_ref_) return std::nullopt;
    if (!Recover("far_label",
                 fmt::format("neither the drawers nor their label seen within {:.2f} m of the "
                             "map's label at {:.3f}, {:.3f}: look for it up to {:.2f} m off, "
                             "turning in place",
                             kMaxDrift_m, near.x(), near.y(), kFarLabel_m)))
      return std::nullopt;
    ++far_labels_;
    const double yaw0 = robot_.EstimatedPose().pose.yaw();
    const perception::ColorClass pink = perception::PinkClass();
    std::optional<Position2> label;
    for (const double dyaw : kFarLabelYaws) {
      if (dyaw != 0.0) {
        Ensure("drive", "flat", "placeStructure");
        if (!Execute(TurnInPlace{yaw0 + dyaw}, "turn", "placeStructure").succeeded()) continue;
      }
      std::vector<std::vector<Eigen::Vector3d>> frames;
      for (int k = 0; k < 3; ++k) {
        const RgbdFrame f = sensors_.CaptureFront();
        std::vector<Eigen::Vector3d> blobs;
        for (const perception::Blob& b :
             perception::DetectBlobs(f, {pink}, options_.belief.min_blob_px))
          if (b.position_world) blobs.push_back(*b.position_world);
        frames.push_back(std::move(blobs));
      }
      label = FarLabelSeen(frames, near, kFarLabel_m, 0.10, 2);
      if (label) break;
    }
    if (!label) {
      Emit("note", "the drawers' label was not seen turning in place: placing by the map");
      return std::nullopt;
    }
    const Position2 d = *label - robot_.EstimatedPose().pose.translation();
    Ensure("drive", "flat", "placeStructure");
    if (!Execute(TurnInPlace{std::atan2(d.y(), d.x())}, "turn", "placeStructure").succeeded())
      return std::nullopt;
    const std::optional<DrawerSighting> now =
        SightDrawers(Eigen::Vector3d(label->x(), label->y(), near.z()));
    if (!now || (now->label - ledge_ref_->label).norm() > kFarLabel_m ||
        std::abs(AngleDifference(now->front_yaw, ledge_ref_->front_yaw)) > kFarLabelTurnRad) {
      Emit("note", fmt::format("the label seen at {:.3f}, {:.3f}, but not the drawers' fronts "
                               "around it (or turned too far): placing by the map",
                               label->x(), label->y()));
      return std::nullopt;
    }
    return now;
  }

  /** Closed loop before the carried ramp is set down (Experiment I; always on, not recovery):
   * the estimate drifts 3-12 cm and up to 11 degrees while the ramp is carried (no tag is in view),
   * so the ledge is located again in the estimate's frame now. The robot looks at the drawers from
   * kDrawerView_m before the label, square to their fronts, in three fresh frames: the label and
   * the fronts' line (SightDrawers). The drift since the ledge was mapped is the rigid motion that
   * takes the label and the fronts' normal as seen then to as seen now (LandmarkPoseDrift); the
   * ledge @p mapped moves with it, and its edge along the normal is put where the drawer's open
   * end is: the fronts' line less the pull (DrawerEdge), which the camera sees within millimetres
   * where the map's edge cells are 2 cm. With only the label seen, its shift alone moves the
   * ledge. Logged as a `relocalized` perception event. @returns the ledge's pose now, or nullopt
   * when the drawers were not seen (then the map's). */
  std::optional<Pose2> RelocalizeLedge(const Pose2& mapped) {
    if (!ledge_landmark_) return std::nullopt;
    // the camera's depth starts at 0.6 m: the placing stance is nearer than that to the label;
    // the label is looked at square to the drawers' front, from as far as when the ledge was
    // mapped (the same view: the same systematic errors)
    const Position2 n = drawer_normal_.value_or(mapped.Heading());
    const Position2 mapped_label = ledge_ref_ ? ledge_ref_->label : ledge_landmark_->head<2>();
    // after far_label moved the map, the drawers are looked for where it saw them
    const Position2 expect = far_drift_ ? *far_drift_ * mapped_label : mapped_label;
    const Position2 view = expect - kDrawerView_m * n;
    if (DriveTo(view, 0.05, std::atan2(n.y(), n.x()), "placeStructure") != Reach::kArrived)
      return std::nullopt;
    std::optional<Pose2> drift;
    std::optional<DrawerSighting> now;
    const Eigen::Vector3d near(expect.x(), expect.y(), ledge_landmark_->z());
    const double expect_yaw =
        ledge_ref_ ? ledge_ref_->front_yaw + far_drift_.value_or(Pose2()).yaw() : 0.0;
    if (ledge_ref_) {
      now = SightDrawers(near);
      if (!now) now = SightDrawersFacingLabel(near);  // recovery: face_label
      const DrawerMatch match =
          now ? MatchDrawerSighting(expect, expect_yaw, now->label, now->front_yaw, kMaxDrift_m,
                                    kMaxDriftRad, kMaxTurnedFrontsRad)
              : DrawerMatch::kOther;
      if (match == DrawerMatch::kDrift ||
          (match == DrawerMatch::kTurned &&
           Recover("turned_fronts",
                   fmt::format("the drawers' fronts, seen around the label, face {:+.1f} deg "
                               "from their reference sighting (more than the {:.0f} deg of a "
                               "drift alone): the estimate's heading drifted before and since; "
                               "relocalize by them",
                               RadToDeg(AngleDifference(now->front_yaw, expect_yaw)),
                               RadToDeg(kMaxDriftRad))))) {
        drift =
            LandmarkPoseDrift(ledge_ref_->label, ledge_ref_->front_yaw, now->label, now->front_yaw);
      } else {
        now.reset();
      }
    }
    if (!drift) {
      // the label alone: its shift, no turn
      const std::optional<Position2> shift =
          LandmarkDrift(expect, SightLandmark(near), 2, 0.0, kMaxDrift_m);
      if (shift) drift = Pose2(*shift, 0.0) * far_drift_.value_or(Pose2());
    }
    if (!drift && ledge_ref_) {
      // recovery (far_label): nothing within kMaxDrift_m of the map's label
      if (const std::optional<DrawerSighting> far = SightFarDrawers(near)) {
        now = far;
        drift =
            LandmarkPoseDrift(ledge_ref_->label, ledge_ref_->front_yaw, now->label, now->front_yaw);
        // what the map holds moves with the drift: the drawers, the floor and the edges felt
        // as the robot would see them now (its stance and the ramp's foot are planned there)
        const Pose2 move = *drift * far_drift_.value_or(Pose2()).Inverse();
        const std::vector<std::ptrdiff_t> src = MovedCellSources(belief_.map(), move);
        belief_.MoveAll(move);
        std::vector<std::uint8_t> felt(felt_.size(), 0);
        for (std::size_t k = 0; k < felt.size() && k < src.size(); ++k)
          if (src[k] >= 0) felt[k] = felt_[static_cast<std::size_t>(src[k])];
        felt_ = std::move(felt);
        far_drift_ = *drift;
      }
    }
    if (!drift) return std::nullopt;
    Pose2 ledge = *drift * mapped;
    if (now && ledge_pull_ > 0)
      ledge = DrawerEdge(now->front_point, now->front_yaw, ledge_pull_, ledge.translation());
    const Position2 shift = *drift * mapped_label - mapped_label;
    Emit("perception",
         fmt::format("relocalized by the drawers' label{}: it appears ({:+.3f}, {:+.3f}) m and "
                     "{:+.1f} deg from where the map that located the ledge saw it; the ledge, "
                     "mapped at {}, is now at {}{}",
                     now ? " and fronts" : "", shift.x(), shift.y(), RadToDeg(drift->yaw()),
                     mapped.ToString(), ledge.ToString(),
                     now ? fmt::format(" (the drawer's open end {:.2f} m before the fronts; "
                                       "moved with the map's edge: {})",
                                       ledge_pull_, (*drift * mapped).ToString())
                         : std::string()),
         "detected");
    // the drawers, too, are where they appear now (opening drawer 2, inspecting)
    relocalized_label_ = *drift * mapped_label;
    // the drift is since the reference sighting, not since the last relocalization: it turns the
    // normal as it was then (recovery re-places a ramp up to three times; turned by each drift in
    // turn, the normal was 36 degrees off the fronts by the fourth, and drawer 2 out of reach)
    if (drawer_normal_)
      drawer_normal_ = Pose2(0, 0, drift->yaw()) * normal_at_ref_.value_or(*drawer_normal_);
    return ledge;
  }

  /** A ledge with no landmark (a platform's side, not Experiment I's drawers), located again
   * before the carried ramp is set against it: no tag is in view while the ramp is carried, and
   * the estimate drifts 3-5 cm in the minutes since the map located the ledge (the ramp's top
   * was set 8 cm short of a platform, and the climb met the drop). The robot looks at the edge
   * from kLedgeView_m before it along the feature's axis, in kLedgeViewFrames fresh front frames
   * fused into a map of their own (FreshFrontMap), and fits the edge there (FitLedgeEdge) at the
   * top's height (the robot's ground plus the ledge's measured height @p height_m): the edge as
   * it lies in the estimate's frame now. Logged as a `perception` event. @returns the ledge's
   * pose now, or nullopt (viewpoint not reached, the edge not fitted, or fitted more than
   * kLedgeRelookMax_m / 12 deg from @p mapped: then the map's). */
  std::optional<Pose2> RelookLedge(const Pose2& mapped, double height_m) {
    if (ledge_landmark_) return std::nullopt;
    const Pose2 view = mapped * Pose2(-kLedgeView_m, 0, 0);
    if (DriveTo(view.translation(), 0.05, view.yaw(), "placeStructure") != Reach::kArrived)
      return std::nullopt;
    const map::ElevationMap fresh = FreshFrontMap(kLedgeViewFrames, /*own_ground=*/false);
    const double top = robot_.EstimatedPose().z_m + height_m;
    const std::optional<Pose2> edge = FitLedgeEdge(fresh, mapped, top);
    if (!edge) {
      Emit("note", fmt::format("the ledge at {} was not fitted in {} fresh frames: placing by the "
                               "map",
                               mapped.ToString(), kLedgeViewFrames));
      return std::nullopt;
    }
    const Pose2 moved = mapped.Inverse() * *edge;
    if (moved.translation().norm() > kLedgeRelookMax_m || std::abs(moved.yaw()) > DegToRad(12.0)) {
      Emit("note", fmt::format("the ledge fitted at {} in fresh frames is too far from the map's "
                               "{}: placing by the map",
                               edge->ToString(), mapped.ToString()));
      return std::nullopt;
    }
    Emit("perception",
         fmt::format("ledge seen again in {} fresh frames from {:.2f} m: its edge at {} "
                     "({:+.3f} m along, {:+.3f} m across, {:+.1f} deg from the map's {})",
                     kLedgeViewFrames, kLedgeView_m, edge->ToString(), moved.x(), moved.y(),
                     RadToDeg(moved.yaw()), mapped.ToString()),
         "detected");
    return edge;
  }

  /** Recovery (`replace_ramp`, Experiment I): a climb stopped by the ramp (a drop ahead: its top
   * short of the ledge; a step: into the drawer's front or off its line) or a foot that cannot be
   * reached: the robot, backed off, lifts the ramp again by its near piece @p near_tag, locates
   * the ledge again (RelocalizeLedge) and sets the ramp down against it — 3 cm further toward
   * the ledge after a drop, 2 cm further back after a step (ramp_short_m_, kept within -6..5
   * cm) — then climbs along where it now lies. After a step, where the wheels felt it
   * (@p felt_step: kStepFront_m ahead of the pose where the climb stopped, estimate) says how far
   * the ledge the ramp was set against (ramp_ledge_) lies beyond the real one (`felt_ledge`: a
   * front camera mounted 5 cm off along its axis shows the drawers' fronts, and so the ledge,
   * 5 cm off; 2 cm steps, kept within 5 cm, left the ramp in the drawer three times): the ramp's
   * top is then set kRampShort_m short of the felt step (kept within 15 cm), when that is further
   * back than the 2 cm step. At most three times a mission; off without recovery.
   * @returns where the ramp lies now (fitted to its pieces seen), or nullopt when not re-placed. */
  std::optional<Pose2> ReplaceRamp(const Design& d, const Plan& plan, int near_tag, int ref_tag,
                                   const Pose2& axis, const Pose2& ref_in_structure, double x_min,
                                   FailureReason why,
                                   std::optional<Position2> felt_step = std::nullopt,
                                   double stopped_above_foot_m = 0.0) {
    if (d.kind != "ramp" || d.pieces.size() < 2 || !ledge_landmark_ || replaced_ramp_ >= 3)
      return std::nullopt;
    // a drop means a gap wider than the 3 cm the wheels bridge: at least that much nearer (a
    // camera mounted off along its axis biases the ledge seen by as much as 5 cm)
    const double step = why == FailureReason::kDropAhead        ? -0.03
                        : why == FailureReason::kBlockedByLedge ? 0.02
                                                                : 0.0;
    // once the felt step placed it, the ramp's top may stay further back than 5 cm
    double short_of = std::clamp(ramp_short_m_ + step, -0.06, felt_ledge_ ? kMaxRampShort_m : 0.05);
    if (why == FailureReason::kBlockedByLedge && felt_step && ramp_ledge_) {
      const std::optional<double> measured = RampShortOfFeltStep(
          *ramp_ledge_, *felt_step, stopped_above_foot_m, kRampShort_m, kBlockSide_m);
      const double before = -(ramp_ledge_->Inverse() * *felt_step).x();
      // felt_ledge acts only through replace_ramp: logged only when that is accepted (review)
      if (measured && *measured > short_of && CanRecover("replace_ramp") &&
          Recover("felt_ledge",
                  fmt::format("the climb met a step {:.3f} m before the ledge's edge as located "
                              "(at {:.3f}, {:.3f}; stopped {:.3f} m up): the ramp's top goes "
                              "{:.3f} m short of that edge",
                              before, felt_step->x(), felt_step->y(), stopped_above_foot_m,
                              *measured))) {
        short_of = std::min(*measured, kMaxRampShort_m);
        felt_ledge_ = true;
      }
    }
    if (!Recover("replace_ramp",
                 fmt::format("the climb {}: lift the {} again and set it against the ledge {:.3f} "
                             "m short of its edge",
                             why == FailureReason::kDropAhead        ? "met a drop at the top"
                             : why == FailureReason::kBlockedByLedge ? "was stopped by a step"
                                                                     : "could not start",
                             d.name, short_of)))
      return std::nullopt;
    ++replaced_ramp_;
    ramp_short_m_ = short_of;
    Observe();
    PickUp(near_tag, "pickUpStructure");
    for (int tag : plan.tags) {
      belief_.mutable_pieces()[tag].carried = true;
      ClearUnder(tag);
    }
    const Pose2 feature = RelocalizeLedge(plan.pose).value_or(plan.pose);
    ramp_ledge_ = feature;
    const Pose2 target =
        feature * Pose2(-ramp_longer_ - short_of, 0, 0) * axis.Inverse() * ref_in_structure;
    const Pose2 stance = feature * Pose2(x_min - kStance_m, 0, 0);
    const Pose2 back =
        target.Inverse() * feature * Pose2(-kRampBackOff_m, 0, 0) * feature.Inverse() * target;
    const PlaceCheck c = PlaceAt(ref_tag, target, stance, "placeStructure", plan.tags, kPlaceTol_m,
                                 kPlaceTolRad, Learn::kAlways, back);
    const std::optional<Pose2> lies = FitFresh(d, plan.tags);
    const Pose2 frame = lies     ? *lies * axis.Inverse()
                        : c.seen ? belief_.pieces().at(ref_tag).pose * ref_in_structure.Inverse()
                                 : feature * axis.Inverse();
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      SeenPiece& p = belief_.mutable_pieces()[plan.tags[k]];
      if (robot_.Now() - p.seen_s > 0.5) p.pose = frame * d.pieces[k].pose;
    }
    Emit("structure", fmt::format("{} placed again at {}", d.name, feature.ToString()), d.name,
         "placed");
    return frame * axis;
  }

  /** Recovery (`replace_bridge`, Experiment II): a crossing stopped at a drop on the near table
   * (@p stopped, level with the bridge's foot @p foot_z), the bridge @p lies as seen now (FitFresh)
   * with its near end beyond the edge the wheels felt there (kFeltFront_m ahead of the pose): it
   * was set down on the far side, not across the gap (a drift of the estimate while it was
   * carried, or `felt_edge` trusting a drop felt elsewhere: seed 191, its near end 10 cm beyond
   * the edge). Its pieces seen at the near table's height or above (a bridge that fell in is
   * out of reach), it is lifted by its near piece @p near_tag and set down moved along its own
   * axis so that its near end rests before the felt edge by half what it is longer than the gap
   * on the map (BridgeShiftToFeltEdge). Twice a mission; off without recovery. @returns where it
   * lies now (fitted to its pieces seen), or nullopt when not re-placed. */
  std::optional<Pose2> ReplaceBridge(const Design& d, const Plan& plan, int near_tag, int ref_tag,
                                     const Pose2& lies, const Pose2& stopped, double foot_z) {
    if (replaced_bridge_ >= 2) return std::nullopt;
    double x0 = 1e9, x1 = -1e9;
    for (const Design::Piece& p : d.pieces) {
      x0 = std::min(x0, p.pose.x() - 0.04);
      x1 = std::max(x1, p.pose.x() + 0.04);
    }
    // the pieces seen now (FitFresh fitted the frame to them) stand on a table, not in the gap
    for (int tag : plan.tags) {
      const SeenPiece& p = belief_.pieces().at(tag);
      if (robot_.Now() - p.seen_s <= 0.5 && p.z_top_m < foot_z - 0.02) return std::nullopt;
    }
    const Position2 felt = stopped * Position2(kFeltFront_m, 0.0);
    const std::optional<double> shift =
        BridgeShiftToFeltEdge(lies, x0, x1, plan.size_m, felt, stopped.yaw());
    if (!shift) return std::nullopt;
    if (!Recover(
            "replace_bridge",
            fmt::format("the crossing met the gap's edge at {:.3f}, {:.3f}, {:.3f} m before "
                        "the {}'s near end as seen now: lift it and set it {:.3f} m back "
                        "along its axis",
                        felt.x(), felt.y(), -((lies.Inverse() * felt).x() - x0), d.name, -*shift)))
      return std::nullopt;
    ++replaced_bridge_;
    const Pose2 moved = lies * Pose2(*shift, 0.0, 0.0);
    const Pose2 ref_now = belief_.pieces().at(ref_tag).pose;
    PickUp(near_tag, "pickUpStructure");
    for (int tag : plan.tags) {
      belief_.mutable_pieces()[tag].carried = true;
      ClearUnder(tag);
    }
    const Pose2 target = moved * lies.Inverse() * ref_now;
    const Pose2 stance = moved * Pose2(x0 + 0.04 - kStance_m, 0, 0);
    PlaceAt(ref_tag, target, stance, "placeStructure", plan.tags, kPlaceTol_m, kPlaceTolRad,
            Learn::kNever);
    const Pose2 now = FitFresh(d, plan.tags).value_or(moved);
    const Pose2 frame = now * lies.Inverse();
    for (int tag : plan.tags) {
      SeenPiece& p = belief_.mutable_pieces()[tag];
      if (robot_.Now() - p.seen_s > 0.5) p.pose = frame * p.pose;
    }
    Emit("structure", fmt::format("{} placed again at {}", d.name, now.ToString()), d.name,
         "placed");
    return now;
  }

  /** Chooses a structure for characterization @p snap (Choose) and, if there is one, marks its
   * feature chosen and builds it. @returns false with @p why when nothing can be built. */
  bool ChooseAndBuild(int snap, const Position2& goal, std::string* why) {
    std::optional<Plan> plan = Choose(snap, goal, why);
    if (!plan) return false;
    gap_look_.reset();
    if (plan->design && plan->design->kind == "bridge" && remeasured_ < 2) {
      // recovery: the gap's width decides the bridge, and the map it was measured on mixes
      // frames from poses minutes apart (and the robot's own footprint at the edge): measure it
      // again in fresh frames from one viewpoint before building
      if (const std::optional<int> fresh = RemeasureGap(*plan, snap, goal)) {
        std::string fresh_why;
        min_gap_m_ = plan->size_m;
        fresh_wider_m_ = 0.0;
        std::optional<Plan> again = Choose(*fresh, goal, &fresh_why);
        min_gap_m_.reset();
        // the fresh look samples the near edge more sparsely (its table is seen at a grazing
        // angle from 0.7 m): it decides only when it shows the gap wider by more than that
        if (again && again->design && again->size_m > plan->size_m + kGapRemeasureTol_m) {
          Emit("note",
               fmt::format("re-measured {:.3f} m wide (was {:.3f} m): {} across the gap "
                           "at {} (was {} at {})",
                           again->size_m, plan->size_m, again->design->name, again->pose.ToString(),
                           plan->design->name, plan->pose.ToString()));
          plan = again;
          snap = *fresh;
        } else if (!again && fresh_wider_m_ > plan->size_m + kGapRemeasureTol_m) {
          // the two looks disagree and the fresh one fits no bridge (its own table's edge
          // unseen, say): the gap may be wider than the first look says, so the longest bridge
          // the pieces allow that rests on both sides of a gap kGapDoubt_m wider
          min_gap_m_ = plan->size_m + kGapDoubt_m;
          std::string doubt_why;
          std::optional<Plan> longer = Choose(snap, goal, &doubt_why);
          min_gap_m_.reset();
          Emit("note", fmt::format("the fresh look measured {:.3f} m against {:.3f} m and fits "
                                   "no bridge ({}): {}",
                                   fresh_wider_m_, plan->size_m, fresh_why,
                                   longer && longer->design
                                       ? fmt::format("{} for a gap up to {:.3f} m instead of {}",
                                                     longer->design->name,
                                                     plan->size_m + kGapDoubt_m, plan->design->name)
                                       : "keeping " + plan->design->name));
          if (longer && longer->design) plan = longer;
        } else {
          Emit("note", fmt::format("the fresh look {}: keeping {} for the {:.3f} m gap",
                                   again ? fmt::format("measured {:.3f} m", again->size_m)
                                         : "gave no plan (" + fresh_why + ")",
                                   plan->design->name, plan->size_m));
        }
      }
    }
    // recovery: a bridge at its limit on a gap the camera may read too wide
    snap = RecalibrateBeforeBuilding(snap, goal, &*plan);
    result_.characterizations[snap].chosen_feature = plan->feature;
    if (plan->unaided) {
      ClimbUnaided(*plan, snap);
    } else {
      Build(*plan, snap, goal);
    }
    return true;
  }

  /** Recovery (`remeasure_gap`, re-perceive before building): drives to kGapView_m before the
   * gap of @p plan, facing across it, and fuses kGapViewFrames fresh front frames into a map of
   * their own (the belief's geometry, nothing else in it): from one viewpoint both edges are seen
   * in the same frames, so an error of the pose estimate moves both alike and the width stays.
   * @returns the index of a new characterization snapshot: that of @p snap with the fresh map
   * (its regions and features kept), or nullopt (recovery off, or the viewpoint not reached). */
  std::optional<int> RemeasureGap(const Plan& plan, int snap, const Position2& goal) {
    const Pose2 view = plan.pose * Pose2(-kGapView_m, 0, 0);
    if (!Recover("remeasure_gap",
                 fmt::format("measure the {:.3f} m gap at {} again in fresh frames from {:.2f} m "
                             "before it",
                             plan.size_m, plan.pose.ToString(), kGapView_m)))
      return std::nullopt;
    ++remeasured_;
    // facing the goal across the gap, else along the feature's axis (which a map that misled
    // the measurement may have turned off the gap's normal), else as the robot faces now
    const Position2 c = plan.pose.translation();
    const double to_goal = std::atan2(goal.y() - c.y(), goal.x() - c.x());
    // then (near a table's corner none of those may stand on the table) turned from the goal's
    // direction by up to 45 degrees: the gap is still in view across the camera's 60 degrees
    const std::vector<double> yaws{to_goal,
                                   view.yaw(),
                                   robot_.EstimatedPose().pose.yaw(),
                                   to_goal + DegToRad(15),
                                   to_goal - DegToRad(15),
                                   to_goal + DegToRad(30),
                                   to_goal - DegToRad(30),
                                   to_goal + DegToRad(45),
                                   to_goal - DegToRad(45)};
    bool arrived = false;
    for (int round = 0; round < 2 && !arrived; ++round) {
      for (const double yaw : yaws) {
        const Position2 at = c - kGapView_m * Position2(std::cos(yaw), std::sin(yaw));
        if (!IsStandable(at)) continue;
        if (DriveTo(at, 0.05, yaw, "look at the gap") == Reach::kArrived) {
          arrived = true;
          break;
        }
      }
      // the robot hemmed in where it stands (at a table's edge): step out, then try again
      if (!arrived && round == 0 &&
          !StepOntoFreeGround(Grid(WorkingMap()), robot_.EstimatedPose().pose.translation(),
                              "a viewpoint before the gap", "look at the gap"))
        break;
    }
    if (!arrived) {
      Emit("note", "no free viewpoint before the gap: its width stays as measured");
      return std::nullopt;
    }
    map::ElevationMap fresh = FreshFrontMap(kGapViewFrames, /*own_ground=*/false);
    gap_look_ = fresh;
    Observe();
    CharacterizationSnapshot copy = result_.characterizations[snap];
    copy.t_s = robot_.Now();
    copy.caption = fmt::format("t = {:.0f} s: the gap seen again in {} fresh frames", robot_.Now(),
                               kGapViewFrames);
    copy.map = std::move(fresh);
    copy.chosen_feature = -1;
    result_.characterizations.push_back(std::move(copy));
    return static_cast<int>(result_.characterizations.size()) - 1;
  }

  /** A map of the belief's geometry holding @p frames fresh front frames and nothing older (frames
   * fused minutes apart, with the drift between, smear edges). With @p own_ground the robot's
   * footprint is set to its own ground: the camera sees nothing nearer than 0.6 m. */
  map::ElevationMap FreshFrontMap(int frames, bool own_ground) {
    const map::ElevationMap& b = belief_.map();
    map::ElevationMap fresh(b.size_x(), b.size_y(), b.resolution(), b.origin());
    {
      perception::ElevationFusion fusion(&fresh);
      for (int k = 0; k < frames; ++k) {
        RgbdFrame f = sensors_.CaptureFront();
        // the camera's bias along its axis, once recalibrate_camera learnt it
        if (camera_bias_m_)
          f.world_from_camera = CorrectAlongOpticalAxis(f.world_from_camera, *camera_bias_m_);
        fusion.Fuse(f);
      }
    }
    if (!own_ground) return fresh;
    const PoseEstimate est = robot_.EstimatedPose();
    const double r = options_.belief.footprint_radius_m;
    const map::Index c = fresh.UncheckedIndexAt(est.pose.translation());
    const int n = static_cast<int>(std::ceil(r / fresh.resolution()));
    for (int dy = -n; dy <= n; ++dy) {
      for (int dx = -n; dx <= n; ++dx) {
        const map::Index i(c.x() + dx, c.y() + dy);
        if (fresh.IsInside(i) && (fresh.CellCenter(i) - est.pose.translation()).norm() <= r)
          fresh.at(i) = static_cast<float>(est.z_m);
      }
    }
    return fresh;
  }

  /** Climbs the ledge of @p plan without building (paper §III-C: a behaviour of the library
   * satisfies the action in this environment, possibly after reconfiguring): drives to 0.25 m
   * before its edge, square to it, and runs the behaviour (ClimbLedge) 0.35 m forward. */
  void ClimbUnaided(const Plan& plan, int snap) {
    const std::string& feature =
        result_.characterizations[snap].result.features[plan.feature].template_name;
    const library::Environment env = Env("ledge", "height_m", plan.size_m);
    Emit("note", fmt::format("{} of {:.3f} m at {}: the library climbs it unaided ({}); nothing is "
                             "built",
                             feature, plan.size_m, plan.pose.ToString(), env.ToString()));
    const Pose2 start = plan.pose * Pose2(-0.25, 0, 0);
    for (int attempt = 0;; ++attempt) {
      // drive there as a configuration that drives, then become the one that climbs
      Ensure("drive", "flat", "climb");
      if (DriveTo(start.translation(), 0.02, start.yaw(), "climb") != Reach::kArrived) {
        if (!Recover("replan", "could not reach the ledge's foot") ||
            attempt >= options_.max_retries)
          End(Outcome::kFailed, "could not reach the ledge's foot", "navigation");
        continue;
      }
      const library::Behaviour& b = Ensure(Requirement("climb"), env, "climb");
      const BehaviourStatus st =
          Execute(ClimbLedge{robot_.EstimatedPose().pose, 0.35}, b.name, "climb");
      if (st.succeeded()) break;
      if (!Recover("retry_climb", st.message) || attempt >= options_.max_retries)
        End(Outcome::kFailed, fmt::format("climbing the ledge failed: {}", st.message),
            CategoryOfFailure(st.failure));
      Observe();
    }
    Emit("note", fmt::format("climbed the {:.3f} m ledge unaided", plan.size_m));
    Observe();
  }

  void Build(Plan& plan, int snap, const Position2& goal) {
    const Design& d = *plan.design;
    BuiltStructure built;
    built.design = d.name;
    built.kind = d.kind;
    built.feature = result_.characterizations[snap].result.features[plan.feature].template_name;
    built.characterization = snap;
    built.feature_index = plan.feature;
    built.tags = plan.tags;
    built.pose = plan.pose;
    built.t_decided_s = robot_.Now();
    std::vector<std::string> names;
    for (std::size_t k = 0; k < d.pieces.size(); ++k)
      names.push_back(fmt::format("{} {}", PieceKindName(d.pieces[k].kind), plan.tags[k]));
    MissionEvent decision{
        robot_.Now(),
        "structure_decision",
        fmt::format("build {} from {} across {} at {} (score {:.2f}; goal {:.2f} m from it)",
                    d.name, fmt::join(names, ", "), built.feature, plan.pose.ToString(), plan.score,
                    (plan.pose.translation() - goal).norm()),
        d.name,
        "decided",
        built.feature,
        -1,
        snap,
        plan.feature,
        plan.tags};
    EmitEvent(decision);
    result_.structures.push_back(built);
    const std::size_t si = result_.structures.size() - 1;
    // the pieces may already stand assembled as the design (paper §V-A: the ramp was fetched
    // assembled): then only carry and place it
    RelookPieces(d, plan.tags);  // recovery: a ramp fetched assembled but seen minutes apart
    const std::optional<Pose2> assembled = AssembledSite(d, plan.tags);
    // recovery: part of it may stand assembled (a piece of it moved): only the rest is placed
    std::optional<StandingSubset> partial =
        assembled ? std::nullopt : PartlyAssembled(d, plan.tags);
    if (partial) {
      std::vector<int> standing, stray;
      for (std::size_t k = 0; k < d.pieces.size(); ++k) {
        const bool in =
            std::find(partial->slots.begin(), partial->slots.end(), k) != partial->slots.end();
        (in ? standing : stray).push_back(plan.tags[k]);
      }
      if (!Recover("partial_assembly",
                   fmt::format("pieces {} of the {} already stand as designed at {}; only {} to "
                               "set against them",
                               fmt::join(standing, ", "), d.name, partial->site.ToString(),
                               fmt::join(stray, ", "))))
        partial.reset();
    }
    if (!assembled)
      Emit("structure", fmt::format("assembly of {} started", d.name), d.name, "assembly_started");

    double x_min = 1e9;
    for (const Design::Piece& p : d.pieces) x_min = std::min(x_min, p.pose.x());
    // the assembly site: 0.4 m behind the feature (the authors' mission code drove to a point
    // 0.4 m behind it), on the robot's side
    // (Choose checked that there is one; the map may have grown since)
    std::string no_site;
    const std::optional<Pose2> chosen = assembled ? assembled
                                        : partial ? std::optional<Pose2>(partial->site)
                                                  : ChooseSite(d, plan.pose, &no_site);
    if (!chosen) End(Outcome::kCannotComplete, no_site, "");
    const Pose2 site = *chosen;
    const bool single = d.pieces.size() == 1;
    std::map<int, Pose2> as_built;    // tag -> pose in the structure's frame
    std::map<int, Pose2> seen_built;  // the same, of the pieces truly seen (not estimated)
    std::vector<std::size_t> placed;  // slots placed so far
    std::set<int> seen_placed;        // tags re-perceived after their placement
    std::set<int> doubted;            // look_behind: tags whose joint could not be confirmed
    if (partial) {
      for (const std::size_t k : partial->slots) {
        placed.push_back(k);
        const auto it = belief_.pieces().find(plan.tags[k]);
        if (it != belief_.pieces().end() && it->second.sightings > 0 && !it->second.inferred)
          seen_placed.insert(plan.tags[k]);
      }
    }
    if (assembled) {
      Emit("structure", fmt::format("{} found already assembled at {}", d.name, site.ToString()),
           d.name, "assembled");
    } else if (!single) {
      // pieces go down farthest first, so the robot never reaches over what it placed
      std::vector<std::size_t> order(d.pieces.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (d.pieces[a].level != d.pieces[b].level) return d.pieces[a].level < d.pieces[b].level;
        return d.pieces[a].pose.x() > d.pieces[b].pose.x();
      });
      for (std::size_t k : order) {
        if (std::find(placed.begin(), placed.end(), k) != placed.end()) continue;  // standing
        const int tag = plan.tags[k];
        const Design::Piece& piece = d.pieces[k];
        const std::string kind = ActionNoun(piece.kind);
        const Pose2 stance = site * Pose2(piece.pose.x() - kStance_m, 0, 0);
        bool joined_pair = false;  // recovery carry_joined: the piece carries its neighbour along
        for (int attempt = 0;; ++attempt) {
          PickUp(tag, "pickUp" + kind);
          const double picked_s = robot_.Now();
          // each piece goes against the neighbour actually placed, as the robot re-perceived it,
          // not against its planned slot: magnets join only faces that abut (§III-B)
          const std::optional<std::size_t> nb = PlacedNeighbour(d, k, placed);
          if (joined_pair && nb) {
            const PlaceCheck c = PlaceJoinedPair(d, site, *nb, k, plan.tags, stance, kind);
            if (c.landed) {
              placed.push_back(k);
              if (c.seen) seen_placed.insert(tag);
              break;
            }
            if (!Recover("retry_place",
                         fmt::format("piece {} landed off its target; pick it up again", tag)) ||
                attempt >= options_.max_retries) {
              End(Outcome::kFailed,
                  fmt::format("piece {} could not be placed within tolerance", tag), "hardware");
            }
            continue;
          }
          Pose2 target = site * Pose2(piece.pose.x() + 0.003 * piece.pose.x() / 0.08,
                                      piece.pose.y(), piece.pose.yaw());
          // a neighbour whose tag faces away was never seen: the joint cannot be checked, and a
          // piece that landed near it was likely pulled against it by the magnets (picking it up
          // again would lift both): it is only checked loosely against the target
          const bool checkable = nb && seen_placed.count(plan.tags[*nb]) > 0;
          // against an unseen neighbour (taken to be where it was sent, off by the arm's error)
          // the piece is sent flush, not with the magnets' 3 mm to spare: the middle of their
          // +-2 cm pull (a block sent 2.2 cm off an unseen far wedge did not join it, and the
          // bridge was lifted without that wedge)
          if (nb)
            target = AgainstNeighbour(d, site, *nb, plan.tags[*nb], k, false,
                                      checkable ? kMagnetSpare_m : 0.0);
          // recovery: an unseen neighbour covered by a piece seen standing on it (a block under
          // the upper wedge) is where that piece puts it: the joint is held to its tolerance
          // (seed 151: the low wedge 3.2 cm short of the block, taken loosely, did not join)
          bool covered = false;
          if (options_.recovery && nb && !checkable) {
            std::vector<bool> seen;
            for (const int t : plan.tags) seen.push_back(seen_placed.count(t) > 0);
            covered = CoveredBySeen(RestsOn(d), *nb, placed, seen);
          }
          // held to the placement's own tolerance (3 cm: seed 36 landed 2.6 cm off and held),
          // at the first placement only: a piece picked up again is taken loosely as before
          covered = covered && attempt == 0;
          const double tol_m = !nb         ? kPlaceTol_m
                               : checkable ? kJoinTol_m
                               : covered   ? kPlaceTol_m
                                           : kLooseTol_m;
          const double tol_rad = !nb ? kPlaceTolRad : checkable ? kJoinTolRad : kPlaceTolRad;
          const auto joint = [&]() -> std::optional<std::string> {
            if (!checkable || d.kind != "bridge") return std::nullopt;
            return JoinedNeighbour(d, site, *nb, plan.tags[*nb], k, tag,
                                   attempt == 0 ? 0.0 : picked_s);
          };
          // a piece picked up again from against its neighbour may carry it along (joined by the
          // magnets), and the pair is set down by its lowest tag: where this piece then lands
          // says nothing of the arm's error (with recovery; Exp. II seed 145: two such samples
          // turned the learnt bias from -5 to +1 cm, and the last wedge fell 3 cm short 5 times)
          const Learn learn = options_.recovery && nb && attempt > 0 ? Learn::kNever
                              : checkable                            ? Learn::kIfOff
                                                                     : Learn::kAlways;
          PlaceCheck c = PlaceAt(tag, target, stance, "place" + kind, {tag}, tol_m, tol_rad, learn,
                                 std::nullopt, joint);
          if (covered && !c.landed && c.seen) {
            // recovery covered_joint: off the joint's tolerance but within the loose one, which
            // would have taken it; past the recovery cap it is taken so, as without recovery
            const Pose2 at = belief_.pieces().at(tag).pose;
            const double e = (at.translation() - target.translation()).norm();
            if (e <= kLooseTol_m &&
                std::abs(AngleDifference(at.yaw(), target.yaw())) <= kPlaceTolRad &&
                !Recover("covered_joint",
                         fmt::format("piece {} landed {:.3f} m off its place against piece {}, "
                                     "whose tag piece {} standing on it covers: the joint did "
                                     "not close",
                                     tag, e, plan.tags[*nb], CoveringTag(d, *nb, plan.tags))))
              c.landed = true;
          }
          if (c.landed) {
            placed.push_back(k);
            if (c.seen) seen_placed.insert(tag);
            // recovery (look_behind, bridges): seen outside the magnets' pull from where the
            // unseen neighbour is believed (where the arm sent it), the joint to that neighbour
            // is in doubt: it is looked at after the lift if its tag is not in view
            if (options_.recovery && d.kind == "bridge" && nb && !checkable && c.seen &&
                !WithinMagnetsPull(
                    belief_.pieces().at(tag).pose, belief_.pieces().at(plan.tags[*nb]).pose,
                    (d.pieces[*nb].pose.Inverse() * d.pieces[k].pose).translation().norm(),
                    kJoinTol_m, kMagnetPullRad))
              doubted.insert(plan.tags[*nb]);
            if (nb && !checkable && c.seen) {
              // the unseen neighbour is where this piece, now seen, says it abuts
              SeenPiece& n = belief_.mutable_pieces()[plan.tags[*nb]];
              n.pose = AgainstNeighbour(d, site, k, tag, *nb, true);
              n.sightings = 0;
            }
            break;
          }
          if (c.seen && nb && attempt > 0)
            joined_pair = DraggedNeighbour(d, target, *nb, plan.tags[*nb], k, tag);
          if (!Recover("retry_place",
                       fmt::format("piece {} landed off its target; pick it up again", tag)) ||
              attempt >= options_.max_retries) {
            End(Outcome::kFailed, fmt::format("piece {} could not be placed within tolerance", tag),
                "hardware");
          }
        }
        EmitEvent({robot_.Now(),
                   "piece",
                   fmt::format("attached piece {} to the {}", tag, d.name),
                   std::to_string(tag),
                   "attached",
                   "",
                   -1,
                   -1,
                   -1,
                   {tag}});
      }
      Emit("structure", fmt::format("{} assembled", d.name), d.name, "assembled");
    }
    // carry the whole structure to the feature: pick it up by the piece nearest the robot
    int near_tag = plan.tags[0];
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      if (d.pieces[k].pose.x() <= x_min + 1e-9 && d.pieces[k].level == 0) near_tag = plan.tags[k];
    }
    const int ref_tag = *std::min_element(plan.tags.begin(), plan.tags.end());
    Pose2 frame = site;             // where the structure's frame is now, as the robot believes
    Pose2 axis;                     // the structure's axis as built, in that frame
    std::optional<Pose2> seen_gap;  // relook_gap: the gap as seen again after a bridge set off it
    double camera_shift_m = 0.0;    // relook_gap: where the felt edge puts the camera's gap
    bool sighted = false;           // sight_gap: once per placement
    for (int attempt = 0;; ++attempt) {
      // re-perceive the as-built structure (its shape in its own frame)
      Observe();
      seen_built.clear();
      for (std::size_t k = 0; k < d.pieces.size(); ++k) {
        const auto it = belief_.pieces().find(plan.tags[k]);
        // a structure found assembled stands as designed (StandsAsDesigned): its pieces abut
        // as the design's, and their sightings, minutes apart, differ only by the drift between
        // (2-4 cm: a ramp taken for that much longer was set that much short of its ledge)
        Pose2 p = single || assembled || it == belief_.pieces().end()
                      ? d.pieces[k].pose
                      : frame.Inverse() * it->second.pose;
        if (d.pieces[k].kind == PieceKind::kBlock) {
          // a block's tag gives its yaw only modulo a quarter turn
          p = Pose2(p.translation(), d.pieces[k].pose.yaw() +
                                         std::remainder(p.yaw() - d.pieces[k].pose.yaw(), kPi / 2));
        }
        as_built[plan.tags[k]] = p;
        if (it != belief_.pieces().end() && it->second.sightings > 0) seen_built[plan.tags[k]] = p;
      }
      // the reference piece's pose in the structure frame, as built
      Pose2 ref_in_structure = as_built[ref_tag];
      if (single) ref_in_structure = d.pieces[0].pose;
      // the structure's own frame as built (fitted to the pieces seen): that frame, not the
      // site's, goes onto the feature
      axis = single ? Pose2() : FitDesign(d, plan.tags, seen_built).value_or(Pose2());
      PickUp(near_tag, "pickUpStructure");
      if (!single) {
        std::vector<int> left = LeftBehind(plan.tags, near_tag, frame, as_built, doubted);
        if (!left.empty() && options_.recovery) {
          // a piece stacked on another stayed with its support, whose tag it may cover
          std::vector<std::size_t> slots;
          std::size_t lifted = 0;
          for (std::size_t k = 0; k < plan.tags.size(); ++k) {
            if (std::count(left.begin(), left.end(), plan.tags[k])) slots.push_back(k);
            if (plan.tags[k] == near_tag) lifted = k;
          }
          left.clear();
          for (const std::size_t k : StayedBehind(RestsOn(d), slots, lifted))
            left.push_back(plan.tags[k]);
        }
        if (!left.empty()) {
          // the magnets did not hold a joint: set what came along against what stayed
          if (!Recover("rejoin",
                       fmt::format("pieces {} stayed behind when the {} was lifted; set the "
                                   "rest against them again",
                                   fmt::join(left, ", "), d.name)) ||
              attempt >= options_.max_retries) {
            End(Outcome::kFailed, fmt::format("the {} does not hold together", d.name), "hardware");
          }
          Rejoin(d, plan.tags, left, frame, as_built);
          continue;
        }
      }
      for (int tag : plan.tags) {
        belief_.mutable_pieces()[tag].carried = true;
        ClearUnder(tag);
      }
      // as built the structure may be longer than designed (pieces join within 2 cm): keep its
      // far end where the design's is (a ramp's top at the ledge, not into it; a bridge stays
      // centred), measured along its fitted frame
      double far_design = -1e9, far_built = -1e9;
      for (std::size_t k = 0; k < d.pieces.size(); ++k) {
        far_design = std::max(far_design, d.pieces[k].pose.x());
        far_built = std::max(far_built, (axis.Inverse() * as_built[plan.tags[k]]).x());
      }
      const double longer =
          single || d.kind != "ramp" ? 0.0 : std::max(0.0, far_built - far_design);
      // recovery: the estimate may have drifted since the map located the feature (no tag is in
      // view while the structure is carried): the feature moves with the landmark's shift
      Pose2 feature = plan.pose;
      if (d.kind == "ramp" && ledge_landmark_) {
        if (const auto now = RelocalizeLedge(plan.pose)) feature = *now;
      } else if (d.kind == "ramp") {
        // no landmark (a platform): the edge itself is seen again
        if (const auto now = RelookLedge(plan.pose, plan.size_m)) feature = *now;
      }
      if (d.kind == "bridge" && !seen_gap) {
        feature = AlongFeltEdge(plan);
        // the felt edge against the camera's map: the front camera's error along the gap's axis
        // (a fresh look shows it alike), unless the learnt bias corrects the fresh frames
        camera_shift_m = camera_bias_m_ ? 0.0 : (plan.pose.Inverse() * feature).x();
        // recovery: the estimate drifted since the gap was mapped (the lift's and the carry's
        // turns): the gap is seen again, holding the bridge, and the bridge goes where it is now
        if (!single && !sighted) {
          sighted = true;
          if (const std::optional<Pose2> now =
                  SightGap(d, feature, plan.size_m, plan.narrowed_m, camera_shift_m,
                           FeltEdgeShift(plan.pose, plan.size_m, felt_drops_, kFeltFront_m,
                                         kFeltEdgeWindow_m, 0.0)
                               .has_value())) {
            seen_gap = *now;
            feature = *now;
          }
        }
      } else if (d.kind == "bridge") {
        feature = *seen_gap;
      }
      // a ramp's top is set short of its ledge by half the gap the wheels bridge (3 cm), so that
      // an error either way leaves it neither into the ledge nor beyond the wheels' reach
      const double short_of = d.kind == "ramp" && !single ? ramp_short_m_ : 0.0;
      if (d.kind == "ramp") ramp_ledge_ = feature;
      ramp_longer_ = longer;
      const Pose2 target =
          feature * Pose2(-longer - short_of, 0, 0) * axis.Inverse() * ref_in_structure;
      const Pose2 stance = feature * Pose2(x_min - kStance_m, 0, 0);
      // a ramp that would go into its ledge (the estimate drifted toward it) backs off 1 cm at a
      // time: the wheels bridge a gap of up to 3 cm between its top and the ledge
      const std::optional<Pose2> back_off =
          d.kind == "ramp"
              ? std::optional<Pose2>(target.Inverse() * feature * Pose2(-kRampBackOff_m, 0, 0) *
                                     feature.Inverse() * target)
              : std::nullopt;
      const PlaceCheck c = PlaceAt(ref_tag, target, stance, "placeStructure", plan.tags,
                                   kPlaceTol_m, kPlaceTolRad, Learn::kAlways, back_off);
      // where the structure lies now: fitted to the pieces seen after the release (two or more,
      // or a wedge, whose heading is whole), else by its reference piece, else as sent; pieces
      // not seen follow it
      const std::optional<Pose2> lies = single ? std::nullopt : FitFresh(d, plan.tags);
      frame = lies     ? *lies * axis.Inverse()
              : c.seen ? belief_.pieces().at(ref_tag).pose * ref_in_structure.Inverse()
                       : feature * axis.Inverse();
      for (int tag : plan.tags) {
        SeenPiece& p = belief_.mutable_pieces()[tag];
        if (robot_.Now() - p.seen_s > 0.5) p.pose = frame * as_built[tag];
      }
      // recovery: a bridge that landed where it was sent may still lie off the gap, when the
      // estimate drifted since the gap was mapped: it is checked against the gap seen again
      if (c.landed && d.kind == "bridge" && !single) {
        if (const std::optional<Pose2> gap = RelookGap(d, frame * axis, feature, camera_shift_m)) {
          seen_gap = *gap;
          continue;
        }
      }
      if (c.landed) break;
      if (!Recover("retry_place",
                   fmt::format("{} landed off the feature; pick it up again", d.name)) ||
          attempt >= options_.max_retries) {
        End(Outcome::kFailed, fmt::format("{} could not be placed on the feature", d.name),
            "hardware");
      }
    }
    for (int tag : plan.tags) belief_.mutable_pieces()[tag].used = true;
    result_.structures[si].t_placed_s = robot_.Now();
    result_.structures[si].z_m = robot_.EstimatedPose().z_m;
    Emit("structure", fmt::format("{} placed at {}", d.name, plan.pose.ToString()), d.name,
         "placed");
    // the two regions the feature links are now connected: use the structure
    const library::Behaviour& b =
        Ensure(Requirement(d.use_action),
               d.kind == "bridge" ? Env("bridge", "length_m", d.length_m)
                                  : Env("ramp", "incline_deg", d.incline_deg),
               d.use_action);
    // drive on along the structure as it lies, as the robot last saw it
    Pose2 lies = frame * axis;
    const double foot_z = robot_.EstimatedPose().z_m;  // the ground its near end stands on
    if (d.kind == "bridge" && goal_color_) ResightZone(*goal_color_, lies, d);
    for (int attempt = 0;; ++attempt) {
      const std::optional<double> run_up = ReachFoot(lies, x_min, d.use_action);
      if (!run_up) {
        if (!Recover("replan", "could not reach the structure's foot") ||
            attempt >= options_.max_retries)
          End(Outcome::kFailed, "could not reach the structure's foot", "navigation");
        if (const auto again = ReplaceRamp(d, plan, near_tag, ref_tag, axis, as_built.at(ref_tag),
                                           x_min, FailureReason::kNone))
          lies = *again;
        continue;
      }
      const Pose2 start = lies * Pose2(x_min - 0.04 - *run_up, 0, 0);
      const double dist = *run_up + d.length_m + (d.kind == "bridge" ? 0.20 : 0.12);
      BehaviourStatus st;
      if (d.kind == "bridge") {
        st = Execute(CrossBridge{start, dist}, b.name, d.use_action);
      } else {
        st = Execute(ClimbRamp{start, dist}, b.name, d.use_action);
      }
      if (st.succeeded()) break;
      if (!Recover("retry_" + d.use_action, st.message) || attempt >= options_.max_retries) {
        End(Outcome::kFailed, fmt::format("{} failed: {}", d.use_action, st.message),
            st.failure == FailureReason::kTooSteep ? "navigation" : CategoryOfFailure(st.failure));
      }
      // stopped on the structure (or before it): back down the way it came, look at the
      // structure again and go on along where it now lies
      const Pose2 stopped = robot_.EstimatedPose().pose;
      const double stopped_z = robot_.EstimatedPose().z_m;
      if (d.kind == "ramp") {
        BackDownRamp(start, foot_z, d.use_action);
      } else if (d.kind == "bridge") {
        BackOffBridge(start, foot_z, b, d.use_action);
      } else {
        BackOff(start, foot_z, d.use_action);
      }
      if (st.failure == FailureReason::kDropAhead || st.failure == FailureReason::kBlockedByLedge) {
        if (const auto again = ReplaceRamp(
                d, plan, near_tag, ref_tag, axis, as_built.at(ref_tag), x_min, st.failure,
                stopped * Position2(kStepFront_m, 0.0), stopped_z - foot_z)) {
          lies = *again;
          // a ramp set down again is climbed afresh: a command lost on its climb is retried
          // as on the first placement's (seed 68 ended on one after two re-placements), the
          // whole bounded by replace_ramp's three and the recovery cap (the loop's ++ makes
          // this attempt 0)
          attempt = -1;
          continue;
        }
      }
      Observe();
      Observe();
      const std::optional<Pose2> seen = single ? std::nullopt : FitFresh(d, plan.tags);
      if (seen) {
        lies = *seen;
      } else if (single) {
        const SeenPiece& p = belief_.pieces().at(ref_tag);
        if (robot_.Now() - p.seen_s <= 0.5) lies = p.pose * d.pieces[0].pose.Inverse();
      }
      // stopped at the gap's edge before the bridge, seen now lying beyond it: lift it and set it
      // across the edge the wheels felt
      if (seen && d.kind == "bridge" && st.failure == FailureReason::kDropAhead &&
          stopped_z - foot_z <= options_.navigation.level_tolerance_m) {
        if (const auto again = ReplaceBridge(d, plan, near_tag, ref_tag, lies, stopped, foot_z))
          lies = *again;
      }
    }
    result_.structures[si].used = true;
    if (d.kind == "bridge") crossed_bridge_ = true;
    Emit("structure", fmt::format("{} {}", d.kind == "bridge" ? "crossed" : "climbed", d.name),
         d.name, d.kind == "bridge" ? "crossed" : "climbed");
    Observe();
  }

  /** Recovery (`felt_edge`): the bridge of @p plan goes where the near edge the robot felt with
   * its wheels (a drive stopped at the drop, its front kFeltFront_m ahead of the pose) says,
   * not only where the front camera's map put it: the pose estimate comes from odometry and the
   * downward camera's tags, the map from the front camera, whose mounting may be off by
   * centimetres along its axis (a per-run mis-calibration) and shifts the whole gap by as much
   * while its width stays. The feature moves along its axis so that its near edge (half the
   * measured width before its middle) is where the robot felt it, when a felt drop lies within
   * kFeltEdgeWindow_m (10 cm; 8 cm until session 5, which missed a near edge 8.1 cm off and set
   * the bridge-160 6 cm short: its far half fell into the gap) of it, beside it by less than
   * 0.35 m, and the robot faced along the axis (30 deg); less than 1.5 cm is noise
   * (FeltEdgeShift). @returns the feature's pose to place on. */
  Pose2 AlongFeltEdge(const Plan& plan) {
    const std::optional<double> best =
        FeltEdgeShift(plan.pose, plan.size_m, felt_drops_, kFeltFront_m);
    if (!best) return plan.pose;
    if (!Recover("felt_edge", fmt::format("the near edge was felt {:+.3f} m along the gap's axis "
                                          "from where the map puts it: the bridge moves with it",
                                          *best)))
      return plan.pose;
    return plan.pose * Pose2(*best, 0.0, 0.0);
  }

  /** The look at a gap from kGapView_m before it along @p feature's axis that relook_gap and
   * sight_gap share: recovery @p name, at most twice a mission (@p count), logged with @p reason;
   * the robot drives to the viewpoint (@p drive_label) and takes kGapViewFrames fresh front frames.
   * @returns their map, or nullopt when recovery is off, the bound is reached, the viewpoint is not
   * standable, or it is not reached (then @p unreached is noted). */
  std::optional<map::ElevationMap> LookAtGap(const Pose2& feature, const char* name, int& count,
                                             const std::string& reason, const char* drive_label,
                                             const char* unreached) {
    if (!options_.recovery || count >= 2) return std::nullopt;
    const Pose2 view = feature * Pose2(-kGapView_m, 0, 0);
    if (!IsStandable(view.translation())) return std::nullopt;
    if (!Recover(name, reason)) return std::nullopt;
    ++count;
    if (DriveTo(view.translation(), 0.05, view.yaw(), drive_label) != Reach::kArrived) {
      Emit("note", unreached);
      return std::nullopt;
    }
    return FreshFrontMap(kGapViewFrames, /*own_ground=*/false);
  }

  /** Recovery (`relook_gap`): the bridge @p d was released and landed where
   * it was sent, at @p lies (its axis, estimate's frame) on the gap @p feature as the map
   * located it minutes before. Since then the estimate may have drifted (turns' scale errors, a
   * wheel slip of 5-16 deg unseen by odometry, no tag of the world in view): the bridge then
   * lies where the map's gap is, not where the gap is (seeds 6, 55, 97, 150 of session 5). The
   * robot backs to kGapView_m before the gap along its axis and sees both, now, in the same
   * estimate: the gap's two edges fitted as lines in kGapViewFrames fresh front frames
   * (FitGapEdges on lines 7-19 cm beside the bridge, which hides the gap between), the bridge
   * as its pieces' tags were seen from the stance right after the release. The fresh look's gap
   * is moved by @p camera_shift_m along its axis: where felt_edge found the wheels' edge against
   * the camera's map (a front camera mounted 5 cm off shows the fresh gap as far off; seeds 22,
   * 25, 26 at the first try of this). The bridge is off when
   * its axis is turned more than kRelookGapTurn from the gap's normal, or its middle lies more than
   * kRelookGapAlong_m from the gap's middle along it (more than the front camera's 5 cm mounting
   * error could show). Only with a confident fit (each edge on 8 lines or more, 1 cm RMS, parallel
   * within 3 deg); at most twice a mission. @returns the gap's middle as seen now (the pose to
   * place the bridge on again) when the bridge is off it, else nullopt (it stays). */
  std::optional<Pose2> RelookGap(const Design& d, const Pose2& lies, const Pose2& feature,
                                 double camera_shift_m) {
    const std::optional<map::ElevationMap> seen = LookAtGap(
        feature, "relook_gap", relooked_gap_,
        fmt::format("the {} is down at {}: check it against the gap's edges seen again from "
                    "{:.2f} m before the gap",
                    d.name, lies.ToString(), kGapView_m),
        "look at the bridge",
        "no way back to the viewpoint before the gap: the bridge stays as it is");
    if (!seen) return std::nullopt;
    const map::ElevationMap& fresh = *seen;
    // the bridge as its tags were seen from the stance right after the release (from the
    // viewpoint they are at the downward camera's far border, their headings off by 10 deg and
    // more: seed 1)
    const Pose2 bridge = lies;
    const double z0 = robot_.EstimatedPose().z_m;
    std::vector<double> beside;
    for (double o = 0.07; o <= 0.19 + 1e-9; o += 0.02) {
      beside.push_back(o);
      beside.push_back(-o);
    }
    std::string why;
    const std::optional<GapEdgeFit> fit =
        FitGapEdges(fresh, feature, z0, z0, beside, 8, 0.01, DegToRad(3.0), 0.30, &why);
    if (!fit) {
      Emit("note", fmt::format("the gap's edges were not fitted confidently in the fresh frames "
                               "({}): the bridge stays as it is",
                               why));
      return std::nullopt;
    }
    const Pose2 gap = fit->Middle(feature) * Pose2(camera_shift_m, 0, 0);
    double x0 = 1e9, x1 = -1e9;
    for (const Design::Piece& p : d.pieces) {
      x0 = std::min(x0, p.pose.x());
      x1 = std::max(x1, p.pose.x());
    }
    const Pose2 mid = bridge * Pose2(0.5 * (x0 + x1), 0, 0);
    const Pose2 rel = gap.Inverse() * mid;
    const double turn = AngleDifference(bridge.yaw(), gap.yaw());
    const bool off = std::abs(turn) > kRelookGapTurn || std::abs(rel.x()) > kRelookGapAlong_m;
    Emit("perception",
         fmt::format("gap seen again: {:.3f} m wide, middle {} ({} and {} lines, {:.3f} m RMS); "
                     "the {} lies {:+.1f} deg and {:+.3f} m along from it: {}",
                     fit->far_m - fit->near_m, gap.ToString(), fit->near_lines, fit->far_lines,
                     fit->rms_m, d.name, RadToDeg(turn), rel.x(),
                     off ? "off the gap, place it again" : "on the gap"),
         "detected");
    if (!off) return std::nullopt;
    // the goal zone was located in the map's frame, as the gap was: it has drifted alike (the
    // turn about the gap's middle and the shift along its axis; along the edges nothing shows)
    const Pose2 drift = gap * feature.Inverse();
    belief_.MoveLabels(drift);
    Emit("perception",
         fmt::format("the estimate drifted {:+.1f} deg and {:.3f} m at the gap since it was "
                     "mapped: the labels seen before move with the gap",
                     RadToDeg(drift.yaw()), (gap.translation() - feature.translation()).norm()),
         "detected");
    return gap;
  }

  /** Recovery (`sight_gap`): the bridge @p d, carried, is about to be set on the gap
   * @p feature as the map located it minutes before (and the felt edge moved it). Meanwhile the
   * estimate drifts (the lift's and the carry's turns, their scale errors; a wheel slip unseen by
   * odometry; no tag of the world in view while carrying): the bridge then goes where the map's
   * gap is, turned off the gap or short of it, and may fall into it at its release (Exp. II seeds
   * 124, 192: 9-12 deg). Before the release the robot looks at the gap from kGapView_m before
   * it, holding the bridge (which hides part of the view: the lines beside it are fitted), fits
   * its edges (FitGapEdges), and, when the gap seen now is turned more than kSightGapTurn or
   * shifted along its axis more than kSightGapAlong_m from the mapped one, places on the gap as
   * seen, moved by @p camera_shift_m as relook_gap moves it; else, for a bridge centred from the
   * felt edge (@p felt) on a gap whose width as measured (@p width_m, plus the @p narrowed_m
   * recalibrate_camera took off it before building) is more than kSightGapNarrower_m wider than
   * the fresh frames, nearer by half of what the centring still lacks (SightGapNarrower). Either
   * way it is slid along the edges to keep kGapSideRoom_m from where the gap ends on the fresh
   * frames (SideRoomShift), and the labels move with the whole move. Not confident: the target
   * stays. At most twice a mission. @returns the gap to place on, or nullopt (the target stays). */
  std::optional<Pose2> SightGap(const Design& d, const Pose2& feature, double width_m,
                                double narrowed_m, double camera_shift_m, bool felt) {
    const std::optional<map::ElevationMap> seen = LookAtGap(
        feature, "sight_gap", sighted_gap_,
        fmt::format("before setting the {} down, see the gap at {} again from {:.2f} m before it",
                    d.name, feature.ToString(), kGapView_m),
        "look at the gap",
        "no way to the viewpoint before the gap: the bridge goes where it was sent");
    if (!seen) return std::nullopt;
    const map::ElevationMap& fresh = *seen;
    const double z0 = robot_.EstimatedPose().z_m;
    std::vector<double> beside;
    for (double o = -0.25; o <= 0.25 + 1e-9; o += 0.02) beside.push_back(o);
    std::string why;
    const std::optional<GapEdgeFit> fit = FitGapEdges(
        fresh, feature, z0, z0, beside, 8, kSightGapRms_m, kSightGapDisagree, 0.30, &why);
    if (!fit) {
      Emit("note", fmt::format("the gap's edges were not fitted confidently ({}): the {} goes "
                               "where it was sent",
                               why, d.name));
      return std::nullopt;
    }
    const double width = fit->far_m - fit->near_m;
    const double along = (feature.Inverse() * fit->Middle(feature)).x() + camera_shift_m;
    if (std::abs(width - width_m) > kSightGapWidth_m || std::abs(along) > kSightGapFar_m) {
      Emit("note", fmt::format("the gap's edges fitted {:.3f} m apart, {:+.3f} m along from where "
                               "the {} was sent, not the {:.3f} m gap mapped: it goes there",
                               width, along, d.name, width_m));
      return std::nullopt;
    }
    // along the edges nothing shows but where the gap ends to the sides (the tables' side
    // edges): the bridge keeps kGapSideRoom_m from them as gap_side_room keeps it on the map
    const Pose2 square(feature.translation(), feature.yaw() + fit->turn_rad);
    const double neg = FreshGapExtent(fresh, square, fit->near_m, fit->far_m, z0, -1.0);
    const double pos = FreshGapExtent(fresh, square, fit->near_m, fit->far_m, z0, 1.0);
    const double side = SideRoomShift(neg, pos);
    // the turn and the shift along the axis count beyond what the front camera's mounting (3 deg
    // of yaw, 5 cm along its axis) shows alone
    const double turn = std::abs(fit->turn_rad) > kSightGapTurn ? fit->turn_rad : 0.0;
    // a bridge centred from the felt near edge on the working map's width (the felt near edge,
    // the camera's far one: a camera mounted long reads it wide) goes half the excess too far;
    // the fresh frames show both edges by the one camera, its width unbiased by the mounting
    // A camera bias read before building against the felt edge (@p narrowed_m: the gap taken that
    // much narrower, the bridge half that nearer) is checked too: the felt edge was felt minutes
    // before, in another estimate, and the wheels stop with the edge nearer than kFeltFront_m, so
    // the bias may be under-read (Exp. II seed 149: +1.6 cm read, 5 cm mounted). The trigger is
    // the width as measured, the shift what the bridge's centring still lacks (SightGapNarrower)
    const double narrower =
        felt ? SightGapNarrower(width_m, narrowed_m, width, kSightGapNarrower_m) : 0.0;
    const double shift = std::abs(along) > kSightGapAlong_m ? along
                         : narrower > 0.0                   ? -0.5 * narrower
                                                            : 0.0;
    if (narrowed_m > 0 && narrower > 0 && std::abs(along) <= kSightGapAlong_m &&
        width_m - width <= kSightGapNarrower_m)
      Emit("note", fmt::format("the gap measured {:.3f} m on the map, taken {:.3f} m for the "
                               "camera's bias read against the felt edge, is seen {:.3f} m: the "
                               "bias was under-read, the {} goes {:.3f} m nearer",
                               width_m + narrowed_m, width_m, width, d.name, 0.5 * narrower));
    const Pose2 gap = feature * Pose2(shift, 0, turn) * Pose2(0, side, 0);
    const bool moved = turn != 0.0 || shift != 0.0 || side != 0.0;
    Emit("perception",
         fmt::format("gap seen again: {:.3f} m wide ({} and {} lines, {:.3f} m RMS), turned "
                     "{:+.1f} deg and {:+.3f} m along from where the {} was sent, ending {:.2f} m "
                     "and {:.2f} m to either side: {}",
                     width, fit->near_lines, fit->far_lines, fit->rms_m, RadToDeg(fit->turn_rad),
                     along, d.name, neg, pos,
                     moved ? fmt::format("set it at {} (turned {:+.1f} deg, {:+.3f} m along, "
                                         "slid {:+.2f} m)",
                                         gap.ToString(), RadToDeg(turn), shift, side)
                           : std::string("it goes there")),
         "detected");
    if (!moved) return std::nullopt;
    // the labels move by the whole move, the slide and the width's shift included (relook_gap
    // moves them by the turn and the along shift only): measured as it is, left (RESULTS.md)
    const Pose2 drift = gap * feature.Inverse();
    belief_.MoveLabels(drift);
    return gap;
  }

  /** Recovery (`resight_zone`): before crossing the bridge @p d lying at @p lies to the goal's
   * side, the @p color zone is seen again in fresh frames, its earlier sightings set aside. The
   * zone was located minutes before, and since then the robot's estimate may have drifted (a
   * wheel slip, a turn's scale error: 10 deg put the robot 17 cm beside the zone it believed it
   * was in); across the bridge the zone is nearer than the camera's 0.6 m minimum range and no
   * tag corrects the estimate, so this is the last look. Seen from this side of the gap, 0.85-1.4
   * m from the zone's centre, from beside the bridge (whose 8 cm top, above the camera, would hide
   * the zone): up to three such viewpoints are tried, in turn, until one is reached and its
   * frames show the zone whole. A sighting counts within 0.5 m of the old centre when its extent
   * measures as the old one did (ZoneSeenAgain, crossing.hpp); otherwise the old sightings are
   * put back. */
  void ResightZone(const std::string& color, const Pose2& lies, const Design& d) {
    const std::optional<SeenLabel> before = belief_.Label(color);
    if (!before || !before->extent) return;
    const Position2 zone = before->Center();
    double x0 = 1e9, x1 = -1e9;
    for (const Design::Piece& p : d.pieces) {
      x0 = std::min(x0, p.pose.x() - 0.04);
      x1 = std::max(x1, p.pose.x() + 0.04);
    }
    // every viewpoint that sees the zone past the bridge, in order of preference: the first
    // may be out of reach (a table's side edge felt on the way, seed 173) or show the zone cut
    std::vector<Position2> views;
    for (const double back : {0.30, 0.45}) {
      for (const double side : {0.30, -0.30, 0.20, -0.20, 0.40, -0.40}) {
        const Position2 v = lies * Position2(x0 - back, side);
        const double dist = (zone - v).norm();
        if (dist < 0.85 || dist > 1.4 || !IsStandable(v)) continue;
        // the line of sight passes the bridge's cells with room to spare
        bool clear = true;
        for (double t = 0; t <= 1.0 && clear; t += 0.02) {
          const Position2 q = lies.Inverse() * (v + t * (zone - v));
          clear = !(q.x() > x0 - 0.02 && q.x() < x1 + 0.02 && std::abs(q.y()) < 0.10);
        }
        if (clear) views.push_back(v);
      }
    }
    if (views.empty()) return;
    // bounded: at most kZoneResightViews viewpoints, each a `resight_zone` recovery
    std::size_t tried = 0;
    for (const Position2& view : views) {
      // an edge felt on the way to an earlier viewpoint may have closed this one
      if (tried >= kZoneResightViews || (tried > 0 && !IsStandable(view))) continue;
      ++tried;
      if (!Recover("resight_zone",
                   fmt::format("see the {} zone again from {:.2f}, {:.2f} before crossing (its "
                               "centre {:.2f}, {:.2f} is the mean of {} sightings)",
                               color, view.x(), view.y(), zone.x(), zone.y(), before->sightings)))
        return;
      const Position2 to = zone - view;
      if (DriveTo(view, 0.05, std::atan2(to.y(), to.x()), "look at the goal") != Reach::kArrived) {
        Emit("note",
             fmt::format("the viewpoint {:.2f}, {:.2f} was not reached", view.x(), view.y()));
        continue;
      }
      std::vector<SeenLabel> old = belief_.TakeLabels(color);
      for (int f = 0; f < 4; ++f) Observe();
      const std::optional<SeenLabel> now = belief_.Label(color);
      if (!now || !now->extent || !ZoneSeenAgain(*before->extent, *now->extent)) {
        belief_.RestoreLabels(std::move(old));
        Emit("note",
             now && now->extent
                 ? fmt::format("the {} zone seen again at {:.2f}, {:.2f} ({:.2f} x {:.2f} m) is "
                               "not the one located at {:.2f}, {:.2f} ({:.2f} x {:.2f} m): its "
                               "earlier estimate stays",
                               color, now->Center().x(), now->Center().y(), now->extent->Size().x(),
                               now->extent->Size().y(), zone.x(), zone.y(),
                               before->extent->Size().x(), before->extent->Size().y())
                 : fmt::format("the {} zone was not seen whole again: its earlier estimate stays",
                               color));
        continue;
      }
      Emit("perception",
           fmt::format("{} zone seen again: centre {:.2f}, {:.2f} (was {:.2f}, {:.2f}), extent "
                       "{:.2f} x {:.2f} m",
                       color, now->Center().x(), now->Center().y(), zone.x(), zone.y(),
                       now->extent->Size().x(), now->extent->Size().y()),
           "detected");
      return;
    }
  }

  // --- goals -----------------------------------------------------------------------------------
  /** The value of the task's sensor proposition @p name by its binding (what the robot's belief
   * says; never the world). */
  bool Sensed(const std::string& name) {
    const SensorBinding& b = setup_.bindings.sensors.at(name);
    switch (b.kind) {
      case SensorBinding::Kind::kSeen:
        return belief_.Label(b.object.color).has_value();
      case SensorBinding::Kind::kInside: {
        const auto l = belief_.Label(b.object.color);
        return l && InsideZone(*l, robot_.EstimatedPose().pose.translation(), ZoneMargin(*l));
      }
      case SensorBinding::Kind::kDone:
        return done_.count(b.action) > 0;
    }
    return false;
  }

  static TaskGoal GoalOf(const std::string& action, const ActionBinding& b) {
    TaskGoal g;
    g.action = action;
    g.color = b.object.color.empty() ? "pink" : b.object.color;
    g.zone = b.object.kind == BoundObject::Kind::kZone;
    return g;
  }

  /** Carries out the task action @p action by its binding: resolved against the design library
   * first (its `actions:` requirement in the environment it is expected in), then the skill. */
  void Carry(const std::string& action) {
    const ActionBinding& b = setup_.bindings.actions.at(action);
    const library::ActionRequirement req = setup_.library.Requirement(action);
    const TaskGoal g = GoalOf(action, b);
    switch (b.kind) {
      case ActionBinding::Kind::kExplore:
        Ensure(req, req.environment, action);
        Find(g);
        break;
      case ActionBinding::Kind::kGoTo:
        Ensure(req, req.environment, action);
        Visit(g);
        break;
      case ActionBinding::Kind::kOpenDrawer:
        OpenDrawerSkill(action, req, b.object);
        break;
      case ActionBinding::Kind::kClimbOnto:
        ClimbOnto(action, req, b.object);
        break;
      case ActionBinding::Kind::kInspect:
        Inspect(action, req, b.object);
        break;
    }
    done_.insert(action);
  }

  // --- drawers (paper §V-A) -------------------------------------------------------------------
  /** The drawers' label: where the drawers are (the only landmark the task names). */
  SeenLabel DrawerLabel(const std::string& action) {
    auto l = belief_.Label("pink");
    if (!l)
      End(Outcome::kFailed, fmt::format("{}: the drawers' label is not known", action),
          "perception");
    // after a relocalization the label is where it appeared then, in the estimate's frame now
    if (relocalized_label_) l->position.head<2>() = *relocalized_label_;
    return *l;
  }

  /** Unit vector from the robot to the label, horizontal (the robot faces the drawers' front). */
  Position2 TowardLabel(const SeenLabel& l) const {
    const Position2 d = l.position.head<2>() - robot_.EstimatedPose().pose.translation();
    return d.norm() > 1e-6 ? Position2(d.normalized()) : Position2(1, 0);
  }

  /** Drives (on the floor: by the path planner to 0.45 m, then straight in) or only turns and
   * edges forward (on a drawer's contents) so that the drawer front under the label is
   * kDrawerReach_m ahead of the robot, facing it. */
  void ApproachDrawerFront(const std::string& action) {
    const SeenLabel l = DrawerLabel(action);
    const Position2 face = l.position.head<2>();
    Position2 dir = TowardLabel(l);
    const bool on_floor = robot_.EstimatedPose().z_m < 0.05;
    if (on_floor && (face - robot_.EstimatedPose().pose.translation()).norm() > 0.5) {
      const Position2 near = face - 0.45 * dir;
      if (DriveTo(near, 0.04, std::atan2(dir.y(), dir.x()), action) != Reach::kArrived) {
        End(Outcome::kFailed, fmt::format("{}: could not reach the drawers' front", action),
            "navigation");
      }
      dir = TowardLabel(l);
    }
    // the drawers' normal, as first faced from the floor: near the front (on a drawer's contents)
    // the direction to the label is no longer square to it
    if (on_floor && !drawer_normal_) drawer_normal_ = dir;
    if (drawer_normal_) dir = *drawer_normal_;
    const double yaw = std::atan2(dir.y(), dir.x());
    Ensure("drive", "flat", action);
    if (std::abs(AngleDifference(yaw, robot_.EstimatedPose().pose.yaw())) > 0.03) {
      const BehaviourStatus st = Execute(TurnInPlace{yaw}, "turn", action);
      if (!st.succeeded() && !Recover("retry_turn", st.message))
        End(Outcome::kFailed, "turn failed: " + st.message, CategoryOfFailure(st.failure));
    }
    // the last centimetres straight in: the front is an obstacle on the robot's map
    const Position2 stance = face - kDrawerReach_m * dir;
    const Position2 here = robot_.EstimatedPose().pose.translation();
    if ((stance - here).norm() > 0.02) {
      DriveAlongPath cmd;
      cmd.waypoints = {stance};
      cmd.final_yaw_rad = yaw;
      const BehaviourStatus st = Execute(cmd, "drive", action);
      if (!st.succeeded() && st.failure != FailureReason::kBlockedByLedge &&
          !Recover("replan", "drive to the drawer front failed: " + st.message)) {
        End(Outcome::kFailed, "drive to the drawer front failed: " + st.message,
            CategoryOfFailure(st.failure));
      }
    }
  }

  /** open_drawer: stand before the drawers' front, resolve the action (the Arm's openDrawer),
   * pull open the drawer the binding names (`open_drawer: N`, its rank from the lowest front):
   * the arm grips fronts in its 2-18 cm band, so drawer 1 from the floor, drawer 2 from drawer
   * 1's contents; a drawer out of reach fails, naming it. */
  void OpenDrawerSkill(const std::string& action, const library::ActionRequirement& req,
                       const BoundObject& drawer) {
    ApproachDrawerFront(action);
    const library::Behaviour& b = Ensure(req, req.environment, action);
    const double pull = robot_.EstimatedPose().z_m < 0.05 ? 0.25 : 0.08;
    bool felt_front = false;
    for (int attempt = 0;; ++attempt) {
      const BehaviourStatus st = Execute(planner::OpenDrawer{pull, drawer.drawer}, b.name, action);
      if (st.succeeded()) break;
      if (!Recover("retry_open_drawer", st.message) || attempt >= options_.max_retries)
        End(Outcome::kFailed,
            fmt::format("drawer {} could not be opened: {}", drawer.drawer, st.message),
            st.failure == FailureReason::kNothingInReach ? "navigation"
                                                         : CategoryOfFailure(st.failure));
      if (st.failure == FailureReason::kNothingInReach && !felt_front &&
          robot_.EstimatedPose().z_m < 0.05 && FeelDrawerFront(action)) {
        felt_front = true;
        continue;
      }
      ApproachDrawerFront(action);
    }
    opened_[drawer.drawer] = pull;
    ForgetSwept(DrawerLabel(action), pull);
    Emit("perception", fmt::format("drawer {} pulled open {:.2f} m", drawer.drawer, pull),
         "detected");
    Observe();
  }

  /** Recovery (`feel_front`, Experiment I): the arm found no drawer front in reach (2.5-17 cm
   * ahead) where the map put it kDrawerReach_m ahead: the front camera mounted off along its
   * axis shows the label and fronts up to 5 cm off, and a wheel slip before the label was first
   * seen adds as much (seed 191: the front 22 cm ahead, four tries from the same stance). The
   * robot edges straight ahead along the drawers' normal, up to kFeelFront_m, until the wheels
   * meet the front (the simulator, like the hardware, stops at a step): the front is then
   * kStepFront_m ahead, within the arm's reach. Once per drawer opened from the floor.
   * @returns whether it moved (and so the drawer is to be tried again from here). */
  bool FeelDrawerFront(const std::string& action) {
    const Position2 dir = drawer_normal_.value_or(TowardLabel(DrawerLabel(action)));
    const Pose2 here = robot_.EstimatedPose().pose;
    if (!Recover("feel_front",
                 fmt::format("no drawer front in reach from {}: edge up to {:.2f} m straight "
                             "ahead until the wheels meet it",
                             here.ToString(), kFeelFront_m)))
      return false;
    Ensure("drive", "flat", action);
    DriveAlongPath cmd;
    cmd.waypoints = {here.translation() + kFeelFront_m * dir};
    cmd.final_yaw_rad = std::atan2(dir.y(), dir.x());
    const BehaviourStatus st = Execute(cmd, "drive", action);
    if (!st.succeeded() && st.failure != FailureReason::kBlockedByLedge) return false;
    Emit("perception",
         fmt::format("the wheels {} {:.3f} m on", st.succeeded() ? "met no front" : "met the front",
                     (robot_.EstimatedPose().pose.translation() - here.translation()).norm()),
         "detected");
    return true;
  }

  /** The drawer came out over the floor in front of it, where the robot stood (its footprint was
   * marked known ground): forget what the map held there so the drawer is perceived afresh. */
  void ForgetSwept(const SeenLabel& l, double pull) {
    map::ElevationMap& m = belief_.mutable_map();
    const Position2 dir = TowardLabel(l);
    const Pose2 frame(l.position.head<2>(), std::atan2(dir.y(), dir.x()));
    for (double ax = -(pull + 0.08); ax <= 0.02; ax += m.resolution() / 2) {
      for (double ay = -0.30; ay <= 0.30; ay += m.resolution() / 2) {
        const auto i = m.IndexAt(frame * Position2(ax, ay));
        if (!i) continue;
        m.at(*i) = std::numeric_limits<float>::quiet_NaN();
        felt_[m.LinearIndex(i->x(), i->y())] = 0;
      }
    }
  }

  /** climb_onto drawer N: the top of its contents, before the drawers' front by half the pull,
   * is the goal. An action no configuration can do there (library: climb in a ledge of the
   * measured height) is augmented with a ramp: characterize, choose, build, climb (paper §V-A).
   */
  void ClimbOnto(const std::string& action, const library::ActionRequirement& req,
                 const BoundObject& drawer) {
    const SeenLabel l = DrawerLabel(action);
    const auto it = opened_.find(drawer.drawer);
    if (it == opened_.end())
      End(Outcome::kCannotComplete,
          fmt::format("{}: drawer {} was never opened, so there is nothing to climb onto", action,
                      drawer.drawer));
    const Position2 dir = TowardLabel(l);
    Position2 goal = l.position.head<2>() - (it->second / 2 + 0.02) * dir;
    ledge_pull_ = it->second;
    // the open drawer is nearer than the camera's 0.6 m minimum range: back off to see it
    const Position2 view = l.position.head<2>() - kDrawerView_m * dir;
    if (DriveTo(view, 0.06, std::atan2(dir.y(), dir.x()), action) == Reach::kArrived) {
      Observe();
      Observe();
      // the landmark as this map sees it (fresh frames, not the mean of every sighting since the
      // start): the label and the fronts' normal, against which a later drift shows
      ledge_ref_ = SightDrawers(l.position);
      if (ledge_ref_) {
        drawer_normal_ =
            Position2(std::cos(ledge_ref_->front_yaw), std::sin(ledge_ref_->front_yaw));
        normal_at_ref_ = drawer_normal_;
        Emit("perception",
             fmt::format("drawers' front seen: label at {:.3f}, {:.3f}, fronts facing {:.1f} deg",
                         ledge_ref_->label.x(), ledge_ref_->label.y(),
                         RadToDeg(ledge_ref_->front_yaw)),
             "detected");
      }
    }
    // recovery (relook_drawer) may add two rounds of fresh looks before concluding
    const int kRounds = options_.recovery ? 7 : 5;
    int fresh = -1;  // a characterization of a second look's fresh frames
    for (int round = 0; round < kRounds; ++round) {
      int snap = fresh;
      fresh = -1;
      if (snap < 0) {
        LookAround(8);
        snap = Characterize(
            fmt::format("t = {:.0f} s: drawer {} is open; can the robot climb onto it?",
                        robot_.Now(), drawer.drawer),
            goal);
      }
      const CharacterizationSnapshot& s = result_.characterizations[snap];
      ledge_landmark_ = DrawerLabel(action).position;
      // what the drawer holds: the top of its inside above the robot's ground
      double rise = 0;
      if (s.goal_region >= 0 && s.robot_region >= 0)
        rise =
            s.regions.regions[s.goal_region].height_m - s.regions.regions[s.robot_region].height_m;
      if (s.goal_region < 0 && second_looks_ < 2 && round < kRounds - 1) {
        // the contents fall in no region of the map (a row of cells the camera missed at a
        // grazing angle splits them, and the footprint's erosion leaves too little): a second
        // look from another distance before concluding (always on: how a map is read, not
        // recovery from a fault)
        fresh = SecondLook(l, dir, second_looks_++, &goal);
        continue;
      }
      const bool no_ledge = s.goal_region < 0 || s.goal_region == s.robot_region || rise < 0.08;
      if (no_ledge && earlier_ledge_ && used_earlier_ledge_ < 2 && round < kRounds - 1 &&
          belief_.pieces().size() > earlier_ledge_->pieces &&
          Recover(
              "earlier_ledge",
              fmt::format("drawer {}'s inside {} on this map, but the map of t = {:.0f} s "
                          "showed its ledge ({:.2f} m up) when pieces were missing; {} of "
                          "them are seen now: choose on that map",
                          drawer.drawer, s.goal_region < 0 ? "is in no region" : "makes no ledge",
                          result_.characterizations[earlier_ledge_->snap].t_s, earlier_ledge_->rise,
                          belief_.pieces().size()))) {
        // recovery: a map that showed the ledge was set aside only for want of material, which
        // has been found since; a later map that misses the drawer (frames fused minutes apart
        // smear it, or its top is a region by one cell only) does not close it
        ++used_earlier_ledge_;
        fresh = earlier_ledge_->snap;
        goal = earlier_ledge_->goal;
        ledge_ref_ = earlier_ledge_->ref;
        drawer_normal_ = earlier_ledge_->normal;
        normal_at_ref_ = earlier_ledge_->normal_at_ref;
        relocalized_label_ = earlier_ledge_->relocalized_label;
        continue;
      }
      if (no_ledge && relooked_drawer_ < 2 && round < kRounds - 1 &&
          Recover(
              "relook_drawer",
              fmt::format("drawer {}'s inside {} on this map ({:.2f} m above the floor): look "
                          "at it again in fresh frames from {:.2f} m before the label before "
                          "concluding",
                          drawer.drawer, s.goal_region < 0 ? "is in no region" : "makes no ledge",
                          rise, kSecondLook_m[relooked_drawer_ % 2]))) {
        // recovery: frames fused minutes apart (the estimate drifting between, looking for
        // material) smear the drawer into the floor's region; one fresh look may not show it
        fresh = SecondLook(l, dir, relooked_drawer_++ % 2, &goal, kDrawerRegionArea_m2);
        continue;
      }
      if (no_ledge) {
        End(Outcome::kCannotComplete,
            fmt::format("no ledge feature: drawer {} holds nothing to climb onto (its inside is "
                        "{:.2f} m above the floor; {})",
                        drawer.drawer, rise,
                        s.goal_region < 0 ? "no region there on the map"
                                          : "no ledge between the floor and it"));
      }
      // can a configuration climb it unaided?
      const library::ActionRequirement here =
          library::DesignLibrary::InEnvironment(req, Env("ledge", "height_m", rise));
      const bool unaided =
          setup_.library.Resolve(configuration_, here).kind != library::Resolution::Kind::kNone;
      if (unaided) {
        // the library climbs it: Choose finds the ledge and ChooseAndBuild climbs it unaided
        Emit("note", fmt::format("a configuration climbs drawer {} unaided ({})", drawer.drawer,
                                 here.environment.ToString()));
      } else {
        Emit("note", fmt::format("no configuration climbs drawer {} ({}): augment", drawer.drawer,
                                 here.environment.ToString()));
      }
      if (!unaided && Available(PieceKind::kWedge) + Available(PieceKind::kBlock) == 0)
        FindMaterial();
      std::string why;
      climb_yaw_ = std::atan2(dir.y(), dir.x());
      if (drawer_normal_) climb_yaw_ = std::atan2(drawer_normal_->y(), drawer_normal_->x());
      const bool built = ChooseAndBuild(snap, goal, &why);
      climb_yaw_.reset();
      if (built) return;
      Emit("note", "no augmentation possible yet: " + why);
      // this map shows the ledge: kept for recovery (earlier_ledge) should a later one miss it
      // after the missing pieces are found
      earlier_ledge_ =
          EarlierLedge{snap,       goal,           rise,           belief_.pieces().size(),
                       ledge_ref_, drawer_normal_, normal_at_ref_, relocalized_label_};
      if (round == kRounds - 1) End(Outcome::kCannotComplete, fmt::format("{}: {}", action, why));
      // some of the robot's own pieces are unseen (the ramp's other wedge): look for them all
      // before deciding again
      if (belief_.pieces().size() < belief_.known_tags().size()) {
        CircleKnownPieces();
        FindMaterial(/*all=*/true);
      }
    }
  }

  /** A second look at an open drawer whose contents fell in no region of the map: from
   * kSecondLook_m[round] before the label (farther than the first view: the cells a grazing ray
   * missed are seen at another angle, and the open drawer's near end is well beyond the camera's
   * 0.6 m minimum range), square to the fronts. Its six front frames
   * are characterized alone first (a map of fresh frames and the robot's footprint: frames fused
   * minutes apart with the estimate's drift between smear the drawer until the map's rule for
   * cells seen at two heights leaves it unknown); when the contents are a region there, that
   * characterization is used, else the frames are fused into the belief as well. Recovery
   * (`relook_drawer`) passes @p min_region_area_m2 (kDrawerRegionArea_m2): the drawer's top is
   * barely a region by the terrain's default.
   * @returns the fresh characterization's index when the goal is in a region of it, else -1. */
  int SecondLook(const SeenLabel& l, const Position2& dir, int round, Position2* goal,
                 std::optional<double> min_region_area_m2 = std::nullopt) {
    const Position2 n = drawer_normal_.value_or(dir);
    const double back = kSecondLook_m[std::min(round, 1)];
    Emit("perception",
         fmt::format("the open drawer's contents fall in no region of the map: a second look "
                     "from {:.2f} m before the label",
                     back),
         "detected");
    const Position2 label = relocalized_label_.value_or(l.position.head<2>());
    const Position2 view = label - back * n;
    if (DriveTo(view, 0.05, std::atan2(n.y(), n.x()), "look again") != Reach::kArrived) {
      for (int k = 0; k < 5; ++k) Observe();
      return -1;
    }
    // the drawers as they appear now (the estimate may have drifted since they were mapped): the
    // goal on the fresh map is in front of the fronts seen now, and they are the reference the
    // ledge found on that map is relocalized against later
    const std::optional<DrawerSighting> now =
        SightDrawers(Eigen::Vector3d(label.x(), label.y(), l.position.z()));
    if (!now) {
      for (int k = 0; k < 5; ++k) Observe();
      return -1;
    }
    const Position2 fresh_goal =
        DrawerEdge(now->front_point, now->front_yaw, ledge_pull_ / 2 + 0.02, now->label)
            .translation();
    map::ElevationMap fresh = FreshFrontMap(6, /*own_ground=*/true);
    const int snap = Characterize(
        fmt::format("t = {:.0f} s: the open drawer seen again in 6 fresh frames alone from "
                    "{:.2f} m",
                    robot_.Now(), back),
        fresh_goal, &fresh, min_region_area_m2);
    for (int k = 0; k < 5; ++k) Observe();
    const CharacterizationSnapshot& fs = result_.characterizations[snap];
    if (fs.goal_region < 0 || fs.goal_region == fs.robot_region) return -1;
    *goal = fresh_goal;
    ledge_ref_ = now;
    drawer_normal_ = Position2(std::cos(now->front_yaw), std::sin(now->front_yaw));
    normal_at_ref_ = drawer_normal_;
    relocalized_label_.reset();
    return snap;
  }

  /** Looks for the robot's unseen pieces beside the ones it has seen (the ramp's pieces are stored
   * together; one set up a little apart, a wedge whose tag faces away from every viewpoint so far,
   * is seen from another side): the seen pieces' centre viewed from 0.55 m on four sides, a
   * quarter turn apart starting from the robot's, until every known tag has been seen. */
  void CircleKnownPieces() {
    Position2 c(0, 0);
    int n = 0;
    for (const auto& [tag, p] : belief_.pieces()) {
      if (p.carried || p.used) continue;
      c += p.pose.translation();
      ++n;
    }
    if (n == 0) return;
    c /= n;
    const Position2 d = robot_.EstimatedPose().pose.translation() - c;
    const double a0 = std::atan2(d.y(), d.x());
    for (int k = 1; k <= 4; ++k) {
      if (belief_.pieces().size() >= belief_.known_tags().size()) return;
      const double a = a0 + k * kPi / 2;
      const Position2 view = c + 0.55 * Position2(std::cos(a), std::sin(a));
      Emit("note",
           fmt::format("looking for the unseen pieces beside the seen ones from {:.2f}, {:.2f}",
                       view.x(), view.y()),
           "explore");
      if (DriveTo(view, 0.08, a + kPi, "explore") != Reach::kArrived) continue;
      Observe();
      Observe();
    }
  }

  /** Explores (half-metre moves, looking around after each) until some of the robot's own
   * augmentation modules are seen; bounded by MissionOptions::max_explorations. */
  void FindMaterial(bool all = false) {
    const Position2 from = robot_.EstimatedPose().pose.translation();
    for (int k = 0; k < options_.max_explorations; ++k) {
      if (!all && Available(PieceKind::kWedge) + Available(PieceKind::kBlock) > 0) return;
      if (all && belief_.pieces().size() >= belief_.known_tags().size()) return;
      const double a = robot_.EstimatedPose().pose.yaw() + kPi / 2 + k * 2.1;
      const Position2 target = from + 0.5 * Position2(std::cos(a), std::sin(a));
      Emit("note",
           fmt::format("looking for augmentation modules towards {:.2f}, {:.2f}", target.x(),
                       target.y()),
           "explore");
      DriveTo(target, 0.1, std::nullopt, "explore");
      LookAround(8);
    }
  }

  /** inspect drawer N: resolve the action (a configuration with inspect in a drawer
   * environment), face the drawers, look with the front camera. */
  void Inspect(const std::string& action, const library::ActionRequirement& req,
               const BoundObject& drawer) {
    if (inspected_) return;
    const library::Behaviour& b = Ensure(req, req.environment, action);
    const SeenLabel l = DrawerLabel(action);
    const Position2 dir = TowardLabel(l);
    const BehaviourStatus st = Execute(TurnInPlace{std::atan2(dir.y(), dir.x())}, "turn", action);
    if (!st.succeeded() && !Recover("retry_turn", st.message))
      End(Outcome::kFailed, "turn failed: " + st.message, CategoryOfFailure(st.failure));
    const std::size_t before = belief_.KnownCells();
    Observe();
    Observe();
    inspected_ = true;
    Emit("perception",
         fmt::format("inspected drawer {} with {} ({}): {} map cells known ({} new)", drawer.drawer,
                     b.name, b.configuration, belief_.KnownCells(), belief_.KnownCells() - before),
         "detected");
  }

  void Find(const TaskGoal& g) {
    if (belief_.Label(g.color)) return;
    LookAround(16);
    for (int k = 0; k < options_.max_explorations && !belief_.Label(g.color); ++k) {
      // explore: drive half a metre where the map is least known, then look around
      const Pose2 p = robot_.EstimatedPose().pose;
      const Position2 target = p * Position2(0.5 * std::cos(k * 2.1), 0.5 * std::sin(k * 2.1));
      Emit("note", fmt::format("exploring towards {:.2f}, {:.2f}", target.x(), target.y()),
           "explore");
      DriveTo(target, 0.1, std::nullopt, "explore");
      LookAround(12);
    }
    if (!belief_.Label(g.color)) {
      End(Outcome::kFailed,
          fmt::format("the {} {} was never seen", g.color, g.zone ? "zone" : "label"),
          "perception");
    }
    const auto l = belief_.Label(g.color);
    Emit("perception",
         fmt::format("{} {} seen at {:.2f}, {:.2f}, {:.2f}", g.color, g.zone ? "zone" : "label",
                     l->position.x(), l->position.y(), l->position.z()),
         "detected");
  }

  /** The cell at @p p is known free ground on the current navigation grid. */
  bool IsFree(const Position2& p) const {
    const map::ElevationMap m = WorkingMap();
    const NavGrid g = Grid(m);
    const auto i = m.IndexAt(p);
    return i && g.At(i->x(), i->y()) == NavCell::kFree;
  }

  /** The cell at @p p is on the map and not blocked (free, or unknown: the robot's own table is
   * often known only along the strip it drove). */
  bool IsStandable(const Position2& p) const {
    const map::ElevationMap m = WorkingMap();
    const NavGrid g = Grid(m);
    const auto i = m.IndexAt(p);
    return i && g.At(i->x(), i->y()) != NavCell::kBlocked;
  }

  static double ZoneMargin(const SeenLabel& l) {
    if (!l.extent) return kInZoneMargin_m;
    return std::min(kInZoneMargin_m, 0.25 * l.extent->Size().minCoeff());
  }

  /** Recovery `confirm_zone`: the last frame of the downward camera (every Observe captures one)
   * shows the zone @p l whole on the robot's own level, and that sighting is the same zone
   * (ZoneSeenAgain) with its centre more than kConfirmZoneShift_m from the believed one
   * (ZoneSightingCorrects): the zone is taken as the downward camera measured it, in the
   * estimate the robot has now, and the approach goes on to its centre. The zone was located
   * from the other table minutes before (resight_zone's look is the last the front camera can
   * take: across the gap the zone is nearer than its 0.6 m minimum range), and the turns and the
   * crossing since drift the estimate by degrees with no tag of the world in view. Once per
   * sighting, at most kConfirmZoneViews a mission. @returns whether the zone was re-taken. */
  bool ConfirmZone(const TaskGoal& g, const SeenLabel& l) {
    if (!options_.recovery || !g.zone || !l.extent || !belief_.last_down() ||
        confirm_zone_ >= kConfirmZoneViews)
      return false;
    const double ground_z = robot_.EstimatedPose().z_m;
    if (std::abs(l.position.z() - ground_z) > kZoneLevel_m) return false;  // not on its level
    const auto seen = ZoneInDownFrame(*belief_.last_down(), perception::PinkClass(), ground_z);
    if (!seen || !ZoneSightingCorrects(*l.extent, *seen)) return false;
    if (!Recover("confirm_zone",
                 fmt::format("the downward camera sees the {} zone whole at {:.2f}, {:.2f} "
                             "({:.2f} x {:.2f} m), {:.3f} m from where it was believed "
                             "({:.2f}, {:.2f}): the robot is not in it; take it as seen from "
                             "here and drive in",
                             g.color, seen->Center().x(), seen->Center().y(), seen->Size().x(),
                             seen->Size().y(), (seen->Center() - l.Center()).norm(), l.Center().x(),
                             l.Center().y())))
      return false;
    ++confirm_zone_;
    SeenLabel z = l;
    z.position.x() = seen->Center().x();
    z.position.y() = seen->Center().y();
    z.extent = *seen;
    z.extent_weight += kDownZoneWeight;
    belief_.TakeLabels(g.color);
    belief_.RestoreLabels({z});
    return true;
  }

  /** Drives into the zone: to its centre as estimated from its perceived extent, first stopping
   * kZoneViewpoint_m before it (facing it) to see it from nearer when it is far, re-estimating
   * the centre on every round. */
  Reach ApproachZone(const TaskGoal& g) {
    Reach r = Reach::kNoPath;
    for (int leg = 0; leg < 4; ++leg) {
      const auto l = belief_.Label(g.color);
      if (!l) End(Outcome::kFailed, "the goal is not known", "perception");
      const Position2 here = robot_.EstimatedPose().pose.translation();
      const Position2 centre = l->Center();
      // a zone the downward camera sees whole lies before the robot, not under it
      if (ConfirmZone(g, *l)) continue;
      if (InsideZone(*l, here, ZoneMargin(*l))) return Reach::kArrived;
      const Position2 to = centre - here;
      const Position2 view = centre - kZoneViewpoint_m * to.normalized();
      if (to.norm() > kZoneViewpoint_m + 0.2 && !viewed_ && IsFree(view)) {
        viewed_ = true;  // once per visit: later legs re-estimate on the way
        r = DriveTo(view, 0.08, std::atan2(to.y(), to.x()), g.action);
        if (r != Reach::kArrived) return r;
        Observe();
        Observe();
        const auto seen = belief_.Label(g.color);
        Emit("perception",
             fmt::format("{} zone re-estimated from {:.2f} m: centre {:.2f}, {:.2f}{}", g.color,
                         kZoneViewpoint_m, seen->Center().x(), seen->Center().y(),
                         seen->extent
                             ? fmt::format(", extent {:.2f} x {:.2f} m", seen->extent->Size().x(),
                                           seen->extent->Size().y())
                             : std::string()),
             "detected");
        continue;
      }
      // to the centre itself, not within the margin of it: the zone's estimate and the robot's
      // own err by centimetres, and each one spent stopping short is lost to them
      const double tol = l->extent ? 0.015 : 0.05;
      r = DriveTo(centre, tol, std::nullopt, g.action);
      if (r == Reach::kNoPath) {
        const map::ElevationMap m = WorkingMap();
        const NavGrid grid = Grid(m);
        auto cls = [&](const Position2& p) {
          const auto i = m.IndexAt(p);
          if (!i) return "outside the map";
          const NavCell c = grid.At(i->x(), i->y());
          return c == NavCell::kFree ? "free" : c == NavCell::kUnknown ? "unknown" : "blocked";
        };
        Emit("note",
             fmt::format("no path from {:.2f}, {:.2f} ({}) to the zone's centre {:.2f}, "
                         "{:.2f} ({})",
                         here.x(), here.y(), cls(here), centre.x(), centre.y(), cls(centre)));
        // the centre's cell may be blocked on the map (a noisy height seen from afar): any
        // reachable point inside the zone (its extent less the margin) does, nearest the centre
        if (l->extent) {
          const double mg = ZoneMargin(*l) + 0.01;
          std::optional<Position2> best;
          for (double x = l->extent->min.x() + mg; x <= l->extent->max.x() - mg; x += 0.02) {
            for (double y = l->extent->min.y() + mg; y <= l->extent->max.y() - mg; y += 0.02) {
              const Position2 q(x, y);
              const auto i = m.IndexAt(q);
              if (!i || grid.At(i->x(), i->y()) == NavCell::kBlocked) continue;
              if (!best || (q - centre).norm() < (*best - centre).norm()) best = q;
            }
          }
          if (best) {
            Emit("note", fmt::format("driving to {:.2f}, {:.2f} inside the zone instead", best->x(),
                                     best->y()));
            r = DriveTo(*best, 0.02, std::nullopt, g.action);
          } else if (options_.recovery && crossed_bridge_ && straight_to_zone_ < 1 &&
                     ZoneWithinBlindReach(*l, here, robot_.EstimatedPose().z_m, kZoneBlind_m,
                                          kZoneLevel_m) &&
                     cls(here) == std::string("free") &&
                     Recover("straight_to_zone",
                             fmt::format("no cell of the {} zone is reachable on the map, its "
                                         "centre {:.2f} m away on the robot's level: its cells "
                                         "were seen from afar and no frame from here sees them "
                                         "again; drive straight into it",
                                         g.color, (centre - here).norm()))) {
            // recovery: across a bridge, every cell of the zone blocked (a frame fused from the
            // other table with its pose off by degrees leaves the far table's cells centimetres
            // low, in stripes) while the zone lies nearer than the camera's minimum range: the
            // wheels stop at a drop, as anywhere
            ++straight_to_zone_;
            Ensure("drive", "flat", g.action);
            DriveAlongPath cmd;
            cmd.waypoints = {centre};
            const BehaviourStatus st = Execute(cmd, "drive", g.action);
            if (!st.succeeded() && st.failure == FailureReason::kDropAhead) FeelEdge(false);
            Observe();
            continue;
          }
        }
      }
      if (r != Reach::kArrived) return r;
    }
    const auto l = belief_.Label(g.color);
    if (l && InsideZone(*l, robot_.EstimatedPose().pose.translation(), ZoneMargin(*l)))
      return Reach::kArrived;
    if (r == Reach::kArrived) {
      End(Outcome::kFailed,
          fmt::format("the robot reached the {} zone's estimated centre but is not inside its "
                      "perceived extent{}",
                      g.color, l && l->extent ? "" : " (no complete sighting of the zone)"),
          "perception");
    }
    return r;
  }

  /** Recovery when no feature links the robot's region to the goal's (paper §III-C: the map is
   * re-perceived and re-characterized): the camera sees nothing nearer than 0.6 m, so the edge
   * the robot stopped at is seen from 0.75 m back, facing the goal, frame after frame (fresh
   * measurements take over cells a wrong frame corrupted: the fusion's multi-height rule). */
  void Reperceive(const Position2& goal) {
    const Position2 here = robot_.EstimatedPose().pose.translation();
    const Position2 to_goal = (goal - here).normalized();
    const Position2 view = here - 0.75 * to_goal;
    const double yaw = std::atan2(to_goal.y(), to_goal.x());
    if (DriveTo(view, 0.06, yaw, "look again") != Reach::kArrived)
      DriveTo(here - 0.45 * to_goal, 0.06, yaw, "look again");
    for (int k = 0; k < 6; ++k) Observe();
  }

  /** Recovery `fresh_map` (re-perceive, paper §III-C): when the belief's map still shows no
   * feature between the robot's region and the goal's after `reperceive` (frames fused with a
   * wrong camera pose smear a table's edge over cells that are no table: the templates then
   * match nothing), the way is characterized on a map of fresh frames alone: 0.75 m back from
   * where the robot is, facing the goal, kGapViewFrames front frames fused into a map of the
   * belief's geometry, with the robot's own footprint (it stands there) and nothing else.
   * @returns the snapshot's index, or -1 when the viewpoint is not reached. */
  int FreshCharacterization(const Position2& goal) {
    const Position2 here = robot_.EstimatedPose().pose.translation();
    const Position2 to_goal = (goal - here).normalized();
    const double yaw = std::atan2(to_goal.y(), to_goal.x());
    if (DriveTo(here - 0.75 * to_goal, 0.06, yaw, "look again") != Reach::kArrived &&
        DriveTo(here - 0.45 * to_goal, 0.06, yaw, "look again") != Reach::kArrived)
      return -1;
    map::ElevationMap fresh = FreshFrontMap(kGapViewFrames, /*own_ground=*/true);
    Observe();
    return Characterize(fmt::format("t = {:.0f} s: the way seen again in {} fresh frames alone",
                                    robot_.Now(), kGapViewFrames),
                        goal, &fresh);
  }

  /** For recovery `turned_stance`: a stance as far from @p target as @p stance, turned about the
   * target by 15-60 degrees (nearest first), facing it, on a free cell of @p g that a path from
   * the robot reaches; nullopt if none. The arm's reach (ahead of the robot, within 20 cm
   * sideways) does not depend on the target's heading. */
  std::optional<Pose2> TurnedPlaceStance(const Pose2& target, const Pose2& stance,
                                         const NavGrid& g) const {
    const Position2 t = target.translation();
    const Position2 back = stance.translation() - t;
    const Position2 here = robot_.EstimatedPose().pose.translation();
    for (const double deg : {15.0, -15.0, 30.0, -30.0, 45.0, -45.0, 60.0, -60.0}) {
      const double a = DegToRad(deg);
      const Position2 s = t + Eigen::Rotation2Dd(a) * back;
      const map::Index c = g.CellOf(s);
      if (!g.Inside(c.x(), c.y()) || g.At(c.x(), c.y()) != NavCell::kFree) continue;
      double cost = 0;
      if (!PlanPath(g, here, s, 0.02, options_.navigation.unknown_cost, &cost)) continue;
      const Position2 d = t - s;
      return Pose2(s, std::atan2(d.y(), d.x()));
    }
    return std::nullopt;
  }

  /** Recovery (`free_ground`): no stance to reach @p what is planned from @p here on @p g (the
   * robot's cell hemmed in by the obstacles' inflation: it stands at a table's edge or beside a
   * piece, and the planner clears only 6 cm round its start): drives straight to the nearest
   * free cell 8-35 cm away (NearestFreeCell; the robot stops by itself at a drop), looks around
   * and @returns true to search again; false with recovery off or no free cell near. */
  bool StepOntoFreeGround(const NavGrid& g, const Position2& here, const std::string& what,
                          const std::string& action) {
    const std::optional<Position2> to = NearestFreeCell(g, here, 0.08, 0.35);
    if (!to || !Recover("free_ground", fmt::format("no way from {:.2f}, {:.2f} to reach {}: step "
                                                   "onto the free ground at {:.2f}, {:.2f}",
                                                   here.x(), here.y(), what, to->x(), to->y())))
      return false;
    Ensure("drive", "flat", action);
    DriveAlongPath cmd;
    cmd.waypoints = {*to};
    const BehaviourStatus st = Execute(cmd, "drive", action);
    if (!st.succeeded() && st.failure == FailureReason::kDropAhead) FeelEdge(false);
    LookAround(8);
    return true;
  }

  /** Where the near edge of the gap along @p axis was felt (metres along it), from the drives
   * that stopped at a drop (the edge kFeltFront_m ahead of the pose): the felt drop nearest
   * @p near_edge_m by FeltEdgeShift's rule (within kFeltEdgeWindow_m of it, less than 0.35 m
   * beside the axis, the robot facing along it within 30 degrees), without its noise floor (a
   * felt edge where the map has it is a measurement too). Until session 6 this was a copy of
   * that rule with the old 8 cm window. */
  std::optional<double> FeltNearEdge(const Pose2& axis, double near_edge_m) const {
    const std::optional<double> shift =
        FeltEdgeShift(axis, -2 * near_edge_m, felt_drops_, kFeltFront_m, kFeltEdgeWindow_m, 0.0);
    if (!shift) return std::nullopt;
    return near_edge_m + *shift;
  }

  /** Where the robot's own table ends along the line @p lateral_m beside @p axis on @p m (metres
   * along the axis): the last known cell level with the robot's ground, scanning back from the
   * axis origin (the gap's middle). Unlike GapEdges, cells marked as felt count: on a fresh
   * map of the camera alone they are where the camera put its table. */
  std::optional<double> CameraNearEdge(const map::ElevationMap& m, const Pose2& axis,
                                       double lateral_m) const {
    const double z0 = robot_.EstimatedPose().z_m;
    for (double x = 0; x > -0.6; x -= m.resolution() / 2) {
      const auto i = m.IndexAt(axis * Position2(x, lateral_m));
      if (!i) return std::nullopt;
      const float h = m.at(*i);
      if (std::isfinite(h) && std::abs(h - z0) < 0.03) return x;
    }
    return std::nullopt;
  }

  /** The working map with every cell @p corrected (fresh frames fused with the camera's learnt
   * bias corrected) knows put in its place: the robot's own table, which the fresh frames from
   * kGapView_m barely reach (the camera sees nothing nearer than 0.6 m, and the cells at the near
   * edge are marked as felt), stays as the working map has it, its edge where the wheels felt
   * it; the gap and the far side are as the corrected camera sees them now. */
  map::ElevationMap CorrectedWorkingMap(const map::ElevationMap& corrected) const {
    map::ElevationMap m = belief_.map();
    const std::span<const float> c = corrected.heights();
    const std::span<float> h = m.heights();
    for (std::size_t i = 0; i < h.size() && i < c.size(); ++i) {
      if (std::isfinite(c[i])) h[i] = c[i];
    }
    return m;
  }

  /** Recovery (`recalibrate_camera`): no structure of the pieces serves a gap measured wider
   * than they allow, when the wheels felt its near edge. The front camera's mounting may be off
   * along its axis (§VI: features located not accurately enough): its map moves the far edge
   * while the working map keeps the near edge where the wheels felt it. The robot looks at the
   * gap from kGapView_m before its middle, along its axis, in kGapViewFrames fresh frames; the
   * camera's own near edge on them (median over 13 lines across it) less the felt edge is the
   * camera's bias along its axis (EstimateCameraAxisBias). Between 1.5 and 10 cm, the frames
   * are fused again with the camera's pose corrected by it (CorrectAlongOpticalAxis; every fresh
   * map from then on is corrected alike) and the structure chosen on that map, the feature and
   * regions kept. Only when the pieces would serve a gap kCameraDoubt_m narrower; at most twice
   * a mission. A gap truly too wide stays so: the camera then agrees with the felt edge.
   * @returns true when a structure was chosen and built on the corrected map. */
  bool RecalibrateCamera(int snap, const Position2& goal, const std::string& color) {
    if (!options_.recovery || recalibrated_ >= 2 || unbridged_.empty()) return false;
    library::Materials have;
    have.blocks = Available(PieceKind::kBlock);
    have.wedges = Available(PieceKind::kWedge);
    have.geometry = setup_.library.pieces();
    std::optional<UnbridgedGap> gap;
    std::optional<double> felt;
    for (const UnbridgedGap& u : unbridged_) {
      const double narrower = u.width_m - kCameraDoubt_m;
      if (narrower <= 0 || setup_.structures.CandidatesFor("gap", narrower, have).empty())
        continue;  // the pieces fall short whatever the camera's error: not a camera matter
      felt = FeltNearEdge(u.pose, -u.width_m / 2);
      if (felt) {
        gap = u;
        break;
      }
    }
    if (!gap) return false;
    if (!Recover("recalibrate_camera",
                 fmt::format("the gap at {} measures {:.3f} m, wider than the pieces serve, within "
                             "{:.2f} m of a width they do: compare the camera's near edge with "
                             "the one the wheels felt",
                             gap->pose.ToString(), gap->width_m, kCameraDoubt_m)))
      return false;
    ++recalibrated_;
    const std::optional<int> fresh = LearnCameraBias(snap, gap->pose, *felt);
    if (!fresh) return false;
    std::string why;
    goal_color_ = color;
    const bool built = ChooseAndBuild(*fresh, goal, &why);
    goal_color_.reset();
    if (!built) Emit("note", "nothing to build on the corrected map either: " + why);
    return built;
  }

  /** Recovery (`recalibrate_camera`, before building): the bridge of @p plan would rest less than
   * kTightSupport_m beyond the library's minimum support on each side of its gap as measured,
   * the camera's bias along its axis is not learnt yet and the wheels felt the near edge: a
   * camera mounted long reads the gap up to 5 cm wide, and the bridge, centred on that gap from
   * the felt near edge, goes half that too far (Exp. II seeds 100, 145: 0.20 m read for 0.16 m,
   * the near wedge 5 mm onto the table, fallen at its release). The camera is checked against
   * the felt edge as for a gap read too wide (LearnCameraBias); with a bias b learnt the gap is
   * taken b narrower and the bridge moves b / 2 nearer (its near edge stays where it was felt).
   * A camera mounted short (b negative) reads the gap |b| narrow: the gap is taken |b| wider and
   * the bridge moves |b| / 2 further; when the chosen bridge does not span that gap, the structure
   * is chosen again for it on the same map (Exp. II seed 170: bridge-80 on a gap read 0.12 m,
   * 0.154 m seen after its release, fallen in), and with none of the pieces that spans it the
   * plan stays as chosen. Shares recalibrate_camera's bound (twice a mission). @returns the
   * snapshot to build on. */
  int RecalibrateBeforeBuilding(int snap, const Position2& goal, Plan* plan) {
    if (!options_.recovery || recalibrated_ >= 2 || camera_bias_m_ || !plan->design ||
        plan->design->kind != "bridge")
      return snap;
    if (!BridgeAtItsLimit(plan->design->length_m, plan->size_m, library::kMinBridgeSupport_m,
                          kTightSupport_m))
      return snap;
    const double support = (plan->design->length_m - plan->size_m) / 2;
    const std::optional<double> felt = FeltNearEdge(plan->pose, -plan->size_m / 2);
    if (!felt || !gap_look_) return snap;
    if (!Recover("recalibrate_camera",
                 fmt::format("the {} would rest {:.3f} m on each side of the gap at {} measured "
                             "{:.3f} m, less than {:.3f} m: compare the camera's near edge with "
                             "the one the wheels felt before building",
                             plan->design->name, support, plan->pose.ToString(), plan->size_m,
                             library::kMinBridgeSupport_m + kTightSupport_m)))
      return snap;
    ++recalibrated_;
    // the camera's own near edge on remeasure_gap's fresh frames against the felt one (no drive,
    // no frames of its own: a second look moved the robot and re-rolled the rest of the mission)
    std::vector<double> edges;
    for (double lat = -0.12; lat <= 0.12 + 1e-9; lat += 0.02) {
      if (const auto e = CameraNearEdge(*gap_look_, plan->pose, lat)) edges.push_back(*e);
    }
    const std::optional<CameraAxisBias> est = EstimateCameraAxisBias(edges, *felt);
    if (est && est->bias_m <= -0.015 && est->bias_m >= -0.10)
      return ShortCameraBeforeBuilding(snap, goal, *est, plan);
    if (!est || est->bias_m < 0.015 || est->bias_m > 0.10) {
      Emit("note", est ? fmt::format("the camera puts the near edge {:+.3f} m from where it was "
                                     "felt ({} lines): the gap is as measured",
                                     est->bias_m, est->lines)
                       : fmt::format("the camera's near edge was seen on {} lines, too few or "
                                     "too ragged to compare with the felt one",
                                     edges.size()));
      return snap;
    }
    // the near edge is where the wheels felt it, the far edge where the camera put it: the camera
    // mapping surfaces b too far read the gap b wider. The bridge, centred from the felt edge on
    // the gap as measured, goes b / 2 nearer and the gap is taken b narrower (not chosen again on
    // a corrected map: seed 91 read it 0.20 m there, wider than the 0.19 m first measured)
    const double b = std::clamp(est->bias_m, 0.0, plan->size_m / 2);
    const CorrectedGap g = CorrectGapForCameraBias(plan->size_m, b);
    Emit("note", fmt::format("the far edge was mapped {:+.3f} m too far (near edge {:+.3f} m from "
                             "the felt one on {} lines): the gap taken {:.3f} m wide (was {:.3f} "
                             "m), the {} {:.3f} m nearer",
                             b, est->bias_m, est->lines, g.width_m, plan->size_m,
                             plan->design->name, -g.shift_m));
    plan->pose = plan->pose * Pose2(g.shift_m, 0.0, 0.0);
    plan->narrowed_m = plan->size_m - g.width_m;
    plan->size_m = g.width_m;
    // learnt as recalibrate_camera learns it: the later fresh maps (relook_gap's) and the working
    // map's later frames are corrected, and relook_gap takes its fresh gap as it sees it
    camera_bias_m_ = est->bias_m;
    belief_.SetFrontCameraAxisBias(camera_bias_m_);
    return snap;
  }

  /** RecalibrateBeforeBuilding for a camera mounted short (@p est: a bias of -1.5 to -10 cm): the
   * far edge was mapped |b| too near, so the gap is |b| wider than measured and its middle |b| / 2
   * further (CorrectGapForCameraBias). A bridge of @p plan that does not span that gap
   * (BridgeSpans) is replaced by the structure chosen again for it on snapshot @p snap
   * (min_gap_m_, as for a fresh look that reads the gap wider); with none, the plan stays as
   * chosen. Otherwise the plan moves onto the corrected gap. The bias is not learnt (felt_edge and
   * relook_gap's shift handle a camera mounted short already; seeds 26, 37). @returns @p snap. */
  int ShortCameraBeforeBuilding(int snap, const Position2& goal, const CameraAxisBias& est,
                                Plan* plan) {
    const CorrectedGap g = CorrectGapForCameraBias(plan->size_m, est.bias_m);
    std::string was;
    if (!BridgeSpans(plan->design->length_m, g.width_m, library::kMinBridgeSupport_m)) {
      min_gap_m_ = g.width_m;
      std::string why;
      const std::optional<Plan> longer = Choose(snap, goal, &why);
      min_gap_m_.reset();
      if (!longer || !longer->design || longer->design->kind != "bridge" ||
          !BridgeSpans(longer->design->length_m, g.width_m, library::kMinBridgeSupport_m)) {
        Emit("note", fmt::format("the far edge was mapped {:.3f} m too near (near edge {:+.3f} m "
                                 "from the felt one on {} lines): the gap is {:.3f} m wide, and no "
                                 "bridge of the pieces spans it ({}): keeping the {}",
                                 -est.bias_m, est.bias_m, est.lines, g.width_m,
                                 longer ? "none longer" : why, plan->design->name));
        return snap;
      }
      was = fmt::format(", the {} instead of the {}", longer->design->name, plan->design->name);
      *plan = *longer;  // chosen on the same map for the same gap: its middle is the first's
    }
    Emit("note", fmt::format("the far edge was mapped {:.3f} m too near (near edge {:+.3f} m from "
                             "the felt one on {} lines): the gap taken {:.3f} m wide (was {:.3f} "
                             "m){}, {:.3f} m further",
                             -est.bias_m, est.bias_m, est.lines, g.width_m, g.width_m + est.bias_m,
                             was, g.shift_m));
    plan->pose = plan->pose * Pose2(g.shift_m, 0.0, 0.0);
    plan->size_m = g.width_m;
    return snap;
  }

  /** For recovery `recalibrate_camera`: looks at the gap along @p gap_pose (its middle, x across
   * it) from kGapView_m before its middle in kGapViewFrames fresh frames and compares the
   * camera's own near edge on them (median over 13 lines across it) with the one the wheels
   * felt at @p felt (metres along the axis): the difference is the camera's bias along its axis
   * (EstimateCameraAxisBias). Between 1.5 and 10 cm (the sign of a camera that maps surfaces too
   * far, which reads a gap too wide) it is learnt (camera_bias_m_, the working map's later frames
   * corrected too) and @returns a new snapshot of @p snap on the working map overlaid with the
   * frames fused again corrected (CorrectedWorkingMap); nullopt when no bias is learnt. */
  std::optional<int> LearnCameraBias(int snap, const Pose2& gap_pose, double felt) {
    const Position2 c = gap_pose.translation();
    const Position2 at =
        c - kGapView_m * Position2(std::cos(gap_pose.yaw()), std::sin(gap_pose.yaw()));
    if (!IsStandable(at) ||
        DriveTo(at, 0.05, gap_pose.yaw(), "look at the gap") != Reach::kArrived) {
      Emit("note", "no free viewpoint before the gap: the camera is not recalibrated");
      return std::nullopt;
    }
    std::vector<RgbdFrame> frames;
    for (int k = 0; k < kGapViewFrames; ++k) frames.push_back(sensors_.CaptureFront());
    Observe();
    const map::ElevationMap& b = belief_.map();
    auto fuse = [&](double bias_m) {
      map::ElevationMap m(b.size_x(), b.size_y(), b.resolution(), b.origin());
      perception::ElevationFusion fusion(&m);
      for (RgbdFrame f : frames) {
        f.world_from_camera = CorrectAlongOpticalAxis(f.world_from_camera, bias_m);
        fusion.Fuse(f);
      }
      return m;
    };
    const double prior = camera_bias_m_.value_or(0.0);
    const map::ElevationMap seen = fuse(prior);
    std::vector<double> edges;
    for (double lat = -0.12; lat <= 0.12 + 1e-9; lat += 0.02) {
      if (const auto e = CameraNearEdge(seen, gap_pose, lat)) edges.push_back(*e);
    }
    const std::optional<CameraAxisBias> est = EstimateCameraAxisBias(edges, felt);
    // a second look with the bias learnt before: the corrected camera agrees with the felt edge,
    // so the bias stands and the gap is chosen on the corrected map again (seed 142: the first
    // corrected map held too little of the near table to measure the gap; the working map, fused
    // before the bias was learnt, still read 0.22 m)
    const bool confirmed = prior >= 0.015 && est && std::abs(est->bias_m) < 0.015;
    // only a camera that maps surfaces too far explains a gap read too wide (one that maps them
    // too near makes the far edge nearer still): a shift the other way is the pose estimate's
    // (a tag's frame off by degrees moves every frame alike), not the camera's
    if (!confirmed && (!est || est->bias_m < 0.015 || est->bias_m > 0.10)) {
      Emit("note", est ? fmt::format("the camera puts the near edge {:+.3f} m from where it was "
                                     "felt ({} lines): no bias that explains the width, the gap "
                                     "is as measured",
                                     est->bias_m, est->lines)
                       : fmt::format("the camera's near edge was seen on {} lines, too few or "
                                     "too ragged to compare with the felt one",
                                     edges.size()));
      return std::nullopt;
    }
    camera_bias_m_ = prior + est->bias_m;
    // the working map too, from now on (review, session 5: only the fresh maps were corrected)
    belief_.SetFrontCameraAxisBias(camera_bias_m_);
    Emit("perception",
         fmt::format("front camera {} by the felt edge: it maps {:+.3f} m along its axis "
                     "(near edge {:+.3f} m from the felt one on {} lines, spread {:.3f} m)",
                     confirmed ? "calibration confirmed" : "recalibrated", *camera_bias_m_,
                     est->bias_m, est->lines, est->spread_m),
         "detected");
    CharacterizationSnapshot copy = result_.characterizations[snap];
    copy.t_s = robot_.Now();
    copy.caption = fmt::format(
        "t = {:.0f} s: the gap seen again, the front camera corrected by {:+.3f} m along its axis",
        robot_.Now(), -*camera_bias_m_);
    copy.map = CorrectedWorkingMap(fuse(*camera_bias_m_));
    copy.chosen_feature = -1;
    result_.characterizations.push_back(std::move(copy));
    return static_cast<int>(result_.characterizations.size()) - 1;
  }

  void Visit(const TaskGoal& g) {
    if (!belief_.Label(g.color)) End(Outcome::kFailed, "the goal is not known", "perception");
    int stops = 0;
    for (int round = 0; round < 8; ++round) {
      const Reach r = ApproachZone(g);
      if (r == Reach::kArrived) return;
      if (r == Reach::kStopped) ++stops;
      const Position2 goal = belief_.Label(g.color)->Center();
      // the way is not driveable: is there a feature a structure could augment?
      LookAround(8);
      const int snap = Characterize(
          fmt::format("t = {:.0f} s: the way to the goal is blocked", robot_.Now()), goal);
      std::string why;
      goal_color_ = g.color;
      const bool built = ChooseAndBuild(snap, goal, &why);
      goal_color_.reset();
      if (built) continue;
      Emit("note", "no augmentation possible yet: " + why);
      if (RecalibrateCamera(snap, goal, g.color)) continue;
      if ((why.find("no feature links") != std::string::npos ||
           why.find("no gap to bridge there") != std::string::npos) &&
          reperceived_ < 2 &&
          Recover("reperceive",
                  "no feature where the way is blocked: look at it again from further back")) {
        ++reperceived_;
        Reperceive(goal);
        continue;
      }
      if ((why.find("no feature links") != std::string::npos ||
           why.find("no gap to bridge there") != std::string::npos) &&
          fresh_maps_ < 2 &&
          Recover("fresh_map",
                  "still no feature on the map (frames of wrong poses may have blurred the "
                  "edges): characterize a map of fresh frames alone")) {
        ++fresh_maps_;
        const int fs = FreshCharacterization(goal);
        std::string fresh_why;
        goal_color_ = g.color;
        const bool fresh_built = fs >= 0 && ChooseAndBuild(fs, goal, &fresh_why);
        goal_color_.reset();
        if (fresh_built) continue;
        if (fs >= 0) Emit("note", "nothing to build on the fresh map either: " + fresh_why);
        continue;
      }
      if (belief_.pieces().size() < belief_.known_tags().size() && !circled_for_material_ &&
          Recover("search_material",
                  fmt::format("{} of the robot's {} pieces unseen: look at the seen ones from all "
                              "sides (an unseen piece may lie beside one, its tag hidden)",
                              belief_.known_tags().size() - belief_.pieces().size(),
                              belief_.known_tags().size()))) {
        circled_for_material_ = true;
        CircleKnownPieces();
        continue;
      }
      if (belief_.pieces().size() < belief_.known_tags().size() && explored_for_material_ < 2) {
        // some of the robot's own pieces are unseen: look for them, then decide again
        ++explored_for_material_;
        FindMaterial(/*all=*/true);
        continue;
      }
      if (r == Reach::kNoPath || stops >= 3 || round >= 7) {
        End(Outcome::kCannotComplete, fmt::format("the goal cannot be reached: {}", why));
      }
    }
    End(Outcome::kCannotComplete,
        "the goal cannot be reached: no driveable way and no structure helps");
  }

  RobotInterface& robot_;
  SensorInterface& sensors_;
  const MissionSetup& setup_;
  const MissionOptions& options_;
  MissionResult& result_;
  Belief belief_;
  std::vector<std::uint8_t> felt_;
  std::string configuration_;
  int modules_ = 3;
  std::set<std::string> done_;
  std::deque<Design> designs_;    ///< the structures considered (Plan::design points here)
  bool viewed_ = false;           ///< the zone was re-estimated from its viewpoint
  std::map<int, double> opened_;  ///< drawer (from the floor) -> how far it was pulled, m
  bool inspected_ = false;
  int explored_for_material_ = 0;          ///< Visit's explorations for unseen pieces
  int reperceived_ = 0;                    ///< Visit's re-perceptions of a featureless way
  std::optional<std::string> goal_color_;  ///< the zone Visit goes to while it builds
  std::vector<Pose2> felt_drops_;          ///< the estimate where each drive stopped at a drop
  /// the last felt drop while the robot still stands there (only turned since): felt_drops_'s index
  std::optional<std::size_t> felt_standing_;
  int fresh_maps_ = 0;  ///< Visit's characterizations of fresh frames alone
  int remeasured_ = 0;  ///< gaps measured again before building
  /** A gap feature measured wider than any structure of the pieces serves (the last Choose). */
  struct UnbridgedGap {
    Pose2 pose;  ///< its axis, origin at the measured gap's middle
    double width_m = 0;
  };
  std::vector<UnbridgedGap> unbridged_;  ///< filled by Choose
  int recalibrated_ = 0;                 ///< recalibrate_camera recoveries so far
  int relooked_gap_ = 0;                 ///< relook_gap recoveries so far
  int sighted_gap_ = 0;                  ///< sight_gap recoveries so far
  int far_labels_ = 0;                   ///< far_label recoveries so far
  /** The drift far_label measured (since the reference sighting ledge_ref_), by which it moved
   * the map; later relocalizations look for the drawers where it put them. */
  std::optional<Pose2> far_drift_;
  bool circled_for_material_ = false;          ///< search_material circled the seen pieces
  std::optional<map::ElevationMap> gap_look_;  ///< remeasure_gap's fresh map, this choice
  int looked_behind_ = 0;                      ///< look_behind recoveries so far
  std::optional<double> camera_bias_m_;  ///< the front camera's bias along its axis, as learnt
  double fresh_wider_m_ = 0.0;  ///< while re-choosing: the widest gap measured on the fresh map
  std::optional<double> min_gap_m_;         ///< while re-choosing: the gap's width measured before
  std::optional<Position2> drawer_normal_;  ///< unit, from the robot into the drawers' front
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
  double ramp_short_m_ = kRampShort_m;  ///< how far short of its ledge a ramp's top is set
  std::optional<Pose2> ramp_ledge_;     ///< the ledge the carried ramp was last set against
  bool felt_ledge_ = false;             ///< the ramp was set back by a felt step (felt_ledge)
  double ramp_longer_ = 0;              ///< the carried ramp as built beyond its design, m
  int replaced_ramp_ = 0;               ///< replace_ramp recoveries so far
  int replaced_bridge_ = 0;             ///< replace_bridge recoveries so far
  int straight_to_zone_ = 0;            ///< straight_to_zone recoveries so far
  int confirm_zone_ = 0;                ///< confirm_zone recoveries so far
  bool crossed_bridge_ = false;         ///< a bridge was crossed (straight_to_zone's trigger)
  bool relooked_ = false;               ///< relook_pieces done (once a mission)
  int second_looks_ = 0;                ///< second looks at an open drawer so far
  int relooked_drawer_ = 0;             ///< relook_drawer recoveries so far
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
  std::optional<EarlierLedge> earlier_ledge_;
  int used_earlier_ledge_ = 0;  ///< earlier_ledge recoveries so far (at most two a mission)
  double look_sense_ = 1.0;     ///< direction of the next look-around (alternates)
  Pose2 place_bias_;            ///< the arm's placement error in the target's frame, as observed
  Pose2 last_command_;
  int bias_samples_ = 0;
};

void Executor::Run() {
  const task::CompiledTask& task = setup_.task;
  result_.controller = SynthesizeTask(task);
  const TaskController& c = result_.controller;
  if (!c.realizable) {
    End(Outcome::kCannotComplete,
        "the task cannot be synthesized (unrealizable): " + c.explanation);
  }
  Emit("controller",
       fmt::format("synthesized the task controller: {} states", c.strategy->states.size()));
  if (!task.forbidden_actions.empty()) {
    Emit("note", fmt::format("the design library forbids {} (always not: no behaviour has their "
                             "properties)",
                             fmt::join(task.forbidden_actions, ", ")));
  }
  synth::StrategyStepper stepper(c.spec, *c.strategy);
  const std::vector<std::string> sensors = task.Names(task::PropositionKind::kSensor);
  const std::vector<std::string> actions = task.Names(task::PropositionKind::kAction);
  auto inputs = [&] {
    synth::Assignment a;
    for (const std::string& s : sensors) a[s] = Sensed(s) ? 1 : 0;
    return a;
  };
  // the task is done when the controller's state meets every system goal (SYS_LIVENESS)
  const auto& goals = c.spec.section(synth::Section::kSysLiveness);
  auto done = [&](const synth::Assignment& in, const synth::Assignment& out) {
    synth::Assignment all = in;
    all.insert(out.begin(), out.end());
    if (goals.empty()) {
      return std::none_of(actions.begin(), actions.end(),
                          [&](const std::string& a) { return out.count(a) && out.at(a); });
    }
    return std::all_of(goals.begin(), goals.end(),
                       [&](const synth::Property& p) { return Evaluate(p.formula, c.spec, all); });
  };
  // the robot stands on its start: that much of its map is known
  belief_.MarkFootprint(robot_.EstimatedPose());
  synth::Assignment in = inputs();
  std::optional<synth::Assignment> out = stepper.Start(in);
  if (!out) End(Outcome::kFailed, "the controller has no initial state for the sensed start");
  for (int step = 0; step < 100; ++step) {
    result_.controller_states.emplace_back(robot_.Now(), stepper.current());
    if (done(in, *out)) {
      Emit("controller", fmt::format("controller state {}: task done", stepper.current()), "", "",
           "", stepper.current());
      return;
    }
    Emit("controller", fmt::format("controller state {}", stepper.current()), "", "", "",
         stepper.current());
    for (const std::string& a : actions) {
      if (!out->count(a) || !out->at(a)) continue;
      const ActionBinding& b = setup_.bindings.actions.at(a);
      Emit("action", fmt::format("action {} ({} {})", a, ActionBindingName(b.kind), b.object.text),
           a, "started");
      Carry(a);
      Emit("action", fmt::format("action {} done", a), a, "completed");
    }
    in = inputs();
    auto next = stepper.Step(in);
    if (!next) {
      // the environment did something the controller did not assume: sense again after looking
      LookAround(8);
      in = inputs();
      next = stepper.Step(in);
      if (!next)
        End(Outcome::kFailed, "the sensed propositions violate the task's assumptions",
            "perception");
    }
    out = next;
  }
  End(Outcome::kFailed, "the controller made no progress in 100 steps");
}

}  // namespace

MissionResult RunMission(RobotInterface& robot, SensorInterface& sensors, const MissionSetup& setup,
                         const MissionOptions& options) {
  MissionResult result;
  Executor ex(robot, sensors, setup, options, result);
  try {
    ex.Run();
    result.outcome = Outcome::kCompleted;
    result.reason = "the task is done";
    result.failure_category = "success";
  } catch (const MissionEnd& e) {
    result.outcome = e.outcome;
    result.reason = e.reason;
    result.failure_category = e.outcome == Outcome::kFailed ? e.category : "";
  }
  result.t_s = robot.Now();
  result.final_map = ex.belief().map();
  MissionEvent v{robot.Now(),
                 "verdict",
                 fmt::format("verdict: {} — {}", OutcomeName(result.outcome), result.reason),
                 OutcomeName(result.outcome),
                 "",
                 result.failure_category,
                 -1,
                 -1,
                 -1,
                 {}};
  if (options.on_event) options.on_event(v);
  result.events.push_back(v);
  return result;
}

}  // namespace rampart::planner
