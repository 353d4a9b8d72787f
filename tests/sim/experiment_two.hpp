// Experiment II (paper §V-B) scripted as its controller would run it, for the simulator's test and
// benchmark: look around, assemble the bridge from two wedges and a block (each piece set against
// the one the downward camera sees), carry it to the gap, place it, reconfigure, cross, reach the
// pink zone. A script, not the planner: no recovery, fixed waypoints in the robot's estimated
// frame.
#pragma once

#include <optional>
#include <string>

#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/sim/simulator.hpp"

namespace rampart::sim::testing {

struct ScriptResult {
  bool ok = true;       ///< every behaviour succeeded and every tag needed was seen
  std::string failure;  ///< the first failure
  int frames = 0;       ///< camera frames taken
  int pink_blobs = 0;   ///< pink blobs in the front frame taken after crossing
};

/** Runs a behaviour while perceiving as a planner would: a front frame fused every 2 s. */
inline planner::BehaviourStatus RunPerceiving(Simulator& sim, perception::ElevationFusion& fusion,
                                              const planner::BehaviourCommand& cmd, int* frames) {
  sim.Start(cmd);
  int ticks = 0;
  while (sim.Poll().running()) {
    sim.WaitFor(0.05);
    if (++ticks % 40 == 0) {
      fusion.Fuse(sim.CaptureFront());
      ++*frames;
    }
  }
  return sim.Poll();
}

inline ScriptResult RunExperimentTwo(Simulator& sim, perception::ElevationFusion& fusion) {
  ScriptResult r;
  const perception::TagDetector tags;
  auto run = [&](const planner::BehaviourCommand& c) {
    if (!r.ok) return;
    const planner::BehaviourStatus st = RunPerceiving(sim, fusion, c, &r.frames);
    if (!st.succeeded()) {
      r.ok = false;
      r.failure = std::string(planner::CommandName(c)) + ": " + st.message;
    }
  };
  for (int k = 0; k < 12; ++k) {
    run(planner::TurnInPlace{2 * kPi * k / 12});
    fusion.Fuse(sim.CaptureFront());
    ++r.frames;
  }
  run(planner::TurnInPlace{0.0});
  // the downward camera finds a tag's piece: its estimated pose (visual servoing, as on SMORES-EP);
  // a wedge is approached from the side its incline (and tag) faces
  const auto find_tag = [&](int id) -> std::optional<Pose2> {
    ++r.frames;
    for (const auto& d : tags.Detect(sim.CaptureDown())) {
      if (d.id == id) return Pose2(d.world_from_tag.translation().head<2>(), d.yaw_rad());
    }
    if (r.ok) r.failure = "tag " + std::to_string(id) + " not seen";
    r.ok = false;
    return std::nullopt;
  };
  const struct {
    Pose2 approach;
    int tag;
    Pose2 stand;
    int against;  // tag of the piece to set it against, -1: the first
    Pose2 target;
  } steps[] = {
      {Pose2(-0.55, 0.28, 0), 1, Pose2(-0.50, 0.0, 0), -1, Pose2(-0.20, 0.0, 0)},
      {Pose2(-0.37, 0.28, 0), 3, Pose2(-0.42, 0.0, 0), 1, Pose2(0.08, 0.0, 0)},
      {Pose2(-0.05, -0.28, kPi), 2, Pose2(-0.34, 0.0, 0), 3, Pose2(0.08, 0.0, kPi)},
  };
  for (const auto& st : steps) {
    run(planner::DriveAlongPath{{st.approach.translation()}, st.approach.yaw()});
    if (r.ok) find_tag(st.tag);
    run(planner::PickUp{st.tag});
    run(planner::DriveAlongPath{{st.stand.translation()}, st.stand.yaw()});
    Pose2 target = st.target;
    if (r.ok && st.against >= 0) {
      if (const std::optional<Pose2> seen = find_tag(st.against)) target = *seen * st.target;
    }
    run(planner::Place{target});
  }
  // carry the bridge to the gap: grasp it by its block, place the first wedge at the edge
  run(planner::DriveAlongPath{{{-0.45, 0.0}}, 0.0});
  if (r.ok) find_tag(3);
  run(planner::PickUp{3});
  run(planner::DriveAlongPath{{{-0.25, 0.0}}, 0.0});
  run(planner::Place{Pose2(0.0, 0.0, 0.0)});
  run(planner::Reconfigure{"Arm"});
  run(planner::CrossBridge{Pose2(-0.35, 0.0, 0.0), 0.9});
  // the goal zone ahead, seen in colour (closer than the depth camera's range)
  r.pink_blobs = static_cast<int>(
      perception::DetectBlobs(sim.CaptureFront(), {perception::PinkClass()}).size());
  ++r.frames;
  run(planner::DriveAlongPath{{{0.75, 0.0}}, std::nullopt});
  return r;
}

}  // namespace rampart::sim::testing
