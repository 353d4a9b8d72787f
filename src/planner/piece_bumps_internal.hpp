/** @file
 * Where on the robot's map an unseen piece may lie: the front camera maps every piece it looks
 * at as a bump of a piece's size on the floor long before the downward camera, whose footprint
 * reaches 0.8 m ahead, reads its tag. A pure function of the map, tested without a simulator.
 */
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "rampart/common/geometry.hpp"
#include "rampart/map/elevation_map.hpp"

namespace rampart::planner {

/** What a loose piece, or a few stacked, looks like on the elevation map. */
struct PieceBumpOptions {
  /** A piece's top stands this far above the ground at least: half a block (a wedge's incline
   * rises from 0 to 8 cm, its upper half is mapped above 4 cm; the floor's noise is millimetres).
   */
  double min_rise_m = 0.04;
  /** ... and at most three pieces' height (an assembled ramp-240) and the fusion's 1 cm. */
  double max_rise_m = 0.25;
  /** The bump's cells span at most this (a ramp of three columns, 0.24 m, and a cell either
   * side); a platform or a table is larger. */
  double max_extent_m = 0.30;
  /** At least this much of it is mapped (a piece seen from one side: a 4 cm strip of its top). */
  double min_area_m2 = 0.0012;
  /** A bump whose centre lies this near a piece the robot has seen is that piece (within its
   * footprint: half a side; the pieces lie 4 cm apart or more). */
  double known_radius_m = 0.06;
  /** A piece stands on the floor: in at least this many of eight directions from its centre, a
   * known cell lower than min_rise_m lies within drop_within_m beyond its edge (all but the
   * shadow it casts from the camera). A patch of a platform's or a table's top seen at a grazing
   * angle drops to nothing known on most sides. */
  int min_drop_sides = 4;
  double drop_within_m = 0.06;
};

/** A cell beside a bump rising more than this above the floor (its noise: millimetres) is part
 * of the piece's lower half: a wedge's incline below min_rise_m. */
inline constexpr double kSkirtRise_m = 0.01;

/** A bump that may be a piece: its centre, and for a wedge the way its incline faces (where its
 * tag is read from). */
struct PieceBump {
  Position2 centre;
  /** Unit vector from the bump toward its low side: the cells beside it that rise above the floor
   * without reaching min_rise_m (a wedge's lower half, its toe) lie this way, 2 cm or more off
   * its centre; none for a bump whose sides drop straight to the floor (a block). */
  std::optional<Position2> downhill;
};

/**
 * The bumps of @p m that may be pieces the robot has not identified: connected
 * (8-neighbour) known cells between min_rise_m and max_rise_m above @p ground_z, spanning at most
 * max_extent_m and mapped over at least min_area_m2, with no neighbouring cell higher than
 * max_rise_m above the ground (not the foot of something taller: a table's edge, a platform's
 * face), dropping to a known lower cell on min_drop_sides sides (standing on the floor, not a
 * patch of a higher top seen over its edge), farther than known_radius_m from every position in
 * @p known. Nearest @p from first.
 */
inline std::vector<PieceBump> UnexplainedPieceBumps(const map::ElevationMap& m, double ground_z,
                                                    const std::vector<Position2>& known,
                                                    const Position2& from,
                                                    const PieceBumpOptions& o = {}) {
  const int nx = m.size_x(), ny = m.size_y();
  auto rise = [&](int ix, int iy) {
    const float z = m.at(ix, iy);
    return std::isfinite(z) ? z - ground_z : std::numeric_limits<double>::quiet_NaN();
  };
  auto in_band = [&](int ix, int iy) {
    const double r = rise(ix, iy);
    return std::isfinite(r) && r >= o.min_rise_m && r <= o.max_rise_m;
  };
  std::vector<unsigned char> seen(m.num_cells(), 0);
  std::vector<int> component(m.num_cells(), -1);  // the component a cell was taken into
  int id = -1;
  std::vector<PieceBump> out;
  std::vector<map::Index> stack, cells, skirt;
  for (int y0 = 0; y0 < ny; ++y0) {
    for (int x0 = 0; x0 < nx; ++x0) {
      if (seen[m.LinearIndex(x0, y0)] || !in_band(x0, y0)) continue;
      cells.clear();
      skirt.clear();
      ++id;
      stack.assign(1, map::Index(x0, y0));
      seen[m.LinearIndex(x0, y0)] = 1;
      bool taller_beside = false;
      while (!stack.empty()) {
        const map::Index c = stack.back();
        stack.pop_back();
        cells.push_back(c);
        component[m.LinearIndex(c.x(), c.y())] = id;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int ix = c.x() + dx, iy = c.y() + dy;
            if ((dx == 0 && dy == 0) || ix < 0 || iy < 0 || ix >= nx || iy >= ny) continue;
            const double r = rise(ix, iy);
            if (std::isfinite(r) && r > o.max_rise_m) taller_beside = true;
            if (std::isfinite(r) && r > kSkirtRise_m && r < o.min_rise_m)
              skirt.emplace_back(ix, iy);
            const std::size_t li = m.LinearIndex(ix, iy);
            if (seen[li] || !in_band(ix, iy)) continue;
            seen[li] = 1;
            stack.emplace_back(ix, iy);
          }
        }
      }
      if (taller_beside) continue;
      Position2 lo(1e9, 1e9), hi(-1e9, -1e9), sum(0, 0);
      for (const map::Index& c : cells) {
        const Position2 p = m.CellCenter(c);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        sum += p;
      }
      const double res = m.resolution();
      if ((hi - lo).norm() + res > o.max_extent_m + 1e-9) continue;
      if (static_cast<double>(cells.size()) * res * res < o.min_area_m2 - 1e-12) continue;
      const Position2 centre = sum / static_cast<double>(cells.size());
      // it stands on the floor: from its centre outward, past its last cell, a lower known cell
      int drops = 0;
      for (int k = 0; k < 8; ++k) {
        const Position2 d(std::cos(k * kPi / 4), std::sin(k * kPi / 4));
        std::optional<double> edge;  // distance of the first cell out of the bump
        for (double t = 0; t <= o.max_extent_m + o.drop_within_m; t += res / 2) {
          const std::optional<map::Index> i = m.IndexAt(centre + t * d);
          if (!i) break;
          const std::size_t li = m.LinearIndex(i->x(), i->y());
          if (component[li] == id) continue;
          if (!edge) edge = t;
          if (t > *edge + o.drop_within_m) break;
          const double r = rise(i->x(), i->y());
          if (std::isfinite(r) && r < o.min_rise_m) {
            ++drops;
            break;
          }
        }
      }
      if (drops < o.min_drop_sides) continue;
      if (std::any_of(known.begin(), known.end(),
                      [&](const Position2& k) { return (k - centre).norm() <= o.known_radius_m; }))
        continue;
      PieceBump bump{centre, std::nullopt};
      if (skirt.size() >= 2) {
        Position2 toe(0, 0);
        for (const map::Index& c : skirt) toe += m.CellCenter(c);
        toe /= static_cast<double>(skirt.size());
        if ((toe - centre).norm() >= 0.02) bump.downhill = (toe - centre).normalized();
      }
      out.push_back(bump);
    }
  }
  std::sort(out.begin(), out.end(), [&](const PieceBump& a, const PieceBump& b) {
    return (a.centre - from).norm() < (b.centre - from).norm();
  });
  return out;
}

}  // namespace rampart::planner
