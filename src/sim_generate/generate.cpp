// Generated worlds with known answers (rampart/sim/generate.hpp, docs/generated-worlds.md).
#include "rampart/sim/generate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>

#include "rampart/common/error.hpp"
#include "rampart/common/geometry.hpp"
#include "rampart/common/random.hpp"
#include "rampart/common/units.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/library/structure.hpp"
#include "rampart/sim/scenario.hpp"

namespace rampart::sim {

namespace {

constexpr double kPiece_m = 0.08;         // a block's side, a wedge's rise (paper §III-B)
constexpr double kRollOver_m = 0.03;      // gaps narrower than the wheels' span are rolled over
constexpr double kClimbUnaided_m = 0.07;  // Proboscis' climbUpLedge (data/library/smores-ep.yaml)
constexpr int kClimbModules = 4;          // Proboscis' modules
constexpr double kArmLow_m = 0.02, kArmHigh_m = 0.18;  // the arm grips fronts in this band
constexpr double kLabelHalfHeight_m = 0.03;            // the drawers' label is 0.10 x 0.06
constexpr double kFullDrawer_m = 0.02;  // contents this close to the top are what is stood on
// What the simulator's climbRamp takes at a ramp's top (docs/simulation.md, "The robot and the
// physics") is the design library's window (library::DesignOptions::RampTopReaches): the behaviour
// lifts the front over no step, so the surface beyond may stand at most the 15 mm any cluster
// drives over above the ramp's top, and lie below it at most the 20 mm drop the wheels take coming
// off the 45° slope. A deeper drop or a higher step stops the robot at the top. A drawer's front
// panel is 2 cm deep (sim::World): the wheels come off it onto the contents as off a ramp's top.
constexpr int kMaxBridgeBlocks = 4;    // 2 wedges + 4 blocks = 480 mm
constexpr double kZone_m = 0.25;       // the goal zone's side
constexpr double kZoneInset_m = 0.18;  // its centre this far inside the surface (half diagonal)

const library::DesignOptions& Design() {
  static const library::DesignOptions d;
  return d;
}

/** Rounded to a millimetre (and -0 to 0): what the file says is what the answer is computed on. */
double Mm(double v) {
  const double r = std::round(v * 1000.0) / 1000.0;
  return r == 0.0 ? 0.0 : r;
}
double Deg1(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d >= 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  const double r = std::round(d * 10.0) / 10.0;
  return r == 0.0 ? 0.0 : r;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/** A footprint kept clear of others: a circle (pieces, the robot's body as a chain of circles). */
struct Disc {
  Position2 c;
  double r;
};

/** A world in the making: object lines, the robot, the materials, clearance bookkeeping. */
class Draft {
 public:
  Draft(Rng* rng, const Pose2& frame) : rng_(rng), frame_(frame) {}

  Rng& rng() { return *rng_; }
  double U(double lo, double hi) { return rng_->Uniform(lo, hi); }
  int I(int lo, int hi) { return static_cast<int>(rng_->UniformInt(lo, hi)); }
  bool B(double p) { return rng_->Bernoulli(p); }

  /** Local position (the family's frame) to world, rounded. */
  Position2 W(const Position2& local) const {
    const Position2 p = frame_ * local;
    return {Mm(p.x()), Mm(p.y())};
  }
  double WYaw(double local_deg) const { return Deg1(RadToDeg(frame_.yaw()) + local_deg); }

  void Box(const std::string& type, const std::string& name, const Position2& local,
           const std::array<double, 3>& size, double yaw_deg = 0.0, const std::string& color = "",
           std::optional<double> z = std::nullopt) {
    const Position2 p = W(local);
    std::string c = z ? fmt::format("[{:.3f}, {:.3f}, {:.3f}]", p.x(), p.y(), Mm(*z))
                      : fmt::format("[{:.3f}, {:.3f}]", p.x(), p.y());
    lines_ += fmt::format(
        "    - {{type: {}, name: {}, center: {}, size: [{:.3f}, {:.3f}, {:.3f}], yaw_deg: "
        "{:.1f}{}}}\n",
        type, name, c, Mm(size[0]), Mm(size[1]), Mm(size[2]), WYaw(yaw_deg),
        color.empty() ? "" : ", color: " + color);
    Extend(local, std::hypot(size[0], size[1]) / 2, /*in_map=*/false);
  }
  /** A piece; `tag` counts up. */
  std::string Piece(bool wedge, const Position2& local, double yaw_deg) {
    const std::string name = fmt::format("{}_{}", wedge ? "wedge" : "block", ++pieces_);
    const Position2 p = W(local);
    lines_ += fmt::format(
        "    - {{type: {}, name: {}, center: [{:.3f}, {:.3f}], yaw_deg: {:.1f}, tag: {}}}\n",
        wedge ? "wedge" : "block", name, p.x(), p.y(), WYaw(yaw_deg), pieces_);
    materials_.push_back(name);
    Extend(local, 0.06);
    return name;
  }
  void Zone(const Position2& local, double yaw_deg) {
    const Position2 p = W(local);
    lines_ += fmt::format(
        "    - {{type: goal_zone, name: goal, color: pink, center: [{:.3f}, {:.3f}], size: "
        "[{:.3f}, "
        "{:.3f}], yaw_deg: {:.1f}}}\n",
        p.x(), p.y(), kZone_m, kZone_m, WYaw(yaw_deg));
    goal_ = p;
    Extend(local, kZoneInset_m);
  }
  void Raw(const std::string& line) { lines_ += line; }
  void Robot(const Position2& local, double yaw_deg, int modules) {
    const Position2 p = W(local);
    robot_ =
        fmt::format("robot: {{pose: [{:.3f}, {:.3f}, {:.1f}], configuration: Car, modules: {}}}\n",
                    p.x(), p.y(), WYaw(yaw_deg), modules);
    start_ = p;
    Extend(local, 0.35);
  }

  /** Rejection sampling of a clear spot in a local rectangle; nullopt when none found. */
  std::optional<Position2> ClearSpot(const Position2& lo, const Position2& hi, double r,
                                     const std::function<bool(const Position2&)>& allowed = {}) {
    if (hi.x() < lo.x() || hi.y() < lo.y()) return std::nullopt;
    for (int tries = 0; tries < 200; ++tries) {
      const Position2 p(U(lo.x(), hi.x()), U(lo.y(), hi.y()));
      if (allowed && !allowed(p)) continue;
      bool clear = true;
      for (const Disc& d : keep_out_) clear &= (p - d.c).norm() >= d.r + r;
      if (!clear) continue;
      keep_out_.push_back({p, r});
      return p;
    }
    return std::nullopt;
  }
  void KeepOut(const Position2& c, double r) { keep_out_.push_back({c, r}); }
  /** The robot's body (sensor module at the pose, modules behind it) as discs, local frame. */
  void KeepOutRobot(const Position2& at, double yaw_deg, int modules, double margin) {
    const double length = 0.09 + 0.08 * modules;
    const Position2 back(-std::cos(DegToRad(yaw_deg)), -std::sin(DegToRad(yaw_deg)));
    for (double s = 0.0; s <= length; s += 0.05)
      keep_out_.push_back({at + s * back, 0.06 + margin});
  }

  const std::string& lines() const { return lines_; }
  const std::string& robot() const { return robot_; }
  const std::vector<std::string>& materials() const { return materials_; }
  /** The farthest any object reaches from the world origin, and from the robot's start. */
  double reach() const { return reach_; }
  double from_start() const { return from_start_; }
  Position2 goal() const { return goal_; }
  Position2 start() const { return start_; }
  void Finish() {
    for (const auto& [p, r] : extents_)
      from_start_ = std::max(from_start_, (p - start_).norm() + r);
  }

 private:
  /** Grows the room's extent; @p in_map: the robot must map it (a piece, the goal). */
  void Extend(const Position2& local, double r, bool in_map = true) {
    const Position2 p = frame_ * local;
    reach_ = std::max({reach_, std::abs(p.x()) + r, std::abs(p.y()) + r});
    if (in_map) extents_.emplace_back(p, r);
  }

  Rng* rng_;
  Pose2 frame_;
  std::string lines_, robot_;
  std::vector<std::string> materials_;
  std::vector<Disc> keep_out_;
  std::vector<std::pair<Position2, double>> extents_;
  double reach_ = 0, from_start_ = 0;
  Position2 goal_{0, 0}, start_{0, 0};
  int pieces_ = 0;
};

/** The parts of a family's draw the answer and the text need. */
struct Drawn {
  WorldAnswer answer;
  bool ambiguous = false;  ///< the answer changes within the margin: redraw
  std::string task;        ///< which task (gap_task or drawer_task)
  int time_limit_s = 1800;
  bool raised_camera = false;
  bool drawer_faults = false;
  std::string comment;  ///< one line: what was drawn
};

/** Whether @p f gives the same feasibility at x - m, x and x + m. */
bool Robust(const std::function<WorldAnswer(double)>& f, double x, double m) {
  const bool at = f(x).feasible;
  return f(x - m).feasible == at && f(x + m).feasible == at;
}

// the piece yaw of a loose piece: any
double AnyYaw(Draft& d) { return d.U(-180.0, 180.0); }

/** Loose pieces in a local rectangle; false when they do not fit. */
bool LoosePieces(Draft& d, int wedges, int blocks, const Position2& lo, const Position2& hi,
                 const std::function<bool(const Position2&)>& allowed = {}) {
  for (int i = 0; i < wedges + blocks; ++i) {
    const auto p = d.ClearSpot(lo, hi, 0.075, allowed);
    if (!p) return false;
    d.Piece(i < wedges, *p, AnyYaw(d));
  }
  return true;
}

/** An assembled ramp of @p n wedges (n = 2: ramp-160, 3: ramp-240) at @p at, rising along
 * local yaw @p yaw_deg; pieces declared lowest first so that they stack. */
bool AssembledRamp(Draft& d, int n, const Position2& lo, const Position2& hi) {
  const double yaw = d.U(-180.0, 180.0);
  const Position2 dir(std::cos(DegToRad(yaw)), std::sin(DegToRad(yaw)));
  const double half = 0.04 * n + 0.06;
  const auto c = d.ClearSpot(lo, hi, half + 0.05);
  if (!c) return false;
  const Position2 foot = *c - (0.04 * (n - 1)) * dir;
  for (int col = 0; col < n; ++col) {
    const Position2 at = foot + (0.08 * col) * dir;
    for (int k = 0; k < col; ++k) d.Piece(false, at, yaw);
    d.Piece(true, at, yaw);
  }
  return true;
}

std::string Pieces(int wedges, int blocks) {
  return fmt::format("{} wedge{} and {} block{}", wedges, wedges == 1 ? "" : "s", blocks,
                     blocks == 1 ? "" : "s");
}

const char* kBoxColors[] = {"[90, 90, 200]", "[60, 90, 140]", "[40, 170, 60]", "[200, 200, 60]",
                            "[120, 110, 100]"};

/** Distractors on the floor outside the disc (@p centre, @p radius) of the scene. */
void Distractors(Draft& d, const Position2& centre, double radius) {
  if (d.B(0.4)) {
    const int n = d.I(1, 2);
    for (int i = 0; i < n; ++i) {
      const double a = d.U(-kPi, kPi), r = radius + d.U(0.3, 0.7);
      const Position2 p = centre + r * Position2(std::cos(a), std::sin(a));
      d.Box("box", fmt::format("box_{}", i + 1), p,
            {d.U(0.2, 0.45), d.U(0.2, 0.45), d.U(0.35, 0.7)}, d.U(-180, 180),
            kBoxColors[d.I(0, 4)]);
    }
  }
  if (d.B(0.3)) {
    const double a = d.U(-kPi, kPi), r = radius + d.U(0.4, 0.8);
    const Position2 p = centre + r * Position2(std::cos(a), std::sin(a));
    d.Box("wall", "wall_1", p, {d.U(1.5, 3.0), 0.05, d.U(0.5, 1.2)}, RadToDeg(a) + 90.0);
  }
}

// --- families (local frame: see each) ---------------------------------------------------------

/** gap: the gap's middle at the origin, +x across it from the robot's surface to the goal's. */
Drawn DrawGap(Draft& d, const GenerateOptions& o) {
  Drawn out;
  out.task = o.gap_task;
  const double h = Mm(d.U(o.surface_min_m, o.surface_max_m));
  const double w = Mm(d.U(o.gap_min_m, o.gap_max_m));
  const double l1 = Mm(d.U(0.8, 1.3)), l2 = Mm(d.U(0.6, 1.2));
  const double y1 = Mm(d.U(0.7, 1.2)), y2 = Mm(d.U(0.6, 1.2));
  const double c1 = -w / 2 - l1 / 2, c2 = w / 2 + l2 / 2;
  d.Box("table", "near_table", {c1, 0.0}, {l1, y1, h});
  d.Box("table", "far_table", {c2, 0.0}, {l2, y2, h});
  // the gap as written: the tables' centres rounded in the world frame
  const Position2 wc1 = d.W({c1, 0.0}), wc2 = d.W({c2, 0.0});
  const Position2 axis(std::cos(DegToRad(d.WYaw(0))), std::sin(DegToRad(d.WYaw(0))));
  const double gap = Mm((wc2 - wc1).dot(axis) - (l1 + l2) / 2);
  const int modules = 3;
  // the robot anywhere on the near table, any heading, its body on the table
  const double yaw = d.U(-180.0, 180.0);
  const double length = 0.09 + 0.08 * modules;
  const Position2 back(-std::cos(DegToRad(yaw)), -std::sin(DegToRad(yaw)));
  std::optional<Position2> at;
  for (int tries = 0; tries < 200 && !at; ++tries) {
    const Position2 p(d.U(c1 - l1 / 2 + 0.08, c1 + l1 / 2 - 0.08),
                      d.U(-y1 / 2 + 0.08, y1 / 2 - 0.08));
    const Position2 tail = p + length * back;
    const auto inside = [&](const Position2& q) {
      return std::abs(q.x() - c1) <= l1 / 2 - 0.07 && std::abs(q.y()) <= y1 / 2 - 0.07;
    };
    if (inside(p) && inside(tail)) at = p;
  }
  if (!at) return out.ambiguous = true, out;
  d.Robot(*at, yaw, modules);
  d.KeepOutRobot(*at, yaw, modules, 0.10);
  const int wedges = d.I(0, o.max_pieces_per_kind), blocks = d.I(0, o.max_pieces_per_kind);
  const Position2 lo(c1 - l1 / 2 + 0.07, -y1 / 2 + 0.07), hi(c1 + l1 / 2 - 0.07, y1 / 2 - 0.07);
  if (!LoosePieces(d, wedges, blocks, lo, hi)) return out.ambiguous = true, out;
  d.Zone({d.U(c2 - l2 / 2 + kZoneInset_m, c2 + l2 / 2 - kZoneInset_m),
          d.U(-y2 / 2 + kZoneInset_m, y2 / 2 - kZoneInset_m)},
         d.U(-180.0, 180.0));
  Distractors(d, {0.0, 0.0}, std::max(l1 + w / 2, l2 + w / 2) + 0.3);
  const auto f = [&](double x) { return AnswerGap(x, wedges, blocks); };
  out.answer = f(gap);
  out.ambiguous = !Robust(f, gap, o.answer_margin_m);
  out.comment = fmt::format("a {:.3f} m gap between two {:.3f} m surfaces; {} on the robot's", gap,
                            h, Pieces(wedges, blocks));
  return out;
}

/** Pieces on the floor for a ledge: loose and maybe one assembled ramp, in a ring around the
 * robot's start (local frame), not in @p forbidden. */
struct FloorStock {
  int wedges = 0, blocks = 0, assembled = 0;
};
std::optional<FloorStock> FloorPieces(Draft& d, const GenerateOptions& o, const Position2& start,
                                      const std::function<bool(const Position2&)>& allowed) {
  FloorStock s;
  s.wedges = d.I(0, o.max_pieces_per_kind);
  s.blocks = d.I(0, o.max_pieces_per_kind);
  if (d.B(0.4)) s.assembled = d.B(0.7) ? 2 : 3;
  const Position2 lo = start - Position2(0.9, 0.9), hi = start + Position2(0.9, 0.9);
  if (s.assembled && !AssembledRamp(d, s.assembled, lo, hi)) return std::nullopt;
  if (!LoosePieces(d, s.wedges, s.blocks, lo, hi, allowed)) return std::nullopt;
  return s;
}

int RampBlocks(int n) { return n * (n - 1) / 2; }

/** ledge: the platform's centre at the origin, the robot in front of it along -x. */
Drawn DrawLedge(Draft& d, const GenerateOptions& o) {
  Drawn out;
  out.task = o.gap_task;
  out.time_limit_s = 2400;
  out.raised_camera = true;
  const double h = Mm(d.U(o.ledge_min_m, o.ledge_max_m));
  const double sx = Mm(d.U(0.45, 1.0)), sy = Mm(d.U(0.45, 1.0));
  d.Box("box", "platform", {0.0, 0.0}, {sx, sy, h}, 0.0, "[120, 110, 100]");
  d.KeepOut({0.0, 0.0}, std::hypot(sx, sy) / 2 + 0.25);
  const int modules = d.B(0.3) ? 4 : 3;
  const double a = d.U(-kPi, kPi), r = std::hypot(sx, sy) / 2 + d.U(0.7, 1.2);
  const Position2 start = r * Position2(std::cos(a), std::sin(a));
  const double yaw = d.U(-180.0, 180.0);
  d.Robot(start, yaw, modules);
  d.KeepOutRobot(start, yaw, modules, 0.12);
  const auto stock = FloorPieces(d, o, start, {});
  if (!stock) return out.ambiguous = true, out;
  d.Zone({d.U(-sx / 2 + kZoneInset_m, sx / 2 - kZoneInset_m),
          d.U(-sy / 2 + kZoneInset_m, sy / 2 - kZoneInset_m)},
         d.U(-180.0, 180.0));
  Distractors(d, {0.0, 0.0}, r + 1.0);
  const auto f = [&](double x) {
    return AnswerLedge(x, modules, stock->wedges, stock->blocks, stock->assembled);
  };
  // the assembled ramp used whole: a world where only its pieces and the loose ones together
  // make the ramp is not decided by these rules
  const int aw = stock->assembled, ab = RampBlocks(stock->assembled);
  const auto pooled = [&](double x) {
    return AnswerLedge(x, modules, stock->wedges + aw, stock->blocks + ab, 0);
  };
  out.answer = f(h);
  out.ambiguous = !Robust(f, h, o.answer_margin_m) || (!out.answer.feasible && pooled(h).feasible);
  out.comment = fmt::format(
      "a {:.3f} m platform; {} modules; on the floor {}{}", h, modules,
      Pieces(stock->wedges, stock->blocks),
      stock->assembled ? fmt::format(" and an assembled {}-wedge ramp", stock->assembled) : "");
  return out;
}

}  // namespace

LabelPlacement LabelOnASurface(double z, double half_height,
                               const std::vector<std::pair<double, double>>& fronts,
                               double desk_height) {
  auto overlaps = [&](double c, const std::pair<double, double>& f) {
    return c + half_height > f.first && c - half_height < f.second;
  };
  // its centre on a front: wholly on that front (every front is taller than the label)
  for (const auto& f : fronts) {
    if (z >= f.first && z <= f.second)
      return {Mm(std::clamp(z, f.first + half_height, f.second - half_height)), true};
  }
  // else on the desk's face, moved the least clear of the fronts and under the desk's top
  std::vector<double> tries{z};
  for (const auto& f : fronts) {
    tries.push_back(f.first - half_height);
    tries.push_back(f.second + half_height);
  }
  std::optional<double> best;
  for (const double c : tries) {
    if (c - half_height < 0.0 || c + half_height > desk_height) continue;
    if (std::any_of(fronts.begin(), fronts.end(), [&](const auto& f) { return overlaps(c, f); }))
      continue;
    if (!best || std::abs(c - z) < std::abs(*best - z)) best = c;
  }
  if (best) return {Mm(*best), false};
  // no room on the face: the front nearest
  const auto* near = &fronts.front();
  for (const auto& f : fronts) {
    const double dn = std::min(std::abs(z - near->first), std::abs(z - near->second));
    if (std::min(std::abs(z - f.first), std::abs(z - f.second)) < dn) near = &f;
  }
  return {Mm(std::clamp(z, near->first + half_height, near->second - half_height)), true};
}

namespace {

/** drawer: the desk's centre at the origin, its drawers opening along local -x (desk yaw 180). */
Drawn DrawDrawer(Draft& d, const GenerateOptions& o) {
  Drawn out;
  out.task = o.drawer_task;
  out.time_limit_s = 2400;
  out.raised_camera = true;
  out.drawer_faults = true;
  const double depth = Mm(d.U(0.45, 0.6)), width = Mm(d.U(0.4, 0.6)), height = Mm(d.U(0.6, 0.9));
  DrawerQuestion q;
  q.lowest_bottom_m = Mm(d.U(0.0, 0.04));
  q.lowest_height_m = Mm(d.U(0.08, 0.22));
  q.lowest_contents_m = d.B(0.2) ? 0.0 : Mm(q.lowest_height_m - d.U(0.0, kFullDrawer_m));
  q.second_bottom_m = Mm(q.lowest_bottom_m + q.lowest_height_m + d.U(0.0, 0.08));
  q.second_height_m = Mm(d.U(0.08, 0.18));
  std::string drawers = fmt::format(
      "{{bottom: {:.3f}, height: {:.3f}, contents: {:.3f}}}, {{bottom: {:.3f}, height: {:.3f}, "
      "contents: {:.3f}}}",
      q.lowest_bottom_m, q.lowest_height_m, q.lowest_contents_m, q.second_bottom_m,
      q.second_height_m, Mm(d.U(0.0, q.second_height_m)));
  double top = q.second_bottom_m + q.second_height_m;
  if (top > height - 0.02) return out.ambiguous = true, out;
  // the drawers' fronts (bottom, top), lowest first: the label is stuck on one or on the desk
  std::vector<std::pair<double, double>> fronts{
      {q.lowest_bottom_m, q.lowest_bottom_m + q.lowest_height_m}, {q.second_bottom_m, top}};
  for (int k = 0, more = d.I(0, 2); k < more; ++k) {
    const double b = Mm(top + d.U(0.01, 0.04)), hh = Mm(d.U(0.08, 0.18));
    if (b + hh > height - 0.02) break;
    fronts.emplace_back(b, b + hh);
    drawers += fmt::format(", {{bottom: {:.3f}, height: {:.3f}, contents: {:.3f}}}", b, hh,
                           Mm(d.U(0.0, hh)));
    top = b + hh;
  }
  const Position2 c = d.W({0.0, 0.0});
  d.Raw(
      fmt::format("    - {{type: desk, name: drawers, center: [{:.3f}, {:.3f}], size: [{:.3f}, "
                  "{:.3f}, {:.3f}], "
                  "yaw_deg: {:.1f}, drawers: [{}]}}\n",
                  c.x(), c.y(), depth, width, height, d.WYaw(180.0), drawers));
  // the label on the fronts' face, facing the robot's side
  const double lz0 = Mm(d.U(std::min(0.35, height - 0.06), height - 0.05));
  const auto [lz, on_front] = LabelOnASurface(lz0, kLabelHalfHeight_m, fronts, height);
  // a drawer's front stands 2 cm proud of the desk's face (sim::World): the label lies on the
  // surface it is stuck on (the renderer paints a label within 4 mm of its plane only)
  const Position2 lp =
      d.W({-depth / 2 - (on_front ? 0.02 : 0.0), d.U(-width / 2 + 0.07, width / 2 - 0.07)});
  d.Raw(fmt::format(
      "    - {{type: label, name: drawer_label, color: pink, center: [{:.3f}, {:.3f}, {:.3f}], "
      "size: [0.100, 0.060], facing_deg: {:.1f}}}\n",
      lp.x(), lp.y(), lz, d.WYaw(180.0)));
  // the desk, the drawers' pull (0.9 of the depth) and the robot backing out kept clear
  d.KeepOut({0.0, 0.0}, std::hypot(depth, width) / 2 + 0.1);
  d.KeepOut({-depth / 2 - 0.5, 0.0}, 0.55);
  if (d.B(0.5)) d.Box("wall", "back_wall", {depth / 2 + 0.3, 0.0}, {0.05, d.U(2.0, 4.0), 1.2}, 0.0);
  q.modules = d.B(0.3) ? 4 : 3;
  const Position2 start(-depth / 2 - d.U(1.0, 1.6), d.U(-0.4, 0.4));
  const double yaw = d.U(-180.0, 180.0);
  d.Robot(start, yaw, q.modules);
  d.KeepOutRobot(start, yaw, q.modules, 0.12);
  const auto stock = FloorPieces(d, o, start, [&](const Position2& p) {
    return p.x() < -depth / 2 - 0.9 || std::abs(p.y()) > width / 2 + 0.3;
  });
  if (!stock) return out.ambiguous = true, out;
  q.wedges = stock->wedges;
  q.blocks = stock->blocks;
  q.assembled_wedges = stock->assembled;
  out.answer = AnswerDrawer(q);
  // robust: the contents' ledge measured a centimetre either way
  const auto f = [&](double dz) {
    DrawerQuestion p = q;
    p.lowest_contents_m = q.lowest_contents_m > 0 ? q.lowest_contents_m + dz : 0.0;
    p.lowest_height_m = q.lowest_height_m + dz;
    p.second_bottom_m = q.second_bottom_m + dz;
    return AnswerDrawer(p);
  };
  const auto pooled = [&](double) {
    DrawerQuestion p = q;
    p.wedges += stock->assembled;
    p.blocks += RampBlocks(stock->assembled);
    p.assembled_wedges = 0;
    return AnswerDrawer(p);
  };
  // the second drawer's band from the contents' top, a centimetre either way
  const auto band = [&](double dz) {
    DrawerQuestion p = q;
    p.second_bottom_m = q.second_bottom_m + dz;
    return AnswerDrawer(p);
  };
  out.ambiguous = !Robust(f, 0.0, o.answer_margin_m) || !Robust(band, 0.0, o.answer_margin_m) ||
                  (!out.answer.feasible && pooled(0).feasible);
  out.comment = fmt::format(
      "a desk whose lowest drawer ({:.3f}-{:.3f} m) holds {:.3f} m, the second at {:.3f}-{:.3f} m; "
      "{} modules; on the floor {}{}",
      q.lowest_bottom_m, q.lowest_bottom_m + q.lowest_height_m, q.lowest_contents_m,
      q.second_bottom_m, q.second_bottom_m + q.second_height_m, q.modules,
      Pieces(stock->wedges, stock->blocks),
      stock->assembled ? fmt::format(" and an assembled {}-wedge ramp", stock->assembled) : "");
  return out;
}

/** two-structures: platform A's centre at the origin, the gap along +x to platform B, whose other
 * three sides are walled (so that B is reached only across the gap). */
Drawn DrawTwo(Draft& d, const GenerateOptions& o) {
  Drawn out;
  out.task = o.gap_task;
  out.time_limit_s = 3000;
  out.raised_camera = true;
  const double h = Mm(d.U(std::max(o.ledge_min_m, 0.02), o.ledge_max_m));
  const double w = Mm(d.U(o.gap_min_m, o.gap_max_m));
  const double ax = Mm(d.U(0.75, 1.0)), bx = Mm(d.U(0.5, 0.9)), sy = Mm(d.U(0.8, 1.0));
  d.Box("box", "platform_a", {0.0, 0.0}, {ax, sy, h}, 0.0, "[120, 110, 100]");
  const double bc = ax / 2 + w + bx / 2;
  d.Box("box", "platform_b", {bc, 0.0}, {bx, sy, h}, 0.0, "[120, 110, 100]");
  const Position2 wa = d.W({0.0, 0.0}), wb = d.W({bc, 0.0});
  const Position2 axis(std::cos(DegToRad(d.WYaw(0))), std::sin(DegToRad(d.WYaw(0))));
  const double gap = Mm((wb - wa).dot(axis) - (ax + bx) / 2);
  // walls: along both sides from the gap's start to B's far end, and behind B
  const double x0 = ax / 2, x1 = ax / 2 + w + bx, wh = 0.6;
  d.Box("wall", "wall_left", {(x0 + x1) / 2 + 0.0275, sy / 2 + 0.028}, {x1 - x0 + 0.055, 0.05, wh});
  d.Box("wall", "wall_right", {(x0 + x1) / 2 + 0.0275, -sy / 2 - 0.028},
        {x1 - x0 + 0.055, 0.05, wh});
  d.Box("wall", "wall_back", {x1 + 0.028, 0.0}, {0.05, sy + 0.006, wh});
  d.KeepOut({0.0, 0.0}, std::hypot(ax, sy) / 2 + 0.25);
  d.KeepOut({bc, 0.0}, std::hypot(bx, sy) / 2 + 0.3);
  const int modules = d.B(0.5) ? 4 : 3;
  const Position2 start(-ax / 2 - d.U(0.8, 1.2), d.U(-0.5, 0.5));
  const double yaw = d.U(-180.0, 180.0);
  d.Robot(start, yaw, modules);
  d.KeepOutRobot(start, yaw, modules, 0.12);
  const auto stock =
      FloorPieces(d, o, start, [&](const Position2& p) { return p.x() < -ax / 2 - 0.3; });
  if (!stock) return out.ambiguous = true, out;
  // the bridge's pieces on A's far half (its near half left clear for the climb)
  const int aw = d.I(0, o.max_pieces_per_kind), ab = d.I(0, std::min(4, o.max_pieces_per_kind));
  // A's pieces placed with their own clearance bookkeeping
  {
    std::vector<Position2> placed;
    for (int i = 0; i < aw + ab; ++i) {
      std::optional<Position2> p;
      for (int t = 0; t < 200 && !p; ++t) {
        const Position2 q(d.U(0.0, ax / 2 - 0.07), d.U(-sy / 2 + 0.07, sy / 2 - 0.07));
        bool clear = true;
        for (const Position2& e : placed) clear &= (q - e).norm() >= 0.15;
        if (clear) p = q;
      }
      if (!p) return out.ambiguous = true, out;
      placed.push_back(*p);
      d.Piece(i < aw, *p, AnyYaw(d));
    }
  }
  d.Zone({d.U(bc - bx / 2 + kZoneInset_m, bc + bx / 2 - kZoneInset_m),
          d.U(-sy / 2 + kZoneInset_m, sy / 2 - kZoneInset_m)},
         d.U(-180.0, 180.0));
  const auto answer = [&](double dh, double dw, int fw, int fb, int fa, int bw, int bb) {
    const WorldAnswer ramp = AnswerLedge(h + dh, modules, fw, fb, fa);
    if (!ramp.feasible) return ramp;
    const WorldAnswer bridge = AnswerGap(gap + dw, bw, bb);
    return WorldAnswer{bridge.feasible, ramp.reason + "; then " + bridge.reason};
  };
  const int sw = stock->wedges, sb = stock->blocks, sa = stock->assembled;
  out.answer = answer(0, 0, sw, sb, sa, aw, ab);
  const double m = o.answer_margin_m;
  bool robust = true;
  for (const double dh : {-m, m})
    robust &= answer(dh, 0, sw, sb, sa, aw, ab).feasible == out.answer.feasible;
  for (const double dw : {-m, m})
    robust &= answer(0, dw, sw, sb, sa, aw, ab).feasible == out.answer.feasible;
  // pooled: the floor's pieces carried up, A's pieces carried down; any assembled ramp broken up
  if (!out.answer.feasible) {
    const int tw = sw + aw + sa, tb = sb + ab + RampBlocks(sa);
    const int n = static_cast<int>(std::lround(h / kPiece_m));
    if (AnswerLedge(h, modules, tw, tb, 0).feasible &&
        AnswerGap(gap, tw - n, tb - RampBlocks(n)).feasible)
      robust = false;
  }
  out.ambiguous = !robust;
  out.comment = fmt::format(
      "a {:.3f} m ledge onto platform A, then a {:.3f} m gap to B; {} modules; on the floor {}{}; "
      "on A {}",
      h, gap, modules, Pieces(sw, sb), sa ? fmt::format(" and an assembled {}-wedge ramp", sa) : "",
      Pieces(aw, ab));
  return out;
}

/** none: the goal on the robot's own ground (the floor, or a table it stands on). */
Drawn DrawNone(Draft& d, const GenerateOptions& o) {
  Drawn out;
  out.task = o.gap_task;
  out.time_limit_s = 1200;
  const int modules = 3;
  const double yaw = d.U(-180.0, 180.0);
  if (d.B(0.5)) {
    // on a table
    const double h = Mm(d.U(0.3, 1.0)), lx = Mm(d.U(1.2, 1.8)), ly = Mm(d.U(0.8, 1.2));
    d.Box("table", "table", {0.0, 0.0}, {lx, ly, h});
    const Position2 start(-lx / 2 + 0.45, d.U(-ly / 2 + 0.25, ly / 2 - 0.25));
    const double ryaw = d.U(-45.0, 45.0);
    d.Robot(start, ryaw, modules);
    d.KeepOutRobot(start, ryaw, modules, 0.10);
    d.Zone({d.U(0.1, lx / 2 - kZoneInset_m), d.U(-ly / 2 + kZoneInset_m, ly / 2 - kZoneInset_m)},
           d.U(-180.0, 180.0));
    if (!LoosePieces(d, d.I(0, 2), d.I(0, 2), {-lx / 2 + 0.07, -ly / 2 + 0.07},
                     {-0.1, ly / 2 - 0.07}))
      return out.ambiguous = true, out;
    out.comment = fmt::format("the goal on the {:.3f} m table the robot stands on", h);
    out.answer = {true, "the goal zone lies on the table the robot stands on: nothing to build"};
  } else {
    const Position2 start(0.0, 0.0);
    d.Robot(start, yaw, modules);
    d.KeepOutRobot(start, yaw, modules, 0.15);
    const double a = d.U(-kPi, kPi), r = d.U(0.9, 2.0);
    const Position2 goal = r * Position2(std::cos(a), std::sin(a));
    d.KeepOut(goal, 0.4);
    d.Zone(goal, d.U(-180.0, 180.0));
    if (!LoosePieces(d, d.I(0, 2), d.I(0, 2), {-1.0, -1.0}, {1.0, 1.0}))
      return out.ambiguous = true, out;
    // boxes on the floor, kept off the straight way to the goal
    const int n = d.I(0, 3);
    for (int i = 0; i < n; ++i) {
      const auto p = d.ClearSpot({-2.0, -2.0}, {2.0, 2.0}, 0.35, [&](const Position2& q) {
        const double t = std::clamp(q.dot(goal) / goal.squaredNorm(), 0.0, 1.0);
        return (q - t * goal).norm() > 0.6;
      });
      if (!p) break;
      d.Box("box", fmt::format("box_{}", i + 1), *p, {d.U(0.2, 0.4), d.U(0.2, 0.4), d.U(0.3, 0.7)},
            d.U(-180, 180), kBoxColors[d.I(0, 4)]);
    }
    out.comment = fmt::format("the goal on the floor {:.3f} m from the robot", r);
    out.answer = {true, "the goal zone lies on the floor the robot drives on: nothing to build"};
  }
  return out;
}

std::string FaultLines(bool drawer) {
  // the shipped rates: data/scenarios/experiment1.yaml (drawer) and experiment2.yaml (the rest);
  // a misplaced piece stays on its surface (an experimenter's error: the world's answer, worked
  // out from the pieces on each surface, holds whatever the set-up fault does)
  return drawer ? "faults:\n"
                  "  - {kind: perception.missed_detection, probability: 0.01}\n"
                  "  - {kind: perception.false_detection, probability: 0.004}\n"
                  "  - {kind: perception.feature_pose_error, probability: 0.003}\n"
                  "  - {kind: navigation.drift, probability: 0.006}\n"
                  "  - {kind: hardware.lost_command, probability: 0.018}\n"
                  "  - {kind: hardware.encoder_miscalibration, probability: 0.2}\n"
                  "  - {kind: setup.misplaced_object, probability: 0.05, magnitude: 2.0, "
                  "on_its_surface: "
                  "true}\n"
                  "  - {kind: perception.camera_miscalibration, probability: 0.45, magnitude: "
                  "2.0}\n"
                : "faults:\n"
                  "  - {kind: perception.missed_detection, probability: 0.01}\n"
                  "  - {kind: perception.false_detection, probability: 0.004}\n"
                  "  - {kind: perception.feature_pose_error, probability: 0.003}\n"
                  "  - {kind: navigation.drift, probability: 0.003}\n"
                  "  - {kind: hardware.lost_command, probability: 0.009}\n"
                  "  - {kind: hardware.encoder_miscalibration, probability: 0.15}\n"
                  "  - {kind: setup.misplaced_object, probability: 0.4, magnitude: 2.0, "
                  "on_its_surface: "
                  "true}\n"
                  "  - {kind: perception.camera_miscalibration, probability: 0.45, magnitude: "
                  "2.0}\n";
}

std::string BindingLines(bool drawer) {
  return drawer ? "bindings:\n"
                  "  sensors:\n"
                  "    pink_drawer: {seen: pink label}\n"
                  "    drawer_open: {done: open_drawer}\n"
                  "    on_drawer: {done: climb_drawer}\n"
                  "    second_drawer_open: {done: open_second_drawer}\n"
                  "  actions:\n"
                  "    explore: {explore: pink label}\n"
                  "    open_drawer: {open_drawer: 1}\n"
                  "    climb_drawer: {climb_onto: drawer 1}\n"
                  "    open_second_drawer: {open_drawer: 2}\n"
                  "    inspect: {inspect: drawer 2}\n"
                : "bindings:\n"
                  "  sensors:\n"
                  "    goal_seen: {seen: pink zone}\n"
                  "    in_goal_zone: {inside: pink zone}\n"
                  "  actions:\n"
                  "    explore: {explore: pink zone}\n"
                  "    go_to_goal: {go_to: pink zone}\n";
}

/** The planner's map covers 3 m around the start; the goal and the pieces must lie inside it. */
constexpr double kMapReach_m = 2.7;

}  // namespace

const char* WorldFamilyName(WorldFamily family) {
  switch (family) {
    case WorldFamily::kGap:
      return "gap";
    case WorldFamily::kLedge:
      return "ledge";
    case WorldFamily::kDrawer:
      return "drawer";
    case WorldFamily::kTwoStructures:
      return "two-structures";
    case WorldFamily::kNone:
      return "none";
  }
  return "unknown";
}

std::vector<WorldFamily> AllWorldFamilies() {
  return {WorldFamily::kGap, WorldFamily::kLedge, WorldFamily::kDrawer, WorldFamily::kTwoStructures,
          WorldFamily::kNone};
}

WorldFamily ParseWorldFamily(const std::string& name) {
  std::vector<std::string> names;
  for (const WorldFamily f : AllWorldFamilies()) {
    if (name == WorldFamilyName(f)) return f;
    names.push_back(WorldFamilyName(f));
  }
  throw InputError(
      fmt::format("unknown world family '{}' (known: {})", name, fmt::join(names, ", ")));
}

void CheckGenerateOptions(const GenerateOptions& o) {
  const auto range = [](const char* what, double lo, double hi) {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo > 0 && lo <= hi))
      throw InputError(
          fmt::format("{}: the range [{}, {}] m is empty or not positive", what, lo, hi));
  };
  range("gap widths", o.gap_min_m, o.gap_max_m);
  range("surface heights", o.surface_min_m, o.surface_max_m);
  range("ledge heights", o.ledge_min_m, o.ledge_max_m);
  if (!(o.room_m > 0) || !std::isfinite(o.room_m))
    throw InputError(fmt::format("room: must be positive, got {} m", o.room_m));
  if (o.max_pieces_per_kind < 0 || o.max_pieces_per_kind > 12)
    throw InputError(fmt::format("pieces per kind: must be 0..12, got {}", o.max_pieces_per_kind));
  // the largest extent each family needs (its surfaces, the robot's approach, the map)
  if (o.gap_min_m + 0.8 + 0.6 > o.room_m)
    throw InputError(fmt::format(
        "a gap of at least {} m between surfaces at least 0.8 m and 0.6 m long does not fit in a "
        "{} m room",
        o.gap_min_m, o.room_m));
  if (o.gap_min_m > kMapReach_m - 1.0)
    throw InputError(fmt::format("a gap of at least {} m puts the goal beyond the robot's {} m map",
                                 o.gap_min_m, kMapReach_m));
  if (o.surface_min_m < 0.2)
    throw InputError(fmt::format(
        "surface heights from {} m: the gap family's surfaces are at least 0.2 m high (lower "
        "ones are a ledge, a different question)",
        o.surface_min_m));
  if (o.ledge_max_m > 0.6)
    throw InputError(
        fmt::format("ledge heights up to {} m: at most 0.6 m (a ramp of 8 wedges)", o.ledge_max_m));
  if (o.room_m < 3.5)
    throw InputError(fmt::format("a {} m room: every family needs at least 3.5 m", o.room_m));
}

WorldAnswer AnswerGap(double gap_m, int wedges, int blocks) {
  if (gap_m < kRollOver_m)
    return {true, fmt::format("the {:.3f} m gap is narrower than the wheels' {:.0f} mm span: "
                              "the robot rolls over it",
                              gap_m, kRollOver_m * 1000)};
  const double support = library::kMinBridgeSupport_m;
  const double max_len = Design().max_bridge_length_m;
  if (wedges < 2)
    return {false, fmt::format("a bridge over the {:.3f} m gap needs two wedges (up and down); the "
                               "robot's side has {}",
                               gap_m, wedges)};
  for (int k = 0; k <= std::min(blocks, kMaxBridgeBlocks); ++k) {
    const double length = 2 * kPiece_m + k * kPiece_m;
    if (length > max_len + 1e-9) break;
    if (gap_m <= length - 2 * support + 1e-9)
      return {true, fmt::format("a bridge of two wedges and {} block{} ({:.0f} mm) rests at least "
                                "{:.0f} mm on each side of the {:.3f} m gap",
                                k, k == 1 ? "" : "s", length * 1000, support * 1000, gap_m)};
  }
  if (gap_m > max_len - 2 * support)
    return {false, fmt::format("no bridge of at most {:.0f} mm (paper §III-B) rests {:.0f} mm on "
                               "each side of the {:.3f} m gap",
                               max_len * 1000, support * 1000, gap_m)};
  const int k = std::min(blocks, kMaxBridgeBlocks);
  return {false,
          fmt::format("the longest bridge the robot's pieces make (two wedges, {} block{}, {:.0f} "
                      "mm) spans at most {:.3f} m; the gap is {:.3f} m",
                      k, k == 1 ? "" : "s", (2 + k) * kPiece_m * 1000,
                      (2 + k) * kPiece_m - 2 * support, gap_m)};
}

bool RampTopReaches(int wedges, double surface_m) {
  const double top = wedges * kPiece_m;
  return Design().RampTopReaches(top, surface_m);
}

WorldAnswer AnswerLedge(double h, int modules, int wedges, int blocks, int assembled_wedges) {
  if (modules >= kClimbModules && h <= kClimbUnaided_m + 1e-9)
    return {true, fmt::format("Proboscis ({} modules) climbs the {:.3f} m ledge unaided (design "
                              "library: up to {:.2f} m)",
                              kClimbModules, h, kClimbUnaided_m)};
  // the window is narrower than a wedge's rise: one ramp height at most reaches the ledge
  const int n = static_cast<int>(std::lround(h / kPiece_m));
  const auto reaches = [&](int wedges_n) { return wedges_n >= 1 && RampTopReaches(wedges_n, h); };
  const std::string window =
      fmt::format("within the step climbRamp takes ({:.3f} m up, {:.3f} m down) of",
                  Design().max_top_rise_m, Design().max_top_drop_m);
  if (assembled_wedges > 0 && reaches(assembled_wedges))
    return {true, fmt::format("the assembled ramp of {} wedges ({:.2f} m) ends {} the {:.3f} m "
                              "ledge",
                              assembled_wedges, assembled_wedges * kPiece_m, window, h)};
  if (!reaches(n)) {
    return {false,
            fmt::format("the {:.3f} m ledge is too high to drive onto, {} and no ramp's top (a "
                        "multiple of {:.2f} m) ends {} it",
                        h,
                        modules >= kClimbModules
                            ? "too high for Proboscis"
                            : fmt::format("no configuration of {} modules climbs a ledge", modules),
                        kPiece_m, window)};
  }
  if (wedges >= n && blocks >= RampBlocks(n))
    return {true, fmt::format(
                      "{} ends {} the {:.3f} m ledge",
                      n == 1 ? std::string("a ramp of one wedge")
                             : fmt::format("a ramp of {} wedges on stacks of 0..{} blocks "
                                           "({} block{})",
                                           n, n - 1, RampBlocks(n), RampBlocks(n) == 1 ? "" : "s"),
                      window, h)};
  return {false, fmt::format("the {:.3f} m ledge needs a ramp of {}{}; the robot's ground has {} "
                             "loose{}",
                             h, Pieces(n, RampBlocks(n)),
                             modules >= kClimbModules ? " (too high for Proboscis)" : "",
                             Pieces(wedges, blocks),
                             assembled_wedges > 0
                                 ? fmt::format(" and an assembled ramp of {} wedges that does not "
                                               "fit it",
                                               assembled_wedges)
                                 : "")};
}

WorldAnswer AnswerDrawer(const DrawerQuestion& q) {
  const double b1 = q.lowest_bottom_m, t1 = b1 + q.lowest_height_m;
  if (!(b1 < kArmHigh_m && t1 > kArmLow_m))
    return {false, fmt::format("the lowest drawer's front ({:.3f}-{:.3f} m) is out of the arm's "
                               "{:.2f}-{:.2f} m band",
                               b1, t1, kArmLow_m, kArmHigh_m)};
  if (q.lowest_contents_m <= 0.0)
    return {false, "the lowest drawer is empty: no ledge of contents to climb onto"};
  if (q.lowest_contents_m < q.lowest_height_m - kFullDrawer_m - 1e-9)
    return {false, fmt::format("the lowest drawer's contents ({:.3f} m) lie below its walls: no "
                               "ledge of contents to climb onto",
                               q.lowest_contents_m)};
  const double ledge = b1 + q.lowest_contents_m;
  // onto the contents from the drawer's side, over its walls (2 cm under its top: no higher than
  // full contents), or from its open end, over the front panel (its top t1) and down onto them
  WorldAnswer climb = AnswerLedge(ledge, q.modules, q.wedges, q.blocks, q.assembled_wedges);
  if (!climb.feasible && t1 - ledge <= Design().max_top_drop_m + 1e-9) {
    const WorldAnswer front = AnswerLedge(t1, q.modules, q.wedges, q.blocks, q.assembled_wedges);
    if (front.feasible)
      climb = {true, fmt::format("over the front panel's top ({:.3f} m): {}", t1, front.reason)};
  }
  if (!climb.feasible) return {false, "onto the lowest drawer's contents: " + climb.reason};
  const double b2 = q.second_bottom_m, t2 = b2 + q.second_height_m;
  if (!(b2 < ledge + kArmHigh_m && t2 > ledge + kArmLow_m))
    return {false, fmt::format("the second drawer's front ({:.3f}-{:.3f} m) is out of the arm's "
                               "band from the contents' top ({:.3f}-{:.3f} m)",
                               b2, t2, ledge + kArmLow_m, ledge + kArmHigh_m)};
  return {true, "onto the lowest drawer's contents: " + climb.reason +
                    fmt::format("; the second drawer's front ({:.3f}-{:.3f} m) is in the arm's "
                                "band from there",
                                b2, t2)};
}

std::filesystem::path ShippedTaskDir() {
  return library::DesignLibrary::ShippedDir().parent_path() / "tasks";
}

GeneratedWorld GenerateWorld(WorldFamily family, std::uint64_t seed,
                             const GenerateOptions& options) {
  CheckGenerateOptions(options);
  GeneratedWorld g;
  g.family = family;
  g.seed = seed;
  g.name = fmt::format("{}-{}", WorldFamilyName(family), seed);
  // one stream per family and seed; one sub-stream per draw
  Rng base(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(family) + 1);
  std::string last_problem = "none";
  for (int attempt = 0; attempt <= options.max_redraws; ++attempt) {
    Rng rng = base.Fork(static_cast<std::uint64_t>(attempt));
    const double half = options.room_m / 2;
    const Pose2 frame(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), rng.Uniform(-kPi, kPi));
    Draft d(&rng, frame);
    Drawn drawn;
    switch (family) {
      case WorldFamily::kGap:
        drawn = DrawGap(d, options);
        break;
      case WorldFamily::kLedge:
        drawn = DrawLedge(d, options);
        break;
      case WorldFamily::kDrawer:
        drawn = DrawDrawer(d, options);
        break;
      case WorldFamily::kTwoStructures:
        drawn = DrawTwo(d, options);
        break;
      case WorldFamily::kNone:
        drawn = DrawNone(d, options);
        break;
    }
    d.Finish();
    if (drawn.ambiguous) {
      last_problem = "the answer changes within the margin, or the objects do not fit";
      continue;
    }
    if (d.reach() > half) {
      last_problem = fmt::format("an object {:.2f} m from the centre of the {} m room", d.reach(),
                                 options.room_m);
      continue;
    }
    if (d.from_start() > kMapReach_m) {
      last_problem =
          fmt::format("an object {:.2f} m from the robot's start, beyond its map", d.from_start());
      continue;
    }
    const bool drawer = family == WorldFamily::kDrawer;
    std::string y;
    y += fmt::format(
        "# A generated world (rampart scenario generate {} --seed {}; "
        "docs/generated-worlds.md):\n# {}.\n",
        WorldFamilyName(family), seed, drawn.comment);
    y += fmt::format("name: {}\nseed: {}\ntask: {}\ntime_limit_s: {}\n", g.name, seed, drawn.task,
                     drawn.time_limit_s);
    y += fmt::format("expect: {}\nexpect_reason: {}\n",
                     drawn.answer.feasible ? "complete" : "cannot", Quote(drawn.answer.reason));
    y += "world:\n  floor_color: [150, 150, 160]\n  objects:\n" + d.lines();
    y += d.robot();
    y += fmt::format("materials: [{}]\n", fmt::join(d.materials(), ", "));
    y += drawn.raised_camera ? "sensors:\n  front: {width: 320, height: 240, mount_height: 0.30}\n"
                             : "sensors:\n  front: {width: 320, height: 240}\n";
    y += FaultLines(drawer);
    y += BindingLines(drawer);
    try {
      const Scenario s = ParseScenario(y, g.name + ".yaml", options.base_dir);
      if (!s.expect || s.expect->feasible != drawn.answer.feasible)
        throw InternalError("a generated world lost its expectation");
    } catch (const InputError& e) {
      last_problem = e.what();
      continue;
    }
    g.yaml = std::move(y);
    g.answer = drawn.answer;
    g.redraws = attempt;
    return g;
  }
  throw InputError(
      fmt::format("{} worlds: no valid world in {} draws from these ranges (the last problem: {})",
                  WorldFamilyName(family), options.max_redraws + 1, last_problem));
}

}  // namespace rampart::sim
