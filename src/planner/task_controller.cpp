#include "rampart/planner/task_controller.hpp"

#include <fstream>
#include <sstream>

#include "rampart/common/error.hpp"
#include "rampart/synth/synthesis.hpp"

namespace rampart::planner {

namespace {

std::vector<std::string> Words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream in(line);
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

}  // namespace

Task ParseTask(const std::string& text, const std::string& source) {
  Task task;
  task.source = source;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const std::vector<std::string> w = Words(line);
    if (w.empty()) continue;
    const SourceLocation where{source, n, 1};
    TaskGoal g;
    g.line = n;
    g.text = line.substr(line.find_first_not_of(" \t"));
    if ((w[0] == "find" || w[0] == "visit") && w.size() == 3) {
      RAMPART_THROW_IF(w[1] != "pink", where,
                       "unknown colour '{}' in '{}': the robot's perception knows 'pink'", w[1],
                       g.text);
      RAMPART_THROW_IF(w[2] != "zone" && w[2] != "label", where,
                       "expected 'zone' or 'label' after '{} {}', got '{}'", w[0], w[1], w[2]);
      g.kind = w[0] == "find" ? TaskGoal::Kind::kFind : TaskGoal::Kind::kVisit;
      g.color = w[1];
      g.zone = w[2] == "zone";
      g.action = fmt::format("{}_{}_{}", w[0], w[1], w[2]);
      g.done = fmt::format("{}_{}_{}", w[0] == "find" ? "seen" : "at", w[1], w[2]);
    } else if ((w[0] == "open" || w[0] == "climb" || w[0] == "inspect") && w.size() == 3 &&
               w[1] == "drawer") {
      int k = 0;
      try {
        k = std::stoi(w[2]);
      } catch (const std::exception&) {
        k = 0;
      }
      RAMPART_THROW_IF(k < 1 || k > 9, where, "expected a drawer number 1-9, got '{}'", w[2]);
      g.kind = w[0] == "open"    ? TaskGoal::Kind::kOpenDrawer
               : w[0] == "climb" ? TaskGoal::Kind::kClimbDrawer
                                 : TaskGoal::Kind::kInspectDrawer;
      g.drawer = k;
      g.action = fmt::format("{}_drawer{}", w[0], k);
      g.done = fmt::format("{}_drawer{}",
                           w[0] == "open"    ? "opened"
                           : w[0] == "climb" ? "on"
                                             : "inspected",
                           k);
    } else if (w[0] == "always" && w.size() == 3 && w[1] == "not") {
      task.forbidden.push_back(w[2]);
      continue;
    } else {
      RAMPART_THROW(where,
                    "'{}' is not a sentence of the task language; expected 'find|visit pink "
                    "zone|label', 'open|climb|inspect drawer N' or 'always not ACTION'",
                    g.text);
    }
    for (const TaskGoal& o : task.goals) {
      RAMPART_THROW_IF(o.action == g.action, where, "'{}' repeats line {}", g.text, o.line);
    }
    task.goals.push_back(g);
  }
  RAMPART_THROW_IF(task.goals.empty(), (SourceLocation{source, n, 1}), "the task has no goal");
  for (const std::string& f : task.forbidden) {
    bool known = false;
    for (const TaskGoal& g : task.goals) known |= g.action == f;
    RAMPART_THROW_IF(!known, (SourceLocation{source, 0, 0}),
                     "'always not {}' names no action of the task", f);
  }
  return task;
}

Task LoadTask(const std::filesystem::path& path) {
  std::ifstream in(path);
  RAMPART_THROW_IF(!in, (SourceLocation{path.string(), 0, 0}), "cannot read the task file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseTask(ss.str(), path.string());
}

synth::Specification TaskSpecification(const Task& task) {
  using synth::Formula;
  using synth::Player;
  using synth::Section;
  synth::Specification spec;
  std::vector<int> done, act;
  for (const TaskGoal& g : task.goals)
    done.push_back(spec.AddBoolean(g.done, Player::kEnvironment));
  for (const TaskGoal& g : task.goals) act.push_back(spec.AddBoolean(g.action, Player::kSystem));
  const std::size_t n = task.goals.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Formula d = Formula::Var(done[i]), dn = Formula::Var(done[i], true);
    spec.Add(Section::kEnvInit, Formula::Not(d), {},
             fmt::format("Env starts with not {}", task.goals[i].done));
    // once done, a goal stays done; goals are done in order
    spec.Add(Section::kEnvTrans, Formula::Implies(d, dn), {},
             fmt::format("{} stays true", task.goals[i].done));
    if (i > 0) {
      spec.Add(Section::kEnvTrans, Formula::Implies(dn, Formula::Var(done[i - 1], true)), {},
               fmt::format("{} only after {}", task.goals[i].done, task.goals[i - 1].done));
    }
    // a goal completes only while its action is on (the robot's doing, not luck)
    spec.Add(Section::kEnvTrans,
             Formula::Implies(Formula::And(Formula::Not(d), dn), Formula::Var(act[i])), {},
             fmt::format("{} becomes true only while doing {}", task.goals[i].done,
                         task.goals[i].action));
    // the action is on exactly while its goal is the first not yet done
    Formula first = Formula::Not(dn);
    if (i > 0) first = Formula::And(Formula::Var(done[i - 1], true), first);
    spec.Add(
        Section::kSysTrans, Formula::Iff(Formula::Var(act[i], true), first), {},
        fmt::format("do {} if and only if {} is next", task.goals[i].action, task.goals[i].done));
    spec.Add(Section::kSysInit,
             Formula::Iff(Formula::Var(act[i]), i == 0 ? Formula::True() : Formula::False()));
    // an action held on eventually completes (the environment's fairness)
    spec.Add(Section::kEnvLiveness, Formula::Or(Formula::Not(Formula::Var(act[i])), d), {},
             fmt::format("{} eventually completes", task.goals[i].action));
  }
  for (const std::string& f : task.forbidden) {
    for (std::size_t i = 0; i < n; ++i) {
      if (task.goals[i].action != f) continue;
      spec.Add(Section::kSysTrans, Formula::Not(Formula::Var(act[i], true)), {},
               fmt::format("always not {}", f));
      spec.Add(Section::kSysInit, Formula::Not(Formula::Var(act[i])), {},
               fmt::format("always not {}", f));
    }
  }
  spec.Add(Section::kSysLiveness, Formula::Var(done[n - 1]), {},
           fmt::format("infinitely often {}", task.goals[n - 1].done));
  spec.Validate();
  return spec;
}

TaskController SynthesizeTask(const Task& task) {
  TaskController c;
  c.spec = TaskSpecification(task);
  synth::SynthesisOptions opt;
  opt.semantics = synth::InitSemantics::kStandard;
  synth::SynthesisResult r = synth::Synthesize(c.spec, opt);
  c.realizable = r.realizable;
  if (r.realizable) {
    c.strategy = std::move(r.strategy);
  } else {
    c.explanation = synth::Explain(c.spec, opt, 10.0).text;
  }
  return c;
}

}  // namespace rampart::planner
