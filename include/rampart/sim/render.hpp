/** @file
 * The sensor module's cameras (paper §IV), rendered by ray casting the world.
 *
 * Robot frame: origin on the robot's ground under the centre of the sensor module, x forward, y
 * left, z up. The front camera (Orbbec Astra Mini) looks forward, pitched down; the downward webcam
 * sits on a 40 cm stem above the 70 mm body and looks straight down with a shifted principal point
 * (a shift lens), so that its footprint on the robot's ground is exactly the 1 m x 0.75 m in front
 * of the module the paper states.
 */
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "rampart/common/random.hpp"
#include "rampart/planner/types.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/world.hpp"

namespace rampart::sim {

planner::CameraIntrinsics FrontIntrinsics(const FrontCameraSpec& spec);
planner::CameraIntrinsics DownIntrinsics(const DownCameraSpec& spec);
/** Pose of the camera in the robot frame (camera frame: x right, y down, z forward). */
Eigen::Isometry3d FrontCameraInRobot(const FrontCameraSpec& spec);
Eigen::Isometry3d DownCameraInRobot(const DownCameraSpec& spec);
/** The robot frame in the world for a planar pose and the height of its ground. */
Eigen::Isometry3d RobotInWorld(const Pose2& pose, double z_m);

/** What a frame's faults do to the picture. */
struct RenderEffects {
  std::vector<int> glare_tags;    ///< tags washed out to white (missed detection)
  std::vector<int> glare_labels;  ///< labels washed out (missed detection)
  /** Spurious patches of a colour (false detection): pixel rectangles u0, v0, w, h. */
  struct Patch {
    int u0 = 0, v0 = 0, w = 0, h = 0;
    Rgb8 color;
  };
  std::vector<Patch> patches;
};

/**
 * Renders colour and (if @p depth is non-null) depth through the pinhole @p K placed at
 * @p world_from_camera (the true pose). Depth is the camera-frame z of the first surface hit, plus
 * Gaussian noise of the model's sigma(z); NaN outside [noise.min_m, noise.max_m] or where nothing
 * is hit (the sky). Colour is the surface albedo (tag texture and labels applied) under a fixed
 * light, plus Gaussian noise of @p color_noise levels. Noise draws come from @p rng in pixel order
 * (deterministic).
 * With @p supersample = n > 1 the colour of a pixel is the mean of n x n rays spread over it (a box
 * filter, as a real lens and sensor integrate light); depth always comes from the pixel's centre
 * ray.
 */
void Render(const World& world, const planner::CameraIntrinsics& K,
            const Eigen::Isometry3d& world_from_camera, const planner::DepthNoiseModel& noise,
            double color_noise, Rng& rng, const RenderEffects& effects, planner::ColorImage* color,
            planner::DepthImage* depth, int supersample = 1);

/** Render() as first written: every ray casts every solid (World::CastBruteForce), with no
 * per-frame acceleration. Slow; the reference that tests and benchmarks compare Render() with
 * (the same pixels, depths and noise draws, bit for bit). */
void RenderReference(const World& world, const planner::CameraIntrinsics& K,
                     const Eigen::Isometry3d& world_from_camera,
                     const planner::DepthNoiseModel& noise, double color_noise, Rng& rng,
                     const RenderEffects& effects, planner::ColorImage* color,
                     planner::DepthImage* depth, int supersample = 1);

}  // namespace rampart::sim
