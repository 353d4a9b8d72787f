/** @file
 * The open drawer's inside behind its front panel, where no ray of the front camera reaches: a
 * pure function of the robot's map and its camera's position (world frame of the pose estimate),
 * tested without a simulator.
 */
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "rampart/common/geometry.hpp"
#include "rampart/map/elevation_map.hpp"

namespace rampart::planner {

/** A front panel stands at least this high above the robot's ground (a drawer's front is 8 cm or
 * more; the floor's noise and a tag's relief are millimetres). */
constexpr double kPanelMinRise_m = 0.05;
/** A cell behind the panel no higher than this above the robot's ground reads the floor (its
 * noise: millimetres), as the contents' test below takes it (z > ground + this). */
constexpr double kUnderDrawerFloor_m = 0.01;
/** Below this the panel's top and the contents are one level for the map already: Inpaint
 * (NavigationOptions::inpaint_flatness_m, 1 cm) fills an unknown cell between such cells. */
constexpr double kPanelShadowMinStep_m = 0.01;

/**
 * Fills the front panel's shadow in an open drawer on @p m. Seen from a camera at @p camera over
 * the panel's top (height h_p, at horizontal distance D from the camera), contents lying lower
 * (h_c) are hidden for (h_p - h_c) D / (z_camera - h_p) behind the panel: those cells stay unknown
 * in every frame from there, and the drawer's visible inside is too narrow to be a region once the
 * slope baseline and the footprint's erosion are taken off it (a shallow drawer's contents a
 * centimetre or two under its top, seen from 0.75 m by a camera 0.30 m up, hide 6-8 cm of a 25 cm
 * pull). Along lines across @p fronts (origin on the drawers' fronts under the label, +x out of
 * the desk toward the robot), @p half_width_m either side, from @p reach_m out toward the desk:
 * the first known cell at least kPanelMinRise_m above @p ground_z is the panel; the run of unknown
 * cells after it (and of cells at the ground's level: the floor under the drawer seen through the
 * gap below its front, which lies in the same shadow), when the first known cell beyond lies at
 * least kPanelShadowMinStep_m lower than the panel (and above the ground) and the run is no
 * longer than that shadow (plus one cell), takes that cell's height. A filled cell keeps no
 * variance and no count: the next frame that sees it replaces it. @returns the number of cells
 * filled.
 */
inline int FillPanelShadow(map::ElevationMap& m, const Pose2& fronts, double ground_z,
                           const Eigen::Vector3d& camera, double reach_m, double half_width_m) {
  const double res = m.resolution(), step = res / 2;
  std::span<float> h = m.heights();
  std::vector<std::uint8_t> filled(m.num_cells(), 0);
  int n = 0;
  for (double b = -half_width_m; b <= half_width_m + 1e-9; b += step) {
    std::ptrdiff_t last = -1;
    std::vector<std::size_t> run;
    double panel = std::numeric_limits<double>::quiet_NaN();
    Position2 panel_at(0, 0);
    for (double a = reach_m; a >= 0.0; a -= step) {
      const Position2 p = fronts * Position2(a, b);
      const auto i = m.IndexAt(p);
      if (!i) continue;
      const std::size_t k = m.LinearIndex(i->x(), i->y());
      if (static_cast<std::ptrdiff_t>(k) == last) continue;
      last = static_cast<std::ptrdiff_t>(k);
      const double z = h[k];
      if (std::isnan(panel)) {
        if (std::isfinite(z) && z >= ground_z + kPanelMinRise_m) {
          panel = z;
          panel_at = p;
        }
        continue;
      }
      // a cell at the ground's level behind the panel lies in its shadow too: from over the
      // panel's top no ray reaches the ground within panel_z D / (z_camera - panel_z) behind it
      // (longer than the contents' shadow the run is held to below), so such a reading is the
      // floor under the drawer, seen through the gap below its front (a drawer on runners), not
      // its inside
      if (!std::isfinite(z) || z <= ground_z + kUnderDrawerFloor_m) {
        run.push_back(k);
        continue;
      }
      if (run.empty()) {
        if (z > panel) {
          panel = z;  // the panel's top over two cells: its highest
          panel_at = p;
        }
        continue;
      }
      const double rise = camera.z() - panel;
      const double shadow =
          rise > 0.02 ? (panel - z) * (panel_at - camera.head<2>()).norm() / rise : -1.0;
      if (panel - z >= kPanelShadowMinStep_m && z > ground_z + kUnderDrawerFloor_m &&
          static_cast<double>(run.size()) * res <= shadow + res) {
        for (const std::size_t r : run) {
          h[r] = static_cast<float>(z);
          n += filled[r] ? 0 : 1;
          filled[r] = 1;
        }
      }
      break;
    }
  }
  for (const char* layer : {map::kVarianceLayer, map::kCountLayer}) {
    if (n == 0 || !m.HasLayer(layer)) continue;
    std::span<float> v = m.Layer(layer);
    for (std::size_t k = 0; k < filled.size(); ++k)
      if (filled[k])
        v[k] = layer == map::kCountLayer ? 0.0f : std::numeric_limits<float>::quiet_NaN();
  }
  return n;
}

}  // namespace rampart::planner
