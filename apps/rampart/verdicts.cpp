#include "verdicts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace rampart::cli {

namespace {

/** The rows, in the table's order: judgement, label. */
constexpr std::pair<const char*, const char*> kRows[] = {
    {"completed", "completed, confirmed"},
    {"confirmed_cannot", "cannot, confirmed"},
    {"false_cannot", "false cannot"},
    {"false_completed", "false completed"},
    {"expectation_wrong", "expect wrong"},
    {"cannot_unchecked", "cannot, unchecked"},
    {"failed", "no verdict"},
};

}  // namespace

std::string JudgementLabel(const std::string& judgement) {
  for (const auto& [k, label] : kRows)
    if (judgement == k) return label;
  return judgement;
}

void PrintJudgement(const RunOutput& out) {
  if (!out.has_expectation && out.judgement != "false_completed") return;
  const auto& v = out.log.verdict;
  std::string stated;
  if (v && v->expectation)
    stated = fmt::format(" (the world: {}: {})", v->expectation->feasible ? "complete" : "cannot",
                         v->expectation->reason);
  std::printf("against the world: %s%s\n", JudgementLabel(out.judgement).c_str(), stated.c_str());
}

void CountJudgements(BatchTable& t, const std::vector<std::string>& judgements,
                     const std::vector<char>& expected) {
  const bool any =
      std::any_of(expected.begin(), expected.end(), [](char e) { return e != 0; }) ||
      std::find(judgements.begin(), judgements.end(), "false_completed") != judgements.end();
  if (!any) return;
  for (const std::string& j : judgements) ++t.judgements[j.empty() ? "failed" : j];
}

std::string FormatJudgements(const BatchTable& t) {
  if (t.judgements.empty()) return "";
  std::string s = "against the world\n";
  for (const auto& [k, label] : kRows) {
    const auto it = t.judgements.find(k);
    const int n = it == t.judgements.end() ? 0 : it->second;
    // the false verdicts always have their rows; the others when they occur
    const bool always = std::string(k) == "false_cannot" || std::string(k) == "false_completed";
    if (n == 0 && !always) continue;
    s += fmt::format("{:<20} {:>6} {:>6.1f}%\n", label, n, 100.0 * n / std::max(1, t.runs));
  }
  return s;
}

}  // namespace rampart::cli
