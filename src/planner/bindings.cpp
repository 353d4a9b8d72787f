#include "rampart/planner/bindings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cctype>
#include <sstream>

#include "rampart/perception/color_blobs.hpp"

namespace rampart::planner {

const char* SensorBindingName(SensorBinding::Kind kind) {
  switch (kind) {
    case SensorBinding::Kind::kSeen:
      return "seen";
    case SensorBinding::Kind::kInside:
      return "inside";
    case SensorBinding::Kind::kDone:
      return "done";
  }
  return "?";
}

const char* ActionBindingName(ActionBinding::Kind kind) {
  switch (kind) {
    case ActionBinding::Kind::kExplore:
      return "explore";
    case ActionBinding::Kind::kGoTo:
      return "go_to";
    case ActionBinding::Kind::kOpenDrawer:
      return "open_drawer";
    case ActionBinding::Kind::kClimbOnto:
      return "climb_onto";
    case ActionBinding::Kind::kInspect:
      return "inspect";
  }
  return "?";
}

namespace {

SourceLocation Where(const YAML::Node& node, const std::string& source) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return SourceLocation{source};
  return SourceLocation{source, m.line + 1, m.column + 1};
}

std::string Suggest(const std::string& word, const std::vector<std::string>& names) {
  const std::string n = task::Nearest(word, names);
  return n.empty() ? "" : fmt::format(" (did you mean '{}'?)", n);
}

std::string Scalar(const YAML::Node& node, const std::string& source, const std::string& what) {
  if (!node.IsScalar()) RAMPART_THROW(Where(node, source), "{} must be a word or a number", what);
  return node.Scalar();
}

/** `pink zone`, `pink label`, `drawer 2`, or a bare drawer number `2` (for open_drawer). */
BoundObject ParseObject(const YAML::Node& node, const std::string& source, bool number_is_drawer) {
  const std::string text = Scalar(node, source, "the object");
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  BoundObject o;
  o.text = text;
  auto drawer_number = [&](const std::string& w) {
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(w, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    RAMPART_THROW_IF(used != w.size() || n < 1, Where(node, source),
                     "'{}': a drawer is counted from the floor from 1, got '{}'", text, w);
    return n;
  };
  if (words.size() == 1 && number_is_drawer) {
    o.kind = BoundObject::Kind::kDrawer;
    o.drawer = drawer_number(words[0]);
    return o;
  }
  if (words.size() == 2 && words[0] == "drawer") {
    o.kind = BoundObject::Kind::kDrawer;
    o.drawer = drawer_number(words[1]);
    return o;
  }
  if (words.size() == 2 && (words[1] == "zone" || words[1] == "label")) {
    RAMPART_THROW_IF(!perception::ColorClassNamed(words[0]), Where(node, source),
                     "'{}': the robot's perception knows the colours {} only", text,
                     fmt::join(perception::KnownColorNames(), ", "));
    o.kind = words[1] == "zone" ? BoundObject::Kind::kZone : BoundObject::Kind::kLabel;
    o.color = words[0];
    return o;
  }
  RAMPART_THROW(Where(node, source),
                "object '{}' not understood: expected '<colour> zone', '<colour> label' or "
                "'drawer N'",
                text);
}

/** The single `kind: argument` pair of a binding. */
std::pair<std::string, YAML::Node> OnePair(const YAML::Node& node, const std::string& source,
                                           const std::string& name) {
  RAMPART_THROW_IF(!node.IsMap() || node.size() != 1, Where(node, source),
                   "the binding of '{}' must be one '<what>: <object>' pair, e.g. "
                   "'{{seen: pink zone}}'",
                   name);
  const auto it = node.begin();
  return {it->first.as<std::string>(), it->second};
}

}  // namespace

Bindings ParseBindings(const YAML::Node& node, const std::string& source,
                       const task::CompiledTask& task) {
  Bindings b;
  const std::vector<std::string> sensors = task.Names(task::PropositionKind::kSensor);
  const std::vector<std::string> actions = task.Names(task::PropositionKind::kAction);
  if (!node || node.IsNull()) {
    RAMPART_THROW_IF(!sensors.empty() || !actions.empty(), SourceLocation{source},
                     "missing field 'bindings': the task {} declares sensors ({}) and actions "
                     "({}) that the scenario must bind to perception and skills",
                     task.source, fmt::join(sensors, ", "), fmt::join(actions, ", "));
    return b;
  }
  RAMPART_THROW_IF(!node.IsMap(), Where(node, source),
                   "'bindings' must be a map with 'sensors' and 'actions'");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    RAMPART_THROW_IF(key != "sensors" && key != "actions", Where(kv.first, source),
                     "unknown key '{}' in 'bindings': expected 'sensors' or 'actions'{}", key,
                     Suggest(key, {"sensors", "actions"}));
  }
  const std::vector<std::string> sensor_kinds = {"seen", "inside", "done"};
  const std::vector<std::string> action_kinds = {"explore", "go_to", "open_drawer", "climb_onto",
                                                 "inspect"};
  if (const YAML::Node s = node["sensors"]) {
    RAMPART_THROW_IF(!s.IsMap(), Where(s, source), "'sensors' must be a map of sensor names");
    for (const auto& kv : s) {
      const std::string name = kv.first.as<std::string>();
      const task::Proposition* p = task.Find(name);
      RAMPART_THROW_IF(!p || p->kind != task::PropositionKind::kSensor, Where(kv.first, source),
                       "'{}' is not a sensor of the task {}{}", name, task.source,
                       Suggest(name, sensors));
      const auto [what, arg] = OnePair(kv.second, source, name);
      SensorBinding sb;
      sb.where = Where(kv.first, source);
      if (what == "seen" || what == "inside") {
        sb.kind = what == "seen" ? SensorBinding::Kind::kSeen : SensorBinding::Kind::kInside;
        sb.object = ParseObject(arg, source, false);
        RAMPART_THROW_IF(
            sb.kind == SensorBinding::Kind::kInside && sb.object.kind != BoundObject::Kind::kZone,
            Where(arg, source), "'inside' takes a zone, got '{}'", sb.object.text);
        RAMPART_THROW_IF(
            sb.kind == SensorBinding::Kind::kSeen && sb.object.kind == BoundObject::Kind::kDrawer,
            Where(arg, source),
            "'seen' takes a zone or a label, got '{}' (a drawer is found by its "
            "label)",
            sb.object.text);
      } else if (what == "done") {
        sb.kind = SensorBinding::Kind::kDone;
        sb.action = Scalar(arg, source, "the action");
        const task::Proposition* a = task.Find(sb.action);
        RAMPART_THROW_IF(!a || a->kind != task::PropositionKind::kAction, Where(arg, source),
                         "'{}' is not an action of the task {}{}", sb.action, task.source,
                         Suggest(sb.action, actions));
      } else {
        RAMPART_THROW(Where(kv.second, source),
                      "unknown perception predicate '{}' for sensor '{}': expected one of {}{}",
                      what, name, fmt::join(sensor_kinds, ", "), Suggest(what, sensor_kinds));
      }
      b.sensors[name] = sb;
    }
  }
  if (const YAML::Node a = node["actions"]) {
    RAMPART_THROW_IF(!a.IsMap(), Where(a, source), "'actions' must be a map of action names");
    for (const auto& kv : a) {
      const std::string name = kv.first.as<std::string>();
      const task::Proposition* p = task.Find(name);
      RAMPART_THROW_IF(!p || p->kind != task::PropositionKind::kAction, Where(kv.first, source),
                       "'{}' is not an action of the task {}{}", name, task.source,
                       Suggest(name, actions));
      const auto [what, arg] = OnePair(kv.second, source, name);
      ActionBinding ab;
      ab.where = Where(kv.first, source);
      bool found = false;
      for (const ActionBinding::Kind k :
           {ActionBinding::Kind::kExplore, ActionBinding::Kind::kGoTo,
            ActionBinding::Kind::kOpenDrawer, ActionBinding::Kind::kClimbOnto,
            ActionBinding::Kind::kInspect}) {
        if (what == ActionBindingName(k)) {
          ab.kind = k;
          found = true;
        }
      }
      RAMPART_THROW_IF(!found, Where(kv.second, source),
                       "unknown skill '{}' for action '{}': expected one of {}{}", what, name,
                       fmt::join(action_kinds, ", "), Suggest(what, action_kinds));
      ab.object = ParseObject(arg, source, ab.kind == ActionBinding::Kind::kOpenDrawer);
      const bool wants_drawer = ab.kind == ActionBinding::Kind::kOpenDrawer ||
                                ab.kind == ActionBinding::Kind::kClimbOnto ||
                                ab.kind == ActionBinding::Kind::kInspect;
      RAMPART_THROW_IF(wants_drawer != (ab.object.kind == BoundObject::Kind::kDrawer),
                       Where(arg, source), "'{}' takes {}, got '{}'", what,
                       wants_drawer ? "a drawer ('drawer N')" : "a zone or a label",
                       ab.object.text);
      RAMPART_THROW_IF(
          ab.kind == ActionBinding::Kind::kGoTo && ab.object.kind != BoundObject::Kind::kZone,
          Where(arg, source), "'go_to' takes a zone, got '{}'", ab.object.text);
      b.actions[name] = ab;
    }
  }
  for (const std::string& s : sensors) {
    RAMPART_THROW_IF(!b.sensors.count(s), Where(node, source),
                     "sensor '{}' of the task {} is not bound: add it under 'bindings: sensors:' "
                     "(e.g. '{}: {{seen: pink zone}}')",
                     s, task.source, s);
  }
  for (const std::string& a : actions) {
    RAMPART_THROW_IF(!b.actions.count(a), Where(node, source),
                     "action '{}' of the task {} is not bound: add it under 'bindings: actions:' "
                     "(e.g. '{}: {{go_to: pink zone}}')",
                     a, task.source, a);
  }
  for (const auto& [name, sb] : b.sensors) {
    RAMPART_THROW_IF(sb.kind == SensorBinding::Kind::kDone && !b.actions.count(sb.action), sb.where,
                     "sensor '{}' is 'done: {}', an action that is not bound", name, sb.action);
  }
  return b;
}

}  // namespace rampart::planner
