// An ideal builder that executes assembly plan controllers. See builder.hpp.
#include "rampart/library/builder.hpp"

#include <fmt/format.h>

#include <optional>

#include "rampart/common/random.hpp"
#include "rampart/synth/strategy.hpp"
#include "rampart/synth/synthesis.hpp"

namespace rampart::library {

namespace internal {
std::string PlacementProblem(const Structure& s, int i,
                             const std::vector<int>& before);  // structure.cpp
}

synth::Strategy SynthesizeAssemblyPlan(const Structure& structure,
                                       const synth::Specification& plan) {
  synth::SynthesisOptions so;
  so.semantics = synth::InitSemantics::kRobotics;
  synth::SynthesisResult result = synth::Synthesize(plan, so);
  RAMPART_THROW_IF(!result.realizable || !result.strategy, SourceLocation{structure.source},
                   "the assembly plan of '{}' is unrealizable", structure.name);
  return std::move(*result.strategy);
}

BuildReport BuildWithIdealBuilder(const Structure& structure, const Materials& stock,
                                  std::uint64_t seed, double p_finish,
                                  const DesignOptions& options) {
  (void)options;
  BuildReport report;
  const synth::Specification spec = structure.AssemblyPlan();
  const synth::Strategy strategy = SynthesizeAssemblyPlan(structure, spec);
  report.strategy_states = static_cast<int>(strategy.states.size());
  const std::vector<AssemblyStep> steps = structure.Steps();

  // the build site: what is placed, what the builder carries, what is left in stock
  const std::vector<int> order = structure.AssemblyOrder();
  Structure site = structure;  // the pieces of report.placed stand
  // the kind carried, if any (an int: GCC 12 warns falsely about an optional enum here)
  int carried = -1;
  int blocks_left = stock.blocks, wedges_left = stock.wedges;
  Rng rng(seed);

  synth::StrategyStepper dut(spec, strategy);
  std::optional<synth::Assignment> out = dut.Start({{"done", 0}});
  RAMPART_THROW_IF(!out, SourceLocation{structure.source},
                   "the assembly plan of '{}' has no initial state", structure.name);
  const int max_periods = 1000 + 200 * static_cast<int>(steps.size());
  for (int period = 0; period < max_periods; ++period) {
    const synth::Assignment& o = *out;
    if (o.at("complete") == 1) break;
    const int step = static_cast<int>(o.at("step"));
    // exactly one construction action is active, the one of the current step
    std::string active;
    int active_count = 0;
    for (const auto& [name, value] : o) {
      if (name == "step" || name == "complete" || name == "done" || value == 0) continue;
      active = name;
      ++active_count;
    }
    if (step < 0 || step >= static_cast<int>(steps.size()) || active_count != 1 ||
        active != steps[static_cast<std::size_t>(step)].action) {
      report.problems.push_back(
          fmt::format("controller state {}: step {} with {} active action(s) ('{}'), expected '{}'",
                      dut.current(), step, active_count, active,
                      step >= 0 && step < static_cast<int>(steps.size())
                          ? steps[static_cast<std::size_t>(step)].action
                          : "none"));
      return report;
    }
    const bool finished = rng.Bernoulli(p_finish);
    if (finished) {
      const AssemblyStep& st = steps[static_cast<std::size_t>(step)];
      const PieceKind kind = structure.pieces[static_cast<std::size_t>(st.piece)].kind;
      const bool pick = st.action.rfind("pickUp", 0) == 0;
      const PieceKind named =
          st.action.find("Block") != std::string::npos ? PieceKind::kBlock : PieceKind::kWedge;
      report.actions.push_back(st.action);
      if (named != kind) {
        report.problems.push_back(fmt::format("step {}: {} for piece {}, which is a {}", step,
                                              st.action, st.piece + 1, PieceKindName(kind)));
      }
      if (pick) {
        int& left = kind == PieceKind::kBlock ? blocks_left : wedges_left;
        if (carried >= 0) {
          report.problems.push_back(fmt::format("step {}: {} while carrying a {}", step, st.action,
                                                PieceKindName(static_cast<PieceKind>(carried))));
        } else if (left == 0) {
          report.problems.push_back(fmt::format("step {}: {}: no {} left in stock", step, st.action,
                                                PieceKindName(kind)));
        } else {
          if (left > 0) --left;
          carried = static_cast<int>(kind);
        }
      } else {
        if (report.placed.size() >= order.size()) {
          report.problems.push_back(
              fmt::format("step {}: {} of piece {} after every piece was placed", step, st.action,
                          st.piece + 1));
          carried = -1;
        } else if (const int expected = order[report.placed.size()];
                   carried != static_cast<int>(kind)) {
          report.problems.push_back(fmt::format("step {}: {} without carrying a {}", step,
                                                st.action, PieceKindName(kind)));
        } else if (st.piece != expected) {
          report.problems.push_back(
              fmt::format("step {}: places piece {} out of order (piece {} is next)", step,
                          st.piece + 1, expected + 1));
        } else {
          const std::string why = internal::PlacementProblem(site, st.piece, report.placed);
          if (!why.empty()) report.problems.push_back(fmt::format("step {}: {}", step, why));
          report.placed.push_back(st.piece);
          carried = -1;
        }
      }
    }
    out = dut.Step({{"done", finished ? 1 : 0}});
    ++report.controller_steps;
    if (!out) {
      report.problems.push_back(fmt::format("controller state {}: no successor for done = {}",
                                            dut.current(), finished ? 1 : 0));
      return report;
    }
  }
  report.complete =
      out && out->at("complete") == 1 && report.placed.size() == structure.pieces.size();
  if (!report.complete)
    report.problems.push_back(fmt::format("the plan ended with {} of {} pieces placed",
                                          report.placed.size(), structure.pieces.size()));
  return report;
}

}  // namespace rampart::library
