// rampart task compile|synth TASK: the structured-English task language (paper §III-C).
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/synth/check.hpp"
#include "rampart/synth/export.hpp"
#include "rampart/synth/synthesis.hpp"
#include "rampart/task/task.hpp"

namespace rampart::cli {

namespace {

struct TaskArgs {
  std::string task;
  std::string library;
  std::string slugsin_out, structured_out;
  std::string controller_out;
  std::string semantics = "robotics";
  bool explain = false;
  bool check = false;
};

task::CompiledTask Compile(const TaskArgs& a) {
  const std::string text = ReadFileToString(a.task);
  task::CompileOptions options;
  if (!a.library.empty()) {
    const library::DesignLibrary lib = library::DesignLibrary::Load(a.library);
    options.impossible_actions = lib.ImpossibleActions(task::DeclaredActions(text, a.task));
  }
  return task::CompileTask(text, a.task, options);
}

void RequireExtension(const std::string& path, std::initializer_list<const char*> allowed) {
  if (path.empty()) return;
  const std::string ext = LowerExtension(path);
  std::string list;
  for (const char* e : allowed) {
    if (ext == e) return;
    list += fmt::format("{}.{}", list.empty() ? "" : ", ", e);
  }
  RAMPART_THROW(SourceLocation{path}, "unknown output format '.{}': expected {}", ext, list);
}

void PrintSummary(const task::CompiledTask& t) {
  using task::PropositionKind;
  for (const PropositionKind k : {PropositionKind::kSensor, PropositionKind::kAction,
                                  PropositionKind::kMemory, PropositionKind::kRegion}) {
    const auto names = t.Names(k);
    if (names.empty()) continue;
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    std::printf("%-8s %s\n",
                fmt::format("{}:", k == PropositionKind::kMemory
                                       ? "memory"
                                       : std::string(task::PropositionKindName(k)) + "s")
                    .c_str(),
                list.c_str());
  }
  for (const auto& a : t.forbidden_actions) {
    std::printf("forbidden: %s (no behaviour of the library has its properties)\n", a.c_str());
  }
  std::string sections;
  for (const auto s :
       {synth::Section::kEnvInit, synth::Section::kSysInit, synth::Section::kEnvTrans,
        synth::Section::kSysTrans, synth::Section::kEnvLiveness, synth::Section::kSysLiveness}) {
    sections += fmt::format("{}{} {}", sections.empty() ? "" : ", ", synth::SectionName(s),
                            t.spec.section(s).size());
  }
  std::printf("formulas: %s\n", sections.c_str());
}

int RunCompile(const TaskArgs& a) {
  RequireExtension(a.slugsin_out, {"slugsin"});
  RequireExtension(a.structured_out, {"structuredslugs", "slugs"});
  const task::CompiledTask t = Compile(a);
  std::printf("compiled %s\n", a.task.c_str());
  PrintSummary(t);
  if (!a.slugsin_out.empty()) WriteFileAtomically(a.slugsin_out, task::ToSlugsin(t.spec));
  if (!a.structured_out.empty())
    WriteFileAtomically(a.structured_out, task::ToStructuredSlugs(t.spec));
  return 0;
}

int RunSynth(const TaskArgs& a) {
  RequireExtension(a.controller_out, {"json", "aut", "dot", "gv"});
  const task::CompiledTask t = Compile(a);
  synth::SynthesisOptions o;
  o.semantics =
      a.semantics == "standard" ? synth::InitSemantics::kStandard : synth::InitSemantics::kRobotics;
  const synth::SynthesisResult r = synth::Synthesize(t.spec, o);
  std::printf("%s\n", r.realizable ? "realizable" : "unrealizable");
  for (const auto& f : t.forbidden_actions) {
    std::printf("forbidden: %s (no behaviour of the library has its properties)\n", f.c_str());
  }
  std::fflush(stdout);
  if (r.realizable && r.strategy) {
    if (a.check) {
      const synth::CheckReport rep = synth::CheckStrategy(t.spec, *r.strategy, o.semantics);
      if (!rep.ok())
        throw InternalError("the controller failed its independent check:\n" + rep.ToString());
      std::printf("checked: the controller satisfies the specification\n");
    }
    std::printf("controller: %zu states\n", r.strategy->states.size());
    if (!a.controller_out.empty()) {
      synth::WriteStrategy(a.controller_out, *r.strategy, t.spec);
      std::printf("wrote %s\n", a.controller_out.c_str());
    }
  } else if (!r.realizable) {
    if (!a.controller_out.empty()) spdlog::info("unrealizable: no controller written");
    if (a.explain) std::printf("%s", synth::Explain(t.spec, o).text.c_str());
  }
  return 0;
}

}  // namespace

void AddTaskCommands(CLI::App& app, Action* action) {
  CLI::App* task = app.add_subcommand(
      "task", "Structured-English tasks (paper §III-C): compile to GR(1), synthesize controllers");
  task->require_subcommand(1);

  auto c = std::make_shared<TaskArgs>();
  CLI::App* compile =
      task->add_subcommand("compile", "Compile a task to a GR(1) specification and summarize it");
  compile->add_option("task", c->task, "The task file (docs/task-language.md)")->required();
  compile->add_option("--library", c->library,
                      "Design library: actions no behaviour can satisfy become 'always not'");
  compile->add_option("--slugsin", c->slugsin_out, "Write the specification in slugs' .slugsin");
  compile->add_option("--structuredslugs", c->structured_out,
                      "Write the specification in slugs' .structuredslugs");
  compile->callback([c, action] { *action = [c] { return RunCompile(*c); }; });

  auto s = std::make_shared<TaskArgs>();
  CLI::App* synth = task->add_subcommand(
      "synth",
      "Compile a task and synthesize its controller. The first line of the output is "
      "'realizable' or 'unrealizable' (exit 0 for both, 2 for bad input)");
  synth->add_option("task", s->task, "The task file")->required();
  synth->add_option("--library", s->library,
                    "Design library: actions no behaviour can satisfy become 'always not'");
  synth->add_option("--controller,-o", s->controller_out,
                    "Write the controller (.json slugs JSON, .aut LTLMoP, .dot Graphviz)");
  synth
      ->add_option("--semantics", s->semantics,
                   "Initial-state semantics: 'robotics' (LTLMoP, the default) or 'standard'")
      ->check(CLI::IsMember({"standard", "robotics"}));
  synth->add_flag("--explain", s->explain, "Unrealizable: explain which guarantees conflict");
  synth->add_flag("--check", s->check, "Verify the controller with the independent checker");
  synth->callback([s, action] { *action = [s] { return RunSynth(*s); }; });
}

}  // namespace rampart::cli
