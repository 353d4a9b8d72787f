// The template search of paper §III-A: the reference loop and the fast search. Both follow the
// sampling semantics stated in search.hpp; everything they share lives here so that they cannot
// drift apart.
#include "rampart/characterize/search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <thread>
#include <tuple>

#include "rampart/characterize/refine.hpp"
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
  f.refined.pose = f.pose;
  f.refined.template_yaw_rad = f.template_yaw_rad;
  f.refined.log_likelihood = f.log_likelihood;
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

// Likelihood::LogUpperBound in one branch-free form, so the hot loop needs no switch:
//   bound(h) = min(0, s1 h + o1) + min(0, s2 h + o2) - g (h - c)² + k,
// and, for an unknown height, log of the unknown likelihood. Gaussian: g = 1/(2σ²); rising: s1 =
// 1/w; falling: s1 = -1/w; band: both; constant: k = log(value). The rounding differs from
// Likelihood::Log by far less than kPruneMargin.
struct Bound {
  double s1 = 0, o1 = 0, s2 = 0, o2 = 0, g = 0, c = 0, k = 0, unknown = 0;
  std::int64_t linear = 0;
  map::Index offset{0, 0};

  double operator()(double h) const {
    const double d = h - c;
    return std::min(0.0, s1 * h + o1) + std::min(0.0, s2 * h + o2) - g * d * d + k;
  }
};

// Bound in float for the vectorised pre-filter.
struct FloatBound {
  float s1, o1, s2, o2, g, c, k;
  std::int64_t linear;
};
constexpr int kPrefilter = 2;

FloatBound ToFloat(const Bound& b) {
  return {float(b.s1), float(b.o1), float(b.s2), float(b.o2),
          float(b.g),  float(b.c),  float(b.k),  b.linear};
}

// The pre-filter over @p n consecutive anchors: keep[x] = the reference is known and the float
// bound of the first two cells is not below @p cut. An unknown cell gives NaN, which is kept for
// the exact loop. Built for AVX2 too where the platform can pick an implementation at load time.
#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
void Prefilter(const float* ref, const float* c0, const float* c1, FloatBound b0, FloatBound b1, int n,
               float cut, std::uint8_t* keep) {
  for (int x = 0; x < n; ++x) {
    const float d0 = c0[x] - ref[x], d1 = c1[x] - ref[x];
    const float e0 = d0 - b0.c, e1 = d1 - b1.c;
    const float v0 = std::min(0.0f, b0.s1 * d0 + b0.o1) + std::min(0.0f, b0.s2 * d0 + b0.o2) -
                     b0.g * e0 * e0 + b0.k;
    const float v1 = std::min(0.0f, b1.s1 * d1 + b1.o1) + std::min(0.0f, b1.s2 * d1 + b1.o2) -
                     b1.g * e1 * e1 + b1.k;
    keep[x] = static_cast<std::uint8_t>((ref[x] == ref[x]) & !(v0 + v1 < cut));
  }
}

Bound MakeBound(const Likelihood& l) {
  Bound b;
  b.unknown = l.LogUnknown();
  switch (l.type) {
    case LikelihoodType::kGaussian:
      b.g = 0.5 / (l.w * l.w);
      b.c = l.a;
      break;
    case LikelihoodType::kRising:
      b.s1 = 1.0 / l.w;
      b.o1 = -l.a / l.w;
      break;
    case LikelihoodType::kFalling:
      b.s1 = -1.0 / l.w;
      b.o1 = l.a / l.w;
      break;
    case LikelihoodType::kBand:
      b.s1 = 1.0 / l.w;
      b.o1 = -l.a / l.w;
      b.s2 = -1.0 / l.w;
      b.o2 = l.b / l.w;
      break;
    case LikelihoodType::kConstant:
      b.k = l.Log(0.0);
      break;
  }
  return b;
}

// The order in which the fast search visits a template's cells: most selective first. Selectivity
// is judged on typical scenes where the two ends differ (the only poses the search evaluates): flat
// ground, and a step of height Δ half-way between the ends for Δ in ±{4, 8, 16, 24, 40, 75, 150}
// cm. Greedily, the next cell is the one whose bound removes most of the scenes not yet ruled out.
// Any order gives the same result (the bounds are exact upper bounds); this one makes the early
// exit come early.
std::vector<int> SelectiveOrder(const Template& t, double log_threshold) {
  const int M = t.size();
  const Position2 e1 = t.CellCenter(t.first_end), e2 = t.CellCenter(t.second_end);
  const Position2 axis = e2 - e1;
  std::vector<bool> far(M);
  for (int j = 0; j < t.ny; ++j) {
    for (int i = 0; i < t.nx; ++i) {
      far[j * t.nx + i] = (t.CellCenter({i, j}) - e1).dot(axis) > 0.5 * axis.squaredNorm();
    }
  }
  std::vector<double> steps = {0.0};
  for (double d : {0.04, 0.08, 0.16, 0.24, 0.40, 0.75, 1.5}) {
    steps.push_back(d);
    steps.push_back(-d);
  }
  const std::size_t S = steps.size();
  std::vector<double> acc(S, 0.0);
  std::vector<bool> used(M, false);
  std::vector<int> order;
  order.reserve(M);
  const auto bound = [&](int k, std::size_t s) {
    return t.cells[k].LogUpperBound(far[k] ? steps[s] : 0.0);
  };
  while (static_cast<int>(order.size()) < M) {
    int pick = -1;
    double best_gain = -1, best_flat = 0;
    for (int k = 0; k < M; ++k) {
      if (used[k]) continue;
      double gain = 0;
      for (std::size_t s = 0; s < S; ++s) {
        if (acc[s] >= log_threshold) gain += std::min(10.0, -bound(k, s));
      }
      const double flat = bound(k, 0);
      if (gain > best_gain + 1e-12 || (std::abs(gain - best_gain) <= 1e-12 && flat < best_flat)) {
        pick = k;
        best_gain = gain;
        best_flat = flat;
      }
    }
    used[pick] = true;
    order.push_back(pick);
    for (std::size_t s = 0; s < S; ++s) acc[s] += bound(pick, s);
  }
  return order;
}

void SearchOne(const map::ElevationMap& m, const terrain::RegionMap& regions,
               const std::vector<std::vector<Run>>& runs, const Template& t, int ti, int o,
               const SearchOptions& opt, Worker& w) {
  const Placement p = Place(m, t, o, opt.orientations);
  const int M = t.size();
  const double log_threshold = M * std::log(opt.alpha);
  const double prune_below = log_threshold - kPruneMargin;
  const int nx = m.size_x(), ny = m.size_y();
  const float* heights = m.heights().data();

  const std::vector<int> order = SelectiveOrder(t, log_threshold);
  std::vector<Bound> bounds(M);
  for (int r = 0; r < M; ++r) {
    bounds[r] = MakeBound(t.cells[order[r]]);
    bounds[r].linear = p.linear[order[r]];
    bounds[r].offset = p.offsets[order[r]];
  }
  const std::int64_t ref_linear = p.linear[t.CellIndex(t.reference)];
  std::vector<float> sample(M);

  // the exact score of a pose that survived the bounds, in storage order as the reference
  const auto score = [&](const map::Index& anchor, bool inside, std::int64_t base, float href) {
    for (int k = 0; k < M; ++k) {
      sample[k] = inside ? heights[base + p.linear[k]] : HeightOrUnknown(m, anchor + p.offsets[k]);
    }
    w.cells_evaluated += M;
    const double log_p = ExactLogLikelihood(t, sample.data(), href);
    if (!(log_p > log_threshold)) return;
    const std::int32_t r1 = regions.RegionAt(anchor.x() + p.end1.x(), anchor.y() + p.end1.y());
    const std::int32_t r2 = regions.RegionAt(anchor.x() + p.end2.x(), anchor.y() + p.end2.y());
    RAMPART_ASSERT(r1 != terrain::kNoRegion && r2 != terrain::kNoRegion && r1 != r2);
    w.features.push_back(MakeFeature(m, t, ti, p, anchor, log_p, r1, r2));
  };

  // an anchor near the border: every read checked
  const auto border = [&](int ax, int ay) {
    const map::Index anchor(ax, ay);
    const float href = HeightOrUnknown(m, anchor + p.ref);
    if (std::isnan(href)) return;
    ++w.poses_evaluated;
    double bound = 0;
    for (int r = 0; r < M; ++r) {
      const float h = HeightOrUnknown(m, anchor + bounds[r].offset);
      bound += std::isnan(h) ? bounds[r].unknown : bounds[r](double(h) - double(href));
      if (bound < prune_below) {
        w.cells_evaluated += r + 1;
        return;
      }
    }
    w.cells_evaluated += M;
    score(anchor, false, 0, href);
  };

  std::vector<Run> intervals;
  const int stride = opt.position_stride;
  const Bound* const bounds_end = bounds.data() + M;
  // the pre-filter: the first cells' bounds in float
  std::vector<FloatBound> prefilter;
  for (int r = 0; r < std::min(M, kPrefilter); ++r) prefilter.push_back(ToFloat(bounds[r]));
  while (static_cast<int>(prefilter.size()) < kPrefilter) {  // a one-cell template: a zero bound
    prefilter.push_back(FloatBound{0, 0, 0, 0, 0, 0, 0, prefilter.front().linear});
  }
  const double cut = prune_below - 1e-3 * (1.0 + std::abs(prune_below));
  const float prefilter_cut = static_cast<float>(cut);
  std::vector<std::uint8_t> keep(nx);
  for (int ay = 0; ay < ny; ay += stride) {
    CandidateIntervals(runs, nx, ny, ay, p.end1, p.end2, intervals);
    const bool rows_inside = ay + p.min_offset.y() >= 0 && ay + p.max_offset.y() < ny;
    // anchors whose whole footprint is inside the map
    const int in_lo = rows_inside ? -p.min_offset.x() : nx;
    const int in_hi = rows_inside ? nx - p.max_offset.x() : nx;
    for (const Run& iv : intervals) {
      int ax = (iv.x0 + stride - 1) / stride * stride;
      for (; ax < iv.x1 && ax < in_lo; ax += stride) border(ax, ay);
      const int hi = std::min(iv.x1, in_hi);
      std::uint64_t evaluated = 0, cells = 0;
      const std::int64_t row = static_cast<std::int64_t>(ay) * nx;
      // the exact bound loop for one interior anchor whose reference is known
      const auto interior = [&](int x, float href) {
        const std::int64_t base = row + x;
        const float* const at = heights + base;
        const double ref = href;
        double bound = 0;
        const Bound* b = bounds.data();
        for (; b != bounds_end; ++b) {
          const float h = at[b->linear];
          bound += std::isnan(h) ? b->unknown : (*b)(double(h) - ref);
          if (bound < prune_below) break;
        }
        if (b != bounds_end) {
          cells += (b - bounds.data()) + 1;
          return;
        }
        cells += M;
        score(map::Index(x, ay), true, base, href);
      };
      if (stride == 1 && hi > ax) {
        // a vectorisable pre-filter over the interval: the bound of the first kPrefilter cells in
        // float (with a margin far above float rounding); the scalar loop visits only the survivors
        const float* const ref_at = heights + row + ref_linear;
        Prefilter(ref_at + ax, heights + row + prefilter[0].linear + ax,
                  heights + row + prefilter[1].linear + ax, prefilter[0], prefilter[1], hi - ax,
                  prefilter_cut, keep.data() + ax);
        evaluated += hi - ax;  // every anchor of the interval was (partly) evaluated
        cells += static_cast<std::uint64_t>(hi - ax) * kPrefilter;
        int x = ax;
        while (x < hi) {
          if (x + 8 <= hi) {
            std::uint64_t word;
            std::memcpy(&word, keep.data() + x, 8);
            if (word == 0) {
              x += 8;
              continue;
            }
          }
          if (keep[x]) interior(x, ref_at[x]);
          ++x;
        }
        ax = hi;
      }
      for (; ax < hi; ax += stride) {
        const float href = heights[row + ax + ref_linear];
        if (std::isnan(href)) continue;
        ++evaluated;
        interior(ax, href);
      }
      w.poses_evaluated += evaluated;
      w.cells_evaluated += cells;
      for (; ax < iv.x1; ax += stride) border(ax, ay);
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
  RefineFeatures(m, regions, templates, opt, out);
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
  RefineFeatures(m, regions, templates, opt, out);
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
