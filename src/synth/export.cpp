#include "rampart/synth/export.hpp"

#include <fmt/format.h>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/text.hpp"

namespace rampart::synth {

std::string ToJson(const Strategy& s) {
  std::string out = "{\"version\": 0,\n \"slugs\": \"0.0.1\",\n\n \"variables\": [";
  for (std::size_t b = 0; b < s.bits.size(); ++b)
    out += (b ? ", " : "") + QuoteJson(s.bits[b].name);
  out += "],\n\n \"nodes\": {\n";
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    const StrategyState& st = s.states[i];
    out += fmt::format("\"{}\": {{\n\t\"rank\": {},\n\t\"state\": [", i, st.goal);
    for (std::size_t b = 0; b < st.values.size(); ++b)
      out += fmt::format("{}{}", b ? ", " : "", st.values[b] ? 1 : 0);
    out += "],\n";
    if (s.kind == Strategy::Kind::kEnvironment) {
      out += fmt::format("\t\"env_goal\": {},\n\t\"env_rank\": {},\n\t\"system_stuck\": {},\n",
                         st.env_goal, st.rank, st.system_stuck ? "true" : "false");
    }
    if (st.initial) out += "\t\"initial\": true,\n";
    out += "\t\"trans\": [";
    for (std::size_t k = 0; k < st.successors.size(); ++k)
      out += fmt::format("{}{}", k ? ", " : "", st.successors[k]);
    out += "]\n}";
    if (i + 1 < s.states.size()) out += ",";
    out += "\n\n";
  }
  out += "}}\n";
  return out;
}

std::string ToAut(const Strategy& s) {
  std::string out;
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    const StrategyState& st = s.states[i];
    out += fmt::format("State {} with rank {} -> <", i, st.goal);
    for (std::size_t b = 0; b < s.bits.size(); ++b) {
      out += fmt::format("{}{}:{}", b ? ", " : "", s.bits[b].name, st.values[b] ? 1 : 0);
    }
    out += ">\n\tWith successors : ";
    for (std::size_t k = 0; k < st.successors.size(); ++k)
      out += fmt::format("{}{}", k ? ", " : "", st.successors[k]);
    out += "\n";
  }
  return out;
}

std::string ToDot(const Strategy& s, const Specification& spec) {
  std::string out =
      fmt::format("digraph {} {{\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n",
                  s.kind == Strategy::Kind::kSystem ? "strategy" : "counterstrategy");
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    const StrategyState& st = s.states[i];
    std::string label = s.Describe(spec, static_cast<int>(i));
    std::string esc;
    for (char c : label) {
      if (c == '"' || c == '\\') esc += '\\';
      esc += c;
    }
    const std::string memory =
        s.kind == Strategy::Kind::kSystem
            ? fmt::format("goal {}", st.goal)
            : fmt::format("blocks goal {}, env goal {}{}", st.goal, st.env_goal,
                          st.system_stuck ? ", system stuck" : "");
    out += fmt::format("  s{} [label=\"{}: {}\\n{}\"{}];\n", i, i, memory, esc,
                       st.initial ? ", peripheries=2" : "");
  }
  for (std::size_t i = 0; i < s.states.size(); ++i) {
    for (int t : s.states[i].successors) out += fmt::format("  s{} -> s{};\n", i, t);
  }
  out += "}\n";
  return out;
}

void WriteStrategy(const std::filesystem::path& path, const Strategy& s,
                   const Specification& spec) {
  const std::string ext = LowerExtension(path);
  std::string text;
  if (ext == "json") {
    text = ToJson(s);
  } else if (ext == "aut") {
    text = ToAut(s);
  } else if (ext == "dot" || ext == "gv") {
    text = ToDot(s, spec);
  } else {
    RAMPART_THROW(SourceLocation{path.string()},
                  "unknown strategy format '.{}': expected .json, .aut or .dot", ext);
  }
  WriteFileAtomically(path, text);
}

}  // namespace rampart::synth
