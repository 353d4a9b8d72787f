#include "world_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

namespace rampart::cli {

namespace {

/** How far the robot's true position is outside @p zone's rectangle (0 inside), metres. */
double DistanceOutside(const sim::Simulator& sim, const sim::Label& zone) {
  const Eigen::Vector3d n = zone.normal.normalized();
  const Eigen::Vector3d u = (zone.axis_u - zone.axis_u.dot(n) * n).normalized();
  const Eigen::Vector3d v = n.cross(u);
  const Eigen::Vector3d d =
      Eigen::Vector3d(sim.TruePose().x(), sim.TruePose().y(), sim.TrueZ()) - zone.center;
  const double du = std::max(0.0, std::abs(d.dot(u)) - zone.half_u_m);
  const double dv = std::max(0.0, std::abs(d.dot(v)) - zone.half_v_m);
  return std::hypot(du, dv);
}

viz::LogWorldCheck::Check RobotInZone(const sim::Simulator& sim, const std::string& goal,
                                      const planner::BoundObject& object) {
  viz::LogWorldCheck::Check c{goal, "robot_in_zone", false, ""};
  const std::string where = fmt::format("the robot is truly at ({:.3f}, {:.3f}, {:.3f})",
                                        sim.TruePose().x(), sim.TruePose().y(), sim.TrueZ());
  double nearest = std::numeric_limits<double>::infinity();
  const sim::Label* nearest_zone = nullptr;
  for (const sim::Label& l : sim.world().model().labels) {
    // a zone is a label on a horizontal surface (planner::BoundObject::Kind::kZone)
    if (l.color_name != object.color || std::abs(l.normal.normalized().z()) < 0.9) continue;
    if (sim.RobotInside(l)) {
      c.holds = true;
      c.detail = fmt::format("{}, inside {} ({:.3f} x {:.3f} m at ({:.3f}, {:.3f}, {:.3f}))", where,
                             l.name.empty() ? object.text : l.name, 2 * l.half_u_m, 2 * l.half_v_m,
                             l.center.x(), l.center.y(), l.center.z());
      return c;
    }
    const double d = DistanceOutside(sim, l);
    if (d < nearest) {
      nearest = d;
      nearest_zone = &l;
    }
  }
  if (!nearest_zone) {
    c.detail = fmt::format("{}; the world has no {}", where, object.text);
  } else if (nearest > 0) {
    c.detail = fmt::format("{}, {:.3f} m outside {}", where, nearest,
                           nearest_zone->name.empty() ? object.text : nearest_zone->name);
  } else {
    c.detail =
        fmt::format("{}, over {} but {:.3f} m off its surface (z {:.3f})", where,
                    nearest_zone->name.empty() ? object.text : nearest_zone->name,
                    std::abs(sim.TrueZ() - nearest_zone->center.z()), nearest_zone->center.z());
  }
  return c;
}

viz::LogWorldCheck::Check DrawerOpen(const sim::Simulator& sim, const std::string& goal,
                                     int drawer) {
  viz::LogWorldCheck::Check c{goal, "drawer_open", false, ""};
  const auto& open = sim.world().state().drawer_open_m;
  double most = 0;
  for (std::size_t d = 0; d < open.size(); ++d) {
    if (drawer < 1 || static_cast<std::size_t>(drawer) > open[d].size()) continue;
    most = std::max(most, open[d][drawer - 1]);
  }
  c.holds = most >= kDrawerOpenAtLeast_m;
  c.detail = fmt::format("drawer {} is truly open {:.3f} m (at least {:.2f} m counts as open)",
                         drawer, most, kDrawerOpenAtLeast_m);
  return c;
}

}  // namespace

viz::LogWorldCheck CheckAgainstWorld(const sim::Simulator& sim, const planner::MissionSetup& setup,
                                     const planner::MissionResult& result) {
  viz::LogWorldCheck wc;
  wc.claimed = result.outcome == planner::Outcome::kCompleted        ? "completed"
               : result.outcome == planner::Outcome::kCannotComplete ? "cannot_complete"
                                                                     : "failed";
  const planner::TaskController& ctl = result.controller;
  if (!ctl.strategy || result.controller_states.empty()) return wc;
  const int state = result.controller_states.back().second;
  const auto& vars = ctl.spec.variables();
  for (std::size_t v = 0; v < vars.size(); ++v) {
    if (vars[v].owner != synth::Player::kEnvironment) continue;
    if (!ctl.strategy->Value(ctl.spec, state, static_cast<int>(v))) continue;
    const std::string& name = vars[v].name;
    const auto it = setup.bindings.sensors.find(name);
    if (it == setup.bindings.sensors.end()) {
      wc.unchecked.push_back(name);
      continue;
    }
    const planner::SensorBinding& b = it->second;
    const std::string goal =
        fmt::format("{} ({} {})", name, planner::SensorBindingName(b.kind),
                    b.kind == planner::SensorBinding::Kind::kDone ? b.action : b.object.text);
    if (b.kind == planner::SensorBinding::Kind::kInside &&
        b.object.kind == planner::BoundObject::Kind::kZone) {
      wc.checks.push_back(RobotInZone(sim, goal, b.object));
      continue;
    }
    if (b.kind == planner::SensorBinding::Kind::kDone) {
      const auto a = setup.bindings.actions.find(b.action);
      if (a != setup.bindings.actions.end() &&
          a->second.kind == planner::ActionBinding::Kind::kOpenDrawer) {
        wc.checks.push_back(DrawerOpen(sim, goal, a->second.object.drawer));
        continue;
      }
    }
    wc.unchecked.push_back(goal);
  }
  return wc;
}

std::string JudgeVerdict(planner::Outcome claimed,
                         const std::optional<viz::LogWorldCheck>& world_check,
                         const std::optional<sim::Expectation>& expect) {
  switch (claimed) {
    case planner::Outcome::kCompleted:
      if (world_check && world_check->contradicted()) return "false_completed";
      return expect && !expect->feasible ? "expectation_wrong" : "completed";
    case planner::Outcome::kCannotComplete:
      if (!expect) return "cannot_unchecked";
      return expect->feasible ? "false_cannot" : "confirmed_cannot";
    case planner::Outcome::kFailed:
      return "failed";
  }
  return "failed";
}

}  // namespace rampart::cli
