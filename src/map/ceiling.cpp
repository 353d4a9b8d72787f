#include "rampart/map/ceiling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rampart::map {

void CeilingDetector::Add(double z_bottom_m, double z_top_m, double area_m2) {
  if (!(z_top_m > z_bottom_m) || !(area_m2 > 0)) return;
  // the voxel's footprint shared among the slices it spans, in proportion to its height in each
  const double per_m = area_m2 / (z_top_m - z_bottom_m);
  const double z_limit = kMaxCeilingSlice * kCeilingBin_m;
  z_bottom_m = std::max(z_bottom_m, -z_limit);
  z_top_m = std::min(z_top_m, z_limit);
  if (!(z_top_m > z_bottom_m)) return;
  const long first = static_cast<long>(std::floor(z_bottom_m / kCeilingBin_m));
  const long last = static_cast<long>(std::floor(z_top_m / kCeilingBin_m));
  const auto add = [&](long k) {
    const double lo = std::max(z_bottom_m, k * kCeilingBin_m);
    const double hi = std::min(z_top_m, (k + 1) * kCeilingBin_m);
    if (!(hi > lo)) return;
    area_[k] += per_m * (hi - lo);
    lowest_ = highest_ < lowest_ ? k : std::min(lowest_, k);
    highest_ = std::max(highest_, k);
  };
  add(first);
  if (last > first) add(last);
  if (last > first + 1) {
    // the slices in between, each filled over its whole height
    full_[first + 1] += per_m * kCeilingBin_m;
    full_[last] -= per_m * kCeilingBin_m;
    lowest_ = highest_ < lowest_ ? first + 1 : std::min(lowest_, first + 1);
    highest_ = std::max(highest_, last - 1);
  }
}

std::optional<Ceiling> CeilingDetector::Detect() const {
  if (highest_ < lowest_) return std::nullopt;
  const long lo = lowest_, hi = highest_;
  std::vector<double> a(static_cast<std::size_t>(hi - lo + 1), 0.0);
  for (const auto& [k, v] : area_) a[static_cast<std::size_t>(k - lo)] = v;
  auto next = full_.begin();
  double filling = 0;
  for (long k = lo; k <= hi; ++k) {
    for (; next != full_.end() && next->first <= k; ++next) filling += next->second;
    a[static_cast<std::size_t>(k - lo)] += filling;
  }
  double total = 0, peak = 0;
  for (const double v : a) {
    total += v;
    peak = std::max(peak, v);
  }
  const int n = static_cast<int>(a.size());
  int lowest = 0;
  while (lowest < n && a[lowest] < kFloorPeakFraction * peak) ++lowest;
  int floor_slice = lowest;
  for (int k = lowest; k < n && (k - lowest) * kCeilingBin_m <= 0.5 + 1e-9; ++k)
    if (a[k] > a[floor_slice]) floor_slice = k;
  int top = n - 1;
  while (top > floor_slice && a[top] < kCeilingPeakFraction * peak) --top;
  if ((top - floor_slice) * kCeilingBin_m < kMinCeilingHeight_m - 1e-9) return std::nullopt;
  // the walls' level: the median slice between half a metre over the floor and the candidate
  const int from = floor_slice + static_cast<int>(std::lround(0.5 / kCeilingBin_m));
  std::vector<double> between(a.begin() + std::min(from, top), a.begin() + top);
  double walls = 0;
  if (!between.empty()) {
    std::nth_element(between.begin(), between.begin() + between.size() / 2, between.end());
    walls = between[between.size() / 2];
  }
  if (a[top] < kCeilingOverWalls * walls) return std::nullopt;
  int bottom = top, upper = top;
  while (bottom - 1 > from && a[bottom - 1] >= 2 * walls) --bottom;
  while (upper + 1 < n && a[upper + 1] >= 2 * walls) ++upper;
  Ceiling c;
  c.bottom_m = (lo + bottom) * kCeilingBin_m;
  c.top_m = (lo + upper + 1) * kCeilingBin_m;
  c.floor_m = (lo + floor_slice + 0.5) * kCeilingBin_m;
  c.cut_m = std::min(c.bottom_m, c.floor_m + kIndoorCut_m);
  for (int k = bottom; k <= upper; ++k) c.area_m2 += a[k];
  c.area_fraction = total > 0 ? c.area_m2 / total : 0;
  return c;
}

}  // namespace rampart::map
