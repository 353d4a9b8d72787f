/** @file
 * The mission executor's confirmation of a ramp set against its ledge (`ramp_at_ledge`): its
 * pieces' tags say whether it stands on the robot's ground or rides the ledge; a ramp riding it
 * is set back against the edge fitted beside it.
 */
#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/executor_internal.hpp"
#include "planner/ledge_internal.hpp"
#include "rampart/planner/navigation.hpp"

namespace rampart::planner::internal {

std::optional<Pose2> FitLedgeEdgeBeside(const map::ElevationMap& m, const Pose2& at, double top_z,
                                        double skip_m, double reach_m, double back_m,
                                        int min_side_rays) {
  struct Crossing {
    double o, x;
  };
  std::vector<Crossing> pts;
  int left = 0, right = 0;
  for (double o = skip_m; o <= reach_m + 1e-9; o += 0.02) {
    for (const double side : {-1.0, 1.0}) {
      const auto x = FirstTopAlong(m, at * Pose2(-back_m, side * o, 0.0), top_z, 2 * back_m);
      if (!x) continue;
      pts.push_back({side * o, *x - back_m});
      ++(side < 0 ? left : right);
    }
  }
  if (left < min_side_rays || right < min_side_rays) return std::nullopt;
  // x = a + b o, least squares; once more without the crossings more than 2 cm off the first line
  auto fit = [](const std::vector<Crossing>& q, double* a, double* b) {
    double so = 0, sx = 0, soo = 0, sox = 0;
    for (const Crossing& c : q) {
      so += c.o;
      sx += c.x;
      soo += c.o * c.o;
      sox += c.o * c.x;
    }
    const double n = static_cast<double>(q.size());
    const double det = n * soo - so * so;
    if (q.size() < 2 || std::abs(det) < 1e-12) return false;
    *b = (n * sox - so * sx) / det;
    *a = (sx - *b * so) / n;
    return true;
  };
  double a = 0, b = 0;
  if (!fit(pts, &a, &b)) return std::nullopt;
  std::vector<Crossing> kept;
  left = right = 0;
  for (const Crossing& c : pts) {
    if (std::abs(c.x - (a + b * c.o)) > 0.02) continue;
    kept.push_back(c);
    ++(c.o < 0 ? left : right);
  }
  if (left < min_side_rays || right < min_side_rays || !fit(kept, &a, &b)) return std::nullopt;
  const double yaw = at.yaw() + std::atan2(-b, 1.0);
  return Pose2(at * Position2(a + m.resolution() / 2, 0.0), yaw);
}

std::optional<double> RampSetBack(const Pose2& top, const Pose2& edge, double behind_m,
                                  double short_m, double slack_m, double max_turn_rad) {
  const double turn = AngleDifference(edge.yaw(), top.yaw());
  if (std::abs(turn) > max_turn_rad) return std::nullopt;
  // where the edge line crosses the ramp's axis, along it from the top
  const Position2 n(std::cos(edge.yaw()), std::sin(edge.yaw()));
  const Position2 u(std::cos(top.yaw()), std::sin(top.yaw()));
  const double along = (edge.translation() - top.translation()).dot(n) / u.dot(n);
  if (along < -behind_m || along > slack_m) return std::nullopt;
  return along - short_m;
}

/** Confirmation (`ramp_at_ledge`, the normal loop: with recovery off too). *Why*: the ramp is
 * set by where the map, relocalized or seen again, put the ledge minutes before, in an estimate
 * that drifts by centimetres and degrees meanwhile (tens of centimetres after a long carry when
 * a fresh look is refused), and by the arm's own error; a ramp whose far end comes down over the
 * ledge's top rests on it whole, its foot a step of the ledge's height that no climb takes,
 * while one short of it by up to the 3 cm the wheels bridge is climbed (and a drop at the top
 * moves it nearer: replace_ramp). The tags seen after the release show which, in the estimate of
 * that moment: a bottom-layer piece whose base lies more than kRampRideUp_m above the robot's
 * ground rides the ledge. *What*: the robot looks at the ledge from kLedgeView_m before the
 * ramp's top along its axis, in kLedgeViewFrames fresh front frames fused alone, fits the edge
 * on rays beside the ramp (FitLedgeEdgeBeside: the ramp lies level with the top), and lifts the
 * ramp by its near piece to set it back along its axis until its top lies kRampShort_m short of
 * that edge (RampSetBack). *Limits*: a ramp whose near piece rests higher than the arm lifts from
 * (a ledge above kArmLift_m) cannot be set back: that is logged and the ramp left as it lies; no
 * fitted edge (too few rays beside the ramp meet the top), or one where riding cannot put it,
 * leaves it too. *Bound*: kRampAtLedgeCorrections re-placements a mission. */
Result<std::optional<Pose2>> Executor::ConfirmRampAtLedge(const Design& d, const Plan& plan,
                                                          int near_tag, int ref_tag, Pose2 lies) {
  if (d.kind != "ramp") return std::nullopt;
  double x_near = 1e9, x_top = -1e9;
  for (const Design::Piece& p : d.pieces) {
    x_near = std::min(x_near, p.pose.x());
    x_top = std::max(x_top, p.pose.x() + kBlockSide_m / 2);
  }
  // a ramp riding its ledge lies over it by up to its length, or on the top whole, as far beyond
  // as the estimate drifted from the map that located the ledge (kRampRideBack_m)
  const double behind = x_top - (x_near - kBlockSide_m / 2) + kRampRideBack_m;
  bool moved = false;
  while (true) {
    // the bottom layer's pieces seen in the look after the release
    const double ground = robot_.EstimatedPose().z_m;
    double ride = -1e9;
    for (std::size_t k = 0; k < d.pieces.size(); ++k) {
      if (d.pieces[k].level != 0) continue;
      const SeenPiece& p = belief_.pieces().at(plan.tags[k]);
      if (p.inferred || p.sightings == 0 || robot_.Now() - p.seen_s > 0.5) continue;
      ride = std::max(ride, PieceBaseZ(p) - ground);
    }
    if (ride <= kRampRideUp_m) break;  // on the robot's ground (or not seen: nothing to judge)
    const Pose2 top = lies * Pose2(x_top, 0, 0);
    const std::string why = fmt::format(
        "the {}'s bottom layer is seen {:.3f} m above the robot's ground: it rides its ledge",
        d.name, ride);
    if (ramp_at_ledge_ >= kRampAtLedgeCorrections) {
      Confirm(ConfirmKind::kRampAtLedge, why + ": no re-placement left");
      break;
    }
    if (!WithinArmsLift(belief_.pieces().at(near_tag))) {
      Confirm(ConfirmKind::kRampAtLedge,
              why + fmt::format(", its near piece higher than the arm lifts from ({:.2f} m): it "
                                "cannot be set back",
                                kArmLift_m));
      break;
    }
    // the ledge seen again from behind the ramp, in frames of this moment's estimate
    const Pose2 view = top * Pose2(-kLedgeView_m, 0, 0);
    RAMPART_ASSIGN_OR_END(const Reach drove,
                          DriveTo(view.translation(), 0.05, view.yaw(), "placeStructure"));
    std::optional<Pose2> edge;
    if (drove == Reach::kArrived) {
      const map::ElevationMap fresh = FreshFrontMap(kLedgeViewFrames, /*own_ground=*/false);
      edge = FitLedgeEdgeBeside(fresh, top, robot_.EstimatedPose().z_m + plan.size_m, kRampBeside_m,
                                kRampBesideReach_m, behind + 0.05, 3);
    }
    const std::optional<double> shift =
        edge ? RampSetBack(top, *edge, behind, kRampShort_m, kRampEdgeSlack_m, kRampEdgeTurn)
             : std::nullopt;
    if (!shift) {
      Confirm(
          ConfirmKind::kRampAtLedge,
          why +
              (drove != Reach::kArrived ? ": the view behind it out of reach"
               : edge ? fmt::format(": the edge fitted at {} is not one it rides", edge->ToString())
                      : ": its edge not fitted beside it in fresh frames") +
              "; left as it lies");
      break;
    }
    ++ramp_at_ledge_;
    Confirm(ConfirmKind::kRampAtLedge,
            why + fmt::format(" (the edge fitted beside it at {}): lift it and set it {:.3f} m "
                              "back along its axis",
                              edge->ToString(), -*shift));
    // set back along its own axis: the reference piece moves with the whole ramp
    const Pose2 to = lies * Pose2(*shift, 0, 0);
    Observe();
    const Pose2 ref_now = belief_.pieces().at(ref_tag).pose;
    RAMPART_RETURN_IF_ENDED(PickUp(near_tag, "pickUpStructure"));
    for (int tag : plan.tags) {
      belief_.mutable_pieces()[tag].carried = true;
      ClearUnder(tag);
    }
    const Pose2 target = to * lies.Inverse() * ref_now;
    const Pose2 stance = to * Pose2(x_near - kStance_m, 0, 0);
    RAMPART_RETURN_IF_ENDED(PlaceAt(ref_tag, target, stance, "placeStructure", plan.tags,
                                    kPlaceTol_m, kPlaceTolRad, Learn::kAlways));
    const Pose2 now = FitFresh(d, plan.tags).value_or(to);
    for (int tag : plan.tags) {
      SeenPiece& p = belief_.mutable_pieces()[tag];
      if (robot_.Now() - p.seen_s > 0.5) p.pose = now * lies.Inverse() * p.pose;
    }
    lies = now;
    moved = true;
    Emit("structure", fmt::format("{} set back at {}", d.name, lies.ToString()), d.name, "placed");
  }
  if (!moved) return std::nullopt;
  return lies;
}

}  // namespace rampart::planner::internal
