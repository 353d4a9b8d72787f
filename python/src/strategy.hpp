// rampart.StrategyStates (strategy.cpp): a strategy's states as a read-only sequence backed by the
// C++ strategy, each state's dict made when it is read.
#pragma once

#include <memory>

#include "bindings.hpp"
#include "rampart/synth/spec.hpp"
#include "rampart/synth/strategy.hpp"

namespace rampart::python {

/** The sequence of @p strategy's states, decoded with @p spec's variables (both kept alive by the
 * sequence). */
py::object MakeStrategyStates(std::shared_ptr<const synth::Specification> spec,
                              std::shared_ptr<const synth::Strategy> strategy);

/** Registers rampart._rampart.StrategyStates. */
void AddStrategyTypes(py::module_& m);

}  // namespace rampart::python
