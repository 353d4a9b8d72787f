// rampart synth SPEC: GR(1) realizability, strategies, counter-strategies, explanations.
#include <fmt/format.h>

#include <cstdio>
#include <limits>
#include <memory>

#include "commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/synth/check.hpp"
#include "rampart/synth/export.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/synth/synthesis.hpp"

namespace rampart::cli {

namespace {

struct SynthArgs {
  std::string spec;
  std::string semantics = "standard";
  std::string strategy_out, counter_out;
  bool explain = false;
  bool json = false;
  bool check = false;
  bool no_recycling = false;
  bool no_early = false;
  bool reorder = false;
  bool declaration_order = false;
  bool monolithic = false;
  bool no_interleave = false;
  bool interleave = false;
  bool no_order_probe = false;
  long order_probe_nodes = -1;
  bool no_safety_shortcut = false;
  bool no_monotone_levels = false;
  long max_memory_mb = 0;
};

std::string JsonEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

void CheckOrThrow(const synth::CheckReport& r, const char* what) {
  if (!r.ok()) throw InternalError(fmt::format("the {} failed its check:\n{}", what, r.ToString()));
  for (const auto& n : r.notes) spdlog::warn("{} check: {}", what, n);
}

int RunChecked(const SynthArgs& a);

// A game that does not fit in --max-memory is an expected outcome: exit 1, nothing written.
int Run(const SynthArgs& a) {
  try {
    return RunChecked(a);
  } catch (const synth::MemoryLimitError& e) {
    std::fprintf(stderr, "rampart: synthesis stopped: %s (--max-memory); nothing written\n",
                 e.what());
    return 1;
  }
}

int RunChecked(const SynthArgs& a) {
  // validate output extensions before the (possibly long) synthesis
  for (const std::string& out : {a.strategy_out, a.counter_out}) {
    if (out.empty()) continue;
    const std::string ext = LowerExtension(out);
    RAMPART_THROW_IF(ext != "json" && ext != "aut" && ext != "dot" && ext != "gv",
                     SourceLocation{out},
                     "unknown strategy format '.{}': expected .json, .aut or .dot", ext);
  }
  const synth::Specification spec = synth::LoadSpecification(a.spec);
  synth::SynthesisOptions o;
  o.semantics =
      a.semantics == "robotics" ? synth::InitSemantics::kRobotics : synth::InitSemantics::kStandard;
  o.extract_strategy = !a.strategy_out.empty() || a.check;
  o.extract_counterstrategy = !a.counter_out.empty() || a.check;
  o.fixpoint_recycling = !a.no_recycling;
  o.early_termination = !a.no_early;
  o.dynamic_reordering = a.reorder;
  o.static_variable_order = !a.declaration_order;
  o.interleave_words = a.interleave && !a.no_interleave;
  if (a.order_probe_nodes >= 0) o.order_probe_nodes = a.order_probe_nodes;
  if (a.no_order_probe) o.order_probe_nodes = 0;
  if (a.monolithic) o.cluster_nodes = std::numeric_limits<int>::max();
  o.safety_shortcut = !a.no_safety_shortcut;
  o.monotone_levels = !a.no_monotone_levels;
  o.progress = true;
  o.max_memory_mb = a.max_memory_mb;
  const synth::SynthesisResult r = synth::Synthesize(spec, o);
  std::printf("%s\n", r.realizable ? "realizable" : "unrealizable");
  std::fflush(stdout);

  std::optional<synth::Explanation> ex;
  if (!r.realizable && a.explain) ex = synth::Explain(spec, o);
  const synth::Strategy* written = nullptr;
  if (r.realizable && r.strategy) {
    if (a.check) CheckOrThrow(synth::CheckStrategy(spec, *r.strategy, o.semantics), "strategy");
    if (r.strategy->truncated)
      spdlog::warn("the strategy was truncated at {} states", r.strategy->states.size());
    if (!a.strategy_out.empty()) {
      synth::WriteStrategy(a.strategy_out, *r.strategy, spec);
      written = &*r.strategy;
    }
  }
  if (!r.realizable && r.counterstrategy) {
    if (a.check)
      CheckOrThrow(synth::CheckCounterStrategy(spec, *r.counterstrategy, o.semantics),
                   "counter-strategy");
    if (!a.counter_out.empty()) {
      synth::WriteStrategy(a.counter_out, *r.counterstrategy, spec);
      written = &*r.counterstrategy;
    }
  }
  if (r.realizable && !a.counter_out.empty())
    spdlog::info("realizable: no counter-strategy written");
  if (!r.realizable && !a.strategy_out.empty()) spdlog::info("unrealizable: no strategy written");

  if (a.json) {
    std::string j = fmt::format(
        "{{\"spec\": \"{}\", \"realizable\": {}, \"semantics\": \"{}\", \"seconds\": {:.4f}, "
        "\"outer_iterations\": {}, \"terminated_early\": {}, \"input_bits\": {}, \"output_bits\": "
        "{}",
        JsonEscape(a.spec), r.realizable ? "true" : "false", a.semantics, r.stats.seconds,
        r.stats.outer_iterations, r.stats.terminated_early ? "true" : "false",
        spec.NumBits(synth::Player::kEnvironment), spec.NumBits(synth::Player::kSystem));
    j += fmt::format(", \"cox_calls\": {}, \"trans_clusters\": {}", r.stats.cox_calls,
                     r.stats.trans_clusters);
    j += fmt::format(", \"variable_order\": \"{}\", \"order_probes\": {}, \"monotone_levels\": {}",
                     r.stats.variable_order, r.stats.order_probes, r.stats.monotone_levels);
    if (r.strategy) j += fmt::format(", \"strategy_states\": {}", r.strategy->states.size());
    if (r.counterstrategy)
      j += fmt::format(", \"counterstrategy_states\": {}", r.counterstrategy->states.size());
    if (ex) j += fmt::format(", \"explanation\": \"{}\"", JsonEscape(ex->text));
    j += "}";
    std::printf("%s\n", j.c_str());
    return 0;
  }
  std::printf("time: %.3f s (%d outer iterations%s)\n", r.stats.seconds, r.stats.outer_iterations,
              r.stats.terminated_early ? ", stopped early" : "");
  if (written) std::printf("wrote %zu states\n", written->states.size());
  if (ex) std::printf("%s", ex->text.c_str());
  return 0;
}

}  // namespace

void AddSynthCommands(CLI::App& app, Action* action) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand(
      "synth",
      "GR(1) synthesis of a slugs specification (.slugsin or .structuredslugs). The first line of "
      "the output is "
      "'realizable' or 'unrealizable' (exit status 0 for both, 2 for bad input).");
  cmd->add_option("spec", args->spec, "The specification file")->required();
  cmd->add_option("--semantics", args->semantics,
                  "Initial-state semantics: 'standard' (slugs' default: every allowed initial "
                  "input has a good "
                  "initial output) or 'robotics' (LTLMoP, --sysInitRoboticsSemantics: every state "
                  "allowed by "
                  "ENV_INIT and SYS_INIT must be winning)")
      ->check(CLI::IsMember({"standard", "robotics"}));
  cmd->add_option(
      "--strategy", args->strategy_out,
      "Realizable: write the explicit strategy to this file (.json slugs JSON, .aut LTLMoP, .dot "
      "Graphviz)");
  cmd->add_option(
      "--counterstrategy", args->counter_out,
      "Unrealizable: write the environment's explicit counter-strategy (.json, .aut, .dot)");
  cmd->add_flag("--explain", args->explain,
                "Unrealizable: name a minimal set of guarantees that cannot be met together and an "
                "environment "
                "behaviour that defeats them");
  cmd->add_flag("--json", args->json,
                "After the verdict line, print one JSON object with the details");
  cmd->add_flag(
      "--check", args->check,
      "Extract the strategy or counter-strategy and verify it with the independent explicit-state "
      "checker (exit 3 if it fails)");
  cmd->add_flag("--no-recycling", args->no_recycling,
                "Disable fixpoint recycling (for measurements)");
  cmd->add_flag("--no-early-termination", args->no_early, "Always compute the full winning region");
  cmd->add_flag(
      "--declaration-order", args->declaration_order,
      "Keep BDD variables in declaration order (no FORCE static order; for measurements)");
  cmd->add_flag("--reorder", args->reorder, "Enable BuDDy's dynamic variable reordering (sifting)");
  cmd->add_flag("--interleave", args->interleave,
                "Start in the word-interleaved static order instead of the grouped one (for "
                "measurements; the order probe may still switch)");
  cmd->add_flag("--no-interleave", args->no_interleave,
                "Start in the grouped static order (the default; overrides --interleave)");
  cmd->add_flag("--no-order-probe", args->no_order_probe,
                "Stay in the starting static order instead of probing the other one once the "
                "fixpoint is under way (for measurements)");
  cmd->add_option("--order-probe-nodes", args->order_probe_nodes,
                  "New BDD nodes the fixpoint creates before the order probe runs (default "
                  "250000; 0: no probe)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--monolithic", args->monolithic,
                "Build each transition relation whole instead of partitioned (for measurements)");
  cmd->add_option("--max-memory", args->max_memory_mb,
                  "Bound on the BDD node table and its caches, in MiB: a game that does not fit "
                  "stops with exit status 1 and writes nothing")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-safety-shortcut", args->no_safety_shortcut,
                "Solve pure safety games with the general nested fixpoint (for measurements)");
  cmd->add_flag("--no-monotone-levels", args->no_monotone_levels,
                "Solve a safety game with a non-decreasing word in one fixpoint instead of level "
                "by level of that word (for measurements)");
  cmd->callback([args, action] { *action = [args] { return Run(*args); }; });
}

}  // namespace rampart::cli
