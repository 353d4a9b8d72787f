/** @file
 * Two checks of Experiment I (paper §V-A) the executor makes before it carries a structure: whether
 * pieces already stand as a design's (the ramp was fetched assembled), and how far the robot's pose
 * estimate drifted since its map located the ledge (a landmark — the drawers' pink label — seen
 * again). Pure functions of what the robot perceived, so they are tested without a simulator.
 */
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "rampart/common/geometry.hpp"

namespace rampart::planner {

/** One slot of a design and the pose its piece is believed to have (world, estimate). */
struct SlotAndSighting {
  Pose2 slot;  ///< the slot's pose in the design's frame (bottom-face centre, +x up a wedge)
  Pose2 seen;  ///< where the piece in it is believed to be
  bool block = false;  ///< a block: square, its heading counts only modulo a quarter turn
};

/**
 * The design's frame in which every piece stands in its slot, within @p tol_m and @p tol_rad
 * (a block's heading modulo 90 degrees), taking the first slot's piece as the reference:
 * site = seen_0 * slot_0^-1, then |site * slot_k - seen_k| <= tol for every k.
 * @returns nullopt when fewer than two slots are given or any piece is off.
 */
inline std::optional<Pose2> StandsAsDesigned(const std::vector<SlotAndSighting>& slots,
                                             double tol_m, double tol_rad) {
  if (slots.size() < 2) return std::nullopt;
  const Pose2 site = slots[0].seen * slots[0].slot.Inverse();
  for (std::size_t k = 1; k < slots.size(); ++k) {
    const Pose2 want = site * slots[k].slot;
    const double dyaw = slots[k].block ? std::remainder(slots[k].seen.yaw() - want.yaw(), kPi / 2)
                                       : AngleDifference(slots[k].seen.yaw(), want.yaw());
    if ((slots[k].seen.translation() - want.translation()).norm() > tol_m ||
        std::abs(dyaw) > tol_rad)
      return std::nullopt;
  }
  return site;
}

/** Which slots of a design already stand as designed among themselves, and in what frame. */
struct StandingSubset {
  Pose2 site;                      ///< the design's frame they stand in (world, estimate)
  std::vector<std::size_t> slots;  ///< their slot indices, ascending (two or more)
};

/** Whether slots @p a and @p b abut (centres at most 9 cm apart) and their seen centres lie as far
 * apart as the slots within @p joined_tol_m: pieces the magnets joined (LargestStandingSubset). */
inline bool SeenJoined(const SlotAndSighting& a, const SlotAndSighting& b, double joined_tol_m) {
  const double slot_d = (a.slot.translation() - b.slot.translation()).norm();
  const double seen_d = (a.seen.translation() - b.seen.translation()).norm();
  return slot_d <= 0.09 && std::abs(seen_d - slot_d) <= joined_tol_m;
}

/**
 * The largest set of two or more slots whose pieces stand as the design's among themselves
 * (within @p tol_m and @p tol_rad, a block's heading modulo 90 degrees), where @p rests_on[k] is
 * the slot slot k stands on (-1: the ground) and a set counts only with the support of each of
 * its pieces in it (a piece cannot be set under one already standing), and only a set holding a
 * piece stacked on another of the set (pieces lying apart on the ground may lie as the design's
 * within tolerance by chance: taller-ledge's six loose pieces did). Each slot in turn is the
 * reference (site = seen_r * slot_r^-1, as StandsAsDesigned) and the set is every slot within
 * tolerance of site * slot_k; the largest wins, ties to the lower reference. Used when a
 * structure fetched assembled has had a piece moved (a set-up fault took the ramp's low wedge
 * 10-20 cm away while the block and the wedge on it stayed): only the stray pieces are placed.
 *
 * With @p joined_tol_m >= 0, a set with nothing stacked counts too when every piece of it lies
 * against another of the set as their slots abut (slot centres at most 9 cm apart, the same
 * level) with the seen centres as far apart as the slots within @p joined_tol_m (SeenJoined):
 * pieces lying that close to flush were joined by their magnets (they pull within 1.2 cm and 10
 * degrees), and picking one up lifts the others with it, which no chance lie does (a set-up
 * fault may leave a bridge's block against the first wedge's back face, 4.5 cm aside and 8
 * degrees turned; assembling from scratch then lifts both to place the block).
 * @returns nullopt when no two slots stand together, or @p rests_on is not one per slot.
 */
inline std::optional<StandingSubset> LargestStandingSubset(
    const std::vector<SlotAndSighting>& slots, const std::vector<int>& rests_on, double tol_m,
    double tol_rad, double joined_tol_m = -1.0) {
  if (rests_on.size() != slots.size()) return std::nullopt;
  std::optional<StandingSubset> best;
  for (std::size_t r = 0; r < slots.size(); ++r) {
    const Pose2 site = slots[r].seen * slots[r].slot.Inverse();
    std::vector<std::size_t> in;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      const Pose2 want = site * slots[k].slot;
      const double dyaw = slots[k].block ? std::remainder(slots[k].seen.yaw() - want.yaw(), kPi / 2)
                                         : AngleDifference(slots[k].seen.yaw(), want.yaw());
      if ((slots[k].seen.translation() - want.translation()).norm() <= tol_m &&
          std::abs(dyaw) <= tol_rad)
        in.push_back(k);
    }
    bool supported = true, stacked = false;
    for (const std::size_t k : in) {
      const int below = rests_on[k];
      if (below < 0) continue;
      if (std::find(in.begin(), in.end(), static_cast<std::size_t>(below)) == in.end())
        supported = false;
      else
        stacked = true;
    }
    // on the ground alone: every piece joined by its magnets to another of the set
    bool joined = joined_tol_m >= 0 && !stacked;
    for (std::size_t a = 0; joined && a < in.size(); ++a) {
      bool any = false;
      for (std::size_t b = 0; b < in.size() && !any; ++b) {
        any = a != b && rests_on[in[a]] == rests_on[in[b]] &&
              SeenJoined(slots[in[a]], slots[in[b]], joined_tol_m);
      }
      joined = any;
    }
    if (in.size() >= 2 && supported && (stacked || joined) &&
        (!best || in.size() > best->slots.size()))
      best = StandingSubset{site, in};
  }
  return best;
}

/**
 * Whether a piece of a lifted structure, seen now at @p seen, stayed behind: it lay at @p before
 * when the robot, then at @p robot_then, lifted the structure, and had it come along it would now
 * be where the robot's motion since (to @p robot_now, all in the estimate's frame) carried it.
 * It stayed when seen within @p tol_m of where it lay and nearer there than where it would have
 * been carried. A wedge whose tag faces away from the lifting stance is seen only from beyond it
 * (recovery `look_behind`), metres of driving later, so "still where it was" alone would not
 * tell the two apart once the robot has turned back toward it.
 */
inline bool StayedWhereItLay(const Pose2& seen, const Pose2& before, const Pose2& robot_then,
                             const Pose2& robot_now, double tol_m) {
  const Position2 carried = (robot_now * robot_then.Inverse() * before).translation();
  const double d_lay = (seen.translation() - before.translation()).norm();
  const double d_carried = (seen.translation() - carried).norm();
  return d_lay <= tol_m && d_lay < d_carried;
}

/** Where to look at a wedge's tag from, on its incline's side: @p dist_m before it along its
 * -x (a wedge rises along +x; its tag is on the incline, which faces -x and up), facing it. */
inline Pose2 InclineViewpoint(const Pose2& wedge, double dist_m) {
  return Pose2((wedge * Pose2(-dist_m, 0.0, 0.0)).translation(), wedge.yaw());
}

/**
 * The slots of a structure that stayed behind when it was lifted by slot @p lifted: the slots
 * @p left seen still lying where they were, and every slot one of them rests on (@p rests_on[k]:
 * the slot slot k stands on, -1 the ground), recursively. A piece stacked on another stays only
 * with its support, whose tag it may cover (a ramp lifted by its low wedge may leave the block
 * and the upper wedge on it; only the wedge's tag was in view, and setting
 * the low wedge "with the block" against it met the block: "the target is occupied", four
 * times). The lifted slot is never listed. @returns ascending slot indices, each once.
 */
inline std::vector<std::size_t> StayedBehind(const std::vector<int>& rests_on,
                                             const std::vector<std::size_t>& left,
                                             std::size_t lifted) {
  std::vector<std::size_t> out;
  std::vector<std::size_t> open = left;
  while (!open.empty()) {
    const std::size_t k = open.back();
    open.pop_back();
    if (k >= rests_on.size() || k == lifted || std::find(out.begin(), out.end(), k) != out.end())
      continue;
    out.push_back(k);
    if (rests_on[k] >= 0) open.push_back(static_cast<std::size_t>(rests_on[k]));
  }
  std::sort(out.begin(), out.end());
  return out;
}

/**
 * Whether slot @p k of a structure, whose piece no frame has shown, is covered by a piece seen
 * standing on it: a slot j of @p standing (placed, or found standing as designed) with
 * @p rests_on[j] == k and @p seen[j] (re-perceived). Such a support (a block whose top, and
 * tag, the upper wedge covers) is where the seen piece on it puts it, so a piece set against it
 * can be checked against it as against a seen neighbour (a low wedge landed 3.2 cm short of the
 * block, accepted loosely as against an unseen neighbour, is beyond the magnets' pull: the joint
 * does not hold, and `rejoin` sets it there again on every try).
 */
inline bool CoveredBySeen(const std::vector<int>& rests_on, std::size_t k,
                          const std::vector<std::size_t>& standing, const std::vector<bool>& seen) {
  for (const std::size_t j : standing) {
    if (j < rests_on.size() && j < seen.size() && rests_on[j] >= 0 &&
        static_cast<std::size_t>(rests_on[j]) == k && seen[j])
      return true;
  }
  return false;
}

/**
 * The drift of the pose estimate shown by a landmark fixed in the world: where it appears now
 * (one position per fresh frame, world, estimate) against where the map that located a feature
 * put it. The shift is the per-axis median of the sightings minus @p mapped (one frame with a
 * camera pose error or a reflection does not move it); a feature seen on that map moves by as
 * much. @returns nullopt with fewer than @p min_sightings sightings, or when the shift is under
 * @p min_m (noise) or over @p max_m (not a drift: another object).
 */
inline std::optional<Position2> LandmarkDrift(const Position2& mapped,
                                              const std::vector<Position2>& now, int min_sightings,
                                              double min_m, double max_m) {
  if (static_cast<int>(now.size()) < std::max(1, min_sightings)) return std::nullopt;
  std::vector<double> xs, ys;
  for (const Position2& p : now) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  const Position2 shift = Position2(median(xs), median(ys)) - mapped;
  if (shift.norm() < min_m || shift.norm() > max_m) return std::nullopt;
  return shift;
}

/** How a fresh sighting of the drawers compares with the one expected (DrawerMatch). */
enum class DrawerMatch {
  kDrift,   ///< the label within max_m, the fronts turned at most max_rad: a drift of the estimate
  kTurned,  ///< the label within max_m, the fronts turned more, at most turned_rad (recovery)
  kOther,   ///< another object, or fronts turned further: not the drawers as seen before
};

/**
 * The drawers seen now (label at @p now_label, fronts' normal @p now_yaw, world, estimate)
 * against where they are expected (@p expect_label, @p expect_yaw: the reference sighting, or
 * as far_label saw them): a drift of the estimate when the label lies within @p max_m and the
 * fronts turned at most @p max_rad (23 deg); turned further, up to @p turned_rad, they are
 * still the drawers when the label is near (recovery `turned_fronts`: the estimate up to 11 deg
 * off one way at the reference sighting and 14 deg the other way at the relocalization, 25 deg
 * between, and the label alone moved the ledge, not turned it).
 */
inline DrawerMatch MatchDrawerSighting(const Position2& expect_label, double expect_yaw,
                                       const Position2& now_label, double now_yaw, double max_m,
                                       double max_rad, double turned_rad) {
  if ((now_label - expect_label).norm() > max_m) return DrawerMatch::kOther;
  const double turned = std::abs(AngleDifference(now_yaw, expect_yaw));
  if (turned <= max_rad) return DrawerMatch::kDrift;
  return turned <= turned_rad ? DrawerMatch::kTurned : DrawerMatch::kOther;
}

/**
 * The landmark (the drawers' pink label) looked for far from where the map put it (recovery
 * `far_label`: the estimate drifted more than a near window allows). @p frames holds, per fresh
 * frame, the positions of every blob of the landmark's colour (world, estimate); in each frame
 * the blob nearest @p near (horizontally) within @p max_m of it and within @p max_dz_m of its
 * height is its sighting (a reflection on the floor or a wall is at another height). @returns
 * the per-axis median of the sightings when at least @p min_frames frames gave one and as many
 * lie within 0.10 m of that median (one reflection is not the label), else nullopt.
 */
inline std::optional<Position2> FarLabelSeen(
    const std::vector<std::vector<Eigen::Vector3d>>& frames, const Eigen::Vector3d& near,
    double max_m, double max_dz_m, int min_frames) {
  std::vector<Position2> seen;
  for (const std::vector<Eigen::Vector3d>& blobs : frames) {
    const Eigen::Vector3d* best = nullptr;
    double best_d = max_m;
    for (const Eigen::Vector3d& b : blobs) {
      const double d = (b.head<2>() - near.head<2>()).norm();
      if (std::abs(b.z() - near.z()) > max_dz_m || d > best_d) continue;
      best = &b;
      best_d = d;
    }
    if (best) seen.push_back(best->head<2>());
  }
  const std::optional<Position2> median =
      LandmarkDrift(Position2(0, 0), seen, std::max(1, min_frames), 0.0, 1e9);
  if (!median) return std::nullopt;
  int agree = 0;
  for (const Position2& p : seen) agree += (p - *median).norm() <= 0.10 ? 1 : 0;
  if (agree < min_frames) return std::nullopt;
  return median;
}

/** A straight vertical front (the drawers' fronts) seen from above as a line. */
struct FrontLine {
  Position2 point;   ///< the centroid of the inliers, on the line
  Position2 normal;  ///< unit, horizontal, from the viewer into the front
  double rms_m = 0;  ///< inliers' RMS distance from the line
  int inliers = 0;
};

/**
 * The line of a vertical front through points seen on it (x, y of back-projected depth pixels,
 * world, estimate): total least squares (the principal axis of the points' covariance), then the
 * points farther than @p outlier_m from it dropped and the line fitted again. The normal is the
 * line's perpendicular turned to point along @p toward (from the viewer into the front).
 * @returns nullopt with fewer than @p min_points inliers or when they span less than
 * @p min_span_m along the line (a corner, a sliver: no direction).
 */
inline std::optional<FrontLine> FitFrontLine(const std::vector<Position2>& points,
                                             const Position2& toward, int min_points,
                                             double min_span_m, double outlier_m = 0.015) {
  auto fit = [&](const std::vector<Position2>& pts) -> std::optional<FrontLine> {
    if (static_cast<int>(pts.size()) < std::max(2, min_points)) return std::nullopt;
    Position2 c(0, 0);
    for (const Position2& p : pts) c += p;
    c /= static_cast<double>(pts.size());
    double sxx = 0, sxy = 0, syy = 0;
    for (const Position2& p : pts) {
      const Position2 d = p - c;
      sxx += d.x() * d.x();
      sxy += d.x() * d.y();
      syy += d.y() * d.y();
    }
    // the principal axis: angle of the covariance's largest eigenvector
    const double a = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const Position2 along(std::cos(a), std::sin(a));
    Position2 n(-along.y(), along.x());
    if (n.dot(toward) < 0) n = -n;
    double lo = 1e9, hi = -1e9, ss = 0;
    for (const Position2& p : pts) {
      const double t = (p - c).dot(along);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      ss += std::pow((p - c).dot(n), 2);
    }
    if (hi - lo < min_span_m) return std::nullopt;
    return FrontLine{c, n, std::sqrt(ss / static_cast<double>(pts.size())),
                     static_cast<int>(pts.size())};
  };
  const std::optional<FrontLine> first = fit(points);
  if (!first) return std::nullopt;
  std::vector<Position2> in;
  for (const Position2& p : points)
    if (std::abs((p - first->point).dot(first->normal)) <= outlier_m) in.push_back(p);
  return fit(in);
}

/**
 * The drift of the pose estimate as a rigid 2-D motion, from a landmark with a position and a
 * direction (the drawers' label on their front, the front's normal) seen where the map put it
 * (@p mapped_p, @p mapped_yaw) and now (@p now_p, @p now_yaw): the motion D with
 * D * mapped_p = now_p turning by now_yaw - mapped_yaw, i.e.
 * D(x) = R(dyaw) (x - mapped_p) + now_p. A feature seen on that map is now at D * feature.
 */
inline Pose2 LandmarkPoseDrift(const Position2& mapped_p, double mapped_yaw, const Position2& now_p,
                               double now_yaw) {
  const double dyaw = AngleDifference(now_yaw, mapped_yaw);
  const Pose2 turn(0, 0, dyaw);
  return Pose2(now_p - turn * mapped_p, dyaw);
}

/** The circular median of headings: the heading minimising the summed absolute angular
 * distance among the given ones (robust to one wrong frame). @pre !yaws.empty(). */
inline double MedianHeading(const std::vector<double>& yaws) {
  double best = yaws.front(), best_cost = 1e18;
  for (const double c : yaws) {
    double cost = 0;
    for (const double y : yaws) cost += std::abs(AngleDifference(y, c));
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  }
  return best;
}

/**
 * The edge of a drawer pulled @p pull_m out of a front (Experiment I, paper §V-A): the fronts' line
 * (a point @p front_point on it and its normal @p front_yaw, from the viewer into the fronts),
 * the label on it, and the drawer's open end @p pull_m before the fronts along their normal. The
 * edge's pose: its origin where the line through @p along (a point beside the label: where the
 * ramp is to meet the edge) square to the fronts meets the open end; x along the normal (up the
 * ramp, into the drawer). Nothing is read from the map: the fronts are a large vertical plane,
 * seen within millimetres, and the pull is the robot's own action.
 */
inline Pose2 DrawerEdge(const Position2& front_point, double front_yaw, double pull_m,
                        const Position2& along) {
  const Pose2 front(front_point, front_yaw);  // x into the fronts, origin on their line
  const Position2 a = front.ToBody(along);
  return front * Pose2(-pull_m, a.y(), 0.0);
}

/**
 * How far short of the edge a ramp's top goes after a climb up it was stopped by a step
 * (Experiment I, recovery `felt_ledge`): @p ledge is the edge the ramp was set against (x up the
 * ramp, into the drawer), @p felt_step the face the wheels met (kStepFront_m ahead of the pose
 * where the climb stopped), both in the estimate's frame of those few seconds, and the robot
 * stopped @p stopped_above_foot_m above the ramp's foot. Met on the slope, the face is the
 * ledge's own: the edge is there, and the top goes @p short_m short of it:
 * short = short_m - x_felt. Stopped at the low wedge's top (within 1.5 cm of @p block_m up,
 * either way: a stop lower on the slope, or at the foot, meets the ledge's own face),
 * the face is the block's, lifted onto the ledge with the wedge on it because its far corners
 * lay over it: the edge is under that block, between its near face and 0.95 of its side beyond,
 * and its middle (0.475 of the side) is taken. @returns nullopt when the step is not before the
 * edge (x_felt >= 0: the map did not put the edge too far), more than 15 cm before it, or more
 * than 20 cm beside the ramp's axis (not this ledge).
 */
inline std::optional<double> RampShortOfFeltStep(const Pose2& ledge, const Position2& felt_step,
                                                 double stopped_above_foot_m, double short_m,
                                                 double block_m) {
  const Position2 q = ledge.Inverse() * felt_step;
  if (q.x() >= 0 || q.x() < -0.15 || std::abs(q.y()) > 0.2) return std::nullopt;
  // the low wedge's top is a block's height up: a stop lower than that is on the slope
  const double lifted = std::abs(stopped_above_foot_m - block_m) < 0.015 ? 0.475 * block_m : 0.0;
  return short_m - q.x() - lifted;
}

}  // namespace rampart::planner
