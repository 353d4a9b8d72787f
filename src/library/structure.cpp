// The structure library and the ramp and bridge generators (paper §III-B, §III-C). See
// structure.hpp.
#include "rampart/library/structure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "rampart/common/data_dir.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/text.hpp"
#include "rampart/common/units.hpp"
#include "rampart/common/yaml.hpp"

#ifndef RAMPART_SOURCE_STRUCTURE_DIR
#define RAMPART_SOURCE_STRUCTURE_DIR ""
#endif
#ifndef RAMPART_INSTALLED_STRUCTURE_DIR
#define RAMPART_INSTALLED_STRUCTURE_DIR ""
#endif

namespace rampart::library {

using synth::CompareOp;
using synth::Formula;
using synth::IntExpr;
using synth::Player;
using synth::Section;

namespace {
constexpr double kEps = 1e-6;
std::string Num(double v) { return fmt::format("{:g}", v); }
std::string Mm(double m) { return fmt::format("{}mm", static_cast<long>(std::lround(m * 1000))); }
// The ledge and gap templates' cells (as the shipped ones, data/templates).
constexpr double kLedgeCell_m = 0.05;
constexpr double kGapCell_m = 0.04;
// How far past the far end of the structure the traverse drives (the cluster's length).
constexpr double kTraverseMargin_m = 0.10;
}  // namespace

const char* PieceKindName(PieceKind kind) { return kind == PieceKind::kBlock ? "block" : "wedge"; }
const char* StructureKindName(StructureKind kind) {
  return kind == StructureKind::kRamp ? "ramp" : "bridge";
}

bool Materials::Enough(const BillOfMaterials& bill) const {
  return (blocks < 0 || bill.blocks <= blocks) && (wedges < 0 || bill.wedges <= wedges);
}

BillOfMaterials Structure::Bill() const {
  BillOfMaterials b;
  for (const Piece& p : pieces) {
    if (p.kind == PieceKind::kBlock) {
      ++b.blocks;
      b.mass_kg += geometry.block_mass_kg;
    } else {
      ++b.wedges;
      b.mass_kg += geometry.wedge_mass_kg;
    }
  }
  return b;
}

std::vector<int> Structure::AssemblyOrder() const {
  std::vector<int> order(pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const auto level = [&](int i) {
    return std::lround(pieces[static_cast<std::size_t>(i)].z_m / geometry.block_side_m);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (level(a) != level(b)) return level(a) < level(b);
    return pieces[static_cast<std::size_t>(a)].x_m > pieces[static_cast<std::size_t>(b)].x_m + kEps;
  });
  return order;
}

std::vector<AssemblyStep> Structure::Steps() const {
  std::vector<AssemblyStep> steps;
  for (const int i : AssemblyOrder()) {
    const bool block = pieces[static_cast<std::size_t>(i)].kind == PieceKind::kBlock;
    steps.push_back({block ? "pickUpBlock" : "pickUpWedge", i});
    steps.push_back({block ? "placeBlock" : "placeWedge", i});
  }
  return steps;
}

synth::Specification Structure::AssemblyPlan() const {
  const std::vector<AssemblyStep> steps = Steps();
  const int n = static_cast<int>(steps.size());
  synth::Specification spec;
  const SourceLocation where{"assembly plan of " + name};
  const int done = spec.AddBoolean("done", Player::kEnvironment, where);
  const int step = spec.AddInteger("step", Player::kSystem, 0, n, where);
  std::vector<std::string> actions;
  for (const auto& s : steps) {
    if (std::find(actions.begin(), actions.end(), s.action) == actions.end())
      actions.push_back(s.action);
  }
  std::map<std::string, int> var;
  for (const auto& a : actions) var[a] = spec.AddBoolean(a, Player::kSystem, where);
  const int complete = spec.AddBoolean("complete", Player::kSystem, where);

  auto at = [&](int s, bool primed) {
    return Formula::Compare(CompareOp::kEq, IntExpr::Var(step, primed), IntExpr::Const(s));
  };
  auto action_is = [&](const std::string& a, bool primed) {
    std::optional<Formula> f;
    for (int s = 0; s < n; ++s) {
      if (steps[static_cast<std::size_t>(s)].action != a) continue;
      f = f ? Formula::Or(*f, at(s, primed)) : at(s, primed);
    }
    return f ? *f : Formula::False();
  };
  spec.Add(Section::kEnvInit, Formula::Not(Formula::Var(done)), where, "nothing is done yet");
  spec.Add(Section::kSysInit, at(0, false), where, "start at the first step");
  for (const auto& a : actions) {
    spec.Add(Section::kSysInit, Formula::Iff(Formula::Var(var[a]), action_is(a, false)), where,
             a + " exactly at its steps");
    spec.Add(Section::kSysTrans, Formula::Iff(Formula::Var(var[a], true), action_is(a, true)),
             where, a + " exactly at its steps");
  }
  spec.Add(Section::kSysInit, Formula::Iff(Formula::Var(complete), at(n, false)), where,
           "complete after the last step");
  spec.Add(Section::kSysTrans, Formula::Iff(Formula::Var(complete, true), at(n, true)), where,
           "complete after the last step");
  for (int s = 0; s < n; ++s) {
    const std::string& a = steps[static_cast<std::size_t>(s)].action;
    spec.Add(
        Section::kSysTrans,
        Formula::Implies(Formula::And(at(s, false), Formula::Var(done, true)), at(s + 1, true)),
        where,
        fmt::format("step {} ({} piece {}) done: go on", s, a,
                    steps[static_cast<std::size_t>(s)].piece));
    spec.Add(Section::kSysTrans,
             Formula::Implies(Formula::And(at(s, false), Formula::Not(Formula::Var(done, true))),
                              at(s, true)),
             where, fmt::format("step {} not done: keep at it", s));
  }
  spec.Add(Section::kSysTrans, Formula::Implies(at(n, false), at(n, true)), where, "stay complete");
  spec.Add(Section::kEnvLiveness, Formula::Var(done), where,
           "every construction action eventually finishes");
  spec.Add(Section::kSysLiveness, Formula::Var(complete), where, "the structure is built");
  spec.Validate();
  return spec;
}

std::string Structure::Describe() const {
  const BillOfMaterials b = Bill();
  std::string s = fmt::format("{} '{}' ({})\n", StructureKindName(kind), name, source);
  if (!description.empty()) s += "  " + description + "\n";
  s += fmt::format("  for: a {} of {} m (template '{}', kind {})\n",
                   kind == StructureKind::kRamp ? "ledge" : "gap", Num(target_m), feature.name,
                   feature.kind);
  s += fmt::format("  bill of materials: {} block(s), {} wedge(s), {:.3f} kg\n", b.blocks, b.wedges,
                   b.mass_kg);
  s += fmt::format("  geometry: {:.3f} m long, {:.3f} m wide, {:.3f} m high, incline {:.0f}°",
                   length_m, width_m, height_m, RadToDeg(incline_rad));
  if (kind == StructureKind::kBridge)
    s += fmt::format("; spans gaps up to {:.3f} m with {:.3f} m of support on each side", span_m,
                     support_m);
  s += "\n  pieces (bottom-face centre in the structure frame):\n";
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Piece& p = pieces[i];
    s += fmt::format("    {:>2}. {} at ({:.3f}, {:.3f}, {:.3f}) m, yaw {:.0f}°\n", i + 1,
                     PieceKindName(p.kind), p.x_m, p.y_m, p.z_m, RadToDeg(p.yaw_rad));
  }
  s += fmt::format(
      "  placement: structure origin at ({:.3f}, {:.3f}) m in the feature frame; approach from "
      "({:.3f}, {:.3f}) m; then {} for {:.3f} m\n",
      placement.structure_in_feature.x(), placement.structure_in_feature.y(),
      placement.approach_in_feature.x(), placement.approach_in_feature.y(),
      placement.traverse_action, placement.traverse_distance_m);
  s += fmt::format("  assembly plan: {} construction steps (", Steps().size());
  bool first = true;
  for (const auto& st : Steps()) {
    s += fmt::format("{}{} {}", first ? "" : ", ", st.action, st.piece + 1);
    first = false;
  }
  s += ")\n";
  return s;
}

// --- geometry and physics
// -------------------------------------------------------------------------

namespace {

struct Box {
  double x0, x1, y0, y1, z0, z1;
};

// Half-length along the piece's own x, half-width, height.
void Extent(const Piece& p, const PieceGeometry& g, double* hx, double* hy, double* h) {
  if (p.kind == PieceKind::kBlock) {
    *hx = *hy = g.block_side_m / 2;
    *h = g.block_side_m;
  } else {
    *hx = g.wedge_run_m / 2;
    *hy = g.wedge_width_m / 2;
    *h = g.wedge_rise_m;
  }
}

bool AxisAligned(double yaw) {
  const double q = yaw / (kPi / 2);
  return std::abs(q - std::round(q)) < 1e-6;
}

Box BoxOf(const Piece& p, const PieceGeometry& g) {
  double hx, hy, h;
  Extent(p, g, &hx, &hy, &h);
  if (std::abs(std::sin(p.yaw_rad)) > 0.5) std::swap(hx, hy);
  return {p.x_m - hx, p.x_m + hx, p.y_m - hy, p.y_m + hy, p.z_m, p.z_m + h};
}

// Unit normals (in the structure frame) of the faces that carry magnets.
std::vector<Position2> MagnetNormals(const Piece& p) {
  const Position2 axis(std::round(std::cos(p.yaw_rad)), std::round(std::sin(p.yaw_rad)));
  if (p.kind == PieceKind::kBlock) return {axis, -axis};
  return {axis};
}

std::string PieceName(const Structure& s, int i) {
  const Piece& p = s.pieces[static_cast<std::size_t>(i)];
  return fmt::format("piece {} ({})", i + 1, PieceKindName(p.kind));
}

}  // namespace

namespace internal {

// Why piece @p i cannot be placed after pieces [0, i) of @p s; empty if it can.
std::string PlacementProblem(const Structure& s, int i, const std::vector<int>& before) {
  const PieceGeometry& g = s.geometry;
  const Piece& p = s.pieces[static_cast<std::size_t>(i)];
  if (!AxisAligned(p.yaw_rad))
    return fmt::format("{}: yaw {:.1f}° is not a multiple of 90°", PieceName(s, i),
                       RadToDeg(p.yaw_rad));
  const Box b = BoxOf(p, g);
  bool supported = std::abs(p.z_m) < kEps;
  if (p.z_m < -kEps)
    return fmt::format("{}: below the ground (z = {} m)", PieceName(s, i), Num(p.z_m));
  bool joined = before.empty();
  for (const int j : before) {
    const Piece& q = s.pieces[static_cast<std::size_t>(j)];
    const Box c = BoxOf(q, g);
    const double ox = std::min(b.x1, c.x1) - std::max(b.x0, c.x0);
    const double oy = std::min(b.y1, c.y1) - std::max(b.y0, c.y0);
    const double oz = std::min(b.z1, c.z1) - std::max(b.z0, c.z0);
    if (ox > kEps && oy > kEps && oz > kEps)
      return fmt::format("{} overlaps {}", PieceName(s, i), PieceName(s, j));
    // stacked on a block: same footprint, its top at our bottom
    if (q.kind == PieceKind::kBlock && std::abs(c.z1 - b.z0) < kEps && b.x0 > c.x0 - kEps &&
        b.x1 < c.x1 + kEps && b.y0 > c.y0 - kEps && b.y1 < c.y1 + kEps) {
      supported = true;
      joined = true;
    }
    // side by side at the same level, touching, magnet faces facing each other
    if (std::abs(b.z0 - c.z0) < kEps && std::abs(b.y0 - c.y0) < kEps &&
        std::abs(b.y1 - c.y1) < kEps &&
        (std::abs(b.x1 - c.x0) < kEps || std::abs(c.x1 - b.x0) < kEps)) {
      const Position2 d(std::abs(b.x1 - c.x0) < kEps ? 1.0 : -1.0, 0.0);  // from p towards q
      bool mine = false, theirs = false;
      for (const auto& n : MagnetNormals(p)) mine |= (n - d).norm() < kEps;
      for (const auto& n : MagnetNormals(q)) theirs |= (n + d).norm() < kEps;
      if (mine && theirs) joined = true;
    }
  }
  if (!supported)
    return fmt::format(
        "{} at z = {:.3f} m rests on nothing (a piece needs the ground or a block "
        "that goes down before it beneath it)",
        PieceName(s, i), p.z_m);
  if (!joined)
    return fmt::format(
        "{} joins no piece that goes down before it (magnet faces must touch, or it must "
        "stand on a block)",
        PieceName(s, i));
  return "";
}

}  // namespace internal

namespace {

void Summarize(Structure* s) {
  const PieceGeometry& g = s->geometry;
  if (s->pieces.empty()) return;
  Box all = BoxOf(s->pieces[0], g);
  bool wedge = false;
  for (const Piece& p : s->pieces) {
    const Box b = BoxOf(p, g);
    all = {std::min(all.x0, b.x0), std::max(all.x1, b.x1), std::min(all.y0, b.y0),
           std::max(all.y1, b.y1), std::min(all.z0, b.z0), std::max(all.z1, b.z1)};
    wedge |= p.kind == PieceKind::kWedge;
  }
  s->length_m = all.x1 - all.x0;
  s->width_m = all.y1 - all.y0;
  s->height_m = all.z1;
  s->incline_rad = wedge ? std::atan2(g.wedge_rise_m, g.wedge_run_m) : 0.0;
  Placement& pl = s->placement;
  if (s->kind == StructureKind::kRamp) {
    // the ramp's top end against the ledge's edge (the feature frame's origin)
    pl.structure_in_feature = Pose2(-all.x1, 0, 0);
    pl.traverse_action = "climbRamp";
  } else {
    // centred over the gap
    pl.structure_in_feature = Pose2(-(all.x0 + all.x1) / 2, 0, 0);
    pl.traverse_action = "crossBridge";
  }
  pl.traverse_distance_m = all.x1 + kTraverseMargin_m;
}

// The widest gap a gap template accepts: one cell more than its gap cells (the cells of the
// reference row whose symbol differs from the reference's).
double TemplateSpan(const characterize::Template& t) {
  const char ref = t.symbols[static_cast<std::size_t>(t.CellIndex(t.reference))];
  int gap = 0;
  for (int i = 0; i < t.nx; ++i) {
    if (t.symbols[static_cast<std::size_t>(t.reference.y() * t.nx + i)] != ref) ++gap;
  }
  return (gap + 1) * t.cell_m;
}

void CheckShape(const PieceGeometry& g, const DesignOptions& o, const SourceLocation& where) {
  const double incline = std::atan2(g.wedge_rise_m, g.wedge_run_m);
  RAMPART_THROW_IF(incline > o.max_incline_rad + 1e-9, where,
                   "wedges rising {} m over {} m make a {:.1f}° incline: no cluster drives up an "
                   "incline steeper than {:.0f}° (paper §III-B)",
                   Num(g.wedge_rise_m), Num(g.wedge_run_m), RadToDeg(incline),
                   RadToDeg(o.max_incline_rad));
  RAMPART_THROW_IF(std::abs(g.wedge_rise_m - g.block_side_m) > kEps ||
                       std::abs(g.wedge_run_m - g.block_side_m) > kEps ||
                       std::abs(g.wedge_width_m - g.block_side_m) > kEps,
                   where,
                   "the generator stacks wedges on blocks: it needs wedges whose rise, run and "
                   "width equal the block's side ({} m), got {} x {} x {} m",
                   Num(g.block_side_m), Num(g.wedge_rise_m), Num(g.wedge_run_m),
                   Num(g.wedge_width_m));
}

void CheckMaterials(const Structure& s, const Materials& m, const SourceLocation& where) {
  const BillOfMaterials b = s.Bill();
  if (m.Enough(b)) return;
  std::string avail;
  if (m.blocks >= 0 && b.blocks > m.blocks) avail += fmt::format("{} block(s)", m.blocks);
  if (m.wedges >= 0 && b.wedges > m.wedges)
    avail += fmt::format("{}{} wedge(s)", avail.empty() ? "" : " and ", m.wedges);
  RAMPART_THROW(where, "a {} for {} m needs {} block(s) and {} wedge(s); only {} available",
                StructureKindName(s.kind), Num(s.target_m), b.blocks, b.wedges, avail);
}

std::string Band(double lo, double hi) {
  return fmt::format("{{type: band, low_m: {}, high_m: {}, width_m: 0.003}}", Num(lo), Num(hi));
}

characterize::Template LedgeTemplate(const std::string& name, const std::string& structure,
                                     double top_lo, double top_hi, double ramp_length_m) {
  const int half = std::max(4, static_cast<int>(std::ceil(ramp_length_m / kLedgeCell_m - 1e-9)));
  const std::string row = std::string(static_cast<std::size_t>(half), 'F') +
                          std::string(static_cast<std::size_t>(half), 'T');
  const std::string yaml = fmt::format(
      "name: {}\nkind: ledge\nstructure: {}\ndescription: \"ledge {:.0f}-{:.0f} mm high "
      "(generated)\"\ncell_size_m: {}\nunknown_likelihood: 0.7\nfunctions:\n  F: {}\n  T: {}\n"
      "grid:\n  - {}\n  - {}\n  - {}\nreference: [0, 1]\nends: [[0, 1], [{}, 1]]\n",
      name, structure, top_lo * 1000, top_hi * 1000, Num(kLedgeCell_m), Band(-0.03, 0.03),
      Band(top_lo, top_hi), row, row, row, 2 * half - 1);
  return characterize::ParseTemplate(yaml, "generated " + name);
}

characterize::Template GapTemplate(const std::string& name, const std::string& structure,
                                   int gap_cells) {
  const std::string row = "SSSS" + std::string(static_cast<std::size_t>(gap_cells), 'G') + "SSSS";
  const std::string yaml = fmt::format(
      "name: {}\nkind: gap\nstructure: {}\ndescription: \"gap {:.0f}-{:.0f} mm wide (generated)\"\n"
      "cell_size_m: {}\nunknown_likelihood: 0.7\nfunctions:\n  S: {}\n"
      "  G: {{type: falling, center_m: -0.08, width_m: 0.01, unknown: 0.9}}\n"
      "grid:\n  - {}\n  - {}\n  - {}\nreference: [0, 1]\nends: [[0, 1], [{}, 1]]\n",
      name, structure, (gap_cells - 1) * kGapCell_m * 1000, (gap_cells + 1) * kGapCell_m * 1000,
      Num(kGapCell_m), Band(-0.03, 0.03), row, row, row, gap_cells + 7);
  return characterize::ParseTemplate(yaml, "generated " + name);
}

void RequireBuildable(const Structure& s, const DesignOptions& o) {
  const auto problems = CheckStructure(s, o);
  RAMPART_DEMAND(problems.empty(), "generated {} is not buildable: {}", s.name, problems.front());
}

}  // namespace

std::vector<std::string> CheckStructure(const Structure& s, const DesignOptions& o) {
  std::vector<std::string> problems;
  if (s.pieces.empty()) problems.push_back(fmt::format("{} has no pieces", s.name));
  std::vector<int> before;
  for (const int i : s.AssemblyOrder()) {
    const std::string p = internal::PlacementProblem(s, i, before);
    if (!p.empty()) problems.push_back(p);
    before.push_back(i);
  }
  if (s.incline_rad > o.max_incline_rad + 1e-9)
    problems.push_back(
        fmt::format("{}: a {:.1f}° incline is steeper than the {:.0f}° a cluster "
                    "drives up (paper §III-B)",
                    s.name, RadToDeg(s.incline_rad), RadToDeg(o.max_incline_rad)));
  if (s.kind == StructureKind::kBridge) {
    if (s.length_m > o.max_bridge_length_m + 1e-9)
      problems.push_back(fmt::format(
          "{}: a bridge {:.3f} m long cannot carry three modules at its centre (at most {:.3f} m, "
          "paper §III-B)",
          s.name, s.length_m, o.max_bridge_length_m));
    if (s.support_m < o.min_support_m - 1e-9)
      problems.push_back(fmt::format(
          "{}: over a {:.3f} m gap the bridge ({:.3f} m) rests only {:.3f} m on each side (at "
          "least {:.3f} m)",
          s.name, s.span_m, s.length_m, s.support_m, o.min_support_m));
    for (const Piece& p : s.pieces) {
      if (std::abs(p.z_m) > kEps) {
        problems.push_back(
            fmt::format("{}: a bridge is one layer of pieces on the ground", s.name));
        break;
      }
    }
  } else if (!o.RampTopReaches(s.height_m, s.target_m)) {
    problems.push_back(fmt::format(
        "{}: its top at {:.3f} m leaves a step of {:.3f} m to a {:.3f} m ledge (the cluster takes "
        "at most {:.3f} m up and {:.3f} m down at a ramp's top)",
        s.name, s.height_m, std::abs(s.height_m - s.target_m), s.target_m, o.max_top_rise_m,
        o.max_top_drop_m));
  }
  return problems;
}

// --- generators
// -----------------------------------------------------------------------------------

Structure DesignRamp(double h, const Materials& m, const DesignOptions& o) {
  const SourceLocation where{"--ledge"};
  RAMPART_THROW_IF(!(h > 0) || !std::isfinite(h), where,
                   "ledge height must be a positive number of metres, got {}", h);
  const PieceGeometry& g = m.geometry;
  CheckShape(g, o, where);
  RAMPART_THROW_IF(h <= o.max_top_rise_m, where,
                   "a ledge of {} m is a step the cluster climbs without a ramp (at most {} m)",
                   Num(h), Num(o.max_top_rise_m));
  // the window (rise + drop) is narrower than a wedge's rise: at most one ramp height reaches
  const int n = std::max(1, static_cast<int>(std::lround(h / g.wedge_rise_m)));
  RAMPART_THROW_IF(!o.RampTopReaches(n * g.wedge_rise_m, h), where,
                   "no ramp of {} m wedges reaches a {} m ledge: the nearest top, {} m, leaves a "
                   "step of more than the {} m up or {} m down the cluster takes at a ramp's top",
                   Num(g.wedge_rise_m), Num(h), Num(n * g.wedge_rise_m), Num(o.max_top_rise_m),
                   Num(o.max_top_drop_m));
  Structure s;
  s.kind = StructureKind::kRamp;
  s.name = "ramp-" + Mm(h);
  s.target_m = h;
  s.geometry = g;
  s.source = "generated";
  s.description =
      fmt::format("{} wedge(s) on stacks of 0 to {} block(s): a {:.0f}° ramp {} m high", n, n - 1,
                  RadToDeg(std::atan2(g.wedge_rise_m, g.wedge_run_m)), Num(n * g.wedge_rise_m));
  // column c (0 at the foot) holds c blocks and a wedge on top; build layer by layer, each layer
  // from the ledge end towards the foot, so that every piece stands on a block and touches the
  // piece placed just before it
  const double side = g.block_side_m;
  for (int level = 0; level < n; ++level) {
    for (int c = n - 1; c >= level; --c) {
      Piece p;
      p.kind = c == level ? PieceKind::kWedge : PieceKind::kBlock;
      p.x_m = (c + 0.5) * side;
      p.z_m = level * side;
      s.pieces.push_back(p);
    }
  }
  Summarize(&s);
  // the detection band is half a wedge's rise either side of the top, as the shipped ledge
  // templates': the bands of successive heights cover every height, so a ledge no ramp reaches is
  // found and answered "cannot", not missed
  s.feature = LedgeTemplate("ledge-" + Mm(h), s.name, (n - 0.5) * g.wedge_rise_m,
                            (n + 0.5) * g.wedge_rise_m, s.length_m);
  s.placement.approach_in_feature =
      s.placement.structure_in_feature * Pose2(-o.approach_distance_m, 0, 0);
  CheckMaterials(s, m, where);
  RequireBuildable(s, o);
  return s;
}

Structure DesignBridge(double w, const Materials& m, const DesignOptions& o) {
  const SourceLocation where{"--gap"};
  RAMPART_THROW_IF(!(w > 0) || !std::isfinite(w), where,
                   "gap width must be a positive number of metres, got {}", w);
  const PieceGeometry& g = m.geometry;
  CheckShape(g, o, where);
  const int cells = std::max(1, static_cast<int>(std::lround(w / kGapCell_m)));
  const double span = (cells + 1) * kGapCell_m;  // the widest gap the template accepts
  const double side = g.block_side_m;
  // wedge up, k blocks, wedge down: the fewest blocks that rest min_support on both sides
  const double needed = span + 2 * o.min_support_m;
  const int k = std::max(0, static_cast<int>(std::ceil((needed - 2 * side) / side - 1e-9)));
  const double length = (k + 2) * side;
  RAMPART_THROW_IF(length > o.max_bridge_length_m + 1e-9, where,
                   "a bridge over a {} m gap must span gaps up to {:.3f} m and rest {} m on each "
                   "side: {:.3f} m long, but bridges longer than {} m cannot carry three modules "
                   "at their centre (paper §III-B)",
                   Num(w), span, Num(o.min_support_m), length, Num(o.max_bridge_length_m));
  Structure s;
  s.kind = StructureKind::kBridge;
  s.name = "bridge-" + Mm(w);
  s.target_m = w;
  s.geometry = g;
  s.source = "generated";
  s.description = fmt::format("a wedge up, {} block(s), a wedge down: {} m long", k, Num(length));
  for (int i = 0; i < k + 2; ++i) {
    Piece p;
    p.kind = (i == 0 || i == k + 1) ? PieceKind::kWedge : PieceKind::kBlock;
    p.x_m = (i + 0.5) * side;
    p.yaw_rad = i == k + 1 ? kPi : 0.0;
    s.pieces.push_back(p);
  }
  Summarize(&s);
  s.span_m = span;
  s.support_m = (s.length_m - span) / 2;
  s.feature = GapTemplate("gap-" + Mm(w), s.name, cells);
  s.placement.approach_in_feature =
      s.placement.structure_in_feature * Pose2(-o.approach_distance_m, 0, 0);
  CheckMaterials(s, m, where);
  RequireBuildable(s, o);
  return s;
}

// --- YAML
// -----------------------------------------------------------------------------------------

namespace {
std::string LikelihoodYaml(const characterize::Likelihood& l) {
  std::string s;
  switch (l.type) {
    case characterize::LikelihoodType::kGaussian:
      s = fmt::format("type: gaussian, mean_m: {}, sigma_m: {}", Num(l.a), Num(l.w));
      break;
    case characterize::LikelihoodType::kRising:
      s = fmt::format("type: rising, center_m: {}, width_m: {}", Num(l.a), Num(l.w));
      break;
    case characterize::LikelihoodType::kFalling:
      s = fmt::format("type: falling, center_m: {}, width_m: {}", Num(l.a), Num(l.w));
      break;
    case characterize::LikelihoodType::kBand:
      s = fmt::format("type: band, low_m: {}, high_m: {}, width_m: {}", Num(l.a), Num(l.b),
                      Num(l.w));
      break;
    case characterize::LikelihoodType::kConstant:
      s = fmt::format("type: constant, value: {}", Num(l.a));
      break;
  }
  return fmt::format("{{{}, unknown: {}}}", s, Num(l.unknown));
}

}  // namespace

std::string TemplateToYaml(const characterize::Template& t) {
  std::string s = fmt::format("name: {}\nkind: {}\n", t.name, t.kind);
  if (!t.structure.empty()) s += "structure: " + t.structure + "\n";
  if (!t.description.empty()) s += "description: " + QuoteJson(t.description) + "\n";
  s += fmt::format("cell_size_m: {}\nunknown_likelihood: 1\nfunctions:\n", Num(t.cell_m));
  std::map<char, const characterize::Likelihood*> functions;
  for (int k = 0; k < t.size(); ++k) {
    functions.emplace(t.symbols[static_cast<std::size_t>(k)],
                      &t.cells[static_cast<std::size_t>(k)]);
  }
  for (const auto& [sym, l] : functions) s += fmt::format("  {}: {}\n", sym, LikelihoodYaml(*l));
  s += "grid:\n";
  for (int j = t.ny - 1; j >= 0; --j) {
    s += "  - ";
    for (int i = 0; i < t.nx; ++i) s += t.symbols[static_cast<std::size_t>(j * t.nx + i)];
    s += "\n";
  }
  auto line = [&](const map::Index& ij) { return t.ny - 1 - ij.y(); };
  s += fmt::format("reference: [{}, {}]\nends: [[{}, {}], [{}, {}]]\n", t.reference.x(),
                   line(t.reference), t.first_end.x(), line(t.first_end), t.second_end.x(),
                   line(t.second_end));
  return s;
}

std::string StructureToYaml(const Structure& st) {
  std::string s = fmt::format("name: {}\nkind: {}\ntemplate: {}\ntarget_m: {}\n", st.name,
                              StructureKindName(st.kind), st.feature.name, Num(st.target_m));
  if (!st.description.empty()) s += "description: " + QuoteJson(st.description) + "\n";
  s += "pieces:\n";
  for (const Piece& p : st.pieces) {
    s += fmt::format("  - {{kind: {}, at: [{}, {}, {}]", PieceKindName(p.kind), Num(p.x_m),
                     Num(p.y_m), Num(p.z_m));
    if (std::abs(p.yaw_rad) > kEps) s += fmt::format(", yaw_deg: {}", Num(RadToDeg(p.yaw_rad)));
    s += "}\n";
  }
  return s;
}

// --- the library
// ----------------------------------------------------------------------------------

namespace {

Structure ParseStructure(const YamlFile& f, const std::vector<characterize::Template>& templates,
                         const PieceGeometry& geometry) {
  const YAML::Node& root = f.root();
  f.RequireMap(root, "a structure");
  f.RejectUnknownKeys(root, {"name", "kind", "template", "target_m", "description", "pieces"});
  Structure s;
  s.source = f.source();
  s.geometry = geometry;
  s.name = f.Required<std::string>(root, "name");
  const std::string kind = f.Required<std::string>(root, "kind");
  RAMPART_THROW_IF(kind != "ramp" && kind != "bridge", f.Where(root["kind"]),
                   "unknown structure kind '{}': expected ramp or bridge", kind);
  s.kind = kind == "ramp" ? StructureKind::kRamp : StructureKind::kBridge;
  s.description = f.Optional<std::string>(root, "description").value_or("");
  s.target_m = f.Required<double>(root, "target_m");
  RAMPART_THROW_IF(!(s.target_m > 0), f.Where(root["target_m"]),
                   "target_m must be a positive number of metres, got {}", s.target_m);
  const std::string tname = f.Required<std::string>(root, "template");
  const characterize::Template* t = nullptr;
  std::vector<std::string> names;
  for (const auto& c : templates) {
    names.push_back(c.name);
    if (c.name == tname) t = &c;
  }
  if (!t) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    RAMPART_THROW(f.Where(root["template"]), "unknown template '{}' (known: {})", tname, known);
  }
  const std::string want = s.kind == StructureKind::kRamp ? "ledge" : "gap";
  RAMPART_THROW_IF(t->kind != want, f.Where(root["template"]),
                   "a {} augments a {} but template '{}' is of kind '{}'", kind, want, tname,
                   t->kind);
  s.feature = *t;
  const YAML::Node ps = root["pieces"];
  RAMPART_THROW_IF(!ps, f.Where(root), "missing field 'pieces'");
  f.RequireSequence(ps, "pieces");
  if (ps.size() > static_cast<std::size_t>(kMaxStructurePieces)) {
    RAMPART_THROW(
        f.Where(ps[kMaxStructurePieces]),
        "structure '{}' lists more than {} pieces (limit {}, library::kMaxStructurePieces)", s.name,
        kMaxStructurePieces, kMaxStructurePieces);
  }
  for (const auto& pn : ps) {
    f.RequireMap(pn, "a piece");
    f.RejectUnknownKeys(pn, {"kind", "at", "yaw_deg"});
    Piece p;
    p.where = f.Where(pn);
    const std::string k = f.Required<std::string>(pn, "kind");
    RAMPART_THROW_IF(k != "block" && k != "wedge", f.Where(pn["kind"]),
                     "unknown piece kind '{}': expected block or wedge", k);
    p.kind = k == "block" ? PieceKind::kBlock : PieceKind::kWedge;
    const auto at = f.Sequence<double>(pn, "at", 3);
    p.x_m = at[0];
    p.y_m = at[1];
    p.z_m = at[2];
    p.yaw_rad = DegToRad(f.Optional<double>(pn, "yaw_deg").value_or(0.0));
    s.pieces.push_back(p);
  }
  RAMPART_THROW_IF(s.pieces.empty(), f.Where(ps), "structure '{}' has no pieces", s.name);
  Summarize(&s);
  if (s.kind == StructureKind::kBridge) {
    s.span_m = TemplateSpan(s.feature);
    s.support_m = (s.length_m - s.span_m) / 2;
  }
  s.placement.approach_in_feature =
      s.placement.structure_in_feature * Pose2(-DesignOptions{}.approach_distance_m, 0, 0);
  // a piece that cannot be placed is reported at its own line
  std::vector<int> before;
  for (const int i : s.AssemblyOrder()) {
    const std::string why = internal::PlacementProblem(s, i, before);
    RAMPART_THROW_IF(!why.empty(), s.pieces[static_cast<std::size_t>(i)].where,
                     "structure '{}' cannot be built: {}", s.name, why);
    before.push_back(i);
  }
  const auto problems = CheckStructure(s);
  RAMPART_THROW_IF(!problems.empty(), f.Where(root), "structure '{}' cannot be built: {}", s.name,
                   problems.front());
  return s;
}

}  // namespace

StructureLibrary StructureLibrary::Load(const std::vector<std::filesystem::path>& paths,
                                        const std::vector<characterize::Template>& templates,
                                        const PieceGeometry& geometry) {
  StructureLibrary lib;
  for (const auto& path : paths) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      for (const auto& e : std::filesystem::directory_iterator(path)) {
        const std::string ext = LowerExtension(e.path());
        if (e.is_regular_file() && (ext == "yaml" || ext == "yml")) files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      RAMPART_THROW_IF(files.empty(), SourceLocation{path.string()},
                       "no structure files (*.yaml) in this directory");
    } else {
      files.push_back(path);
    }
    for (const auto& file : files) {
      RAMPART_THROW_IF(lib.structures_.size() >= static_cast<std::size_t>(kMaxStructures),
                       SourceLocation{path.string()},
                       "more than {} structure files (limit {}, library::kMaxStructures)",
                       kMaxStructures, kMaxStructures);
      const YamlFile f = YamlFile::Load(file);
      Structure s;
      try {
        s = ParseStructure(f, templates, geometry);
      } catch (const YAML::Exception& e) {
        // shapes the reader does not expect (a map used as a key, found by fuzzing)
        RAMPART_THROW((SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1}),
                      "unexpected YAML structure: {}", e.msg);
      }
      if (const Structure* prev = lib.Find(s.name)) {
        RAMPART_THROW(f.Where(f.root()["name"]), "duplicate structure '{}' (first in {})", s.name,
                      prev->source);
      }
      lib.structures_.push_back(std::move(s));
    }
  }
  return lib;
}

std::filesystem::path StructureLibrary::ShippedDir() {
  return ShippedDataDir("RAMPART_STRUCTURE_DIR", "structures", RAMPART_SOURCE_STRUCTURE_DIR,
                        RAMPART_INSTALLED_STRUCTURE_DIR);
}

StructureLibrary StructureLibrary::LoadShipped(const PieceGeometry& geometry) {
  return Load({ShippedDir()}, characterize::LoadShippedTemplates(), geometry);
}

void StructureLibrary::Add(Structure s) {
  RAMPART_THROW_IF(Find(s.name) != nullptr, SourceLocation{s.source},
                   "a structure called '{}' is already in the library", s.name);
  structures_.push_back(std::move(s));
}

const Structure* StructureLibrary::Find(const std::string& name) const {
  for (const auto& s : structures_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const Structure* StructureLibrary::ForTemplate(const std::string& template_name) const {
  for (const auto& s : structures_) {
    if (s.feature.name == template_name) return &s;
  }
  return nullptr;
}

std::vector<characterize::Template> StructureLibrary::Templates() const {
  std::vector<characterize::Template> out;
  for (const auto& s : structures_) out.push_back(s.feature);
  return out;
}

std::vector<const Structure*> StructureLibrary::CandidatesFor(const std::string& feature_kind,
                                                              double size_m,
                                                              const Materials& available,
                                                              const DesignOptions& options) const {
  std::vector<const Structure*> out;
  for (const auto& s : structures_) {
    if (s.feature.kind != feature_kind || !available.Enough(s.Bill())) continue;
    if (size_m > 0) {
      const bool fits =
          s.kind == StructureKind::kRamp
              ? options.RampTopReaches(s.height_m, size_m)
              : size_m <= std::min(s.span_m, s.length_m - 2 * options.min_support_m) + 1e-9;
      if (!fits) continue;
    }
    out.push_back(&s);
  }
  std::stable_sort(out.begin(), out.end(), [](const Structure* a, const Structure* b) {
    if (a->Bill().pieces() != b->Bill().pieces()) return a->Bill().pieces() < b->Bill().pieces();
    return a->length_m < b->length_m;
  });
  return out;
}

}  // namespace rampart::library
