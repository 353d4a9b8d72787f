#include "rampart/viz/mission_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "support/test_support.hpp"

namespace rampart::viz {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

// --- helpers ----------------------------------------------------------------------------------

std::vector<std::uint8_t> DecodeBase64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    const int v = value(c);
    if (v < 0) break;  // '=' padding
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xff));
    }
  }
  return out;
}

std::vector<float> DecodeLayer(const json& layer) {
  const std::vector<std::uint8_t> b = DecodeBase64(layer.at("data").get<std::string>());
  std::vector<float> out;
  if (layer.at("encoding") == "float32le") {
    for (std::size_t i = 0; i + 3 < b.size(); i += 4) {
      const std::uint32_t bits =
          b[i] | (b[i + 1] << 8) | (b[i + 2] << 16) | (std::uint32_t(b[i + 3]) << 24);
      float v;
      std::memcpy(&v, &bits, 4);
      out.push_back(v);
    }
  } else {
    const double offset = layer.at("offset").get<double>();
    const double scale = layer.at("scale").get<double>();
    for (std::size_t i = 0; i + 1 < b.size(); i += 2) {
      const int q = b[i] | (b[i + 1] << 8);
      out.push_back(q == 0 ? NAN : static_cast<float>(offset + (q - 1) * scale));
    }
  }
  return out;
}

/** Runs the JSON Schema validator on @p logs; returns its exit status (0 valid). */
int ValidateAgainstSchema(const std::vector<fs::path>& logs) {
  const std::string python = RAMPART_SCHEMA_PYTHON;
  if (python.empty()) {
    ADD_FAILURE() << "no python3 with the jsonschema module was found when configuring: install "
                     "python3-jsonschema (scripts/install-deps.sh) and re-run cmake";
    return -1;
  }
  const fs::path src = testing::SourceDir();
  std::string cmd = "'" + python + "' '" + (src / "tests/viz/validate_mission_log.py").string() +
                    "' '" + (src / "docs/mission-log.schema.json").string() + "'";
  for (const auto& p : logs) cmd += " '" + p.string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

map::ElevationMap TwoTables() {
  map::ElevationMap m(30, 12, 0.05, {-0.1, -0.1});
  m.AddLayer(map::kVarianceLayer, 1e-5f);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const double x = m.CellCenter({ix, iy}).x();
      m.at(ix, iy) = (x < 0.6 || x > 0.76) ? 0.75f : 0.0f;
    }
  }
  m.at(0, 0) = map::kUnknown;
  m.Layer(map::kVarianceLayer)[0] = map::kUnknown;
  return m;
}

/** A small log that uses every part of the format. */
MissionLog FullLog() {
  MissionLog log;
  log.name = "unit test mission";
  log.scenario = "data/scenarios/experiment2.yaml";
  log.seed = 7;
  log.task = "visit goal";
  log.time_limit_s = 600;
  log.created_utc = "2026-12-12T06:00:00Z";

  LogMap world{"world",     LogMap::Source::kWorld,   0.0, "truth",
               TwoTables(), HeightEncoding::kFloat32, {}};
  LogMap robot{"robot-1",
               LogMap::Source::kRobot,
               2.0,
               "fused",
               TwoTables(),
               HeightEncoding::kUint16,
               {map::kVarianceLayer}};
  log.world_map = "world";
  log.maps = {world, robot};
  log.objects.push_back(
      {"goal", "goal_zone", "pink goal", Pose3{1.2, 0.2, 0.75, 0, 0, 0}, {0.3, 0.3, 0}, "#ff4fa3"});
  log.objects.push_back({"left", "table", "", Pose3{0.3, 0.2, 0, 0, 0, 0}, {0.7, 0.5, 0.75}, ""});

  LogCharacterization ch;
  ch.id = "char-1";
  ch.t_s = 2.5;
  ch.map_id = "robot-1";
  ch.region_of_cell.assign(robot.map.num_cells(), -1);
  for (int iy = 0; iy < 12; ++iy) {
    for (int ix = 0; ix < 30; ++ix) {
      const double x = robot.map.CellCenter({ix, iy}).x();
      if (x < 0.6) ch.region_of_cell[robot.map.LinearIndex(ix, iy)] = 0;
      if (x > 0.76) ch.region_of_cell[robot.map.LinearIndex(ix, iy)] = 1;
    }
  }
  ch.regions = {
      {0, true, 100, 0.75, "left"}, {1, true, 120, 0.75, "right"}, {2, false, 0, std::nullopt, ""}};
  ch.robot_region = 0;
  ch.goal_region = 1;
  LogFeature gap;
  gap.id = "gap-1";
  gap.template_name = "gap";
  gap.pose = Pose2(0.68, 0.2, 0.0);
  gap.z_m = 0.75;
  gap.size_m = std::array<double, 2>{0.32, 0.12};
  gap.log_likelihood = -2.1;
  gap.log_threshold = -4.9;
  gap.score_cells = 96;
  gap.regions = {0, 1};
  gap.ends = std::array<Pose2, 2>{Pose2(0.55, 0.2, 0), Pose2(0.81, 0.2, 0)};
  gap.cells = {40, 41, 42};
  ch.features = {gap};
  log.characterizations = {ch};

  log.robot_name = "SMORES-EP";
  log.modules = {{"m1", "smores", {0.08, 0.08, 0.08}}, {"s", "sensor", {0.08, 0.08, 0.08}}};
  log.configurations = {
      {"Car",
       {{"m1", Pose3{0.04, 0, 0.04, 0, 0, 0}}, {"s", Pose3{-0.04, 0, 0.04, 0, 0, 0}}},
       {"drive", "crossBridge"}}};
  log.pieces = {{"w1", LogPiece::Kind::kWedge, {0.08, 0.08, 0.08}, {11}},
                {"b1", LogPiece::Kind::kBlock, {0.08, 0.08, 0.08}, {}}};

  LogController task;
  task.id = "task";
  task.label = "reach the goal";
  task.propositions = {{"sense_goal", true}, {"goto", false}};
  task.initial = {0};
  task.states = {{0, 1, "", {"goto"}, {0, 1}}, {1, 0, "done", {"sense_goal"}, {1}}};
  LogController plan;
  plan.id = "plan";
  plan.assembly = true;
  plan.propositions = {{"pickUpWedge", false}};
  plan.initial = {0};
  plan.states = {{0, std::nullopt, "", {"pickUpWedge"}, {0}}};
  log.controllers = {task, plan};

  LogStructure bridge;
  bridge.id = "bridge-1";
  bridge.kind = "bridge";
  bridge.library_entry = "bridge-3";
  bridge.characterization = "char-1";
  bridge.feature = "gap-1";
  bridge.pieces = {"w1", "b1"};
  bridge.assembly_plan = "plan";
  bridge.placed_pose = Pose3{0.68, 0.2, 0.75, 0, 0, 0};
  bridge.t_decided_s = 3.0;
  bridge.t_placed_s = 8.0;
  log.structures = {bridge};

  for (int i = 0; i <= 10; ++i) {
    LogSample s;
    s.t_s = i;
    s.pose = Pose3{0.1 * i, 0.2, 0.75, 0, 0, 0};
    s.believed_pose = Pose3{0.1 * i + 0.01, 0.2, 0.75, 0, 0, 0.01};
    s.configuration = "Car";
    s.modules = {{"m1", Pose3{0.1 * i + 0.04, 0.2, 0.79, 0, 0, 0}},
                 {"s", Pose3{0.1 * i - 0.04, 0.2, 0.79, 0, 0, 0}}};
    s.controllers = {{"task", i < 10 ? 0 : 1}};
    if (i < 5) s.controllers.push_back({"plan", 0});
    if (i < 10) s.action = "goto";
    if (i < 10) s.behaviour = "drive";
    if (i < 5) s.carried = {"w1"};
    s.pieces = {{"w1", Pose3{0.1 * i + 0.16, 0.2, 0.77, 0, 0, 0},
                 i < 5 ? LogSample::PieceAt::State::kCarried : LogSample::PieceAt::State::kPlaced,
                 i < 5 ? "" : "bridge-1"},
                {"b1", Pose3{0.3, 0.1, 0.75, 0, 0, 1.57}, LogSample::PieceAt::State::kFree, ""}};
    log.timeline.push_back(s);
  }

  log.events = {
      MakeControllerStateEvent(0, "task", 0, "task: goto"),
      MakeActionEvent(0, "goto", EventStatus::kStarted, "goto started"),
      MakeBehaviourEvent(0, "drive", "Car", "goto", EventStatus::kStarted, "Car drives"),
      MakePerceptionEvent(2, "map_fused", "fused"),
      MakePerceptionEvent(2.5, "characterized", "characterized"),
      MakeStructureDecisionEvent(3, "bridge-1", "gap-1", {"w1", "b1"}, "the goal is across a gap",
                                 "build"),
      MakeStructureEvent(3, "bridge-1", "assembly_started", "assembling"),
      MakePieceEvent(4, "w1", "picked_up", "picked up w1"),
      MakeFaultEvent(5, "hardware", "lost_command", "a command was lost"),
      MakeRecoveryEvent(5.5, "resend", "resent"),
      MakeReconfigurationEvent(6, "Car", "Car", EventStatus::kCompleted, "reconfigured"),
      MakeStructureEvent(8, "bridge-1", "placed", "placed"),
      MakeBehaviourEvent(9, "crossBridge", "Car", "", EventStatus::kFailed, "cross failed"),
      LogEvent{9.5, EventKind::kNote, "a note", json::object()},
      LogEvent{10, EventKind::kVerdict, "done", {{"outcome", "completed"}, {"reason", "at goal"}}},
  };
  log.events[3].fields["map"] = "robot-1";
  log.verdict = LogVerdict{LogVerdict::Outcome::kCompleted,
                           "at goal",
                           10,
                           "success",
                           std::nullopt,
                           std::nullopt,
                           "",
                           "done"};
  log.pictures = {
      {LogPicture::Kind::kCharacterizedMap, "char-1.png", 2.5, "characterized map", "char-1"},
      {LogPicture::Kind::kKeyMoment, "moments.png", std::nullopt, "", ""}};
  return log;
}

// --- tests ------------------------------------------------------------------------------------

TEST(MissionLog, WrittenLogValidatesAgainstTheSchema) {
  const fs::path path = testing::TempDir() / "mission.json";
  WriteMissionLog(path, FullLog());
  EXPECT_EQ(ValidateAgainstSchema({path}), 0);
  const json j = json::parse(ReadFileToString(path));
  EXPECT_EQ(j.at("format"), "rampart-mission");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(j.at("events").size(), 15u);
  EXPECT_EQ(j.at("events")[5].at("kind"), "structure_decision");
  EXPECT_EQ(j.at("events")[5].at("feature"), "gap-1");
  EXPECT_EQ(j.at("timeline")[0].at("controllers").size(), 2u);
  EXPECT_TRUE(j.at("timeline")[10].at("action").is_null());
  EXPECT_TRUE(j.at("characterizations")[0].at("regions").at("regions")[2].at("height_m").is_null());
}

TEST(MissionLog, MinimalLogWithoutVerdictValidates) {
  MissionLog log;
  log.name = "minimal";
  log.modules = {{"m1", "smores", {0.08, 0.08, 0.08}}};
  const fs::path path = testing::TempDir() / "minimal.json";
  WriteMissionLog(path, log);
  EXPECT_EQ(ValidateAgainstSchema({path}), 0);
  EXPECT_TRUE(json::parse(ReadFileToString(path)).at("verdict").is_null());
}

TEST(MissionLog, SchemaRejectsALogWithAMissingEventField) {
  // the validator really validates: an action event without its status is refused
  json j = MissionLogToJson(FullLog());
  j["events"][1].erase("status");
  const fs::path path = testing::TempDir() / "bad.json";
  WriteFileAtomically(path, j.dump());
  EXPECT_EQ(ValidateAgainstSchema({path}), 1);
}

TEST(MissionLog, HandMadeFixtureIsUpToDateAndValid) {
  const fs::path src = testing::SourceDir();
  const fs::path fixture = src / "web/fixtures/experiment2-handmade.json";
  EXPECT_EQ(ValidateAgainstSchema({fixture}), 0);
  const fs::path regenerated = testing::TempDir() / "experiment2.json";
  const std::string cmd = std::string("'") + RAMPART_SCHEMA_PYTHON + "' '" +
                          (src / "web/fixtures/make_experiment2.py").string() + "' '" +
                          regenerated.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(ReadFileToString(regenerated) == ReadFileToString(fixture))
      << "web/fixtures/experiment2-handmade.json is stale: re-run web/fixtures/make_experiment2.py";
  // the fixture is readable as a log of this version
  EXPECT_EQ(ReadMissionLog(fixture).at("mission").at("name"), "experiment2 (hand-made)");
}

TEST(MissionLog, SamplesWithoutModulePosesGetThemFromTheirConfiguration) {
  MissionLog log = FullLog();
  // a sample the planner wrote without modules, the robot turned a quarter and tilted up 45 degrees
  // (on a ramp), and one mid-reconfiguration
  log.timeline[3].modules.clear();
  log.timeline[3].pose = Pose3{1.0, 2.0, 0.5, 0, -kPi / 4, kPi / 2};
  log.timeline[4].modules.clear();
  log.timeline[4].configuration = "Car->Snake";
  const json j = MissionLogToJson(log);
  const json& mods = j["timeline"][3]["modules"];
  ASSERT_EQ(mods.size(), 2u);
  EXPECT_EQ(mods[0]["id"], "m1");
  // m1 sits 4 cm ahead and 4 cm up in the body frame: ahead is +y after the quarter turn, and the
  // 45-degree nose-up pitch lifts "ahead" and tilts "up" backwards
  const double c = std::sqrt(0.5);
  const std::vector<double> m1 = mods[0]["pose"].get<std::vector<double>>();
  EXPECT_NEAR(m1[0], 1.0, 1e-6);
  EXPECT_NEAR(m1[1], 2.0 + 0.04 * c - 0.04 * c, 1e-6);
  EXPECT_NEAR(m1[2], 0.5 + 0.04 * c + 0.04 * c, 1e-6);
  EXPECT_NEAR(m1[4], -kPi / 4, 1e-6);
  EXPECT_NEAR(m1[5], kPi / 2, 1e-6);
  // during a reconfiguration the modules keep the configuration being left
  const json& during = j["timeline"][4]["modules"];
  ASSERT_EQ(during.size(), 2u);
  EXPECT_NEAR(during[1]["pose"][0].get<double>(), 0.4 - 0.04, 1e-6);
  // samples that carry their own module poses keep them
  EXPECT_EQ(j["timeline"][5]["modules"][0]["pose"][0].get<double>(), 0.54);
  const fs::path path = testing::TempDir() / "modules.json";
  WriteMissionLog(path, log);
  EXPECT_EQ(ValidateAgainstSchema({path}), 0);
}

TEST(MissionLog, AVerdictTheWorldContradictsIsLoggedAndValidates) {
  MissionLog log = FullLog();
  LogWorldCheck wc;
  wc.claimed = "completed";
  wc.checks = {{"visit pink zone", "robot_in_zone", false,
                "the robot is at (0.52, 0.03, 0.74), 0.11 m outside the goal zone"}};
  wc.unchecked = {"find pink zone"};
  log.verdict = LogVerdict{LogVerdict::Outcome::kFailed,
                           "the world contradicts the planner's 'completed'",
                           10,
                           "perception",
                           wc,
                           std::nullopt,
                           "false_completed",
                           "contradicted_by_world"};
  const fs::path path = testing::TempDir() / "world-check.json";
  WriteMissionLog(path, log);
  EXPECT_EQ(ValidateAgainstSchema({path}), 0);
  const json v = json::parse(ReadFileToString(path)).at("verdict");
  EXPECT_EQ(v.at("outcome"), "failed");
  EXPECT_EQ(v.at("category"), "perception");
  EXPECT_EQ(v.at("code"), "contradicted_by_world");
  EXPECT_EQ(v.at("world_check").at("claimed"), "completed");
  EXPECT_EQ(v.at("world_check").at("confirmed"), false);
  EXPECT_EQ(v.at("world_check").at("checks")[0].at("what"), "robot_in_zone");
  EXPECT_EQ(v.at("world_check").at("unchecked")[0], "find pink zone");
  EXPECT_EQ(v.at("judgement"), "false_completed");
  EXPECT_FALSE(v.contains("expectation"));
  // a contradicted "completed" left as completed is the writer's caller's bug
  log.verdict->outcome = LogVerdict::Outcome::kCompleted;
  EXPECT_THAT(CheckMissionLog(log),
              ::testing::Contains(::testing::HasSubstr(
                  "verdict.world_check: the world contradicts the verdict, yet the outcome is "
                  "completed")));
  // a confirmed one is fine, and the schema refuses a check without its result
  log.verdict->world_check->checks[0].holds = true;
  EXPECT_TRUE(CheckMissionLog(log).empty());
  json j = MissionLogToJson(log);
  j["verdict"]["world_check"]["checks"][0].erase("holds");
  WriteFileAtomically(path, j.dump());
  EXPECT_EQ(ValidateAgainstSchema({path}), 1);
}

TEST(MissionLog, AVerdictAgainstTheWorldsStatedAnswerIsLoggedAndValidates) {
  // a generated world's "complete" against a planner's "cannot": a false "cannot"
  MissionLog log = FullLog();
  log.verdict = LogVerdict{LogVerdict::Outcome::kCannotComplete,
                           "no structure can be built",
                           10,
                           "",
                           std::nullopt,
                           LogVerdict::Expectation{true, "a bridge of two wedges and 1 block"},
                           "false_cannot",
                           "no_site"};
  const fs::path path = testing::TempDir() / "judged.json";
  WriteMissionLog(path, log);
  EXPECT_EQ(ValidateAgainstSchema({path}), 0);
  const json v = json::parse(ReadFileToString(path)).at("verdict");
  EXPECT_EQ(v.at("judgement"), "false_cannot");
  EXPECT_EQ(v.at("expectation").at("expect"), "complete");
  EXPECT_EQ(v.at("expectation").at("reason"), "a bridge of two wedges and 1 block");
  // a judgement the format does not know: refused by the writer's check and by the schema
  log.verdict->judgement = "probably";
  EXPECT_THAT(
      CheckMissionLog(log),
      ::testing::Contains(::testing::HasSubstr("verdict.judgement: \"probably\" is not one of")));
  log.verdict->judgement = "false_cannot";
  json j = MissionLogToJson(log);
  j["verdict"]["judgement"] = "probably";
  WriteFileAtomically(path, j.dump());
  EXPECT_EQ(ValidateAgainstSchema({path}), 1);
}

TEST(MissionLog, HeightsRoundTripThroughBothEncodings) {
  const json j = MissionLogToJson(FullLog());
  const map::ElevationMap truth = TwoTables();
  const std::vector<float> f32 = DecodeLayer(j["maps"][0]["grid"]["heights"]);
  const std::vector<float> u16 = DecodeLayer(j["maps"][1]["grid"]["heights"]);
  const std::vector<float> var = DecodeLayer(j["maps"][1]["grid"]["layers"]["variance"]);
  ASSERT_EQ(f32.size(), truth.num_cells());
  ASSERT_EQ(u16.size(), truth.num_cells());
  ASSERT_EQ(var.size(), truth.num_cells());
  const double scale = j["maps"][1]["grid"]["heights"]["scale"].get<double>();
  EXPECT_LE(scale, 0.75 / 65534 + 1e-12);
  for (std::size_t i = 0; i < truth.num_cells(); ++i) {
    const float h = truth.heights()[i];
    if (std::isnan(h)) {
      EXPECT_TRUE(std::isnan(f32[i]) && std::isnan(u16[i])) << "cell " << i;
      continue;
    }
    EXPECT_EQ(f32[i], h) << "cell " << i;
    EXPECT_NEAR(u16[i], h, scale / 2 + 1e-7) << "cell " << i;
  }
  EXPECT_TRUE(std::isnan(var[0]));
  EXPECT_FLOAT_EQ(var[1], 1e-5f);
  EXPECT_EQ(j["maps"][1]["grid"]["size"], json::array({30, 12}));
  EXPECT_EQ(j["maps"][1]["grid"]["origin_m"], json::array({-0.1, -0.1}));
}

TEST(MissionLog, RegionLayerIsOneLittleEndianInt32PerCell) {
  const json j = MissionLogToJson(FullLog());
  const std::vector<std::uint8_t> b =
      DecodeBase64(j["characterizations"][0]["regions"]["data"].get<std::string>());
  ASSERT_EQ(b.size(), 30u * 12u * 4u);
  // cell 0 is x = -0.075: region 0; the last cell is x = 1.375: region 1; a gap cell is -1
  EXPECT_EQ(b[0] | b[1] << 8 | b[2] << 16 | b[3] << 24, 0);
  const std::size_t last = 4 * (30 * 12 - 1);
  EXPECT_EQ(b[last], 1);
  const std::size_t gap = 4 * 14;  // ix = 14: x = 0.625, in the gap
  EXPECT_EQ(b[gap] & b[gap + 1] & b[gap + 2] & b[gap + 3], 0xff);
}

TEST(MissionLog, InconsistentLogIsAnInternalErrorNamingTheProblem) {
  const fs::path tmp = testing::TempDir();
  MissionLog dut = FullLog();
  dut.timeline[3].modules[0].id = "m9";
  dut.timeline[4].t_s = 1.0;
  dut.characterizations[0].features[0].cells.push_back(100000);
  dut.events[0].fields["state"] = 7;
  const std::vector<std::string> problems = CheckMissionLog(dut);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_THAT(problems[0], HasSubstr("features[0]: a cell index is outside the map"));
  EXPECT_THAT(problems[1], HasSubstr("timeline[3]: unknown module 'm9'"));
  EXPECT_THAT(problems[2], HasSubstr("timeline[4]: time 1 s is before the previous sample's 3 s"));
  EXPECT_THAT(problems[3], HasSubstr("events[0]: controller 'task' has no state 7"));
  try {
    WriteMissionLog(tmp / "never.json", dut);
    FAIL() << "expected InternalError";
  } catch (const InternalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown module 'm9'"));
  }
  EXPECT_FALSE(fs::exists(tmp / "never.json"));
  EXPECT_TRUE(CheckMissionLog(FullLog()).empty());
}

TEST(ReadMissionLog, RejectsTruncatedWrongVersionAndForeignFiles) {
  const fs::path dir = testing::TempDir();
  const std::string good = MissionLogToJson(FullLog()).dump();
  WriteFileAtomically(dir / "truncated.json", good.substr(0, good.size() / 2));
  json v2 = json::parse(good);
  v2["version"] = 2;
  WriteFileAtomically(dir / "v2.json", v2.dump());
  WriteFileAtomically(dir / "other.json", R"({"format": "something-else", "version": 1})");
  auto message = [](const fs::path& p) -> std::string {
    try {
      ReadMissionLog(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(message(dir / "truncated.json"), HasSubstr("truncated.json:1:"));
  EXPECT_THAT(message(dir / "truncated.json"),
              HasSubstr("not valid JSON (is the file truncated?)"));
  EXPECT_THAT(message(dir / "v2.json"),
              HasSubstr("mission log version 2 is not supported: this rampart reads version 1"));
  EXPECT_THAT(message(dir / "other.json"),
              HasSubstr("not a rampart mission log: \"format\" is \"something-else\""));
  EXPECT_THAT(message(dir / "missing.json"), HasSubstr("missing.json: no such file"));
}

TEST(ReadMissionLog, ANumberBeyondADoubleIsAnInputErrorNamingTheFile) {
  // tests/data/viz: a fuzzer's input, a mission log holding 1.831110641368e3122 (nlohmann's parser
  // throws out_of_range.406 for it, not parse_error)
  const fs::path file = testing::SourceDir() / "tests/data/viz/mission-log-number-overflow.json";
  try {
    ReadMissionLog(file);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": not a readable JSON document: ", 0),
              0u)
        << e.what();
    EXPECT_THAT(e.what(), HasSubstr("number overflow parsing '1.831110641368e3122'"));
  }
  const fs::path dir = testing::TempDir();
  WriteFileAtomically(dir / "big.json",
                      R"({"format": "rampart-mission", "version": 1, "t": -1e400})");
  EXPECT_THROW(ReadMissionLog(dir / "big.json"), InputError);
}

TEST(ReadMissionLog, RefusesNestingBeyondTheLimitAndReadsItAtTheLimit) {
  const fs::path dir = testing::TempDir();
  const std::string good = MissionLogToJson(FullLog()).dump();
  // the log's own object is level 1: "x" holds levels 2 … depth
  auto nested = [&](int depth) {
    json j = json::parse(good);
    std::string text = j.dump();
    text.pop_back();  // the closing brace
    text += ", \"x\": " + std::string(static_cast<std::size_t>(depth - 1), '[') +
            std::string(static_cast<std::size_t>(depth - 1), ']') + "}";
    return text;
  };
  WriteFileAtomically(dir / "deep.json", nested(kMaxMissionLogDepth + 1));
  WriteFileAtomically(dir / "limit.json", nested(kMaxMissionLogDepth));
  // brackets inside strings are text
  WriteFileAtomically(dir / "strings.json", good.substr(0, good.size() - 1) + ", \"s\": \"" +
                                                std::string(5000, '[') + "\\\"\"}");
  try {
    ReadMissionLog(dir / "deep.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("deep.json:1:"));
    EXPECT_THAT(e.what(), HasSubstr("JSON nested too deeply (limit 1000)"));
  }
  // at the limit the log is read and written back out (recursively) whole
  const json at_limit = ReadMissionLog(dir / "limit.json");
  EXPECT_EQ(MissionScript(at_limit).size(),
            MissionScript(json::parse(nested(kMaxMissionLogDepth))).size());
  EXPECT_NO_THROW(ReadMissionLog(dir / "strings.json"));
}

TEST(WriteViewerDirectory, CopiesTheAssetsAndWritesTheLogInBothForms) {
  const fs::path tmp = testing::TempDir();
  const fs::path assets = tmp / "assets-src";
  WriteFileAtomically(assets / "index.html", "<html>viewer</html>");
  WriteFileAtomically(assets / "assets/viewer.js", "console.log(1);");
  WriteFileAtomically(assets / "mission.json", "stale log that must not be copied");
  const fs::path dir = tmp / "out";
  const json log = MissionLogToJson(FullLog());
  WriteViewerDirectory(dir, log, assets);
  EXPECT_EQ(ReadFileToString(dir / "index.html"), "<html>viewer</html>");
  EXPECT_EQ(ReadFileToString(dir / "assets/viewer.js"), "console.log(1);");
  EXPECT_EQ(json::parse(ReadFileToString(dir / "mission.json")), log);
  const std::string script = ReadFileToString(dir / "mission.js");
  const std::string prefix = "window.RAMPART_MISSION = ";
  ASSERT_EQ(script.rfind(prefix, 0), 0u);
  ASSERT_EQ(script.substr(script.size() - 2), ";\n");
  EXPECT_EQ(json::parse(script.substr(prefix.size(), script.size() - prefix.size() - 2)), log);
}

TEST(WriteViewerDirectory, MissingAssetsGiveAClearError) {
  const fs::path tmp = testing::TempDir();
  const fs::path empty = tmp / "no-viewer";
  fs::create_directories(empty);
  ::setenv("RAMPART_WEB_DIR", empty.c_str(), 1);
  try {
    WriteViewerDirectory(tmp / "out", FullLog());
    ::unsetenv("RAMPART_WEB_DIR");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ::unsetenv("RAMPART_WEB_DIR");
    EXPECT_THAT(e.what(), HasSubstr("the built web viewer is missing"));
    EXPECT_THAT(e.what(), HasSubstr(empty.string()));
    EXPECT_THAT(e.what(), HasSubstr("rampart_web"));
  }
  EXPECT_FALSE(fs::exists(tmp / "out" / "mission.json"));
  EXPECT_THROW(WriteViewerDirectory(tmp / "out2", json::object(), empty), InputError);
  ::setenv("RAMPART_WEB_DIR", empty.c_str(), 1);
  EXPECT_FALSE(LocateViewerAssets().has_value());
  WriteFileAtomically(empty / "index.html", "<html></html>");
  EXPECT_EQ(LocateViewerAssets(), std::optional<fs::path>(empty));
  ::unsetenv("RAMPART_WEB_DIR");
}

}  // namespace
}  // namespace rampart::viz
