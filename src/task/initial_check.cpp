// The task compiler's contradiction check: see initial_check.hpp.
#include "initial_check.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_set>
#include <utility>

namespace rampart::task::detail {

using synth::Formula;

InitialStateCheck::InitialStateCheck(std::size_t num_variables, std::int64_t budget)
    : value_(num_variables, -1), budget_(budget) {}

void InitialStateCheck::Step() {
  if (++steps_ > budget_) throw CheckBudgetExhausted{blame_};
}

// Three-valued evaluation over the partial assignment value_, short-circuiting where the first
// operand decides.
int InitialStateCheck::Eval(const Formula& f) {
  Step();
  switch (f.kind()) {
    case Formula::Kind::kTrue:
      return 1;
    case Formula::Kind::kFalse:
      return 0;
    case Formula::Kind::kVar:
      return value_[static_cast<std::size_t>(f.var())];
    case Formula::Kind::kNot: {
      const int a = Eval(f.lhs());
      return a < 0 ? -1 : 1 - a;
    }
    case Formula::Kind::kCompare:
      return -1;
    default:
      break;
  }
  const int a = Eval(f.lhs());
  switch (f.kind()) {
    case Formula::Kind::kAnd:
      if (a == 0) return 0;
      break;
    case Formula::Kind::kOr:
      if (a == 1) return 1;
      break;
    case Formula::Kind::kImplies:
      if (a == 0) return 1;
      break;
    default:
      break;
  }
  const int b = Eval(f.rhs());
  switch (f.kind()) {
    case Formula::Kind::kAnd:
      return (a == 0 || b == 0) ? 0 : (a == 1 && b == 1) ? 1 : -1;
    case Formula::Kind::kOr:
      return (a == 1 || b == 1) ? 1 : (a == 0 && b == 0) ? 0 : -1;
    case Formula::Kind::kImplies:
      return (a == 0 || b == 1) ? 1 : (a == 1 && b == 0) ? 0 : -1;
    case Formula::Kind::kXor:
      return (a < 0 || b < 0) ? -1 : (a != b);
    case Formula::Kind::kIff:
      return (a < 0 || b < 0) ? -1 : (a == b);
    default:
      return -1;
  }
}

int InitialStateCheck::Eval(const Conjunct& c) {
  if (!c.f) return ExactlyOne(*c.exactly_one);
  const int r = Eval(*c.f);
  return r < 0 ? r : (c.negated ? 1 - r : r);
}

int InitialStateCheck::ExactlyOne(const std::vector<int>& vars) {
  int ones = 0;
  bool unknown = false;
  for (int v : vars) {
    Step();
    const int x = value_[static_cast<std::size_t>(v)];
    if (x == 1 && ++ones > 1) return 0;
    if (x < 0) unknown = true;
  }
  return unknown ? -1 : ones;
}

// Backtracking over vars[i…] (each 0, then 1) until every conjunct of the group is true.
bool InitialStateCheck::Search(const std::vector<const Conjunct*>& group,
                               const std::vector<int>& vars, std::size_t i) {
  bool all = true;
  for (const Conjunct* c : group) {
    const int r = Eval(*c);
    if (r == 0) return false;
    if (r < 0) all = false;
  }
  if (all) return true;
  if (i == vars.size()) return true;  // unknown only through comparisons: assume satisfiable
  const auto v = static_cast<std::size_t>(vars[i]);
  for (int b : {0, 1}) {
    value_[v] = b;
    if (Search(group, vars, i + 1)) return true;
  }
  value_[v] = -1;
  return false;
}

bool InitialStateCheck::Satisfiable(const std::vector<const Constraint*>& constraints) {
  std::fill(value_.begin(), value_.end(), -1);

  // 1. split into conjuncts; literals fix their variable
  std::vector<Conjunct> conjuncts;
  std::vector<std::pair<const Formula*, bool>> stack;
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    blame_ = k;
    if (!constraints[k]->exactly_one.empty()) {
      conjuncts.push_back({nullptr, &constraints[k]->exactly_one, false, k, {}});
      continue;
    }
    stack.assign(1, {constraints[k]->formula, false});
    while (!stack.empty()) {
      const auto [f, neg] = stack.back();
      stack.pop_back();
      Step();
      const Formula::Kind kind = f->kind();
      if (kind == Formula::Kind::kNot) {
        stack.push_back({&f->lhs(), !neg});
      } else if ((kind == Formula::Kind::kAnd && !neg) || (kind == Formula::Kind::kOr && neg)) {
        stack.push_back({&f->rhs(), neg});
        stack.push_back({&f->lhs(), neg});
      } else if (kind == Formula::Kind::kImplies && neg) {
        stack.push_back({&f->rhs(), true});
        stack.push_back({&f->lhs(), false});
      } else if (kind == Formula::Kind::kTrue || kind == Formula::Kind::kFalse) {
        if ((kind == Formula::Kind::kTrue) == neg) return false;
      } else if (kind == Formula::Kind::kVar) {
        int& v = value_[static_cast<std::size_t>(f->var())];
        const int want = neg ? 0 : 1;
        if (v == 1 - want) return false;
        v = want;
      } else {
        conjuncts.push_back({f, nullptr, neg, k, {}});
      }
    }
  }

  // 2. conjuncts the literals decide; the unknown variables of the others
  std::vector<Conjunct*> open;
  for (Conjunct& c : conjuncts) {
    blame_ = c.from;
    const int r = Eval(c);
    if (r == 0) return false;
    if (r == 1) continue;
    if (!c.f) {
      for (int v : *c.exactly_one) {
        Step();
        if (value_[static_cast<std::size_t>(v)] < 0) c.vars.push_back(v);
      }
      open.push_back(&c);
      continue;
    }
    std::unordered_set<const Formula::Node*> seen;
    std::unordered_set<int> vars;
    std::vector<const Formula*> walk{c.f};
    while (!walk.empty()) {
      const Formula* f = walk.back();
      walk.pop_back();
      if (!seen.insert(f->id()).second) continue;
      Step();
      switch (f->kind()) {
        case Formula::Kind::kVar:
          if (value_[static_cast<std::size_t>(f->var())] < 0 && vars.insert(f->var()).second)
            c.vars.push_back(f->var());
          break;
        case Formula::Kind::kTrue:
        case Formula::Kind::kFalse:
        case Formula::Kind::kCompare:
          break;
        case Formula::Kind::kNot:
          walk.push_back(&f->lhs());
          break;
        default:
          walk.push_back(&f->rhs());
          walk.push_back(&f->lhs());
          break;
      }
    }
    open.push_back(&c);
  }

  // 3. groups of conjuncts linked by shared variables (union-find over the variables)
  std::vector<int> parent(value_.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      auto& p = parent[static_cast<std::size_t>(x)];
      p = parent[static_cast<std::size_t>(p)];
      x = p;
    }
    return x;
  };
  for (const Conjunct* c : open) {
    for (std::size_t j = 1; j < c->vars.size(); ++j)
      parent[static_cast<std::size_t>(find(c->vars[j]))] = find(c->vars[0]);
  }
  std::vector<std::vector<const Conjunct*>> groups;
  std::vector<int> group_of(value_.size(), -1);
  for (const Conjunct* c : open) {
    if (c->vars.empty()) continue;  // unknown only through comparisons: assume satisfiable
    int& g = group_of[static_cast<std::size_t>(find(c->vars[0]))];
    if (g < 0) {
      g = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(g)].push_back(c);
  }

  // 4. search each group: the variables of its smallest conjuncts first, so that they fail early
  for (std::vector<const Conjunct*>& group : groups) {
    blame_ = group.front()->from;
    std::vector<const Conjunct*> order = group;
    std::stable_sort(order.begin(), order.end(), [](const Conjunct* a, const Conjunct* b) {
      return a->vars.size() < b->vars.size();
    });
    std::vector<int> vars;
    std::unordered_set<int> listed;
    for (const Conjunct* c : order) {
      for (int v : c->vars) {
        if (listed.insert(v).second) vars.push_back(v);
      }
    }
    if (!Search(order, vars, 0)) return false;
  }
  return true;
}

}  // namespace rampart::task::detail
