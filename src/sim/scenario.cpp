#include "rampart/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "rampart/common/file.hpp"
#include "rampart/common/units.hpp"
#include "rampart/common/yaml.hpp"

namespace rampart::sim {

namespace {

struct FaultName {
  FaultKind kind;
  const char* name;
  FaultCategory category;
};
constexpr FaultName kFaultNames[] = {
    {FaultKind::kMissedDetection, "perception.missed_detection", FaultCategory::kPerception},
    {FaultKind::kFalseDetection, "perception.false_detection", FaultCategory::kPerception},
    {FaultKind::kFeaturePoseError, "perception.feature_pose_error", FaultCategory::kPerception},
    {FaultKind::kDrift, "navigation.drift", FaultCategory::kNavigation},
    {FaultKind::kEncoderMiscalibration, "hardware.encoder_miscalibration",
     FaultCategory::kHardware},
    {FaultKind::kLostCommand, "hardware.lost_command", FaultCategory::kHardware},
    {FaultKind::kMisplacedObject, "setup.misplaced_object", FaultCategory::kSetup},
    {FaultKind::kCameraMiscalibration, "perception.camera_miscalibration",
     FaultCategory::kPerception},
};

const std::map<std::string, Rgb8>& NamedColors() {
  static const std::map<std::string, Rgb8> colors = {
      {"pink", {255, 105, 180}},  {"green", {40, 170, 60}},   {"blue", {40, 80, 200}},
      {"orange", {250, 140, 20}}, {"yellow", {240, 220, 40}}, {"red", {200, 30, 30}},
  };
  return colors;
}

class Parser {
 public:
  Parser(const YamlFile& file, std::filesystem::path base) : f_(file), base_(std::move(base)) {}

  Scenario Run() {
    const YAML::Node& root = f_.root();
    f_.RequireMap(root, "a scenario");
    f_.RejectUnknownKeys(root, {"name", "seed", "task", "library", "structures", "time_limit_s",
                                "world", "robot", "materials", "sensors", "faults", "script",
                                "world_events", "bindings", "expect", "expect_reason"});
    Scenario s;
    s.file = f_.source();
    s.name = f_.Optional<std::string>(root, "name").value_or("scenario");
    s.seed = f_.Optional<std::uint64_t>(root, "seed").value_or(1);
    s.task_file = ExistingFile(root, "task", "task file");
    if (root["library"]) s.library_file = ExistingFile(root, "library", "robot design library");
    if (root["structures"])
      s.structures_file = ExistingFile(root, "structures", "structure library");
    s.time_limit_s = f_.Optional<double>(root, "time_limit_s").value_or(1800.0);
    RAMPART_THROW_IF(!(s.time_limit_s > 0), f_.Where(root["time_limit_s"]),
                     "time_limit_s must be positive, got {}", s.time_limit_s);
    const YAML::Node world = root["world"];
    if (!world) RAMPART_THROW(f_.Where(root), "missing field 'world'");
    ParseWorld(world, &s.world);
    const YAML::Node robot = root["robot"];
    if (!robot) RAMPART_THROW(f_.Where(root), "missing field 'robot'");
    s.robot = ParseRobot(robot, s.world);
    if (root["materials"]) {
      const YAML::Node mats = root["materials"];
      f_.RequireSequence(mats, "'materials'");
      for (const auto& m : mats) {
        const std::string name = f_.As<std::string>(m, "materials");
        const bool known = std::any_of(s.world.pieces.begin(), s.world.pieces.end(),
                                       [&](const PieceSpec& p) { return p.name == name; });
        RAMPART_THROW_IF(!known, f_.Where(m), "material '{}' is not a block or wedge of the world",
                         name);
        s.materials.push_back(name);
      }
    }
    if (root["sensors"]) s.sensors = ParseSensors(root["sensors"]);
    if (root["faults"]) s.faults = ParseFaults(root["faults"]);
    if (root["script"]) s.script = ParseScript(root["script"], s.world);
    if (root["world_events"]) s.world_events = ParseWorldEvents(root["world_events"], &s.world);
    if (root["bindings"]) s.bindings = root["bindings"];  // the planner validates it
    s.expect = ParseExpectation(root);
    return s;
  }

 private:
  std::filesystem::path ExistingFile(const YAML::Node& node, const std::string& key,
                                     const std::string& what) {
    const std::string rel = f_.Required<std::string>(node, key);
    std::filesystem::path p(rel);
    if (p.is_relative()) p = base_ / p;
    std::error_code ec;
    RAMPART_THROW_IF(!std::filesystem::is_regular_file(p, ec), f_.Where(node[key]),
                     "{} '{}' does not exist (looked for {})", what, rel, p.string());
    return p;
  }

  YAML::Node Req(const YAML::Node& node, const std::string& key) {
    const YAML::Node child = node[key];
    if (!child) RAMPART_THROW(f_.Where(node), "missing field '{}'", key);
    return child;
  }
  double Positive(const YAML::Node& node, const std::string& what) {
    const double v = f_.As<double>(node, what);
    RAMPART_THROW_IF(!(v > 0) || !std::isfinite(v), f_.Where(node), "{} must be positive, got {}",
                     what, node.Scalar());
    return v;
  }
  double NonNegative(const YAML::Node& node, const std::string& what) {
    const double v = f_.As<double>(node, what);
    RAMPART_THROW_IF(!(v >= 0) || !std::isfinite(v), f_.Where(node),
                     "{} must not be negative, got {}", what, node.Scalar());
    return v;
  }
  Rgb8 Color(const YAML::Node& node, const std::string& what) {
    if (node.IsScalar()) {
      const auto& named = NamedColors();
      const auto it = named.find(node.Scalar());
      if (it == named.end()) {
        std::string list;
        for (const auto& [k, v] : named) list += (list.empty() ? "" : ", ") + k;
        RAMPART_THROW(f_.Where(node), "unknown colour '{}' (known: {}, or [r, g, b])",
                      node.Scalar(), list);
      }
      return it->second;
    }
    RAMPART_THROW_IF(!node.IsSequence() || node.size() != 3, f_.Where(node),
                     "{} must be a colour name or [r, g, b]", what);
    Rgb8 c;
    std::uint8_t* out[3] = {&c.r, &c.g, &c.b};
    for (int i = 0; i < 3; ++i) {
      const int v = f_.As<int>(node[i], what);
      RAMPART_THROW_IF(v < 0 || v > 255, f_.Where(node[i]), "{} components must be 0..255, got {}",
                       what, v);
      *out[i] = static_cast<std::uint8_t>(v);
    }
    return c;
  }
  std::vector<double> Numbers(const YAML::Node& node, const std::string& key, int min_n,
                              int max_n) {
    const YAML::Node child = node[key];
    if (!child) RAMPART_THROW(f_.Where(node), "missing field '{}'", key);
    RAMPART_THROW_IF(!child.IsSequence() || static_cast<int>(child.size()) < min_n ||
                         static_cast<int>(child.size()) > max_n,
                     f_.Where(child), "field '{}' must be a list of {} numbers", key,
                     min_n == max_n ? std::to_string(min_n)
                                    : std::to_string(min_n) + " or " + std::to_string(max_n));
    std::vector<double> out;
    for (const auto& item : child) out.push_back(f_.As<double>(item, key));
    return out;
  }
  std::vector<double> Size(const YAML::Node& node, int n) {
    const YAML::Node child = node["size"];
    std::vector<double> v = Numbers(node, "size", n, n);
    for (int i = 0; i < n; ++i) {
      RAMPART_THROW_IF(!(v[i] > 0), f_.Where(child[i]),
                       "size must be positive in every dimension, got {}", child[i].Scalar());
    }
    return v;
  }
  double YawDeg(const YAML::Node& node, const std::string& key = "yaw_deg") {
    return DegToRad(f_.Optional<double>(node, key).value_or(0.0));
  }

  void ParseWorld(const YAML::Node& world, WorldModel* w) {
    f_.RequireMap(world, "'world'");
    f_.RejectUnknownKeys(world, {"floor_color", "objects"});
    if (world["floor_color"]) w->floor_color = Color(world["floor_color"], "floor_color");
    const YAML::Node objects = world["objects"];
    if (!objects) RAMPART_THROW(f_.Where(world), "missing field 'objects'");
    f_.RequireSequence(objects, "'objects'");
    // The overlap check compares every pair of solids; scenarios hold tens of objects. A bound far
    // above that keeps a generated file with millions of entries from running for hours.
    constexpr std::size_t kMaxObjects = 10000;
    RAMPART_THROW_IF(objects.size() > kMaxObjects, f_.Where(objects),
                     "'objects' lists {} objects (limit {})", objects.size(), kMaxObjects);
    std::set<int> tags;
    std::map<std::string, int> names;
    // pieces are placed after the furniture so that they can rest on it
    std::vector<YAML::Node> piece_nodes;
    std::vector<YAML::Node> zone_nodes;
    for (const auto& o : objects) {
      f_.RequireMap(o, "an object");
      const std::string type = f_.Required<std::string>(o, "type");
      const int index = static_cast<int>(w->object_names.size());
      std::string name = f_.Optional<std::string>(o, "name").value_or(type + std::to_string(index));
      RAMPART_THROW_IF(names.count(name), f_.Where(o["name"] ? o["name"] : o),
                       "duplicate object name '{}'", name);
      names[name] = index;
      w->object_names.push_back(name);
      w->object_where.push_back(f_.Where(o));
      if (type == "table" || type == "box" || type == "wall") {
        f_.RejectUnknownKeys(o, {"type", "name", "center", "size", "yaw_deg", "color"});
        const auto c = Numbers(o, "center", 2, 3);
        const auto sz = Size(o, 3);
        Solid s;
        s.center = {c[0], c[1]};
        s.z_bottom_m = c.size() > 2 ? c[2] : 0.0;
        s.size_m = {sz[0], sz[1], sz[2]};
        s.yaw_rad = YawDeg(o);
        s.color = type == "table"  ? Rgb8{150, 115, 80}
                  : type == "wall" ? Rgb8{215, 212, 205}
                                   : Rgb8{110, 120, 150};
        if (o["color"]) s.color = Color(o["color"], "color");
        s.object = index;
        w->fixed.push_back(s);
      } else if (type == "desk") {
        f_.RejectUnknownKeys(o, {"type", "name", "center", "size", "yaw_deg", "color", "drawers"});
        const auto c = Numbers(o, "center", 2, 3);
        const auto sz = Size(o, 3);
        Desk d;
        d.name = name;
        d.center = {c[0], c[1]};
        d.z_bottom_m = c.size() > 2 ? c[2] : 0.0;
        d.size_m = {sz[0], sz[1], sz[2]};
        d.yaw_rad = YawDeg(o);
        if (o["color"]) d.color = Color(o["color"], "color");
        d.object = index;
        if (o["drawers"]) {
          f_.RequireSequence(o["drawers"], "'drawers'");
          RAMPART_THROW_IF(o["drawers"].size() > kMaxObjects, f_.Where(o["drawers"]),
                           "'drawers' lists {} drawers (limit {})", o["drawers"].size(),
                           kMaxObjects);
          double last_top = 0.0;
          for (const auto& dn : o["drawers"]) {
            f_.RejectUnknownKeys(dn, {"bottom", "height", "contents"});
            Drawer dr;
            dr.bottom_m = NonNegative(Req(dn, "bottom"), "drawer bottom");
            dr.height_m = Positive(Req(dn, "height"), "drawer height");
            if (dn["contents"]) dr.contents_m = NonNegative(dn["contents"], "drawer contents");
            RAMPART_THROW_IF(dr.contents_m > dr.height_m, f_.Where(dn),
                             "drawer contents ({} m) are taller than the drawer ({} m)",
                             dr.contents_m, dr.height_m);
            RAMPART_THROW_IF(dr.bottom_m < last_top - 1e-9, f_.Where(dn),
                             "drawer overlaps the one below it (bottom {} m < {} m)", dr.bottom_m,
                             last_top);
            RAMPART_THROW_IF(dr.bottom_m + dr.height_m > d.size_m.z() + 1e-9, f_.Where(dn),
                             "drawer top ({} m) is above the desk ({} m)",
                             dr.bottom_m + dr.height_m, d.size_m.z());
            last_top = dr.bottom_m + dr.height_m;
            d.drawers.push_back(dr);
          }
        }
        w->desks.push_back(d);
      } else if (type == "block" || type == "wedge" || type == "plank") {
        if (type == "plank") {
          f_.RejectUnknownKeys(o, {"type", "name", "center", "size", "yaw_deg", "color", "tag"});
        } else {
          f_.RejectUnknownKeys(o, {"type", "name", "center", "yaw_deg", "color", "tag"});
        }
        PieceSpec p;
        p.name = name;
        p.kind = type == "block"   ? SolidKind::kBlock
                 : type == "wedge" ? SolidKind::kWedge
                                   : SolidKind::kPlank;
        if (type == "plank") {
          const auto sz = Size(o, 3);
          p.size_m = {sz[0], sz[1], sz[2]};
        }
        p.object = index;
        if (o["color"]) p.color = Color(o["color"], "color");
        if (o["tag"]) {
          p.tag_id = f_.As<int>(o["tag"], "tag");
          RAMPART_THROW_IF(p.tag_id < 0 || p.tag_id >= 587, f_.Where(o["tag"]),
                           "tag must be a tag36h11 id in 0..586, got {}", p.tag_id);
          RAMPART_THROW_IF(tags.count(p.tag_id), f_.Where(o["tag"]),
                           "tag {} is already on another piece", p.tag_id);
          tags.insert(p.tag_id);
        }
        w->pieces.push_back(p);
        piece_nodes.push_back(o);
      } else if (type == "label") {
        f_.RejectUnknownKeys(o, {"type", "name", "center", "size", "facing_deg", "color"});
        const auto c = Numbers(o, "center", 3, 3);
        const auto sz = Size(o, 2);
        Label l;
        l.name = name;
        const YAML::Node col = Req(o, "color");
        l.color = Color(col, "color");
        l.color_name = col.IsScalar() ? col.Scalar() : "custom";
        const double facing = DegToRad(f_.Required<double>(o, "facing_deg"));
        l.center = {c[0], c[1], c[2]};
        l.normal = {std::cos(facing), std::sin(facing), 0.0};
        l.axis_u = {-std::sin(facing), std::cos(facing), 0.0};
        l.half_u_m = sz[0] / 2;
        l.half_v_m = sz[1] / 2;
        w->labels.push_back(l);
      } else if (type == "goal_zone") {
        f_.RejectUnknownKeys(o, {"type", "name", "center", "size", "yaw_deg", "color"});
        zone_nodes.push_back(o);
        w->labels.push_back(Label{});
        w->labels.back().name = name;
      } else {
        RAMPART_THROW(f_.Where(o["type"]),
                      "unknown object type '{}' (expected one of: table, box, wall, desk, block, "
                      "wedge, plank, label, goal_zone)",
                      type);
      }
    }
    // pieces rest on what is under them (in order, so they can stack)
    WorldModel furniture = *w;
    furniture.pieces.clear();
    World scratch(furniture);
    for (std::size_t i = 0; i < piece_nodes.size(); ++i) {
      const YAML::Node& o = piece_nodes[i];
      const auto c = Numbers(o, "center", 2, 3);
      PiecePose pose;
      pose.center = {c[0], c[1]};
      pose.yaw_rad = YawDeg(o);
      if (c.size() > 2) {
        pose.z_bottom_m = c[2];
      } else {
        Solid probe;
        probe.center = pose.center;
        probe.yaw_rad = pose.yaw_rad;
        probe.size_m = w->pieces[i].size_m;
        double z = 0.0;
        for (const auto& corner : probe.FootprintCorners()) {
          z = std::max(z, scratch.SurfaceHeight(pose.center + 0.98 * (corner - pose.center)));
        }
        z = std::max(z, scratch.SurfaceHeight(pose.center));
        pose.z_bottom_m = z;
      }
      w->initial_pieces.push_back(pose);
      WorldModel partial = *w;
      partial.pieces.resize(w->initial_pieces.size());
      scratch = World(partial);
    }
    // goal zones are painted on the surface under their centre
    std::size_t zone = 0;
    for (auto& l : w->labels) {
      if (!l.name.empty() && l.color_name.empty() && zone < zone_nodes.size()) {
        const YAML::Node& o = zone_nodes[zone++];
        const auto c = Numbers(o, "center", 2, 2);
        const auto sz = Size(o, 2);
        const YAML::Node col = Req(o, "color");
        l.color = Color(col, "color");
        l.color_name = col.IsScalar() ? col.Scalar() : "custom";
        const double yaw = YawDeg(o);
        l.center = {c[0], c[1], scratch.SurfaceHeight({c[0], c[1]})};
        l.normal = {0, 0, 1};
        l.axis_u = {std::cos(yaw), std::sin(yaw), 0};
        l.half_u_m = sz[0] / 2;
        l.half_v_m = sz[1] / 2;
        l.is_goal_zone = true;
      }
    }
    CheckOverlaps(World(*w), *w);
  }

  void CheckOverlaps(const World& world, const WorldModel& w) {
    const auto& solids = world.solids();
    for (std::size_t i = 0; i < solids.size(); ++i) {
      for (std::size_t j = i + 1; j < solids.size(); ++j) {
        const Solid& a = solids[i];
        const Solid& b = solids[j];
        if (a.object == b.object) continue;  // a desk and its own drawers
        if (a.kind == SolidKind::kDrawerPart || b.kind == SolidKind::kDrawerPart) {
          if (a.object == b.object) continue;
        }
        if (!SolidsOverlap(a, b)) continue;
        const int later = std::max(a.object, b.object), earlier = std::min(a.object, b.object);
        RAMPART_THROW(w.object_where[later],
                      "object '{}' overlaps object '{}' (declared at line {})",
                      w.object_names[later], w.object_names[earlier], w.object_where[earlier].line);
      }
    }
  }

  RobotSpec ParseRobot(const YAML::Node& node, const WorldModel& w) {
    f_.RequireMap(node, "'robot'");
    f_.RejectUnknownKeys(node, {"pose", "z", "configuration", "modules"});
    RobotSpec r;
    r.where = f_.Where(node);
    const auto p = Numbers(node, "pose", 3, 3);
    r.pose = Pose2(p[0], p[1], DegToRad(p[2]));
    r.configuration = f_.Optional<std::string>(node, "configuration").value_or("Car");
    r.modules = f_.Optional<int>(node, "modules").value_or(3);
    RAMPART_THROW_IF(r.modules < 1 || r.modules > 40, f_.Where(node["modules"]),
                     "modules must be 1..40, got {}", r.modules);
    Solid body = RobotBody(r.pose, r.modules);
    const World world(w);
    if (node["z"]) {
      r.z_m = f_.As<double>(node["z"], "z");
    } else {
      // it stands on the surface under the sensor module; a cluster straddling a step is inside it
      r.z_m = world.SurfaceHeight(r.pose.translation());
    }
    body.z_bottom_m = r.z_m + 0.005;
    for (const Solid& s : world.solids()) {
      if (SolidsOverlap(body, s)) {
        RAMPART_THROW(r.where, "the robot starts inside object '{}' (declared at line {})",
                      w.object_names[s.object], w.object_where[s.object].line);
      }
    }
    RAMPART_THROW_IF(
        r.z_m > 1e-6 &&
            std::abs(world.SupportBelow(r.pose.translation(), r.z_m + 1e-6) - r.z_m) > 1e-3,
        r.where, "the robot at z = {} m stands on nothing", r.z_m);
    return r;
  }

  SensorSpec ParseSensors(const YAML::Node& node) {
    f_.RequireMap(node, "'sensors'");
    f_.RejectUnknownKeys(node, {"front", "down", "odometry"});
    SensorSpec s;
    if (const YAML::Node n = node["front"]) {
      f_.RejectUnknownKeys(
          n, {"width", "height", "hfov_deg", "pitch_deg", "mount_height", "noise_a", "noise_b",
              "noise_c", "min_range", "max_range", "color_noise"});
      auto& c = s.front;
      if (n["width"]) c.width = static_cast<int>(Positive(n["width"], "width"));
      if (n["height"]) c.height = static_cast<int>(Positive(n["height"], "height"));
      if (n["hfov_deg"]) c.hfov_rad = DegToRad(Positive(n["hfov_deg"], "hfov_deg"));
      if (n["pitch_deg"]) c.pitch_down_rad = DegToRad(f_.As<double>(n["pitch_deg"], "pitch_deg"));
      // the camera's height above the robot's ground (default 5 cm: a ledge's top is never seen)
      if (n["mount_height"]) c.mount_height_m = Positive(n["mount_height"], "mount_height");
      RAMPART_THROW_IF(c.mount_height_m > 1.0, f_.Where(n["mount_height"]),
                       "mount_height must be at most 1 m, got {}", c.mount_height_m);
      if (n["noise_a"]) c.noise.a_m = NonNegative(n["noise_a"], "noise_a");
      if (n["noise_b"]) c.noise.b_per_m = NonNegative(n["noise_b"], "noise_b");
      if (n["noise_c"]) c.noise.c_m = NonNegative(n["noise_c"], "noise_c");
      if (n["min_range"]) c.noise.min_m = Positive(n["min_range"], "min_range");
      if (n["max_range"]) c.noise.max_m = Positive(n["max_range"], "max_range");
      if (n["color_noise"]) c.color_noise = NonNegative(n["color_noise"], "color_noise");
      RAMPART_THROW_IF(c.noise.max_m <= c.noise.min_m, f_.Where(n),
                       "max_range must exceed min_range");
      RAMPART_THROW_IF(c.width > 4096 || c.height > 4096, f_.Where(n),
                       "camera resolution above 4096 pixels");
    }
    if (const YAML::Node n = node["down"]) {
      f_.RejectUnknownKeys(n, {"width", "height", "color_noise"});
      if (n["width"]) s.down.width = static_cast<int>(Positive(n["width"], "width"));
      if (n["height"]) s.down.height = static_cast<int>(Positive(n["height"], "height"));
      if (n["color_noise"]) s.down.color_noise = NonNegative(n["color_noise"], "color_noise");
      RAMPART_THROW_IF(s.down.width > 4096 || s.down.height > 4096, f_.Where(n),
                       "camera resolution above 4096 pixels");
    }
    if (const YAML::Node n = node["odometry"]) {
      f_.RejectUnknownKeys(n, {"scale_sigma", "yaw_scale_sigma", "xy_noise_per_sqrt_m",
                               "yaw_noise_per_sqrt_m", "correction_gain"});
      auto& o = s.odometry;
      if (n["scale_sigma"]) o.scale_sigma = NonNegative(n["scale_sigma"], "scale_sigma");
      if (n["yaw_scale_sigma"])
        o.yaw_scale_sigma = NonNegative(n["yaw_scale_sigma"], "yaw_scale_sigma");
      if (n["xy_noise_per_sqrt_m"])
        o.xy_noise_per_sqrt_m = NonNegative(n["xy_noise_per_sqrt_m"], "xy_noise_per_sqrt_m");
      if (n["yaw_noise_per_sqrt_m"])
        o.yaw_noise_per_sqrt_m = NonNegative(n["yaw_noise_per_sqrt_m"], "yaw_noise_per_sqrt_m");
      if (n["correction_gain"]) {
        o.correction_gain = NonNegative(n["correction_gain"], "correction_gain");
        RAMPART_THROW_IF(o.correction_gain > 1, f_.Where(n["correction_gain"]),
                         "correction_gain must be in [0, 1]");
      }
    }
    return s;
  }

  std::vector<FaultSpec> ParseFaults(const YAML::Node& node) {
    f_.RequireSequence(node, "'faults'");
    std::vector<FaultSpec> out;
    for (const auto& n : node) {
      f_.RequireMap(n, "a fault");
      f_.RejectUnknownKeys(n, {"kind", "probability", "magnitude", "on_its_surface"});
      const std::string kind = f_.Required<std::string>(n, "kind");
      FaultSpec spec;
      bool found = false;
      for (const auto& fn : kFaultNames) {
        if (kind == fn.name) {
          spec.kind = fn.kind;
          found = true;
        }
      }
      if (!found) {
        std::string list;
        for (const auto& fn : kFaultNames)
          list += (list.empty() ? "" : ", ") + std::string(fn.name);
        RAMPART_THROW(f_.Where(n["kind"]), "unknown fault kind '{}' (expected one of: {})", kind,
                      list);
      }
      spec.probability = f_.Required<double>(n, "probability");
      RAMPART_THROW_IF(!(spec.probability >= 0 && spec.probability <= 1),
                       f_.Where(n["probability"]), "probability must be in [0, 1], got {}",
                       spec.probability);
      if (n["magnitude"]) spec.magnitude = NonNegative(n["magnitude"], "magnitude");
      if (n["on_its_surface"]) {
        RAMPART_THROW_IF(spec.kind != FaultKind::kMisplacedObject, f_.Where(n["on_its_surface"]),
                         "on_its_surface applies to setup.misplaced_object only, not {}", kind);
        spec.on_its_surface = f_.As<bool>(n["on_its_surface"], "on_its_surface");
      }
      out.push_back(spec);
    }
    return out;
  }

  int PieceNamed(const YAML::Node& n, const std::string& key, const WorldModel& world) {
    const std::string name = f_.Required<std::string>(n, key);
    for (std::size_t i = 0; i < world.pieces.size(); ++i)
      if (world.pieces[i].name == name) return static_cast<int>(i);
    std::string list;
    for (const PieceSpec& p : world.pieces) list += (list.empty() ? "" : ", ") + p.name;
    RAMPART_THROW(f_.Where(n[key]), "'{}' is not a block or wedge of the world (its pieces: {})",
                  name, list.empty() ? "none" : list);
  }

  int Count(const YAML::Node& n, const std::string& key) {
    if (!n[key]) return 1;
    const int v = f_.Required<int>(n, key);
    RAMPART_THROW_IF(v < 1, f_.Where(n[key]), "{} counts from 1, got {}", key, v);
    return v;
  }

  std::vector<ScriptedFault> ParseScript(const YAML::Node& node, const WorldModel& world) {
    f_.RequireSequence(node, "'script'");
    std::vector<ScriptedFault> out;
    for (const auto& n : node) {
      f_.RequireMap(n, "a scripted fault");
      ScriptedFault sf;
      sf.where = f_.Where(n);
      const std::string kind = f_.Required<std::string>(n, "kind");
      auto move = [&] {
        const auto m = f_.Sequence<double>(n, "move", 3);
        for (std::size_t i = 0; i < 3; ++i)
          RAMPART_THROW_IF(!std::isfinite(m[i]), f_.Where(n["move"][i]),
                           "move components must be finite numbers");
        sf.move_m = Position2(m[0], m[1]);
        sf.turn_rad = DegToRad(m[2]);
      };
      // `when` (setup, the default, or placement), `n` and `frames` of an entry that lasts that
      // many frames from one of them; `what` names it in the errors
      auto frames_from = [&](const std::string& what) {
        const std::string when = f_.Optional<std::string>(n, "when").value_or("setup");
        if (when == "setup") {
          sf.when = ScriptedFault::When::kSetup;
          RAMPART_THROW_IF(n["n"], f_.Where(n["n"]), "'n' counts placements, not the set-up");
        } else if (when == "placement") {
          sf.when = ScriptedFault::When::kPlacement;
        } else {
          RAMPART_THROW(f_.Where(n["when"]),
                        "unknown 'when' '{}' for a {} (expected one of: setup, placement)", when,
                        what);
        }
        sf.n = Count(n, "n");
        RAMPART_THROW_IF(!n["frames"], f_.Where(n), "a {} needs 'frames'", what);
        sf.frames = Count(n, "frames");
      };
      if (kind == "displace_piece") {
        f_.RejectUnknownKeys(n, {"kind", "piece", "when", "n", "move"});
        sf.kind = ScriptedFault::Kind::kDisplacePiece;
        sf.piece = PieceNamed(n, "piece", world);
        const std::string when = f_.Optional<std::string>(n, "when").value_or("setup");
        if (when == "setup") {
          sf.when = ScriptedFault::When::kSetup;
          RAMPART_THROW_IF(n["n"], f_.Where(n["n"]),
                           "'n' counts placements and lifts, not the set-up");
        } else if (when == "placement") {
          sf.when = ScriptedFault::When::kPlacement;
        } else if (when == "lift") {
          sf.when = ScriptedFault::When::kLift;
        } else {
          RAMPART_THROW(f_.Where(n["when"]),
                        "unknown 'when' '{}' (expected one of: setup, placement, lift)", when);
        }
        sf.n = Count(n, "n");
        move();
      } else if (kind == "camera_mount" || kind == "arm_bias") {
        // an offset along the camera's axis (the arm's reach) and of yaw, for the whole run
        const bool camera = kind == "camera_mount";
        const double max_along = camera ? 0.2 : 0.1;
        f_.RejectUnknownKeys(n, {"kind", "along", "yaw_deg"});
        sf.kind = camera ? ScriptedFault::Kind::kCameraMount : ScriptedFault::Kind::kArmBias;
        sf.along_m = f_.Optional<double>(n, "along").value_or(0.0);
        sf.yaw_rad = DegToRad(f_.Optional<double>(n, "yaw_deg").value_or(0.0));
        RAMPART_THROW_IF(std::abs(sf.along_m) > max_along || !std::isfinite(sf.along_m),
                         f_.Where(n["along"] ? n["along"] : n),
                         "along must be within [-{}, {}] m, got {}", max_along, max_along,
                         sf.along_m);
        RAMPART_THROW_IF(std::abs(sf.yaw_rad) > DegToRad(30) || !std::isfinite(sf.yaw_rad),
                         f_.Where(n["yaw_deg"] ? n["yaw_deg"] : n),
                         "yaw_deg must be within [-30, 30], got {}", RadToDeg(sf.yaw_rad));
      } else if (kind == "wheel_slip") {
        f_.RejectUnknownKeys(n, {"kind", "drive", "turn", "carrying", "after_s", "move"});
        sf.kind = ScriptedFault::Kind::kWheelSlip;
        RAMPART_THROW_IF(n["drive"].IsDefined() == n["turn"].IsDefined(), f_.Where(n),
                         "a wheel slip happens on the n-th 'drive' or the n-th 'turn', one of "
                         "them");
        sf.on_turn = n["turn"].IsDefined();
        sf.n = Count(n, sf.on_turn ? "turn" : "drive");
        if (n["carrying"]) sf.carrying = Carrying(n["carrying"], world);
        if (n["after_s"]) sf.after_s = NonNegative(n["after_s"], "after_s");
        move();
      } else if (kind == "lost_command") {
        f_.RejectUnknownKeys(
            n, {"kind", "command", "reversing", "n", "after_s", "above_m", "after_m"});
        sf.kind = ScriptedFault::Kind::kLostCommand;
        sf.command = f_.Required<std::string>(n, "command");
        static const std::vector<std::string> kCommands = {
            "drive",  "climbRamp", "crossBridge", "climbLedge",  "descendLedge",
            "pickUp", "place",     "openDrawer",  "reconfigure", "turn"};
        RAMPART_THROW_IF(
            std::find(kCommands.begin(), kCommands.end(), sf.command) == kCommands.end(),
            f_.Where(n["command"]), "unknown command '{}' (expected one of: {})", sf.command,
            fmt::join(kCommands, ", "));
        sf.reversing = f_.Optional<bool>(n, "reversing").value_or(false);
        RAMPART_THROW_IF(sf.reversing && sf.command != "climbRamp" && sf.command != "crossBridge",
                         f_.Where(n["reversing"]),
                         "'reversing' counts climbRamp or crossBridge commands only, not '{}'",
                         sf.command);
        sf.n = Count(n, "n");
        if (n["after_s"]) sf.after_s = NonNegative(n["after_s"], "after_s");
        if (n["above_m"]) sf.above_m = NonNegative(n["above_m"], "above_m");
        if (n["after_m"]) sf.after_m = NonNegative(n["after_m"], "after_m");
      } else if (kind == "missed_detection") {
        f_.RejectUnknownKeys(n, {"kind", "piece", "when", "n", "frames"});
        sf.kind = ScriptedFault::Kind::kMissedDetection;
        sf.piece = PieceNamed(n, "piece", world);
        frames_from("missed detection");
      } else if (kind == "frame_pose") {
        f_.RejectUnknownKeys(n, {"kind", "piece", "when", "n", "frames", "pitch_deg", "yaw_deg"});
        sf.kind = ScriptedFault::Kind::kFramePose;
        frames_from("frame pose");
        if (sf.when == ScriptedFault::When::kPlacement) {
          sf.piece = PieceNamed(n, "piece", world);
        } else {
          RAMPART_THROW_IF(n["piece"], f_.Where(n["piece"]),
                           "'piece' names whose placement starts it, not the set-up");
        }
        sf.pitch_rad = DegToRad(f_.Optional<double>(n, "pitch_deg").value_or(0.0));
        sf.yaw_rad = DegToRad(f_.Optional<double>(n, "yaw_deg").value_or(0.0));
      } else {
        RAMPART_THROW(f_.Where(n["kind"]),
                      "unknown scripted fault kind '{}' (expected one of: displace_piece, "
                      "camera_mount, arm_bias, wheel_slip, lost_command, missed_detection, "
                      "frame_pose)",
                      kind);
      }
      out.push_back(sf);
    }
    return out;
  }

  /** A `carrying:` list of pieces of @p world: their indices. */
  std::vector<int> Carrying(const YAML::Node& node, const WorldModel& world) {
    f_.RequireSequence(node, "'carrying'");
    std::vector<int> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string name = f_.As<std::string>(node[i], "carrying");
      int found = -1;
      for (std::size_t k = 0; k < world.pieces.size(); ++k)
        if (world.pieces[k].name == name) found = static_cast<int>(k);
      RAMPART_THROW_IF(found < 0, f_.Where(node[i]), "'{}' is not a block or wedge of the world",
                       name);
      out.push_back(found);
    }
    return out;
  }

  std::vector<WorldEvent> ParseWorldEvents(const YAML::Node& node, WorldModel* world) {
    f_.RequireSequence(node, "'world_events'");
    std::vector<WorldEvent> out;
    for (const auto& n : node) {
      f_.RequireMap(n, "a world event");
      WorldEvent e;
      e.where = f_.Where(n);
      const std::string kind = f_.Required<std::string>(n, "kind");
      RAMPART_THROW_IF(kind != "appear", f_.Where(n["kind"]),
                       "unknown world event kind '{}' (expected one of: appear)", kind);
      f_.RejectUnknownKeys(n, {"kind", "object", "at_s", "drive", "carrying", "after_s"});
      const std::string name = f_.Required<std::string>(n, "object");
      std::vector<std::string> names;
      for (std::size_t i = 0; i < world->labels.size(); ++i) {
        if (world->labels[i].name == name) e.label = static_cast<int>(i);
        names.push_back(world->labels[i].name);
      }
      bool hidden = e.label >= 0 && world->labels[e.label].hidden;
      for (const Solid& s : world->fixed) {
        const std::string& solid_name = world->object_names[static_cast<std::size_t>(s.object)];
        if (std::find(names.begin(), names.end(), solid_name) == names.end())
          names.push_back(solid_name);
        if (solid_name != name) continue;
        e.object = s.object;
        hidden = hidden || s.hidden;
      }
      std::string list;
      for (const std::string& x : names) list += (list.empty() ? "" : ", ") + x;
      RAMPART_THROW_IF(e.label < 0 && e.object < 0, f_.Where(n["object"]),
                       "'{}' is not a label, goal zone, table, box or wall of the world (its "
                       "labels, zones, tables, boxes and walls: {})",
                       name, list.empty() ? "none" : list);
      RAMPART_THROW_IF(hidden, f_.Where(n["object"]),
                       "'{}' already appears by an earlier world event", name);
      RAMPART_THROW_IF(n["at_s"] && (n["drive"] || n["after_s"] || n["carrying"]), f_.Where(n),
                       "a world event happens at 'at_s' or by 'drive' (and 'after_s', "
                       "'carrying'), not both");
      RAMPART_THROW_IF(!n["at_s"] && !n["drive"], f_.Where(n),
                       "a world event needs 'at_s' (seconds) or 'drive' (the n-th drive command)");
      if (n["at_s"]) {
        e.at_s = NonNegative(n["at_s"], "at_s");
      } else {
        e.drive = Count(n, "drive");
        if (n["after_s"]) e.after_s = NonNegative(n["after_s"], "after_s");
        if (n["carrying"]) e.carrying = Carrying(n["carrying"], *world);
      }
      // absent until it appears
      if (e.label >= 0) world->labels[e.label].hidden = true;
      for (Solid& s : world->fixed) s.hidden = s.hidden || s.object == e.object;
      out.push_back(e);
    }
    return out;
  }

  std::optional<Expectation> ParseExpectation(const YAML::Node& root) {
    const YAML::Node e = root["expect"];
    if (!e) {
      RAMPART_THROW_IF(root["expect_reason"], f_.Where(root["expect_reason"]),
                       "'expect_reason' without 'expect' (complete or cannot)");
      return std::nullopt;
    }
    Expectation x;
    x.where = f_.Where(e);
    const std::string v = f_.As<std::string>(e, "expect");
    RAMPART_THROW_IF(v != "complete" && v != "cannot", f_.Where(e),
                     "expect must be 'complete' or 'cannot', got '{}'", v);
    x.feasible = v == "complete";
    if (root["expect_reason"])
      x.reason = f_.As<std::string>(root["expect_reason"], "expect_reason");
    return x;
  }

  const YamlFile& f_;
  std::filesystem::path base_;
};

}  // namespace

const char* FaultKindName(FaultKind kind) {
  for (const auto& fn : kFaultNames) {
    if (fn.kind == kind) return fn.name;
  }
  return "unknown";
}

FaultCategory CategoryOf(FaultKind kind) {
  for (const auto& fn : kFaultNames) {
    if (fn.kind == kind) return fn.category;
  }
  return FaultCategory::kSetup;
}

const char* FaultCategoryName(FaultCategory category) {
  switch (category) {
    case FaultCategory::kPerception:
      return "perception";
    case FaultCategory::kNavigation:
      return "navigation";
    case FaultCategory::kHardware:
      return "hardware";
    case FaultCategory::kSetup:
      return "setup";
  }
  return "unknown";
}

std::string DiagnoseFailure(const std::string& seen, const std::vector<std::string>& injected) {
  const auto has = [&](const std::string& c) {
    return std::find(injected.begin(), injected.end(), c) != injected.end();
  };
  if (injected.empty() || has(seen)) return seen;
  if (has(FaultCategoryName(FaultCategory::kSetup)))
    return FaultCategoryName(FaultCategory::kSetup);
  return injected.back();
}

void ScaleFaultRates(Scenario& scenario, double scale, const std::string& what) {
  if (!(std::isfinite(scale) && scale >= 0.0)) {
    throw InputError(
        fmt::format("{}: expected a finite number >= 0 (0 = no injected faults, 1 = the "
                    "scenario's rates), got {}",
                    what, scale));
  }
  for (FaultSpec& f : scenario.faults) f.probability = std::min(1.0, f.probability * scale);
}

Scenario LoadScenario(const std::filesystem::path& path) {
  const YamlFile file = YamlFile::Load(path);
  return Parser(file, path.parent_path()).Run();
}

Scenario ParseScenario(const std::string& text, const std::string& source,
                       const std::filesystem::path& base_dir) {
  const YamlFile file = YamlFile::Parse(text, source);
  return Parser(file, base_dir).Run();
}

}  // namespace rampart::sim
