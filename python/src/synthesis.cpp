// rampart.synth, rampart.task.compile, rampart.task.synth (docs/python.md, "Synthesis"): what
// `rampart synth` and `rampart task compile|synth` do, with results as plain Python data (a
// strategy's states as a StrategyStates sequence, strategy.cpp).
#include "rampart/synth/synthesis.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/synth/check.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/task/task.hpp"
#include "strategy.hpp"

namespace rampart::python {

namespace {

const char* OwnerName(synth::Player p) {
  return p == synth::Player::kEnvironment ? "environment" : "system";
}

py::list Variables(const synth::Specification& spec) {
  py::list l;
  for (const synth::Variable& v : spec.variables()) {
    py::dict d;
    d["name"] = v.name;
    d["owner"] = OwnerName(v.owner);
    d["kind"] = v.kind == synth::Variable::Kind::kBoolean ? "boolean" : "integer";
    d["lo"] = v.lo;
    d["hi"] = v.hi;
    l.append(d);
  }
  return l;
}

/** A strategy: its kind, variables, initial states and truncation as plain data, and its states as
 * a StrategyStates sequence over the C++ strategy (strategy.cpp), each state's dict made when it
 * is read. */
py::dict StrategyToPython(synth::Strategy&& s,
                          const std::shared_ptr<const synth::Specification>& spec) {
  py::dict d;
  d["kind"] = s.kind == synth::Strategy::Kind::kEnvironment ? "environment" : "system";
  d["truncated"] = s.truncated;
  d["variables"] = Variables(*spec);
  d["initial"] = s.InitialStates();
  d["states"] = MakeStrategyStates(spec, std::make_shared<const synth::Strategy>(std::move(s)));
  return d;
}

synth::InitSemantics SemanticsArgument(const std::string& s) {
  RAMPART_THROW_IF(s != "standard" && s != "robotics", SourceLocation{"semantics"},
                   "expected 'standard' or 'robotics', got '{}'", s);
  return s == "robotics" ? synth::InitSemantics::kRobotics : synth::InitSemantics::kStandard;
}

struct SynthRequest {
  synth::SynthesisOptions options;
  bool explain = true;
  bool check = false;
  double explain_budget_s = 60;
};

/** Synthesis, the explanation, the checks (as `rampart synth`), the GIL released throughout, then
 * the result as a dict. */
py::dict SynthesizeToPython(const std::shared_ptr<const synth::Specification>& spec_ptr,
                            const SynthRequest& q, const std::string& semantics) {
  const synth::Specification& spec = *spec_ptr;
  synth::SynthesisResult r;
  std::optional<synth::Explanation> ex;
  {
    py::gil_scoped_release release;
    r = synth::Synthesize(spec, q.options);
    if (!r.realizable && q.explain) ex = synth::Explain(spec, q.options, q.explain_budget_s);
    if (q.check && r.strategy) {
      const synth::CheckReport c = synth::CheckStrategy(spec, *r.strategy, q.options.semantics);
      if (!c.ok())
        throw InternalError("the strategy failed its independent check:\n" + c.ToString());
    }
    if (q.check && r.counterstrategy) {
      const synth::CheckReport c =
          synth::CheckCounterStrategy(spec, *r.counterstrategy, q.options.semantics);
      if (!c.ok())
        throw InternalError("the counter-strategy failed its independent check:\n" + c.ToString());
    }
  }
  py::dict d;
  d["verdict"] = r.realizable ? "realizable" : "unrealizable";
  d["realizable"] = r.realizable;
  d["semantics"] = semantics;
  d["checked"] = q.check;
  d["strategy"] =
      r.strategy ? py::object(StrategyToPython(std::move(*r.strategy), spec_ptr)) : py::none();
  d["counterstrategy"] = r.counterstrategy
                             ? py::object(StrategyToPython(std::move(*r.counterstrategy), spec_ptr))
                             : py::none();
  d["explanation"] = ex ? py::object(py::str(ex->text)) : py::none();
  py::list core;
  if (ex) {
    for (const auto& c : ex->core) {
      const synth::Property& p = spec.section(c.section).at(static_cast<std::size_t>(c.index));
      py::dict cd;
      cd["section"] = synth::SectionName(c.section);
      cd["index"] = c.index;
      cd["text"] = p.text;
      cd["file"] = p.where.source.empty() ? py::none() : py::object(py::str(p.where.source));
      cd["line"] = p.where.line > 0 ? py::object(py::int_(p.where.line)) : py::none();
      core.append(cd);
    }
    d["minimal"] = ex->minimal;
  }
  d["core"] = core;
  py::dict stats;
  stats["seconds"] = r.stats.seconds;
  stats["outer_iterations"] = r.stats.outer_iterations;
  stats["terminated_early"] = r.stats.terminated_early;
  stats["bdd_vars"] = r.stats.bdd_vars;
  stats["peak_nodes"] = r.stats.peak_nodes;
  stats["cox_calls"] = r.stats.cox_calls;
  stats["trans_clusters"] = r.stats.trans_clusters;
  stats["input_bits"] = spec.NumBits(synth::Player::kEnvironment);
  stats["output_bits"] = spec.NumBits(synth::Player::kSystem);
  d["stats"] = stats;
  return d;
}

/** `rampart task compile`'s Compile: the library's impossible actions forbidden. */
task::CompiledTask CompileTask(const std::filesystem::path& path, const py::handle& library) {
  std::optional<std::filesystem::path> lib;
  if (!library.is_none()) lib = PathArgument(library, "library");
  py::gil_scoped_release release;
  const std::string text = ReadFileToString(path);
  task::CompileOptions options;
  if (lib) {
    const library::DesignLibrary l = library::DesignLibrary::Load(*lib);
    options.impossible_actions = l.ImpossibleActions(task::DeclaredActions(text, path.string()));
  }
  return task::CompileTask(text, path.string(), options);
}

py::dict TaskToPython(const task::CompiledTask& t) {
  py::dict d;
  d["source"] = t.source;
  py::list props;
  for (const task::Proposition& p : t.propositions) {
    py::dict pd;
    pd["name"] = p.name;
    pd["kind"] = task::PropositionKindName(p.kind);
    pd["line"] = p.where.line > 0 ? py::object(py::int_(p.where.line)) : py::none();
    props.append(pd);
  }
  d["propositions"] = props;
  d["sensors"] = t.Names(task::PropositionKind::kSensor);
  d["actions"] = t.Names(task::PropositionKind::kAction);
  d["memory"] = t.Names(task::PropositionKind::kMemory);
  d["regions"] = t.Names(task::PropositionKind::kRegion);
  d["groups"] = t.groups;
  d["forbidden_actions"] = t.forbidden_actions;
  py::dict formulas;
  for (const auto s :
       {synth::Section::kEnvInit, synth::Section::kSysInit, synth::Section::kEnvTrans,
        synth::Section::kSysTrans, synth::Section::kEnvLiveness, synth::Section::kSysLiveness}) {
    formulas[synth::SectionName(s)] = t.spec.section(s).size();
  }
  d["formulas"] = formulas;
  d["variables"] = Variables(t.spec);
  d["structuredslugs"] = task::ToStructuredSlugs(t.spec);
  try {
    d["slugsin"] = task::ToSlugsin(t.spec);
  } catch (const InputError&) {
    d["slugsin"] = py::none();  // .slugsin has Boolean variables only
  }
  return d;
}

}  // namespace

void AddSynthesis(py::module_& m) {
  AddStrategyTypes(m);
  m.def(
      "synth",
      [](const py::handle& spec_path, const std::string& semantics, bool counterstrategy,
         bool explain, bool check, double explain_budget) {
        const auto path = PathArgument(spec_path, "spec");
        RequireFinitePositive(explain_budget, "explain_budget");
        SynthRequest q;
        q.options.semantics = SemanticsArgument(semantics);
        q.options.extract_strategy = true;
        q.options.extract_counterstrategy = counterstrategy || check;
        q.explain = explain;
        q.check = check;
        q.explain_budget_s = explain_budget;
        std::shared_ptr<const synth::Specification> spec;
        {
          py::gil_scoped_release release;
          spec = std::make_shared<const synth::Specification>(synth::LoadSpecification(path));
        }
        return SynthesizeToPython(spec, q, semantics);
      },
      py::arg("spec"), py::kw_only(), py::arg("semantics") = "standard",
      py::arg("counterstrategy") = false, py::arg("explain") = true, py::arg("check") = false,
      py::arg("explain_budget") = 60.0,
      R"doc(
GR(1) synthesis of a slugs specification (.slugsin or .structuredslugs), as `rampart synth`.

Returns {'verdict': 'realizable'|'unrealizable', 'realizable', 'strategy' (dict or None),
'counterstrategy' (dict or None; with counterstrategy=True), 'explanation' (text or None: when
unrealizable and explain), 'core' (the conflicting guarantees), 'stats', ...}. A strategy is
{'kind', 'variables', 'initial', 'states', 'truncated'}, its 'states' a read-only sequence
(StrategyStates: len, [i], slices, iteration) of dicts {'id', 'initial', 'values': {name: value},
'goal', 'successors'}, each made as it is read (list(states) for a list). check=True verifies the strategy (or counter-strategy) with the
independent explicit-state checker (InternalError if it fails).
)doc");

  py::module_ t = m.def_submodule("task", "Structured-English tasks (paper §III-C)");
  t.def(
      "compile",
      [](const py::handle& task_path, const py::handle& library) {
        return TaskToPython(CompileTask(PathArgument(task_path, "task"), library));
      },
      py::arg("task"), py::kw_only(), py::arg("library") = py::none(),
      "Compiles a task file to GR(1), as `rampart task compile`: {'propositions', 'sensors', "
      "'actions', 'memory', 'regions', 'forbidden_actions', 'formulas' (per section), "
      "'variables', 'slugsin', 'structuredslugs', ...}. With a design library, actions no "
      "behaviour can satisfy are forbidden.");
  t.def(
      "synth",
      [](const py::handle& task_path, const py::handle& library, const std::string& semantics,
         bool explain, bool check, double explain_budget) {
        RequireFinitePositive(explain_budget, "explain_budget");
        task::CompiledTask ct = CompileTask(PathArgument(task_path, "task"), library);
        SynthRequest q;
        q.options.semantics = SemanticsArgument(semantics);
        q.explain = explain;
        q.check = check;
        q.explain_budget_s = explain_budget;
        py::dict d = SynthesizeToPython(
            std::make_shared<const synth::Specification>(std::move(ct.spec)), q, semantics);
        d["forbidden_actions"] = ct.forbidden_actions;
        return d;
      },
      py::arg("task"), py::kw_only(), py::arg("library") = py::none(),
      py::arg("semantics") = "robotics", py::arg("explain") = true, py::arg("check") = false,
      py::arg("explain_budget") = 60.0,
      "Compiles a task and synthesizes its controller, as `rampart task synth` (robotics "
      "semantics by default); the result as synth()'s, plus 'forbidden_actions'");
}

}  // namespace rampart::python
