// A structure's assembly plan as a running controller. See assembly_plan_internal.hpp.
#include "planner/assembly_plan_internal.hpp"
#include "rampart/common/error.hpp"
#include "rampart/library/builder.hpp"

namespace rampart::planner::internal {

AssemblyPlanRun::AssemblyPlanRun(const library::Structure& structure)
    : steps_(structure.Steps()),
      spec_(std::make_unique<synth::Specification>(structure.AssemblyPlan())),
      strategy_(
          std::make_unique<synth::Strategy>(library::SynthesizeAssemblyPlan(structure, *spec_))),
      stepper_(std::make_unique<synth::StrategyStepper>(*spec_, *strategy_)) {
  std::optional<synth::Assignment> out = stepper_->Start({{"done", 0}});
  if (!out)
    throw InternalError("the assembly plan of '" + structure.name + "' has no initial state");
  outputs_ = std::move(*out);
}

std::optional<library::AssemblyStep> AssemblyPlanRun::Current() const {
  if (outputs_.at("complete") == 1) return std::nullopt;
  const auto step = static_cast<std::size_t>(outputs_.at("step"));
  if (step >= steps_.size()) throw InternalError("an assembly plan's step is out of range");
  return steps_[step];
}

void AssemblyPlanRun::Done() {
  std::optional<synth::Assignment> out = stepper_->Step({{"done", 1}});
  if (!out) throw InternalError("an assembly plan has no successor for a finished action");
  outputs_ = std::move(*out);
}

}  // namespace rampart::planner::internal
