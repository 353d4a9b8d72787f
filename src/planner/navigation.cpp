#include "rampart/planner/navigation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace rampart::planner {

map::ElevationMap Inpaint(const map::ElevationMap& in, double radius_m, double flatness_m) {
  map::ElevationMap out(in.size_x(), in.size_y(), in.resolution(), in.origin());
  const int r = std::max(1, static_cast<int>(std::lround(radius_m / in.resolution())));
  for (int iy = 0; iy < in.size_y(); ++iy) {
    for (int ix = 0; ix < in.size_x(); ++ix) {
      const float h = in.at(ix, iy);
      if (std::isfinite(h)) {
        out.at(ix, iy) = h;
        continue;
      }
      double lo = 1e9, hi = -1e9, sum = 0;
      int n = 0, quadrants = 0;
      bool q[4] = {false, false, false, false};
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy > r * r) continue;
          const int jx = ix + dx, jy = iy + dy;
          if (jx < 0 || jy < 0 || jx >= in.size_x() || jy >= in.size_y()) continue;
          const float v = in.at(jx, jy);
          if (!std::isfinite(v)) continue;
          lo = std::min(lo, static_cast<double>(v));
          hi = std::max(hi, static_cast<double>(v));
          sum += v;
          ++n;
          q[(dx >= 0 ? 1 : 0) + (dy >= 0 ? 2 : 0)] = true;
        }
      }
      for (bool b : q) quadrants += b ? 1 : 0;
      // only holes surrounded by a level surface: never extend a surface past its edge
      if (n >= 3 && quadrants >= 3 && hi - lo <= flatness_m) out.at(ix, iy) = sum / n;
    }
  }
  return out;
}

void ForgetFeltDrops(map::ElevationMap& map, const std::vector<std::uint8_t>& felt) {
  if (felt.size() != map.num_cells()) return;
  std::span<float> h = map.heights();
  for (std::size_t i = 0; i < felt.size(); ++i) {
    if (felt[i] == 1) h[i] = map::kUnknown;
  }
}

void LevelLyingPieces(map::ElevationMap& map, const std::vector<LyingPiece>& pieces,
                      double radius_m, double clearance_m) {
  const int r = static_cast<int>(std::ceil(radius_m / map.resolution()));
  for (const LyingPiece& p : pieces) {
    const auto c = map.IndexAt(p.center);
    if (!c) continue;
    const float base = static_cast<float>(p.base_z_m);
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const map::Index i(c->x() + dx, c->y() + dy);
        if (!map.IsInside(i) || (map.CellCenter(i) - p.center).norm() > radius_m) continue;
        const float h = map.at(i);
        if (std::isfinite(h) && h > base + clearance_m) map.at(i) = base;
      }
    }
  }
}

NavGrid BuildNavGrid(const map::ElevationMap& m, double ground_z,
                     const std::vector<std::uint8_t>& blocked, const NavigationOptions& o) {
  NavGrid g;
  g.size_x = m.size_x();
  g.size_y = m.size_y();
  g.resolution_m = m.resolution();
  g.origin = m.origin();
  const std::size_t n = m.num_cells();
  std::vector<NavCell> raw(n, NavCell::kUnknown);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const std::size_t i = m.LinearIndex(ix, iy);
      const float h = m.at(ix, iy);
      if (!blocked.empty() && blocked[i]) {
        raw[i] = NavCell::kBlocked;
      } else if (std::isfinite(h)) {
        raw[i] = std::abs(h - ground_z) <= o.level_tolerance_m ? NavCell::kFree : NavCell::kBlocked;
      }
    }
  }
  // inflate obstacles by the robot's radius
  g.cells = raw;
  const int r = static_cast<int>(std::ceil(o.robot_radius_m / m.resolution()));
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      if (raw[m.LinearIndex(ix, iy)] != NavCell::kBlocked) continue;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy > r * r) continue;
          const int jx = ix + dx, jy = iy + dy;
          if (jx < 0 || jy < 0 || jx >= m.size_x() || jy >= m.size_y()) continue;
          g.cells[m.LinearIndex(jx, jy)] = NavCell::kBlocked;
        }
      }
    }
  }
  if (!o.allow_unknown) {
    for (NavCell& c : g.cells) {
      if (c == NavCell::kUnknown) c = NavCell::kBlocked;
    }
  }
  return g;
}

namespace {

bool LineFree(const NavGrid& g, int x0, int y0, int x1, int y1) {
  const int steps = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  for (int s = 0; s <= steps; ++s) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(s) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    if (g.At(x, y) == NavCell::kBlocked) return false;
  }
  return true;
}

}  // namespace

std::optional<std::vector<Position2>> PlanPath(const NavGrid& g0, const Position2& start,
                                               const Position2& goal, double goal_tolerance_m,
                                               double unknown_cost, double* cost_out) {
  NavGrid g = g0;
  auto index = [&](const Position2& p) { return g.CellOf(p); };
  auto inside = [&](int x, int y) { return g.Inside(x, y); };
  auto center = [&](int x, int y) { return g.CenterOf(x, y); };
  const map::Index s = index(start);
  if (!inside(s.x(), s.y())) return std::nullopt;
  // the robot stands at the start: the cells under it are free
  const int clear = static_cast<int>(std::ceil(0.06 / g.resolution_m));
  for (int dy = -clear; dy <= clear; ++dy) {
    for (int dx = -clear; dx <= clear; ++dx) {
      if (inside(s.x() + dx, s.y() + dy))
        g.cells[static_cast<std::size_t>(s.y() + dy) * g.size_x + s.x() + dx] = NavCell::kFree;
    }
  }
  const std::size_t n = g.cells.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> parent(n, -1);
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  auto lin = [&](int x, int y) { return static_cast<std::int32_t>(y * g.size_x + x); };
  auto h = [&](int x, int y) {
    const Position2 d = center(x, y) - goal;
    return std::max(0.0, d.norm() - goal_tolerance_m) / g.resolution_m;
  };
  dist[lin(s.x(), s.y())] = 0;
  open.push({h(s.x(), s.y()), lin(s.x(), s.y())});
  std::int32_t reached = -1;
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    const int cx = c % g.size_x, cy = c / g.size_x;
    if (f - h(cx, cy) > dist[c] + 1e-9) continue;
    if ((center(cx, cy) - goal).norm() <= goal_tolerance_m) {
      reached = c;
      break;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (!inside(nx, ny)) continue;
        const NavCell cell = g.At(nx, ny);
        if (cell == NavCell::kBlocked) continue;
        // no corner cutting
        if (dx != 0 && dy != 0 &&
            (g.At(cx + dx, cy) == NavCell::kBlocked || g.At(cx, cy + dy) == NavCell::kBlocked))
          continue;
        const double step = (dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0;
        const double w = cell == NavCell::kUnknown ? unknown_cost : 1.0;
        const std::int32_t nc = lin(nx, ny);
        const double d = dist[c] + step * w;
        if (d < dist[nc]) {
          dist[nc] = d;
          parent[nc] = c;
          open.push({d + h(nx, ny), nc});
        }
      }
    }
  }
  if (reached < 0) return std::nullopt;
  if (cost_out) *cost_out = dist[reached] * g.resolution_m;
  std::vector<std::int32_t> cells;
  for (std::int32_t c = reached; c >= 0; c = parent[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  // simplify: keep a cell only when the straight line from the last kept one is not free
  std::vector<Position2> way;
  std::size_t anchor = 0;
  for (std::size_t k = 1; k < cells.size(); ++k) {
    const int ax = cells[anchor] % g.size_x, ay = cells[anchor] / g.size_x;
    const int bx = cells[k] % g.size_x, by = cells[k] / g.size_x;
    if (!LineFree(g, ax, ay, bx, by)) {
      anchor = k - 1;
      way.push_back(center(cells[anchor] % g.size_x, cells[anchor] / g.size_x));
    }
  }
  way.push_back(center(cells.back() % g.size_x, cells.back() / g.size_x));
  return way;
}

std::optional<Position2> NearestFreeCell(const NavGrid& g, const Position2& from, double min_m,
                                         double max_m) {
  std::optional<Position2> best;
  double best_d = std::numeric_limits<double>::infinity();
  const map::Index c = g.CellOf(from);
  const int n = static_cast<int>(std::ceil(max_m / g.resolution_m));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const int x = c.x() + dx, y = c.y() + dy;
      if (!g.Inside(x, y) || g.At(x, y) != NavCell::kFree) continue;
      const Position2 p = g.CenterOf(x, y);
      const double d = (p - from).norm();
      if (d < min_m || d > max_m || d >= best_d) continue;
      best_d = d;
      best = p;
    }
  }
  return best;
}

std::optional<double> FitEdgeSlope(std::vector<double> l, std::vector<double> x) {
  for (int fit = 0; fit < 3; ++fit) {
    const std::size_t n = l.size();
    if (n < 6 || n != x.size() || l.back() - l.front() < 0.10 - 1e-9) return std::nullopt;
    double ml = 0, mx = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ml += l[i];
      mx += x[i];
    }
    ml /= static_cast<double>(n);
    mx /= static_cast<double>(n);
    double num = 0, den = 0;
    for (std::size_t i = 0; i < n; ++i) {
      num += (l[i] - ml) * (x[i] - mx);
      den += (l[i] - ml) * (l[i] - ml);
    }
    const double b = num / den;
    std::vector<double> kl, kx;
    double ss = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = x[i] - mx - b * (l[i] - ml);
      ss += r * r;
      if (std::abs(r) <= 0.015) {
        kl.push_back(l[i]);
        kx.push_back(x[i]);
      }
    }
    if (std::sqrt(ss / static_cast<double>(n)) <= 0.008) return b;
    l = std::move(kl);
    x = std::move(kx);
  }
  return std::nullopt;
}

std::optional<Pose2> FitStructureFrame(const std::vector<SlotSighting>& pieces) {
  if (pieces.empty()) return std::nullopt;
  Position2 dc(0, 0), sc(0, 0);
  for (const SlotSighting& p : pieces) {
    dc += p.slot.translation();
    sc += p.seen.translation();
  }
  dc /= static_cast<double>(pieces.size());
  sc /= static_cast<double>(pieces.size());
  double cross = 0, dot = 0, spread = 0;
  for (const SlotSighting& p : pieces) {
    const Position2 a = p.slot.translation() - dc;
    const Position2 b = p.seen.translation() - sc;
    cross += a.x() * b.y() - a.y() * b.x();
    dot += a.dot(b);
    spread = std::max(spread, a.norm());
  }
  std::optional<double> by_position;
  if (spread >= 0.02) by_position = std::atan2(cross, dot);
  // headings: the whole ones first (they also fix the reference for the square ones)
  double ref = by_position.value_or(0.0);
  bool have_ref = by_position.has_value();
  double ys = 0, yc = 0;
  for (const SlotSighting& p : pieces) {
    if (p.quarter_turn_symmetric) continue;
    const double r = AngleDifference(p.seen.yaw(), p.slot.yaw());
    if (!have_ref) {
      ref = r;
      have_ref = true;
    }
    ys += std::sin(r);
    yc += std::cos(r);
  }
  for (const SlotSighting& p : pieces) {
    if (!p.quarter_turn_symmetric) continue;
    const double raw = AngleDifference(p.seen.yaw(), p.slot.yaw());
    const double r = ref + std::remainder(raw - ref, kPi / 2);
    ys += std::sin(r);
    yc += std::cos(r);
  }
  const double by_heading = std::atan2(ys, yc);
  const double yaw =
      by_position ? *by_position + 0.5 * AngleDifference(by_heading, *by_position) : by_heading;
  return Pose2(sc - Pose2(0, 0, yaw) * dc, yaw);
}

Pose2 AbuttingTarget(const Pose2& neighbour_seen, bool neighbour_square,
                     double neighbour_expected_yaw, const Pose2& relative, bool piece_square,
                     bool as_designed, double spare_m) {
  const double nb_yaw =
      neighbour_square ? neighbour_expected_yaw +
                             std::remainder(neighbour_seen.yaw() - neighbour_expected_yaw, kPi / 2)
                       : neighbour_seen.yaw();
  const Pose2 nb(neighbour_seen.translation(), nb_yaw);
  Position2 t = relative.translation();
  if (t.norm() > 0.04) t *= (t.norm() + spare_m) / t.norm();
  Pose2 target = nb * Pose2(t, relative.yaw());
  if (piece_square && !as_designed) {
    target = Pose2(target.translation(), nb_yaw + std::remainder(target.yaw() - nb_yaw, kPi / 2));
  }
  return target;
}

Pose2 ReleaseTarget(const Pose2& planned, const std::vector<AnchorSighting>& anchors,
                    double max_move_m) {
  const AnchorSighting* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const AnchorSighting& a : anchors) {
    const double d = (a.before.translation() - planned.translation()).norm();
    if (d < best_d) {
      best_d = d;
      best = &a;
    }
  }
  if (!best) return planned;
  // the estimate's change: what maps the earlier sighting onto the present one (a block's
  // heading taken in the quarter turn nearest the earlier one)
  double yaw_now = best->now.yaw();
  if (best->quarter_turn_symmetric)
    yaw_now = best->before.yaw() + std::remainder(yaw_now - best->before.yaw(), kPi / 2);
  const Pose2 moved = Pose2(best->now.translation(), yaw_now) * best->before.Inverse() * planned;
  if ((moved.translation() - planned.translation()).norm() > max_move_m) return planned;
  return moved;
}

namespace {

/** The rigid motion taking anchor @p a's earlier sighting onto its present one. */
Pose2 AnchorMotion(const AnchorSighting& a) {
  double yaw_now = a.now.yaw();
  if (a.quarter_turn_symmetric)
    yaw_now = a.before.yaw() + std::remainder(yaw_now - a.before.yaw(), kPi / 2);
  return Pose2(a.now.translation(), yaw_now) * a.before.Inverse();
}

}  // namespace

std::optional<Pose2> AgreedDrift(const Pose2& at, const std::vector<AnchorSighting>& anchors,
                                 double agree_m) {
  if (anchors.size() < 2) return std::nullopt;
  const AnchorSighting* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const AnchorSighting& a : anchors) {
    const double d = (a.before.translation() - at.translation()).norm();
    if (d < best_d) {
      best_d = d;
      best = &a;
    }
  }
  const Pose2 motion = AnchorMotion(*best);
  const Position2 there = (motion * at).translation();
  for (const AnchorSighting& a : anchors) {
    if ((((AnchorMotion(a) * at).translation()) - there).norm() > agree_m) return std::nullopt;
  }
  return motion;
}

std::optional<double> FirstTopAlong(const map::ElevationMap& map, const Pose2& ray, double top_z,
                                    double max_m) {
  const double step = map.resolution() / 4;
  for (double x = 0; x < max_m; x += step) {
    const auto i = map.IndexAt(ray * Position2(x, 0.0));
    if (!i) return std::nullopt;
    const float z = map.at(*i);
    if (std::isfinite(z) && z > top_z - 0.03) return x;
  }
  return std::nullopt;
}

bool AbutsFlush(const Pose2& seen, const Pose2& flush, bool piece_square, double tol_m,
                double tol_rad) {
  const double dyaw = piece_square ? std::remainder(seen.yaw() - flush.yaw(), kPi / 2)
                                   : AngleDifference(seen.yaw(), flush.yaw());
  return (seen.translation() - flush.translation()).norm() <= tol_m && std::abs(dyaw) <= tol_rad;
}

bool WithinMagnetsPull(const Pose2& seen, const Pose2& neighbour, double flush_m, double reach_m,
                       double max_rad) {
  const double d = (seen.translation() - neighbour.translation()).norm();
  // nearer than flush: toward the neighbour, whose belief (the arm's target) is then off by the
  // arm's error; it cannot lie over it
  return d - flush_m <= reach_m &&
         std::abs(std::remainder(seen.yaw() - neighbour.yaw(), kPi / 2)) <= max_rad;
}

std::optional<Pose2> FitLedgeEdge(const map::ElevationMap& map, const Pose2& at, double top_z,
                                  double back_m, int min_rays) {
  // where a ray from @p ray's origin along its x first meets a known cell near the top
  auto first_top = [&](const Pose2& ray) { return FirstTopAlong(map, ray, top_z, 2 * back_m); };
  double so = 0, sx = 0, soo = 0, sox = 0;
  int n = 0;
  for (int k = -6; k <= 6; ++k) {
    const double o = 0.02 * k;
    const auto x = first_top(at * Pose2(-back_m, o, 0.0));
    if (!x) continue;
    so += o;
    sx += *x - back_m;
    soo += o * o;
    sox += o * (*x - back_m);
    ++n;
  }
  if (n < std::max(min_rays, 3)) return std::nullopt;
  const double b = (n * sox - so * sx) / (n * soo - so * so);  // x = a + b o
  const double a0 = (sx - b * so) / n;
  const Pose2 turned(at * Position2(a0, 0.0), at.yaw() + std::atan2(-b, 1.0));
  const auto x = first_top(turned * Pose2(-back_m, 0.0, 0.0));
  if (!x) return std::nullopt;
  return Pose2(turned * Position2(*x - back_m + map.resolution() / 2, 0.0), turned.yaw());
}

std::optional<Pose2> ChooseAssemblySite(const map::ElevationMap& map, const NavGrid& grid,
                                        const std::vector<Position2>& slots, double length_m,
                                        const Pose2& feature, double stance_m,
                                        const std::string& name, std::string* why) {
  double x_min = std::numeric_limits<double>::infinity();
  for (const Position2& q : slots) x_min = std::min(x_min, q.x());
  std::optional<Pose2> best;
  double best_cost = std::numeric_limits<double>::infinity();
  int tried = 0, off_map = 0, blocked_piece = 0, blocked_stance = 0;
  for (const double back : {0.40, 0.48, 0.56, 0.32, 0.64, 0.24}) {
    for (const double side : {0.0, 0.1, -0.1, 0.2, -0.2, 0.3, -0.3}) {
      for (const double turn : {0.0, kPi / 4, -kPi / 4, kPi / 2, -kPi / 2}) {
        ++tried;
        // the structure's middle behind the feature, the site turned about it
        const Position2 mid = feature * Position2(-back - length_m / 2, side);
        const Pose2 site = Pose2(mid, feature.yaw() + turn) * Pose2(-length_m / 2, 0, 0);
        int unknown = 0;
        auto fits = [&](const Position2& q, bool stance) {
          const auto i = map.IndexAt(q);
          if (!i) {
            ++off_map;
            return false;
          }
          if (grid.At(i->x(), i->y()) == NavCell::kBlocked) {
            ++(stance ? blocked_stance : blocked_piece);
            return false;
          }
          unknown += grid.At(i->x(), i->y()) == NavCell::kUnknown ? 1 : 0;
          return true;
        };
        bool ok = fits(site * Position2(x_min - stance_m, 0), true);
        for (std::size_t k = 0; ok && k < slots.size(); ++k) {
          ok = fits(site * slots[k], false) &&
               fits(site * Position2(slots[k].x() - stance_m, 0), true);
        }
        if (!ok) continue;
        const double cost =
            unknown + 2.0 * std::abs(side) + std::abs(back - 0.40) + 0.5 * std::abs(turn);
        if (cost < best_cost) {
          best_cost = cost;
          best = site;
        }
      }
    }
  }
  if (!best && why) {
    *why = fmt::format(
        "no assembly site for {} behind the feature at {}: of {} candidate sites, every one puts "
        "a piece or a stance on a blocked cell ({} stances, {} pieces) or off the map ({})",
        name, feature.ToString(), tried, blocked_stance, blocked_piece, off_map);
  }
  return best;
}

}  // namespace rampart::planner
