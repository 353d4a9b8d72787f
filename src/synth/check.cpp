// The explicit-state strategy checker: formula trees compiled to flat three-valued circuits,
// searches over input bits for coverage, SCC analysis for liveness. No BDDs here, on purpose.
#include "rampart/synth/check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <unordered_map>

namespace rampart::synth {

std::string CheckReport::ToString() const {
  std::string out;
  for (const auto& p : problems) out += "problem: " + p + "\n";
  for (const auto& n : notes) out += "note: " + n + "\n";
  return out;
}

namespace {

enum Tri : std::uint8_t { kF = 0, kT = 1, kU = 2 };

Tri Not3(Tri a) { return a == kU ? kU : (a == kT ? kF : kT); }
Tri And3(Tri a, Tri b) { return (a == kF || b == kF) ? kF : (a == kT && b == kT) ? kT : kU; }
Tri Or3(Tri a, Tri b) { return (a == kT || b == kT) ? kT : (a == kF && b == kF) ? kF : kU; }

struct Interval {
  std::int64_t lo = 0, hi = 0;
};

/** Valuations being checked: per encoding bit, current and next values (kU = not assigned yet). */
struct Val {
  std::vector<Tri> cur, next;
};

class Circuit {
 public:
  Circuit(const Specification& spec, const std::vector<EncodingBit>& bits) : spec_(spec) {
    int k = 0;
    for (const auto& v : spec.variables()) {
      first_bit_.push_back(k);
      k += v.NumBits();
    }
    (void)bits;
  }

  void AddRoot(const Formula& f) { roots_.push_back(Compile(f)); }
  void AddRangeLimits(Player owner, bool next) {
    for (std::size_t v = 0; v < spec_.variables().size(); ++v) {
      const Variable& var = spec_.variables()[v];
      if (var.owner == owner && var.kind == Variable::Kind::kInteger)
        limits_.push_back({static_cast<int>(v), next});
    }
  }

  Tri Eval(const Val& val) {
    bool_.resize(gates_.size());
    int_.resize(gates_.size());
    for (std::size_t g = 0; g < gates_.size(); ++g) {
      const Gate& x = gates_[g];
      switch (x.kind) {
        case K::kTrue:
          bool_[g] = kT;
          break;
        case K::kFalse:
          bool_[g] = kF;
          break;
        case K::kVar:
          bool_[g] = (x.primed ? val.next : val.cur)[static_cast<std::size_t>(x.bit)];
          break;
        case K::kNot:
          bool_[g] = Not3(bool_[static_cast<std::size_t>(x.a)]);
          break;
        case K::kAnd:
          bool_[g] =
              And3(bool_[static_cast<std::size_t>(x.a)], bool_[static_cast<std::size_t>(x.b)]);
          break;
        case K::kOr:
          bool_[g] =
              Or3(bool_[static_cast<std::size_t>(x.a)], bool_[static_cast<std::size_t>(x.b)]);
          break;
        case K::kImplies:
          bool_[g] =
              Or3(Not3(bool_[static_cast<std::size_t>(x.a)]), bool_[static_cast<std::size_t>(x.b)]);
          break;
        case K::kXor:
        case K::kIff: {
          const Tri a = bool_[static_cast<std::size_t>(x.a)],
                    b = bool_[static_cast<std::size_t>(x.b)];
          bool_[g] = (a == kU || b == kU) ? kU : ((a != b) == (x.kind == K::kXor) ? kT : kF);
          break;
        }
        case K::kConst:
          int_[g] = {x.value, x.value};
          break;
        case K::kIntVar:
          int_[g] = VarInterval(x.var, x.primed, val);
          break;
        case K::kAdd: {
          const Interval a = int_[static_cast<std::size_t>(x.a)],
                         b = int_[static_cast<std::size_t>(x.b)];
          int_[g] = {a.lo + b.lo, a.hi + b.hi};
          break;
        }
        case K::kCompare:
          bool_[g] = Compare(x.op, int_[static_cast<std::size_t>(x.a)],
                             int_[static_cast<std::size_t>(x.b)]);
          break;
      }
    }
    Tri r = kT;
    for (int root : roots_) {
      r = And3(r, bool_[static_cast<std::size_t>(root)]);
      if (r == kF) return kF;
    }
    for (const auto& [v, next] : limits_) {
      const Variable& var = spec_.variable(v);
      const Interval i = VarInterval(v, next, val);
      r = And3(r, i.hi <= var.hi ? kT : i.lo > var.hi ? kF : kU);
      if (r == kF) return kF;
    }
    return r;
  }

 private:
  enum class K {
    kTrue,
    kFalse,
    kVar,
    kNot,
    kAnd,
    kOr,
    kXor,
    kImplies,
    kIff,
    kCompare,
    kConst,
    kIntVar,
    kAdd
  };
  struct Gate {
    K kind;
    int a = -1, b = -1;
    int bit = 0, var = 0;
    bool primed = false;
    CompareOp op = CompareOp::kEq;
    std::int64_t value = 0;
  };

  static Tri Compare(CompareOp op, Interval a, Interval b) {
    switch (op) {
      case CompareOp::kLt:
        return a.hi < b.lo ? kT : a.lo >= b.hi ? kF : kU;
      case CompareOp::kLe:
        return a.hi <= b.lo ? kT : a.lo > b.hi ? kF : kU;
      case CompareOp::kGt:
        return Compare(CompareOp::kLt, b, a);
      case CompareOp::kGe:
        return Compare(CompareOp::kLe, b, a);
      case CompareOp::kEq:
        if (a.lo == a.hi && b.lo == b.hi) return a.lo == b.lo ? kT : kF;
        return (a.hi < b.lo || b.hi < a.lo) ? kF : kU;
      case CompareOp::kNe:
        return Not3(Compare(CompareOp::kEq, a, b));
    }
    return kU;
  }

  Interval VarInterval(int v, bool primed, const Val& val) const {
    const Variable& var = spec_.variable(v);
    const auto& src = primed ? val.next : val.cur;
    std::int64_t lo = 0, hi = 0;
    const int b0 = first_bit_[static_cast<std::size_t>(v)];
    for (int i = 0; i < var.NumBits(); ++i) {
      const Tri t = src[static_cast<std::size_t>(b0 + i)];
      if (t == kT) lo += std::int64_t{1} << i;
      if (t != kF) hi += std::int64_t{1} << i;
    }
    return {var.lo + lo, var.lo + hi};
  }

  int Push(Gate g) {
    gates_.push_back(g);
    return static_cast<int>(gates_.size()) - 1;
  }

  int Compile(const Formula& f) {
    const auto it = memo_.find(f.id());
    if (it != memo_.end()) return it->second;
    Gate g;
    switch (f.kind()) {
      case Formula::Kind::kTrue:
        g.kind = K::kTrue;
        break;
      case Formula::Kind::kFalse:
        g.kind = K::kFalse;
        break;
      case Formula::Kind::kVar:
        g.kind = K::kVar;
        g.bit = first_bit_[static_cast<std::size_t>(f.var())];
        g.primed = f.primed();
        break;
      case Formula::Kind::kNot:
        g.kind = K::kNot;
        g.a = Compile(f.lhs());
        break;
      case Formula::Kind::kCompare:
        g.kind = K::kCompare;
        g.op = f.compare_op();
        g.a = CompileInt(f.int_lhs());
        g.b = CompileInt(f.int_rhs());
        break;
      default:
        g.kind = f.kind() == Formula::Kind::kAnd       ? K::kAnd
                 : f.kind() == Formula::Kind::kOr      ? K::kOr
                 : f.kind() == Formula::Kind::kXor     ? K::kXor
                 : f.kind() == Formula::Kind::kImplies ? K::kImplies
                                                       : K::kIff;
        g.a = Compile(f.lhs());
        g.b = Compile(f.rhs());
        break;
    }
    const int id = Push(g);
    memo_.emplace(f.id(), id);
    return id;
  }

  int CompileInt(const IntExpr& e) {
    const auto it = memo_.find(e.id());
    if (it != memo_.end()) return it->second;
    Gate g;
    switch (e.kind()) {
      case IntExpr::Kind::kConst:
        g.kind = K::kConst;
        g.value = e.value();
        break;
      case IntExpr::Kind::kVar:
        g.kind = K::kIntVar;
        g.var = e.var();
        g.primed = e.primed();
        break;
      case IntExpr::Kind::kAdd:
        g.kind = K::kAdd;
        g.a = CompileInt(e.lhs());
        g.b = CompileInt(e.rhs());
        break;
    }
    const int id = Push(g);
    memo_.emplace(e.id(), id);
    return id;
  }

  const Specification& spec_;
  std::vector<int> first_bit_;
  std::vector<Gate> gates_;
  std::vector<int> roots_;
  std::vector<std::pair<int, bool>> limits_;
  std::unordered_map<const void*, int> memo_;
  std::vector<Tri> bool_;
  std::vector<Interval> int_;
};

/** The sections as circuits. */
struct Circuits {
  Circuit env_init, sys_init, env_trans, sys_trans, both_init;
  std::vector<Circuit> env_live, sys_live;

  Circuits(const Specification& spec, const std::vector<EncodingBit>& bits)
      : env_init(spec, bits),
        sys_init(spec, bits),
        env_trans(spec, bits),
        sys_trans(spec, bits),
        both_init(spec, bits) {
    for (const auto& p : spec.section(Section::kEnvInit)) {
      env_init.AddRoot(p.formula);
      both_init.AddRoot(p.formula);
    }
    for (const auto& p : spec.section(Section::kSysInit)) {
      sys_init.AddRoot(p.formula);
      both_init.AddRoot(p.formula);
    }
    for (const auto& p : spec.section(Section::kEnvTrans)) env_trans.AddRoot(p.formula);
    for (const auto& p : spec.section(Section::kSysTrans)) sys_trans.AddRoot(p.formula);
    env_init.AddRangeLimits(Player::kEnvironment, false);
    sys_init.AddRangeLimits(Player::kSystem, false);
    both_init.AddRangeLimits(Player::kEnvironment, false);
    both_init.AddRangeLimits(Player::kSystem, false);
    env_trans.AddRangeLimits(Player::kEnvironment, true);
    sys_trans.AddRangeLimits(Player::kSystem, true);
    for (const auto& p : spec.section(Section::kEnvLiveness)) {
      env_live.emplace_back(spec, bits);
      env_live.back().AddRoot(p.formula);
    }
    for (const auto& p : spec.section(Section::kSysLiveness)) {
      sys_live.emplace_back(spec, bits);
      sys_live.back().AddRoot(p.formula);
    }
    // empty liveness = []<>TRUE
    if (env_live.empty()) env_live.emplace_back(spec, bits);
    if (sys_live.empty()) sys_live.emplace_back(spec, bits);
  }
};

std::vector<Tri> ToTri(const std::vector<bool>& v) {
  std::vector<Tri> t(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) t[i] = v[i] ? kT : kF;
  return t;
}

/** Bits of @p owner (or all), variable by variable in declaration order, most significant bit first
 * (integer intervals narrow fastest that way). */
std::vector<int> SearchOrder(const std::vector<EncodingBit>& bits, std::optional<Player> owner) {
  std::vector<int> order;
  std::size_t b = 0;
  while (b < bits.size()) {
    std::size_t e = b;
    while (e < bits.size() && bits[e].variable == bits[b].variable) ++e;
    if (!owner || bits[b].owner == *owner) {
      for (std::size_t k = e; k > b; --k) order.push_back(static_cast<int>(k - 1));
    }
    b = e;
  }
  return order;
}

/**
 * Searches the assignments of @p order's bits in @p target (a part of @p val) for one that @p eval
 * accepts (kT) and no candidate matches. Candidates are state ids; @p cand_value gives a
 * candidate's value of a bit. Returns false and fills @p witness when it finds an uncovered allowed
 * assignment; sets *exhausted when the node budget ran out.
 */
struct CoverSearch {
  const std::vector<int>& order;
  std::vector<Tri>& target;
  Val& val;
  const std::function<Tri(const Val&)>& eval;
  const std::function<bool(int, int)>& cand_value;
  long budget;
  bool exhausted = false;

  bool Run(std::size_t level, const std::vector<int>& cands) {
    if (--budget < 0) {
      exhausted = true;
      return true;
    }
    const Tri e = eval(val);
    if (e == kF) return true;
    if (cands.empty() && e == kT) return false;
    if (level == order.size()) return !cands.empty() || e != kT;
    const int bit = order[level];
    std::vector<int> part[2];
    for (int c : cands) part[cand_value(c, bit) ? 1 : 0].push_back(c);
    for (int value = 0; value < 2; ++value) {
      target[static_cast<std::size_t>(bit)] = value ? kT : kF;
      if (!Run(level + 1, part[value])) return false;
      if (exhausted) break;
    }
    target[static_cast<std::size_t>(bit)] = kU;
    return true;
  }
};

/** Tarjan's strongly connected components, iteratively. @returns the component id per node. */
std::vector<int> Scc(const std::vector<std::vector<int>>& adj) {
  const int n = static_cast<int>(adj.size());
  std::vector<int> index(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0),
      comp(static_cast<std::size_t>(n), -1);
  std::vector<char> on(static_cast<std::size_t>(n), 0);
  std::vector<int> stack;
  std::vector<std::pair<int, std::size_t>> call;
  int counter = 0, ncomp = 0;
  for (int root = 0; root < n; ++root) {
    if (index[static_cast<std::size_t>(root)] >= 0) continue;
    call.push_back({root, 0});
    while (!call.empty()) {
      auto& [v, k] = call.back();
      const auto vs = static_cast<std::size_t>(v);
      if (k == 0) {
        index[vs] = low[vs] = counter++;
        stack.push_back(v);
        on[vs] = 1;
      }
      if (k < adj[vs].size()) {
        const int w = adj[vs][k++];
        const auto ws = static_cast<std::size_t>(w);
        if (index[ws] < 0) {
          call.push_back({w, 0});
        } else if (on[ws]) {
          low[vs] = std::min(low[vs], index[ws]);
        }
        continue;
      }
      if (low[vs] == index[vs]) {
        for (;;) {
          const int w = stack.back();
          stack.pop_back();
          on[static_cast<std::size_t>(w)] = 0;
          comp[static_cast<std::size_t>(w)] = ncomp;
          if (w == v) break;
        }
        ++ncomp;
      }
      const int done = v;
      call.pop_back();
      if (!call.empty()) {
        const auto ps = static_cast<std::size_t>(call.back().first);
        low[ps] = std::min(low[ps], low[static_cast<std::size_t>(done)]);
      }
    }
  }
  return comp;
}

constexpr long kSearchBudget = 20000000;

struct Checker {
  const Specification& spec;
  const Strategy& s;
  InitSemantics semantics;
  Circuits c;
  CheckReport report;
  std::vector<std::vector<Tri>> tri;  // per state, current values
  int reported = 0;

  Checker(const Specification& sp, const Strategy& st, InitSemantics sem)
      : spec(sp), s(st), semantics(sem), c(sp, st.bits) {}

  void Problem(std::string p) {
    if (reported++ < 20) report.problems.push_back(std::move(p));
  }
  std::string Name(int state) const {
    return fmt::format("state {} ({})", state, s.Describe(spec, state));
  }

  bool Shape() {
    const auto bits = EncodingBits(spec);
    if (bits.size() != s.bits.size()) {
      Problem(fmt::format("the strategy has {} bits, the specification {}", s.bits.size(),
                          bits.size()));
      return false;
    }
    for (std::size_t b = 0; b < bits.size(); ++b) {
      if (bits[b].name != s.bits[b].name) {
        Problem(fmt::format("bit {} is '{}' in the strategy but '{}' in the specification", b,
                            s.bits[b].name, bits[b].name));
        return false;
      }
    }
    for (std::size_t i = 0; i < s.states.size(); ++i) {
      if (s.states[i].values.size() != bits.size()) {
        Problem(fmt::format("state {} has {} values for {} bits", i, s.states[i].values.size(),
                            bits.size()));
        return false;
      }
      for (int t : s.states[i].successors) {
        if (t < 0 || t >= static_cast<int>(s.states.size())) {
          Problem(fmt::format("state {} has a successor {} that does not exist", i, t));
          return false;
        }
      }
      tri.push_back(ToTri(s.states[i].values));
    }
    if (s.InitialStates().empty() && !s.states.empty()) Problem("no initial state");
    return true;
  }

  Val Transition(int from, int to) const {
    return Val{tri[static_cast<std::size_t>(from)], tri[static_cast<std::size_t>(to)]};
  }
  Val Current(int st) const {
    return Val{tri[static_cast<std::size_t>(st)], std::vector<Tri>(s.bits.size(), kU)};
  }

  /** Every assignment of @p owner's bits in @p target allowed by @p eval has a candidate. */
  void Cover(std::optional<Player> owner, Val val, bool next, const std::vector<int>& cands,
             const std::function<Tri(const Val&)>& eval, const std::string& what) {
    const auto order = SearchOrder(s.bits, owner);
    auto& target = next ? val.next : val.cur;
    for (int b : order) target[static_cast<std::size_t>(b)] = kU;
    const std::function<bool(int, int)> value = [&](int cand, int bit) {
      return s.states[static_cast<std::size_t>(cand)].values[static_cast<std::size_t>(bit)];
    };
    CoverSearch search{order, target, val, eval, value, kSearchBudget};
    if (!search.Run(0, cands)) {
      std::string w;
      for (int b : order) {
        const Tri t = target[static_cast<std::size_t>(b)];
        w += fmt::format("{}{}={}", w.empty() ? "" : ", ", s.bits[static_cast<std::size_t>(b)].name,
                         t == kU   ? "any"
                         : t == kT ? "1"
                                   : "0");
      }
      Problem(fmt::format("{}: not covered: {}", what, w));
    } else if (search.exhausted) {
      report.notes.push_back(fmt::format("{}: coverage search budget exhausted", what));
    }
  }

  bool Holds(Circuit& circuit, const Val& v) { return circuit.Eval(v) == kT; }
};

}  // namespace

CheckReport CheckStrategy(const Specification& spec, const Strategy& strategy,
                          InitSemantics semantics) {
  Checker k(spec, strategy, semantics);
  if (strategy.kind != Strategy::Kind::kSystem) {
    k.Problem("not a system strategy");
    return k.report;
  }
  if (!k.Shape()) return k.report;
  const int n = static_cast<int>(strategy.states.size());
  const auto init = strategy.InitialStates();

  // 1. initial states
  for (int st : init) {
    if (!k.Holds(k.c.both_init, k.Current(st)))
      k.Problem(fmt::format("{} is initial but violates ENV_INIT or SYS_INIT", k.Name(st)));
  }
  if (!strategy.truncated) {
    const Val blank{std::vector<Tri>(strategy.bits.size(), kU),
                    std::vector<Tri>(strategy.bits.size(), kU)};
    if (semantics == InitSemantics::kStandard) {
      k.Cover(
          Player::kEnvironment, blank, false, init,
          [&](const Val& v) { return k.c.env_init.Eval(v); }, "initial inputs allowed by ENV_INIT");
    } else {
      k.Cover(
          std::nullopt, blank, false, init, [&](const Val& v) { return k.c.both_init.Eval(v); },
          "initial states allowed by ENV_INIT and SYS_INIT");
    }
  } else {
    k.report.notes.push_back("the strategy is truncated: coverage and liveness are not checked");
  }

  // 2. transitions, 3. every allowed next input answered
  for (int st = 0; st < n; ++st) {
    for (int t : strategy.states[static_cast<std::size_t>(st)].successors) {
      const Val v = k.Transition(st, t);
      if (!k.Holds(k.c.env_trans, v))
        k.Problem(fmt::format("{} -> state {}: the inputs violate ENV_TRANS", k.Name(st), t));
      if (!k.Holds(k.c.sys_trans, v))
        k.Problem(fmt::format("{} -> {}: violates SYS_TRANS", k.Name(st), k.Name(t)));
    }
    if (!strategy.truncated) {
      k.Cover(
          Player::kEnvironment, k.Current(st), true,
          strategy.states[static_cast<std::size_t>(st)].successors,
          [&](const Val& v) { return k.c.env_trans.Eval(v); },
          fmt::format("next inputs allowed by ENV_TRANS in {}", k.Name(st)));
    }
  }
  if (strategy.truncated) return k.report;

  // 4. liveness: for each system goal, no fair SCC without it
  std::vector<std::vector<char>> env_ok(static_cast<std::size_t>(n));
  std::vector<std::vector<std::vector<char>>> edge_env(static_cast<std::size_t>(n));
  for (int st = 0; st < n; ++st) {
    for (int t : strategy.states[static_cast<std::size_t>(st)].successors) {
      const Val v = k.Transition(st, t);
      std::vector<char> e;
      for (auto& a : k.c.env_live) e.push_back(k.Holds(a, v));
      edge_env[static_cast<std::size_t>(st)].push_back(std::move(e));
    }
  }
  for (std::size_t j = 0; j < k.c.sys_live.size(); ++j) {
    std::vector<std::vector<int>> adj(static_cast<std::size_t>(n));
    std::vector<std::vector<int>> edge_idx(static_cast<std::size_t>(n));
    for (int st = 0; st < n; ++st) {
      const auto& succ = strategy.states[static_cast<std::size_t>(st)].successors;
      for (std::size_t e = 0; e < succ.size(); ++e) {
        if (!k.Holds(k.c.sys_live[j], k.Transition(st, succ[e]))) {
          adj[static_cast<std::size_t>(st)].push_back(succ[e]);
          edge_idx[static_cast<std::size_t>(st)].push_back(static_cast<int>(e));
        }
      }
    }
    const auto comp = Scc(adj);
    int ncomp = 0;
    for (int c : comp) ncomp = std::max(ncomp, c + 1);
    std::vector<std::vector<char>> seen(static_cast<std::size_t>(ncomp),
                                        std::vector<char>(k.c.env_live.size(), 0));
    std::vector<char> has_edge(static_cast<std::size_t>(ncomp), 0);
    std::vector<int> witness(static_cast<std::size_t>(ncomp), -1);
    for (int st = 0; st < n; ++st) {
      for (std::size_t e = 0; e < adj[static_cast<std::size_t>(st)].size(); ++e) {
        const int t = adj[static_cast<std::size_t>(st)][e];
        if (comp[static_cast<std::size_t>(st)] != comp[static_cast<std::size_t>(t)]) continue;
        const auto c = static_cast<std::size_t>(comp[static_cast<std::size_t>(st)]);
        has_edge[c] = 1;
        witness[c] = st;
        const auto& ev =
            edge_env[static_cast<std::size_t>(st)]
                    [static_cast<std::size_t>(edge_idx[static_cast<std::size_t>(st)][e])];
        for (std::size_t i = 0; i < ev.size(); ++i) seen[c][i] = seen[c][i] || ev[i];
      }
    }
    for (int c = 0; c < ncomp; ++c) {
      const auto cs = static_cast<std::size_t>(c);
      if (!has_edge[cs]) continue;
      if (std::all_of(seen[cs].begin(), seen[cs].end(), [](char x) { return x != 0; })) {
        k.Problem(fmt::format(
            "a run through {} satisfies every environment goal infinitely often but system goal "
            "{} never",
            k.Name(witness[cs]), j));
      }
    }
  }
  return k.report;
}

CheckReport CheckCounterStrategy(const Specification& spec, const Strategy& cs,
                                 InitSemantics semantics) {
  Checker k(spec, cs, semantics);
  if (cs.kind != Strategy::Kind::kEnvironment) {
    k.Problem("not a counter-strategy");
    return k.report;
  }
  if (!k.Shape()) return k.report;
  const int n = static_cast<int>(cs.states.size());
  const auto init = cs.InitialStates();
  if (cs.truncated)
    k.report.notes.push_back(
        "the counter-strategy is truncated: coverage and cycles are not checked");

  // initial states
  if (semantics == InitSemantics::kRobotics) {
    for (int st : init) {
      if (!k.Holds(k.c.both_init, k.Current(st)))
        k.Problem(
            fmt::format("{} is initial but not allowed by ENV_INIT and SYS_INIT", k.Name(st)));
    }
  } else if (!init.empty()) {
    const auto first = k.tri[static_cast<std::size_t>(init.front())];
    for (int st : init) {
      if (!k.Holds(k.c.env_init, k.Current(st)))
        k.Problem(fmt::format("{} is initial but violates ENV_INIT", k.Name(st)));
      for (std::size_t b = 0; b < cs.bits.size(); ++b) {
        if (cs.bits[b].owner == Player::kEnvironment &&
            k.tri[static_cast<std::size_t>(st)][b] != first[b]) {
          k.Problem("initial states of a counter-strategy must share one input");
          break;
        }
      }
    }
    if (!cs.truncated) {
      std::vector<int> real;
      for (int st : init) {
        if (!cs.states[static_cast<std::size_t>(st)].system_stuck) real.push_back(st);
      }
      Val v = k.Current(init.front());
      k.Cover(
          Player::kSystem, v, false, real, [&](const Val& x) { return k.c.sys_init.Eval(x); },
          "initial outputs allowed by SYS_INIT");
    }
  }

  // moves and answers
  for (int st = 0; st < n; ++st) {
    const auto& state = cs.states[static_cast<std::size_t>(st)];
    if (state.system_stuck) {
      if (!state.successors.empty())
        k.Problem(fmt::format("{} is marked stuck but has successors", k.Name(st)));
      continue;
    }
    if (state.successors.empty()) {
      k.Problem(fmt::format("{} has no environment move", k.Name(st)));
      continue;
    }
    const int t0 = state.successors.front();
    for (int t : state.successors) {
      for (std::size_t b = 0; b < cs.bits.size(); ++b) {
        if (cs.bits[b].owner == Player::kEnvironment &&
            k.tri[static_cast<std::size_t>(t)][b] != k.tri[static_cast<std::size_t>(t0)][b]) {
          k.Problem(fmt::format("{}: successors disagree on the environment's move", k.Name(st)));
          break;
        }
      }
      const Val v = k.Transition(st, t);
      if (!k.Holds(k.c.env_trans, v))
        k.Problem(fmt::format("{} -> state {}: the move violates ENV_TRANS", k.Name(st), t));
      if (!cs.states[static_cast<std::size_t>(t)].system_stuck && !k.Holds(k.c.sys_trans, v)) {
        k.Problem(fmt::format("{} -> state {}: the answer violates SYS_TRANS", k.Name(st), t));
      }
    }
    if (!cs.truncated) {
      std::vector<int> real;
      for (int t : state.successors) {
        if (!cs.states[static_cast<std::size_t>(t)].system_stuck) real.push_back(t);
      }
      Val v = k.Transition(st, t0);
      k.Cover(
          Player::kSystem, v, true, real, [&](const Val& x) { return k.c.sys_trans.Eval(x); },
          fmt::format("system answers allowed by SYS_TRANS in {}", k.Name(st)));
    }
  }
  if (cs.truncated) return k.report;

  // cycles: each SCC (with an internal edge) must block some system goal entirely and every cycle
  // inside it must meet each environment goal
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(n));
  for (int st = 0; st < n; ++st) {
    for (int t : cs.states[static_cast<std::size_t>(st)].successors) {
      if (!cs.states[static_cast<std::size_t>(t)].system_stuck)
        adj[static_cast<std::size_t>(st)].push_back(t);
    }
  }
  const auto comp = Scc(adj);
  int ncomp = 0;
  for (int c : comp) ncomp = std::max(ncomp, c + 1);
  const std::size_t nj = k.c.sys_live.size();
  std::vector<std::vector<char>> goal_met(static_cast<std::size_t>(ncomp),
                                          std::vector<char>(nj, 0));
  std::vector<char> has_edge(static_cast<std::size_t>(ncomp), 0);
  std::vector<int> witness(static_cast<std::size_t>(ncomp), -1);
  for (int st = 0; st < n; ++st) {
    for (int t : adj[static_cast<std::size_t>(st)]) {
      if (comp[static_cast<std::size_t>(st)] != comp[static_cast<std::size_t>(t)]) continue;
      const auto c = static_cast<std::size_t>(comp[static_cast<std::size_t>(st)]);
      has_edge[c] = 1;
      witness[c] = st;
      for (std::size_t j = 0; j < nj; ++j)
        goal_met[c][j] = goal_met[c][j] || k.Holds(k.c.sys_live[j], k.Transition(st, t));
    }
  }
  for (int c = 0; c < ncomp; ++c) {
    const auto csz = static_cast<std::size_t>(c);
    if (!has_edge[csz]) continue;
    if (std::all_of(goal_met[csz].begin(), goal_met[csz].end(), [](char x) { return x != 0; })) {
      k.Problem(fmt::format("the cycle through {} lets the system reach every goal",
                            k.Name(witness[csz])));
    }
  }
  for (std::size_t i = 0; i < k.c.env_live.size(); ++i) {
    std::vector<std::vector<int>> sub(static_cast<std::size_t>(n));
    for (int st = 0; st < n; ++st) {
      for (int t : adj[static_cast<std::size_t>(st)]) {
        if (comp[static_cast<std::size_t>(st)] == comp[static_cast<std::size_t>(t)] &&
            !k.Holds(k.c.env_live[i], k.Transition(st, t))) {
          sub[static_cast<std::size_t>(st)].push_back(t);
        }
      }
    }
    const auto sc = Scc(sub);
    for (int st = 0; st < n; ++st) {
      for (int t : sub[static_cast<std::size_t>(st)]) {
        if (sc[static_cast<std::size_t>(st)] == sc[static_cast<std::size_t>(t)]) {
          k.Problem(
              fmt::format("a cycle through {} never meets environment goal {}", k.Name(st), i));
          st = n;
          break;
        }
      }
    }
  }
  return k.report;
}

}  // namespace rampart::synth
