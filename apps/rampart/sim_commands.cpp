// rampart sim render | map: what the robot's cameras see and the map its perception builds
// (docs/simulation.md)
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/common/units.hpp"
#include "rampart/map/io.hpp"
#include "rampart/map/png.hpp"
#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/simulator.hpp"
#include "rampart/viz/map_render.hpp"

namespace rampart::cli {

namespace {

struct SimArgs {
  std::string scenario, output, camera = "front";
  std::optional<std::uint64_t> seed;
  std::optional<std::string> depth, png;
  double resolution = 0.02;
  int views = 12;
};

void RequireExtension(const std::string& path, const char* ext) {
  RAMPART_THROW_IF(LowerExtension(path) != ext, SourceLocation{path}, "output must be a .{} file",
                   ext);
}

map::RgbImage ToRgb(const planner::ColorImage& c) {
  map::RgbImage img(c.width, c.height);
  img.rgb = c.rgb;
  return img;
}

int Render(const SimArgs& a) {
  RequireExtension(a.output, "png");
  if (a.depth) RequireExtension(*a.depth, "png");
  const sim::Scenario scenario = sim::LoadScenario(a.scenario);
  sim::Simulator simulator(scenario, a.seed);
  if (a.camera == "front") {
    const planner::RgbdFrame f = simulator.CaptureFront();
    map::WritePngRgb(a.output, ToRgb(f.color));
    int with_depth = 0;
    if (a.depth) {
      map::Gray16Image d;  // millimetres, 0 = no return
      d.width = f.depth.width;
      d.height = f.depth.height;
      d.pixels.resize(f.depth.depth_m.size());
      for (std::size_t i = 0; i < d.pixels.size(); ++i) {
        const float z = f.depth.depth_m[i];
        d.pixels[i] = std::isfinite(z) ? static_cast<std::uint16_t>(std::lround(z * 1000.0)) : 0;
      }
      map::WritePngGray16(*a.depth, d);
    }
    for (const float z : f.depth.depth_m) with_depth += std::isfinite(z) ? 1 : 0;
    const auto blobs = perception::DetectBlobs(f, {perception::PinkClass()});
    std::printf("front camera: %dx%d, fx %.1f px, %d pixels with depth; %zu pink blob(s)\n",
                f.intrinsics.width, f.intrinsics.height, f.intrinsics.fx, with_depth, blobs.size());
    for (const auto& b : blobs) {
      if (b.position_world) {
        std::printf("  pink blob: %d px at (%.3f, %.3f, %.3f) m\n", b.area_px,
                    b.position_world->x(), b.position_world->y(), b.position_world->z());
      }
    }
  } else {
    const planner::DownFrame f = simulator.CaptureDown();
    map::WritePngRgb(a.output, ToRgb(f.color));
    const perception::TagDetector detector;
    const auto tags = detector.Detect(f);
    std::printf("downward camera: %dx%d, %zu tag(s)\n", f.intrinsics.width, f.intrinsics.height,
                tags.size());
    for (const auto& t : tags) {
      const Eigen::Vector3d p = t.world_from_tag.translation();
      std::printf("  tag %d at (%.3f, %.3f, %.3f) m, yaw %.1f deg\n", t.id, p.x(), p.y(), p.z(),
                  RadToDeg(t.yaw_rad()));
    }
  }
  return 0;
}

int Map(const SimArgs& a) {
  RequireExtension(a.output, "yaml");
  if (a.png) RequireExtension(*a.png, "png");
  RAMPART_THROW_IF(!(a.resolution >= 0.005 && a.resolution <= 0.5), SourceLocation{"--resolution"},
                   "must be in [0.005, 0.5] m, got {}", a.resolution);
  const sim::Scenario scenario = sim::LoadScenario(a.scenario);
  sim::Simulator simulator(scenario, a.seed);
  // a map around where the robot starts, in the frame of its estimate; 3 m on each side
  const Position2 c = simulator.EstimatedPose().pose.translation();
  map::ElevationMap m =
      map::ElevationMap::Covering(c - Position2(3.0, 3.0), c + Position2(3.0, 3.0), a.resolution);
  perception::ElevationFusion fusion(&m);
  // look around: turn in place, one frame per view
  Progress progress("looking around", static_cast<std::uint64_t>(a.views));
  const double start_yaw = simulator.EstimatedPose().pose.yaw();
  std::size_t points = 0;
  for (int k = 0; k < a.views; ++k) {
    if (k > 0) {
      const auto s = simulator.RunToCompletion(
          planner::TurnInPlace{WrapAngle(start_yaw + 2.0 * kPi * k / a.views)});
      if (!s.succeeded()) spdlog::warn("turn {} failed: {}", k, s.message);
    }
    points += fusion.Fuse(simulator.CaptureFront()).points;
    progress.Update(static_cast<std::uint64_t>(k + 1));
  }
  progress.Finish();
  map::WriteNativeMap(a.output, m);
  if (a.png) viz::WriteElevationPng(*a.png, m);
  const map::HeightStats st = m.Stats();
  std::printf(
      "map: %d x %d cells of %.3f m, %zu known (%.1f %%), heights %.3f .. %.3f m, from %d "
      "views (%zu points), %.0f s simulated\n",
      m.size_x(), m.size_y(), m.resolution(), st.known, 100.0 * (1 - st.unknown_fraction()),
      st.min_m, st.max_m, a.views, points, simulator.Now());
  return 0;
}

}  // namespace

void AddSimCommands(CLI::App& app, Action* action) {
  CLI::App* sim = app.add_subcommand("sim", "The simulator's sensors and perception, alone");
  sim->require_subcommand(1);
  auto args = std::make_shared<SimArgs>();
  CLI::App* render = sim->add_subcommand(
      "render",
      "Render what the robot sees at its start pose to a PNG (and detect labels or tags)");
  render->add_option("SCENARIO", args->scenario, "Scenario YAML")->required();
  render->add_option("OUT", args->output, "Output PNG")->required();
  render->add_option("--camera", args->camera, "front (RGB-D) or down (AprilTag webcam)")
      ->check(CLI::IsMember({"front", "down"}));
  render->add_option("--depth", args->depth, "Front camera: also write depth as 16-bit PNG (mm)");
  render->add_option("--seed", args->seed, "Override the scenario's seed");
  render->callback([=] { *action = [=] { return Render(*args); }; });
  CLI::App* map = sim->add_subcommand(
      "map", "Build the elevation map the robot makes by turning in place at its start pose");
  map->add_option("SCENARIO", args->scenario, "Scenario YAML")->required();
  map->add_option("OUT", args->output, "Output native map (.yaml + .png beside it)")->required();
  map->add_option("--resolution", args->resolution, "Cell side, metres (default 0.02)");
  map->add_option("--views", args->views, "Frames taken while turning a full circle (default 12)")
      ->check(CLI::Range(1, 360));
  map->add_option("--render", args->png, "Also render the map as a picture (.png)");
  map->add_option("--seed", args->seed, "Override the scenario's seed");
  map->callback([=] { *action = [=] { return Map(*args); }; });
}

}  // namespace rampart::cli
