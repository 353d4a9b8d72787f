/** @file
 * Experiment II's perception-side recovery (paper §V-B, §VI): re-calibrating the front camera
 * along its optical axis from a landmark the robot sensed with another sensor — the near edge of
 * the gap its wheels felt as a drop. Pure functions of what the robot perceived, so they are
 * tested without a simulator.
 *
 * The paper (§VI) names the accuracy of feature location as a cause of failure; a front camera
 * whose mounting is off by d along its optical axis maps every surface d further (or nearer)
 * than it is. Seen from one viewpoint facing across a gap, both edges move alike and the width
 * stays; but the belief's working map takes the near edge from where the wheels felt the drop
 * (the cells the camera put past it are forgotten as felt drops), so the gap reads |d| wider or
 * narrower. Comparing the camera's own near edge with the felt one measures d.
 */
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rampart/common/units.hpp"
#include "rampart/planner/navigation.hpp"

namespace rampart::planner {

/** The front camera's error along its optical axis, as estimated from a felt landmark. */
struct CameraAxisBias {
  double bias_m = 0.0;    ///< the camera maps surfaces this much further along its axis (signed)
  double spread_m = 0.0;  ///< median absolute deviation of the per-line estimates
  int lines = 0;          ///< lines across the edge that contributed
};

/** Median of @p v (by value; the mean of the two middle values for an even count).
 * @pre !v.empty() */
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/**
 * The camera's bias along the gap's axis: the median over lines across the near edge of where
 * the camera's fresh map puts the edge (@p camera_edge_m, metres along the axis, one per line
 * on which the edge was found), less where the wheels felt it (@p felt_edge_m, same axis).
 * A camera that maps surfaces d further along its axis puts the edge d further: bias = +d.
 * @returns nullopt when fewer than @p min_lines lines saw the edge, or when the per-line values
 * scatter by more than @p max_spread_m (median absolute deviation: a ragged edge, not a shift).
 */
inline std::optional<CameraAxisBias> EstimateCameraAxisBias(
    const std::vector<double>& camera_edge_m, double felt_edge_m, int min_lines = 5,
    double max_spread_m = 0.02) {
  if (static_cast<int>(camera_edge_m.size()) < min_lines || camera_edge_m.empty())
    return std::nullopt;
  const double med = Median(camera_edge_m);
  std::vector<double> dev;
  dev.reserve(camera_edge_m.size());
  for (const double e : camera_edge_m) dev.push_back(std::abs(e - med));
  const double mad = Median(dev);
  if (mad > max_spread_m) return std::nullopt;
  return CameraAxisBias{med - felt_edge_m, mad, static_cast<int>(camera_edge_m.size())};
}

/**
 * Whether a bridge @p length_m long, centred on a gap measured @p gap_m wide, rests less than
 * @p min_support_m + @p tight_m on each side of it: a bridge at its limit, where a camera mounted
 * long (the far edge read up to 5 cm too far) shifts its centre half that beyond the true gap's
 * and its near end into the gap (recalibrate_camera before building, Experiment II).
 */
inline bool BridgeAtItsLimit(double length_m, double gap_m, double min_support_m, double tight_m) {
  return (length_m - gap_m) / 2 < min_support_m + tight_m - 1e-9;
}

/**
 * The gap a camera with bias @p bias_m along its axis (CameraAxisBias: positive, it maps surfaces
 * further) measured @p gap_m wide on the working map, whose near edge is where the wheels felt
 * it and whose far edge is where the camera put it: the far edge lies bias_m nearer than mapped,
 * so the gap is bias_m narrower (a camera mounted long) or |bias_m| wider (mounted short), and
 * its middle moves by half that along the axis, the near edge staying where it was felt.
 */
struct CorrectedGap {
  double width_m = 0.0;  ///< the gap's width as the corrected camera reads it
  double shift_m = 0.0;  ///< its middle's shift along the axis (towards the far side: positive)
};
inline CorrectedGap CorrectGapForCameraBias(double gap_m, double bias_m) {
  return CorrectedGap{gap_m - bias_m, -bias_m / 2};
}

/**
 * sight_gap: how much nearer a bridge centred from the felt near edge on a gap @p width_m wide
 * goes, twice over, when fresh frames show the gap @p seen_m wide (both edges by the one camera:
 * its width unbiased by the camera's mounting). The working map's width is the felt near edge's
 * to the camera's far edge, so a camera mounted long reads it wide; recalibrate_camera before
 * building may already have taken it @p narrowed_m narrower by a bias read against the felt edge
 * (CorrectGapForCameraBias). The trigger is the width as measured, @p width_m + @p narrowed_m,
 * more than @p threshold_m wider than seen (less is the fresh fit's noise); the result is what
 * the centring still lacks, @p width_m - @p seen_m, never negative (with @p narrowed_m = 0 the
 * measured width against the seen one alone). A bias under-read against a felt edge off by 2-3
 * cm (1.6 cm read for a camera mounted 5 cm long: a gap 0.200 m measured, 0.184 m taken, 0.156 m
 * seen) leaves the bridge 1.4 cm too far, which the second look mends. @returns 0 when the bridge
 * stays.
 */
inline double SightGapNarrower(double width_m, double narrowed_m, double seen_m,
                               double threshold_m) {
  if (width_m + narrowed_m - seen_m <= threshold_m) return 0.0;
  return std::max(0.0, width_m - seen_m);
}

/**
 * Whether a bridge @p length_m long, centred on a gap @p gap_m wide, rests at least
 * @p min_support_m on each side of it (the structure library's rule: a bridge as long as the
 * gap falls in). A camera mounted short reads the gap narrow, and a bridge chosen by that reading
 * may not span the gap the corrected camera reads (recalibrate_camera before building: a 0.16 m
 * bridge chosen for a gap read 0.12 m that the corrected camera reads 0.155 m).
 */
inline bool BridgeSpans(double length_m, double gap_m, double min_support_m) {
  return !BridgeAtItsLimit(length_m, gap_m, min_support_m, /*tight_m=*/0.0);
}

/**
 * @p world_from_camera (a frame's estimated camera pose; OpenCV axes, z forward) corrected for a
 * camera believed @p bias_m further along its optical axis than it is: moved back by bias_m along
 * its own z. A point at depth z then maps to where a camera truly at the corrected pose sees it.
 */
inline Eigen::Isometry3d CorrectAlongOpticalAxis(const Eigen::Isometry3d& world_from_camera,
                                                 double bias_m) {
  return world_from_camera * Eigen::Translation3d(0.0, 0.0, -bias_m);
}

/** A gap's two edges fitted as straight lines on a map, in the frame of an axis across it. */
struct GapEdgeFit {
  double turn_rad = 0.0;  ///< the axis turned by this is square to the edges (their mean normal)
  double near_m = 0.0;    ///< where the near edge crosses the axis (metres along its x)
  double far_m = 0.0;     ///< where the far edge crosses it
  int near_lines = 0;     ///< lines across the gap on which each edge was found (and kept)
  int far_lines = 0;
  double rms_m = 0.0;  ///< the larger RMS residual of the two line fits
  /** The gap's middle on the turned axis: the pose a bridge across it is placed on. */
  Pose2 Middle(const Pose2& axis) const {
    return Pose2(axis * Position2(0.5 * (near_m + far_m), 0.0), axis.yaw() + turn_rad);
  }
};

/**
 * The gap across @p axis (x from the robot's side toward the far side, origin near the gap's
 * middle) on @p map, its two edges fitted as lines: on each line parallel to the axis at the
 * offsets @p laterals beside it (metres; empty: -12..+12 cm, 2 cm apart), sampled every quarter
 * cell within @p reach_m of the origin, the run of cells level with neither side (dropped, unknown
 * or higher: at least 6 cm long) nearest the origin that is bounded by a known cell within 3 cm of
 * @p near_z before it and of @p far_z after it gives the two edge crossings. Each edge is a
 * least-squares line x = a + b * lateral, refitted once without crossings more than 2 cm off it
 * (a hole of a sparse map at the edge moves a crossing by a cell). The fit counts only when each
 * edge was found on at least @p min_lines lines, both fit within @p max_rms_m and their directions
 * agree within @p max_disagree_rad (two straight parallel table edges: not a ragged or half-seen
 * gap). @returns nullopt otherwise; then @p rough, when given, holds the two lines' fit whenever
 * each was found on @p min_lines lines (where the gap lies, roughly: its RMS or its edges'
 * directions refused it).
 */
inline std::optional<GapEdgeFit> FitGapEdges(const map::ElevationMap& map, const Pose2& axis,
                                             double near_z, double far_z,
                                             std::vector<double> laterals = {}, int min_lines = 9,
                                             double max_rms_m = 0.01,
                                             double max_disagree_rad = 0.05, double reach_m = 0.30,
                                             std::string* why = nullptr,
                                             std::optional<GapEdgeFit>* rough = nullptr) {
  auto refuse = [&](std::string reason) -> std::optional<GapEdgeFit> {
    if (why) *why = std::move(reason);
    return std::nullopt;
  };
  if (rough) rough->reset();
  if (laterals.empty()) {
    for (int k = -6; k <= 6; ++k) laterals.push_back(0.02 * k);
  }
  const double step = map.resolution() / 4;
  const int n = static_cast<int>(std::floor(reach_m / step));
  auto level = [&](const Position2& p, double z) {
    const auto i = map.IndexAt(p);
    if (!i) return false;
    const float h = map.at(*i);
    return std::isfinite(h) && std::abs(h - z) < 0.03;
  };
  std::vector<double> lat_n, x_n, lat_f, x_f;
  for (const double o : laterals) {
    // bit 1: level with the near side, bit 2: with the far side (both when they are level)
    std::vector<int> c(2 * n + 1);
    for (int j = -n; j <= n; ++j) {
      const Position2 p = axis * Position2(j * step, o);
      c[j + n] = (level(p, near_z) ? 1 : 0) | (level(p, far_z) ? 2 : 0);
    }
    std::optional<std::pair<double, double>> best;
    for (int j = 0; j < 2 * n + 1;) {
      if (c[j] != 0) {
        ++j;
        continue;
      }
      int e = j;
      while (e < 2 * n + 1 && c[e] == 0) ++e;
      // the run [j, e) of neither side: bounded by the near side before it, the far after it
      if (j > 0 && e < 2 * n + 1 && (c[j - 1] & 1) && (c[e] & 2) && (e - j) * step >= 0.06) {
        const double x0 = (j - 1 - n) * step, x1 = (e - n) * step;
        if (!best || std::abs(0.5 * (x0 + x1)) < std::abs(0.5 * (best->first + best->second)))
          best = std::make_pair(x0, x1);
      }
      j = e;
    }
    if (!best) continue;
    lat_n.push_back(o);
    x_n.push_back(best->first);
    lat_f.push_back(o);
    x_f.push_back(best->second);
  }
  // x = a + b * lateral, least squares; refitted once without points more than 2 cm off
  struct Line {
    double a = 0, b = 0, rms = 0;
    int used = 0;
  };
  auto fit = [](const std::vector<double>& l, const std::vector<double>& x) -> std::optional<Line> {
    std::vector<bool> keep(l.size(), true);
    Line line;
    for (int pass = 0; pass < 2; ++pass) {
      double so = 0, sx = 0, soo = 0, sox = 0;
      int m = 0;
      for (std::size_t i = 0; i < l.size(); ++i) {
        if (!keep[i]) continue;
        so += l[i];
        sx += x[i];
        soo += l[i] * l[i];
        sox += l[i] * x[i];
        ++m;
      }
      const double den = m * soo - so * so;
      if (m < 3 || std::abs(den) < 1e-12) return std::nullopt;
      line.b = (m * sox - so * sx) / den;
      line.a = (sx - line.b * so) / m;
      double ss = 0;
      line.used = 0;
      for (std::size_t i = 0; i < l.size(); ++i) {
        const double r = x[i] - (line.a + line.b * l[i]);
        if (pass == 0) keep[i] = std::abs(r) <= 0.02;
        if (pass == 1 && keep[i]) {
          ss += r * r;
          ++line.used;
        }
      }
      if (pass == 1) line.rms = line.used > 0 ? std::sqrt(ss / line.used) : 0.0;
    }
    return line;
  };
  const std::optional<Line> ln = fit(lat_n, x_n), lf = fit(lat_f, x_f);
  if (!ln || !lf || ln->used < min_lines || lf->used < min_lines)
    return refuse("the gap found on " + std::to_string(lat_n.size()) + " of " +
                  std::to_string(laterals.size()) + " lines, " + std::to_string(ln ? ln->used : 0) +
                  " and " + std::to_string(lf ? lf->used : 0) +
                  " kept on the near and far edges' lines");
  GapEdgeFit g;
  // an edge crossing (x(l), l) runs along (dx/dl, 1): its normal is turned by -atan(dx/dl)
  const double tn = -std::atan(ln->b), tf = -std::atan(lf->b);
  g.turn_rad = 0.5 * (tn + tf);
  // where each line crosses the turned axis through the origin: near enough its value at 0
  // for the small turns this is used with (the offset is second order in the turn)
  g.near_m = ln->a;
  g.far_m = lf->a;
  g.near_lines = ln->used;
  g.far_lines = lf->used;
  g.rms_m = std::max(ln->rms, lf->rms);
  if (rough) *rough = g;
  if (ln->rms > max_rms_m || lf->rms > max_rms_m)
    return refuse("the edges' lines fit to " + std::to_string(ln->rms) + " and " +
                  std::to_string(lf->rms) + " m RMS");
  if (std::abs(tn - tf) > max_disagree_rad)
    return refuse("the edges turned " + std::to_string(RadToDeg(tn)) + " and " +
                  std::to_string(RadToDeg(tf)) + " deg");
  if (rough) rough->reset();  // confident: no rough fit
  return g;
}

/**
 * How far the gap fitted on a fresh @p map continues beside @p axis (square to its edges, the
 * near edge at @p near_m and the far one at @p far_m along it) toward the side @p sign (+1: +y,
 * -1: -y), in 2 cm steps up to @p max_m: a line parallel to the axis shows the gap when it has a
 * cell level with @p z within 6 cm before the near edge and within 10 cm past the far one (a
 * map seen from 0.8 m samples the far table in sparse rows). The gap ends where two lines in a
 * row show nothing at all, on either table (past the tables' side edges the camera sees the
 * floor far beyond, or nothing), one line seen in part before them (the side edge cuts it):
 * @returns the last line that showed it. Lines seen only in part otherwise (a table's edge
 * ragged there, or hidden behind a carried piece: a sector from the camera, not a line beside
 * the axis) are no end: @returns @p max_m.
 */
inline double FreshGapExtent(const map::ElevationMap& map, const Pose2& axis, double near_m,
                             double far_m, double z, double sign, double max_m = 0.45,
                             double reach_m = 0.30) {
  const double step = map.resolution() / 2;
  // 1: the gap shows on the line, 0: the line is seen in part, -1: nothing seen on it
  auto line = [&](double o) {
    bool any = false, near = false, far = false;
    for (double x = -reach_m; x <= reach_m + 1e-9; x += step) {
      const auto i = map.IndexAt(axis * Position2(x, o));
      if (!i) continue;
      const float h = map.at(*i);
      if (!std::isfinite(h)) continue;
      any = true;
      if (std::abs(h - z) >= 0.03) continue;
      near = near || (x >= near_m - 0.06 && x <= near_m + 0.01);
      far = far || (x >= far_m - 0.01 && x <= far_m + 0.10);
    }
    return near && far ? 1 : any ? 0 : -1;
  };
  double extent = 0.0;
  int blank = 0, partial = 0;
  for (double o = 0.02; o <= max_m + 1e-9; o += 0.02) {
    const int c = line(sign * o);
    if (c == 1) {
      extent = o;
      blank = partial = 0;
    } else if (c == 0) {
      // the line along the side edge itself is cut: one such line before the blank ones
      if (++partial >= 2 || blank > 0) return max_m;
    } else if (++blank >= 2) {
      return extent;
    }
  }
  return max_m;
}

}  // namespace rampart::planner
