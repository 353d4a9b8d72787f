#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>
#include <string_view>

#include "planner/executor_internal.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/common/units.hpp"
#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/synth/synthesis.hpp"

namespace rampart::planner {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kCannotComplete:
      return "cannot be completed";
    case Outcome::kFailed:
      return "failed";
  }
  return "?";
}

const char* EndReasonName(EndReason r) {
  switch (r) {
    case EndReason::kDone:
      return "done";
    case EndReason::kUnrealizable:
      return "unrealizable";
    case EndReason::kNoInitialState:
      return "no_initial_state";
    case EndReason::kAssumptionsViolated:
      return "assumptions_violated";
    case EndReason::kNoProgress:
      return "no_progress";
    case EndReason::kTimeLimit:
      return "time_limit";
    case EndReason::kFell:
      return "fell";
    case EndReason::kNoBehaviour:
      return "no_behaviour";
    case EndReason::kReconfigurationFailed:
      return "reconfiguration_failed";
    case EndReason::kTurnFailed:
      return "turn_failed";
    case EndReason::kDriveFailed:
      return "drive_failed";
    case EndReason::kGoalNotFound:
      return "goal_not_found";
    case EndReason::kGoalUnknown:
      return "goal_unknown";
    case EndReason::kNotInZone:
      return "not_in_zone";
    case EndReason::kGoalUnreachable:
      return "goal_unreachable";
    case EndReason::kNoSite:
      return "no_site";
    case EndReason::kNoStanceAtPiece:
      return "no_stance_at_piece";
    case EndReason::kPieceUnreachable:
      return "piece_unreachable";
    case EndReason::kPickFailed:
      return "pick_failed";
    case EndReason::kPlaceStanceUnreachable:
      return "place_stance_unreachable";
    case EndReason::kPlaceFailed:
      return "place_failed";
    case EndReason::kPlacementOutOfTolerance:
      return "placement_out_of_tolerance";
    case EndReason::kStructureFellApart:
      return "structure_fell_apart";
    case EndReason::kStructureNotPlaced:
      return "structure_not_placed";
    case EndReason::kFootUnreachable:
      return "foot_unreachable";
    case EndReason::kTraverseFailed:
      return "traverse_failed";
    case EndReason::kClimbFailed:
      return "climb_failed";
    case EndReason::kLabelUnknown:
      return "label_unknown";
    case EndReason::kDrawerFrontUnreachable:
      return "drawer_front_unreachable";
    case EndReason::kOpenDrawerFailed:
      return "open_drawer_failed";
    case EndReason::kDrawerNotOpened:
      return "drawer_not_opened";
    case EndReason::kNoLedge:
      return "no_ledge";
    case EndReason::kNoAugmentation:
      return "no_augmentation";
    case EndReason::kContradictedByWorld:
      return "contradicted_by_world";
  }
  return "?";
}

TaskController SynthesizeTask(const task::CompiledTask& task) {
  TaskController c;
  c.spec = task.spec;
  synth::SynthesisOptions opt;
  opt.semantics = synth::InitSemantics::kRobotics;  // LTLMoP's --sysInitRoboticsSemantics
  synth::SynthesisResult r = synth::Synthesize(c.spec, opt);
  c.realizable = r.realizable;
  if (r.realizable) {
    c.strategy = std::move(r.strategy);
  } else {
    c.explanation = synth::Explain(c.spec, opt, 10.0).text;
  }
  return c;
}

MissionSetup LoadMissionSetup(const std::filesystem::path& task_file, const YAML::Node& bindings,
                              const std::string& scenario_source, library::DesignLibrary library) {
  MissionSetup setup;
  task::CompileOptions o;
  const std::string text = ReadFileToString(task_file);
  o.impossible_actions = library.ImpossibleActions(task::DeclaredActions(text, task_file.string()));
  setup.task = task::CompileTask(text, task_file.string(), o);
  setup.bindings = ParseBindings(bindings, scenario_source, setup.task);
  setup.templates = characterize::LoadShippedTemplates();
  setup.structures = library::StructureLibrary::LoadShipped(library.pieces());
  setup.library = std::move(library);
  return setup;
}

namespace internal {

void Executor::Emit(std::string kind, std::string summary, std::string name, std::string status,
                    std::string detail, int state) {
  MissionEvent e{robot_.Now(),
                 std::move(kind),
                 std::move(summary),
                 std::move(name),
                 std::move(status),
                 std::move(detail),
                 state,
                 -1,
                 -1,
                 {}};
  EmitEvent(std::move(e));
}

void Executor::EmitEvent(MissionEvent e) {
  if (options_.on_event) options_.on_event(e);
  result_.events.push_back(std::move(e));
}

MaybeEnd Executor::CheckTime() {
  if (robot_.Now() >= options_.time_limit_s) {
    return End(Outcome::kFailed, EndReason::kTimeLimit,
               fmt::format("time limit of {:.0f} s reached", options_.time_limit_s), "navigation");
  }
  return {};
}

/** The value of the task's sensor proposition @p name by its binding (what the robot's belief
 * says; never the world). */
bool Executor::Sensed(const std::string& name) {
  const SensorBinding& b = setup_.bindings.sensors.at(name);
  switch (b.kind) {
    case SensorBinding::Kind::kSeen:
      return belief_.Label(b.object.color).has_value();
    case SensorBinding::Kind::kInside: {
      const auto l = belief_.Label(b.object.color);
      return l && InsideZone(*l, robot_.EstimatedPose().pose.translation(), ZoneMargin(*l));
    }
    case SensorBinding::Kind::kDone:
      return done_.count(b.action) > 0;
  }
  return false;
}

synth::Assignment Executor::SensedInputs() {
  synth::Assignment a;
  for (const std::string& s : setup_.task.Names(task::PropositionKind::kSensor))
    a[s] = Sensed(s) ? 1 : 0;
  return a;
}

MaybeEnd Executor::Checkpoint(const char* where) {
  if (!carried_) return {};
  // a piece held is set down by the skill itself first: no stop mid-carry
  for (const auto& [tag, p] : belief_.pieces())
    if (p.carried) return {};
  const synth::Assignment now = SensedInputs();
  if (now == carried_->last_seen) return {};
  carried_->last_seen = now;
  if (now == carried_->stepped_on) return {};  // changed, then changed back
  SensingChange change;
  change.t_s = robot_.Now();
  change.action = carried_->action;
  change.checkpoint = where;
  for (const std::string& s : setup_.task.Names(task::PropositionKind::kSensor)) {
    if (now.at(s) != carried_->stepped_on.at(s))
      change.changed.push_back(fmt::format("{} became {}", s, now.at(s) ? "true" : "false"));
  }
  // the action stops when the change withdraws it: the successor under the inputs sensed now
  // does not ask for it, and the one under the inputs stepped on (where Run would step once the
  // skill is done, had nothing changed) does. Inputs the controller has no successor for (its
  // assumptions violated) do not stop the skill: Run meets them when the action is done.
  auto asks = [&](const synth::Assignment& in) {
    const std::optional<synth::StrategyStepper::Successor> next = carried_->stepper->Peek(in);
    if (!next) return std::optional<bool>();
    const auto it = next->outputs.find(carried_->action);
    return std::optional<bool>(it != next->outputs.end() && it->second != 0);
  };
  const std::optional<bool> asked_now = asks(now);
  change.preempted = asked_now && !*asked_now && asks(carried_->stepped_on).value_or(false);
  result_.sensing_changes.push_back(change);
  if (!change.preempted) return {};
  Ending e;
  e.preempted = true;
  e.reason = fmt::format("{} (at {})", fmt::join(change.changed, ", "), where);
  return e;
}

TaskGoal Executor::GoalOf(const std::string& action, const ActionBinding& b) {
  TaskGoal g;
  g.action = action;
  g.color = b.object.color.empty() ? "pink" : b.object.color;
  g.zone = b.object.kind == BoundObject::Kind::kZone;
  return g;
}

/** Carries out the task action @p action by its binding: resolved against the design library
 * first (its `actions:` requirement in the environment it is expected in), then the skill. */
MaybeEnd Executor::Carry(const std::string& action) {
  const ActionBinding& b = setup_.bindings.actions.at(action);
  const library::ActionRequirement req = setup_.library.Requirement(action);
  const TaskGoal g = GoalOf(action, b);
  switch (b.kind) {
    case ActionBinding::Kind::kExplore:
      RAMPART_RETURN_IF_ENDED(Ensure(req, req.environment, action));
      RAMPART_RETURN_IF_ENDED(Find(g));
      break;
    case ActionBinding::Kind::kGoTo:
      RAMPART_RETURN_IF_ENDED(Ensure(req, req.environment, action));
      RAMPART_RETURN_IF_ENDED(Visit(g));
      break;
    case ActionBinding::Kind::kOpenDrawer:
      RAMPART_RETURN_IF_ENDED(OpenDrawerSkill(action, req, b.object));
      break;
    case ActionBinding::Kind::kClimbOnto:
      RAMPART_RETURN_IF_ENDED(ClimbOnto(action, req, b.object));
      break;
    case ActionBinding::Kind::kInspect:
      RAMPART_RETURN_IF_ENDED(Inspect(action, req, b.object));
      break;
  }
  done_.insert(action);
  return {};
}

MaybeEnd Executor::Run() {
  const task::CompiledTask& task = setup_.task;
  result_.controller = SynthesizeTask(task);
  const TaskController& c = result_.controller;
  if (!c.realizable) {
    return End(Outcome::kCannotComplete, EndReason::kUnrealizable,
               "the task cannot be synthesized (unrealizable): " + c.explanation);
  }
  Emit("controller",
       fmt::format("synthesized the task controller: {} states", c.strategy->states.size()));
  if (!task.forbidden_actions.empty()) {
    Emit("note", fmt::format("the design library forbids {} (always not: no behaviour has their "
                             "properties)",
                             fmt::join(task.forbidden_actions, ", ")));
  }
  synth::StrategyStepper stepper(c.spec, *c.strategy);
  const std::vector<std::string> actions = task.Names(task::PropositionKind::kAction);
  auto inputs = [&] { return SensedInputs(); };
  // the task is done when the controller's state meets every system goal (SYS_LIVENESS)
  const auto& goals = c.spec.section(synth::Section::kSysLiveness);
  auto done = [&](const synth::Assignment& in, const synth::Assignment& out) {
    synth::Assignment all = in;
    all.insert(out.begin(), out.end());
    if (goals.empty()) {
      return std::none_of(actions.begin(), actions.end(),
                          [&](const std::string& a) { return out.count(a) && out.at(a); });
    }
    return std::all_of(goals.begin(), goals.end(),
                       [&](const synth::Property& p) { return Evaluate(p.formula, c.spec, all); });
  };
  // the robot stands on its start: that much of its map is known
  belief_.MarkFootprint(robot_.EstimatedPose());
  synth::Assignment in = inputs();
  std::optional<synth::Assignment> out = stepper.Start(in);
  if (!out)
    return End(Outcome::kFailed, EndReason::kNoInitialState,
               "the controller has no initial state for the sensed start");
  for (int step = 0; step < 100; ++step) {
    result_.controller_states.emplace_back(robot_.Now(), stepper.current());
    if (done(in, *out)) {
      Emit("controller", fmt::format("controller state {}: task done", stepper.current()), "", "",
           "", stepper.current());
      return {};
    }
    Emit("controller", fmt::format("controller state {}", stepper.current()), "", "", "",
         stepper.current());
    for (const std::string& a : actions) {
      if (!out->count(a) || !out->at(a)) continue;
      const ActionBinding& b = setup_.bindings.actions.at(a);
      Emit("action", fmt::format("action {} ({} {})", a, ActionBindingName(b.kind), b.object.text),
           a, "started");
      carried_ = Carried{&stepper, a, in, in};
      MaybeEnd carried = Carry(a);
      carried_.reset();
      if (carried.ended()) {
        Ending e = std::move(carried).ending();
        if (!e.preempted) return e;
        // the sensed change withdrew the action: the controller steps on the inputs sensed now
        Emit("action", fmt::format("action {} preempted: {}", a, e.reason), a, "preempted",
             e.reason);
        break;
      }
      Emit("action", fmt::format("action {} done", a), a, "completed");
    }
    in = inputs();
    auto next = stepper.Step(in);
    if (!next) {
      // the environment did something the controller did not assume: sense again after looking
      RAMPART_RETURN_IF_ENDED(LookAround(8));
      in = inputs();
      next = stepper.Step(in);
      if (!next)
        return End(Outcome::kFailed, EndReason::kAssumptionsViolated,
                   "the sensed propositions violate the task's assumptions", "perception");
    }
    out = next;
  }
  return End(Outcome::kFailed, EndReason::kNoProgress,
             "the controller made no progress in 100 steps");
}

}  // namespace internal

MissionResult RunMission(RobotInterface& robot, SensorInterface& sensors, const MissionSetup& setup,
                         const MissionOptions& options) {
  const std::vector<std::string> kinds = RecoveryKindNames();
  for (const std::string& name : options.without) {
    if (std::find(kinds.begin(), kinds.end(), name) == kinds.end())
      throw std::invalid_argument(fmt::format(
          "MissionOptions::without: '{}' is no recovery or correction (expected one of: {})", name,
          fmt::join(kinds, ", ")));
  }
  MissionResult result;
  internal::Executor ex(robot, sensors, setup, options, result);
  if (internal::MaybeEnd run = ex.Run(); run.ended()) {
    internal::Ending e = std::move(run).ending();
    result.outcome = e.outcome;
    result.end_reason = e.code;
    result.reason = std::move(e.reason);
    result.failure_category = e.outcome == Outcome::kFailed ? std::move(e.category) : "";
  } else {
    result.outcome = Outcome::kCompleted;
    result.end_reason = EndReason::kDone;
    result.reason = "the task is done";
    result.failure_category = "success";
  }
  result.t_s = robot.Now();
  result.final_map = ex.belief().map();
  MissionEvent v{robot.Now(),
                 "verdict",
                 fmt::format("verdict: {} — {}", OutcomeName(result.outcome), result.reason),
                 OutcomeName(result.outcome),
                 "",
                 result.failure_category,
                 -1,
                 -1,
                 -1,
                 {}};
  if (options.on_event) options.on_event(v);
  result.events.push_back(v);
  return result;
}

}  // namespace rampart::planner
