/** @file
 * The mission executor's confirmation of a placed piece its stance did not see (`see_placed`):
 * the piece is looked at again from a viewpoint whose downward camera images its tag whole.
 */
#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/executor_internal.hpp"
#include "rampart/planner/navigation.hpp"

namespace rampart::planner::internal {

namespace {

/** The tag of a piece of @p kind lying at @p at on ground @p ground_z: its centre and outward
 * normal, and the two in-plane axes (world frame). A block's tag is on its top face; a wedge's
 * mid-incline, 4 cm up, its face turned up the incline's 45 degrees towards the low end. */
struct TagPlane {
  Eigen::Vector3d centre, normal, across, up;
};
TagPlane TagOf(PieceKind kind, const Pose2& at, double ground_z) {
  const Eigen::Vector3d x(std::cos(at.yaw()), std::sin(at.yaw()), 0.0);
  const Eigen::Vector3d y(-x.y(), x.x(), 0.0);
  TagPlane t;
  t.across = y;
  if (kind == PieceKind::kBlock) {
    t.centre = Eigen::Vector3d(at.x(), at.y(), ground_z + kBlockSide_m);
    t.normal = Eigen::Vector3d::UnitZ();
    t.up = x;
  } else {
    t.centre = Eigen::Vector3d(at.x(), at.y(), ground_z + kBlockSide_m / 2);
    t.normal = (-x + Eigen::Vector3d::UnitZ()).normalized();
    t.up = (x + Eigen::Vector3d::UnitZ()).normalized();
  }
  return t;
}

/** The downward camera at @p robot (on ground @p ground_z, camera mount @p mount, intrinsics
 * @p K) images the tag @p t whole: the square of half-side @p half (its white border and the
 * slack for where the piece truly lies) projects inside the image, and the black square's
 * smallest projected side gives each of its 8 cells at least kTagCellMinPx pixels. */
bool ImagesTag(const TagPlane& t, const Pose2& robot, double ground_z,
               const Eigen::Isometry3d& mount, const CameraIntrinsics& K, double half) {
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.linear() = Eigen::AngleAxisd(robot.yaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  body.translation() = Eigen::Vector3d(robot.x(), robot.y(), ground_z);
  const Eigen::Isometry3d camera_from_world = (body * mount).inverse();
  const Eigen::Vector3d eye = (body * mount).translation();
  if (t.normal.dot(eye - t.centre) <= 0) return false;  // its back to the camera
  auto project = [&](double a, double b, Eigen::Vector2d* px) {
    const Eigen::Vector3d c = camera_from_world * (t.centre + a * t.across + b * t.up);
    if (c.z() <= 1e-3) return false;
    *px = K.Project(c);
    return true;
  };
  for (const double a : {-half, half}) {
    for (const double b : {-half, half}) {
      Eigen::Vector2d px;
      if (!project(a, b, &px) || px.x() < 0 || px.y() < 0 || px.x() > K.width - 1 ||
          px.y() > K.height - 1)
        return false;
    }
  }
  const double s = kTagBlack_m / 2;
  std::array<Eigen::Vector2d, 4> q;
  if (!project(-s, -s, &q[0]) || !project(s, -s, &q[1]) || !project(s, s, &q[2]) ||
      !project(-s, s, &q[3]))
    return false;
  double side = 1e9;
  for (std::size_t i = 0; i < 4; ++i) side = std::min(side, (q[(i + 1) % 4] - q[i]).norm());
  return side / 8 >= kTagCellMinPx;
}

}  // namespace

/** Confirmation (`see_placed`, the normal loop: with recovery off too). *Why*: a placed piece
 * whose tag the stance's frames do not show (a wedge's incline facing away, a tag whose edge runs
 * against the ledge's face behind it, a corner hidden) would be taken to be where it was sent,
 * and a piece off its target by the arm's error found only when the structure fails (a climb
 * stopped at the step a ramp set off leaves). *What*: around where it was sent, the robot poses
 * facing it from which the downward camera (its mount and intrinsics as the last frame has them)
 * images the tag whole, with kSeePlacedSlack_m to spare for where the piece truly lies, and
 * kTagCellMinPx pixels a cell (ImagesTag); the nearest by path on free ground whose bearing from
 * the piece lies kSeePlacedApart_rad or more from the stance's and any view's already tried is
 * driven to and looked from in kSeePlacedFrames frames. *Bound*: kSeePlacedViews viewpoints a
 * placement. @returns whether the piece @p tag was seen. */
Result<bool> Executor::SeePlaced(int tag, PieceKind kind, const Pose2& sent,
                                 const std::string& action) {
  const auto fresh = [&] {
    const auto it = belief_.pieces().find(tag);
    return it != belief_.pieces().end() && robot_.Now() - it->second.seen_s <= 0.5;
  };
  if (!belief_.last_down()) return false;
  const PoseEstimate here = robot_.EstimatedPose();
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.linear() = Eigen::AngleAxisd(here.pose.yaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  body.translation() = Eigen::Vector3d(here.pose.x(), here.pose.y(), here.z_m);
  const Eigen::Isometry3d mount = body.inverse() * belief_.last_down()->world_from_camera;
  const CameraIntrinsics K = belief_.last_down()->intrinsics;
  const double ground = here.z_m;
  const TagPlane t = TagOf(kind, sent, ground);
  const double half = kTagImageSide_m / 2 + kSeePlacedSlack_m;
  const Position2 at = sent.translation();
  auto bearing = [&](const Position2& p) { return std::atan2(p.y() - at.y(), p.x() - at.x()); };
  std::vector<double> tried{bearing(here.pose.translation())};
  for (int view = 0; view < kSeePlacedViews; ++view) {
    const map::ElevationMap m = WorkingMap();
    const NavGrid g = Grid(m);
    const Position2 now = robot_.EstimatedPose().pose.translation();
    std::optional<Pose2> best;
    double best_cost = 1e18;
    for (double r = kSeePlacedRing_m; r <= 1.0 + 1e-9; r += kSeePlacedRing_m) {
      for (int k = 0; k < 16; ++k) {
        const double a = k * kPi / 8;
        if (std::any_of(tried.begin(), tried.end(), [&](double b) {
              return std::abs(AngleDifference(a, b)) < kSeePlacedApart_rad;
            }))
          continue;
        const Position2 p = at + r * Position2(std::cos(a), std::sin(a));
        const Pose2 pose(p, a + kPi);
        if (!ImagesTag(t, pose, ground, mount, K, half)) continue;
        const map::Index c = g.CellOf(p);
        if (!g.Inside(c.x(), c.y()) || g.At(c.x(), c.y()) != NavCell::kFree) continue;
        double cost = 0;
        if (!PlanPath(g, now, p, 0.02, options_.navigation.unknown_cost, &cost)) continue;
        if (cost < best_cost) {
          best_cost = cost;
          best = pose;
        }
      }
    }
    if (!best) {
      Confirm(ConfirmKind::kSeePlaced,
              fmt::format("placed piece {} not seen from the stance; no free viewpoint{} images "
                          "its tag whole",
                          tag, view > 0 ? " left" : ""));
      return false;
    }
    tried.push_back(bearing(best->translation()));
    Confirm(ConfirmKind::kSeePlaced,
            fmt::format("placed piece {} not seen from {}; look at it from {}", tag,
                        view == 0 ? "the stance" : "the last view", best->ToString()));
    RAMPART_ASSIGN_OR_END(const Reach r, DriveTo(best->translation(), 0.03, best->yaw(), action));
    if (r != Reach::kArrived) continue;
    for (int look = 0; look < kSeePlacedFrames && !fresh(); ++look) Observe();
    if (fresh()) return true;
  }
  return false;
}

}  // namespace rampart::planner::internal
