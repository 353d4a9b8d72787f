/** @file
 * Explicit finite-state strategies (Mealy machines) produced by GR(1) synthesis, and a stepper for
 * them.
 *
 * A state is a valuation of every encoding bit (inputs and outputs, in the specification's
 * declaration order) together with memory: for a system strategy, the index of the system liveness
 * goal G_j it is currently pursuing (slugs and LTLMoP print it as the state's "rank"); for an
 * environment counter-strategy, the goal G_j it blocks, the environment goal A_i it is heading for,
 * and its rank in the environment's attractor. Successors of a state differ in the next inputs
 * (system strategy: one successor per allowed next input) or in the system's answer
 * (counter-strategy: the environment fixed the next input, every allowed next output is a
 * successor).
 */
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rampart/synth/spec.hpp"

namespace rampart::synth {

/** One bit of the encoding: a Boolean variable, or bit `bit` (LSB = 0) of an integer variable. */
struct EncodingBit {
  std::string name;  ///< slugs' bit name: "door", "room@0.0.4", "room@1"
  Player owner = Player::kEnvironment;
  int variable = 0;  ///< index into Specification::variables()
  int bit = 0;       ///< position within the variable (0 for Booleans)
};

/** The bits of @p spec in declaration order, as slugs lays them out. */
std::vector<EncodingBit> EncodingBits(const Specification& spec);

/** Values of variables by name: Booleans 0/1, integers their value. */
using Assignment = std::map<std::string, std::int64_t>;

struct StrategyState {
  std::vector<bool> values;  ///< one per Strategy::bits entry: the current valuation
  int goal = 0;          ///< system strategy: goal pursued; counter-strategy: system goal blocked
  int env_goal = 0;      ///< counter-strategy: environment goal being pursued
  int rank = 0;          ///< counter-strategy: rank in the environment's attractor (0 = lowest)
  bool initial = false;  ///< one of the initial states
  bool system_stuck = false;  ///< counter-strategy: the system has no allowed next output here
  std::vector<int> successors;
};

/** An explicit strategy for the system (realizable specification) or a counter-strategy for the
 * environment (unrealizable specification). */
struct Strategy {
  enum class Kind { kSystem, kEnvironment };
  Kind kind = Kind::kSystem;
  std::vector<EncodingBit> bits;
  std::vector<std::string> variable_names;  ///< per Specification variable
  std::vector<StrategyState> states;
  /** True when extraction stopped at the state limit: successors of some states are missing. */
  bool truncated = false;

  std::vector<int> InitialStates() const;
  /** The value of variable @p variable (index into the specification) in state @p state. */
  std::int64_t Value(const Specification& spec, int state, int variable) const;
  /** All variables of @p owner in state @p state, by name. */
  Assignment Values(const Specification& spec, int state, Player owner) const;
  /** "x=3, door=1" — every variable, decoded. */
  std::string Describe(const Specification& spec, int state) const;
};

/**
 * Runs a system strategy step by step, as an executor does: give the inputs, get the outputs.
 * Holds references to the specification and the strategy, which must outlive it.
 *
 * @code
 *   StrategyStepper dut(spec, strategy);
 *   auto outputs = dut.Start({{"door_open", 0}});
 *   while (...) outputs = dut.Step({{"door_open", sensed}});   // nullopt: input not allowed here
 * @endcode
 */
class StrategyStepper {
 public:
  /** @pre strategy.kind == Strategy::Kind::kSystem */
  StrategyStepper(const Specification& spec, const Strategy& strategy);

  /** Enters the first initial state whose inputs equal @p inputs (variables not named are free).
   * @returns its outputs, or nullopt when no initial state matches. */
  std::optional<Assignment> Start(const Assignment& inputs);
  /** Moves to the successor of the current state whose inputs equal @p inputs.
   * @returns the outputs of the new state, or nullopt (state unchanged) when the strategy has no
   * such successor: the inputs violate the environment's assumptions. @pre Start() succeeded. */
  std::optional<Assignment> Step(const Assignment& inputs);
  /** The successor Step(@p inputs) would move to, without moving: its state and outputs, or
   * nullopt when the strategy has no such successor. The stepper stays where it is.
   * @pre Start() succeeded. */
  struct Successor {
    int state = -1;
    Assignment outputs;
  };
  std::optional<Successor> Peek(const Assignment& inputs) const;

  int current() const { return current_; }
  /** The goal index the current state pursues. */
  int goal() const;

 private:
  bool Matches(int state, const Assignment& inputs) const;
  const Specification& spec_;
  const Strategy& strategy_;
  int current_ = -1;
};

}  // namespace rampart::synth
