#include "rampart/viz/mission_log.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <span>
#include <system_error>
#include <utility>

#include "rampart/common/data_dir.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/config.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace rampart::viz {

namespace {

// --- encoding ---------------------------------------------------------------------------------

std::string Base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t v = bytes[i] << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

void PutLe32(std::vector<std::uint8_t>* out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out->push_back(static_cast<std::uint8_t>(v >> (8 * b)));
}

json Float32Layer(std::span<const float> values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 4);
  for (const float v : values) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    PutLe32(&bytes, bits);
  }
  return {{"encoding", "float32le"}, {"data", Base64(bytes)}};
}

// uint16 quantisation: q = 0 unknown, else h = offset + (q - 1) * scale with offset the lowest
// known height
json Uint16Layer(std::span<const float> values) {
  float lo = 0, hi = 0;
  bool any = false;
  for (const float v : values) {
    if (!std::isfinite(v)) continue;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  const double scale = std::max((double(hi) - double(lo)) / 65534.0, 1e-6);
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 2);
  for (const float v : values) {
    std::uint32_t q = 0;
    if (std::isfinite(v)) {
      q = 1 + static_cast<std::uint32_t>(std::lround((double(v) - lo) / scale));
      q = std::min<std::uint32_t>(q, 65535);
    }
    bytes.push_back(static_cast<std::uint8_t>(q & 0xff));
    bytes.push_back(static_cast<std::uint8_t>(q >> 8));
  }
  return {
      {"encoding", "uint16le"}, {"data", Base64(bytes)}, {"offset", double(lo)}, {"scale", scale}};
}

json Int32Layer(const std::vector<std::int32_t>& values) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(values.size() * 4);
  for (const std::int32_t v : values) PutLe32(&bytes, static_cast<std::uint32_t>(v));
  return Base64(bytes);
}

// poses rounded to micrometres and microradians keep the log short without losing anything visible
double Round6(double v) { return std::round(v * 1e6) / 1e6; }

json ToJson(const Pose3& p) {
  return json::array({Round6(p.x_m), Round6(p.y_m), Round6(p.z_m), Round6(p.roll_rad),
                      Round6(p.pitch_rad), Round6(p.yaw_rad)});
}
json ToJson(const Pose2& p) { return json::array({Round6(p.x()), Round6(p.y()), Round6(p.yaw())}); }
json ToJson(const std::array<double, 3>& a) { return json::array({a[0], a[1], a[2]}); }

const char* KindName(EventKind k) {
  switch (k) {
    case EventKind::kControllerState:
      return "controller_state";
    case EventKind::kAction:
      return "action";
    case EventKind::kBehaviour:
      return "behaviour";
    case EventKind::kReconfiguration:
      return "reconfiguration";
    case EventKind::kPerception:
      return "perception";
    case EventKind::kStructureDecision:
      return "structure_decision";
    case EventKind::kStructure:
      return "structure";
    case EventKind::kPiece:
      return "piece";
    case EventKind::kFault:
      return "fault";
    case EventKind::kRecovery:
      return "recovery";
    case EventKind::kVerdict:
      return "verdict";
    case EventKind::kNote:
      return "note";
  }
  return "note";
}

const char* StatusName(EventStatus s) {
  switch (s) {
    case EventStatus::kStarted:
      return "started";
    case EventStatus::kCompleted:
      return "completed";
    case EventStatus::kFailed:
      return "failed";
    case EventStatus::kPreempted:
      return "preempted";
  }
  return "started";
}

const char* OutcomeName(LogVerdict::Outcome o) {
  switch (o) {
    case LogVerdict::Outcome::kCompleted:
      return "completed";
    case LogVerdict::Outcome::kCannotComplete:
      return "cannot_complete";
    case LogVerdict::Outcome::kFailed:
      return "failed";
  }
  return "failed";
}

const char* PieceStateName(LogSample::PieceAt::State s) {
  switch (s) {
    case LogSample::PieceAt::State::kFree:
      return "free";
    case LogSample::PieceAt::State::kCarried:
      return "carried";
    case LogSample::PieceAt::State::kPlaced:
      return "placed";
  }
  return "free";
}

LogEvent Event(double t_s, EventKind kind, std::string summary, json fields) {
  return LogEvent{t_s, kind, std::move(summary), std::move(fields)};
}

// --- consistency ------------------------------------------------------------------------------

class Checker {
 public:
  void Fail(std::string problem) { problems_.push_back(std::move(problem)); }
  void Require(bool ok, const std::string& where, const std::string& what) {
    if (!ok) Fail(fmt::format("{}: {}", where, what));
  }
  void Unique(std::set<std::string>* seen, const std::string& id, const std::string& where) {
    Require(!id.empty(), where, "empty id");
    if (!id.empty()) Require(seen->insert(id).second, where, fmt::format("duplicate id '{}'", id));
  }
  void Known(const std::set<std::string>& ids, const std::string& id, const std::string& where,
             const char* what) {
    Require(ids.count(id) > 0, where, fmt::format("unknown {} '{}'", what, id));
  }
  void Finite(const Pose3& p, const std::string& where) {
    const double v[] = {p.x_m, p.y_m, p.z_m, p.roll_rad, p.pitch_rad, p.yaw_rad};
    Require(std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); }),
            where, "pose is not finite");
  }
  void Time(double t, const std::string& where) {
    Require(std::isfinite(t) && t >= 0, where, fmt::format("time {} is not a finite t >= 0", t));
  }
  std::vector<std::string> problems_;
};

}  // namespace

// --- events -----------------------------------------------------------------------------------

LogEvent MakeControllerStateEvent(double t_s, const std::string& controller, int state,
                                  std::string summary) {
  return Event(t_s, EventKind::kControllerState, std::move(summary),
               {{"controller", controller}, {"state", state}});
}
LogEvent MakeActionEvent(double t_s, const std::string& action, EventStatus status,
                         std::string summary) {
  return Event(t_s, EventKind::kAction, std::move(summary),
               {{"action", action}, {"status", StatusName(status)}});
}
LogEvent MakeBehaviourEvent(double t_s, const std::string& behaviour,
                            const std::string& configuration, const std::string& action,
                            EventStatus status, std::string summary) {
  json f = {
      {"behaviour", behaviour}, {"configuration", configuration}, {"status", StatusName(status)}};
  if (!action.empty()) f["action"] = action;
  return Event(t_s, EventKind::kBehaviour, std::move(summary), std::move(f));
}
LogEvent MakeReconfigurationEvent(double t_s, const std::string& from, const std::string& to,
                                  EventStatus status, std::string summary) {
  return Event(t_s, EventKind::kReconfiguration, std::move(summary),
               {{"from", from}, {"to", to}, {"status", StatusName(status)}});
}
LogEvent MakePerceptionEvent(double t_s, const std::string& what, std::string summary) {
  return Event(t_s, EventKind::kPerception, std::move(summary), {{"what", what}});
}
LogEvent MakeStructureDecisionEvent(double t_s, const std::string& structure,
                                    const std::string& feature,
                                    const std::vector<std::string>& pieces,
                                    const std::string& reason, std::string summary) {
  json f = {{"structure", structure}, {"pieces", pieces}, {"reason", reason}};
  if (!feature.empty()) f["feature"] = feature;
  return Event(t_s, EventKind::kStructureDecision, std::move(summary), std::move(f));
}
LogEvent MakeStructureEvent(double t_s, const std::string& structure, const std::string& phase,
                            std::string summary) {
  return Event(t_s, EventKind::kStructure, std::move(summary),
               {{"structure", structure}, {"phase", phase}});
}
LogEvent MakePieceEvent(double t_s, const std::string& piece, const std::string& phase,
                        std::string summary) {
  return Event(t_s, EventKind::kPiece, std::move(summary), {{"piece", piece}, {"phase", phase}});
}
LogEvent MakeFaultEvent(double t_s, const std::string& category, const std::string& fault,
                        std::string summary) {
  return Event(t_s, EventKind::kFault, std::move(summary),
               {{"category", category}, {"fault", fault}});
}
LogEvent MakeRecoveryEvent(double t_s, const std::string& action, std::string summary) {
  return Event(t_s, EventKind::kRecovery, std::move(summary), {{"action", action}});
}

// --- checking ---------------------------------------------------------------------------------

std::vector<LogSample::ModulePose> ModulePosesIn(const LogConfiguration& configuration,
                                                 const Pose3& body) {
  auto rotation = [](const Pose3& p) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(p.pitch_rad, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(p.roll_rad, Eigen::Vector3d::UnitX()));
  };
  const Eigen::Matrix3d Rb = rotation(body);
  const Eigen::Vector3d tb(body.x_m, body.y_m, body.z_m);
  std::vector<LogSample::ModulePose> out;
  for (const auto& placement : configuration.modules) {
    const Pose3& o = placement.offset;
    const Eigen::Vector3d t = tb + Rb * Eigen::Vector3d(o.x_m, o.y_m, o.z_m);
    const Eigen::Matrix3d R = Rb * rotation(o);
    // back to Rz(yaw) Ry(pitch) Rx(roll)
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    out.push_back({placement.module, {t.x(), t.y(), t.z(), roll, pitch, yaw}});
  }
  return out;
}

const LogConfiguration* ConfigurationNamed(const MissionLog& log, const std::string& name) {
  const std::size_t arrow = name.find("->");
  const std::string base = arrow == std::string::npos ? name : name.substr(0, arrow);
  for (const auto& c : log.configurations) {
    if (c.name == base) return &c;
  }
  return nullptr;
}

std::vector<std::string> CheckMissionLog(const MissionLog& log) {
  Checker c;
  c.Require(!log.name.empty(), "name", "the mission has no name");
  c.Require(!log.modules.empty(), "modules", "the robot has no modules");

  std::set<std::string> maps, modules, pieces, controllers, structures, chars, objects, features,
      configs;
  std::map<std::string, const LogMap*> map_by_id;
  std::map<std::string, std::set<int>> states_of;
  for (std::size_t i = 0; i < log.maps.size(); ++i) {
    const LogMap& m = log.maps[i];
    const std::string where = fmt::format("maps[{}]", i);
    c.Unique(&maps, m.id, where);
    map_by_id[m.id] = &m;
    c.Time(m.t_s, where + ".t_s");
    for (const std::string& layer : m.layers) {
      c.Require(m.map.HasLayer(layer), where, fmt::format("the map has no layer '{}'", layer));
    }
  }
  if (!log.world_map.empty()) c.Known(maps, log.world_map, "world_map", "map");
  for (std::size_t i = 0; i < log.objects.size(); ++i) {
    c.Unique(&objects, log.objects[i].id, fmt::format("objects[{}]", i));
    c.Finite(log.objects[i].pose, fmt::format("objects[{}].pose", i));
  }
  for (std::size_t i = 0; i < log.modules.size(); ++i) {
    c.Unique(&modules, log.modules[i].id, fmt::format("modules[{}]", i));
  }
  for (std::size_t i = 0; i < log.pieces.size(); ++i) {
    c.Unique(&pieces, log.pieces[i].id, fmt::format("pieces[{}]", i));
  }
  for (std::size_t i = 0; i < log.configurations.size(); ++i) {
    const auto& cfg = log.configurations[i];
    c.Unique(&configs, cfg.name, fmt::format("configurations[{}]", i));
    for (const auto& p : cfg.modules) {
      c.Known(modules, p.module, fmt::format("configurations[{}] ({})", i, cfg.name), "module");
    }
  }
  for (std::size_t i = 0; i < log.characterizations.size(); ++i) {
    const LogCharacterization& ch = log.characterizations[i];
    const std::string where = fmt::format("characterizations[{}]", i);
    c.Unique(&chars, ch.id, where);
    c.Time(ch.t_s, where + ".t_s");
    std::set<int> region_ids;
    for (const LogRegion& r : ch.regions) {
      c.Require(r.id >= 0, where, fmt::format("region id {} is negative", r.id));
      c.Require(region_ids.insert(r.id).second, where, fmt::format("duplicate region id {}", r.id));
    }
    const auto it = map_by_id.find(ch.map_id);
    if (it == map_by_id.end()) {
      c.Fail(fmt::format("{}: unknown map '{}'", where, ch.map_id));
      continue;
    }
    const std::size_t cells = it->second->map.num_cells();
    c.Require(
        ch.region_of_cell.size() == cells, where,
        fmt::format("{} region cells for a map of {} cells", ch.region_of_cell.size(), cells));
    for (const std::int32_t r : ch.region_of_cell) {
      if (r != -1 && !region_ids.count(r)) {
        c.Fail(fmt::format("{}: a cell has region {} which is not listed", where, r));
        break;
      }
    }
    for (std::size_t k = 0; k < ch.features.size(); ++k) {
      const LogFeature& f = ch.features[k];
      const std::string fw = fmt::format("{}.features[{}]", where, k);
      c.Unique(&features, f.id, fw);
      c.Require(!f.template_name.empty(), fw, "no template name");
      for (const int r : f.regions) {
        c.Require(region_ids.count(r) > 0, fw,
                  fmt::format("links region {} which is not listed", r));
      }
      c.Require(
          std::all_of(f.cells.begin(), f.cells.end(), [&](std::uint32_t x) { return x < cells; }),
          fw, "a cell index is outside the map");
    }
  }
  for (std::size_t i = 0; i < log.controllers.size(); ++i) {
    const LogController& ctl = log.controllers[i];
    const std::string where = fmt::format("controllers[{}]", i);
    c.Unique(&controllers, ctl.id, where);
    std::set<std::string> props;
    for (const auto& p : ctl.propositions) {
      c.Require(props.insert(p.name).second, where,
                fmt::format("duplicate proposition '{}'", p.name));
    }
    std::set<int>& ids = states_of[ctl.id];
    for (const auto& s : ctl.states) {
      c.Require(s.id >= 0 && ids.insert(s.id).second, where,
                fmt::format("bad or duplicate state {}", s.id));
      for (const auto& p : s.true_propositions)
        c.Known(props, p, where + " state " + std::to_string(s.id), "proposition");
    }
    for (const auto& s : ctl.states) {
      for (const int n : s.successors) {
        c.Require(ids.count(n) > 0, where,
                  fmt::format("state {} has unknown successor {}", s.id, n));
      }
    }
    for (const int n : ctl.initial)
      c.Require(ids.count(n) > 0, where, fmt::format("unknown initial state {}", n));
  }
  for (std::size_t i = 0; i < log.structures.size(); ++i) {
    const LogStructure& s = log.structures[i];
    const std::string where = fmt::format("structures[{}]", i);
    c.Unique(&structures, s.id, where);
    c.Require(!s.kind.empty(), where, "no kind");
    for (const auto& p : s.pieces) c.Known(pieces, p, where, "piece");
    if (!s.assembly_plan.empty()) c.Known(controllers, s.assembly_plan, where, "controller");
    if (!s.feature.empty()) c.Known(features, s.feature, where, "feature");
    if (!s.characterization.empty()) c.Known(chars, s.characterization, where, "characterization");
  }
  double last = 0;
  for (std::size_t i = 0; i < log.timeline.size(); ++i) {
    const LogSample& s = log.timeline[i];
    const std::string where = fmt::format("timeline[{}]", i);
    c.Time(s.t_s, where + ".t_s");
    c.Require(s.t_s >= last, where,
              fmt::format("time {} s is before the previous sample's {} s", s.t_s, last));
    last = std::max(last, s.t_s);
    c.Finite(s.pose, where + ".pose");
    for (const auto& m : s.modules) {
      c.Known(modules, m.id, where, "module");
      c.Finite(m.pose, where + ".modules");
    }
    for (const auto& at : s.controllers) {
      c.Known(controllers, at.controller, where, "controller");
      if (states_of.count(at.controller)) {
        c.Require(states_of[at.controller].count(at.state) > 0, where,
                  fmt::format("controller '{}' has no state {}", at.controller, at.state));
      }
    }
    for (const auto& p : s.carried) c.Known(pieces, p, where + ".carried", "piece");
    for (const auto& p : s.pieces) {
      c.Known(pieces, p.id, where + ".pieces", "piece");
      c.Finite(p.pose, where + ".pieces");
      if (!p.structure.empty()) c.Known(structures, p.structure, where + ".pieces", "structure");
    }
  }
  for (std::size_t i = 0; i < log.events.size(); ++i) {
    const LogEvent& e = log.events[i];
    const std::string where = fmt::format("events[{}]", i);
    c.Time(e.t_s, where + ".t_s");
    c.Require(!e.summary.empty(), where, "no summary");
    c.Require(e.fields.is_object(), where, "fields must be a JSON object");
    if (!e.fields.is_object()) continue;
    for (const char* reserved : {"t_s", "kind", "summary"}) {
      c.Require(!e.fields.contains(reserved), where,
                fmt::format("fields must not set '{}'", reserved));
    }
    if (e.kind == EventKind::kControllerState) {
      const bool ok = e.fields.contains("controller") && e.fields["controller"].is_string() &&
                      e.fields.contains("state") && e.fields["state"].is_number_integer();
      c.Require(ok, where, "a controller_state event needs controller and state");
      if (ok) {
        const std::string id = e.fields["controller"].get<std::string>();
        c.Known(controllers, id, where, "controller");
        if (states_of.count(id)) {
          c.Require(
              states_of[id].count(e.fields["state"].get<int>()) > 0, where,
              fmt::format("controller '{}' has no state {}", id, e.fields["state"].get<int>()));
        }
      }
    }
  }
  if (log.verdict) c.Time(log.verdict->t_s, "verdict.t_s");
  if (log.verdict && log.verdict->world_check) {
    const LogWorldCheck& wc = *log.verdict->world_check;
    c.Require(
        wc.claimed == "completed" || wc.claimed == "cannot_complete" || wc.claimed == "failed",
        "verdict.world_check.claimed",
        fmt::format("\"{}\" is not completed, cannot_complete or failed", wc.claimed));
    c.Require(!wc.contradicted() || log.verdict->outcome != LogVerdict::Outcome::kCompleted,
              "verdict.world_check",
              "the world contradicts the verdict, yet the outcome is completed");
  }
  if (log.verdict && !log.verdict->judgement.empty()) {
    const std::string& jv = log.verdict->judgement;
    c.Require(std::any_of(std::begin(kVerdictJudgements), std::end(kVerdictJudgements),
                          [&](const char* k) { return jv == k; }),
              "verdict.judgement",
              fmt::format("\"{}\" is not one of {}", jv, fmt::join(kVerdictJudgements, ", ")));
  }
  for (std::size_t i = 0; i < log.pictures.size(); ++i) {
    c.Require(!log.pictures[i].path.empty(), fmt::format("pictures[{}]", i), "no path");
  }
  return c.problems_;
}

// --- JSON -------------------------------------------------------------------------------------

nlohmann::json MissionLogToJson(const MissionLog& log) {
  const std::vector<std::string> problems = CheckMissionLog(log);
  RAMPART_DEMAND(problems.empty(), "the mission log is inconsistent: {}",
                 fmt::join(problems, "; "));

  json j = json::object();
  j["format"] = kMissionLogFormat;
  j["version"] = kMissionLogVersion;
  j["generator"] = {
      {"program", log.generator_program},
      {"version", log.generator_version.empty() ? RAMPART_VERSION : log.generator_version}};
  if (!log.created_utc.empty()) j["created_utc"] = log.created_utc;

  json mission = {{"name", log.name}};
  if (!log.scenario.empty()) mission["scenario"] = log.scenario;
  if (log.seed) mission["seed"] = *log.seed;
  if (!log.task.empty()) mission["task"] = log.task;
  if (log.time_limit_s) mission["time_limit_s"] = *log.time_limit_s;
  j["mission"] = mission;

  json world = {{"objects", json::array()}};
  if (!log.world_map.empty()) world["map"] = log.world_map;
  for (const auto& o : log.objects) {
    json jo = {
        {"id", o.id}, {"kind", o.kind}, {"pose", ToJson(o.pose)}, {"size_m", ToJson(o.size_m)}};
    if (!o.label.empty()) jo["label"] = o.label;
    if (!o.color.empty()) jo["color"] = o.color;
    world["objects"].push_back(std::move(jo));
  }
  j["world"] = world;

  j["maps"] = json::array();
  for (const auto& m : log.maps) {
    json grid = {
        {"size", {m.map.size_x(), m.map.size_y()}},
        {"resolution_m", m.map.resolution()},
        {"origin_m", {m.map.origin().x(), m.map.origin().y()}},
        {"heights", m.encoding == HeightEncoding::kFloat32 ? Float32Layer(m.map.heights())
                                                           : Uint16Layer(m.map.heights())}};
    if (!m.layers.empty()) {
      grid["layers"] = json::object();
      for (const auto& name : m.layers) grid["layers"][name] = Float32Layer(m.map.Layer(name));
    }
    json jm = {{"id", m.id},
               {"source", m.source == LogMap::Source::kWorld ? "world" : "robot"},
               {"t_s", m.t_s},
               {"grid", std::move(grid)}};
    if (!m.label.empty()) jm["label"] = m.label;
    j["maps"].push_back(std::move(jm));
  }

  j["characterizations"] = json::array();
  for (const auto& ch : log.characterizations) {
    json regions = json::array();
    for (const auto& r : ch.regions) {
      json jr = {{"id", r.id}, {"traversable", r.traversable}, {"cells", r.cells}};
      jr["height_m"] = r.height_m && std::isfinite(*r.height_m) ? json(*r.height_m) : json(nullptr);
      if (!r.label.empty()) jr["label"] = r.label;
      regions.push_back(std::move(jr));
    }
    json features = json::array();
    for (const auto& f : ch.features) {
      json score = {{"log_likelihood", f.log_likelihood}, {"log_threshold", f.log_threshold}};
      if (f.score_cells) score["cells"] = *f.score_cells;
      json jf = {{"id", f.id},
                 {"template", f.template_name},
                 {"pose", ToJson(f.pose)},
                 {"score", score},
                 {"regions", {f.regions[0], f.regions[1]}},
                 {"cells", f.cells}};
      if (f.z_m) jf["z_m"] = *f.z_m;
      if (f.size_m) jf["size_m"] = {(*f.size_m)[0], (*f.size_m)[1]};
      if (f.ends) jf["ends"] = {ToJson((*f.ends)[0]), ToJson((*f.ends)[1])};
      features.push_back(std::move(jf));
    }
    json jc = {
        {"id", ch.id},
        {"t_s", ch.t_s},
        {"map", ch.map_id},
        {"regions",
         {{"encoding", "int32le"}, {"data", Int32Layer(ch.region_of_cell)}, {"regions", regions}}},
        {"features", features}};
    if (ch.robot_region) jc["robot_region"] = *ch.robot_region;
    if (ch.goal_region) jc["goal_region"] = *ch.goal_region;
    j["characterizations"].push_back(std::move(jc));
  }

  json robot = {{"modules", json::array()}, {"configurations", json::array()}};
  if (!log.robot_name.empty()) robot["name"] = log.robot_name;
  for (const auto& m : log.modules) {
    robot["modules"].push_back({{"id", m.id}, {"kind", m.kind}, {"size_m", ToJson(m.size_m)}});
  }
  for (const auto& cfg : log.configurations) {
    json placements = json::array();
    for (const auto& p : cfg.modules)
      placements.push_back({{"module", p.module}, {"offset", ToJson(p.offset)}});
    json jc = {{"name", cfg.name}, {"modules", placements}};
    if (!cfg.behaviours.empty()) jc["behaviours"] = cfg.behaviours;
    robot["configurations"].push_back(std::move(jc));
  }
  j["robot"] = robot;

  j["pieces"] = json::array();
  for (const auto& p : log.pieces) {
    json jp = {{"id", p.id},
               {"kind", p.kind == LogPiece::Kind::kWedge ? "wedge" : "block"},
               {"size_m", ToJson(p.size_m)}};
    if (!p.tags.empty()) jp["tags"] = p.tags;
    j["pieces"].push_back(std::move(jp));
  }

  j["controllers"] = json::array();
  for (const auto& ctl : log.controllers) {
    json props = json::array();
    for (const auto& p : ctl.propositions)
      props.push_back({{"name", p.name}, {"kind", p.input ? "input" : "output"}});
    json states = json::array();
    for (const auto& s : ctl.states) {
      json js = {{"id", s.id}, {"true", s.true_propositions}, {"successors", s.successors}};
      if (s.rank) js["rank"] = *s.rank;
      if (!s.label.empty()) js["label"] = s.label;
      states.push_back(std::move(js));
    }
    json jc = {{"id", ctl.id},
               {"kind", ctl.assembly ? "assembly" : "task"},
               {"propositions", props},
               {"initial", ctl.initial},
               {"states", states}};
    if (!ctl.label.empty()) jc["label"] = ctl.label;
    j["controllers"].push_back(std::move(jc));
  }

  j["structures"] = json::array();
  for (const auto& s : log.structures) {
    json js = {{"id", s.id}, {"kind", s.kind}, {"pieces", s.pieces}};
    if (!s.library_entry.empty()) js["library_entry"] = s.library_entry;
    if (!s.characterization.empty()) js["characterization"] = s.characterization;
    if (!s.feature.empty()) js["feature"] = s.feature;
    if (!s.assembly_plan.empty()) js["assembly_plan"] = s.assembly_plan;
    if (s.placed_pose) js["placed_pose"] = ToJson(*s.placed_pose);
    if (s.t_decided_s) js["t_decided_s"] = *s.t_decided_s;
    if (s.t_placed_s) js["t_placed_s"] = *s.t_placed_s;
    j["structures"].push_back(std::move(js));
  }

  j["timeline"] = json::array();
  for (const auto& s : log.timeline) {
    json modules = json::array();
    for (const auto& m : s.modules) modules.push_back({{"id", m.id}, {"pose", ToJson(m.pose)}});
    // no module poses from the planner: the configuration's geometry at the sample's pose
    if (s.modules.empty()) {
      if (const LogConfiguration* cfg = ConfigurationNamed(log, s.configuration)) {
        for (const auto& m : ModulePosesIn(*cfg, s.pose))
          modules.push_back({{"id", m.id}, {"pose", ToJson(m.pose)}});
      }
    }
    json ctls = json::array();
    for (const auto& at : s.controllers)
      ctls.push_back({{"controller", at.controller}, {"state", at.state}});
    json ps = json::array();
    for (const auto& p : s.pieces) {
      json jp = {{"id", p.id}, {"pose", ToJson(p.pose)}, {"state", PieceStateName(p.state)}};
      if (!p.structure.empty()) jp["structure"] = p.structure;
      ps.push_back(std::move(jp));
    }
    json js = {{"t_s", s.t_s},
               {"pose", ToJson(s.pose)},
               {"configuration", s.configuration},
               {"modules", modules},
               {"controllers", ctls},
               {"action", s.action ? json(*s.action) : json(nullptr)},
               {"behaviour", s.behaviour ? json(*s.behaviour) : json(nullptr)},
               {"carried", s.carried},
               {"pieces", ps}};
    if (s.believed_pose) js["believed_pose"] = ToJson(*s.believed_pose);
    j["timeline"].push_back(std::move(js));
  }

  j["events"] = json::array();
  for (const auto& e : log.events) {
    json je = e.fields;
    je["t_s"] = e.t_s;
    je["kind"] = KindName(e.kind);
    je["summary"] = e.summary;
    j["events"].push_back(std::move(je));
  }

  if (log.verdict) {
    json v = {{"outcome", OutcomeName(log.verdict->outcome)},
              {"reason", log.verdict->reason},
              {"t_s", log.verdict->t_s}};
    if (!log.verdict->category.empty()) v["category"] = log.verdict->category;
    if (!log.verdict->code.empty()) v["code"] = log.verdict->code;
    if (const auto& wc = log.verdict->world_check) {
      json checks = json::array();
      for (const auto& c : wc->checks) {
        json jc = {{"goal", c.goal}, {"what", c.what}, {"holds", c.holds}};
        if (!c.detail.empty()) jc["detail"] = c.detail;
        checks.push_back(std::move(jc));
      }
      v["world_check"] = {{"claimed", wc->claimed},
                          {"confirmed", !wc->contradicted()},
                          {"checks", checks},
                          {"unchecked", wc->unchecked}};
    }
    if (const auto& x = log.verdict->expectation) {
      v["expectation"] = {{"expect", x->feasible ? "complete" : "cannot"}, {"reason", x->reason}};
    }
    if (!log.verdict->judgement.empty()) v["judgement"] = log.verdict->judgement;
    j["verdict"] = v;
  } else {
    j["verdict"] = nullptr;
  }

  j["pictures"] = json::array();
  for (const auto& p : log.pictures) {
    json jp = {{"kind",
                p.kind == LogPicture::Kind::kCharacterizedMap ? "characterized_map" : "key_moment"},
               {"path", p.path}};
    if (p.t_s) jp["t_s"] = *p.t_s;
    if (!p.caption.empty()) jp["caption"] = p.caption;
    if (!p.characterization.empty()) jp["characterization"] = p.characterization;
    j["pictures"].push_back(std::move(jp));
  }
  return j;
}

namespace {
std::string Dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }
}  // namespace

void WriteMissionLog(const fs::path& path, const MissionLog& log) {
  WriteFileAtomically(path, Dump(MissionLogToJson(log)) + "\n");
}

std::string MissionScript(const nlohmann::json& log) {
  return "window.RAMPART_MISSION = " + Dump(log) + ";\n";
}

namespace {
// The line and column (1-based) of byte @p at of @p text.
SourceLocation LocationOf(const fs::path& path, const std::string& text, std::size_t at) {
  at = std::min(at, text.size());
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::size_t nl = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
  const int column = static_cast<int>(nl == std::string::npos ? at + 1 : at - nl);
  return SourceLocation{path.string(), line, column};
}

// Refuses JSON nested deeper than kMaxMissionLogDepth, before nlohmann builds (and later prints,
// recursively) the document. Brackets inside strings do not count.
void CheckNesting(const fs::path& path, const std::string& text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      RAMPART_THROW_IF(++depth > kMaxMissionLogDepth, LocationOf(path, text, i),
                       "JSON nested too deeply (limit {})", kMaxMissionLogDepth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}
}  // namespace

nlohmann::json ReadMissionLog(const fs::path& path) {
  const std::string text = ReadFileToString(path);
  CheckNesting(path, text);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // the byte offset of the problem, as line and column
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    const std::size_t nl = text.rfind('\n', at == 0 ? 0 : at - 1);
    const int column = static_cast<int>(nl == std::string::npos || at == 0 ? at + 1 : at - nl);
    RAMPART_THROW((SourceLocation{path.string(), line, column}),
                  "not valid JSON (is the file truncated?): {}", e.what());
  } catch (const json::exception& e) {
    // valid syntax the parser still cannot hold, e.g. a number beyond the range of a double
    // (out_of_range.406); nlohmann does not say where
    RAMPART_THROW(SourceLocation{path.string()}, "not a readable JSON document: {}", e.what());
  }
  const SourceLocation where{path.string()};
  RAMPART_THROW_IF(!j.is_object(), where, "expected a JSON object, the rampart mission log");
  RAMPART_THROW_IF(!j.contains("format") || j["format"] != kMissionLogFormat, where,
                   "not a rampart mission log: \"format\" is {}, expected \"{}\"",
                   j.contains("format") ? Dump(j["format"]) : std::string("missing"),
                   kMissionLogFormat);
  RAMPART_THROW_IF(!j.contains("version") || j["version"] != kMissionLogVersion, where,
                   "mission log version {} is not supported: this rampart reads version {}",
                   j.contains("version") ? Dump(j["version"]) : std::string("(missing)"),
                   kMissionLogVersion);
  return j;
}

// --- viewer directory -------------------------------------------------------------------------

std::optional<fs::path> LocateViewerAssets() {
  try {
    return FindViewerAssets();
  } catch (const InputError&) {
    return std::nullopt;
  }
}

fs::path FindViewerAssets() {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("RAMPART_WEB_DIR"); env && *env) {
    const fs::path dir(env);
    if (fs::is_regular_file(dir / "index.html")) return dir;
    tried.push_back(dir);
  } else if (const std::optional<fs::path> dir = RelocatedDataDir("web")) {
    // share/rampart/web beside the executable or the library (bin/../share, or the build tree's)
    if (fs::is_regular_file(*dir / "index.html")) return *dir;
    tried.push_back(*dir);
  } else {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) tried.push_back(exe.parent_path().parent_path() / "share" / "rampart" / "web");
  }
  std::vector<std::string> names;
  for (const auto& p : tried) names.push_back(p.string());
  throw InputError(fmt::format(
      "the built web viewer is missing (looked for index.html in: {}). Build it with "
      "`cmake --build build --target rampart_web` (runs npm ci and npm run build in web/), or "
      "point "
      "RAMPART_WEB_DIR at a built viewer",
      names.empty() ? std::string("nowhere") : fmt::format("{}", fmt::join(names, ", "))));
}

void WriteViewerDirectory(const fs::path& dir, const nlohmann::json& log, const fs::path& assets) {
  RAMPART_THROW_IF(!fs::is_regular_file(assets / "index.html"), SourceLocation{assets.string()},
                   "not a built web viewer: no index.html");
  std::error_code ec;
  fs::create_directories(dir, ec);
  RAMPART_THROW_IF(ec, SourceLocation{dir.string()}, "cannot create the viewer directory: {}",
                   ec.message());
  // the log first and index.html last, so that a directory with an index.html is complete
  const std::string text = Dump(log);
  WriteFileAtomically(dir / "mission.json", text + "\n");
  WriteFileAtomically(dir / "mission.js", "window.RAMPART_MISSION = " + text + ";\n");
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(assets, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file()) files.push_back(fs::relative(it->path(), assets));
  }
  RAMPART_THROW_IF(ec, SourceLocation{assets.string()}, "cannot list the web viewer: {}",
                   ec.message());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return (a == "index.html") < (b == "index.html") ||
           ((a == "index.html") == (b == "index.html") && a < b);
  });
  for (const fs::path& rel : files) {
    if (rel == "mission.json" || rel == "mission.js")
      continue;  // never a stale log from the assets
    WriteFileAtomically(dir / rel, ReadFileToString(assets / rel));
  }
}

void WriteViewerDirectory(const fs::path& dir, const MissionLog& log) {
  const fs::path assets = FindViewerAssets();
  WriteViewerDirectory(dir, MissionLogToJson(log), assets);
}

}  // namespace rampart::viz
