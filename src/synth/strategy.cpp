#include "rampart/synth/strategy.hpp"

#include <fmt/format.h>

namespace rampart::synth {

std::vector<EncodingBit> EncodingBits(const Specification& spec) {
  std::vector<EncodingBit> bits;
  for (std::size_t v = 0; v < spec.variables().size(); ++v) {
    const Variable& var = spec.variables()[v];
    const auto names = var.BitNames();
    for (std::size_t b = 0; b < names.size(); ++b) {
      bits.push_back(EncodingBit{names[b], var.owner, static_cast<int>(v), static_cast<int>(b)});
    }
  }
  return bits;
}

std::vector<int> Strategy::InitialStates() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i].initial) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::int64_t Strategy::Value(const Specification& spec, int state, int variable) const {
  const StrategyState& st = states.at(static_cast<std::size_t>(state));
  const Variable& v = spec.variable(variable);
  std::int64_t offset = 0;
  for (std::size_t b = 0; b < bits.size(); ++b) {
    if (bits[b].variable == variable && st.values[b]) offset |= std::int64_t{1} << bits[b].bit;
  }
  return v.kind == Variable::Kind::kBoolean ? offset : v.lo + offset;
}

Assignment Strategy::Values(const Specification& spec, int state, Player owner) const {
  Assignment a;
  for (std::size_t v = 0; v < spec.variables().size(); ++v) {
    if (spec.variables()[v].owner == owner)
      a[spec.variables()[v].name] = Value(spec, state, static_cast<int>(v));
  }
  return a;
}

std::string Strategy::Describe(const Specification& spec, int state) const {
  std::string out;
  for (std::size_t v = 0; v < spec.variables().size(); ++v) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{}={}", spec.variables()[v].name, Value(spec, state, static_cast<int>(v)));
  }
  return out;
}

StrategyStepper::StrategyStepper(const Specification& spec, const Strategy& strategy)
    : spec_(spec), strategy_(strategy) {
  RAMPART_DEMAND(strategy.kind == Strategy::Kind::kSystem,
                 "StrategyStepper needs a system strategy");
}

bool StrategyStepper::Matches(int state, const Assignment& inputs) const {
  for (const auto& [name, value] : inputs) {
    const auto v = spec_.Find(name);
    if (!v) throw InputError(fmt::format("unknown input variable '{}'", name));
    if (spec_.variable(*v).owner != Player::kEnvironment) {
      throw InputError(fmt::format("'{}' is an output, not an input", name));
    }
    if (strategy_.Value(spec_, state, *v) != value) return false;
  }
  return true;
}

std::optional<Assignment> StrategyStepper::Start(const Assignment& inputs) {
  for (int s : strategy_.InitialStates()) {
    if (Matches(s, inputs)) {
      current_ = s;
      return strategy_.Values(spec_, s, Player::kSystem);
    }
  }
  return std::nullopt;
}

std::optional<StrategyStepper::Successor> StrategyStepper::Peek(const Assignment& inputs) const {
  RAMPART_DEMAND(current_ >= 0, "StrategyStepper::Peek before Start");
  for (int t : strategy_.states[static_cast<std::size_t>(current_)].successors) {
    if (Matches(t, inputs)) return Successor{t, strategy_.Values(spec_, t, Player::kSystem)};
  }
  return std::nullopt;
}

std::optional<Assignment> StrategyStepper::Step(const Assignment& inputs) {
  RAMPART_DEMAND(current_ >= 0, "StrategyStepper::Step before Start");
  std::optional<Successor> next = Peek(inputs);
  if (!next) return std::nullopt;
  current_ = next->state;
  return std::move(next->outputs);
}

int StrategyStepper::goal() const {
  return current_ < 0 ? -1 : strategy_.states[static_cast<std::size_t>(current_)].goal;
}

}  // namespace rampart::synth
