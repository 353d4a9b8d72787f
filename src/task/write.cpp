// A GR(1) specification written back as slugs' .slugsin (prefix) or .structuredslugs (infix) text.
// See task.hpp.
#include <fmt/format.h>

#include <string>

#include "rampart/common/error.hpp"
#include "rampart/task/task.hpp"

namespace rampart::task {

using synth::Formula;
using synth::Player;
using synth::Section;

namespace {

std::string Prefix(const Formula& f, const synth::Specification& spec) {
  switch (f.kind()) {
    case Formula::Kind::kTrue:
      return "1";
    case Formula::Kind::kFalse:
      return "0";
    case Formula::Kind::kVar:
      return spec.variable(f.var()).name + (f.primed() ? "'" : "");
    case Formula::Kind::kNot:
      return "! " + Prefix(f.lhs(), spec);
    case Formula::Kind::kAnd:
      return "& " + Prefix(f.lhs(), spec) + " " + Prefix(f.rhs(), spec);
    case Formula::Kind::kOr:
      return "| " + Prefix(f.lhs(), spec) + " " + Prefix(f.rhs(), spec);
    case Formula::Kind::kXor:
      return "^ " + Prefix(f.lhs(), spec) + " " + Prefix(f.rhs(), spec);
    case Formula::Kind::kImplies:
      return "| ! " + Prefix(f.lhs(), spec) + " " + Prefix(f.rhs(), spec);
    case Formula::Kind::kIff:
      return "! ^ " + Prefix(f.lhs(), spec) + " " + Prefix(f.rhs(), spec);
    case Formula::Kind::kCompare:
      break;
  }
  throw InputError("the .slugsin format has no integer comparisons: write .structuredslugs");
}

constexpr Section kAllSections[] = {Section::kEnvInit,     Section::kSysInit,
                                    Section::kEnvTrans,    Section::kSysTrans,
                                    Section::kEnvLiveness, Section::kSysLiveness};

std::string Write(const synth::Specification& spec, bool prefix) {
  std::string out;
  for (const Player p : {Player::kEnvironment, Player::kSystem}) {
    out += p == Player::kEnvironment ? "[INPUT]\n" : "[OUTPUT]\n";
    for (const auto& v : spec.variables()) {
      if (v.owner != p) continue;
      if (prefix && v.kind != synth::Variable::Kind::kBoolean)
        throw InputError(fmt::format(
            "variable '{}' is an integer: the .slugsin format has Booleans only", v.name));
      out += v.kind == synth::Variable::Kind::kBoolean
                 ? v.name + "\n"
                 : fmt::format("{}: {}...{}\n", v.name, v.lo, v.hi);
    }
    out += "\n";
  }
  for (const Section s : kAllSections) {
    out += fmt::format("[{}]\n", synth::SectionName(s));
    for (const auto& prop : spec.section(s)) {
      out +=
          "# " + prop.text + (prop.where.line > 0 ? " (" + prop.where.ToString() + ")" : "") + "\n";
      out += (prefix ? Prefix(prop.formula, spec) : synth::ToString(prop.formula, spec)) + "\n";
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string ToSlugsin(const synth::Specification& spec) { return Write(spec, true); }
std::string ToStructuredSlugs(const synth::Specification& spec) { return Write(spec, false); }
}  // namespace rampart::task
