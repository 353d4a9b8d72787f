// The task language's names: proposition kinds, a compiled task's lookups, and the nearest-word
// suggestion its errors give. See task.hpp.
#include <algorithm>
#include <cctype>

#include "rampart/task/task.hpp"

namespace rampart::task {

const char* PropositionKindName(PropositionKind kind) {
  switch (kind) {
    case PropositionKind::kSensor:
      return "sensor";
    case PropositionKind::kAction:
      return "action";
    case PropositionKind::kMemory:
      return "memory";
    case PropositionKind::kRegion:
      return "region";
  }
  return "?";
}

std::vector<std::string> CompiledTask::Names(PropositionKind kind) const {
  std::vector<std::string> out;
  for (const auto& p : propositions) {
    if (p.kind == kind) out.push_back(p.name);
  }
  return out;
}

const Proposition* CompiledTask::Find(const std::string& name) const {
  for (const auto& p : propositions) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int sub = prev[j - 1] + (std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                                             std::tolower(static_cast<unsigned char>(b[j - 1]))
                                         ? 0
                                         : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string Nearest(const std::string& word, const std::vector<std::string>& candidates) {
  const int limit = std::max(2, static_cast<int>(word.size()) / 3);
  std::string best;
  int best_d = limit + 1;
  for (const auto& c : candidates) {
    const int d = EditDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}
}  // namespace rampart::task
