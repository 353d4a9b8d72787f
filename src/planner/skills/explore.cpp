/** @file
 * The mission executor's skill explore/find.
 */
#include "planner/executor_internal.hpp"
#include "planner/piece_bumps_internal.hpp"

namespace rampart::planner::internal {
namespace {
/** A 1 cm level at or above the hidden band (kHiddenTopBelowCamera_m) counts as a surface the zone
 * may lie on where it holds at least this length of known cells (the zone's side): a platform
 * above the camera shows no more than its face's top edge, one cell deep. */
constexpr double kHiddenSurfaceMinEdge_m = 0.25;
}  // namespace

/** Looks for the robot's unseen pieces beside the ones it has seen (the ramp's pieces are stored
 * together; one set up a little apart, a wedge whose tag faces away from every viewpoint so far,
 * is seen from another side): the seen pieces' centre viewed from 0.55 m on four sides, a
 * quarter turn apart starting from the robot's, until every known tag has been seen. */
MaybeEnd Executor::CircleKnownPieces() {
  Position2 c(0, 0);
  int n = 0;
  for (const auto& [tag, p] : belief_.pieces()) {
    if (p.carried || p.used) continue;
    c += p.pose.translation();
    ++n;
  }
  if (n == 0) return {};
  c /= n;
  const Position2 d = robot_.EstimatedPose().pose.translation() - c;
  const double a0 = std::atan2(d.y(), d.x());
  for (int k = 1; k <= 4; ++k) {
    if (belief_.pieces().size() >= belief_.known_tags().size()) return {};
    const double a = a0 + k * kPi / 2;
    const Position2 view = c + 0.55 * Position2(std::cos(a), std::sin(a));
    Emit("note",
         fmt::format("looking for the unseen pieces beside the seen ones from {:.2f}, {:.2f}",
                     view.x(), view.y()),
         "explore");
    RAMPART_ASSIGN_OR_END(const Reach drove, DriveTo(view, 0.08, a + kPi, "explore"));
    if (drove != Reach::kArrived) continue;
    Observe();
    Observe();
  }
  return {};
}

/** Perception step of the search for material (the normal loop): the front camera maps a piece
 * as a bump of a piece's size on the floor from metres away, long before the downward camera,
 * whose footprint reaches 0.8 m ahead, reads its tag. Each bump on the robot's level that no seen
 * piece explains (UnexplainedPieceBumps), nearest first, is looked at once from kPieceBumpView_m,
 * facing it (from the robot's side, else turned 45 or 90 deg round it), until the pieces sought
 * are seen; at most kPieceBumpViews bumps a call. A bump that is no piece (a small box) costs
 * one drive. */
MaybeEnd Executor::ViewPieceBumps(bool all) {
  for (int k = 0; k < kPieceBumpViews; ++k) {
    if (!all && Available(PieceKind::kWedge) + Available(PieceKind::kBlock) > 0) return {};
    if (all && belief_.pieces().size() >= belief_.known_tags().size()) return {};
    std::vector<Position2> explained = viewed_bumps_;
    for (const auto& [tag, p] : belief_.pieces()) explained.push_back(p.pose.translation());
    const PoseEstimate est = robot_.EstimatedPose();
    const std::vector<PieceBump> bumps =
        UnexplainedPieceBumps(WorkingMap(), est.z_m, explained, est.pose.translation());
    if (bumps.empty()) return {};
    const PieceBump& b = bumps.front();
    viewed_bumps_.push_back(b.centre);
    Emit("note",
         fmt::format("a bump of a piece's size on the map at {:.2f}, {:.2f}, no seen piece's: "
                     "look at it from {:.2f} m{}",
                     b.centre.x(), b.centre.y(), kPieceBumpView_m,
                     b.downhill ? " on its low side (a wedge's tag is on its incline)" : ""),
         "explore");
    // the stance's direction from the bump: a wedge's low side (its tag faces that way), else the
    // robot's side; then turned round it where that stance is not reached. Once a stance looks,
    // a second from the other side, should the first not read a tag
    const Position2 back = b.downhill ? *b.downhill : Position2(est.pose.translation() - b.centre);
    const double a0 = back.norm() > 1e-6 ? std::atan2(back.y(), back.x()) : est.pose.yaw() + kPi;
    const std::size_t before = belief_.pieces().size();
    int looks = 0;
    for (const double turn : {0.0, kPi, kPi / 4, -kPi / 4, kPi / 2, -kPi / 2}) {
      if (looks >= 2 || belief_.pieces().size() > before) break;
      const double a = a0 + turn;
      const Position2 stance = b.centre + kPieceBumpView_m * Position2(std::cos(a), std::sin(a));
      if (!IsStandable(stance)) continue;
      RAMPART_ASSIGN_OR_END(const Reach r, DriveTo(stance, 0.06, a + kPi, "explore"));
      if (r != Reach::kArrived) continue;
      ++looks;
      Observe();
      Observe();
      Emit("perception",
           fmt::format("looked at the bump: {} of the robot's {} pieces seen",
                       belief_.pieces().size(), belief_.known_tags().size()),
           "detected");
    }
  }
  return {};
}

/** Explores until some of the robot's own augmentation modules are seen (all of them with
 * @p all): first the bumps on the map that may be pieces (ViewPieceBumps), then half-metre
 * moves, looking around after each; bounded by MissionOptions::max_explorations. */
MaybeEnd Executor::FindMaterial(bool all) {
  // the moves go round where the search began, wherever the bumps took the robot
  const Position2 from = robot_.EstimatedPose().pose.translation();
  const double yaw = robot_.EstimatedPose().pose.yaw();
  RAMPART_RETURN_IF_ENDED(ViewPieceBumps(all));
  for (int k = 0; k < options_.max_explorations; ++k) {
    if (!all && Available(PieceKind::kWedge) + Available(PieceKind::kBlock) > 0) return {};
    if (all && belief_.pieces().size() >= belief_.known_tags().size()) return {};
    const double a = (k == 0 ? yaw : robot_.EstimatedPose().pose.yaw()) + kPi / 2 + k * 2.1;
    const Position2 target = from + 0.5 * Position2(std::cos(a), std::sin(a));
    Emit("note",
         fmt::format("looking for augmentation modules towards {:.2f}, {:.2f}", target.x(),
                     target.y()),
         "explore");
    RAMPART_RETURN_IF_ENDED(DriveTo(target, 0.1, std::nullopt, "explore"));
    RAMPART_RETURN_IF_ENDED(LookAround(8));
  }
  return {};
}

MaybeEnd Executor::Find(const TaskGoal& g) {
  if (belief_.Label(g.color)) return {};
  RAMPART_RETURN_IF_ENDED(LookAround(16));
  // a zone seen only nearer than the camera's minimum range (no depth): seen from further back
  if (const auto n = belief_.Near(g.color); g.zone && !belief_.Label(g.color) && n)
    RAMPART_RETURN_IF_ENDED(SeeZoneWhole(g.color, n->position, "explore"));
  for (int k = 0; k < options_.max_explorations && !belief_.Label(g.color); ++k) {
    // still unseen: the controller may have moved on (after a look around)
    RAMPART_RETURN_IF_ENDED(Checkpoint("explore: before an exploration drive"));
    // explore: drive half a metre where the map is least known, then look around
    const Pose2 p = robot_.EstimatedPose().pose;
    const Position2 target = p * Position2(0.5 * std::cos(k * 2.1), 0.5 * std::sin(k * 2.1));
    Emit("note", fmt::format("exploring towards {:.2f}, {:.2f}", target.x(), target.y()),
         "explore");
    RAMPART_RETURN_IF_ENDED(DriveTo(target, 0.1, std::nullopt, "explore"));
    RAMPART_RETURN_IF_ENDED(LookAround(12));
  }
  if (!belief_.Label(g.color) && g.zone) {
    // the zone was seen nowhere the camera looked: where it can hide from it, on a surface at or
    // above the camera's height, and no structure raises the robot onto any such surface, the
    // goal cannot be reached wherever it is
    if (const std::optional<std::string> why = HiddenSurfacesUnclimbable())
      return End(Outcome::kCannotComplete, EndReason::kGoalUnreachable,
                 fmt::format("the {} zone was never seen: {}", g.color, *why), "perception");
  }
  if (!belief_.Label(g.color)) {
    return End(Outcome::kFailed, EndReason::kGoalNotFound,
               fmt::format("the {} {} was never seen", g.color, g.zone ? "zone" : "label"),
               "perception");
  }
  const auto l = belief_.Label(g.color);
  Emit("perception",
       fmt::format("{} {} seen at {:.2f}, {:.2f}, {:.2f}", g.color, g.zone ? "zone" : "label",
                   l->position.x(), l->position.y(), l->position.z()),
       "detected");
  return {};
}

/** The verdict of a search that never saw its zone: the surfaces of the working map whose tops
 * the front camera cannot see (within kHiddenTopBelowCamera_m of its height or above it; every
 * 1 cm level with kHiddenSurfaceMinEdge_m of known cells), each with its height above the robot's
 * ground. @returns why the goal cannot be reached when there is at least one such surface and no
 * behaviour of the configuration climbs any of them nor any ramp of the robot's pieces, seen or
 * not, reaches one (the design library's rule: DesignRamp); nullopt otherwise,
 * the search's failure standing (a surface a ramp reaches could be climbed to look from). */
std::optional<std::string> Executor::HiddenSurfacesUnclimbable() {
  const double z0 = robot_.EstimatedPose().z_m;
  // the front camera's height as the last frame placed it (every look around captured one)
  const std::optional<Eigen::Vector3d>& origin = belief_.last_front_origin();
  if (!origin) return std::nullopt;
  const double camera = origin->z() - z0;
  const map::ElevationMap m = WorkingMap();
  // known cells by 1 cm level above the robot's ground, from the hidden band up
  const double low = camera - kHiddenTopBelowCamera_m;
  std::map<int, int> levels;
  for (const float h : m.heights()) {
    if (std::isfinite(h) && h - z0 >= low) ++levels[static_cast<int>(std::lround((h - z0) * 100))];
  }
  // every level holding at least a zone's width of cells may be a surface the zone lies on (a
  // platform above the camera shows no more than its face's top edge)
  const int min_cells = static_cast<int>(std::ceil(kHiddenSurfaceMinEdge_m / m.resolution()));
  std::vector<double> surfaces;
  for (const auto& [level, n] : levels)
    if (n >= min_cells) surfaces.push_back(level / 100.0);
  if (surfaces.empty()) return std::nullopt;
  // the robot's pieces, seen or not (their tags and kinds are known from the start): no ramp of
  // more than these, wherever they lie
  library::Materials any;
  any.geometry = setup_.library.pieces();
  any.wedges = 0;
  any.blocks = 0;
  for (const auto& [tag, kind] : belief_.known_tags())
    ++(kind == PieceKind::kWedge ? any.wedges : any.blocks);
  std::vector<std::string> heights;
  for (const double h : surfaces) {
    const library::Resolution r =
        setup_.library.Resolve(configuration_, Requirement("climb"), Env("ledge", "height_m", h));
    if (r.kind != library::Resolution::Kind::kNone) return std::nullopt;
    try {
      library::DesignRamp(h, any);
      return std::nullopt;
    } catch (const InputError&) {
    }
    heights.push_back(fmt::format("{:.2f}", h));
  }
  return fmt::format(
      "the only surfaces hidden from the camera ({:.2f} m above the ground) stand {} m above the "
      "robot's ground, which no behaviour of {} climbs and no ramp of its pieces reaches",
      camera, fmt::join(heights, ", "), configuration_);
}

}  // namespace rampart::planner::internal
