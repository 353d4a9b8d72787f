#include "characterize/scenes.hpp"

#include <cmath>

#include "rampart/common/random.hpp"

namespace rampart::testing {

void FillBox(map::ElevationMap& m, double x0, double y0, double x1, double y1, float h) {
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 c = m.CellCenter({ix, iy});
      if (c.x() >= x0 && c.x() < x1 && c.y() >= y0 && c.y() < y1) m.at(ix, iy) = h;
    }
  }
}

void AddNoise(map::ElevationMap& m, double sigma_m, double unknown, std::uint64_t seed) {
  Rng rng(seed);
  for (float& h : m.heights()) {
    const double n = rng.Normal(0.0, sigma_m);
    const bool drop = rng.Bernoulli(unknown);
    if (std::isnan(h)) continue;
    h = drop ? map::kUnknown : static_cast<float>(h + n);
  }
}

map::ElevationMap DrawerScene(bool full) {
  map::ElevationMap m(200, 200, 0.01);
  m.Fill(0.0f);
  FillBox(m, 0.6, kDrawerBackY, 1.4, 2.0, 0.70f);  // the cabinet
  const double wall = 0.015;
  FillBox(m, kDrawerX0, kDrawerFrontY, kDrawerX1, kDrawerBackY, kDrawerWallHeight);
  if (!full) {
    FillBox(m, kDrawerX0 + wall, kDrawerFrontY + wall, kDrawerX1 - wall, kDrawerBackY, 0.03f);
  }
  return m;
}

map::ElevationMap TwoTablesScene() {
  map::ElevationMap m(280, 200, 0.01);
  m.Fill(0.0f);
  FillBox(m, 0.3, 0.5, kGapX0, 1.5, kTableHeight);
  FillBox(m, kGapX1, 0.5, 2.46, 1.5, kTableHeight);
  return m;
}

map::ElevationMap FlatFloorScene() {
  map::ElevationMap m(200, 150, 0.01);
  m.Fill(0.0f);
  return m;
}

map::ElevationMap StraightLedgeScene(const Position2& point, double normal_yaw, float height_m,
                                     double size_m, double res) {
  const int n = static_cast<int>(std::lround(size_m / res));
  map::ElevationMap m(n, n, res);
  const Position2 nrm(std::cos(normal_yaw), std::sin(normal_yaw));
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      m.at(ix, iy) = (m.CellCenter({ix, iy}) - point).dot(nrm) >= 0 ? height_m : 0.0f;
    }
  }
  return m;
}

map::ElevationMap StraightGapScene(const Position2& point, double normal_yaw, double width_m,
                                   float height_m, bool unknown_floor, double size_m, double res) {
  const int n = static_cast<int>(std::lround(size_m / res));
  map::ElevationMap m(n, n, res);
  const Position2 nrm(std::cos(normal_yaw), std::sin(normal_yaw));
  const float floor = unknown_floor ? map::kUnknown : 0.0f;
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      const double d = (m.CellCenter({ix, iy}) - point).dot(nrm);
      m.at(ix, iy) = std::abs(d) < 0.5 * width_m ? floor : height_m;
    }
  }
  return m;
}

map::ElevationMap OfficeScene(double size_m, double res) {
  const int n = static_cast<int>(std::lround(size_m / res));
  map::ElevationMap m(n, n, res);
  m.Fill(0.0f);
  const double s = size_m / 10.0;  // the layout is drawn for 10 m and scaled
  const auto box = [&](double x0, double y0, double x1, double y1, float h) {
    FillBox(m, x0 * s, y0 * s, x1 * s, y1 * s, h);
  };
  // walls around the room (too high for anything)
  box(0.0, 0.0, 10.0, 0.1, 2.5f);
  box(0.0, 9.9, 10.0, 10.0, 2.5f);
  box(0.0, 0.0, 0.1, 10.0, 2.5f);
  box(9.9, 0.0, 10.0, 10.0, 2.5f);
  // desks along the walls
  box(0.1, 8.5, 3.0, 9.9, 0.75f);
  box(4.0, 8.5, 7.0, 9.9, 0.75f);
  box(8.5, 2.0, 9.9, 6.0, 0.75f);
  // two tables 16 cm apart (Experiment II)
  box(1.0, 1.0, 2.2, 2.0, 0.75f);
  box(2.36, 1.0, 3.6, 2.0, 0.75f);
  // a cabinet with an open, full drawer (Experiment I)
  box(5.0, 3.0, 6.0, 3.6, 0.70f);
  box(5.3, 2.5, 5.7, 3.0, 0.16f);
  // boxes one, two and three blocks high
  box(2.0, 4.0, 2.6, 4.6, 0.08f);
  box(3.5, 4.0, 4.1, 4.8, 0.16f);
  box(5.0, 5.5, 5.8, 6.1, 0.24f);
  // a low platform with a 24 cm gap to a second one
  box(1.0, 6.0, 2.0, 7.0, 0.30f);
  box(2.24, 6.0, 3.2, 7.0, 0.30f);
  // a stack: a 16 cm box on a 8 cm pallet
  box(6.5, 6.5, 8.0, 7.8, 0.08f);
  box(7.0, 6.9, 7.6, 7.5, 0.24f);
  return m;
}

}  // namespace rampart::testing
