// `rampart run SCENARIO` and `rampart batch SCENARIO`: the paper's experiments end to end (§V):
// the simulator (sim) stands in for the robot, the planner perceives, decides, builds and reports.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "batch.hpp"
#include "commands.hpp"
#include "generate_commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/log.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/map/png.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/sim/mission_setup.hpp"
#include "rampart/sim/simulator.hpp"
#include "rampart/viz/canvas.hpp"
#include "rampart/viz/feature_render.hpp"
#include "rampart/viz/map_render.hpp"
#include "rampart/viz/mission_log.hpp"
#include "run_mission.hpp"
#include "verdicts.hpp"
#include "world_check.hpp"

namespace rampart::cli {

namespace {

std::string Hex(const sim::Rgb8& c) { return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b); }

/** The world's true elevation map over the planner's map extent (for the log and pictures). */
map::ElevationMap TruthMap(const sim::World& world, const map::ElevationMap& like) {
  map::ElevationMap m(like.size_x(), like.size_y(), like.resolution(), like.origin());
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      m.at(ix, iy) = static_cast<float>(world.SurfaceHeight(m.CellCenter({ix, iy})));
    }
  }
  return m;
}

/** A top-down picture of the world now: true heights, pieces, the robot (for the key-moment strip,
 * paper Figs. 7 and 8). */
map::RgbImage Moment(const sim::Simulator& sim, const map::ElevationMap& extent,
                     const std::string& caption) {
  // crop to the area around the robot and the objects: 2.4 m square centred between robot and
  // the mean of the pieces
  const map::ElevationMap truth = TruthMap(sim.world(), extent);
  viz::MapRenderOptions opt;
  opt.pixels_per_cell = 3;
  opt.legend = false;
  viz::MapFrame frame;
  map::RgbImage img = viz::RenderElevationMap(truth, opt, &frame);
  const Pose2 p = sim.TruePose();
  // the robot: a dark rectangle with its heading
  const Position2 c0 = p * Position2(-0.12, -0.05), c1 = p * Position2(0.05, 0.05);
  for (double ax = -0.12; ax <= 0.05; ax += 0.005) {
    for (double ay = -0.05; ay <= 0.05; ay += 0.005) {
      const Eigen::Vector2d px = frame.ToPixel(p * Position2(ax, ay));
      const int x = static_cast<int>(px.x()), y = static_cast<int>(px.y());
      if (x >= 0 && y >= 0 && x < img.width && y < img.height) {
        std::uint8_t* q = img.at(x, y);
        q[0] = ax > 0.02 ? 250 : 30;
        q[1] = ax > 0.02 ? 60 : 30;
        q[2] = ax > 0.02 ? 60 : 40;
      }
    }
  }
  (void)c0;
  (void)c1;
  for (int y = 0; y < std::min(img.height, 22); ++y) {
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* q = img.at(x, y);
      q[0] = q[1] = q[2] = 255;
    }
  }
  viz::DrawText(img, 6, 4, caption, viz::kBlack, 2);
  return img;
}

map::RgbImage Strip(const std::vector<map::RgbImage>& panels) {
  if (panels.empty()) return map::RgbImage(1, 1, 255, 255, 255);
  int w = 0, h = 0;
  for (const auto& p : panels) {
    w += p.width + 6;
    h = std::max(h, p.height);
  }
  map::RgbImage out(w, h, 255, 255, 255);
  int x0 = 0;
  for (const auto& p : panels) {
    for (int y = 0; y < p.height; ++y) {
      std::copy(p.at(0, y), p.at(0, y) + 3 * p.width, out.at(x0, y));
    }
    x0 += p.width + 6;
  }
  return out;
}

/** A synthesized controller for the log (docs/mission-log.md, `controllers[]`): an integer
 * variable x of lo…hi shows as the propositions `x=lo` … `x=hi`, one true in each state. */
viz::LogController ControllerOf(const synth::Specification& spec, const synth::Strategy& st,
                                std::string id, std::string label, bool assembly) {
  viz::LogController lc;
  lc.id = std::move(id);
  lc.label = std::move(label);
  lc.assembly = assembly;
  const auto& vars = spec.variables();
  for (const synth::Variable& v : vars) {
    const bool input = v.owner == synth::Player::kEnvironment;
    if (v.kind == synth::Variable::Kind::kInteger) {
      for (std::int64_t x = v.lo; x <= v.hi; ++x)
        lc.propositions.push_back({fmt::format("{}={}", v.name, x), input});
    } else {
      lc.propositions.push_back({v.name, input});
    }
  }
  lc.initial = st.InitialStates();
  for (std::size_t i = 0; i < st.states.size(); ++i) {
    viz::LogController::State s;
    s.id = static_cast<int>(i);
    s.rank = st.states[i].goal;
    for (std::size_t v = 0; v < vars.size(); ++v) {
      const std::int64_t x = st.Value(spec, static_cast<int>(i), static_cast<int>(v));
      if (vars[v].kind == synth::Variable::Kind::kInteger)
        s.true_propositions.push_back(fmt::format("{}={}", vars[v].name, x));
      else if (x != 0)
        s.true_propositions.push_back(vars[v].name);
    }
    s.label = fmt::format("{}", fmt::join(s.true_propositions, ", "));
    s.successors = st.states[i].successors;
    lc.states.push_back(std::move(s));
  }
  return lc;
}

}  // namespace

RunOutput RunScenario(const std::filesystem::path& scenario_path, std::optional<std::uint64_t> seed,
                      const RunSettings& settings) {
  sim::Scenario scenario = sim::LoadScenario(scenario_path);
  sim::ScaleFaultRates(scenario, settings.fault_scale, "--fault-scale");
  planner::MissionSetup setup = sim::MissionSetupFor(scenario);
  sim::Simulator sim(scenario, seed);
  RunOutput out;
  out.seed = seed.value_or(scenario.seed);
  viz::MissionLog& log = out.log;
  log.name = scenario.name;
  log.scenario = scenario_path.string();
  log.seed = static_cast<std::int64_t>(out.seed);
  log.task = fmt::format("{}: sensors {}; actions {}", scenario.task_file.filename().string(),
                         fmt::join(setup.task.Names(task::PropositionKind::kSensor), ", "),
                         fmt::join(setup.task.Names(task::PropositionKind::kAction), ", "));
  log.time_limit_s = scenario.time_limit_s;
  log.robot_name = "SMORES-EP cluster";
  const int modules = scenario.robot.modules;
  for (int i = 0; i < modules; ++i)
    log.modules.push_back({fmt::format("m{}", i), "smores", {0.08, 0.08, 0.08}});
  log.modules.push_back({"sensor", "sensor", {0.09, 0.07, 0.07}});
  for (const auto& c : setup.library.configurations()) {
    viz::LogConfiguration lc;
    lc.name = c.name;
    // the modules in the library's footprint of the configuration: the sensor module at the front
    // (x in [0, 0.09]), the SMORES-EP modules behind it in rows across the footprint's width
    const double side = 0.08;
    const int rows = std::max(1, static_cast<int>(std::lround(c.footprint_width_m / side)));
    const int cols = (modules + rows - 1) / rows;
    const double dx = std::max(side, (c.footprint_length_m - 0.09) / std::max(1, cols));
    const double dy = std::max(side, c.footprint_width_m / rows);
    for (int i = 0; i < modules; ++i) {
      const int col = i / rows, row = i % rows;
      viz::Pose3 off{-dx * (col + 0.5), dy * (row - 0.5 * (rows - 1)), 0.04, 0, 0, 0};
      if (c.name == "Arm" && i == 0) off.z_m = 0.12;  // the arm's module, raised
      lc.modules.push_back({fmt::format("m{}", i), off});
    }
    lc.modules.push_back({"sensor", {0.045, 0, 0.035, 0, 0, 0}});
    for (const auto& b : setup.library.behaviours())
      if (b.configuration == c.name) lc.behaviours.push_back(b.name);
    log.configurations.push_back(lc);
  }
  const auto& model = scenario.world;
  for (std::size_t i = 0; i < model.pieces.size(); ++i) {
    const auto& p = model.pieces[i];
    viz::LogPiece lp;
    lp.id = p.name;
    lp.kind = p.kind == sim::SolidKind::kWedge ? viz::LogPiece::Kind::kWedge
                                               : viz::LogPiece::Kind::kBlock;
    lp.size_m = {p.size_m.x(), p.size_m.y(), p.size_m.z()};
    if (p.tag_id >= 0) lp.tags.push_back(p.tag_id);
    log.pieces.push_back(lp);
  }
  for (const sim::Solid& s : model.fixed) {
    viz::LogWorldObject o;
    const std::string name = s.object >= 0 ? model.object_names[s.object] : "object";
    o.id = fmt::format("{}#{}", name, log.objects.size());
    o.kind = name.find("table") != std::string::npos  ? "table"
             : name.find("wall") != std::string::npos ? "wall"
                                                      : "box";
    o.label = name;
    o.pose = {s.center.x(), s.center.y(), s.z_bottom_m, 0, 0, s.yaw_rad};
    o.size_m = {s.size_m.x(), s.size_m.y(), s.size_m.z()};
    o.color = Hex(s.color);
    log.objects.push_back(o);
  }
  for (const sim::Desk& d : model.desks) {
    log.objects.push_back({fmt::format("{}#{}", d.name, log.objects.size()),
                           "desk",
                           d.name,
                           {d.center.x(), d.center.y(), d.z_bottom_m, 0, 0, d.yaw_rad},
                           {d.size_m.x(), d.size_m.y(), d.size_m.z()},
                           Hex(d.color)});
  }
  for (const sim::Label& l : model.labels) {
    const double yaw = std::atan2(l.axis_u.y(), l.axis_u.x());
    log.objects.push_back(
        {fmt::format("{}#{}", l.name.empty() ? "label" : l.name, log.objects.size()),
         l.is_goal_zone ? "goal_zone" : "label",
         l.color_name + (l.is_goal_zone ? " goal zone" : " label"),
         {l.center.x(), l.center.y(), l.center.z(), 0, 0, yaw},
         {2 * l.half_u_m, 2 * l.half_v_m, 0},
         Hex(l.color)});
  }
  std::map<int, std::string> piece_of_tag;
  for (const auto& p : model.pieces) piece_of_tag[p.tag_id] = p.name;

  // the mission, sampling the truth for the timeline as it goes
  planner::MissionOptions options = sim::MissionOptionsFor(scenario);
  options.recovery = settings.recovery;
  options.without = settings.without;
  options.search.threads = settings.threads;
  std::vector<std::pair<std::string, double>> moments;  // caption, time
  std::vector<map::RgbImage> panels;
  map::ElevationMap extent =
      map::ElevationMap::Covering(scenario.robot.pose.translation() + options.belief.map_min,
                                  scenario.robot.pose.translation() + options.belief.map_max, 0.02);
  // the key-moment pictures show the scene: the robot's start, the pieces, the labels
  Position2 lo = scenario.robot.pose.translation(), hi = lo;
  auto grow = [&](const Position2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& p : model.initial_pieces) grow(p.center);
  for (const auto& l : model.labels) grow(l.center.head<2>());
  for (const auto& d : model.desks) grow(d.center);
  const map::ElevationMap scene =
      map::ElevationMap::Covering(lo - Position2(0.45, 0.45), hi + Position2(0.45, 0.45), 0.01);
  std::string current_action, current_behaviour;
  std::vector<std::string> controller_stack = {"task"};
  int controller_state = 0;
  // the assembly plan running (controller id, state), from its "started" event to "complete"
  std::optional<std::pair<std::string, int>> assembly_state;
  std::optional<double> assembly_done_s;  // shown in its last state until time moves on
  int assembly_plans_started = 0;
  double last_sample = -1;
  // a reconfiguration under way (from, to, start time): the modules move from layout to layout
  std::optional<std::tuple<std::string, std::string, double>> reconfiguring;
  std::map<std::string, std::string> placed_in;  // piece -> structure, once placed or attached
  // a sample every 0.5 s of motion and after every event (a discrete change: docs/mission-log.md)
  auto sample = [&](double t, bool force = false) {
    if (!force && t - last_sample < 0.5 && last_sample >= 0) return;
    last_sample = t;
    viz::LogSample s;
    s.t_s = t;
    s.pose = viz::Pose3::FromPose2(sim.TruePose(), sim.TrueZ());
    const planner::PoseEstimate est = sim.EstimatedPose();
    s.believed_pose = viz::Pose3::FromPose2(est.pose, est.z_m);
    s.configuration = sim.State().configuration;
    if (reconfiguring) {
      const auto& [from, to, t0] = *reconfiguring;
      const viz::LogConfiguration* a = viz::ConfigurationNamed(log, from);
      const viz::LogConfiguration* b = viz::ConfigurationNamed(log, to);
      if (a && b) {
        s.configuration = from + "->" + to;
        const double f = std::clamp((t - t0) / sim.timing().reconfigure_s, 0.0, 1.0);
        const auto pa = viz::ModulePosesIn(*a, s.pose), pb = viz::ModulePosesIn(*b, s.pose);
        for (std::size_t k = 0; k < pa.size() && k < pb.size(); ++k) {
          viz::Pose3 q = pa[k].pose;
          q.x_m += f * (pb[k].pose.x_m - q.x_m);
          q.y_m += f * (pb[k].pose.y_m - q.y_m);
          q.z_m += f * (pb[k].pose.z_m - q.z_m);
          s.modules.push_back({pa[k].id, q});
        }
      }
    }
    s.controllers.push_back({"task", controller_state});
    if (assembly_done_s && t > *assembly_done_s) {
      assembly_state.reset();
      assembly_done_s.reset();
    }
    if (assembly_state) s.controllers.push_back({assembly_state->first, assembly_state->second});
    if (!current_action.empty()) s.action = current_action;
    if (!current_behaviour.empty()) s.behaviour = current_behaviour;
    const auto& st = sim.world().state();
    for (std::size_t i = 0; i < st.pieces.size(); ++i) {
      viz::LogSample::PieceAt pa;
      pa.id = model.pieces[i].name;
      pa.pose = {st.pieces[i].center.x(),
                 st.pieces[i].center.y(),
                 st.pieces[i].z_bottom_m + (st.pieces[i].carried ? sim.TrueZ() : 0.0),
                 0,
                 0,
                 st.pieces[i].yaw_rad};
      pa.state = st.pieces[i].carried ? viz::LogSample::PieceAt::State::kCarried
                                      : viz::LogSample::PieceAt::State::kFree;
      if (const auto it = placed_in.find(pa.id); it != placed_in.end()) {
        pa.structure = it->second;
        if (!st.pieces[i].carried) pa.state = viz::LogSample::PieceAt::State::kPlaced;
      }
      if (st.pieces[i].carried) s.carried.push_back(pa.id);
      s.pieces.push_back(pa);
    }
    log.timeline.push_back(std::move(s));
  };
  options.on_tick = [&](double t) {
    sample(t);
    if (settings.interrupt_check) settings.interrupt_check();
  };
  auto moment = [&](const std::string& caption) {
    if (!settings.pictures) return;
    panels.push_back(Moment(sim, scene, caption));
    moments.emplace_back(caption, sim.Now());
  };
  moment("start");
  std::size_t faults_seen = 0;
  int structures_decided = 0;
  std::size_t world_events_seen = 0;
  options.on_event = [&](const planner::MissionEvent& e) {
    // faults the simulator logged since the last event (ground truth, for the log only)
    for (; faults_seen < sim.faults().size(); ++faults_seen) {
      const sim::FaultEvent& f = sim.faults()[faults_seen];
      log.events.push_back(viz::MakeFaultEvent(
          std::max(f.time_s, log.events.empty() ? 0.0 : log.events.back().t_s),
          sim::FaultCategoryName(sim::CategoryOf(f.kind)), sim::FaultKindName(f.kind), f.detail));
      if (settings.print)
        std::printf("[%7.1f s] FAULT %s: %s\n", f.time_s, sim::FaultKindName(f.kind),
                    f.detail.c_str());
    }
    const double t = std::max(e.t_s, log.events.empty() ? 0.0 : log.events.back().t_s);
    if (settings.print)
      std::printf("[%7.1f s] %-18s %s\n", e.t_s, e.kind.c_str(), e.summary.c_str());
    std::fflush(stdout);
    using viz::EventStatus;
    auto status = [&](const std::string& s) {
      return s == "completed"   ? EventStatus::kCompleted
             : s == "failed"    ? EventStatus::kFailed
             : s == "preempted" ? EventStatus::kPreempted
                                : EventStatus::kStarted;
    };
    // the world's scripted events since the last event (ground truth, for the log only)
    for (; world_events_seen < sim.world_changes().size(); ++world_events_seen) {
      const sim::PhysicsEvent& w = sim.world_changes()[world_events_seen];
      log.events.push_back({std::max(w.time_s, log.events.empty() ? 0.0 : log.events.back().t_s),
                            viz::EventKind::kNote, w.what, nlohmann::json::object()});
    }
    if (e.kind == "controller") {
      if (e.state >= 0) {
        controller_state = e.state;
        log.events.push_back(viz::MakeControllerStateEvent(t, "task", e.state, e.summary));
      } else {
        log.events.push_back({t, viz::EventKind::kNote, e.summary, nlohmann::json::object()});
      }
    } else if (e.kind == "assembly_plan") {
      if (e.status == "started")
        assembly_state.emplace(fmt::format("assembly-{}", assembly_plans_started++), e.state);
      if (assembly_state) {
        assembly_state->second = e.state;
        log.events.push_back(
            viz::MakeControllerStateEvent(t, assembly_state->first, e.state, e.summary));
      }
      if (e.status == "complete") assembly_done_s = e.t_s;
    } else if (e.kind == "action") {
      current_action = e.status == "started" ? e.name : "";
      log.events.push_back(viz::MakeActionEvent(t, e.name, status(e.status), e.summary));
      if (e.status == "preempted") log.events.back().fields["reason"] = e.detail;
    } else if (e.kind == "behaviour") {
      current_behaviour = e.status == "started" ? e.name : "";
      log.events.push_back(viz::MakeBehaviourEvent(t, e.name, sim.State().configuration, e.detail,
                                                   status(e.status), e.summary));
    } else if (e.kind == "reconfiguration") {
      log.events.push_back(viz::MakeReconfigurationEvent(
          t, e.status == "started" ? e.detail : e.detail, e.name, status(e.status), e.summary));
      if (e.status == "started") {
        reconfiguring.emplace(e.detail, e.name, e.t_s);
      } else {
        reconfiguring.reset();
      }
    } else if (e.kind == "perception") {
      log.events.push_back(
          viz::MakePerceptionEvent(t, e.name.empty() ? "detected" : e.name, e.summary));
    } else if (e.kind == "structure_decision") {
      std::vector<std::string> names;
      for (int tag : e.tags) names.push_back(piece_of_tag[tag]);
      log.events.push_back(viz::MakeStructureDecisionEvent(
          t, fmt::format("structure-{}", structures_decided++),
          fmt::format("char-{}-f{}", e.characterization, e.feature), names, e.summary, e.summary));
      log.events.back().fields["characterization"] = fmt::format("char-{}", e.characterization);
    } else if (e.kind == "structure") {
      log.events.push_back(viz::MakeStructureEvent(
          t, fmt::format("structure-{}", structures_decided - 1), e.status, e.summary));
      if (e.status == "placed") moment("placed " + e.name);
      if (e.status == "crossed" || e.status == "climbed") moment(e.status + " " + e.name);
      if (e.status == "assembled") moment("assembled " + e.name);
    } else if (e.kind == "piece") {
      const std::string piece = e.tags.empty() ? e.name : piece_of_tag[e.tags.front()];
      log.events.push_back(viz::MakePieceEvent(t, piece, e.status, e.summary));
      if ((e.status == "placed" || e.status == "attached") && structures_decided > 0)
        placed_in[piece] = fmt::format("structure-{}", structures_decided - 1);
      if (e.status == "picked_up" && panels.size() < 3) moment("picking up");
    } else if (e.kind == "recovery") {
      log.events.push_back(viz::MakeRecoveryEvent(t, e.name, e.summary));
    } else if (e.kind != "verdict") {
      log.events.push_back({t, viz::EventKind::kNote, e.summary, nlohmann::json::object()});
    }
    sample(e.t_s, /*force=*/true);  // the state after the change (controller, pieces, …)
  };
  out.result = planner::RunMission(sim, sim, setup, options);
  const planner::Outcome claimed = out.result.outcome;
  sample(sim.Now(), /*force=*/true);
  // the world confirms a "completed" or contradicts it (docs/mission-log.md, verdict.world_check)
  std::optional<viz::LogWorldCheck> world_check;
  if (out.result.outcome == planner::Outcome::kCompleted) {
    world_check = CheckAgainstWorld(sim, setup, out.result);
    if (settings.print) {
      for (const auto& c : world_check->checks)
        std::printf("world check: %s: %s: %s\n", c.goal.c_str(), c.holds ? "holds" : "CONTRADICTED",
                    c.detail.c_str());
    }
    if (world_check->contradicted()) {
      std::string why;
      for (const auto& c : world_check->checks)
        if (!c.holds) why += (why.empty() ? "" : "; ") + c.goal + ": " + c.detail;
      out.result.outcome = planner::Outcome::kFailed;
      out.result.end_reason = planner::EndReason::kContradictedByWorld;
      out.result.failure_category = "perception";
      out.result.reason = fmt::format(
          "the planner declared the mission completed ({}) but the world contradicts it: {}",
          out.result.reason, why);
    }
  }
  moment("done");
  const planner::MissionResult& r = out.result;
  // faults after the last event
  for (; faults_seen < sim.faults().size(); ++faults_seen) {
    const sim::FaultEvent& f = sim.faults()[faults_seen];
    log.events.push_back(viz::MakeFaultEvent(
        std::max(f.time_s, log.events.empty() ? 0.0 : log.events.back().t_s),
        sim::FaultCategoryName(sim::CategoryOf(f.kind)), sim::FaultKindName(f.kind), f.detail));
  }
  for (const sim::FaultEvent& f : sim.faults())
    out.faults.push_back(sim::FaultCategoryName(sim::CategoryOf(f.kind)));
  // the run's category in the paper's Table I
  if (r.outcome == planner::Outcome::kCompleted) {
    out.category = "success";
  } else if (r.outcome == planner::Outcome::kCannotComplete) {
    out.category = "cannot";
  } else {
    // diagnose the run as the paper's authors did theirs (sim::DiagnoseFailure): what the robot
    // saw failing, confirmed by a fault of that category the simulator injected; else a wrong
    // set-up; else the last fault injected before the end (the proximate cause)
    const std::string seen = r.failure_category.empty() ? "hardware" : r.failure_category;
    if (world_check && world_check->contradicted()) {
      out.category = "perception";  // the robot believed a goal reached that is not
    } else {
      out.category = sim::DiagnoseFailure(seen, out.faults);
    }
  }
  out.judgement = JudgeVerdict(claimed, world_check, scenario.expect);
  out.has_expectation = scenario.expect.has_value();
  // maps and characterizations
  log.maps.push_back({"world",
                      viz::LogMap::Source::kWorld,
                      0.0,
                      "ground truth",
                      TruthMap(sim.world(), extent),
                      viz::HeightEncoding::kUint16,
                      {}});
  log.world_map = "world";
  for (std::size_t i = 0; i < r.characterizations.size(); ++i) {
    const planner::CharacterizationSnapshot& s = r.characterizations[i];
    const std::string map_id = fmt::format("robot-{}", i);
    log.maps.push_back({map_id,
                        viz::LogMap::Source::kRobot,
                        s.t_s,
                        s.caption,
                        s.map,
                        viz::HeightEncoding::kUint16,
                        {}});
    viz::LogCharacterization c;
    c.id = fmt::format("char-{}", i);
    c.t_s = s.t_s;
    c.map_id = map_id;
    c.region_of_cell = s.regions.cell_region;
    for (const terrain::Region& reg : s.regions.regions) {
      c.regions.push_back({reg.id, true, static_cast<std::size_t>(reg.cells), reg.height_m,
                           fmt::format("region {}", reg.id)});
    }
    if (s.robot_region >= 0) c.robot_region = s.robot_region;
    if (s.goal_region >= 0) c.goal_region = s.goal_region;
    // the chosen feature and the best of every group
    std::vector<std::size_t> keep;
    for (const auto& g : s.result.groups) keep.push_back(g.members.front());
    if (s.chosen_feature >= 0) keep.push_back(static_cast<std::size_t>(s.chosen_feature));
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    for (std::size_t fi : keep) {
      const characterize::Feature& f = s.result.features[fi];
      const characterize::Template& t = setup.templates[f.template_index];
      viz::LogFeature lf;
      lf.id = fmt::format("char-{}-f{}", i, fi);
      lf.template_name = f.template_name;
      lf.pose = f.pose;
      lf.log_likelihood = f.log_likelihood;
      lf.log_threshold = t.size() * std::log(options.search.alpha);
      lf.score_cells = t.size();
      lf.regions = {f.first_region, f.second_region};
      lf.size_m = std::array<double, 2>{t.nx * t.cell_m, t.ny * t.cell_m};
      for (const Position2& p : characterize::FeatureCellCenters(t, f)) {
        const auto idx = s.map.IndexAt(p);
        if (idx)
          lf.cells.push_back(static_cast<std::uint32_t>(s.map.LinearIndex(idx->x(), idx->y())));
      }
      std::sort(lf.cells.begin(), lf.cells.end());
      lf.cells.erase(std::unique(lf.cells.begin(), lf.cells.end()), lf.cells.end());
      c.features.push_back(lf);
    }
    log.characterizations.push_back(std::move(c));
  }
  log.maps.push_back({"robot-final",
                      viz::LogMap::Source::kRobot,
                      r.t_s,
                      "the robot's map at the end",
                      r.final_map,
                      viz::HeightEncoding::kUint16,
                      {}});
  // the task controller
  if (!r.controller.strategy) {
    for (auto& s : log.timeline) s.controllers.clear();
  }
  if (r.controller.strategy)
    log.controllers.push_back(
        ControllerOf(r.controller.spec, *r.controller.strategy, "task", "task controller", false));
  // each structure's assembly plan (paper §III-C), as it ran
  for (std::size_t i = 0; i < r.assembly_plans.size(); ++i) {
    const planner::AssemblyPlanLog& a = r.assembly_plans[i];
    log.controllers.push_back(
        ControllerOf(a.spec, a.strategy, fmt::format("assembly-{}", i),
                     fmt::format("assembly plan of {}",
                                 r.structures[static_cast<std::size_t>(a.structure)].design),
                     true));
  }
  for (std::size_t i = 0; i < r.structures.size(); ++i) {
    const planner::BuiltStructure& b = r.structures[i];
    viz::LogStructure ls;
    ls.id = fmt::format("structure-{}", i);
    ls.kind = b.kind;
    ls.library_entry = b.design;
    if (b.characterization >= 0) {
      ls.characterization = fmt::format("char-{}", b.characterization);
      ls.feature = fmt::format("char-{}-f{}", b.characterization, b.feature_index);
    }
    for (int tag : b.tags) ls.pieces.push_back(piece_of_tag[tag]);
    if (b.t_placed_s > 0) ls.placed_pose = viz::Pose3::FromPose2(b.pose, b.z_m);
    if (b.assembly_plan >= 0) ls.assembly_plan = fmt::format("assembly-{}", b.assembly_plan);
    ls.t_decided_s = b.t_decided_s;
    if (b.t_placed_s > 0) ls.t_placed_s = b.t_placed_s;
    log.structures.push_back(ls);
  }
  viz::LogVerdict v;
  v.outcome = r.outcome == planner::Outcome::kCompleted ? viz::LogVerdict::Outcome::kCompleted
              : r.outcome == planner::Outcome::kCannotComplete
                  ? viz::LogVerdict::Outcome::kCannotComplete
                  : viz::LogVerdict::Outcome::kFailed;
  v.reason = r.reason;
  v.t_s = std::max(r.t_s, log.events.empty() ? 0.0 : log.events.back().t_s);
  v.category = out.category == "cannot" ? "" : out.category;
  v.code = planner::EndReasonName(r.end_reason);
  v.world_check = world_check;
  v.judgement = out.judgement;
  if (scenario.expect) v.expectation = {scenario.expect->feasible, scenario.expect->reason};
  log.events.push_back(
      {v.t_s, viz::EventKind::kVerdict, fmt::format("verdict: {}", r.reason),
       nlohmann::json{
           {"reason", r.reason},
           {"outcome", r.outcome == planner::Outcome::kCompleted        ? "completed"
                       : r.outcome == planner::Outcome::kCannotComplete ? "cannot_complete"
                                                                        : "failed"}}});
  log.verdict = v;
  out.panels = std::move(panels);
  out.moments = std::move(moments);
  return out;
}

void WriteRunOutputs(const std::filesystem::path& dir, RunOutput& out,
                     const std::vector<characterize::Template>& templates) {
  std::filesystem::create_directories(dir);
  const planner::MissionResult& r = out.result;
  for (std::size_t i = 0; i < r.characterizations.size(); ++i) {
    const auto& s = r.characterizations[i];
    const std::string name = fmt::format("characterized-{}.png", i);
    viz::WriteCharacterizationPng(dir / name, s.map, s.regions, templates, s.result);
    out.log.pictures.push_back({viz::LogPicture::Kind::kCharacterizedMap, name, s.t_s, s.caption,
                                fmt::format("char-{}", i)});
  }
  if (!out.panels.empty()) {
    map::WritePngRgb(dir / "moments.png", Strip(out.panels));
    out.log.pictures.push_back(
        {viz::LogPicture::Kind::kKeyMoment, "moments.png", std::nullopt,
         "key moments: start, picking up, placing, crossing or climbing, done", ""});
  }
  try {
    viz::WriteViewerDirectory(dir, out.log);
  } catch (const InputError& e) {
    // no built viewer: the log alone
    spdlog::info("run: {}; writing mission.json alone", e.what());
    viz::WriteMissionLog(dir / "mission.json", out.log);
  }
}

namespace {

/** `--without KIND`: every name a recovery or correction of the registry (exit 2 otherwise). */
void CheckWithout(const std::vector<std::string>& without) {
  const std::vector<std::string> kinds = planner::RecoveryKindNames();
  for (const std::string& name : without) {
    if (std::find(kinds.begin(), kinds.end(), name) == kinds.end())
      throw InputError(
          fmt::format("--without: '{}' is no recovery or correction (expected one "
                      "of: {})",
                      name, fmt::join(kinds, ", ")));
  }
}

}  // namespace

void AddRunCommands(CLI::App& app, Action* action) {
  auto* run = app.add_subcommand(
      "run", "Run a scenario end to end: perceive, decide, build, report (paper §V)");
  static std::string scenario;
  static std::optional<std::uint64_t> seed;
  static std::string out_dir;
  static bool no_recovery = false;
  static bool quiet = false;
  run->add_option("SCENARIO", scenario, "scenario YAML (data/scenarios/…)")->required();
  run->add_option("--seed", seed, "seed (default: the scenario's)");
  run->add_option("--out", out_dir, "write DIR/mission.json, a viewer and PNG pictures");
  run->add_flag("--no-recovery", no_recovery, "do not retry failed behaviours");
  run->add_flag("--quiet", quiet, "print only the verdict");
  static std::vector<std::string> without;
  run->add_option("--without", without,
                  "refuse this recovery or correction whatever its cap (a kind of the policy "
                  "registry, docs/planner.md; repeatable)");
  static double fault_scale = 1.0;
  run->add_option("--fault-scale", fault_scale,
                  "multiply every fault probability by S >= 0 (0 = no injected faults; noise "
                  "unchanged)");
  run->callback([action] {
    *action = [] {
      RunSettings settings;
      settings.recovery = !no_recovery;
      settings.fault_scale = fault_scale;
      CheckWithout(without);
      settings.without = without;
      settings.print = !quiet;
      settings.pictures = !out_dir.empty();
      RunOutput out = RunScenario(scenario, seed, settings);
      if (!out_dir.empty()) {
        WriteRunOutputs(out_dir, out, characterize::LoadShippedTemplates());
        std::printf(
            "mission log: %s\npictures: %s/characterized-*.png, %s/moments.png\nviewer: rampart "
            "view %s\n",
            (std::filesystem::path(out_dir) / "mission.json").string().c_str(), out_dir.c_str(),
            out_dir.c_str(), out_dir.c_str());
      }
      std::printf("verdict: %s: %s (%.1f s simulated)\n", planner::OutcomeName(out.result.outcome),
                  out.result.reason.c_str(), out.result.t_s);
      PrintJudgement(out);
      switch (out.result.outcome) {
        case planner::Outcome::kCompleted:
          return 0;
        case planner::Outcome::kCannotComplete:
          return 3;
        case planner::Outcome::kFailed:
          return 1;
      }
      return 1;
    };
  });

  auto* batch = app.add_subcommand(
      "batch", "Run many seeds of a scenario; print the paper's Table I outcome table");
  static int runs = 20;
  static std::uint64_t first_seed = 1;
  static int jobs = 2;
  static bool batch_no_recovery = false;
  static std::string batch_scenario;
  batch->add_option("SCENARIO", batch_scenario, "scenario YAML (or --generate FAMILY)");
  AddGeneratedBatchOptions(batch);
  batch->add_option("--runs", runs, "number of runs")->check(CLI::Range(1, 100000));
  batch->add_option("--seed", first_seed, "first seed (runs use seed, seed+1, …)");
  batch->add_option("--jobs", jobs, "parallel runs")->check(CLI::Range(1, 64));
  batch->add_flag("--no-recovery", batch_no_recovery, "do not retry failed behaviours");
  static std::vector<std::string> batch_without;
  batch->add_option("--without", batch_without,
                    "refuse this recovery or correction whatever its cap (repeatable)");
  static double batch_fault_scale = 1.0;
  batch->add_option("--fault-scale", batch_fault_scale,
                    "multiply every fault probability by S >= 0 (0 = no injected faults; noise "
                    "unchanged)");
  static std::string batch_json;
  batch->add_option("--json", batch_json,
                    "also write OUT: the table and every run's outcome, as JSON (docs/batch.md)");
  batch->callback([action] {
    *action = [] {
      RunSettings settings;
      settings.recovery = !batch_no_recovery;
      settings.print = false;
      settings.pictures = false;
      settings.threads = 1;
      settings.fault_scale = batch_fault_scale;
      CheckWithout(batch_without);
      settings.without = batch_without;
      const std::optional<std::filesystem::path> json =
          batch_json.empty() ? std::nullopt : std::optional<std::filesystem::path>(batch_json);
      CheckJsonTarget(json);
      if (GeneratedBatchRequested())
        return RunBatchPlan(GeneratedBatch(batch_scenario, runs, first_seed, jobs, settings), json);
      if (batch_scenario.empty())
        throw InputError("batch: give a SCENARIO, or --generate FAMILY for generated worlds");
      // bad input fails here, before any thread starts
      sim::Scenario checked = sim::LoadScenario(batch_scenario);
      sim::ScaleFaultRates(checked, settings.fault_scale, "--fault-scale");
      return RunBatchPlan(ScenarioBatch(batch_scenario, runs, first_seed, jobs, settings), json);
    };
  });
}

std::string FormatBatchTable(const BatchTable& t) {
  std::string s = t.fault_scale == 1.0 ? fmt::format("{}: {} runs\n", t.scenario, t.runs)
                                       : fmt::format("{}: {} runs, fault rates x{}\n", t.scenario,
                                                     t.runs, t.fault_scale);
  s += fmt::format("{:<12} {:>6} {:>7}\n", "outcome", "runs", "share");
  for (const char* k :
       {"success", "perception", "navigation", "hardware", "setup", "cannot", "error"}) {
    const auto it = t.counts.find(k);
    const int n = it == t.counts.end() ? 0 : it->second;
    if (n == 0 && (std::string(k) == "cannot" || std::string(k) == "error")) continue;
    s += fmt::format("{:<12} {:>6} {:>6.1f}%\n", k, n, 100.0 * n / std::max(1, t.runs));
  }
  s += FormatJudgements(t);
  s += FormatCodes(t);
  for (const auto& f : t.failures) {
    // a false verdict is named after the reason, so that a line still starts "seed N: category:"
    const std::string verdict = f.judgement == "false_cannot" || f.judgement == "false_completed"
                                    ? fmt::format(" [{}]", JudgementLabel(f.judgement))
                                    : "";
    if (f.scenario.empty()) {
      s += fmt::format("  seed {}: {}: {}{}\n", f.seed, f.category, f.reason, verdict);
    } else {
      s += fmt::format("  {} (seed {}): {}: {}{}\n", f.scenario, f.seed, f.category, f.reason,
                       verdict);
    }
  }
  return s;
}

}  // namespace rampart::cli
