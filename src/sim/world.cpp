#include "rampart/sim/world.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace rampart::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// world -> local (origin at the centre of the bottom face, x along yaw)
Eigen::Vector3d ToLocal(const Solid& s, const Eigen::Vector3d& p) {
  const double c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
  const double dx = p.x() - s.center.x(), dy = p.y() - s.center.y();
  return {c * dx + sn * dy, -sn * dx + c * dy, p.z() - s.z_bottom_m};
}
Eigen::Vector3d DirToWorld(const Solid& s, const Eigen::Vector3d& d) {
  const double c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
  return {c * d.x() - sn * d.y(), sn * d.x() + c * d.y(), d.z()};
}

using Planes = ConvexPlanes;

Planes PlanesOf(const Solid& s) {
  Planes P;
  P.cos_yaw = std::cos(s.yaw_rad);
  P.sin_yaw = std::sin(s.yaw_rad);
  {
    const double hx = s.size_m.x() / 2, hy = s.size_m.y() / 2;
    const double ex = std::abs(P.cos_yaw) * hx + std::abs(P.sin_yaw) * hy;
    const double ey = std::abs(P.sin_yaw) * hx + std::abs(P.cos_yaw) * hy;
    P.aabb_min = {s.center.x() - ex, s.center.y() - ey, s.z_bottom_m};
    P.aabb_max = {s.center.x() + ex, s.center.y() + ey, s.z_top_m()};
  }
  const double hx = s.size_m.x() / 2, hy = s.size_m.y() / 2, sz = s.size_m.z();
  auto add = [&](Eigen::Vector3d n, double d) {
    P.n[P.count] = n;
    P.d[P.count] = d;
    ++P.count;
  };
  add({0, 0, -1}, 0);
  add({0, 1, 0}, hy);
  add({0, -1, 0}, hy);
  add({1, 0, 0}, hx);
  if (s.shape == Shape::kBox) {
    add({-1, 0, 0}, hx);
    add({0, 0, 1}, sz);
  } else {
    // incline z <= sz * (x + hx) / (2 hx)  <=>  -sz x + 2hx z <= sz hx
    const Eigen::Vector3d n(-sz, 0, 2 * hx);
    const double len = n.norm();
    add(n / len, sz * hx / len);
  }
  return P;
}

// Ray/convex-polyhedron intersection (Haines, Graphics Gems II): entering t and the entering plane,
// with each plane's offset d_i - n_i . o precomputed for the ray's origin (a caster computes them
// once per origin; the arithmetic is the same either way, so the same bits).
bool IntersectConvexFrom(const Planes& P, const std::array<double, 6>& offset,
                         const Eigen::Vector3d& d, double* t_hit, int* plane_hit) {
  double t_near = -kInf, t_far = kInf;
  int near_plane = -1;
  for (int i = 0; i < P.count; ++i) {
    const double vn = P.n[i].dot(d);
    const double vd = offset[i];
    if (std::abs(vn) < 1e-15) {
      if (vd < 0) return false;  // parallel and outside
      continue;
    }
    const double t = vd / vn;
    if (vn < 0) {  // entering
      if (t > t_near) {
        t_near = t;
        near_plane = i;
      }
    } else if (t < t_far) {
      t_far = t;
    }
    if (t_near > t_far) return false;
  }
  if (near_plane < 0) return false;
  *t_hit = t_near;
  *plane_hit = near_plane;
  return true;
}

bool IntersectConvex(const Planes& P, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                     double* t_hit, int* plane_hit) {
  std::array<double, 6> offset{};
  for (int i = 0; i < P.count; ++i) offset[i] = P.d[i] - P.n[i].dot(o);
  return IntersectConvexFrom(P, offset, d, t_hit, plane_hit);
}

// margin of the conservative cone tests: far beyond the rounding of the rays' directions (1e-16)
constexpr double kConeMargin_m = 1e-6;

// The cone's sides as inward unit normals through its apex; returns how many are not degenerate.
int ConeSides(const std::array<Eigen::Vector3d, 4>& edges, std::array<Eigen::Vector3d, 4>* side) {
  const Eigen::Vector3d inside = edges[0] + edges[1] + edges[2] + edges[3];
  int sides = 0;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d n = edges[i].cross(edges[(i + 1) % 4]);
    const double len = n.norm();
    if (!(len > 1e-12)) continue;  // degenerate side: it culls nothing
    n /= len;
    if (n.dot(inside) < 0) n = -n;
    (*side)[sides++] = n;
  }
  return sides;
}

// tag36h11 images, 10 x 10 cells each, computed once for every code.
struct TagTable {
  int count = 0;
  std::vector<std::uint8_t> white;  // count * 100
};

const TagTable& Tags() {
  static TagTable table;
  static std::once_flag once;
  std::call_once(once, [] {
    apriltag_family_t* fam = tag36h11_create();
    table.count = static_cast<int>(fam->ncodes);
    table.white.assign(static_cast<std::size_t>(table.count) * 100, 1);
    for (int id = 0; id < table.count; ++id) {
      image_u8_t* im = apriltag_to_image(fam, id);
      for (int r = 0; r < 10 && r < im->height; ++r) {
        for (int c = 0; c < 10 && c < im->width; ++c) {
          table.white[static_cast<std::size_t>(id) * 100 + r * 10 + c] =
              im->buf[r * im->stride + c] > 127 ? 1 : 0;
        }
      }
      image_u8_destroy(im);
    }
    tag36h11_destroy(fam);
  });
  return table;
}

// The first renderer's albedo and label lookup, kept verbatim for World::CastBruteForce.
Rgb8 ReferenceAlbedo(const Solid& s, const Eigen::Vector3d& p_world, const Eigen::Vector3d& n_local,
                     int* tag);
int ReferenceLabelAt(const std::vector<Label>& labels, const Eigen::Vector3d& p,
                     const Eigen::Vector3d& n);

}  // namespace

bool World::TagCellIsWhite(int id, int col, int row) {
  const TagTable& t = Tags();
  if (id < 0 || id >= t.count || col < 0 || row < 0 || col > 9 || row > 9) return true;
  return t.white[static_cast<std::size_t>(id) * 100 + row * 10 + col] != 0;
}

std::optional<double> Solid::TopAt(const Position2& p) const {
  const Eigen::Vector3d l = ToLocal(*this, {p.x(), p.y(), 0.0});
  const double hx = size_m.x() / 2, hy = size_m.y() / 2;
  if (std::abs(l.x()) > hx || std::abs(l.y()) > hy) return std::nullopt;
  if (shape == Shape::kBox) return z_top_m();
  return z_bottom_m + size_m.z() * (l.x() + hx) / size_m.x();
}

std::array<Position2, 4> Solid::FootprintCorners() const {
  const double hx = size_m.x() / 2, hy = size_m.y() / 2;
  const Pose2 pose(center, yaw_rad);
  return {pose * Position2(-hx, -hy), pose * Position2(hx, -hy), pose * Position2(hx, hy),
          pose * Position2(-hx, hy)};
}

Solid RobotBody(const Pose2& pose, int modules) {
  Solid body;
  const double length = paper::kSensorBodyLength_m + modules * paper::kModuleSide_m;
  body.center = pose * Position2(paper::kSensorBodyLength_m / 2 - length / 2, 0.0);
  body.yaw_rad = pose.yaw();
  body.size_m = {length, paper::kModuleSide_m, paper::kModuleSide_m - 0.01};
  return body;
}

bool FootprintsOverlap(const Solid& a, const Solid& b, double shrink_m) {
  const auto ca = a.FootprintCorners(), cb = b.FootprintCorners();
  auto separated_along = [&](const Position2& axis) {
    double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
    for (const auto& p : ca) {
      amin = std::min(amin, p.dot(axis));
      amax = std::max(amax, p.dot(axis));
    }
    for (const auto& p : cb) {
      bmin = std::min(bmin, p.dot(axis));
      bmax = std::max(bmax, p.dot(axis));
    }
    return amax - shrink_m <= bmin + shrink_m || bmax - shrink_m <= amin + shrink_m;
  };
  for (const Solid* s : {&a, &b}) {
    const Position2 ux(std::cos(s->yaw_rad), std::sin(s->yaw_rad));
    const Position2 uy(-ux.y(), ux.x());
    if (separated_along(ux) || separated_along(uy)) return false;
  }
  return true;
}

bool SolidsOverlap(const Solid& a, const Solid& b) {
  constexpr double kTol = 1e-3;
  if (a.z_top_m() - kTol <= b.z_bottom_m || b.z_top_m() - kTol <= a.z_bottom_m) return false;
  return FootprintsOverlap(a, b, kTol);
}

SetDown SetDownAlongMove(const World& world, int piece, const Position2& move, double turn_rad,
                         double clearance_m, bool on_its_surface) {
  const auto& solids = world.solids();
  const auto self = std::find_if(solids.begin(), solids.end(),
                                 [piece](const Solid& s) { return s.piece == piece; });
  RAMPART_DEMAND(self != solids.end(), "no piece {}", piece);
  constexpr double kTol = 1e-3;  // as SolidsOverlap
  std::vector<const Solid*> apart, touching;
  for (const Solid& s : solids) {
    if (s.piece < 0 || s.piece == piece) continue;
    if (self->z_top_m() - kTol <= s.z_bottom_m || s.z_top_m() - kTol <= self->z_bottom_m) continue;
    (FootprintsOverlap(*self, s, -clearance_m / 2) ? touching : apart).push_back(&s);
  }
  SetDown out;
  auto clear = [&](double t) {
    Solid moved = *self;
    moved.center += t * move;
    moved.yaw_rad += t * turn_rad;
    for (const Solid* s : apart) {
      if (FootprintsOverlap(moved, *s, -clearance_m / 2)) {
        if (t == 1.0) out.overlapped = s->piece;
        return false;
      }
    }
    for (const Solid* s : touching) {
      if (SolidsOverlap(moved, *s)) {
        if (t == 1.0) out.overlapped = s->piece;
        return false;
      }
    }
    if (on_its_surface) {
      const double z = self->z_bottom_m;
      std::vector<Position2> at = {moved.center};
      // the corners a hair inside (as the scenario reader rests a piece: 0.98 of the way)
      for (const Position2& c : moved.FootprintCorners())
        at.push_back(moved.center + 0.98 * (c - moved.center));
      for (const Position2& p : at) {
        if (std::abs(world.SupportBelow(p, z + kTol) - z) > kTol) {
          if (t == 1.0) out.left_surface = true;
          return false;
        }
      }
      for (const Solid& s : solids) {
        if (s.piece < 0 && SolidsOverlap(moved, s)) {
          if (t == 1.0) out.left_surface = true;
          return false;
        }
      }
    }
    return true;
  };
  if (clear(1.0)) return out;
  double lo = 0.0, hi = 1.0;
  for (int k = 99; k > 0; --k) {
    if (clear(k / 100.0)) {
      lo = k / 100.0;
      hi = (k + 1) / 100.0;
      break;
    }
  }
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (clear(mid) ? lo : hi) = mid;
  }
  out.fraction = lo;
  return out;
}

World::World(WorldModel model) : model_(std::move(model)) {
  RAMPART_DEMAND(model_.initial_pieces.size() == model_.pieces.size(), "{} pieces, {} poses",
                 model_.pieces.size(), model_.initial_pieces.size());
  state_.pieces = model_.initial_pieces;
  state_.drawer_open_m.resize(model_.desks.size());
  for (std::size_t i = 0; i < model_.desks.size(); ++i) {
    state_.drawer_open_m[i].assign(model_.desks[i].drawers.size(), 0.0);
  }
  Rebuild();
}

void World::Rebuild() {
  solids_.clear();
  for (const Solid& s : model_.fixed)
    if (!s.hidden) solids_.push_back(s);
  for (std::size_t di = 0; di < model_.desks.size(); ++di) {
    const Desk& desk = model_.desks[di];
    Solid cab;
    cab.center = desk.center;
    cab.z_bottom_m = desk.z_bottom_m;
    cab.size_m = desk.size_m;
    cab.yaw_rad = desk.yaw_rad;
    cab.color = desk.color;
    cab.object = desk.object;
    solids_.push_back(cab);
    const Pose2 frame(desk.center, desk.yaw_rad);
    const double sx = desk.size_m.x(), sy = desk.size_m.y();
    const double depth = sx - 0.03, width = sy - 0.04;
    for (std::size_t k = 0; k < desk.drawers.size(); ++k) {
      const Drawer& dr = desk.drawers[k];
      const double o = state_.drawer_open_m[di][k];
      const double z0 = desk.z_bottom_m + dr.bottom_m;
      auto part = [&](double x0, double x1, double y0, double y1, double zb, double h, Rgb8 col) {
        Solid s;
        s.kind = SolidKind::kDrawerPart;
        s.center = frame * Position2((x0 + x1) / 2, (y0 + y1) / 2);
        s.z_bottom_m = zb;
        s.size_m = {x1 - x0, y1 - y0, h};
        s.yaw_rad = desk.yaw_rad;
        s.color = col;
        s.object = desk.object;
        solids_.push_back(s);
      };
      const Rgb8 front{static_cast<std::uint8_t>(std::min(255, desk.color.r + 25)),
                       static_cast<std::uint8_t>(std::min(255, desk.color.g + 25)),
                       static_cast<std::uint8_t>(std::min(255, desk.color.b + 25))};
      const double xf = sx / 2 + o;  // front face of the drawer box
      part(xf, xf + 0.02, -(sy - 0.01) / 2, (sy - 0.01) / 2, z0, dr.height_m, front);
      if (o > 1e-3) {
        const double xb = xf - depth;
        const double wall = std::max(0.02, dr.height_m - 0.02);
        part(xb, xf, -width / 2, width / 2, z0, 0.01, desk.color);                        // bottom
        part(xb, xf, -width / 2, -width / 2 + 0.01, z0 + 0.01, wall - 0.01, desk.color);  // sides
        part(xb, xf, width / 2 - 0.01, width / 2, z0 + 0.01, wall - 0.01, desk.color);
        part(xb, xb + 0.01, -width / 2 + 0.01, width / 2 - 0.01, z0 + 0.01, wall - 0.01,
             desk.color);  // back
        if (dr.contents_m > 0.01) {
          part(xb + 0.01, xf, -width / 2 + 0.01, width / 2 - 0.01, z0 + 0.01, dr.contents_m - 0.01,
               Rgb8{225, 220, 200});
        }
      }
    }
  }
  for (std::size_t i = 0; i < model_.pieces.size(); ++i) {
    const PieceSpec& spec = model_.pieces[i];
    const PiecePose& pose = state_.pieces[i];
    Solid s;
    s.shape = spec.kind == SolidKind::kWedge ? Shape::kWedge : Shape::kBox;
    s.kind = spec.kind;
    s.center = pose.center;
    s.z_bottom_m = pose.z_bottom_m;
    s.size_m = spec.size_m;
    s.yaw_rad = pose.yaw_rad;
    s.color = spec.color;
    s.tag_id = spec.tag_id;
    s.object = spec.object;
    s.piece = static_cast<int>(i);
    solids_.push_back(s);
  }
  planes_.clear();
  planes_.reserve(solids_.size());
  for (const Solid& s : solids_) planes_.push_back(PlanesOf(s));
  label_v_.clear();
  for (const Label& label : model_.labels) label_v_.push_back(label.normal.cross(label.axis_u));
}

int World::PieceWithTag(int tag_id) const {
  for (std::size_t i = 0; i < model_.pieces.size(); ++i) {
    if (model_.pieces[i].tag_id == tag_id) return static_cast<int>(i);
  }
  return -1;
}

std::optional<RayHit> World::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                  double t_min, double t_max, int skip_piece) const {
  return RayCaster(*this, origin).Cast(dir, t_min, t_max, skip_piece);
}

RayHit World::MakeHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t,
                      bool floor, int solid, int plane) const {
  RayHit hit;
  hit.t = t;
  hit.point = origin + t * dir;
  if (floor) {
    hit.normal = {0, 0, 1};
    hit.albedo = model_.floor_color;
  } else {
    const Planes& P = planes_[solid];
    const Eigen::Vector3d& n = P.n[plane];
    hit.solid = solid;
    // DirToWorld with the solid's cos/sin computed once (the same values)
    hit.normal = {P.cos_yaw * n.x() - P.sin_yaw * n.y(), P.sin_yaw * n.x() + P.cos_yaw * n.y(),
                  n.z()};
    hit.albedo = Albedo(solid, hit.point, n, &hit.tag_id);
  }
  hit.label = LabelAt(hit.point, hit.normal);
  if (hit.label >= 0) hit.albedo = model_.labels[hit.label].color;
  return hit;
}

namespace {

// The colour of a tagged solid at local point l on the face of local normal n_local: the tag's cell
// (black or white, *tag set) or the solid's colour. Shared by Albedo and the reference renderer's.
Rgb8 TagAlbedo(const Solid& s, const Eigen::Vector3d& l, const Eigen::Vector3d& n_local, int* tag) {
  double along, lateral = l.y();
  if (s.shape == Shape::kBox) {
    if (n_local.z() < 0.99) return s.color;  // tag on the top face only
    along = l.x();
  } else {
    if (n_local.z() < 0.5 || n_local.x() > -0.1) return s.color;  // the incline
    const Eigen::Vector3d e = Eigen::Vector3d(s.size_m.x(), 0, s.size_m.z()).normalized();
    along = (l - Eigen::Vector3d(0, 0, s.size_m.z() / 2)).dot(e);
  }
  // tag image: columns along the face's +x (up the incline), rows along -y; 7 mm cells
  const double cell = kTagImageSide_m / 10.0;
  const int col = static_cast<int>(std::floor((along + kTagImageSide_m / 2) / cell));
  const int row = static_cast<int>(std::floor((kTagImageSide_m / 2 - lateral) / cell));
  if (col < 0 || col > 9 || row < 0 || row > 9) return s.color;
  *tag = s.tag_id;
  return World::TagCellIsWhite(s.tag_id, col, row) ? Rgb8{235, 235, 235} : Rgb8{20, 20, 20};
}

}  // namespace

Rgb8 World::Albedo(int solid, const Eigen::Vector3d& p_world, const Eigen::Vector3d& n_local,
                   int* tag) const {
  const Solid& s = solids_[solid];
  if (s.tag_id < 0) return s.color;
  const Planes& P = planes_[solid];
  const double dx = p_world.x() - s.center.x(), dy = p_world.y() - s.center.y();
  const Eigen::Vector3d l(P.cos_yaw * dx + P.sin_yaw * dy, -P.sin_yaw * dx + P.cos_yaw * dy,
                          p_world.z() - s.z_bottom_m);
  return TagAlbedo(s, l, n_local, tag);
}

void World::SetLabelHidden(int index, bool hidden) {
  model_.labels.at(static_cast<std::size_t>(index)).hidden = hidden;
}

void World::SetObjectHidden(int object, bool hidden) {
  for (Solid& s : model_.fixed)
    if (s.object == object) s.hidden = hidden;
  Rebuild();
}

int World::LabelAt(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const {
  for (std::size_t i = 0; i < model_.labels.size(); ++i) {
    const Label& label = model_.labels[i];
    if (label.hidden || n.dot(label.normal) < 0.7) continue;
    const Eigen::Vector3d d = p - label.center;
    if (std::abs(d.dot(label.normal)) > 0.004) continue;
    const Eigen::Vector3d& v = label_v_[i];
    if (std::abs(d.dot(label.axis_u)) <= label.half_u_m && std::abs(d.dot(v)) <= label.half_v_m) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

RayCaster::RayCaster(const World& world, const Eigen::Vector3d& origin)
    : world_(&world), origin_(origin) {
  const std::size_t n = world.solids_.size();
  all_.resize(n);
  o_local_.resize(n);
  offset_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    all_[i] = static_cast<int>(i);
    const Solid& s = world.solids_[i];
    const Planes& P = world.planes_[i];
    const double dx = origin.x() - s.center.x(), dy = origin.y() - s.center.y();
    o_local_[i] = Eigen::Vector3d(P.cos_yaw * dx + P.sin_yaw * dy, -P.sin_yaw * dx + P.cos_yaw * dy,
                                  origin.z() - s.z_bottom_m);
    offset_[i].fill(0.0);
    for (int k = 0; k < P.count; ++k) offset_[i][k] = P.d[k] - P.n[k].dot(o_local_[i]);
  }
}

bool RayCaster::ConeMissesBox(const std::array<Eigen::Vector3d, 4>& edges, int i, double z_lo,
                              double z_hi) const {
  // The part of a downward cone between two heights is the convex hull of its edges' crossings of
  // those heights (the apex if the upper one is the origin's): a face plane of the solid's box with
  // all of them outside separates the two.
  constexpr double m = kConeMargin_m;
  const Solid& s = world_->solids_[i];
  const Planes& P = world_->planes_[i];
  const double oz = origin_.z();
  const double lo = std::max(z_lo, s.z_bottom_m) - m;
  const double hi = std::min({z_hi, s.z_top_m() + m, oz});
  if (hi < lo) return true;
  std::array<Eigen::Vector2d, 9> pts;
  int count = 0;
  auto add = [&](const Eigen::Vector3d& p) {
    const double dx = p.x() - s.center.x(), dy = p.y() - s.center.y();
    pts[count++] = {P.cos_yaw * dx + P.sin_yaw * dy, -P.sin_yaw * dx + P.cos_yaw * dy};
  };
  for (const double z : {lo, hi}) {
    if (z >= oz) {
      add(origin_);
      continue;
    }
    for (const Eigen::Vector3d& e : edges) add(origin_ + ((z - oz) / e.z()) * e);
  }
  const double hx = s.size_m.x() / 2 + m, hy = s.size_m.y() / 2 + m;
  bool px = true, nx = true, py = true, ny = true;
  for (int k = 0; k < count; ++k) {
    px = px && pts[k].x() > hx;
    nx = nx && pts[k].x() < -hx;
    py = py && pts[k].y() > hy;
    ny = ny && pts[k].y() < -hy;
  }
  return px || nx || py || ny;
}

bool RayCaster::PyramidMissesBox(int i, const std::array<Eigen::Vector3d, 4>& q) const {
  // the rays from the origin to the crossings q: their convex hull, separated from the solid's
  // box by one of its face planes with m to spare
  constexpr double m = kConeMargin_m;
  const Solid& s = world_->solids_[i];
  const Planes& P = world_->planes_[i];
  const double hx = s.size_m.x() / 2 + m, hy = s.size_m.y() / 2 + m, sz = s.size_m.z() + m;
  bool px = true, nx = true, py = true, ny = true, pz = true, nz = true;
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector3d& p = k < 4 ? q[k] : origin_;
    const double dx = p.x() - s.center.x(), dy = p.y() - s.center.y();
    const double x = P.cos_yaw * dx + P.sin_yaw * dy, y = -P.sin_yaw * dx + P.cos_yaw * dy;
    const double z = p.z() - s.z_bottom_m;
    px = px && x > hx;
    nx = nx && x < -hx;
    py = py && y > hy;
    ny = ny && y < -hy;
    pz = pz && z > sz;
    nz = nz && z < -m;
  }
  return px || nx || py || ny || pz || nz;
}

std::optional<UniformSurface> RayCaster::UniformInCone(const std::array<Eigen::Vector3d, 4>& edges,
                                                       std::span<const int> candidates,
                                                       double t_min, double t_max) const {
  constexpr double m = kConeMargin_m;
  const std::optional<UniformSurface> no;
  const double oz = origin_.z();
  if (!(oz > m)) return no;
  bool down = true;
  for (const Eigen::Vector3d& e : edges) down = down && e.z() < -1e-9 * e.norm();
  // The surface: a face of a candidate that every ray of the cone enters the solid by — each
  // edge crosses the face's plane (from outside) inside every other half-space of the solid by
  // m, so each ray's crossing, in the convex hull of those, is too: every other entering plane is
  // crossed at least m earlier, every leaving one later, and the face is the entering plane
  // IntersectConvex returns — the nearest such; else the floor.
  int solid = -1, plane = -1;
  std::array<Eigen::Vector3d, 4> q;  // the crossings, world
  double reach = kInf;               // the farthest crossing's distance: the largest t
  for (const int i : candidates) {
    const Solid& s = world_->solids_[i];
    const Planes& P = world_->planes_[i];
    const Eigen::Vector3d& o = o_local_[i];
    for (int k = 0; k < P.count; ++k) {
      if (!(offset_[i][k] < -(t_min + m))) continue;  // the origin outside, beyond t_min
      std::array<Eigen::Vector3d, 4> ql;
      bool ok = true;
      for (int e = 0; e < 4 && ok; ++e) {
        const Eigen::Vector3d d(P.cos_yaw * edges[e].x() + P.sin_yaw * edges[e].y(),
                                -P.sin_yaw * edges[e].x() + P.cos_yaw * edges[e].y(), edges[e].z());
        const double vn = P.n[k].dot(d);
        if (!(vn < -1e-9 * d.norm())) {
          ok = false;
          break;
        }
        ql[e] = o + (offset_[i][k] / vn) * d;
        for (int j2 = 0; j2 < P.count && ok; ++j2) {
          ok = j2 == k || P.n[j2].dot(ql[e]) < P.d[j2] - m;
        }
      }
      if (!ok) continue;
      std::array<Eigen::Vector3d, 4> qw;
      double r = 0;
      for (int e = 0; e < 4; ++e) {
        const Eigen::Vector3d& l = ql[e];
        qw[e] = {s.center.x() + P.cos_yaw * l.x() - P.sin_yaw * l.y(),
                 s.center.y() + P.sin_yaw * l.x() + P.cos_yaw * l.y(), s.z_bottom_m + l.z()};
        r = std::max(r, (qw[e] - origin_).norm());
      }
      if (r < reach) {
        reach = r;
        solid = i;
        plane = k;
        q = qw;
      }
      break;  // a convex solid has one face that all the rays enter by
    }
  }
  if (solid < 0) {
    // the floor, at t = oz / -dir.z >= oz
    if (!down || !(oz > t_min + m)) return no;
    reach = 0;
    for (int e = 0; e < 4; ++e) {
      q[e] = origin_ + (-oz / edges[e].z()) * edges[e];
      reach = std::max(reach, (q[e] - origin_).norm());
    }
  } else {
    // above the floor: reached before it
    for (const Eigen::Vector3d& p : q) {
      if (!(p.z() > m)) return no;
    }
  }
  // the largest t over the cone is at a crossing (the distance is convex)
  if (!(reach < t_max - m)) return no;
  // no other candidate is met before the surface
  double qz_min = kInf;
  for (const Eigen::Vector3d& p : q) qz_min = std::min(qz_min, p.z());
  for (const int j : candidates) {
    if (j == solid || PyramidMissesBox(j, q)) continue;
    if (down && ConeMissesBox(edges, j, qz_min, oz)) continue;
    return no;
  }
  UniformSurface out;
  out.solid = solid;
  out.plane = plane;
  // the hit normal as MakeHit computes it
  Eigen::Vector3d normal(0, 0, 1);
  if (solid >= 0) {
    const Solid& s = world_->solids_[solid];
    const Planes& P = world_->planes_[solid];
    const Eigen::Vector3d& n = P.n[plane];
    normal = {P.cos_yaw * n.x() - P.sin_yaw * n.y(), P.sin_yaw * n.x() + P.cos_yaw * n.y(), n.z()};
    // the tag image (Albedo): on a block's top or a wedge's incline, in 7 mm cells; uniform when
    // the crossings are all in one cell, or all beyond one side of the image, by m
    const bool tagged_face =
        s.tag_id >= 0 &&
        (s.shape == Shape::kBox ? !(n.z() < 0.99) : !(n.z() < 0.5 || n.x() > -0.1));
    if (tagged_face) {
      const double cell = kTagImageSide_m / 10.0, half = kTagImageSide_m / 2;
      const Eigen::Vector3d incline = Eigen::Vector3d(s.size_m.x(), 0, s.size_m.z()).normalized();
      std::array<double, 4> col, row;
      bool a_lo = true, a_hi = true, l_lo = true, l_hi = true;
      for (int e = 0; e < 4; ++e) {
        const double dx = q[e].x() - s.center.x(), dy = q[e].y() - s.center.y();
        const Eigen::Vector3d l(P.cos_yaw * dx + P.sin_yaw * dy, -P.sin_yaw * dx + P.cos_yaw * dy,
                                q[e].z() - s.z_bottom_m);
        const double along = s.shape == Shape::kBox
                                 ? l.x()
                                 : (l - Eigen::Vector3d(0, 0, s.size_m.z() / 2)).dot(incline);
        const double lateral = l.y();
        a_lo = a_lo && along < -half - m;
        a_hi = a_hi && along > half + m;
        l_lo = l_lo && lateral < -half - m;
        l_hi = l_hi && lateral > half + m;
        col[e] = (along + half) / cell;
        row[e] = (half - lateral) / cell;
      }
      if (!(a_lo || a_hi || l_lo || l_hi)) {
        const double c0 = std::floor(col[0]), r0 = std::floor(row[0]);
        if (!(c0 >= 0 && c0 <= 9 && r0 >= 0 && r0 <= 9)) return no;
        for (int e = 0; e < 4; ++e) {
          const bool inside = col[e] > c0 + m / cell && col[e] < c0 + 1 - m / cell &&
                              row[e] > r0 + m / cell && row[e] < r0 + 1 - m / cell;
          if (!inside) return no;
        }
        out.tag = s.tag_id;
      }
    }
  }
  // The label LabelAt finds at the hit points, the surface's points in the cone: the convex hull
  // of the crossings q, each label's conditions linear in the point.
  for (std::size_t i = 0; i < world_->model_.labels.size(); ++i) {
    const Label& label = world_->model_.labels[i];
    if (label.hidden || normal.dot(label.normal) < 0.7) continue;
    const std::array<std::pair<const Eigen::Vector3d*, double>, 3> bands = {
        std::pair{&label.normal, 0.004}, std::pair{&label.axis_u, label.half_u_m},
        std::pair{&world_->label_v_[i], label.half_v_m}};
    bool all_in = true, all_out = false;
    for (const auto& [axis, half] : bands) {
      bool above = true, below = true;
      for (const Eigen::Vector3d& p : q) {
        const double f = (p - label.center).dot(*axis);
        all_in = all_in && std::abs(f) < half - m;
        above = above && f > half + m;
        below = below && f < -half - m;
      }
      all_out = all_out || above || below;
    }
    if (all_out) continue;
    if (!all_in) return no;
    out.label = static_cast<int>(i);
    break;
  }
  return out;
}

double RayCaster::SurfaceT(const UniformSurface& surface, const Eigen::Vector3d& dir) const {
  if (surface.solid < 0) return -origin_.z() / dir.z();  // the floor, as Cast
  // IntersectConvexFrom's t for the entering plane
  const Planes& P = world_->planes_[surface.solid];
  const Eigen::Vector3d d_local(P.cos_yaw * dir.x() + P.sin_yaw * dir.y(),
                                -P.sin_yaw * dir.x() + P.cos_yaw * dir.y(), dir.z());
  const double vn = P.n[surface.plane].dot(d_local);
  return offset_[surface.solid][surface.plane] / vn;
}

void RayCaster::SolidsInCone(const std::array<Eigen::Vector3d, 4>& edges,
                             std::vector<int>* out) const {
  out->clear();
  std::array<Eigen::Vector3d, 4> side;
  const int sides = ConeSides(edges, &side);
  bool down = true;
  for (const Eigen::Vector3d& e : edges) down = down && e.z() < -1e-9 * e.norm();
  // a solid is out when its whole bounding box is at least 1 um outside one side
  constexpr double kMargin_m = kConeMargin_m;
  for (std::size_t i = 0; i < world_->planes_.size(); ++i) {
    const Planes& P = world_->planes_[i];
    bool out_of_cone = false;
    for (int k = 0; k < sides && !out_of_cone; ++k) {
      const Eigen::Vector3d& n = side[k];
      double farthest = 0.0;  // max over the box's corners of n . (corner - origin)
      for (int a = 0; a < 3; ++a) {
        farthest += n[a] * ((n[a] > 0 ? P.aabb_max[a] : P.aabb_min[a]) - origin_[a]);
      }
      out_of_cone = farthest < -kMargin_m;
    }
    // a downward cone: also cut to the box's heights (the four sides alone keep boxes that the
    // cone passes beside, e.g. a table whose edge the camera looks over)
    if (!out_of_cone && down) out_of_cone = ConeMissesBox(edges, static_cast<int>(i), -kInf, kInf);
    if (!out_of_cone) out->push_back(static_cast<int>(i));
  }
}

std::optional<RayHit> RayCaster::Cast(const Eigen::Vector3d& dir, double t_min, double t_max,
                                      int skip_piece) const {
  return Cast(all_, dir, t_min, t_max, skip_piece);
}

std::optional<RayHit> RayCaster::Cast(std::span<const int> candidates, const Eigen::Vector3d& dir,
                                      double t_min, double t_max, int skip_piece) const {
  // World::CastBruteForce's loop over the candidates only, with the per-origin terms precomputed
  const Eigen::Vector3d& origin = origin_;
  double best = t_max;
  int best_solid = -1;
  int best_plane = -1;
  bool floor = false;
  if (dir.z() < -1e-12) {
    const double t = -origin.z() / dir.z();
    if (t > t_min && t <= best) {
      best = t;
      floor = true;
    }
  }
  const Eigen::Vector3d inv(1.0 / dir.x(), 1.0 / dir.y(), 1.0 / dir.z());
  for (const int i : candidates) {
    const Solid& s = world_->solids_[i];
    if (skip_piece >= 0 && s.piece == skip_piece) continue;
    const Planes& P = world_->planes_[i];
    double t0 = t_min, t1 = best;
    for (int a = 0; a < 3; ++a) {
      double ta = (P.aabb_min[a] - origin[a]) * inv[a];
      double tb = (P.aabb_max[a] - origin[a]) * inv[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (!(t0 <= t1)) continue;
    const Eigen::Vector3d d_local(P.cos_yaw * dir.x() + P.sin_yaw * dir.y(),
                                  -P.sin_yaw * dir.x() + P.cos_yaw * dir.y(), dir.z());
    double t;
    int plane;
    if (IntersectConvexFrom(P, offset_[i], d_local, &t, &plane) && t > t_min && t < best) {
      best = t;
      best_solid = i;
      best_plane = plane;
      floor = false;
    }
  }
  if (!floor && best_solid < 0) return std::nullopt;
  return world_->MakeHit(origin, dir, best, floor, best_solid, best_plane);
}

std::optional<RayHit> World::CastBruteForce(const Eigen::Vector3d& origin,
                                            const Eigen::Vector3d& dir, double t_min, double t_max,
                                            int skip_piece) const {
  double best = t_max;
  int best_solid = -1;
  int best_plane = -1;
  bool floor = false;
  if (dir.z() < -1e-12) {
    const double t = -origin.z() / dir.z();
    if (t > t_min && t <= best) {
      best = t;
      floor = true;
    }
  }
  const Eigen::Vector3d inv(1.0 / dir.x(), 1.0 / dir.y(), 1.0 / dir.z());
  for (std::size_t i = 0; i < solids_.size(); ++i) {
    const Solid& s = solids_[i];
    if (skip_piece >= 0 && s.piece == skip_piece) continue;
    const Planes& P = planes_[i];
    // bounding-box slab test first
    double t0 = t_min, t1 = best;
    for (int a = 0; a < 3; ++a) {
      double ta = (P.aabb_min[a] - origin[a]) * inv[a];
      double tb = (P.aabb_max[a] - origin[a]) * inv[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (!(t0 <= t1)) continue;
    const double dx = origin.x() - s.center.x(), dy = origin.y() - s.center.y();
    const Eigen::Vector3d o_local(P.cos_yaw * dx + P.sin_yaw * dy, -P.sin_yaw * dx + P.cos_yaw * dy,
                                  origin.z() - s.z_bottom_m);
    const Eigen::Vector3d d_local(P.cos_yaw * dir.x() + P.sin_yaw * dir.y(),
                                  -P.sin_yaw * dir.x() + P.cos_yaw * dir.y(), dir.z());
    double t;
    int plane;
    if (IntersectConvex(P, o_local, d_local, &t, &plane) && t > t_min && t < best) {
      best = t;
      best_solid = static_cast<int>(i);
      best_plane = plane;
      floor = false;
    }
  }
  if (!floor && best_solid < 0) return std::nullopt;
  RayHit hit;
  hit.t = best;
  hit.point = origin + best * dir;
  if (floor) {
    hit.normal = {0, 0, 1};
    hit.albedo = model_.floor_color;
  } else {
    const Solid& s = solids_[best_solid];
    const Eigen::Vector3d n_local = planes_[best_solid].n[best_plane];
    hit.solid = best_solid;
    hit.normal = DirToWorld(s, n_local);
    hit.albedo = ReferenceAlbedo(s, hit.point, n_local, &hit.tag_id);
  }
  hit.label = ReferenceLabelAt(model_.labels, hit.point, hit.normal);
  if (hit.label >= 0) hit.albedo = model_.labels[hit.label].color;
  return hit;
}

namespace {

Rgb8 ReferenceAlbedo(const Solid& s, const Eigen::Vector3d& p_world, const Eigen::Vector3d& n_local,
                     int* tag) {
  if (s.tag_id < 0) return s.color;
  const Eigen::Vector3d l = ToLocal(s, p_world);
  return TagAlbedo(s, l, n_local, tag);
}

int ReferenceLabelAt(const std::vector<Label>& labels, const Eigen::Vector3d& p,
                     const Eigen::Vector3d& n) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const Label& label = labels[i];
    if (label.hidden || n.dot(label.normal) < 0.7) continue;
    const Eigen::Vector3d d = p - label.center;
    if (std::abs(d.dot(label.normal)) > 0.004) continue;
    const Eigen::Vector3d v = label.normal.cross(label.axis_u);
    if (std::abs(d.dot(label.axis_u)) <= label.half_u_m && std::abs(d.dot(v)) <= label.half_v_m) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace

double World::SurfaceHeight(const Position2& p, int skip_assembly) const {
  return SupportBelow(p, kInf, skip_assembly);
}

double World::SupportBelow(const Position2& p, double below_z_m, int skip_assembly) const {
  double h = 0.0;
  for (const Solid& s : solids_) {
    if (s.piece >= 0) {
      const PiecePose& pp = state_.pieces[s.piece];
      if (pp.carried) continue;
      if (skip_assembly >= 0 && pp.assembly == skip_assembly) continue;
    }
    if (s.z_top_m() <= h) continue;
    const std::optional<double> top = s.TopAt(p);
    if (top && *top > h && *top <= below_z_m + 1e-9) h = *top;
  }
  return h;
}

}  // namespace rampart::sim
