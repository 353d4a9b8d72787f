// The accelerated renderer (RayCaster, per-tile culling) against the first, brute-force one
// (World::CastBruteForce, RenderReference): every hit, pixel, depth and noise draw bit for bit, on
// the worlds of every shipped scenario from many poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "rampart/common/random.hpp"
#include "rampart/sim/render.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/world.hpp"

namespace rampart::sim {
namespace {

std::vector<std::filesystem::path> ShippedScenarios() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(
           std::filesystem::path(RAMPART_SOURCE_DIR) / "data" / "scenarios")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return SameBits(a.x(), b.x()) && SameBits(a.y(), b.y()) && SameBits(a.z(), b.z());
}

// "" when equal, else what differs
std::string Difference(const std::optional<RayHit>& a, const std::optional<RayHit>& b) {
  if (a.has_value() != b.has_value()) return a ? "only the first hit" : "only the second hit";
  if (!a) return "";
  if (!SameBits(a->t, b->t)) return "t " + std::to_string(a->t) + " vs " + std::to_string(b->t);
  if (!SameBits(a->point, b->point)) return "point";
  if (!SameBits(a->normal, b->normal)) return "normal";
  if (!(a->albedo == b->albedo)) return "albedo";
  if (a->solid != b->solid) return "solid";
  if (a->tag_id != b->tag_id) return "tag";
  if (a->label != b->label) return "label";
  return "";
}

// The worlds a run passes through: as loaded, every drawer pulled out, pieces moved about (one
// rotated on the floor, one held in front of the robot as the arm carries it).
std::vector<World> WorldsOf(const Scenario& s, Rng& rng) {
  std::vector<World> out;
  out.emplace_back(s.world);
  World open(s.world);
  bool any_drawer = false;
  for (auto& desk : open.mutable_state().drawer_open_m) {
    for (double& o : desk) {
      o = 0.12 + 0.05 * any_drawer;
      any_drawer = true;
    }
  }
  if (any_drawer) {
    open.Rebuild();
    out.push_back(open);
  }
  if (!s.world.pieces.empty()) {
    World moved(s.world);
    auto& pieces = moved.mutable_state().pieces;
    const Pose2 robot = s.robot.pose;
    pieces[0].center = robot * Position2(0.25, 0.03);
    pieces[0].z_bottom_m = moved.SurfaceHeight(robot.translation()) + 0.06;
    pieces[0].yaw_rad = robot.yaw() + 0.3;
    pieces[0].carried = true;
    const std::size_t last = pieces.size() - 1;
    pieces[last].center = robot * Position2(0.5 + rng.Uniform(0, 0.3), rng.Uniform(-0.2, 0.2));
    pieces[last].z_bottom_m = moved.SurfaceHeight(robot.translation());
    pieces[last].yaw_rad = rng.Uniform(-3.14, 3.14);
    moved.Rebuild();
    out.push_back(moved);
  }
  return out;
}

// Robot poses: the scenario's start, then random ones over the solids' extent, on whatever surface
// is under them and, for half of them, on the floor (under a table, inside a cabinet, …).
std::vector<std::pair<Pose2, double>> PosesIn(const Scenario& s, const World& world, Rng& rng,
                                              int count) {
  Eigen::Vector2d lo(-1, -1), hi(1, 1);
  for (const Solid& solid : world.solids()) {
    for (const Position2& c : solid.FootprintCorners()) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  }
  std::vector<std::pair<Pose2, double>> out;
  out.emplace_back(s.robot.pose, world.SurfaceHeight(s.robot.pose.translation()));
  for (int i = 1; i < count; ++i) {
    const Position2 p(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()));
    const Pose2 pose(p, rng.Uniform(-3.14159, 3.14159));
    out.emplace_back(pose, i % 2 == 0 ? 0.0 : world.SurfaceHeight(p));
  }
  return out;
}

TEST(FastRender, RayCasterHitsAreBitIdenticalToTheBruteForceCast) {
  Rng rng(11);
  int rays = 0, hits = 0;
  for (const auto& path : ShippedScenarios()) {
    const Scenario s = LoadScenario(path);
    for (const World& world : WorldsOf(s, rng)) {
      for (const auto& [pose, z] : PosesIn(s, world, rng, 6)) {
        const Eigen::Vector3d origin(pose.x(), pose.y(), z + rng.Uniform(0.02, 0.6));
        const RayCaster dut(world, origin);
        for (int k = 0; k < 400; ++k) {
          // random directions, some exactly along an axis or level (parallel to faces)
          Eigen::Vector3d dir(rng.Normal(), rng.Normal(), rng.Normal());
          if (k % 10 == 0) dir.z() = 0;
          if (k % 10 == 1) dir = Eigen::Vector3d(0, 0, -1);
          if (k % 10 == 2) dir.y() = 0;
          dir.normalize();
          const int skip = k % 7 == 0 && !world.model().pieces.empty() ? 0 : -1;
          const std::optional<RayHit> expected = world.CastBruteForce(origin, dir, 1e-4, 20, skip);
          ASSERT_EQ(Difference(dut.Cast(dir, 1e-4, 20, skip), expected), "")
              << path.filename() << " origin " << origin.transpose() << " dir " << dir.transpose();
          ASSERT_EQ(Difference(world.Cast(origin, dir, 1e-4, 20, skip), expected), "")
              << path.filename();
          ++rays;
          hits += expected && expected->solid >= 0;
        }
      }
    }
  }
  EXPECT_GT(rays, 10000);
  EXPECT_GT(hits, rays / 10);  // the rays do hit solids, not only the floor
}

TEST(FastRender, SolidsInConeKeepEverySolidARayOfTheConeHits) {
  Rng rng(12);
  int culled = 0, tested = 0;
  for (const auto& path : ShippedScenarios()) {
    const Scenario s = LoadScenario(path);
    for (const World& world : WorldsOf(s, rng)) {
      for (const auto& [pose, z] : PosesIn(s, world, rng, 4)) {
        const Eigen::Vector3d origin(pose.x(), pose.y(), z + rng.Uniform(0.02, 0.6));
        const RayCaster dut(world, origin);
        for (int c = 0; c < 30; ++c) {
          // a small pyramid (an image tile's rays) about a random axis
          const Eigen::Vector3d axis =
              Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
          const Eigen::Vector3d a = axis.unitOrthogonal(), b = axis.cross(a);
          const double r = rng.Uniform(0.005, 0.3);
          const std::array<Eigen::Vector3d, 4> edges = {axis + r * (-a - b), axis + r * (a - b),
                                                        axis + r * (a + b), axis + r * (-a + b)};
          std::vector<int> candidates;
          dut.SolidsInCone(edges, &candidates);
          ASSERT_TRUE(std::is_sorted(candidates.begin(), candidates.end()));
          culled += static_cast<int>(world.solids().size() - candidates.size());
          for (int k = 0; k < 60; ++k) {
            // a convex combination of the edges; corners and sides included
            double w[4] = {rng.Uniform(0, 1), rng.Uniform(0, 1), rng.Uniform(0, 1),
                           rng.Uniform(0, 1)};
            if (k < 4) std::fill(w, w + 4, 0.0), w[k] = 1;
            if (k >= 4 && k < 8) w[k % 4] = 0, w[(k + 1) % 4] = 0;
            const Eigen::Vector3d dir =
                (w[0] * edges[0] + w[1] * edges[1] + w[2] * edges[2] + w[3] * edges[3])
                    .normalized();
            const std::optional<RayHit> expected = world.CastBruteForce(origin, dir, 1e-4, 20);
            ASSERT_EQ(Difference(dut.Cast(candidates, dir, 1e-4, 20), expected), "")
                << path.filename() << " origin " << origin.transpose() << " dir "
                << dir.transpose();
            ++tested;
          }
        }
      }
    }
  }
  EXPECT_GT(tested, 10000);
  EXPECT_GT(culled, 0);  // the cull does leave solids out
}

TEST(FastRender, AConeProvenUniformHasEveryRayOnOnePlainSurface) {
  Rng rng(14);
  int proven_floor = 0, proven_top = 0, proven_label = 0, proven_tag = 0, cones = 0;
  for (const auto& path : ShippedScenarios()) {
    const Scenario s = LoadScenario(path);
    for (const World& world : WorldsOf(s, rng)) {
      for (const auto& [pose, z] : PosesIn(s, world, rng, 8)) {
        // a down camera's height above its ground, or lower
        const Eigen::Vector3d origin(pose.x(), pose.y(), z + rng.Uniform(0.05, 0.6));
        const RayCaster dut(world, origin);
        for (int c = 0; c < 40; ++c) {
          Eigen::Vector3d axis =
              Eigen::Vector3d(rng.Normal(0, 0.6), rng.Normal(0, 0.6), -1).normalized();
          double r = rng.Uniform(0.005, 0.15);
          if (c % 4 == 0 && !world.model().pieces.empty()) {
            // a narrow cone (a few pixels of the down camera) at a piece's tag
            const PiecePose& piece =
                world.state().pieces[rng.UniformInt(0, world.model().pieces.size() - 1)];
            const Eigen::Vector3d target(piece.center.x() + rng.Uniform(-0.03, 0.03),
                                         piece.center.y() + rng.Uniform(-0.03, 0.03),
                                         piece.z_bottom_m + 0.06);
            axis = (target - origin).normalized();
            r = rng.Uniform(0.0005, 0.004);
          }
          const Eigen::Vector3d a = axis.unitOrthogonal(), b = axis.cross(a);
          const std::array<Eigen::Vector3d, 4> edges = {axis + r * (-a - b), axis + r * (a - b),
                                                        axis + r * (a + b), axis + r * (-a + b)};
          std::vector<int> candidates;
          dut.SolidsInCone(edges, &candidates);
          ++cones;
          const std::optional<UniformSurface> surface =
              dut.UniformInCone(edges, candidates, 1e-4, 50);
          if (!surface) continue;
          std::optional<RayHit> first;
          for (int k = 0; k < 60; ++k) {
            double w[4] = {rng.Uniform(0, 1), rng.Uniform(0, 1), rng.Uniform(0, 1),
                           rng.Uniform(0, 1)};
            if (k < 4) std::fill(w, w + 4, 0.0), w[k] = 1;
            const Eigen::Vector3d dir =
                (w[0] * edges[0] + w[1] * edges[1] + w[2] * edges[2] + w[3] * edges[3])
                    .normalized();
            const std::optional<RayHit> hit = world.CastBruteForce(origin, dir, 1e-4, 50);
            ASSERT_TRUE(hit.has_value()) << path.filename();
            ASSERT_EQ(hit->tag_id, surface->tag) << path.filename();
            ASSERT_EQ(hit->solid, surface->solid) << path.filename();
            ASSERT_EQ(hit->label, surface->label) << path.filename();
            ASSERT_TRUE(SameBits(dut.SurfaceT(*surface, dir), hit->t)) << path.filename();
            if (!first) first = hit;
            ASSERT_EQ(hit->solid, first->solid) << path.filename() << " origin "
                                                << origin.transpose() << " dir " << dir.transpose();
            ASSERT_TRUE(hit->albedo == first->albedo) << path.filename();
            ASSERT_TRUE(SameBits(hit->normal, first->normal)) << path.filename();
          }
          (first->solid < 0 ? proven_floor : proven_top) += 1;
          proven_label += first->label >= 0;
          proven_tag += first->tag_id >= 0;
        }
      }
    }
  }
  // both kinds are proven, and not everything is
  EXPECT_GT(proven_floor, 20);
  EXPECT_GT(proven_top, 20);
  EXPECT_GT(proven_label, 0);
  EXPECT_GT(proven_tag, 0);
  std::printf("proven: floor %d, solids %d, labels %d, tag cells %d of %d cones\n", proven_floor,
              proven_top, proven_label, proven_tag, cones);
  EXPECT_LT(proven_floor + proven_top, cones);
}

struct Frame {
  planner::ColorImage color;
  planner::DepthImage depth;
  std::uint64_t rng_after = 0;  // the next draw: the same number of draws were made
};

template <typename RenderFn>
Frame RenderWith(RenderFn render, const World& world, const planner::CameraIntrinsics& K,
                 const Eigen::Isometry3d& T, const planner::DepthNoiseModel& noise, double cn,
                 const RenderEffects& fx, bool with_depth, int supersample, std::uint64_t seed) {
  Frame f;
  Rng rng(seed);
  render(world, K, T, noise, cn, rng, fx, &f.color, with_depth ? &f.depth : nullptr, supersample);
  f.rng_after = rng.NextU64();
  return f;
}

void ExpectSameFrame(const Frame& dut, const Frame& expected, const std::string& what) {
  ASSERT_EQ(dut.color.width, expected.color.width) << what;
  ASSERT_EQ(dut.color.height, expected.color.height) << what;
  ASSERT_EQ(dut.color.rgb.size(), expected.color.rgb.size()) << what;
  for (std::size_t i = 0; i < dut.color.rgb.size(); ++i) {
    ASSERT_EQ(dut.color.rgb[i], expected.color.rgb[i])
        << what << ": colour byte " << i << " (pixel " << i / 3 % dut.color.width << ", "
        << i / 3 / dut.color.width << ")";
  }
  ASSERT_EQ(dut.depth.depth_m.size(), expected.depth.depth_m.size()) << what;
  for (std::size_t i = 0; i < dut.depth.depth_m.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint32_t>(dut.depth.depth_m[i]),
              std::bit_cast<std::uint32_t>(expected.depth.depth_m[i]))
        << what << ": depth " << i;
  }
  EXPECT_EQ(dut.rng_after, expected.rng_after) << what << ": a different number of noise draws";
}

TEST(FastRender, FramesOfEveryShippedWorldAreBitIdenticalToTheBruteForceRenderer) {
  Rng rng(13);
  int frames = 0;
  for (const auto& path : ShippedScenarios()) {
    const Scenario s = LoadScenario(path);
    // sizes that do not divide into whole tiles
    FrontCameraSpec front = s.sensors.front;
    front.width = 200;
    front.height = 150;
    FrontCameraSpec tilted = front;
    tilted.pitch_down_rad = 0.5;
    DownCameraSpec down = s.sensors.down;
    down.width = 168;
    down.height = 126;
    down.supersample = 2;
    const Eigen::Isometry3d front_mount = FrontCameraInRobot(front);
    const Eigen::Isometry3d tilted_mount = FrontCameraInRobot(tilted);
    const Eigen::Isometry3d down_mount = DownCameraInRobot(down);
    RenderEffects fx;
    fx.glare_tags = {1, 3};
    fx.glare_labels = {0};
    fx.patches.push_back({190, 140, 30, 30, Rgb8{255, 105, 180}});
    int world_index = 0;
    for (const World& world : WorldsOf(s, rng)) {
      int pose_index = 0;
      for (const auto& [pose, z] : PosesIn(s, world, rng, 5)) {
        const std::string what = path.filename().string() + " world " +
                                 std::to_string(world_index) + " pose " +
                                 std::to_string(pose_index++);
        const Eigen::Isometry3d robot = RobotInWorld(pose, z);
        const std::uint64_t seed = rng.NextU64();
        const RenderEffects& effects = pose_index % 2 ? fx : RenderEffects{};
        ExpectSameFrame(RenderWith(Render, world, FrontIntrinsics(front), robot * front_mount,
                                   front.noise, 2.0, effects, true, 1, seed),
                        RenderWith(RenderReference, world, FrontIntrinsics(front),
                                   robot * front_mount, front.noise, 2.0, effects, true, 1, seed),
                        what + " front");
        ExpectSameFrame(RenderWith(Render, world, FrontIntrinsics(tilted), robot * tilted_mount,
                                   tilted.noise, 0.0, {}, true, 1, seed),
                        RenderWith(RenderReference, world, FrontIntrinsics(tilted),
                                   robot * tilted_mount, tilted.noise, 0.0, {}, true, 1, seed),
                        what + " tilted front");
        for (const int n : {1, 2}) {
          ExpectSameFrame(RenderWith(Render, world, DownIntrinsics(down), robot * down_mount, {},
                                     2.0, effects, false, n, seed),
                          RenderWith(RenderReference, world, DownIntrinsics(down),
                                     robot * down_mount, {}, 2.0, effects, false, n, seed),
                          what + " down x" + std::to_string(n));
        }
        frames += 4;
        if (pose_index == 1 && !world.model().pieces.empty()) {
          // the scenario's own down camera (anti-aliased, full resolution: tag cells span
          // several 4-pixel cells) just behind a piece, facing it
          const PiecePose& piece = world.state().pieces.back();
          const Pose2 behind =
              Pose2(piece.center, piece.yaw_rad + 0.4) * Pose2(Position2(-0.35, 0.02), 0.0);
          const DownCameraSpec& spec = s.sensors.down;
          const Eigen::Isometry3d T =
              RobotInWorld(behind, piece.z_bottom_m) * DownCameraInRobot(spec);
          ExpectSameFrame(RenderWith(Render, world, DownIntrinsics(spec), T, {}, 2.0, effects,
                                     false, spec.supersample, seed),
                          RenderWith(RenderReference, world, DownIntrinsics(spec), T, {}, 2.0,
                                     effects, false, spec.supersample, seed),
                          what + " down at a piece");
          ++frames;
        }
      }
      ++world_index;
    }
  }
  EXPECT_GT(frames, 100);
}

}  // namespace
}  // namespace rampart::sim
