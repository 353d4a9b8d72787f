// rampart library check, rampart structures list|design (paper §III-B, §III-C).
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/library/builder.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/library/structure.hpp"

namespace rampart::cli {

namespace {

struct LibraryArgs {
  std::string library;
};

int RunCheck(const LibraryArgs& a) {
  const library::DesignLibrary lib = a.library.empty() ? library::DesignLibrary::LoadShipped()
                                                       : library::DesignLibrary::Load(a.library);
  std::printf("%s", lib.Describe().c_str());
  const auto notes = lib.Check();
  for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
  std::printf("%s\n", notes.empty() ? "ok: consistent" : "ok: consistent, with notes");
  return 0;
}

struct StructuresArgs {
  std::vector<std::string> dirs;
  std::vector<std::string> templates;
  std::string library;
  double ledge = 0, gap = 0;
  int blocks = -1, wedges = -1;
  std::string template_out, structure_out;
  bool verify = false;
};

library::PieceGeometry Geometry(const StructuresArgs& a) {
  if (a.library.empty()) return library::DesignLibrary::LoadShipped().pieces();
  return library::DesignLibrary::Load(a.library).pieces();
}

int RunList(const StructuresArgs& a) {
  const auto templates =
      a.templates.empty() ? characterize::LoadShippedTemplates()
                          : characterize::LoadTemplates({a.templates.begin(), a.templates.end()});
  std::vector<std::filesystem::path> dirs(a.dirs.begin(), a.dirs.end());
  if (dirs.empty()) dirs.push_back(library::StructureLibrary::ShippedDir());
  const library::StructureLibrary lib =
      library::StructureLibrary::Load(dirs, templates, Geometry(a));
  std::printf("%-12s %-7s %-10s %9s %7s %7s %9s %9s %8s\n", "name", "kind", "template", "target_m",
              "blocks", "wedges", "length_m", "height_m", "mass_kg");
  for (const auto& s : lib.structures()) {
    const auto b = s.Bill();
    std::printf("%-12s %-7s %-10s %9.3f %7d %7d %9.3f %9.3f %8.3f\n", s.name.c_str(),
                library::StructureKindName(s.kind), s.feature.name.c_str(), s.target_m, b.blocks,
                b.wedges, s.length_m, s.height_m, b.mass_kg);
  }
  return 0;
}

int RunDesign(const StructuresArgs& a) {
  RAMPART_THROW_IF((a.ledge != 0) == (a.gap != 0), SourceLocation{"--ledge/--gap"},
                   "give exactly one of --ledge HEIGHT_M or --gap WIDTH_M (a positive number)");
  for (const std::string& out : {a.template_out, a.structure_out}) {
    if (out.empty()) continue;
    const std::string ext = LowerExtension(out);
    RAMPART_THROW_IF(ext != "yaml" && ext != "yml", SourceLocation{out},
                     "unknown output format '.{}': expected .yaml", ext);
  }
  library::Materials m;
  m.blocks = a.blocks;
  m.wedges = a.wedges;
  m.geometry = Geometry(a);
  const library::Structure s =
      a.gap != 0 ? library::DesignBridge(a.gap, m) : library::DesignRamp(a.ledge, m);
  std::printf("%s", s.Describe().c_str());
  if (a.verify) {
    const library::BuildReport r = library::BuildWithIdealBuilder(s, m);
    std::printf("ideal builder: %s, %zu pieces placed in %d controller steps (%d states)\n",
                r.ok() ? "built" : "FAILED", r.placed.size(), r.controller_steps,
                r.strategy_states);
    for (const auto& p : r.problems) std::printf("  problem: %s\n", p.c_str());
    if (!r.ok()) throw InternalError("the generated assembly plan failed on the ideal builder");
  }
  if (!a.template_out.empty())
    WriteFileAtomically(a.template_out, library::TemplateToYaml(s.feature));
  if (!a.structure_out.empty()) WriteFileAtomically(a.structure_out, library::StructureToYaml(s));
  return 0;
}

}  // namespace

void AddLibraryCommands(CLI::App& app, Action* action) {
  auto la = std::make_shared<LibraryArgs>();
  CLI::App* lib = app.add_subcommand("library", "The robot design library (paper §III-C)");
  lib->require_subcommand(1);
  CLI::App* check = lib->add_subcommand(
      "check", "Load a design library, report what it contains and any inconsistency");
  check->add_option("library", la->library, "The library file (default: the shipped smores-ep)");
  check->callback([la, action] { *action = [la] { return RunCheck(*la); }; });

  auto sa = std::make_shared<StructuresArgs>();
  CLI::App* st = app.add_subcommand("structures", "The structure library (paper §III-C)");
  st->require_subcommand(1);
  CLI::App* list = st->add_subcommand("list", "List the structures of the structure library");
  list->add_option("--dir", sa->dirs, "Structure files or directories (default: the shipped ones)");
  list->add_option("--templates", sa->templates,
                   "Template files or directories (default: the shipped ones)");
  list->add_option("--library", sa->library, "Design library giving the pieces' shape");
  list->callback([sa, action] { *action = [sa] { return RunList(*sa); }; });

  auto da = std::make_shared<StructuresArgs>();
  CLI::App* design = st->add_subcommand(
      "design",
      "Generate a ramp (--ledge H) or a bridge (--gap W): geometry, bill of materials, template, "
      "assembly plan and placement; refuses what the materials or the physics forbid (exit 2)");
  design->add_option("--ledge", da->ledge, "Ledge height to climb, metres");
  design->add_option("--gap", da->gap, "Gap width to cross, metres");
  design->add_option("--blocks", da->blocks, "Blocks available (default: unlimited)");
  design->add_option("--wedges", da->wedges, "Wedges available (default: unlimited)");
  design->add_option("--library", da->library, "Design library giving the pieces' shape");
  design->add_option("--template-out", da->template_out, "Write the feature template (.yaml)");
  design->add_option("--structure-out", da->structure_out, "Write the structure file (.yaml)");
  design->add_flag("--verify", da->verify,
                   "Synthesize the assembly plan and run it on the ideal builder");
  design->callback([da, action] { *action = [da] { return RunDesign(*da); }; });
}

}  // namespace rampart::cli
