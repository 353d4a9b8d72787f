// Frames rendered by the simulator for perception's tests. The perception code under test sees only
// the frames; the tests compare what it finds with the world's truth.
#pragma once

#include "rampart/common/random.hpp"
#include "rampart/planner/sensor_interface.hpp"
#include "rampart/sim/render.hpp"
#include "rampart/sim/scenario.hpp"

namespace rampart::perception::testing {

inline planner::RgbdFrame FrontFrame(const sim::World& world, const sim::FrontCameraSpec& spec,
                                     const Pose2& robot, double z, std::uint64_t seed) {
  planner::RgbdFrame f;
  f.intrinsics = sim::FrontIntrinsics(spec);
  f.world_from_camera = sim::RobotInWorld(robot, z) * sim::FrontCameraInRobot(spec);
  f.noise = spec.noise;
  Rng rng(seed);
  sim::Render(world, f.intrinsics, f.world_from_camera, spec.noise, spec.color_noise, rng, {},
              &f.color, &f.depth);
  return f;
}

inline planner::DownFrame DownFrame(const sim::World& world, const sim::DownCameraSpec& spec,
                                    const Pose2& robot, double z, std::uint64_t seed) {
  planner::DownFrame f;
  f.intrinsics = sim::DownIntrinsics(spec);
  f.world_from_camera = sim::RobotInWorld(robot, z) * sim::DownCameraInRobot(spec);
  Rng rng(seed);
  sim::Render(world, f.intrinsics, f.world_from_camera, {}, spec.color_noise, rng, {}, &f.color,
              nullptr, spec.supersample);
  return f;
}

}  // namespace rampart::perception::testing
