#include "rampart/sim/render.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace rampart::sim {

planner::CameraIntrinsics FrontIntrinsics(const FrontCameraSpec& spec) {
  planner::CameraIntrinsics K;
  K.width = spec.width;
  K.height = spec.height;
  K.fx = K.fy = (spec.width / 2.0) / std::tan(spec.hfov_rad / 2.0);
  K.cx = (spec.width - 1) / 2.0;
  K.cy = (spec.height - 1) / 2.0;
  return K;
}

namespace {
// Standard normal samples for colour noise, drawn once from a fixed stream; a frame picks them with
// its own random bits (about four times cheaper than a normal draw per channel, and as
// reproducible).
const std::vector<float>& NormalTable() {
  static const std::vector<float> table = [] {
    Rng rng(0x5eed);
    std::vector<float> t(4096);
    for (float& x : t) x = static_cast<float>(rng.Normal());
    return t;
  }();
  return table;
}

double DownCameraHeight() { return paper::kSensorBodyHeight_m + paper::kDownCameraStem_m; }
}  // namespace

planner::CameraIntrinsics DownIntrinsics(const DownCameraSpec& spec) {
  // ground footprint x in [front, front + depth] ahead, y in [-width/2, width/2]
  const double h = DownCameraHeight();
  const double front = paper::kSensorBodyLength_m / 2.0;
  planner::CameraIntrinsics K;
  K.width = spec.width;
  K.height = spec.height;
  K.fx = spec.width * h / spec.footprint_width_m;
  K.fy = spec.height * h / spec.footprint_depth_m;
  K.cx = (spec.width - 1) / 2.0;
  // image row -0.5 (top edge) sees x = front + depth; camera y = -x_robot
  K.cy = -0.5 + K.fy * (front + spec.footprint_depth_m) / h;
  return K;
}

Eigen::Isometry3d FrontCameraInRobot(const FrontCameraSpec& spec) {
  const double c = std::cos(spec.pitch_down_rad), s = std::sin(spec.pitch_down_rad);
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);   // image right = robot right
  R.col(1) = Eigen::Vector3d(-s, 0, -c);  // image down
  R.col(2) = Eigen::Vector3d(c, 0, -s);   // optical axis, pitched down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(spec.mount_forward_m, 0, spec.mount_height_m);
  return T;
}

Eigen::Isometry3d DownCameraInRobot(const DownCameraSpec&) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = Eigen::Vector3d(-1, 0, 0);  // image down = backwards
  R.col(2) = Eigen::Vector3d(0, 0, -1);  // looking down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0, 0, DownCameraHeight());
  return T;
}

Eigen::Isometry3d RobotInWorld(const Pose2& pose, double z_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pose.yaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.x(), pose.y(), z_m);
  return T;
}

void Render(const World& world, const planner::CameraIntrinsics& K,
            const Eigen::Isometry3d& world_from_camera, const planner::DepthNoiseModel& noise,
            double color_noise, Rng& rng, const RenderEffects& effects, planner::ColorImage* color,
            planner::DepthImage* depth, int supersample) {
  const int W = K.width, H = K.height;
  if (color) {
    color->width = W;
    color->height = H;
    color->rgb.assign(static_cast<std::size_t>(W) * H * 3, 0);
  }
  if (depth) {
    depth->width = W;
    depth->height = H;
    depth->depth_m.assign(static_cast<std::size_t>(W) * H, std::numeric_limits<float>::quiet_NaN());
  }
  const Eigen::Matrix3d R = world_from_camera.linear();
  const Eigen::Vector3d origin = world_from_camera.translation();
  const Eigen::Vector3d light = Eigen::Vector3d(0.3, 0.4, 1.0).normalized();
  const Rgb8 sky{235, 240, 250};
  auto is_in = [](const std::vector<int>& v, int x) {
    return x >= 0 && std::find(v.begin(), v.end(), x) != v.end();
  };
  const double t_max = depth ? noise.max_m * 3.0 : 50.0;
  const std::vector<float>& table = NormalTable();
  // Acceleration (bit-identical to casting every solid, tests/sim/fast_render_test.cpp): the
  // per-origin work of every ray is done once (RayCaster), and the image is cut into cells (tiles
  // of kTile x kTile pixels; a tile not proven uniform is cut again into kSub x kSub cells), each
  // with the solids that the cone of its rays may meet (a pixel's rays lie within half a pixel of
  // its centre) and, when every ray of the cell provably hits one plain surface (UniformInCone),
  // the colour of that surface from one ray and each depth from the surface's plane alone. Pixels
  // are still visited in row order, so the noise draws come in the same order.
  constexpr int kTile = 16, kSub = 4, kSubs = kTile / kSub;
  enum : std::uint8_t { kNotUniform, kUniformUnknown, kUniform };
  struct Cell {
    std::vector<int> solids;
    std::uint8_t uniform = kNotUniform;  // not, proven but not yet cast, proven and cast
    UniformSurface surface;
    Rgb8 c;  // the colour and shade of each of its rays, when uniform
    double shade = 1.0;
    double acc[3] = {0, 0, 0};  // their sum over a pixel's rays
  };
  const RayCaster caster(world, origin);
  // the cell of pixels [u0, u1) x [v0, v1)
  auto make_cell = [&](int u0, int u1, int v0, int v1, Cell* cell) {
    const double a = u0 - 0.5, b = u1 - 0.5, c = v0 - 0.5, d = v1 - 0.5;
    const std::array<Eigen::Vector3d, 4> edges = {R * K.Ray(a, c), R * K.Ray(b, c), R * K.Ray(b, d),
                                                  R * K.Ray(a, d)};
    caster.SolidsInCone(edges, &cell->solids);
    if (const auto surface = caster.UniformInCone(edges, cell->solids, 1e-4, t_max)) {
      cell->uniform = kUniformUnknown;
      cell->surface = *surface;
    }
  };
  const int tiles_u = (W + kTile - 1) / kTile, tiles_v = (H + kTile - 1) / kTile;
  std::vector<Cell> tiles(static_cast<std::size_t>(tiles_u) * tiles_v);
  std::vector<int> first_sub(tiles.size(), -1);  // index into subs of a cut tile's first cell
  std::vector<Cell> subs;
  for (int tv = 0; tv < tiles_v; ++tv) {
    for (int tu = 0; tu < tiles_u; ++tu) {
      const std::size_t t = static_cast<std::size_t>(tv) * tiles_u + tu;
      const int u0 = tu * kTile, u1 = std::min(W, u0 + kTile);
      const int v0 = tv * kTile, v1 = std::min(H, v0 + kTile);
      make_cell(u0, u1, v0, v1, &tiles[t]);
      if (tiles[t].uniform != kNotUniform) continue;
      first_sub[t] = static_cast<int>(subs.size());
      subs.resize(subs.size() + kSubs * kSubs);
      for (int sv = 0; sv < kSubs; ++sv) {
        for (int su = 0; su < kSubs; ++su) {
          const int a = u0 + su * kSub, c = v0 + sv * kSub;
          if (a >= u1 || c >= v1) continue;  // outside the image: never visited
          make_cell(a, std::min(u1, a + kSub), c, std::min(v1, c + kSub),
                    &subs[first_sub[t] + sv * kSubs + su]);
        }
      }
    }
  }
  for (int v = 0; v < H; ++v) {
    const std::size_t row_tile0 = static_cast<std::size_t>(v / kTile) * tiles_u;
    for (int u = 0; u < W; ++u) {
      const std::size_t t = row_tile0 + u / kTile;
      Cell& cell = first_sub[t] < 0
                       ? tiles[t]
                       : subs[first_sub[t] + (v % kTile) / kSub * kSubs + (u % kTile) / kSub];
      const std::vector<int>& candidates = cell.solids;
      const int n = color ? std::max(1, supersample) : 1;
      double acc[3] = {0, 0, 0};
      std::uint8_t& uniform = cell.uniform;
      if (uniform == kUniformUnknown) {
        // the cell's first ray gives the colour of all (and is checked to be what was proven)
        const double du = n == 1 ? 0.0 : 0.5 / n - 0.5;
        const Eigen::Vector3d ray_cam = K.Ray(u + du, v + du);
        const Eigen::Vector3d dir = R * (ray_cam / ray_cam.norm());
        const std::optional<RayHit> hit = caster.Cast(candidates, dir, 1e-4, t_max);
        if (hit && hit->solid == cell.surface.solid && hit->tag_id == cell.surface.tag &&
            hit->label == cell.surface.label &&
            std::bit_cast<std::uint64_t>(caster.SurfaceT(cell.surface, dir)) ==
                std::bit_cast<std::uint64_t>(hit->t)) {
          cell.c = hit->albedo;
          if (is_in(effects.glare_tags, hit->tag_id) || is_in(effects.glare_labels, hit->label)) {
            cell.c = Rgb8{250, 250, 250};
          }
          cell.shade = 0.55 + 0.45 * std::max(0.0, hit->normal.dot(light));
          // what the loop below adds for each of a pixel's n x n rays, in the same order
          for (int k = 0; k < n * n; ++k) {
            cell.acc[0] += cell.c.r * cell.shade;
            cell.acc[1] += cell.c.g * cell.shade;
            cell.acc[2] += cell.c.b * cell.shade;
          }
          uniform = kUniform;
        } else {
          uniform = kNotUniform;
        }
      }
      if (uniform == kUniform) {
        std::copy(cell.acc, cell.acc + 3, acc);
        if (depth) {  // the depth of the pixel's first ray, as the loop below computes it
          const double du = n == 1 ? 0.0 : 0.5 / n - 0.5;
          const Eigen::Vector3d ray_cam = K.Ray(u + du, v + du);
          const double norm = ray_cam.norm();
          const Eigen::Vector3d dir = R * (ray_cam / norm);
          const double z = caster.SurfaceT(cell.surface, dir) / norm;
          if (z >= noise.min_m && z <= noise.max_m) {
            depth->at(u, v) = static_cast<float>(z + rng.Normal(0.0, noise.Sigma(z)));
          }
        }
      }
      for (int sj = 0; sj < n && uniform != kUniform; ++sj) {
        for (int si = 0; si < n; ++si) {
          const double du = n == 1 ? 0.0 : (si + 0.5) / n - 0.5;
          const double dv = n == 1 ? 0.0 : (sj + 0.5) / n - 0.5;
          const Eigen::Vector3d ray_cam = K.Ray(u + du, v + dv);  // z = 1
          const double norm = ray_cam.norm();
          const Eigen::Vector3d dir = R * (ray_cam / norm);
          const std::optional<RayHit> hit = caster.Cast(candidates, dir, 1e-4, t_max);
          double shade = 1.0;
          Rgb8 c = sky;
          if (hit) {
            c = hit->albedo;
            if (is_in(effects.glare_tags, hit->tag_id) || is_in(effects.glare_labels, hit->label)) {
              c = Rgb8{250, 250, 250};
            }
            shade = 0.55 + 0.45 * std::max(0.0, hit->normal.dot(light));
            if (depth && si == 0 && sj == 0) {
              const double z = hit->t / norm;  // camera-frame depth
              if (z >= noise.min_m && z <= noise.max_m) {
                depth->at(u, v) = static_cast<float>(z + rng.Normal(0.0, noise.Sigma(z)));
              }
            }
          }
          acc[0] += c.r * shade;
          acc[1] += c.g * shade;
          acc[2] += c.b * shade;
        }
      }
      if (color) {
        std::uint8_t* px = color->at(u, v);
        const std::uint64_t bits = color_noise > 0 ? rng.NextU64() : 0;
        for (int k = 0; k < 3; ++k) {
          double x = acc[k] / (n * n);
          if (color_noise > 0) x += color_noise * table[(bits >> (12 * k)) & 4095];
          px[k] = static_cast<std::uint8_t>(std::clamp(x + 0.5, 0.0, 255.0));
        }
      }
    }
  }
  if (color) {
    for (const auto& p : effects.patches) {
      for (int v = std::max(0, p.v0); v < std::min(H, p.v0 + p.h); ++v) {
        for (int u = std::max(0, p.u0); u < std::min(W, p.u0 + p.w); ++u) {
          std::uint8_t* px = color->at(u, v);
          px[0] = p.color.r;
          px[1] = p.color.g;
          px[2] = p.color.b;
        }
      }
    }
  }
}

// The first renderer, verbatim but for World::CastBruteForce: the reference of the tests.
void RenderReference(const World& world, const planner::CameraIntrinsics& K,
                     const Eigen::Isometry3d& world_from_camera,
                     const planner::DepthNoiseModel& noise, double color_noise, Rng& rng,
                     const RenderEffects& effects, planner::ColorImage* color,
                     planner::DepthImage* depth, int supersample) {
  const int W = K.width, H = K.height;
  if (color) {
    color->width = W;
    color->height = H;
    color->rgb.assign(static_cast<std::size_t>(W) * H * 3, 0);
  }
  if (depth) {
    depth->width = W;
    depth->height = H;
    depth->depth_m.assign(static_cast<std::size_t>(W) * H, std::numeric_limits<float>::quiet_NaN());
  }
  const Eigen::Matrix3d R = world_from_camera.linear();
  const Eigen::Vector3d origin = world_from_camera.translation();
  const Eigen::Vector3d light = Eigen::Vector3d(0.3, 0.4, 1.0).normalized();
  const Rgb8 sky{235, 240, 250};
  auto is_in = [](const std::vector<int>& v, int x) {
    return x >= 0 && std::find(v.begin(), v.end(), x) != v.end();
  };
  const double t_max = depth ? noise.max_m * 3.0 : 50.0;
  const std::vector<float>& table = NormalTable();
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const int n = color ? std::max(1, supersample) : 1;
      double acc[3] = {0, 0, 0};
      for (int sj = 0; sj < n; ++sj) {
        for (int si = 0; si < n; ++si) {
          const double du = n == 1 ? 0.0 : (si + 0.5) / n - 0.5;
          const double dv = n == 1 ? 0.0 : (sj + 0.5) / n - 0.5;
          const Eigen::Vector3d ray_cam = K.Ray(u + du, v + dv);  // z = 1
          const double norm = ray_cam.norm();
          const Eigen::Vector3d dir = R * (ray_cam / norm);
          const std::optional<RayHit> hit = world.CastBruteForce(origin, dir, 1e-4, t_max);
          double shade = 1.0;
          Rgb8 c = sky;
          if (hit) {
            c = hit->albedo;
            if (is_in(effects.glare_tags, hit->tag_id) || is_in(effects.glare_labels, hit->label)) {
              c = Rgb8{250, 250, 250};
            }
            shade = 0.55 + 0.45 * std::max(0.0, hit->normal.dot(light));
            if (depth && si == 0 && sj == 0) {
              const double z = hit->t / norm;  // camera-frame depth
              if (z >= noise.min_m && z <= noise.max_m) {
                depth->at(u, v) = static_cast<float>(z + rng.Normal(0.0, noise.Sigma(z)));
              }
            }
          }
          acc[0] += c.r * shade;
          acc[1] += c.g * shade;
          acc[2] += c.b * shade;
        }
      }
      if (color) {
        std::uint8_t* px = color->at(u, v);
        const std::uint64_t bits = color_noise > 0 ? rng.NextU64() : 0;
        for (int k = 0; k < 3; ++k) {
          double x = acc[k] / (n * n);
          if (color_noise > 0) x += color_noise * table[(bits >> (12 * k)) & 4095];
          px[k] = static_cast<std::uint8_t>(std::clamp(x + 0.5, 0.0, 255.0));
        }
      }
    }
  }
  if (color) {
    for (const auto& p : effects.patches) {
      for (int v = std::max(0, p.v0); v < std::min(H, p.v0 + p.h); ++v) {
        for (int u = std::max(0, p.u0); u < std::min(W, p.u0 + p.w); ++u) {
          std::uint8_t* px = color->at(u, v);
          px[0] = p.color.r;
          px[1] = p.color.g;
          px[2] = p.color.b;
        }
      }
    }
  }
}

}  // namespace rampart::sim
