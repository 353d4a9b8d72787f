// The simulator's scripted faults (Scenario::script): stated errors at stated points, no random
// draw.
#include <algorithm>
#include <cmath>

#include "rampart/common/log.hpp"
#include "rampart/common/units.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/perception/tag_localizer.hpp"
#include "rampart/sim/simulator.hpp"
#include "simulator_internal.hpp"

namespace rampart::sim {

using namespace internal;

// --- scripted faults (Scenario::script): stated errors at stated points, no random draw ---------

void Simulator::ApplySetupScript() {
  for (const ScriptedFault& f : scenario_.script) {
    if (f.kind == ScriptedFault::Kind::kCameraMount) {
      // as perception.camera_miscalibration: camera frame x right, y down, z forward
      front_mount_error_ = front_mount_error_ * Eigen::Translation3d(0.0, 0.0, f.along_m) *
                           Eigen::AngleAxisd(f.yaw_rad, Eigen::Vector3d::UnitY());
      LogFault(FaultKind::kCameraMiscalibration,
               fmt::format("scripted: front camera mounting off: {:.3f} m along its axis, {:.1f} "
                           "deg of yaw",
                           f.along_m, RadToDeg(f.yaw_rad)));
      continue;
    }
    if (f.kind == ScriptedFault::Kind::kArmBias) {
      // as hardware.encoder_miscalibration: added to the placement's error in its own frame
      encoder_fault_ = true;
      encoder_bias_m_ += f.along_m;
      encoder_bias_rad_ += f.yaw_rad;
      LogFault(FaultKind::kEncoderMiscalibration,
               fmt::format("scripted: arm encoders off: placements err by {:.3f} m and {:.1f} deg",
                           f.along_m, RadToDeg(f.yaw_rad)));
      continue;
    }
    if (f.kind == ScriptedFault::Kind::kMissedDetection && f.when == ScriptedFault::When::kSetup) {
      StartGlare(static_cast<int>(&f - scenario_.script.data()), "from the start");
      continue;
    }
    if (f.kind == ScriptedFault::Kind::kFramePose && f.when == ScriptedFault::When::kSetup) {
      StartFramePose(static_cast<int>(&f - scenario_.script.data()), "from the start");
      continue;
    }
    if (f.kind != ScriptedFault::Kind::kDisplacePiece || f.when != ScriptedFault::When::kSetup)
      continue;
    const std::string& name = scenario_.world.pieces[f.piece].name;
    PiecePose& p = world_.mutable_state().pieces[f.piece];
    p.center += f.move_m;
    p.yaw_rad = WrapAngle(p.yaw_rad + f.turn_rad);
    world_.Rebuild();
    // a stated set-up is one a person could make: the piece is not set into another solid
    for (const Solid& a : world_.solids()) {
      if (a.piece != f.piece) continue;
      for (const Solid& b : world_.solids()) {
        if (b.piece == f.piece || !SolidsOverlap(a, b)) continue;
        const std::string other =
            b.piece >= 0 ? scenario_.world.pieces[b.piece].name
            : b.object >= 0 && b.object < static_cast<int>(scenario_.world.object_names.size())
                ? scenario_.world.object_names[b.object]
                : std::string("a solid");
        RAMPART_THROW(f.where,
                      "scripted set-up: piece '{}' moved by [{}, {}] m and {} deg overlaps '{}'",
                      name, f.move_m.x(), f.move_m.y(), RadToDeg(f.turn_rad), other);
      }
    }
    LogFault(FaultKind::kMisplacedObject,
             fmt::format("scripted: piece '{}' set up {:.3f} m and {:.1f} deg away from its "
                         "scenario pose",
                         name, f.move_m.norm(), RadToDeg(f.turn_rad)));
  }
}

bool Simulator::MoveAssemblyClear(int a, const Position2& pivot, const Position2& move,
                                  double turn_rad, double* fraction) {
  auto& pieces = world_.mutable_state().pieces;
  const std::vector<PiecePose> before = pieces;
  // pushed along the move in tenths of it, it stops at the last tenth before one that would put
  // it into another solid (where it stands is clear: t = 0)
  auto place_at = [&](double t) {
    pieces = before;
    const Pose2 m = Pose2(Position2(pivot + t * move), 0.0) * Pose2(0, 0, t * turn_rad) *
                    Pose2(Position2(-pivot), 0.0);
    for (PiecePose& q : pieces) {
      if (q.assembly != a) continue;
      const Pose2 w = m * Pose2(q.center, q.yaw_rad);
      q.center = w.translation();
      q.yaw_rad = w.yaw();
    }
    world_.Rebuild();
  };
  auto clear = [&] {
    for (const Solid& s : world_.solids()) {
      if (s.piece < 0 || pieces[s.piece].assembly != a) continue;
      for (const Solid& o : world_.solids()) {
        if (o.piece >= 0 && pieces[o.piece].assembly == a) continue;
        if (SolidsOverlap(s, o)) return false;
      }
    }
    return true;
  };
  int last = 0;
  for (int step = 1; step <= 10; ++step) {
    place_at(step / 10.0);
    if (!clear()) break;
    last = step;
  }
  *fraction = last / 10.0;
  place_at(*fraction);
  return last > 0;
}

void Simulator::ScriptLift(int a) {
  auto& pieces = world_.mutable_state().pieces;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (pieces[i].assembly == a) ++script_lifts_[i];
  for (const ScriptedFault& f : scenario_.script) {
    if (f.kind != ScriptedFault::Kind::kDisplacePiece || f.when != ScriptedFault::When::kLift ||
        pieces[f.piece].assembly != a || script_lifts_[f.piece] != f.n)
      continue;
    // the structure is pushed before the arm closes on it: moved as far along the stated move as
    // it goes without entering another solid, then it rests (or falls) where it is
    double t = 0.0;
    if (MoveAssemblyClear(a, pieces[f.piece].center, f.move_m, f.turn_rad, &t)) {
      for (std::size_t i = 0; i < pieces.size(); ++i)
        if (pieces[i].assembly == a) landmarks_->Forget(scenario_.world.pieces[i].tag_id);
      ++world_version_;
      SettleAssembly(a);
    }
    LogFault(FaultKind::kMisplacedObject,
             fmt::format("scripted: piece '{}' moved {:.3f} m and {:.1f} deg just before its lift "
                         "{}{}",
                         scenario_.world.pieces[f.piece].name, t * f.move_m.norm(),
                         RadToDeg(t * f.turn_rad), f.n,
                         t < 1.0 ? fmt::format(" ({:.1f} of the stated move: another solid was in "
                                               "the way)",
                                               t)
                                 : std::string()));
  }
}

Pose2 Simulator::ScriptPlacement(const Pose2& robot_after) {
  const auto& pieces = world_.state().pieces;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (pieces[i].carried) ++script_placements_[i];
  Pose2 out = robot_after;
  for (const ScriptedFault& f : scenario_.script) {
    if (f.kind == ScriptedFault::Kind::kMissedDetection &&
        f.when == ScriptedFault::When::kPlacement && pieces[f.piece].carried &&
        script_placements_[f.piece] == f.n)
      StartGlare(static_cast<int>(&f - scenario_.script.data()),
                 fmt::format("after placement {}", f.n));
    if (f.kind == ScriptedFault::Kind::kFramePose && f.when == ScriptedFault::When::kPlacement &&
        pieces[f.piece].carried && script_placements_[f.piece] == f.n)
      StartFramePose(static_cast<int>(&f - scenario_.script.data()),
                     fmt::format("after placement {} of piece '{}'", f.n,
                                 scenario_.world.pieces[f.piece].name));
    if (f.kind != ScriptedFault::Kind::kDisplacePiece ||
        f.when != ScriptedFault::When::kPlacement || !pieces[f.piece].carried ||
        script_placements_[f.piece] != f.n)
      continue;
    // the structure lands moved by the stated offset (world frame) and turned about the piece
    const Position2 at = (out * carried_offsets_[f.piece]).translation();
    out = Pose2(Position2(at + f.move_m), 0.0) * Pose2(0, 0, f.turn_rad) *
          Pose2(Position2(-at), 0.0) * out;
    LogFault(FaultKind::kEncoderMiscalibration,
             fmt::format("scripted: placement {} of piece '{}' set down {:.3f} m and {:.1f} deg "
                         "off where the arm put it",
                         f.n, scenario_.world.pieces[f.piece].name, f.move_m.norm(),
                         RadToDeg(f.turn_rad)));
  }
  return out;
}

void Simulator::ScriptDrive(bool turn) {
  const auto& pieces = world_.state().pieces;
  for (std::size_t k = 0; k < scenario_.script.size(); ++k) {
    const ScriptedFault& f = scenario_.script[k];
    if (f.kind != ScriptedFault::Kind::kWheelSlip || f.on_turn != turn) continue;
    const bool carrying = std::all_of(f.carrying.begin(), f.carrying.end(),
                                      [&pieces](int i) { return pieces[i].carried; });
    if (!carrying || ++script_drives_[k] != f.n) continue;
    script_slip_at_s_ = time_s_ + f.after_s;
    script_slip_entry_ = static_cast<int>(k);
  }
}

void Simulator::ApplyScriptedSlip() {
  script_slip_at_s_.reset();
  const ScriptedFault& f = scenario_.script[script_slip_entry_];
  pose_ = pose_ * Pose2(f.move_m.x(), f.move_m.y(), f.turn_rad);  // unseen by odometry
  LogFault(FaultKind::kDrift,
           fmt::format("scripted: wheels slipped on {} {}: {:.3f} m, {:.3f} m, {:.1f} deg "
                       "unseen by odometry",
                       f.on_turn ? "turn" : "drive", f.n, f.move_m.x(), f.move_m.y(),
                       RadToDeg(f.turn_rad)));
}

void Simulator::ScriptCommand(const planner::BehaviourCommand& command) {
  const std::string name = planner::CommandName(command);
  double distance = 0.0;
  if (const auto* c = std::get_if<planner::ClimbRamp>(&command)) distance = c->distance_m;
  if (const auto* c = std::get_if<planner::CrossBridge>(&command)) distance = c->distance_m;
  for (std::size_t k = 0; k < scenario_.script.size(); ++k) {
    const ScriptedFault& f = scenario_.script[k];
    if (f.kind != ScriptedFault::Kind::kLostCommand || f.command != name ||
        (f.reversing && !(distance < 0.0)) || ++script_drives_[k] != f.n)
      continue;
    script_lost_at_s_ = time_s_ + f.after_s;
    script_lost_entry_ = static_cast<int>(k);
    script_lost_from_z_ = z_;
    script_lost_from_ = pose_.translation();
  }
}

void Simulator::StartGlare(int entry, const std::string& when) {
  const ScriptedFault& f = scenario_.script[entry];
  script_glare_frames_[entry] = f.frames;
  const auto& piece = scenario_.world.pieces[f.piece];
  LogFault(FaultKind::kMissedDetection,
           fmt::format("scripted: glare over tag {} (piece '{}') in the {} frames {}", piece.tag_id,
                       piece.name, f.frames, when));
}

void Simulator::ScriptGlare(RenderEffects* fx) {
  for (std::size_t k = 0; k < scenario_.script.size(); ++k) {
    if (script_glare_frames_[k] <= 0) continue;
    --script_glare_frames_[k];
    fx->glare_tags.push_back(scenario_.world.pieces[scenario_.script[k].piece].tag_id);
  }
}

void Simulator::StartFramePose(int entry, const std::string& when) {
  const ScriptedFault& f = scenario_.script[entry];
  script_pose_frames_[entry] = f.frames;
  LogFault(FaultKind::kFeaturePoseError,
           fmt::format("scripted: the {} front frames {} report a pose off by {:.1f} deg of "
                       "pitch and {:.1f} deg of yaw",
                       f.frames, when, RadToDeg(f.pitch_rad), RadToDeg(f.yaw_rad)));
}

Eigen::Isometry3d Simulator::ScriptFramePose(const Eigen::Isometry3d& reported) {
  Eigen::Isometry3d out = reported;
  for (std::size_t k = 0; k < scenario_.script.size(); ++k) {
    if (script_pose_frames_[k] <= 0) continue;
    --script_pose_frames_[k];
    const ScriptedFault& f = scenario_.script[k];
    // camera frame: x right, y down, z forward; a turn by +pitch about x tilts z up
    out.linear() = Eigen::AngleAxisd(f.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                   out.linear() *
                   Eigen::AngleAxisd(f.pitch_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  }
  return out;
}

// --- scripted world events (Scenario::world_events): the world changes, nothing errs ----------

/** Sets when each event happens once that is known: an `at_s` event from the start, a `drive`
 * event when its drive command starts (@p drive: a drive command just started). */
void Simulator::ScheduleWorldEvents(bool drive) {
  const auto& pieces = world_.state().pieces;
  for (std::size_t k = 0; k < scenario_.world_events.size(); ++k) {
    const WorldEvent& e = scenario_.world_events[k];
    if (world_event_at_s_[k]) continue;
    if (e.at_s) world_event_at_s_[k] = *e.at_s;
    if (!drive || !std::all_of(e.carrying.begin(), e.carrying.end(),
                               [&pieces](int i) { return pieces[i].carried; }))
      continue;
    if (++world_event_drives_[k] == e.drive) world_event_at_s_[k] = time_s_ + e.after_s;
  }
}

/** Whether a table, box or wall of scenario object @p object may be set down now: no piece
 * overlaps it, and its footprint keeps 2 cm from the robot's cluster (RobotBody: no person sets
 * a box on the robot). */
bool Simulator::ObjectClear(int object) const {
  const Solid body = RobotBody(pose_, modules_);
  for (const Solid& s : world_.model().fixed) {
    if (s.object != object) continue;
    if (FootprintsOverlap(s, body, -0.01)) return false;
    for (const Solid& p : world_.solids())
      if (p.piece >= 0 && SolidsOverlap(s, p)) return false;
  }
  return true;
}

void Simulator::ApplyWorldEvents() {
  for (std::size_t k = 0; k < scenario_.world_events.size(); ++k) {
    if (world_event_done_[k] || !world_event_at_s_[k] || time_s_ < *world_event_at_s_[k]) continue;
    const WorldEvent& e = scenario_.world_events[k];
    if (e.object >= 0) {
      // a solid is set down where it is declared once nothing is in its way there
      if (!ObjectClear(e.object)) continue;
      world_event_done_[k] = true;
      world_.SetObjectHidden(e.object, false);
      ++world_version_;
      const Solid* s = nullptr;
      for (const Solid& f : world_.model().fixed)
        if (f.object == e.object) s = &f;
      world_changes_.push_back(
          {time_s_, fmt::format("world event: '{}' set down at {:.2f}, {:.2f}, {:.2f}",
                                world_.model().object_names[static_cast<std::size_t>(e.object)],
                                s->center.x(), s->center.y(), s->z_bottom_m)});
      spdlog::debug("sim: t={:.2f} s {}", time_s_, world_changes_.back().what);
      continue;
    }
    world_event_done_[k] = true;
    // a label is paint: no solid, no tag, nothing the localisation or the physics see changes
    world_.SetLabelHidden(e.label, false);
    const Label& l = world_.model().labels[static_cast<std::size_t>(e.label)];
    world_changes_.push_back(
        {time_s_, fmt::format("world event: '{}' appears at {:.2f}, {:.2f}, {:.2f}", l.name,
                              l.center.x(), l.center.y(), l.center.z())});
    spdlog::debug("sim: t={:.2f} s {}", time_s_, world_changes_.back().what);
  }
}

}  // namespace rampart::sim
