// The template search of paper §III-A: the reference loop and the fast search. Both follow the
// sampling semantics stated in search.hpp; everything they share lives here so that they cannot
// drift apart.
#include "rampart/characterize/search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <thread>
#include <tuple>

#include "rampart/common/error.hpp"
#include "rampart/common/log.hpp"
#include "rampart/map/grid_sampler.hpp"

namespace rampart::characterize {

namespace {

using Clock = std::chrono::steady_clock;

// Margin below log α^M under which a bound prunes: far above the rounding of a sum of M terms in
// another order, far below any difference that matters.
constexpr double kPruneMargin = 1e-9;

// One template at one orientation: where each of its cells, its reference and its ends fall
// relative to the anchor cell.
struct Placement {
  int orientation = 0;
  double yaw = 0;
  std::vector<map::Index> offsets;
  std::vector<std::int64_t> linear;
  map::Index min_offset{0, 0}, max_offset{0, 0};
  map::Index ref{0, 0}, end1{0, 0}, end2{0, 0};
};

Placement Place(const map::ElevationMap& m, const Template& t, int o, int n_orient) {
  Placement p;
  p.orientation = o;
  p.yaw = 2.0 * kPi * o / n_orient;
  const map::RotatedGridSampler sampler(m, t.Grid(), p.yaw);
  p.offsets = sampler.offsets();
  p.linear = sampler.linear_offsets();
  p.min_offset = sampler.min_offset();
  p.max_offset = sampler.max_offset();
  p.ref = p.offsets[t.CellIndex(t.reference)];
  p.end1 = p.offsets[t.CellIndex(t.first_end)];
  p.end2 = p.offsets[t.CellIndex(t.second_end)];
  return p;
}

float HeightOrUnknown(const map::ElevationMap& m, const map::Index& c) {
  return m.IsInside(c) ? m.at(c) : map::kUnknown;
}

// log P of the heights @p h (k order) relative to @p href, in storage order: the one definition of
// the score both searches use.
double ExactLogLikelihood(const Template& t, const float* h, float href) {
  double sum = 0;
  for (int k = 0; k < t.size(); ++k) {
    const Likelihood& l = t.cells[k];
    sum += std::isnan(h[k]) ? l.LogUnknown() : l.Log(double(h[k]) - double(href));
  }
  return sum;
}

Feature MakeFeature(const map::ElevationMap& m, const Template& t, int ti, const Placement& p,
                    const map::Index& anchor, double log_p, std::int32_t r1, std::int32_t r2) {
  Feature f;
  f.template_index = ti;
  f.template_name = t.name;
  const Position2 c = m.CellCenter(anchor);
  f.pose = Pose2(c, p.yaw + t.EndsYaw());
  f.orientation = p.orientation;
  f.template_yaw_rad = WrapAngle(p.yaw);
  f.anchor = anchor;
  f.log_likelihood = log_p;
  f.score = std::exp(log_p / t.size());
  f.first_region = r1;
  f.second_region = r2;
  f.first_end_m = m.CellCenter(anchor + p.end1);
  f.second_end_m = m.CellCenter(anchor + p.end2);
  return f;
}

bool CanonicalLess(const Feature& a, const Feature& b) {
  if (a.template_index != b.template_index) return a.template_index < b.template_index;
  if (a.anchor.y() != b.anchor.y()) return a.anchor.y() < b.anchor.y();
  if (a.anchor.x() != b.anchor.x()) return a.anchor.x() < b.anchor.x();
  return a.orientation < b.orientation;
}

void Finish(Characterization& c) {
  std::sort(c.features.begin(), c.features.end(), CanonicalLess);
  std::map<std::tuple<int, std::int32_t, std::int32_t>, std::size_t> index;
  for (std::size_t i = 0; i < c.features.size(); ++i) {
    const Feature& f = c.features[i];
    const auto key = std::make_tuple(f.template_index, f.first_region, f.second_region);
    auto it = index.find(key);
    if (it == index.end()) {
      FeatureGroup g;
      g.template_index = f.template_index;
      g.template_name = f.template_name;
      g.first_region = f.first_region;
      g.second_region = f.second_region;
      it = index.emplace(key, c.groups.size()).first;
      c.groups.push_back(std::move(g));
    }
    c.groups[it->second].members.push_back(i);
  }
  for (FeatureGroup& g : c.groups) {
    std::stable_sort(g.members.begin(), g.members.end(), [&](std::size_t a, std::size_t b) {
      return c.features[a].score > c.features[b].score;
    });
    g.best_score = c.features[g.members.front()].score;
  }
  std::stable_sort(
      c.groups.begin(), c.groups.end(),
      [](const FeatureGroup& a, const FeatureGroup& b) { return a.best_score > b.best_score; });
}

// Common set-up of both searches; returns false (with a warning) when nothing can be found.
bool Prepare(const map::ElevationMap& m, const terrain::RegionMap& regions,
             std::span<const Template> templates, const SearchOptions& o, Characterization& out) {
  o.Validate();
  RAMPART_DEMAND(regions.size_x == m.size_x() && regions.size_y == m.size_y(),
                 "regions {}x{} for a map {}x{}", regions.size_x, regions.size_y, m.size_x(),
                 m.size_y());
  const std::uint64_t px = (m.size_x() + o.position_stride - 1) / o.position_stride;
  const std::uint64_t py = (m.size_y() + o.position_stride - 1) / o.position_stride;
  out.stats.poses_total = px * py * o.orientations * templates.size();
  out.stats.map_cells = m.num_cells();
  out.stats.templates = static_cast<int>(templates.size());
  out.stats.orientations = o.orientations;
  if (regions.regions.empty()) {
    spdlog::warn("characterize: the map has no traversable region, so no feature can link two");
    return false;
  }
  return !templates.empty();
}

// --- the fast search ----------------------------------------------------------------------------

// A run of equal region ids along one map row: cells [x0, x1).
struct Run {
  int x0, x1;
  std::int32_t id;
};

std::vector<std::vector<Run>> RegionRuns(const terrain::RegionMap& r) {
  std::vector<std::vector<Run>> rows(r.size_y);
  for (int iy = 0; iy < r.size_y; ++iy) {
    const std::int32_t* row = r.cell_region.data() + static_cast<std::size_t>(iy) * r.size_x;
    int ix = 0;
    while (ix < r.size_x) {
      const std::int32_t id = row[ix];
      int end = ix + 1;
      while (end < r.size_x && row[end] == id) ++end;
      if (id != terrain::kNoRegion) rows[iy].push_back({ix, end, id});
      ix = end;
    }
  }
  return rows;
}

// Anchor intervals [x0, x1) of anchor row @p ay whose two ends lie in two different regions.
void CandidateIntervals(const std::vector<std::vector<Run>>& runs, int nx, int ny, int ay,
                        const map::Index& e1, const map::Index& e2, std::vector<Run>& out) {
  out.clear();
  const int y1 = ay + e1.y(), y2 = ay + e2.y();
  if (y1 < 0 || y2 < 0 || y1 >= ny || y2 >= ny) return;
  const std::vector<Run>& a = runs[y1];
  const std::vector<Run>& b = runs[y2];
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const int a0 = a[i].x0 - e1.x(), a1 = a[i].x1 - e1.x();
    const int b0 = b[j].x0 - e2.x(), b1 = b[j].x1 - e2.x();
    const int lo = std::max({a0, b0, 0}), hi = std::min({a1, b1, nx});
    if (lo < hi && a[i].id != b[j].id) out.push_back({lo, hi, a[i].id});
    if (a1 < b1) {
      ++i;
    } else {
      ++j;
    }
  }
}

struct Worker {
  std::vector<Feature> features;
  std::uint64_t poses_evaluated = 0;
  std::uint64_t cells_evaluated = 0;
};

void SearchOne(const map::ElevationMap& m, const terrain::RegionMap& regions,
               const std::vector<std::vector<Run>>& runs, const Template& t, int ti, int o,
               const SearchOptions& opt, Worker& w) {
  const Placement p = Place(m, t, o, opt.orientations);
  const int M = t.size();
  const double log_threshold = M * std::log(opt.alpha);
  const double prune_below = log_threshold - kPruneMargin;
  const int nx = m.size_x(), ny = m.size_y();
  const float* heights = m.heights().data();

  // most selective cells first: those least likely on flat ground
  std::vector<int> order(M);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> flat(M);
  for (int k = 0; k < M; ++k) flat[k] = t.cells[k].LogUpperBound(0.0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return flat[a] < flat[b]; });
  std::vector<std::int64_t> ordered_linear(M);
  std::vector<map::Index> ordered_offsets(M);
  std::vector<const Likelihood*> ordered_cells(M);
  for (int r = 0; r < M; ++r) {
    ordered_linear[r] = p.linear[order[r]];
    ordered_offsets[r] = p.offsets[order[r]];
    ordered_cells[r] = &t.cells[order[r]];
  }
  const std::int64_t ref_linear = p.linear[t.CellIndex(t.reference)];

  std::vector<Run> intervals;
  std::vector<float> sample(M);
  const int stride = opt.position_stride;
  for (int ay = 0; ay < ny; ay += stride) {
    CandidateIntervals(runs, nx, ny, ay, p.end1, p.end2, intervals);
    const bool rows_inside = ay + p.min_offset.y() >= 0 && ay + p.max_offset.y() < ny;
    for (const Run& iv : intervals) {
      const int first = (iv.x0 + stride - 1) / stride * stride;
      for (int ax = first; ax < iv.x1; ax += stride) {
        const map::Index anchor(ax, ay);
        const bool inside = rows_inside && ax + p.min_offset.x() >= 0 && ax + p.max_offset.x() < nx;
        const std::int64_t base = static_cast<std::int64_t>(ay) * nx + ax;
        const float href = inside ? heights[base + ref_linear] : HeightOrUnknown(m, anchor + p.ref);
        if (std::isnan(href)) continue;
        ++w.poses_evaluated;
        // bound pass, most selective first
        double bound = 0;
        int r = 0;
        for (; r < M; ++r) {
          const float h = inside ? heights[base + ordered_linear[r]]
                                 : HeightOrUnknown(m, anchor + ordered_offsets[r]);
          const Likelihood& l = *ordered_cells[r];
          bound += std::isnan(h) ? l.LogUnknown() : l.LogUpperBound(double(h) - double(href));
          if (bound < prune_below) break;
        }
        w.cells_evaluated += std::min(r + 1, M);
        if (r < M) continue;
        // exact pass in storage order, as the reference
        for (int k = 0; k < M; ++k) {
          sample[k] =
              inside ? heights[base + p.linear[k]] : HeightOrUnknown(m, anchor + p.offsets[k]);
        }
        const double log_p = ExactLogLikelihood(t, sample.data(), href);
        w.cells_evaluated += M;
        if (!(log_p > log_threshold)) continue;
        const std::int32_t r1 = regions.RegionAt(ax + p.end1.x(), ay + p.end1.y());
        const std::int32_t r2 = regions.RegionAt(ax + p.end2.x(), ay + p.end2.y());
        RAMPART_ASSERT(r1 != terrain::kNoRegion && r2 != terrain::kNoRegion && r1 != r2);
        w.features.push_back(MakeFeature(m, t, ti, p, anchor, log_p, r1, r2));
      }
    }
  }
}

}  // namespace

void SearchOptions::Validate() const {
  RAMPART_THROW_IF(!(alpha > 0 && alpha < 1), SourceLocation{"--alpha"},
                   "alpha must be in (0, 1), got {}", alpha);
  RAMPART_THROW_IF(orientations < 1 || orientations > 3600, SourceLocation{"--orientations"},
                   "must be in 1..3600, got {}", orientations);
  RAMPART_THROW_IF(position_stride < 1, SourceLocation{"--stride"}, "must be >= 1, got {}",
                   position_stride);
  RAMPART_THROW_IF(threads < 1 || threads > 256, SourceLocation{"--threads"},
                   "must be in 1..256, got {}", threads);
}

Characterization CharacterizeReference(const map::ElevationMap& m,
                                       const terrain::RegionMap& regions,
                                       std::span<const Template> templates,
                                       const SearchOptions& opt) {
  const auto t0 = Clock::now();
  Characterization out;
  out.stats.threads = 1;
  if (!Prepare(m, regions, templates, opt, out)) return out;
  Progress progress("characterize (reference)", templates.size() * m.size_y());
  std::uint64_t rows_done = 0;
  for (std::size_t ti = 0; ti < templates.size(); ++ti) {
    const Template& t = templates[ti];
    const int M = t.size();
    const double log_threshold = M * std::log(opt.alpha);
    std::vector<Placement> placements;
    std::vector<map::RotatedGridSampler> samplers;
    for (int o = 0; o < opt.orientations; ++o) {
      placements.push_back(Place(m, t, o, opt.orientations));
      samplers.emplace_back(m, t.Grid(), placements.back().yaw);
    }
    std::vector<float> h(M);
    for (int iy = 0; iy < m.size_y(); iy += opt.position_stride) {
      for (int ix = 0; ix < m.size_x(); ix += opt.position_stride) {
        const map::Index anchor(ix, iy);
        for (int o = 0; o < opt.orientations; ++o) {
          const Placement& p = placements[o];
          // the template: sample the grid under the pose, P = ∏ l_i(h_i) (eq. 2), P > α^M
          samplers[o].SampleAtCell(anchor, h);
          const float href = h[t.CellIndex(t.reference)];
          ++out.stats.poses_evaluated;
          if (std::isnan(href)) continue;
          const double log_p = ExactLogLikelihood(t, h.data(), href);
          out.stats.cells_evaluated += M;
          if (!(log_p > log_threshold)) continue;
          // the ends must lie in two different traversable regions
          const map::Index e1 = anchor + p.end1, e2 = anchor + p.end2;
          const std::int32_t r1 = regions.RegionAt(e1.x(), e1.y());
          const std::int32_t r2 = regions.RegionAt(e2.x(), e2.y());
          if (r1 == terrain::kNoRegion || r2 == terrain::kNoRegion || r1 == r2) continue;
          out.features.push_back(MakeFeature(m, t, static_cast<int>(ti), p, anchor, log_p, r1, r2));
        }
      }
      rows_done += opt.position_stride;
      progress.Update(rows_done);
    }
  }
  progress.Finish();
  Finish(out);
  out.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

Characterization Characterize(const map::ElevationMap& m, const terrain::RegionMap& regions,
                              std::span<const Template> templates, const SearchOptions& opt) {
  const auto t0 = Clock::now();
  Characterization out;
  out.stats.threads = opt.threads;
  if (!Prepare(m, regions, templates, opt, out)) return out;
  const std::vector<std::vector<Run>> runs = RegionRuns(regions);

  // one work item per (template, orientation), handed out to the threads in order
  const int items = static_cast<int>(templates.size()) * opt.orientations;
  const int n_threads = std::min(opt.threads, items);
  out.stats.threads = n_threads;
  std::vector<Worker> workers(n_threads);
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  const auto work = [&](Worker& w) {
    for (int item = next++; item < items; item = next++) {
      const int ti = item / opt.orientations, o = item % opt.orientations;
      SearchOne(m, regions, runs, templates[ti], ti, o, opt, w);
      ++done;
    }
  };
  {
    Progress progress("characterize", items);
    std::vector<std::thread> threads;
    for (int i = 1; i < n_threads; ++i) threads.emplace_back(work, std::ref(workers[i]));
    work(workers[0]);
    for (std::thread& th : threads) th.join();
    progress.Update(done);
    progress.Finish();
  }
  for (Worker& w : workers) {
    out.stats.poses_evaluated += w.poses_evaluated;
    out.stats.cells_evaluated += w.cells_evaluated;
    out.features.insert(out.features.end(), std::make_move_iterator(w.features.begin()),
                        std::make_move_iterator(w.features.end()));
  }
  Finish(out);
  out.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

std::vector<Position2> FeatureCellCenters(const Template& t, const Feature& f) {
  const Pose2 body(f.pose.translation(), f.template_yaw_rad);
  const map::SampleGrid g = t.Grid();
  std::vector<Position2> out;
  out.reserve(t.size());
  for (int j = 0; j < t.ny; ++j) {
    for (int i = 0; i < t.nx; ++i) out.push_back(body * g.CellCenter(i, j));
  }
  return out;
}

}  // namespace rampart::characterize
