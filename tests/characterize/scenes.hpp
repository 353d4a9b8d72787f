// Synthetic scenes for the characterization tests and benchmark, built in code (paper §IV): an open
// drawer (full: its contents make a two-block ledge; empty: no ledge), two tables 16 cm apart, a
// flat floor, and a 10 m × 10 m office for the benchmark.
#pragma once

#include <cstdint>

#include "rampart/map/elevation_map.hpp"

namespace rampart::testing {

/** Sets every cell whose centre lies in [x0, x1) × [y0, y1) (metres) to @p height_m. */
void FillBox(map::ElevationMap& m, double x0, double y0, double x1, double y1, float height_m);

/** Adds Gaussian noise of @p sigma_m to every known cell and makes a fraction @p unknown of the
 * cells unknown, from a seeded Rng. */
void AddNoise(map::ElevationMap& m, double sigma_m, double unknown, std::uint64_t seed);

/** Where the drawer of DrawerScene lies. The drawer's front edge is at y = kDrawerFrontY from
 * kDrawerX0 to kDrawerX1; it sticks out of a cabinet towards -y. */
inline constexpr double kDrawerX0 = 0.8, kDrawerX1 = 1.2, kDrawerFrontY = 0.9, kDrawerBackY = 1.4;
inline constexpr double kDrawerWallHeight = 0.16;  ///< two blocks
/** Floor 2 m × 2 m at 1 cm; a 0.70 m cabinet; an open drawer whose walls are 0.16 m high. @p full:
 * its contents fill it level with its walls (a two-block ledge from the floor); else its inside is
 * 3 cm above the floor. */
map::ElevationMap DrawerScene(bool full);

/** Where the tables of TwoTablesScene lie: left table x in [0.3, kGapX0), right table x in [kGapX1,
 * 2.46], both y in [0.5, 1.5], 0.75 m high. */
inline constexpr double kGapX0 = 1.30, kGapX1 = 1.46, kTableHeight = 0.75;
map::ElevationMap TwoTablesScene();

/** A 2 m × 1.5 m flat floor at 1 cm. */
map::ElevationMap FlatFloorScene();

/** A straight ledge at any sub-cell offset and yaw: a square map of @p size_m at @p resolution_m,
 * floor at 0, and every cell whose centre p has (p - @p point)·n >= 0, n = (cos @p normal_yaw,
 * sin @p normal_yaw), at @p height_m (a cell takes the height under its centre). */
map::ElevationMap StraightLedgeScene(const Position2& point, double normal_yaw, float height_m,
                                     double size_m = 1.2, double resolution_m = 0.01);

/** Two surfaces at @p height_m either side of a straight gap @p width_m wide whose centre line
 * passes through @p point with normal (cos @p normal_yaw, sin @p normal_yaw); the gap's floor at 0,
 * or unknown (unseen) if @p unknown_floor. Square, @p size_m at @p resolution_m. */
map::ElevationMap StraightGapScene(const Position2& point, double normal_yaw, double width_m,
                                   float height_m, bool unknown_floor, double size_m = 1.2,
                                   double resolution_m = 0.01);

/** A 10 m × 10 m office at 1 cm (10^6 cells): floor, desks, boxes of 1–3 blocks, drawers, two
 * tables 16 cm apart. */
map::ElevationMap OfficeScene(double size_m = 10.0, double resolution_m = 0.01);

}  // namespace rampart::testing
