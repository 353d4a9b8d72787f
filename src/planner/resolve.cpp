/** @file
 * The mission executor's action resolution and motion: behaviours resolved against the design
 * library.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

Result<BehaviourStatus> Executor::Execute(const BehaviourCommand& cmd, const std::string& behaviour,
                                          const std::string& action) {
  RAMPART_RETURN_IF_ENDED(CheckTime());
  // the robot leaves where it felt the last drop (felt_edge_corrected)
  if (!std::holds_alternative<TurnInPlace>(cmd)) felt_standing_.reset();
  Emit("behaviour", fmt::format("{} ({}) in {}", behaviour, CommandName(cmd), configuration_),
       behaviour, "started", action);
  robot_.Start(cmd);
  BehaviourStatus st = robot_.Poll();
  double next_tick = robot_.Now();
  while (st.running()) {
    robot_.WaitFor(0.05);
    st = robot_.Poll();
    if (robot_.Now() >= next_tick) {
      belief_.MarkFootprint(robot_.EstimatedPose());
      if (options_.on_tick) options_.on_tick(robot_.Now());
      next_tick = robot_.Now() + 0.25;
    }
  }
  belief_.MarkFootprint(robot_.EstimatedPose());
  if (options_.on_tick) options_.on_tick(robot_.Now());
  if (st.succeeded()) {
    Emit("behaviour", fmt::format("{} done", behaviour), behaviour, "completed", action);
  } else {
    Emit("behaviour",
         fmt::format("{} failed: {} ({})", behaviour, FailureReasonName(st.failure), st.message),
         behaviour, "failed", st.message);
    if (st.failure == FailureReason::kTimeLimit) {
      return End(Outcome::kFailed, EndReason::kTimeLimit,
                 fmt::format("time limit of {:.0f} s reached", options_.time_limit_s),
                 "navigation");
    }
    if (st.failure == FailureReason::kFell || st.failure == FailureReason::kStructureCollapsed) {
      return End(Outcome::kFailed, EndReason::kFell, fmt::format("the robot fell: {}", st.message),
                 "hardware");
    }
  }
  return st;
}

/** Makes sure the robot is in a configuration with a behaviour satisfying @p req in @p env
 * (paper §III-C, library::DesignLibrary::Resolve: a behaviour of the current configuration, else
 * the cheapest chain of reconfigurations); none → "cannot be completed" with the library's
 * reason. */
Result<const library::Behaviour&> Executor::Ensure(const library::ActionRequirement& req,
                                                   const library::Environment& env,
                                                   const std::string& action) {
  const library::Resolution r = setup_.library.Resolve(configuration_, req, env);
  if (r.kind == library::Resolution::Kind::kBehaviour) return *r.behaviour;
  if (r.kind == library::Resolution::Kind::kReconfigure) {
    for (const library::Reconfiguration* step : r.path) {
      Emit("reconfiguration",
           fmt::format("reconfigure {} -> {}: {} needs {} ({})", configuration_, step->to, action,
                       r.behaviour->name, r.behaviour->configuration),
           step->to, "started", configuration_);
      for (int attempt = 0;; ++attempt) {
        RAMPART_ASSIGN_OR_END(const BehaviourStatus st,
                              Execute(Reconfigure{step->to}, "reconfigure", action));
        if (st.succeeded()) break;
        if (!Recover(RecoveryKind::kRetryReconfigure, st.message) ||
            attempt > options_.max_retries) {
          return End(Outcome::kFailed, EndReason::kReconfigurationFailed,
                     fmt::format("reconfiguration to {} failed: {}", step->to, st.message),
                     CategoryOfFailure(st.failure));
        }
      }
      result_.reconfigurations.push_back(configuration_ + "->" + step->to);
      Emit("reconfiguration", fmt::format("now {}", step->to), step->to, "completed",
           configuration_);
      configuration_ = step->to;
    }
    return *r.behaviour;
  }
  return End(Outcome::kCannotComplete, EndReason::kNoBehaviour,
             fmt::format("no behaviour for action {} in environment {}: {}", action, env.ToString(),
                         r.reason));
}

Result<const library::Behaviour&> Executor::Ensure(const std::string& property,
                                                   const std::string& env_type,
                                                   const std::string& action) {
  return Ensure(Requirement(property), Env(env_type), action);
}

NavGrid Executor::Grid(const map::ElevationMap& m, int ignore_tag) const {
  return Grid(m, std::vector<int>{ignore_tag});
}

NavGrid Executor::Grid(const map::ElevationMap& m, const std::vector<int>& ignore_tags) const {
  std::vector<std::uint8_t> blocked = felt_;
  // seen pieces are obstacles
  for (const auto& [tag, p] : belief_.pieces()) {
    // a placed structure is terrain now: the map has its heights (level checks block it)
    if (p.carried || p.used ||
        std::find(ignore_tags.begin(), ignore_tags.end(), tag) != ignore_tags.end())
      continue;
    const map::Index c = m.UncheckedIndexAt(p.pose.translation());
    const int r = static_cast<int>(std::ceil(0.06 / m.resolution()));
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const map::Index i(c.x() + dx, c.y() + dy);
        if (!m.IsInside(i) || dx * dx + dy * dy > r * r) continue;
        blocked[m.LinearIndex(i.x(), i.y())] = 1;
      }
    }
  }
  return BuildNavGrid(m, robot_.EstimatedPose().z_m, blocked, options_.navigation);
}

/** Drives to within @p tol of @p goal (then turns to @p yaw if given). */
Result<Executor::Reach> Executor::DriveTo(const Position2& goal, double tol,
                                          std::optional<double> yaw, const std::string& action,
                                          int ignore_tag) {
  for (int attempt = 0; attempt < 6; ++attempt) {
    const PoseEstimate est = robot_.EstimatedPose();
    if ((est.pose.translation() - goal).norm() <= tol) {
      if (yaw && std::abs(AngleDifference(*yaw, est.pose.yaw())) > 0.03) {
        RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", action));
        RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(TurnInPlace{*yaw}, "turn", action));
        if (!st.succeeded()) {
          if (!Recover(RecoveryKind::kRetryTurn, st.message)) {
            return End(Outcome::kFailed, EndReason::kTurnFailed, "turn failed: " + st.message,
                       CategoryOfFailure(st.failure));
          }
          continue;
        }
      }
      return Reach::kArrived;
    }
    const map::ElevationMap m = WorkingMap();
    const NavGrid g = Grid(m, ignore_tag);
    const auto path = PlanPath(g, est.pose.translation(), goal, std::max(0.02, tol * 0.8),
                               options_.navigation.unknown_cost);
    if (!path) return Reach::kNoPath;
    RAMPART_ASSIGN_OR_END(const library::Behaviour& b, Ensure("drive", "flat", action));
    DriveAlongPath cmd;
    cmd.waypoints = *path;
    cmd.final_yaw_rad = yaw;
    RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(cmd, b.name, action));
    if (st.succeeded()) continue;
    if (st.failure == FailureReason::kDropAhead || st.failure == FailureReason::kBlockedByLedge ||
        st.failure == FailureReason::kTooSteep) {
      FeelEdge(st.failure != FailureReason::kDropAhead);
      Observe();
      return Reach::kStopped;
    }
    RAMPART_ASSIGN_OR_END(
        const bool replanned,
        RecoverReplan(fmt::format("drive failed ({}); re-plan from the new estimate", st.message)));
    if (!replanned) {
      return End(Outcome::kFailed, EndReason::kDriveFailed, "drive failed: " + st.message,
                 CategoryOfFailure(st.failure));
    }
    Observe();
  }
  return Reach::kNoPath;
}

/** The cell at @p p is known free ground on the current navigation grid. */
bool Executor::IsFree(const Position2& p) const {
  const map::ElevationMap m = WorkingMap();
  const NavGrid g = Grid(m);
  const auto i = m.IndexAt(p);
  return i && g.At(i->x(), i->y()) == NavCell::kFree;
}

/** The cell at @p p is on the map and not blocked (free, or unknown: the robot's own table is
 * often known only along the strip it drove). */
bool Executor::IsStandable(const Position2& p) const {
  const map::ElevationMap m = WorkingMap();
  const NavGrid g = Grid(m);
  const auto i = m.IndexAt(p);
  return i && g.At(i->x(), i->y()) != NavCell::kBlocked;
}

/** Recovery (`free_ground`): no stance to reach @p what is planned from @p here on @p g (the
 * robot's cell hemmed in by the obstacles' inflation: it stands at a table's edge or beside a
 * piece, and the planner clears only 6 cm round its start): drives straight to the nearest
 * free cell 8-35 cm away (NearestFreeCell; the robot stops by itself at a drop), looks around
 * and @returns true to search again; false with recovery off or no free cell near. */
Result<bool> Executor::StepOntoFreeGround(const NavGrid& g, const Position2& here,
                                          const std::string& what, const std::string& action) {
  const std::optional<Position2> to = NearestFreeCell(g, here, 0.08, 0.35);
  if (!to || !Recover(RecoveryKind::kFreeGround,
                      fmt::format("no way from {:.2f}, {:.2f} to reach {}: step "
                                  "onto the free ground at {:.2f}, {:.2f}",
                                  here.x(), here.y(), what, to->x(), to->y())))
    return false;
  RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", action));
  DriveAlongPath cmd;
  cmd.waypoints = {*to};
  RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(cmd, "drive", action));
  if (!st.succeeded() && st.failure == FailureReason::kDropAhead) FeelEdge(false);
  RAMPART_RETURN_IF_ENDED(LookAround(8));
  return true;
}

}  // namespace rampart::planner::internal
