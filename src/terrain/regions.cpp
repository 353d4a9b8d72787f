// Traversable regions (paper §III-A preprocessing). See regions.hpp for the definition of each
// step.
#include "rampart/terrain/regions.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>

#include "rampart/common/error.hpp"

namespace rampart::terrain {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

int CellsFor(double length_m, double resolution_m) {
  return static_cast<int>(std::floor(length_m / resolution_m + 0.5));
}

// Felzenszwalb & Huttenlocher's 1D squared distance transform of f (n finite values) into d.
void DistanceTransform1D(const std::vector<double>& f, int n, std::vector<double>& d,
                         std::vector<int>& v, std::vector<double>& z) {
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

// Squared distance (in cells²) from each cell to the nearest cell where obstacle[i] holds; the
// outside of the map counts as obstacle.
std::vector<double> SquaredDistanceToObstacle(const std::vector<bool>& obstacle, int nx, int ny) {
  // pad by one cell of obstacle on every side
  const int px = nx + 2, py = ny + 2;
  std::vector<double> g(static_cast<std::size_t>(px) * py, 0.0);
  // "no obstacle here": larger than any real squared distance yet small enough that the envelope
  // arithmetic stays exact in doubles; the padded border gives every row and column a real obstacle
  const double kFar = 2.0 * (double(px) * px + double(py) * py) + 1.0;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      g[static_cast<std::size_t>(iy + 1) * px + ix + 1] =
          obstacle[static_cast<std::size_t>(iy) * nx + ix] ? 0.0 : kFar;
    }
  }
  const int n = std::max(px, py);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < px; ++x) {  // columns
    for (int y = 0; y < py; ++y) f[y] = g[static_cast<std::size_t>(y) * px + x];
    DistanceTransform1D(f, py, d, v, z);
    for (int y = 0; y < py; ++y) g[static_cast<std::size_t>(y) * px + x] = d[y];
  }
  for (int y = 0; y < py; ++y) {  // rows
    for (int x = 0; x < px; ++x) f[x] = g[static_cast<std::size_t>(y) * px + x];
    DistanceTransform1D(f, px, d, v, z);
    for (int x = 0; x < px; ++x) g[static_cast<std::size_t>(y) * px + x] = d[x];
  }
  std::vector<double> out(static_cast<std::size_t>(nx) * ny);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      out[static_cast<std::size_t>(iy) * nx + ix] =
          g[static_cast<std::size_t>(iy + 1) * px + ix + 1];
    }
  }
  return out;
}

void RequireFinite(double v, const char* name, bool positive) {
  RAMPART_THROW_IF(!std::isfinite(v) || v < 0 || (positive && v == 0), SourceLocation{name},
                   "must be a finite {} number, got {}", positive ? "positive" : "non-negative", v);
}

}  // namespace

void RobotCapability::Validate() const {
  RequireFinite(max_step_m, "max_step_m", false);
  RequireFinite(max_slope_rad, "max_slope_rad", true);
  RAMPART_THROW_IF(max_slope_rad >= kPi / 2, SourceLocation{"max_slope_rad"},
                   "must be below 90 degrees, got {} rad", max_slope_rad);
  RequireFinite(footprint_radius_m, "footprint_radius_m", false);
  RequireFinite(min_region_area_m2, "min_region_area_m2", false);
  RequireFinite(smoothing_radius_m, "smoothing_radius_m", false);
  RequireFinite(max_link_distance_m, "max_link_distance_m", false);
}

std::int32_t RegionMap::RegionAt(const Position2& p) const {
  const int ix = static_cast<int>(std::floor((p.x() - origin_m.x()) / resolution_m));
  const int iy = static_cast<int>(std::floor((p.y() - origin_m.y()) / resolution_m));
  return RegionAt(ix, iy);
}

RegionMap SegmentRegions(const map::ElevationMap& m, const RobotCapability& cap) {
  cap.Validate();
  const int nx = m.size_x(), ny = m.size_y();
  const std::size_t n = m.num_cells();
  const double res = m.resolution();
  RegionMap out;
  out.size_x = nx;
  out.size_y = ny;
  out.resolution_m = res;
  out.origin_m = m.origin();
  out.capability = cap;
  out.cell_region.assign(n, kNoRegion);
  out.cell_class.assign(n, CellClass::kUnknown);
  if (n == 0) return out;
  const auto lin = [nx](int ix, int iy) { return static_cast<std::size_t>(iy) * nx + ix; };
  const std::span<const float> h = m.heights();

  // 1. smoothed heights from integral images of known sums and counts
  const int ks = CellsFor(cap.smoothing_radius_m, res);
  std::vector<double> sum((nx + 1) * static_cast<std::size_t>(ny + 1), 0.0);
  std::vector<double> cnt(sum.size(), 0.0);
  for (int iy = 0; iy < ny; ++iy) {
    double row_sum = 0, row_cnt = 0;
    for (int ix = 0; ix < nx; ++ix) {
      const float v = h[lin(ix, iy)];
      if (std::isfinite(v)) {
        row_sum += v;
        row_cnt += 1;
      }
      const std::size_t at = static_cast<std::size_t>(iy + 1) * (nx + 1) + ix + 1;
      sum[at] = sum[at - (nx + 1)] + row_sum;
      cnt[at] = cnt[at - (nx + 1)] + row_cnt;
    }
  }
  std::vector<double> s(n, std::numeric_limits<double>::quiet_NaN());
  for (int iy = 0; iy < ny; ++iy) {
    const int y0 = std::max(0, iy - ks), y1 = std::min(ny, iy + ks + 1);
    for (int ix = 0; ix < nx; ++ix) {
      const int x0 = std::max(0, ix - ks), x1 = std::min(nx, ix + ks + 1);
      const auto box = [&](const std::vector<double>& t) {
        return t[static_cast<std::size_t>(y1) * (nx + 1) + x1] -
               t[static_cast<std::size_t>(y0) * (nx + 1) + x1] -
               t[static_cast<std::size_t>(y1) * (nx + 1) + x0] +
               t[static_cast<std::size_t>(y0) * (nx + 1) + x0];
      };
      const double c = box(cnt);
      const double window = double(y1 - y0) * (x1 - x0);  // the part inside the map
      if (c > 0 && 2.0 * c >= window) s[lin(ix, iy)] = box(sum) / c;
    }
  }

  // 2.–4. slope over the footprint baseline and step to the 8 neighbours
  const int kb = std::max(1, CellsFor(cap.footprint_radius_m, res));
  const double tan_max = std::tan(cap.max_slope_rad);
  std::vector<bool> obstacle(n, true);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const std::size_t i = lin(ix, iy);
      const double c = s[i];
      if (std::isnan(c)) continue;  // stays kUnknown
      const int xa = std::max(0, ix - kb), xb = std::min(nx - 1, ix + kb);
      const int ya = std::max(0, iy - kb), yb = std::min(ny - 1, iy + kb);
      const double sxa = s[lin(xa, iy)], sxb = s[lin(xb, iy)];
      const double sya = s[lin(ix, ya)], syb = s[lin(ix, yb)];
      if (std::isnan(sxa) || std::isnan(sxb) || std::isnan(sya) || std::isnan(syb) || xa == xb ||
          ya == yb) {
        continue;  // too little data for a slope: unknown
      }
      const double gx = (sxb - sxa) / ((xb - xa) * res);
      const double gy = (syb - sya) / ((yb - ya) * res);
      if (gx * gx + gy * gy > tan_max * tan_max) {
        out.cell_class[i] = CellClass::kSteep;
        continue;
      }
      double step = 0;
      bool known = true;
      for (int dy = -1; dy <= 1 && known; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int jx = ix + dx, jy = iy + dy;
          if (jx < 0 || jy < 0 || jx >= nx || jy >= ny) continue;
          const double o = s[lin(jx, jy)];
          if (std::isnan(o)) {
            known = false;
            break;
          }
          step = std::max(step, std::abs(o - c));
        }
      }
      if (!known) continue;
      if (step > cap.max_step_m) {
        out.cell_class[i] = CellClass::kStep;
        continue;
      }
      out.cell_class[i] = CellClass::kEroded;  // traversable; step 5 decides whether it stays
      obstacle[i] = false;
    }
  }

  // 5. erosion by the footprint disc
  const std::vector<double> d2 = SquaredDistanceToObstacle(obstacle, nx, ny);
  const double r_cells = cap.footprint_radius_m / res;
  const double r2 = r_cells * r_cells;
  std::vector<bool> kept(n, false);
  for (std::size_t i = 0; i < n; ++i) kept[i] = !obstacle[i] && d2[i] > r2;

  // 6. 4-connected components, small ones dropped
  const double cell_area = res * res;
  std::vector<std::int32_t> component(n, kNoRegion);
  std::vector<std::vector<std::size_t>> members;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (!kept[start] || component[start] != kNoRegion) continue;
    const auto cid = static_cast<std::int32_t>(members.size());
    members.emplace_back();
    std::vector<std::size_t>& cells = members.back();
    component[start] = cid;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      cells.push_back(i);
      const int ix = static_cast<int>(i % nx), iy = static_cast<int>(i / nx);
      const int nbx[4] = {ix - 1, ix + 1, ix, ix};
      const int nby[4] = {iy, iy, iy - 1, iy + 1};
      for (int k = 0; k < 4; ++k) {
        if (nbx[k] < 0 || nby[k] < 0 || nbx[k] >= nx || nby[k] >= ny) continue;
        const std::size_t j = lin(nbx[k], nby[k]);
        if (kept[j] && component[j] == kNoRegion) {
          component[j] = cid;
          stack.push_back(j);
        }
      }
    }
  }
  std::vector<float> hs;
  for (std::vector<std::size_t>& cells : members) {
    if (double(cells.size()) * cell_area < cap.min_region_area_m2) {
      for (std::size_t i : cells) out.cell_class[i] = CellClass::kSmall;
      continue;
    }
    std::sort(cells.begin(), cells.end());
    Region r;
    r.id = static_cast<std::int32_t>(out.regions.size());
    r.cells = static_cast<std::int64_t>(cells.size());
    r.area_m2 = double(cells.size()) * cell_area;
    hs.clear();
    Position2 sum_c(0, 0);
    Position2 lo(kInf, kInf), hi(-kInf, -kInf);
    for (std::size_t i : cells) {
      out.cell_region[i] = r.id;
      out.cell_class[i] = CellClass::kTraversable;
      const float v = h[i];
      hs.push_back(std::isfinite(v) ? v : static_cast<float>(s[i]));
      const int ix = static_cast<int>(i % nx), iy = static_cast<int>(i / nx);
      const Position2 c = m.CellCenter({ix, iy});
      sum_c += c;
      lo = lo.cwiseMin(c - Position2(res / 2, res / 2));
      hi = hi.cwiseMax(c + Position2(res / 2, res / 2));
    }
    std::nth_element(hs.begin(), hs.begin() + hs.size() / 2, hs.end());
    r.height_m = hs[hs.size() / 2];
    r.centroid_m = sum_c / double(cells.size());
    r.min_m = lo;
    r.max_m = hi;
    out.regions.push_back(r);
  }

  // region adjacency: multi-source BFS through non-region cells, bounded by the link distance
  const int max_steps = static_cast<int>(std::floor(cap.max_link_distance_m / res + 1e-9));
  std::vector<std::int32_t> label(out.cell_region);
  std::vector<int> dist(n, -1);
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < n; ++i) {
    if (label[i] != kNoRegion) {
      dist[i] = 0;
      queue.push_back(i);
    }
  }
  std::map<std::pair<std::int32_t, std::int32_t>, int> best;
  while (!queue.empty()) {
    const std::size_t i = queue.front();
    queue.pop_front();
    const int ix = static_cast<int>(i % nx), iy = static_cast<int>(i / nx);
    const int nbx[4] = {ix - 1, ix + 1, ix, ix};
    const int nby[4] = {iy, iy, iy - 1, iy + 1};
    for (int k = 0; k < 4; ++k) {
      if (nbx[k] < 0 || nby[k] < 0 || nbx[k] >= nx || nby[k] >= ny) continue;
      const std::size_t j = lin(nbx[k], nby[k]);
      if (label[j] == kNoRegion) {
        if (dist[i] + 1 > max_steps) continue;
        label[j] = label[i];
        dist[j] = dist[i] + 1;
        queue.push_back(j);
      } else if (label[j] != label[i]) {
        const int steps = dist[i] + dist[j] + 1;
        if (steps > max_steps) continue;
        const auto key = std::minmax(label[i], label[j]);
        const auto it = best.find(key);
        if (it == best.end() || steps < it->second) best[key] = steps;
      }
    }
  }
  for (const auto& [key, steps] : best) {
    RegionLink l;
    l.first = key.first;
    l.second = key.second;
    l.distance_m = steps * res;
    l.step_m = out.regions[l.second].height_m - out.regions[l.first].height_m;
    out.links.push_back(l);
  }
  return out;
}

}  // namespace rampart::terrain
