// `rampart scenario generate FAMILY` and `rampart batch --generate FAMILY`: generated worlds with
// known answers (rampart/sim/generate.hpp, docs/generated-worlds.md), and batches of fresh worlds
// whose verdicts are set against those answers.
#include "generate_commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/sim/generate.hpp"
#include "rampart/sim/scenario.hpp"
#include "run_mission.hpp"

namespace rampart::cli {

namespace {

namespace fs = std::filesystem;

/** The range flags every generating command takes. */
void AddRangeFlags(CLI::App* app, sim::GenerateOptions* o) {
  app->add_option("--gap-min", o->gap_min_m, "narrowest gap, m (default 0.02)");
  app->add_option("--gap-max", o->gap_max_m, "widest gap, m (default 0.50)");
  app->add_option("--ledge-min", o->ledge_min_m, "lowest ledge, m (default 0.02)");
  app->add_option("--ledge-max", o->ledge_max_m, "highest ledge, m (default 0.30)");
  app->add_option("--surface-max", o->surface_max_m, "highest surface of a gap, m (default 1)");
  app->add_option("--room", o->room_m, "side of the square room every object lies in, m (6)");
  app->add_option("--max-pieces", o->max_pieces_per_kind, "most pieces of each kind (default 6)");
}

/** Copies the shipped task files the families name into @p dir (atomically), so that the
 * scenarios written beside them run from there. */
void WriteTasks(const fs::path& dir, const sim::GenerateOptions& o) {
  const fs::path shipped = sim::ShippedTaskDir();
  for (const std::string& t : {o.gap_task, o.drawer_task}) {
    const fs::path from = shipped / t;
    std::error_code ec;
    if (!fs::is_regular_file(from, ec))
      throw InputError(fmt::format("the shipped task file {} does not exist", from.string()));
    WriteFileAtomically(dir / t, ReadFileToString(from));
  }
}

/** Draws @p count worlds from @p first_seed, all before writing any (no partial output on bad
 * ranges), and writes them into @p dir. */
std::vector<sim::GeneratedWorld> GenerateInto(sim::WorldFamily family, std::uint64_t first_seed,
                                              int count, const fs::path& dir,
                                              sim::GenerateOptions o) {
  sim::CheckGenerateOptions(o);
  fs::create_directories(dir);
  WriteTasks(dir, o);
  o.base_dir = dir;
  std::vector<sim::GeneratedWorld> worlds;
  for (int i = 0; i < count; ++i)
    worlds.push_back(sim::GenerateWorld(family, first_seed + static_cast<std::uint64_t>(i), o));
  for (const auto& w : worlds) WriteFileAtomically(dir / (w.name + ".yaml"), w.yaml);
  return worlds;
}

sim::GenerateOptions& Options() {
  static sim::GenerateOptions o;
  return o;
}

std::string& GenerateFamily() {
  static std::string f;
  return f;
}
std::string& WorldsDir() {
  static std::string d;
  return d;
}

}  // namespace

void AddScenarioCommands(CLI::App& app, Action* action) {
  auto* scenario = app.add_subcommand("scenario", "Generated worlds with known answers");
  scenario->require_subcommand(1);
  auto* gen = scenario->add_subcommand(
      "generate", "Draw scenarios of a family (gap, ledge, drawer, two-structures, none)");
  static std::string family;
  static std::uint64_t seed = 1;
  static int count = 1;
  static std::string out;
  gen->add_option("FAMILY", family, "gap, ledge, drawer, two-structures or none")->required();
  gen->add_option("--seed", seed, "seed of the first world (worlds use seed, seed+1, …)");
  gen->add_option("--count", count, "number of worlds")->check(CLI::Range(1, 100000));
  gen->add_option("--out", out, "directory for the scenarios and the task files")->required();
  AddRangeFlags(gen, &Options());
  gen->callback([action] {
    *action = [] {
      const sim::WorldFamily f = sim::ParseWorldFamily(family);
      const auto worlds = GenerateInto(f, seed, count, out, Options());
      int redraws = 0, feasible = 0;
      for (const auto& w : worlds) {
        redraws += w.redraws;
        feasible += w.answer.feasible;
        std::printf("%s: expect %s: %s\n", (fs::path(out) / (w.name + ".yaml")).string().c_str(),
                    w.answer.feasible ? "complete" : "cannot", w.answer.reason.c_str());
      }
      std::printf("%d %s worlds: %d complete, %d cannot; %d draws redrawn\n", count,
                  sim::WorldFamilyName(f), feasible, count - feasible, redraws);
      return 0;
    };
  });
}

void AddGeneratedBatchOptions(CLI::App* batch) {
  batch->add_option("--generate", GenerateFamily(),
                    "run fresh generated worlds of this family instead of SCENARIO");
  batch->add_option("--worlds", WorldsDir(),
                    "with --generate: where the worlds are written (default "
                    "worlds-FAMILY-SEED)");
  AddRangeFlags(batch, &Options());
}

bool GeneratedBatchRequested() { return !GenerateFamily().empty(); }

BatchPlan GeneratedBatch(const std::string& scenario, int runs, std::uint64_t first_seed, int jobs,
                         const RunSettings& settings) {
  if (!scenario.empty())
    throw InputError(fmt::format(
        "batch: give a SCENARIO or --generate FAMILY, not both (got '{}' and --generate {})",
        scenario, GenerateFamily()));
  return GeneratedBatchPlan(GenerateFamily(), runs, first_seed, jobs, settings, WorldsDir(),
                            Options());
}

BatchPlan GeneratedBatchPlan(const std::string& family_name, int runs, std::uint64_t first_seed,
                             int jobs, const RunSettings& settings, const fs::path& worlds_dir,
                             const sim::GenerateOptions& options) {
  const sim::WorldFamily family = sim::ParseWorldFamily(family_name);
  const fs::path dir = worlds_dir.empty()
                           ? fs::path(fmt::format("worlds-{}-{}", family_name, first_seed))
                           : worlds_dir;
  // a bad --fault-scale fails before any world is drawn
  {
    sim::Scenario probe;
    sim::ScaleFaultRates(probe, settings.fault_scale, "--fault-scale");
  }
  // every MPI rank draws and writes every world (the same bytes, each file written atomically), so
  // that each finds its worlds with or without a file system shared with rank 0
  const auto worlds = GenerateInto(family, first_seed, runs, dir, options);
  BatchPlan plan;
  plan.title =
      fmt::format("{} worlds generated from seed {} in {}", family_name, first_seed, dir.string());
  plan.label = fmt::format("{} worlds from seed {}", family_name, first_seed);
  plan.generated = GeneratedSource{family_name, dir, first_seed, 0};
  plan.settings = settings;
  plan.jobs = jobs;
  for (const auto& w : worlds) {
    plan.generated->redraws += w.redraws;
    plan.items.push_back({dir / (w.name + ".yaml"), w.seed, true, w.answer.feasible});
  }
  return plan;
}

}  // namespace rampart::cli
