// The robot design library (paper §III-C; Jing et al.'s matching). See design_library.hpp.
#include "rampart/library/design_library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>

#include "rampart/common/data_dir.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/units.hpp"
#include "rampart/common/yaml.hpp"

#ifndef RAMPART_SOURCE_LIBRARY_DIR
#define RAMPART_SOURCE_LIBRARY_DIR ""
#endif
#ifndef RAMPART_INSTALLED_LIBRARY_DIR
#define RAMPART_INSTALLED_LIBRARY_DIR ""
#endif

namespace rampart::library {

namespace {
// Paper §III-B: what the hardware allows.
constexpr int kMinModulesForRamp = 3;
constexpr double kMaxBridgeLength_m = 0.480;
constexpr double kMaxIncline_deg = 45.0;

std::string Num(double v) { return fmt::format("{:g}", v); }
}  // namespace

Value Value::Number(double v) {
  Value x;
  x.kind = Kind::kNumber;
  x.lo = x.hi = v;
  return x;
}
Value Value::Word(const std::string& w) {
  Value x;
  x.kind = Kind::kWord;
  x.words = {w};
  return x;
}
Value Value::Range(double lo, double hi) {
  Value x;
  x.kind = Kind::kRange;
  x.lo = lo;
  x.hi = hi;
  return x;
}
Value Value::Choice(std::set<std::string> words) {
  Value x;
  x.kind = Kind::kChoice;
  x.words = std::move(words);
  return x;
}

std::string Value::ToString() const {
  switch (kind) {
    case Kind::kNumber:
      return Num(lo);
    case Kind::kWord:
      return words.empty() ? "" : *words.begin();
    case Kind::kRange:
      return fmt::format("[{}, {}]", Num(lo), Num(hi));
    case Kind::kChoice: {
      std::string s = "{";
      for (const auto& w : words) s += (s.size() > 1 ? ", " : "") + w;
      return s + "}";
    }
  }
  return "";
}

bool Covers(const Value& entry, const Value& required) {
  const bool entry_numeric =
      entry.kind == Value::Kind::kNumber || entry.kind == Value::Kind::kRange;
  const bool required_numeric =
      required.kind == Value::Kind::kNumber || required.kind == Value::Kind::kRange;
  if (entry_numeric != required_numeric) return false;
  if (entry_numeric) return entry.lo <= required.lo && required.hi <= entry.hi;
  return std::includes(entry.words.begin(), entry.words.end(), required.words.begin(),
                       required.words.end());
}

std::string Environment::ToString() const {
  std::string s = type ? type->ToString() : "any environment";
  if (!parameters.empty()) {
    s += " (";
    bool first = true;
    for (const auto& [k, v] : parameters) {
      s += (first ? "" : ", ") + k + " = " + v.ToString();
      first = false;
    }
    s += ")";
  }
  return s;
}

bool Covers(const Environment& entry, const Environment& required) {
  if (required.type) {
    if (!entry.type || !Covers(*entry.type, *required.type)) return false;
  }
  for (const auto& [key, value] : required.parameters) {
    auto it = entry.parameters.find(key);
    if (it == entry.parameters.end() || !Covers(it->second, value)) return false;
  }
  return true;
}

// --- parsing
// --------------------------------------------------------------------------------------

namespace {

// Refuses the (kMaxLibraryEntries + 1)th entry of the list @p key, at that entry.
void CheckEntryCount(const YamlFile& f, const YAML::Node& list, const char* key) {
  if (list.size() <= static_cast<std::size_t>(kMaxLibraryEntries)) return;
  auto it = list.begin();
  std::advance(it, kMaxLibraryEntries);
  const YAML::Node at = list.IsMap() ? it->first : YAML::Node(*it);
  RAMPART_THROW(f.Where(at),
                "'{}' lists more than {} entries (limit {}, library::kMaxLibraryEntries)", key,
                kMaxLibraryEntries, kMaxLibraryEntries);
}

class Parser {
 public:
  explicit Parser(const YamlFile& f) : f_(f) {}

  double Positive(const YAML::Node& node, const std::string& key) const {
    const double v = f_.Required<double>(node, key);
    RAMPART_THROW_IF(!(v > 0) || !std::isfinite(v), f_.Where(node[key]),
                     "'{}' must be a positive number, got {}", key, v);
    return v;
  }
  double NonNegative(const YAML::Node& node, const std::string& key, double fallback) const {
    const double v = f_.Optional<double>(node, key).value_or(fallback);
    RAMPART_THROW_IF(!(v >= 0) || !std::isfinite(v), f_.Where(node[key]),
                     "'{}' must be a number >= 0, got {}", key, v);
    return v;
  }

  Value ParseValue(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar()) {
      try {
        return Value::Number(node.as<double>());
      } catch (const YAML::Exception&) {
        return Value::Word(node.Scalar());
      }
    }
    RAMPART_THROW_IF(!node.IsSequence() || node.size() == 0, f_.Where(node),
                     "'{}' must be a number, a word, a range [lo, hi] or a choice [a, b, ...]",
                     key);
    bool numeric = true;
    for (const auto& item : node) {
      RAMPART_THROW_IF(!item.IsScalar(), f_.Where(item), "'{}': expected numbers or words", key);
      try {
        (void)item.as<double>();
      } catch (const YAML::Exception&) {
        numeric = false;
      }
    }
    if (numeric) {
      RAMPART_THROW_IF(node.size() != 2, f_.Where(node),
                       "'{}': a range is [lo, hi], got {} numbers", key, node.size());
      const double lo = node[0].as<double>(), hi = node[1].as<double>();
      RAMPART_THROW_IF(!(lo <= hi), f_.Where(node),
                       "'{}': reversed range [{}, {}] (expected lo <= hi)", key, Num(lo), Num(hi));
      const bool physical = key.ends_with("_m") || key.ends_with("_deg") || key.ends_with("_s") ||
                            key.ends_with("_kg");
      RAMPART_THROW_IF(physical && lo < 0, f_.Where(node),
                       "'{}': negative range [{}, {}] (a length, angle, time or mass is >= 0)", key,
                       Num(lo), Num(hi));
      return Value::Range(lo, hi);
    }
    std::set<std::string> words;
    for (const auto& item : node) words.insert(item.Scalar());
    return Value::Choice(std::move(words));
  }

  Environment ParseEnvironment(const YAML::Node& node) const {
    Environment env;
    if (!node || node.IsNull()) return env;
    f_.RequireMap(node, "environment");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      const Value v = ParseValue(kv.second, key);
      if (key == "type") {
        RAMPART_THROW_IF(v.kind == Value::Kind::kNumber || v.kind == Value::Kind::kRange,
                         f_.Where(kv.second),
                         "environment 'type' must be a word (flat, ledge, ramp, gap, bridge, "
                         "drawer, …) or a choice of words");
        env.type = v;
      } else {
        RAMPART_THROW_IF(v.kind == Value::Kind::kNumber && key.ends_with("_m") && v.lo < 0,
                         f_.Where(kv.second), "'{}' must be >= 0, got {}", key, Num(v.lo));
        env.parameters[key] = v;
      }
    }
    return env;
  }

  std::set<std::string> Words(const YAML::Node& node, const std::string& key) const {
    std::set<std::string> out;
    for (const std::string& w : f_.Sequence<std::string>(node, key)) {
      RAMPART_THROW_IF(w.empty(), f_.Where(node[key]), "'{}': empty property name", key);
      out.insert(w);
    }
    return out;
  }

 private:
  const YamlFile& f_;
};

}  // namespace

DesignLibrary DesignLibrary::Parse(const std::string& yaml_text, const std::string& source) {
  // yaml-cpp throws for shapes the readers do not expect (a map used as a key, found by fuzzing in
  // YamlFile::RejectUnknownKeys): those are bad input too
  try {
    return ParseUnchecked(yaml_text, source);
  } catch (const YAML::Exception& e) {
    RAMPART_THROW((SourceLocation{source, e.mark.line + 1, e.mark.column + 1}),
                  "unexpected YAML structure: {}", e.msg);
  }
}

DesignLibrary DesignLibrary::ParseUnchecked(const std::string& yaml_text,
                                            const std::string& source) {
  const YamlFile f = YamlFile::Parse(yaml_text, source);
  const Parser p(f);
  const YAML::Node& root = f.root();
  f.RequireMap(root, "the design library");
  f.RejectUnknownKeys(root, {"name", "description", "module", "pieces", "configurations",
                             "behaviours", "reconfigurations", "actions"});
  DesignLibrary lib;
  lib.source_ = source;
  lib.name_ = f.Required<std::string>(root, "name");

  if (const YAML::Node m = root["module"]) {
    f.RequireMap(m, "module");
    f.RejectUnknownKeys(m,
                        {"name", "side_m", "mass_kg", "joints", "magnet_faces", "magnet_force_n"});
    lib.module_.name = f.Optional<std::string>(m, "name").value_or(lib.module_.name);
    lib.module_.side_m = p.Positive(m, "side_m");
    lib.module_.mass_kg = p.Positive(m, "mass_kg");
    lib.module_.joints = f.Optional<int>(m, "joints").value_or(lib.module_.joints);
    lib.module_.magnet_faces = f.Optional<int>(m, "magnet_faces").value_or(4);
    lib.module_.magnet_force_n = p.NonNegative(m, "magnet_force_n", 90.0);
  }
  if (const YAML::Node pc = root["pieces"]) {
    f.RequireMap(pc, "pieces");
    f.RejectUnknownKeys(pc, {"block", "wedge"});
    if (const YAML::Node b = pc["block"]) {
      f.RejectUnknownKeys(b, {"side_m", "mass_kg"});
      lib.pieces_.block_side_m = p.Positive(b, "side_m");
      lib.pieces_.block_mass_kg = p.Positive(b, "mass_kg");
    }
    if (const YAML::Node w = pc["wedge"]) {
      f.RejectUnknownKeys(w, {"rise_m", "run_m", "width_m", "mass_kg"});
      lib.pieces_.wedge_rise_m = p.Positive(w, "rise_m");
      lib.pieces_.wedge_run_m = p.Positive(w, "run_m");
      lib.pieces_.wedge_width_m = p.Positive(w, "width_m");
      lib.pieces_.wedge_mass_kg = p.Positive(w, "mass_kg");
      const double incline =
          RadToDeg(std::atan2(lib.pieces_.wedge_rise_m, lib.pieces_.wedge_run_m));
      RAMPART_THROW_IF(incline > kMaxIncline_deg + 1e-9, f.Where(w),
                       "a wedge rising {} m over {} m is a {:.1f}° incline: steeper than the 45° a "
                       "cluster can drive up (paper §III-B)",
                       Num(lib.pieces_.wedge_rise_m), Num(lib.pieces_.wedge_run_m), incline);
    }
  }

  // configurations
  const YAML::Node cs = root["configurations"];
  RAMPART_THROW_IF(!cs, f.Where(root), "missing field 'configurations'");
  f.RequireSequence(cs, "configurations");
  CheckEntryCount(f, cs, "configurations");
  for (const auto& c : cs) {
    f.RequireMap(c, "a configuration");
    f.RejectUnknownKeys(c, {"name", "modules", "footprint_m", "max_step_m", "max_slope_deg",
                            "max_gap_m", "description"});
    Configuration conf;
    conf.name = f.Required<std::string>(c, "name");
    conf.where = f.Where(c);
    if (const Configuration* prev = lib.FindConfiguration(conf.name)) {
      RAMPART_THROW(f.Where(c["name"]), "duplicate configuration '{}' (first at {})", conf.name,
                    prev->where.ToString());
    }
    conf.modules = f.Required<int>(c, "modules");
    RAMPART_THROW_IF(conf.modules < 1, f.Where(c["modules"]),
                     "configuration '{}': 'modules' must be >= 1, got {}", conf.name, conf.modules);
    const auto fp = f.Sequence<double>(c, "footprint_m", 2);
    RAMPART_THROW_IF(!(fp[0] > 0 && fp[1] > 0), f.Where(c["footprint_m"]),
                     "configuration '{}': footprint_m must be two positive lengths [length, width]",
                     conf.name);
    conf.footprint_length_m = fp[0];
    conf.footprint_width_m = fp[1];
    conf.max_step_m = p.NonNegative(c, "max_step_m", 0.015);
    const double slope_deg = p.NonNegative(c, "max_slope_deg", 20.0);
    RAMPART_THROW_IF(slope_deg > kMaxIncline_deg, f.Where(c["max_slope_deg"]),
                     "configuration '{}': max_slope_deg {} is steeper than the 45° any cluster "
                     "drives (paper §III-B)",
                     conf.name, Num(slope_deg));
    conf.max_slope_rad = DegToRad(slope_deg);
    conf.max_gap_m = p.NonNegative(c, "max_gap_m", 0.0);
    conf.description = f.Optional<std::string>(c, "description").value_or("");
    lib.configurations_.push_back(std::move(conf));
  }
  RAMPART_THROW_IF(lib.configurations_.empty(), f.Where(cs), "'configurations' is empty");

  // behaviours
  if (const YAML::Node bs = root["behaviours"]) {
    f.RequireSequence(bs, "behaviours");
    CheckEntryCount(f, bs, "behaviours");
    for (const auto& b : bs) {
      f.RequireMap(b, "a behaviour");
      f.RejectUnknownKeys(b, {"name", "configuration", "properties", "environment", "description"});
      Behaviour beh;
      beh.name = f.Required<std::string>(b, "name");
      beh.configuration = f.Required<std::string>(b, "configuration");
      beh.where = f.Where(b);
      const Configuration* conf = lib.FindConfiguration(beh.configuration);
      if (!conf) {
        std::string known;
        for (const auto& c : lib.configurations_) known += (known.empty() ? "" : ", ") + c.name;
        RAMPART_THROW(f.Where(b["configuration"]),
                      "behaviour '{}' of unknown configuration '{}' (known: {})", beh.name,
                      beh.configuration, known);
      }
      for (const auto& other : lib.behaviours_) {
        RAMPART_THROW_IF(other.name == beh.name && other.configuration == beh.configuration,
                         f.Where(b["name"]), "duplicate behaviour '{}' of '{}' (first at {})",
                         beh.name, beh.configuration, other.where.ToString());
      }
      beh.properties = p.Words(b, "properties");
      RAMPART_THROW_IF(beh.properties.empty(), f.Where(b["properties"]),
                       "behaviour '{}': 'properties' is empty", beh.name);
      beh.environment = p.ParseEnvironment(b["environment"]);
      beh.description = f.Optional<std::string>(b, "description").value_or("");
      // paper §III-B: what the hardware allows
      const Value* type = beh.environment.type ? &*beh.environment.type : nullptr;
      auto is = [&](const char* t) { return type && type->words.count(t) != 0; };
      if (is("ramp")) {
        RAMPART_THROW_IF(conf->modules < kMinModulesForRamp, f.Where(b),
                         "behaviour '{}' drives up ramps but configuration '{}' has {} module(s): "
                         "driving up a wedge needs a cluster of {} or more (paper §III-B)",
                         beh.name, conf->name, conf->modules, kMinModulesForRamp);
        if (auto it = beh.environment.parameters.find("incline_deg");
            it != beh.environment.parameters.end()) {
          RAMPART_THROW_IF(it->second.hi > kMaxIncline_deg, f.Where(b["environment"]),
                           "behaviour '{}': inclines up to {}° — no cluster drives steeper than "
                           "45° (paper §III-B)",
                           beh.name, Num(it->second.hi));
        }
      }
      if (is("bridge")) {
        if (auto it = beh.environment.parameters.find("length_m");
            it != beh.environment.parameters.end()) {
          RAMPART_THROW_IF(it->second.hi > kMaxBridgeLength_m + 1e-9, f.Where(b["environment"]),
                           "behaviour '{}': bridges up to {} m — a bridge longer than 0.48 m "
                           "cannot carry three modules at its centre (paper §III-B)",
                           beh.name, Num(it->second.hi));
        }
      }
      lib.behaviours_.push_back(std::move(beh));
    }
  }

  // reconfigurations
  if (const YAML::Node rs = root["reconfigurations"]) {
    f.RequireSequence(rs, "reconfigurations");
    CheckEntryCount(f, rs, "reconfigurations");
    for (const auto& r : rs) {
      f.RequireMap(r, "a reconfiguration");
      f.RejectUnknownKeys(r, {"from", "to", "cost_s", "both_ways"});
      Reconfiguration rec;
      rec.from = f.Required<std::string>(r, "from");
      rec.to = f.Required<std::string>(r, "to");
      rec.where = f.Where(r);
      for (const char* key : {"from", "to"}) {
        const std::string& n = std::string(key) == "from" ? rec.from : rec.to;
        RAMPART_THROW_IF(!lib.FindConfiguration(n), f.Where(r[key]),
                         "reconfiguration {} unknown configuration '{}'",
                         std::string(key) == "from" ? "from" : "to", n);
      }
      RAMPART_THROW_IF(rec.from == rec.to, f.Where(r), "reconfiguration from '{}' to itself",
                       rec.from);
      rec.cost_s = p.NonNegative(r, "cost_s", 60.0);
      for (const auto& other : lib.reconfigurations_) {
        RAMPART_THROW_IF(other.from == rec.from && other.to == rec.to, f.Where(r),
                         "duplicate reconfiguration {} -> {} (first at {})", rec.from, rec.to,
                         other.where.ToString());
      }
      const bool both = f.Optional<bool>(r, "both_ways").value_or(false);
      lib.reconfigurations_.push_back(rec);
      if (both) {
        std::swap(rec.from, rec.to);
        lib.reconfigurations_.push_back(rec);
      }
    }
  }

  // actions
  if (const YAML::Node as = root["actions"]) {
    f.RequireMap(as, "actions");
    CheckEntryCount(f, as, "actions");
    for (const auto& kv : as) {
      ActionRequirement req;
      req.action = kv.first.Scalar();
      req.where = f.Where(kv.first);
      f.RequireMap(kv.second, "an action requirement");
      f.RejectUnknownKeys(kv.second, {"properties", "environment"});
      for (const auto& other : lib.actions_) {
        RAMPART_THROW_IF(other.action == req.action, req.where,
                         "duplicate action '{}' (first at {})", req.action, other.where.ToString());
      }
      req.properties = p.Words(kv.second, "properties");
      req.environment = p.ParseEnvironment(kv.second["environment"]);
      lib.actions_.push_back(std::move(req));
    }
  }
  return lib;
}

DesignLibrary DesignLibrary::Load(const std::filesystem::path& path) {
  return Parse(ReadFileToString(path), path.string());
}

std::filesystem::path DesignLibrary::ShippedDir() {
  return ShippedDataDir("RAMPART_LIBRARY_DIR", "library", RAMPART_SOURCE_LIBRARY_DIR,
                        RAMPART_INSTALLED_LIBRARY_DIR);
}

DesignLibrary DesignLibrary::LoadShipped() { return Load(ShippedDir() / "smores-ep.yaml"); }

const Configuration* DesignLibrary::FindConfiguration(const std::string& name) const {
  for (const auto& c : configurations_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

ActionRequirement DesignLibrary::Requirement(const std::string& action) const {
  for (const auto& a : actions_) {
    if (a.action == action) return a;
  }
  ActionRequirement req;
  req.action = action;
  req.properties = {action};
  return req;
}

ActionRequirement DesignLibrary::InEnvironment(const ActionRequirement& requirement,
                                               const Environment& environment) {
  ActionRequirement out = requirement;
  if (environment.type) {
    // another type of environment: the requirement's own parameters described the old one
    if (!out.environment.type || !Covers(*environment.type, *out.environment.type))
      out.environment.parameters.clear();
    out.environment.type = environment.type;
  }
  for (const auto& [k, v] : environment.parameters) out.environment.parameters[k] = v;
  return out;
}

bool DesignLibrary::Satisfies(const Behaviour& behaviour, const ActionRequirement& requirement) {
  if (!std::includes(behaviour.properties.begin(), behaviour.properties.end(),
                     requirement.properties.begin(), requirement.properties.end()))
    return false;
  return Covers(behaviour.environment, requirement.environment);
}

std::vector<const Behaviour*> DesignLibrary::FindBehaviours(const std::string& configuration,
                                                            const ActionRequirement& requirement,
                                                            const Environment& environment) const {
  const ActionRequirement req = InEnvironment(requirement, environment);
  std::vector<const Behaviour*> out;
  for (const auto& b : behaviours_) {
    if (b.configuration == configuration && Satisfies(b, req)) out.push_back(&b);
  }
  return out;
}

const Behaviour* DesignLibrary::FindBehaviour(const std::string& configuration,
                                              const ActionRequirement& requirement,
                                              const Environment& environment) const {
  const auto all = FindBehaviours(configuration, requirement, environment);
  return all.empty() ? nullptr : all.front();
}

Resolution DesignLibrary::FindReconfiguration(const std::string& from,
                                              const ActionRequirement& requirement,
                                              const Environment& environment) const {
  Resolution res;
  const std::size_t n = configurations_.size();
  auto index = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < n; ++i) {
      if (configurations_[i].name == name) return static_cast<int>(i);
    }
    return -1;
  };
  const int start = index(from);
  if (start < 0) {
    res.reason = fmt::format("unknown configuration '{}'", from);
    return res;
  }
  // Dijkstra over reconfiguration costs; the first settled configuration (other than the start)
  // with a satisfying behaviour is the cheapest.
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<const Reconfiguration*> via(n, nullptr);
  std::vector<bool> done(n, false);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[static_cast<std::size_t>(start)] = 0;
  queue.push({0.0, start});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (done[static_cast<std::size_t>(u)]) continue;
    done[static_cast<std::size_t>(u)] = true;
    const std::string& name = configurations_[static_cast<std::size_t>(u)].name;
    if (u != start) {
      if (const Behaviour* b = FindBehaviour(name, requirement, environment)) {
        res.kind = Resolution::Kind::kReconfigure;
        res.behaviour = b;
        res.cost_s = d;
        for (int v = u; v != start;) {
          const Reconfiguration* r = via[static_cast<std::size_t>(v)];
          res.path.insert(res.path.begin(), r);
          v = index(r->from);
        }
        return res;
      }
    }
    for (const auto& r : reconfigurations_) {
      if (r.from != name) continue;
      const int v = index(r.to);
      if (d + r.cost_s < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = d + r.cost_s;
        via[static_cast<std::size_t>(v)] = &r;
        queue.push({d + r.cost_s, v});
      }
    }
  }
  res.reason = fmt::format(
      "no behaviour for action '{}' (properties {}) in {} in any configuration reachable from '{}'",
      requirement.action, Value::Choice(requirement.properties).ToString(),
      InEnvironment(requirement, environment).environment.ToString(), from);
  return res;
}

Resolution DesignLibrary::Resolve(const std::string& configuration,
                                  const ActionRequirement& requirement,
                                  const Environment& environment) const {
  if (const Behaviour* b = FindBehaviour(configuration, requirement, environment)) {
    Resolution res;
    res.kind = Resolution::Kind::kBehaviour;
    res.behaviour = b;
    return res;
  }
  return FindReconfiguration(configuration, requirement, environment);
}

std::set<std::string> DesignLibrary::ImpossibleActions(
    const std::vector<std::string>& actions) const {
  std::set<std::string> out;
  for (const auto& a : actions) {
    const ActionRequirement req = Requirement(a);
    const bool possible = std::any_of(behaviours_.begin(), behaviours_.end(), [&](const auto& b) {
      return std::includes(b.properties.begin(), b.properties.end(), req.properties.begin(),
                           req.properties.end());
    });
    if (!possible) out.insert(a);
  }
  return out;
}

std::vector<std::string> DesignLibrary::Check() const {
  std::vector<std::string> notes;
  for (const auto& c : configurations_) {
    const bool has = std::any_of(behaviours_.begin(), behaviours_.end(),
                                 [&](const auto& b) { return b.configuration == c.name; });
    if (!has)
      notes.push_back(
          fmt::format("{}: configuration '{}' has no behaviours", c.where.ToString(), c.name));
    const bool reached = std::any_of(reconfigurations_.begin(), reconfigurations_.end(),
                                     [&](const auto& r) { return r.to == c.name; });
    const bool leaves = std::any_of(reconfigurations_.begin(), reconfigurations_.end(),
                                    [&](const auto& r) { return r.from == c.name; });
    if (!reached && !leaves && configurations_.size() > 1)
      notes.push_back(fmt::format("{}: configuration '{}' is not connected by any reconfiguration",
                                  c.where.ToString(), c.name));
  }
  for (const auto& a : actions_) {
    const bool any = std::any_of(behaviours_.begin(), behaviours_.end(),
                                 [&](const auto& b) { return Satisfies(b, a); });
    if (!any)
      notes.push_back(fmt::format(
          "{}: no behaviour satisfies action '{}' in {} (the planner must augment the environment)",
          a.where.ToString(), a.action, a.environment.ToString()));
  }
  return notes;
}

std::string DesignLibrary::Describe() const {
  std::string s = fmt::format("design library '{}' ({})\n", name_, source_);
  s += fmt::format("module: {} — {} m cube, {} kg, {} joints, {} magnet faces of {} N\n",
                   module_.name, Num(module_.side_m), Num(module_.mass_kg), module_.joints,
                   module_.magnet_faces, Num(module_.magnet_force_n));
  s += fmt::format("pieces: block {} m, {} kg; wedge {} m rise over {} m ({:.0f}°), {} kg\n",
                   Num(pieces_.block_side_m), Num(pieces_.block_mass_kg), Num(pieces_.wedge_rise_m),
                   Num(pieces_.wedge_run_m),
                   RadToDeg(std::atan2(pieces_.wedge_rise_m, pieces_.wedge_run_m)),
                   Num(pieces_.wedge_mass_kg));
  s += fmt::format("{} configurations:\n", configurations_.size());
  for (const auto& c : configurations_) {
    std::string behs;
    for (const auto& b : behaviours_) {
      if (b.configuration == c.name) behs += (behs.empty() ? "" : ", ") + b.name;
    }
    s += fmt::format(
        "  {:<14} {:>2} modules, footprint {}x{} m, max step {} m, max slope {:.0f}°, max gap {} "
        "m; behaviours: {}\n",
        c.name, c.modules, Num(c.footprint_length_m), Num(c.footprint_width_m), Num(c.max_step_m),
        RadToDeg(c.max_slope_rad), Num(c.max_gap_m), behs.empty() ? "none" : behs);
  }
  s += fmt::format("{} behaviours:\n", behaviours_.size());
  for (const auto& b : behaviours_) {
    s += fmt::format("  {:<14} {:<14} {} in {}\n", b.configuration, b.name,
                     Value::Choice(b.properties).ToString(), b.environment.ToString());
  }
  s += fmt::format("{} reconfigurations:\n", reconfigurations_.size());
  for (const auto& r : reconfigurations_) {
    s += fmt::format("  {} -> {} ({} s)\n", r.from, r.to, Num(r.cost_s));
  }
  s += fmt::format("{} action requirements:\n", actions_.size());
  for (const auto& a : actions_) {
    s += fmt::format("  {:<20} {} in {}\n", a.action, Value::Choice(a.properties).ToString(),
                     a.environment.ToString());
  }
  return s;
}

terrain::RobotCapability ToCapability(const Configuration& c) {
  terrain::RobotCapability cap;
  cap.name = c.name;
  cap.max_step_m = c.max_step_m;
  cap.max_slope_rad = c.max_slope_rad;
  cap.footprint_radius_m = std::min(c.footprint_length_m, c.footprint_width_m) / 2.0;
  return cap;
}

terrain::RobotCapability DesignLibrary::Capability(const std::string& configuration) const {
  const Configuration* c = FindConfiguration(configuration);
  RAMPART_THROW_IF(!c, SourceLocation{source_}, "unknown configuration '{}'", configuration);
  return ToCapability(*c);
}

}  // namespace rampart::library
