// Sub-cell refinement of characterized features by fitting the step edges the template describes
// (refine.hpp states the algorithm, its bounds and its error model).
#include "rampart/characterize/refine.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>

namespace rampart::characterize {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxIterations = 4;
constexpr double kConvergedM = 1e-4;
constexpr double kConvergedRad = 0.01 * kPi / 180.0;

// A boundary between template columns a and b > a (body x = x_b, half-way between them) in the
// rows where they differ and every column between them is a constant ("don't care") function.
struct Boundary {
  int a = 0, b = 0;
  double x_b = 0;
  double half_range = 0;  // the scan lines' reach either side of x_b
  std::vector<int> rows;
};

std::vector<Boundary> Boundaries(const Template& t) {
  std::vector<Boundary> out;
  for (int j = 0; j < t.ny; ++j) {
    int prev = -1;
    for (int i = 0; i < t.nx; ++i) {
      if (t.cells[t.CellIndex({i, j})].type == LikelihoodType::kConstant) continue;
      if (prev >= 0 && t.symbols[t.CellIndex({prev, j})] != t.symbols[t.CellIndex({i, j})]) {
        auto it = std::find_if(out.begin(), out.end(),
                               [&](const Boundary& b) { return b.a == prev && b.b == i; });
        if (it == out.end()) {
          Boundary b;
          b.a = prev;
          b.b = i;
          b.x_b = 0.5 * (t.CellCenter({prev, 0}).x() + t.CellCenter({i, 0}).x());
          b.half_range = 0.5 * (i - prev + 1) * t.cell_m;
          out.push_back(b);
          it = out.end() - 1;
        }
        it->rows.push_back(j);
      }
      prev = i;
    }
  }
  return out;
}

// The height the refinement reads at @p p: unknown where the map cell under p is unknown (as the
// search reads it), else bilinear over the known cells around p.
double Sample(const map::ElevationMap& m, const Position2& p) {
  if (std::isnan(m.HeightNearest(p))) return kNaN;
  return m.HeightBilinear(p);
}

double Median(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + mid));
  return m;
}

struct Frame {
  Position2 centre;
  Position2 ex, ey;  // body x and y in the world
  Position2 operator()(double u, double v) const { return centre + u * ex + v * ey; }
};

Frame MakeFrame(const Position2& c, double yaw) {
  return {c, {std::cos(yaw), std::sin(yaw)}, {-std::sin(yaw), std::cos(yaw)}};
}

// Median known height over the reference cell's square, sampled every map cell; NaN if none.
double ReferenceHeight(const map::ElevationMap& m, const Template& t, const Frame& f) {
  const Position2 rc = t.CellCenter(t.reference);
  const int n = std::max(1, static_cast<int>(std::lround(t.cell_m / m.resolution())));
  std::vector<double> h;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double du = ((a + 0.5) / n - 0.5) * t.cell_m, dv = ((b + 0.5) / n - 0.5) * t.cell_m;
      const double s = Sample(m, f(rc.x() + du, rc.y() + dv));
      if (!std::isnan(s)) h.push_back(s);
    }
  }
  return h.empty() ? kNaN : Median(std::move(h));
}

// The edge point (body u) of one scan line at body v, or nothing.
std::optional<double> ScanLine(const map::ElevationMap& m, const Frame& f, const Likelihood& a,
                               const Likelihood& b, double href, double x_b, double v,
                               double half_range, double step) {
  const int n = 2 * static_cast<int>(std::ceil(half_range / step)) + 1;
  const double u0 = x_b - step * (n / 2);
  std::vector<double> h(n), d(n);
  for (int s = 0; s < n; ++s) {
    h[s] = Sample(m, f(u0 + s * step, v));
    d[s] = std::isnan(h[s]) ? a.LogUnknown() - b.LogUnknown()
                            : a.Log(h[s] - href) - b.Log(h[s] - href);
  }
  // the sign change + to - nearest x_b
  int c = -1;
  for (int s = 0; s + 1 < n; ++s) {
    if (d[s] > 0 && !(d[s + 1] > 0) &&
        (c < 0 || std::abs(s + 0.5 - n / 2) < std::abs(c + 0.5 - n / 2))) {
      c = s;
    }
  }
  if (c < 0) return std::nullopt;
  const auto at = [&](double s) { return u0 + s * step; };
  if (std::isnan(h[c]) || std::isnan(h[c + 1])) return at(c + 0.5);  // known | unknown
  std::vector<double> ha, hb;
  for (int s = 0; s <= c; ++s) {
    if (!std::isnan(h[s]) && d[s] > 0) ha.push_back(h[s]);
  }
  for (int s = c + 1; s < n; ++s) {
    if (!std::isnan(h[s]) && !(d[s] > 0)) hb.push_back(h[s]);
  }
  if (ha.empty() || hb.empty()) return at(c + 0.5);
  const double level = 0.5 * (Median(std::move(ha)) + Median(std::move(hb)));
  // the crossing of the mid-level nearest the sign change, both samples known
  double best = kNaN;
  for (int s = 0; s + 1 < n; ++s) {
    if (std::isnan(h[s]) || std::isnan(h[s + 1])) continue;
    const double e0 = h[s] - level, e1 = h[s + 1] - level;
    if (e0 == 0 || (e0 < 0) == (e1 < 0)) continue;
    const double cross = s + e0 / (e0 - e1);
    if (std::isnan(best) || std::abs(cross - c - 0.5) < std::abs(best - c - 0.5)) best = cross;
  }
  if (std::isnan(best) || std::abs(best - c - 0.5) > 4) return at(c + 0.5);
  return at(best);
}

struct Fit {
  bool ok = false;
  Position2 centre{0, 0};
  double yaw = 0;
  int points = 0;
  double rms = 0;
};

// One scan-and-fit pass from (centre, yaw); @p along is the discrete centre, whose position along
// the edge is kept.
Fit FitOnce(const map::ElevationMap& m, const Template& t, const std::vector<Boundary>& bounds,
            const Position2& centre, double yaw, const Position2& along) {
  Fit fit;
  const Frame f = MakeFrame(centre, yaw);
  const double href = ReferenceHeight(m, t, f);
  if (std::isnan(href)) return fit;
  const double res = m.resolution();
  const int lines = std::max(1, static_cast<int>(std::lround(t.cell_m / res)));
  std::vector<std::vector<Position2>> pts(bounds.size());
  for (std::size_t bi = 0; bi < bounds.size(); ++bi) {
    const Boundary& b = bounds[bi];
    int tried = 0, found = 0;  // lines inside the template
    // the rows of the boundary, and one row beyond each side of the template continuing its
    // outer rows (for the baseline; not counted in the lines required)
    std::vector<int> rows = b.rows;
    if (b.rows.front() == 0) rows.push_back(-1);
    if (b.rows.back() == t.ny - 1) rows.push_back(t.ny);
    for (int j : rows) {
      const int jc = std::clamp(j, 0, t.ny - 1);
      const Likelihood& la = t.cells[t.CellIndex({b.a, jc})];
      const Likelihood& lb = t.cells[t.CellIndex({b.b, jc})];
      const double vc = t.CellCenter({b.a, jc}).y() + (j - jc) * t.cell_m;
      for (int q = 0; q < lines; ++q) {
        const double v = vc + ((q + 0.5) / lines - 0.5) * t.cell_m;
        const bool inside = j == jc;
        tried += inside;
        const auto u = ScanLine(m, f, la, lb, href, b.x_b, v, b.half_range, 0.5 * res);
        if (u) pts[bi].push_back(f(*u, v));
        found += u && inside;
      }
    }
    if (found < std::max(3, tried / 2)) return fit;
  }
  // a common direction for all edges, twice: all points, then the inliers
  Position2 n = f.ex;
  for (int pass = 0; pass < 2; ++pass) {
    double sxx = 0, sxy = 0, syy = 0;
    for (const auto& p : pts) {
      Position2 mean(0, 0);
      for (const Position2& q : p) mean += q;
      mean /= static_cast<double>(p.size());
      for (const Position2& q : p) {
        const Position2 d = q - mean;
        sxx += d.x() * d.x();
        sxy += d.x() * d.y();
        syy += d.y() * d.y();
      }
    }
    const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);  // the line direction
    n = Position2(-std::sin(theta), std::cos(theta));
    if (n.dot(f.ex) < 0) n = -n;
    if (pass == 1) break;
    // drop the points far from their line
    for (auto& p : pts) {
      std::vector<double> r;
      double o = 0;
      for (const Position2& q : p) o += n.dot(q);
      o /= static_cast<double>(p.size());
      for (const Position2& q : p) r.push_back(std::abs(n.dot(q) - o));
      const double cut = std::max(1.5 * res, 3.0 * 1.4826 * Median(r));
      std::vector<Position2> kept;
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (r[i] <= cut) kept.push_back(p[i]);
      }
      if (kept.size() < 3) return fit;
      p = std::move(kept);
    }
  }
  // offsets of the fitted edges along n; the centre puts the template's edges on them
  double shift = 0, sq = 0;
  int count = 0;
  for (std::size_t bi = 0; bi < bounds.size(); ++bi) {
    double o = 0;
    for (const Position2& q : pts[bi]) o += n.dot(q);
    o /= static_cast<double>(pts[bi].size());
    shift += o - bounds[bi].x_b;
    for (const Position2& q : pts[bi]) sq += (n.dot(q) - o) * (n.dot(q) - o);
    count += static_cast<int>(pts[bi].size());
  }
  shift /= static_cast<double>(bounds.size());
  const Position2 d(-n.y(), n.x());
  fit.ok = true;
  fit.centre = shift * n + d.dot(along) * d;
  fit.yaw = std::atan2(n.y(), n.x());
  fit.points = count;
  fit.rms = std::sqrt(sq / count);
  return fit;
}

// log P with the search's sampling at a continuous pose: each template cell reads the map cell
// under its centre; an unknown reference gives -inf.
double LogLikelihoodAt(const map::ElevationMap& m, const Template& t, const Frame& f) {
  const Position2 rc = t.CellCenter(t.reference);
  const float href = m.HeightNearest(f(rc.x(), rc.y()));
  if (std::isnan(href)) return -std::numeric_limits<double>::infinity();
  double sum = 0;
  for (int j = 0; j < t.ny; ++j) {
    for (int i = 0; i < t.nx; ++i) {
      const Position2 c = t.CellCenter({i, j});
      const float h = m.HeightNearest(f(c.x(), c.y()));
      const Likelihood& l = t.cells[t.CellIndex({i, j})];
      sum += std::isnan(h) ? l.LogUnknown() : l.Log(double(h) - double(href));
    }
  }
  return sum;
}

std::int32_t RegionUnder(const map::ElevationMap& m, const terrain::RegionMap& r,
                         const Position2& p) {
  const map::Index i = m.UncheckedIndexAt(p);
  return r.RegionAt(i.x(), i.y());
}

}  // namespace

const char* ToString(RefineStatus s) {
  switch (s) {
    case RefineStatus::kNotRun:
      return "not-run";
    case RefineStatus::kOk:
      return "ok";
    case RefineStatus::kNoEdge:
      return "no-edge";
    case RefineStatus::kOutOfBounds:
      return "out-of-bounds";
    case RefineStatus::kRejected:
      return "rejected";
    case RefineStatus::kRegionsChanged:
      return "regions-changed";
  }
  return "?";
}

namespace {

// The fit iterated from the feature's discrete pose (steps 2-4 repeated), not yet judged.
Fit FitFeature(const map::ElevationMap& m, const Template& t, const std::vector<Boundary>& bounds,
               const Feature& feature) {
  const Position2 c0 = feature.pose.translation();
  Position2 c = c0;
  double yaw = feature.template_yaw_rad;
  Fit fit;
  for (int it = 0; it < kMaxIterations; ++it) {
    const Fit next = FitOnce(m, t, bounds, c, yaw, c0);
    if (!next.ok) break;
    fit = next;
    const bool converged = (fit.centre - c).norm() < kConvergedM &&
                           std::abs(AngleDifference(fit.yaw, yaw)) < kConvergedRad;
    c = fit.centre;
    yaw = fit.yaw;
    if (converged) break;
  }
  return fit;
}

RefinedPose Refine(const map::ElevationMap& m, const terrain::RegionMap& regions, const Template& t,
                   const Feature& feature, const SearchOptions& opt, Fit& fit) {
  RefinedPose out;
  out.pose = feature.pose;
  out.template_yaw_rad = feature.template_yaw_rad;
  out.log_likelihood = feature.log_likelihood;
  out.status = RefineStatus::kNoEdge;
  const std::vector<Boundary> bounds = Boundaries(t);
  fit = bounds.empty() ? Fit{} : FitFeature(m, t, bounds, feature);
  if (!fit.ok) return out;
  const Position2 c = fit.centre;
  const double yaw = fit.yaw;
  if ((c - feature.pose.translation()).norm() > opt.position_stride * m.resolution() ||
      std::abs(AngleDifference(yaw, feature.template_yaw_rad)) > 2.0 * kPi / opt.orientations) {
    out.status = RefineStatus::kOutOfBounds;
    return out;
  }
  const Frame f = MakeFrame(c, yaw);
  const double log_p = LogLikelihoodAt(m, t, f);
  if (!(log_p > t.size() * std::log(opt.alpha))) {
    out.status = RefineStatus::kRejected;
    return out;
  }
  const Position2 e1 = t.CellCenter(t.first_end), e2 = t.CellCenter(t.second_end);
  if (RegionUnder(m, regions, f(e1.x(), e1.y())) != feature.first_region ||
      RegionUnder(m, regions, f(e2.x(), e2.y())) != feature.second_region) {
    out.status = RefineStatus::kRegionsChanged;
    return out;
  }
  out.status = RefineStatus::kOk;
  out.pose = Pose2(c, yaw + t.EndsYaw());
  out.template_yaw_rad = WrapAngle(yaw);
  out.log_likelihood = log_p;
  out.edge_points = fit.points;
  out.edge_rms_m = fit.rms;
  return out;
}

// The group's refined representative: its best member first; when that one's fit lies beyond the
// bounds, the member nearest the fitted pose (in search steps and orientation steps) next, else
// the next best; at most kGroupTries members.
constexpr int kGroupTries = 6;

void RefineGroup(const map::ElevationMap& m, const terrain::RegionMap& regions,
                 std::span<const Template> templates, const SearchOptions& opt,
                 std::vector<Feature>& features, FeatureGroup& g) {
  const Template& t = templates[g.template_index];
  std::vector<bool> tried(g.members.size(), false);
  std::size_t pick = 0;
  const double step_m = opt.position_stride * m.resolution();
  const double step_rad = 2.0 * kPi / opt.orientations;
  for (int attempt = 0; attempt < kGroupTries; ++attempt) {
    tried[pick] = true;
    Feature& f = features[g.members[pick]];
    Fit fit;
    f.refined = Refine(m, regions, t, f, opt, fit);
    if (f.refined.ok()) {
      g.refined_member = g.members[pick];
      return;
    }
    std::optional<std::size_t> next;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < g.members.size(); ++i) {
      if (tried[i]) continue;
      if (!fit.ok) {  // no edge found from this member: the next best
        next = i;
        break;
      }
      const Feature& x = features[g.members[i]];
      const double d = (x.pose.translation() - fit.centre).norm() / step_m +
                       std::abs(AngleDifference(x.template_yaw_rad, fit.yaw)) / step_rad;
      if (d < best) {
        best = d;
        next = i;
      }
    }
    if (!next) return;
    pick = *next;
  }
}

template <typename F>
void Parallel(std::size_t n, int threads, const F& body) {
  const int n_threads = std::max(1, std::min(threads, static_cast<int>(n / 8 + 1)));
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) body(i);
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < n_threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
}

}  // namespace

RefinedPose RefineFeature(const map::ElevationMap& m, const terrain::RegionMap& regions,
                          const Template& t, const Feature& feature, const SearchOptions& opt) {
  Fit fit;
  return Refine(m, regions, t, feature, opt, fit);
}

void RefineFeatures(const map::ElevationMap& m, const terrain::RegionMap& regions,
                    std::span<const Template> templates, const SearchOptions& opt,
                    Characterization& result) {
  if (opt.refine == RefineMode::kOff) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Feature>& fs = result.features;
  if (opt.refine == RefineMode::kAll) {
    Parallel(fs.size(), opt.threads, [&](std::size_t i) {
      fs[i].refined = RefineFeature(m, regions, templates[fs[i].template_index], fs[i], opt);
    });
  }
  // each group writes only its own members
  Parallel(result.groups.size(), opt.threads,
           [&](std::size_t gi) { RefineGroup(m, regions, templates, opt, fs, result.groups[gi]); });
  result.stats.refined = static_cast<std::uint64_t>(
      std::count_if(fs.begin(), fs.end(), [](const Feature& f) { return f.refined.ok(); }));
  result.stats.refine_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace rampart::characterize
