// Synthesize a task's controller and step it: a structured-English task (docs/task-language.md) →
// GR(1) specification → strategy (LTLMoP's robotics semantics, as the mission executor runs it) →
// the outputs (actions) the strategy answers to a sequence of sensor readings.
//
//   synthesize_and_step [TASK] READING...
//   synthesize_and_step data/tasks/experiment2.task goal_seen=0,in_goal_zone=0
//   goal_seen=1,in_goal_zone=0
//
// A READING gives sensor=value pairs; sensors left out are free. The first reading picks the
// initial state, each next one a successor. Without a TASK (the first argument is a reading, it
// has a '='): Experiment II's, tasks/experiment2.task of the data rampart installs (or of data/ in
// the source tree).
#include <cstdio>
#include <sstream>
#include <string>

#include "rampart/common/error.hpp"
#include "rampart/synth/synthesis.hpp"
#include "rampart/task/task.hpp"

namespace {

rampart::synth::Assignment ParseReading(const std::string& text) {
  rampart::synth::Assignment a;
  std::istringstream in(text);
  for (std::string pair; std::getline(in, pair, ',');) {
    const auto eq = pair.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("expected NAME=VALUE, got " + pair);
    a[pair.substr(0, eq)] = std::stoll(pair.substr(eq + 1));
  }
  return a;
}

std::string Show(const rampart::synth::Assignment& a) {
  std::string s;
  for (const auto& [name, value] : a)
    s += (s.empty() ? "" : " ") + name + "=" + std::to_string(value);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  namespace synth = rampart::synth;
  // the first reading's index in argv: 1 without a TASK
  const int first = argc > 1 && std::string(argv[1]).find('=') == std::string::npos ? 2 : 1;
  if (argc <= first) {
    std::fprintf(stderr, "usage: %s [TASK] READING...\n", argv[0]);
    return 2;
  }
  const std::string path =
      first == 2 ? argv[1] : std::string(RAMPART_EXAMPLES_DATA_DIR) + "/tasks/experiment2.task";
  try {
    const rampart::task::CompiledTask task = rampart::task::LoadTask(path);
    synth::SynthesisOptions options;
    options.semantics = synth::InitSemantics::kRobotics;
    const synth::SynthesisResult result = synth::Synthesize(task.spec, options);
    if (!result.realizable) {
      std::printf("unrealizable: %s\n", synth::Explain(task.spec, options).text.c_str());
      return 1;
    }
    std::printf("realizable: %zu states\n", result.strategy->states.size());

    synth::StrategyStepper stepper(task.spec, *result.strategy);
    for (int i = first; i < argc; ++i) {
      const synth::Assignment reading = ParseReading(argv[i]);
      const auto outputs = i == first ? stepper.Start(reading) : stepper.Step(reading);
      if (!outputs) {
        std::printf("step %d: %s violates the environment assumptions\n", i - first,
                    Show(reading).c_str());
        return 1;
      }
      std::printf("step %d: %s -> state %d: %s\n", i - first, Show(reading).c_str(),
                  stepper.current(), Show(*outputs).c_str());
    }
  } catch (const rampart::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
