#include "rampart/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "rampart/common/log.hpp"
#include "rampart/common/units.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/perception/tag_localizer.hpp"
#include "simulator_internal.hpp"

namespace rampart::sim {

using namespace internal;

namespace {

// FNV-1a over raw bytes
struct Hasher {
  std::uint64_t h = 1469598103934665603ull;
  void Bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  }
  void D(double x) { Bytes(&x, sizeof x); }
  void I(std::int64_t x) { Bytes(&x, sizeof x); }
};

}  // namespace

double Simulator::LedgeClimbLimit(int modules) {
  if (modules >= 4) return 0.08;
  if (modules >= 2) return 0.04;
  return kBump_m;
}

Simulator::Simulator(const Scenario& scenario, std::optional<std::uint64_t> seed)
    : scenario_(scenario),
      world_(scenario.world),
      rng_motion_(0),
      rng_sensor_(0),
      rng_fault_(0),
      rng_place_(0) {
  Rng root(seed.value_or(scenario.seed));
  rng_motion_ = root.Fork(1);
  rng_sensor_ = root.Fork(2);
  rng_fault_ = root.Fork(3);
  rng_place_ = root.Fork(4);
  Rng rng_setup = root.Fork(5);
  pose_ = scenario.robot.pose;
  z_ = scenario.robot.z_m;
  configuration_ = scenario.robot.configuration;
  modules_ = scenario.robot.modules;
  est_pose_ = pose_;  // the map's frame is where the robot starts
  const OdometrySpec& odo = scenario.sensors.odometry;
  odo_scale_err_ = rng_setup.Normal(0.0, odo.scale_sigma);
  odo_yaw_scale_err_ = rng_setup.Normal(0.0, odo.yaw_scale_sigma);
  est_z_bias_ = rng_setup.Normal(0.0, 0.002);
  status_.state = planner::BehaviourStatus::State::kIdle;
  // every piece starts as its own structure
  for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
    world_.mutable_state().pieces[i].assembly = next_assembly_++;
  }
  overlong_bridge_.assign(static_cast<std::size_t>(next_assembly_), false);
  // faults drawn once per run
  double magnitude = 1.0;
  if (Fault(FaultKind::kMisplacedObject, &magnitude) && !world_.state().pieces.empty()) {
    const int i = static_cast<int>(
        rng_setup.UniformInt(0, static_cast<std::int64_t>(world_.state().pieces.size()) - 1));
    PiecePose& p = world_.mutable_state().pieces[i];
    const Position2 drawn(rng_setup.Normal(0, 0.05 * magnitude),
                          rng_setup.Normal(0, 0.05 * magnitude));
    const double drawn_yaw = rng_setup.Normal(0, DegToRad(15.0) * magnitude);
    // a person sets a piece down where it does not go into another: where the drawn pose would, the
    // piece stops short along the drawn move, a few mm from the piece in its way (no draw: every
    // other seed runs as before)
    bool on_its_surface = false;
    for (const FaultSpec& f : scenario_.faults)
      on_its_surface |= f.kind == FaultKind::kMisplacedObject && f.on_its_surface;
    const SetDown down =
        SetDownAlongMove(world_, i, drawn, drawn_yaw, kSetUpClearance_m, on_its_surface);
    const Position2 d = down.fraction < 1.0 ? Position2(down.fraction * drawn) : drawn;
    const double dyaw = down.fraction < 1.0 ? down.fraction * drawn_yaw : drawn_yaw;
    p.center += d;
    p.yaw_rad = WrapAngle(p.yaw_rad + dyaw);
    world_.Rebuild();
    std::string pulled_back;
    if (down.fraction < 1.0) {
      pulled_back = fmt::format(
          " (pulled back to {:.2f} of the drawn {:.3f} m and {:.1f} deg, which {})", down.fraction,
          drawn.norm(), RadToDeg(drawn_yaw),
          down.overlapped >= 0
              ? fmt::format("met piece '{}'", scenario_.world.pieces[down.overlapped].name)
              : std::string("left its surface or met the furniture"));
    }
    LogFault(FaultKind::kMisplacedObject,
             fmt::format("piece '{}' set up {:.3f} m and {:.1f} deg away from its scenario pose{}",
                         scenario_.world.pieces[i].name, d.norm(), RadToDeg(dyaw), pulled_back));
  }
  if (Fault(FaultKind::kEncoderMiscalibration, &magnitude)) {
    encoder_fault_ = true;
    encoder_bias_m_ = (rng_setup.Bernoulli(0.5) ? 1 : -1) * 0.03 * magnitude;
    encoder_bias_rad_ = (rng_setup.Bernoulli(0.5) ? 1 : -1) * DegToRad(8.0) * magnitude;
    LogFault(FaultKind::kEncoderMiscalibration,
             fmt::format("arm encoders off: placements err by {:.3f} m and {:.1f} deg",
                         encoder_bias_m_, RadToDeg(encoder_bias_rad_)));
  }
  if (Fault(FaultKind::kCameraMiscalibration, &magnitude)) {
    // the front camera's extrinsics (paper §IV: the Astra on the sensor module) are off for the
    // run: the robot believes it d further forward along its optical axis and turned by a yaw
    // it is not, so every feature it maps is off by about d and a bearing (§VI: "the accuracy in
    // finding location and orientation of features was not high enough for the margin of error
    // of the robot when placing structures")
    const double d = (rng_setup.Bernoulli(0.5) ? 1 : -1) * 0.025 * magnitude;
    const double yaw = (rng_setup.Bernoulli(0.5) ? 1 : -1) * DegToRad(1.5) * magnitude;
    // camera frame: x right, y down, z forward; a yaw turns about y
    front_mount_error_ =
        Eigen::Translation3d(0.0, 0.0, d) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY());
    LogFault(FaultKind::kCameraMiscalibration,
             fmt::format("front camera mounting off: {:.3f} m along its axis, {:.1f} deg of yaw", d,
                         RadToDeg(yaw)));
  }
  // scripted faults draw nothing from the random streams: after the random ones, so that a seed's
  // draws are the same with or without a script
  script_lifts_.assign(world_.state().pieces.size(), 0);
  script_placements_.assign(world_.state().pieces.size(), 0);
  script_drives_.assign(scenario_.script.size(), 0);
  script_glare_frames_.assign(scenario_.script.size(), 0);
  script_pose_frames_.assign(scenario_.script.size(), 0);
  ApplySetupScript();
  world_event_done_.assign(scenario_.world_events.size(), false);
  world_event_at_s_.assign(scenario_.world_events.size(), std::nullopt);
  world_event_drives_.assign(scenario_.world_events.size(), 0);
  ScheduleWorldEvents(false);
  // pieces that touch are joined by their magnets; what is not supported falls
  for (int a = 0; a < next_assembly_; ++a) JoinAbutting(a);
  for (int a = 0; a < next_assembly_; ++a) {
    const bool used = std::any_of(world_.state().pieces.begin(), world_.state().pieces.end(),
                                  [a](const PiecePose& q) { return q.assembly == a; });
    if (used) SettleAssembly(a);
  }
  perception::TagDetectorOptions topt;
  tag_detector_ = std::make_unique<perception::TagDetector>(topt);
  landmarks_ = std::make_unique<perception::TagLandmarks>();
}

Simulator::~Simulator() = default;

// --- faults ---------------------------------------------------------------------------------

bool Simulator::Fault(FaultKind kind, double* magnitude) {
  for (const FaultSpec& f : scenario_.faults) {
    if (f.kind != kind) continue;
    // one draw per declared fault, whatever its probability, so streams stay aligned
    const bool hit = rng_fault_.Bernoulli(f.probability);
    if (hit) {
      if (magnitude) *magnitude = f.magnitude;
      return true;
    }
  }
  return false;
}

void Simulator::LogFault(FaultKind kind, std::string detail) {
  faults_.push_back({time_s_, kind, std::move(detail)});
  spdlog::debug("sim: t={:.2f} s fault {}: {}", time_s_, FaultKindName(kind),
                faults_.back().detail);
}

// --- behaviours -----------------------------------------------------------------------------

void Simulator::Fail(planner::FailureReason reason, std::string message) {
  status_.state = planner::BehaviourStatus::State::kFailed;
  status_.failure = reason;
  status_.message = std::move(message);
  status_.finished_s = time_s_;
  queue_.clear();
  lost_command_at_s_.reset();
  script_lost_at_s_.reset();
  slip_at_s_.reset();
  if (script_slip_at_s_) ApplyScriptedSlip();
  Localise();
}

void Simulator::Succeed() {
  status_.state = planner::BehaviourStatus::State::kSucceeded;
  status_.failure = planner::FailureReason::kNone;
  status_.finished_s = time_s_;
  lost_command_at_s_.reset();
  script_lost_at_s_.reset();
  slip_at_s_.reset();
  if (script_slip_at_s_) ApplyScriptedSlip();
  Localise();
}

void Simulator::QueueGoTo(const Pose2& target_est) {
  Primitive go;
  go.kind = Primitive::Kind::kGoTo;
  go.waypoint = target_est.translation();
  queue_.push_back(go);
  Primitive turn;
  turn.kind = Primitive::Kind::kTurn;
  turn.target_yaw = target_est.yaw();
  queue_.push_back(turn);
}

void Simulator::Start(const planner::BehaviourCommand& command) {
  using planner::FailureReason;
  if (status_.running()) {
    // refuse without disturbing the running behaviour
    spdlog::debug("sim: Start({}) refused: a behaviour is running", planner::CommandName(command));
    return;
  }
  status_ = planner::BehaviourStatus{};
  status_.state = planner::BehaviourStatus::State::kRunning;
  status_.started_s = time_s_;
  queue_.clear();
  if (fallen_) {
    Fail(FailureReason::kFell, "the robot has fallen and cannot move");
    return;
  }
  if (time_s_ >= scenario_.time_limit_s) {
    Fail(FailureReason::kTimeLimit,
         fmt::format("time limit of {} s reached", scenario_.time_limit_s));
    return;
  }
  const bool motion = std::holds_alternative<planner::DriveAlongPath>(command) ||
                      std::holds_alternative<planner::ClimbRamp>(command) ||
                      std::holds_alternative<planner::CrossBridge>(command) ||
                      std::holds_alternative<planner::ClimbLedge>(command) ||
                      std::holds_alternative<planner::DescendLedge>(command) ||
                      std::holds_alternative<planner::TurnInPlace>(command);
  auto straight = [&](double distance, double speed, bool up, bool down) {
    Primitive p;
    p.kind = Primitive::Kind::kStraight;
    p.remaining_m = distance;
    p.speed_mps = speed;
    p.ledge_up = up;
    p.ledge_down = down;
    queue_.push_back(p);
  };
  auto act = [&](double seconds, std::function<bool()> begin, std::function<void()> end) {
    Primitive p;
    p.kind = Primitive::Kind::kAct;
    p.remaining_s = seconds;
    p.begin = std::move(begin);
    p.end = std::move(end);
    queue_.push_back(std::move(p));
  };
  if (const auto* c = std::get_if<planner::DriveAlongPath>(&command)) {
    if (c->waypoints.empty() || !(c->speed_mps > 0)) {
      Fail(FailureReason::kInvalidCommand, "drive needs waypoints and a positive speed");
      return;
    }
    for (const Position2& w : c->waypoints) {
      Primitive go;
      go.kind = Primitive::Kind::kGoTo;
      go.waypoint = w;
      go.speed_mps = std::min(c->speed_mps, 0.2);
      queue_.push_back(go);
    }
    if (c->final_yaw_rad) {
      Primitive turn;
      turn.kind = Primitive::Kind::kTurn;
      turn.target_yaw = *c->final_yaw_rad;
      queue_.push_back(turn);
    }
  } else if (const auto* c = std::get_if<planner::ClimbRamp>(&command)) {
    QueueGoTo(c->start);
    straight(c->distance_m, timing_.climb_speed_mps, false, false);
  } else if (const auto* c = std::get_if<planner::CrossBridge>(&command)) {
    QueueGoTo(c->start);
    straight(c->distance_m, timing_.climb_speed_mps, false, false);
  } else if (const auto* c = std::get_if<planner::ClimbLedge>(&command)) {
    QueueGoTo(c->start);
    straight(c->distance_m, timing_.climb_speed_mps, true, false);
  } else if (const auto* c = std::get_if<planner::DescendLedge>(&command)) {
    QueueGoTo(c->start);
    straight(c->distance_m, timing_.climb_speed_mps, false, true);
  } else if (const auto* c = std::get_if<planner::TurnInPlace>(&command)) {
    Primitive turn;
    turn.kind = Primitive::Kind::kTurn;
    turn.target_yaw = c->yaw_rad;
    queue_.push_back(turn);
  } else if (const auto* c = std::get_if<planner::PickUp>(&command)) {
    const int tag = c->tag_id;
    act(
        timing_.pick_up_s, [this, tag] { return (DoPickUp(tag), status_.running()); }, [] {});
  } else if (const auto* c = std::get_if<planner::Place>(&command)) {
    const Pose2 target = c->target;
    act(
        timing_.place_s,
        [this] {
          if (carried_assembly_ < 0) {
            Fail(FailureReason::kNotCarrying, "place: the robot carries nothing");
            return false;
          }
          return true;
        },
        [this, target] { DoPlace(target); });
  } else if (const auto* c = std::get_if<planner::OpenDrawer>(&command)) {
    const double pull = c->pull_m;
    const int drawer = c->drawer;
    if (!(pull > 0) || pull > 0.6) {
      Fail(FailureReason::kInvalidCommand, "openDrawer: pull must be in (0, 0.6] m");
      return;
    }
    if (drawer < 0) {
      Fail(FailureReason::kInvalidCommand,
           fmt::format("openDrawer: drawer must be 1 or more (0: the lowest in reach), got {}",
                       drawer));
      return;
    }
    act(
        timing_.attach_s, [] { return true; },
        [this, pull, drawer] { DoOpenDrawer(pull, drawer); });
  } else if (const auto* c = std::get_if<planner::Reconfigure>(&command)) {
    const std::string name = c->configuration;
    if (name.empty()) {
      Fail(FailureReason::kInvalidCommand, "reconfigure: empty configuration name");
      return;
    }
    act(
        timing_.reconfigure_s, [] { return true; }, [this, name] { configuration_ = name; });
  }
  // hardware and navigation faults of this behaviour
  double magnitude = 1.0;
  if (Fault(FaultKind::kLostCommand)) {
    lost_command_at_s_ = time_s_ + rng_fault_.Uniform(0.5, 4.0);
  }
  if (motion && Fault(FaultKind::kDrift, &magnitude)) {
    slip_at_s_ = time_s_ + rng_fault_.Uniform(0.5, 5.0);
    (void)magnitude;
  }
  if (std::holds_alternative<planner::DriveAlongPath>(command) && status_.running()) {
    ScriptDrive(false);
    ScheduleWorldEvents(true);
  }
  if (std::holds_alternative<planner::TurnInPlace>(command) && status_.running()) ScriptDrive(true);
  if (status_.running()) ScriptCommand(command);
  if (queue_.empty() && status_.running()) Succeed();
}

void Simulator::Cancel() {
  if (status_.running()) Fail(planner::FailureReason::kCancelled, "cancelled");
}

void Simulator::WaitFor(double duration_s) {
  const std::int64_t n = std::max<std::int64_t>(1, std::llround(duration_s / kDt));
  for (std::int64_t i = 0; i < n; ++i) Tick();
}

void Simulator::Tick() {
  time_s_ += kDt;
  ++ticks_;
  ApplyWorldEvents();
  if (!status_.running()) return;
  if (time_s_ >= scenario_.time_limit_s) {
    Fail(planner::FailureReason::kTimeLimit,
         fmt::format("time limit of {} s reached", scenario_.time_limit_s));
    return;
  }
  if (lost_command_at_s_ && time_s_ >= *lost_command_at_s_) {
    LogFault(FaultKind::kLostCommand, "a wireless command was lost; the behaviour aborted");
    Fail(planner::FailureReason::kLostCommand, "a command to a module was lost");
    return;
  }
  if (script_lost_at_s_ && time_s_ >= *script_lost_at_s_) {
    const ScriptedFault& f = scenario_.script[script_lost_entry_];
    const double up = z_ - script_lost_from_z_;
    const double come = (pose_.translation() - script_lost_from_).norm();
    if ((f.above_m <= 0.0 || up >= f.above_m) && come >= f.after_m) {
      LogFault(FaultKind::kLostCommand,
               fmt::format("scripted: {} command {}{} lost {:.1f} s and {:.3f} m in, {:.3f} m "
                           "above its start; the behaviour aborted",
                           f.command, f.n, f.reversing ? " (reversing)" : "",
                           time_s_ - (*script_lost_at_s_ - f.after_s), come, up));
      Fail(planner::FailureReason::kLostCommand, "a command to a module was lost");
      return;
    }
  }
  if (slip_at_s_ && time_s_ >= *slip_at_s_) {
    slip_at_s_.reset();
    const double along = rng_fault_.Normal(0.0, 0.06), lateral = rng_fault_.Normal(0.0, 0.03);
    const double dyaw = rng_fault_.Normal(0.0, DegToRad(8.0));
    pose_ = pose_ * Pose2(along, lateral, dyaw);  // the estimate does not see the slip
    LogFault(FaultKind::kDrift,
             fmt::format("wheels slipped: {:.3f} m, {:.3f} m, {:.1f} deg unseen by "
                         "odometry",
                         along, lateral, RadToDeg(dyaw)));
  }
  if (script_slip_at_s_ && time_s_ >= *script_slip_at_s_) ApplyScriptedSlip();
  double dt = kDt;
  while (dt > 1e-12 && status_.running() && !queue_.empty()) {
    Primitive& p = queue_.front();
    bool done = false;
    switch (p.kind) {
      case Primitive::Kind::kGoTo: {
        // resolve into a turn and a straight run, from where the robot believes it is
        const Position2 d = p.waypoint - est_pose_.translation();
        const double dist = d.norm();
        Primitive turn, run;
        turn.kind = Primitive::Kind::kTurn;
        turn.target_yaw = dist > 1e-3 ? std::atan2(d.y(), d.x()) : est_pose_.yaw();
        run.kind = Primitive::Kind::kStraight;
        run.remaining_m = dist;
        run.speed_mps = p.speed_mps;
        queue_.pop_front();
        queue_.push_front(run);
        queue_.push_front(turn);
        continue;
      }
      case Primitive::Kind::kTurn: {
        const double err = AngleDifference(p.target_yaw, est_pose_.yaw());
        const double step = timing_.turn_rate_radps * dt;
        if (std::abs(err) <= step) {
          MoveOdometry(0.0, err / (1.0 + odo_yaw_scale_err_));
          done = true;
          dt = 0;
        } else {
          MoveOdometry(0.0, std::copysign(step, err) / (1.0 + odo_yaw_scale_err_));
          dt = 0;
        }
        break;
      }
      case Primitive::Kind::kStraight:
        done = StepStraight(p, dt);
        dt = 0;
        break;
      case Primitive::Kind::kAct:
        if (!p.begun) {
          p.begun = true;
          if (p.begin && !p.begin()) return;
        }
        if (p.remaining_s <= dt + 1e-12) {
          dt -= p.remaining_s;
          auto end = std::move(p.end);
          queue_.pop_front();
          if (end) end();
          if (!status_.running()) return;
          continue;
        }
        p.remaining_s -= dt;
        dt = 0;
        break;
    }
    if (!status_.running()) return;
    if (done) queue_.pop_front();
  }
  UpdateCarried();
  since_localise_s_ += kDt;
  if (since_localise_s_ >= timing_.localise_period_s) Localise();
  if (status_.running() && queue_.empty()) Succeed();
}

// The highest surface under the wheels around @p p (a span bridges narrow gaps), ignoring what the
// robot carries.
double Simulator::WheelSupport(const Position2& p) const {
  const Position2 u = pose_.Heading();
  double h = 0;
  for (const double s : {-kWheelSpan_m, 0.0, kWheelSpan_m}) {
    h = std::max(h, world_.SurfaceHeight(p + s * u, carried_assembly_));
  }
  return h;
}

bool Simulator::StepStraight(Primitive& p, double dt) {
  using planner::FailureReason;
  const double dir = p.remaining_m >= 0 ? 1.0 : -1.0;
  // odometry says we moved ds_est; the wheels really moved ds_est / (1 + scale error)
  double ds_est = std::min(std::abs(p.remaining_m), p.speed_mps * dt);
  const double ds = dir * ds_est / (1.0 + odo_scale_err_);
  const Pose2 next = pose_ * Pose2(ds, 0.0, 0.0);
  if (dir > 0) {
    // the physics under the front of the sensor module
    const Position2 u = pose_.Heading();
    const Position2 front = next * Position2(kSensorFront_m + 0.005, 0.0);
    const double h_new = WheelSupport(front);
    const double rise_window = WheelSupport(front) - WheelSupport(front - 0.02 * u);
    const double delta = h_new - z_;
    const double run = std::abs(ds);
    // rises of the last ticks that were each too small to count as a step: a steep face climbed in
    // small steps is still a wall
    p.recent_rise[p.recent_next] = 0.0;
    if (delta > kBump_m) {
      // a step: only the ledge behaviour lifts the front over it, within the cluster's limit
      const double limit = p.ledge_up ? LedgeClimbLimit(modules_) : kBump_m;
      if (delta > limit) {
        Fail(FailureReason::kBlockedByLedge,
             fmt::format("a ledge of {:.3f} m stops the robot (limit {:.3f} m for {} modules)",
                         delta, limit, modules_));
        return false;
      }
      p.ledge_up = false;  // one ledge per behaviour
      Primitive pause;     // lifting the front over the ledge takes time
      pause.kind = Primitive::Kind::kAct;
      pause.remaining_s = timing_.ledge_climb_s;
      queue_.push_front(pause);
    } else if (delta > run * std::tan(kEasySlope_rad) &&
               delta <= run * std::tan(paper::kMaxRampIncline_rad + 0.01) + 1e-9) {
      // driving up an incline; a wedge's own slope names it: of the wedges under the wheels'
      // span, the one rising nearest the heading. Not merely one the span reaches: on two
      // wedges back to back (bridge-80) the span about the apex reaches the down wedge, which
      // rises the other way, while the wheels still climb the up wedge
      double incline = std::atan2(rise_window, 0.02);
      const Solid* wedge = nullptr;
      for (const double span : {-kWheelSpan_m, 0.0, kWheelSpan_m}) {
        for (const Solid& s : world_.solids()) {
          if (s.shape != Shape::kWedge || s.piece < 0 || world_.state().pieces[s.piece].carried)
            continue;
          if (!s.TopAt(front + span * u)) continue;
          if (!wedge || std::abs(AngleDifference(s.yaw_rad, pose_.yaw())) <
                            std::abs(AngleDifference(wedge->yaw_rad, pose_.yaw()))) {
            wedge = &s;
            incline = std::atan2(s.size_m.z(), s.size_m.x());
          }
        }
      }
      if (modules_ < paper::kMinModulesForRamp) {
        Fail(FailureReason::kTooFewModules,
             fmt::format("a {:.0f} deg incline needs {} or more modules; the cluster has {}",
                         RadToDeg(incline), paper::kMinModulesForRamp, modules_));
        return false;
      }
      // the ramp's rise direction must be near the heading (the wedges' funnelled walls)
      if (wedge) {
        const double mis = std::abs(AngleDifference(wedge->yaw_rad, pose_.yaw()));
        if (mis > kRampAlign_rad) {
          Fail(FailureReason::kTooSteep,
               fmt::format("the ramp is misaligned by {:.0f} deg (tolerance {:.0f} deg)",
                           RadToDeg(mis), RadToDeg(kRampAlign_rad)));
          return false;
        }
      }
    } else if (delta > 1e-9) {
      p.recent_rise[p.recent_next] = delta;
      double sum = 0;
      for (const double r : p.recent_rise) sum += r;
      if (sum > kBump_m) {
        Fail(FailureReason::kBlockedByLedge,
             fmt::format("a face steeper than 45 deg ({:.3f} m within a few cm) stops the robot",
                         sum));
        return false;
      }
    } else if (delta < -kBump_m) {
      const double fall = -delta;
      const bool slope = -rise_window <= 0.02 * std::tan(paper::kMaxRampIncline_rad + 0.01) &&
                         fall <= -rise_window + kBump_m;
      if (!slope && !(p.ledge_down && fall <= kMaxDescent_m)) {
        Fail(FailureReason::kDropAhead,
             fmt::format("an edge of {:.3f} m ahead; the robot stops", fall));
        return false;
      }
    }
    // an over-long bridge gives way under the cluster (§III-B)
    for (const Solid& s : world_.solids()) {
      if (s.piece < 0 || !s.TopAt(front)) continue;
      const PiecePose& pp = world_.state().pieces[s.piece];
      if (pp.carried || pp.assembly < 0) continue;
      if (std::abs(*s.TopAt(front) - h_new) > 1e-6) continue;
      if (overlong_bridge_[pp.assembly]) {
        const int a = pp.assembly;
        for (PiecePose& q : world_.mutable_state().pieces) {
          if (q.assembly == a) q.z_bottom_m = 0.0;
        }
        world_.Rebuild();
        for (PiecePose& q : world_.mutable_state().pieces) {
          if (q.assembly == a) q.z_bottom_m = world_.SupportBelow(q.center, 10.0, a);
        }
        world_.Rebuild();
        events_.push_back({time_s_, "a bridge longer than 480 mm collapsed under the robot"});
        pose_ = next;
        z_ = world_.SurfaceHeight(pose_.translation());
        fallen_ = true;
        Fail(FailureReason::kStructureCollapsed,
             "the bridge gave way under the cluster (longer than 480 mm)");
        return false;
      }
    }
    p.recent_next = (p.recent_next + 1) % p.recent_rise.size();
    z_ = h_new;
  } else {
    z_ = WheelSupport(next * Position2(kSensorFront_m, 0.0));
  }
  pose_ = next;
  MoveOdometry(ds, 0.0);
  p.remaining_m -= dir * ds_est;
  return std::abs(p.remaining_m) < 1e-9;
}

void Simulator::MoveOdometry(double ds_true, double dyaw_true) {
  const OdometrySpec& o = scenario_.sensors.odometry;
  if (dyaw_true != 0.0) pose_ = Pose2(pose_.translation(), pose_.yaw() + dyaw_true);
  const double ds_meas = ds_true * (1.0 + odo_scale_err_);
  const double dyaw_meas = dyaw_true * (1.0 + odo_yaw_scale_err_);
  const double travel = std::abs(ds_true) + 0.1 * std::abs(dyaw_true);
  const double sq = std::sqrt(travel);
  const double nx = travel > 0 ? rng_motion_.Normal(0.0, o.xy_noise_per_sqrt_m * sq) : 0.0;
  const double nyaw = travel > 0 ? rng_motion_.Normal(0.0, o.yaw_noise_per_sqrt_m * sq) : 0.0;
  est_pose_ = est_pose_ * Pose2(ds_meas + nx, 0.0, dyaw_meas + nyaw);
  const double s2 =
      o.xy_noise_per_sqrt_m * o.xy_noise_per_sqrt_m * travel + std::pow(o.scale_sigma * ds_true, 2);
  est_cov_(0, 0) += s2;
  est_cov_(1, 1) += s2 + std::pow(ds_true * std::sqrt(est_cov_(2, 2)), 2);
  est_cov_(2, 2) += o.yaw_noise_per_sqrt_m * o.yaw_noise_per_sqrt_m * travel +
                    std::pow(o.yaw_scale_sigma * dyaw_true, 2);
}

// --- manipulation ---------------------------------------------------------------------------

void Simulator::DoPickUp(int tag_id) {
  using planner::FailureReason;
  if (carried_assembly_ >= 0) {
    Fail(FailureReason::kAlreadyCarrying, "pickUp: the robot already carries a piece");
    return;
  }
  const int piece = world_.PieceWithTag(tag_id);
  if (piece < 0) {
    Fail(FailureReason::kNothingInReach,
         fmt::format("pickUp: no piece with tag {} in reach", tag_id));
    return;
  }
  ScriptLift(world_.state().pieces[piece].assembly);
  const PiecePose& pp = world_.state().pieces[piece];
  const Position2 rel = pose_.ToBody(pp.center);
  const double dz = pp.z_bottom_m - z_;
  if (!InReach(rel) || dz > 0.1 || dz < -0.1) {
    Fail(FailureReason::kNothingInReach,
         fmt::format("pickUp: no piece with tag {} in reach", tag_id));
    return;
  }
  // the whole magnet-joined structure comes along; nothing may rest on top of it
  carried_assembly_ = pp.assembly;
  carried_at_.reset();
  carried_offsets_.assign(world_.state().pieces.size(), Pose2());
  for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
    PiecePose& q = world_.mutable_state().pieces[i];
    if (q.assembly != carried_assembly_) continue;
    q.carried = true;
    carried_offsets_[i] = Pose2(pose_.ToBody(q.center), q.yaw_rad - pose_.yaw());
    q.z_bottom_m = q.z_bottom_m - z_ + 0.01;  // lifted 1 cm, relative to the robot's ground
    landmarks_->Forget(scenario_.world.pieces[i].tag_id);
  }
  UpdateCarried();
}

void Simulator::UpdateCarried() {
  if (carried_assembly_ < 0) return;
  if (carried_at_ && IsApprox(*carried_at_, pose_, 1e-12, 1e-12)) return;
  carried_at_ = pose_;
  bool moved = false;
  for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
    PiecePose& q = world_.mutable_state().pieces[i];
    if (!q.carried) continue;
    const Pose2 w = pose_ * carried_offsets_[i];
    q.center = w.translation();
    q.yaw_rad = w.yaw();
    moved = true;
  }
  if (moved) {
    world_.Rebuild();
    ++world_version_;
  }
}

bool Simulator::RobotInside(const Label& label, double height_tolerance_m) const {
  // the label's plane: u along its first side, v across, both in the surface
  const Eigen::Vector3d n = label.normal.normalized();
  const Eigen::Vector3d u = (label.axis_u - label.axis_u.dot(n) * n).normalized();
  const Eigen::Vector3d v = n.cross(u);
  const Eigen::Vector3d d = Eigen::Vector3d(pose_.x(), pose_.y(), z_) - label.center;
  return std::abs(d.dot(u)) <= label.half_u_m && std::abs(d.dot(v)) <= label.half_v_m &&
         std::abs(d.dot(n)) <= height_tolerance_m;
}

void Simulator::DoPlace(const Pose2& target_est) {
  using planner::FailureReason;
  // where the robot believes the target is, relative to itself; the arm puts it there in reality
  const Pose2 rel = est_pose_.Inverse() * target_est;
  if (!InReach(rel.translation())) {
    Fail(FailureReason::kInvalidCommand,
         fmt::format("place: target {} is out of the arm's reach", target_est.ToString()));
    return;
  }
  const double sigma_m = 0.004, sigma_rad = DegToRad(1.5);
  Pose2 err(rng_place_.Normal(0, sigma_m), rng_place_.Normal(0, sigma_m),
            rng_place_.Normal(0, sigma_rad));
  if (encoder_fault_)
    err = Pose2(err.x() + encoder_bias_m_, err.y(), err.yaw() + encoder_bias_rad_);
  const Pose2 placed = pose_ * rel * err;
  // the carried structure keeps its shape; its reference piece goes to `placed`: the carried piece
  // with the lowest AprilTag id, the one rule a robot can know too (planner::Place; untagged pieces
  // count only when none is tagged, then the first in the scenario)
  int ref = -1;
  for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
    if (!world_.state().pieces[i].carried) continue;
    const int tag = scenario_.world.pieces[i].tag_id;
    const int ref_tag = ref < 0 ? -1 : scenario_.world.pieces[ref].tag_id;
    if (ref < 0 || (tag >= 0 && (ref_tag < 0 || tag < ref_tag))) ref = static_cast<int>(i);
  }
  RAMPART_DEMAND(ref >= 0);
  const Pose2 ref_off = carried_offsets_[ref];
  // a virtual robot pose that puts ref there (and a scripted placement error on top)
  const Pose2 robot_after = ScriptPlacement(placed * ref_off.Inverse());
  std::vector<PiecePose> backup = world_.state().pieces;
  const int a = carried_assembly_;
  double base = 0.0;
  for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
    PiecePose& q = world_.mutable_state().pieces[i];
    if (!q.carried) continue;
    const Pose2 w = robot_after * carried_offsets_[i];
    q.center = w.translation();
    q.yaw_rad = w.yaw();
    q.carried = false;
  }
  world_.Rebuild();
  // resting height: the highest support under any of the structure's bottom faces
  auto resting = [&](bool centres_only) {
    double lift = -1e9;
    for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
      const PiecePose& q = world_.state().pieces[i];
      if (q.assembly != a) continue;
      const double rel_z = q.z_bottom_m - 0.01;  // bottom relative to the robot's ground, carried
      Solid probe;
      probe.center = q.center;
      probe.yaw_rad = q.yaw_rad;
      probe.size_m = scenario_.world.pieces[i].size_m;
      for (const auto& c : probe.FootprintCorners()) {
        if (centres_only) break;
        const Position2 pt = q.center + 0.95 * (c - q.center);
        lift = std::max(lift, world_.SupportBelow(pt, z_ + rel_z + 0.2, a) - rel_z);
      }
      lift = std::max(lift, world_.SupportBelow(q.center, z_ + rel_z + 0.2, a) - rel_z);
    }
    return lift;
  };
  // magnets pull a piece set down next to another flush against it (and square to it), at the
  // height it comes to rest: a piece set on a block is pulled against its neighbour of that layer
  // (the structure's heights are still relative to the robot's ground while carried). Before the
  // pull, what is under the pieces' centres says which layer that is (a corner set a few mm over
  // its neighbour does not lift it onto it)
  SnapToNeighbour(a, resting(true) - 0.01);
  base = resting(false);
  for (PiecePose& q : world_.mutable_state().pieces) {
    if (q.assembly == a) q.z_bottom_m = base + (q.z_bottom_m - 0.01);
  }
  world_.Rebuild();
  // refuse a placement into a solid (the structure would intersect something): the footprints'
  // separating-axis test, each shrunk by kPlaceContact_m on every side, so a piece set up to
  // 2 kPlaceContact_m (one placement sigma, 4 mm) into what it is set against is taken to rest
  // flush with it (the gripper's release lets it be pushed back by the face it meets), while a
  // solid thinner than the piece passing under its footprint between its corners (a drawer's
  // front, 1-2 cm) is refused
  constexpr double kPlaceContact_m = 0.002;
  for (const Solid& s : world_.solids()) {
    if (s.piece >= 0 && world_.state().pieces[s.piece].assembly == a) continue;
    for (const Solid& t : world_.solids()) {
      if (t.piece < 0 || world_.state().pieces[t.piece].assembly != a) continue;
      const bool z_overlap = s.z_top_m() > t.z_bottom_m + 2e-3 && t.z_top_m() > s.z_bottom_m + 2e-3;
      if (!z_overlap) continue;
      const bool inside = FootprintsOverlap(s, t, kPlaceContact_m);
      if (inside) {
        world_.mutable_state().pieces = backup;
        world_.Rebuild();
        UpdateCarried();
        Fail(FailureReason::kPlacementBlocked, "place: the target is occupied");
        return;
      }
    }
  }
  carried_assembly_ = -1;
  ++world_version_;
  JoinAbutting(a);
  SettleAssembly(a);
}

void Simulator::SnapToNeighbour(int a, double z_offset) {
  const auto& specs = scenario_.world.pieces;
  auto& pieces = world_.mutable_state().pieces;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].assembly != a || specs[i].kind == SolidKind::kPlank) continue;
    for (std::size_t j = 0; j < pieces.size(); ++j) {
      const PiecePose& qj = pieces[j];
      if (qj.assembly == a || qj.carried || specs[j].kind == SolidKind::kPlank) continue;
      const PiecePose& qi = pieces[i];
      const double d = (qi.center - qj.center).norm();
      const double dyaw = std::remainder(qi.yaw_rad - qj.yaw_rad, kPi / 2);
      if (d < 0.06 || d > 0.10 || std::abs(qi.z_bottom_m + z_offset - qj.z_bottom_m) > 0.02 ||
          std::abs(dyaw) > DegToRad(10)) {
        continue;
      }
      // the face of j that i is against, and where i sits flush with it
      const Position2 rel = Pose2(qj.center, qj.yaw_rad).ToBody(qi.center);
      const Position2 face = std::abs(rel.x()) >= std::abs(rel.y())
                                 ? Position2(std::copysign(paper::kBlockSide_m, rel.x()), 0.0)
                                 : Position2(0.0, std::copysign(paper::kBlockSide_m, rel.y()));
      const Position2 flush = Pose2(qj.center, qj.yaw_rad) * face;
      // turn the structure about piece i by -dyaw, then move piece i onto `flush`
      const Pose2 pivot(qi.center, 0.0);
      const Pose2 move = Pose2(flush, 0.0) * Pose2(0, 0, -dyaw) * pivot.Inverse();
      for (PiecePose& q : pieces) {
        if (q.assembly != a) continue;
        const Pose2 w = move * Pose2(q.center, q.yaw_rad);
        q.center = w.translation();
        q.yaw_rad = w.yaw();
      }
      world_.Rebuild();
      return;
    }
  }
}

// Magnets join faces that touch (blocks front and back, wedges' back faces, §III-B): structures
// whose 80 mm pieces abut, level and square to each other, become one.
void Simulator::JoinAbutting(int a) {
  const auto& specs = scenario_.world.pieces;
  for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
    const PiecePose qi = world_.state().pieces[i];
    if (qi.assembly != a || specs[i].kind == SolidKind::kPlank) continue;
    for (std::size_t j = 0; j < world_.state().pieces.size(); ++j) {
      const PiecePose qj = world_.state().pieces[j];
      if (qj.assembly == a || qj.carried || specs[j].kind == SolidKind::kPlank) continue;
      const double d = (qi.center - qj.center).norm();
      const double dz = std::abs(qi.z_bottom_m - qj.z_bottom_m);
      const double dyaw = std::abs(std::remainder(qi.yaw_rad - qj.yaw_rad, kPi / 2));
      const bool side = std::abs(d - paper::kBlockSide_m) < 0.012 && dz < 0.01;
      const bool stacked = d < 0.012 && std::abs(dz - paper::kBlockSide_m) < 0.01;
      if ((side || stacked) && dyaw < DegToRad(10)) {
        const int other = qj.assembly;
        for (PiecePose& q : world_.mutable_state().pieces) {
          if (q.assembly == other) q.assembly = a;
        }
      }
    }
  }
}

// Support of a rigid structure: the supported points of its bottom faces must surround its centre
// of mass, else it tips and falls; a structure resting on two separate supports is a bridge, which
// must not be longer than 480 mm to carry the robot.
void Simulator::SettleAssembly(int a) {
  std::vector<Position2> supported;
  Position2 com(0, 0);
  double mass = 0;
  Position2 axis(1, 0);
  double smin = 1e9, smax = -1e9;
  for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
    const PiecePose& q = world_.state().pieces[i];
    if (q.assembly != a) continue;
    const PieceSpec& spec = scenario_.world.pieces[i];
    const bool wedge = spec.kind == SolidKind::kWedge;
    // MDF pieces (§III-B); a plank of the same material, 700 kg/m^3
    const double m = wedge                            ? paper::kWedgeMass_kg
                     : spec.kind == SolidKind::kBlock ? paper::kBlockMass_kg
                                                      : 700.0 * spec.size_m.prod();
    const Pose2 frame(q.center, q.yaw_rad);
    com += m * (frame * Position2(wedge ? spec.size_m.x() / 6 : 0.0, 0.0));
    mass += m;
    axis = frame.Heading();
    for (int gx = -4; gx <= 4; ++gx) {
      for (int gy = -2; gy <= 2; ++gy) {
        const Position2 pt =
            frame * Position2(gx * 0.95 * spec.size_m.x() / 8, gy * 0.95 * spec.size_m.y() / 4);
        const double under = world_.SupportBelow(pt, q.z_bottom_m + 1e-4, a);
        if (std::abs(under - q.z_bottom_m) < 2e-3) supported.push_back(pt);
      }
    }
  }
  com /= mass;
  bool stable = false;
  if (!supported.empty()) {
    const Position2 perp(-axis.y(), axis.x());
    double amin = 1e9, amax = -1e9, pmin = 1e9, pmax = -1e9;
    for (const Position2& s : supported) {
      amin = std::min(amin, s.dot(axis));
      amax = std::max(amax, s.dot(axis));
      pmin = std::min(pmin, s.dot(perp));
      pmax = std::max(pmax, s.dot(perp));
    }
    stable = com.dot(axis) >= amin - 1e-9 && com.dot(axis) <= amax + 1e-9 &&
             com.dot(perp) >= pmin - 1e-9 && com.dot(perp) <= pmax + 1e-9;
    // a bridge: supports on two sides of an unsupported middle
    std::vector<double> along;
    for (const Position2& s : supported) along.push_back(s.dot(axis));
    std::sort(along.begin(), along.end());
    bool gap = false;
    for (std::size_t k = 1; k < along.size(); ++k) gap |= along[k] - along[k - 1] > 0.03;
    for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
      const PiecePose& q = world_.state().pieces[i];
      if (q.assembly != a) continue;
      Solid fp;
      fp.center = q.center;
      fp.yaw_rad = q.yaw_rad;
      fp.size_m = scenario_.world.pieces[i].size_m;
      for (const auto& c : fp.FootprintCorners()) {
        smin = std::min(smin, c.dot(axis));
        smax = std::max(smax, c.dot(axis));
      }
    }
    if (static_cast<std::size_t>(a) >= overlong_bridge_.size())
      overlong_bridge_.resize(a + 1, false);
    overlong_bridge_[a] = gap && (smax - smin) > paper::kMaxBridgeLength_m + 1e-9;
  }
  if (stable) return;
  // it falls: every piece drops onto what is under it, the lowest first, so that a piece stacked
  // on another of the structure lands on it again (not through it onto the ground below)
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
    PiecePose& q = world_.mutable_state().pieces[i];
    if (q.assembly != a) continue;
    order.emplace_back(q.z_bottom_m, i);
    q.z_bottom_m = -10.0;
  }
  std::sort(order.begin(), order.end());
  world_.Rebuild();
  for (const auto& [z, i] : order) {
    PiecePose& q = world_.mutable_state().pieces[i];
    q.z_bottom_m = world_.SurfaceHeight(q.center);  // the others still lie far below
    world_.Rebuild();
  }
  events_.push_back(
      {time_s_, fmt::format("a structure of assembly {} was not supported and fell", a)});
}

std::uint64_t Simulator::StateHash() const {
  Hasher h;
  h.D(time_s_);
  h.I(ticks_);
  for (const Pose2& p : {pose_, est_pose_}) {
    h.D(p.x());
    h.D(p.y());
    h.D(p.yaw());
  }
  h.D(z_);
  for (const PiecePose& p : world_.state().pieces) {
    h.D(p.center.x());
    h.D(p.center.y());
    h.D(p.z_bottom_m);
    h.D(p.yaw_rad);
    h.I(p.assembly);
  }
  for (const auto& d : world_.state().drawer_open_m) {
    for (const double o : d) h.D(o);
  }
  for (const FaultEvent& f : faults_) {
    h.D(f.time_s);
    h.I(static_cast<int>(f.kind));
    h.Bytes(f.detail.data(), f.detail.size());
  }
  h.I(static_cast<int>(status_.state));
  h.I(static_cast<int>(status_.failure));
  return h.h;
}

}  // namespace rampart::sim
