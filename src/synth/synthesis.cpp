// GR(1) realizability (the three nested fixpoints), explicit strategy and counter-strategy
// extraction, and unrealizability explanations. The maths is in rampart/synth/synthesis.hpp.
#include "rampart/synth/synthesis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <deque>
#include <unordered_map>
#include <unordered_set>

#include "rampart/common/log.hpp"
#include "synth/bdd_internal.hpp"

namespace rampart::synth {

namespace {

using internal::SymbolicGame;
using Clock = std::chrono::steady_clock;

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using internal::ConjunctivePartition;

/** The sections as BDDs: initial conditions conjoined, transition relations partitioned (never
 * built whole), liveness kept separate. */
struct Game {
  bdd env_init, sys_init;
  /** ρ_e, quantifying the next inputs. */
  ConjunctivePartition env_trans;
  /** ρ_s, quantifying the next outputs. */
  ConjunctivePartition sys_trans;
  /** ρ_e when it fits in one cluster, else TRUE: a care set for ∃out'. Under ∀in'. (ρ_e → …)
   * only the moves ρ_e allows matter, so cox(T) = ∀in'. (ρ_e → ∃out'. (ρ_s ∧ T ∧ care)) for any
   * care ⊇ ρ_e; conjoining a small ρ_e first keeps the products of ∃out' small (moving_obstacle
   * 24x24: 1.5 M nodes → 0.1 M), a large one makes them larger (factory_assembly 5x5: 2.2 M
   * nodes). */
  bdd care = bddtrue;
  std::vector<bdd> env_live, sys_live;
};

/** Splits the top-level conjunctions of @p f (each conjunct becomes a partition candidate). A node
 * shared by several conjunctions (`.slugsin` buffers) is split once: a DAG of depth d can stand for
 * 2^d conjuncts. */
void Conjuncts(const Formula& f, std::vector<const Formula*>* out,
               std::unordered_set<const void*>* seen) {
  if (!seen->insert(f.id()).second) return;
  if (f.kind() == Formula::Kind::kAnd) {
    Conjuncts(f.lhs(), out, seen);
    Conjuncts(f.rhs(), out, seen);
  } else {
    out->push_back(&f);
  }
}

/** BDDs of every system formula, so that explanations can recombine subsets cheaply. */
struct Encoded {
  std::vector<bdd> props[kNumSections];
  /** Per ENV_TRANS / SYS_TRANS property: its top-level conjuncts. */
  std::vector<std::vector<bdd>> env_trans_parts, sys_trans_parts;
  bdd env_init_limits, sys_init_limits;
  std::vector<bdd> env_trans_limits, sys_trans_limits;
};

Encoded EncodeAll(SymbolicGame& g) {
  Encoded e;
  for (int s = 0; s < kNumSections; ++s) {
    const auto sec = static_cast<Section>(s);
    for (const Property& p : g.spec().section(sec)) {
      if (sec == Section::kEnvTrans || sec == Section::kSysTrans) {
        std::vector<const Formula*> fs;
        std::unordered_set<const void*> seen;
        Conjuncts(p.formula, &fs, &seen);
        std::vector<bdd> parts;
        for (const Formula* f : fs) parts.push_back(g.Encode(*f));
        (sec == Section::kEnvTrans ? e.env_trans_parts : e.sys_trans_parts)
            .push_back(std::move(parts));
        e.props[s].push_back(bddtrue);  // not needed whole
      } else {
        e.props[s].push_back(g.Encode(p.formula));
      }
    }
  }
  e.env_init_limits = g.RangeLimits(Player::kEnvironment, false);
  e.env_trans_limits = g.RangeLimitList(Player::kEnvironment, true);
  e.sys_init_limits = g.RangeLimits(Player::kSystem, false);
  e.sys_trans_limits = g.RangeLimitList(Player::kSystem, true);
  return e;
}

/** @p keep masks the system formulas (per section index) that are used; nullptr = all. */
Game MakeGame(const SymbolicGame& sg, const Encoded& e, int cluster_nodes,
              const std::vector<bool>* keep_sys_init = nullptr,
              const std::vector<bool>* keep_sys_trans = nullptr,
              const std::vector<bool>* keep_sys_live = nullptr) {
  auto conj = [](const std::vector<bdd>& v, bdd start, const std::vector<bool>* keep) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!keep || (*keep)[i]) start &= v[i];
    }
    return start;
  };
  Game g;
  g.env_init = conj(e.props[static_cast<int>(Section::kEnvInit)], e.env_init_limits, nullptr);
  g.sys_init = conj(e.props[static_cast<int>(Section::kSysInit)], e.sys_init_limits, keep_sys_init);
  std::vector<bdd> env = e.env_trans_limits;
  for (const auto& parts : e.env_trans_parts) env.insert(env.end(), parts.begin(), parts.end());
  std::vector<bdd> sys = e.sys_trans_limits;
  for (std::size_t i = 0; i < e.sys_trans_parts.size(); ++i) {
    if (keep_sys_trans && !(*keep_sys_trans)[i]) continue;
    sys.insert(sys.end(), e.sys_trans_parts[i].begin(), e.sys_trans_parts[i].end());
  }
  g.env_trans = ConjunctivePartition(env, sg.next_in, cluster_nodes);
  g.sys_trans = ConjunctivePartition(sys, sg.next_out, cluster_nodes);
  if (g.env_trans.clusters().size() == 1) g.care = g.env_trans.clusters().front();
  g.env_live = e.props[static_cast<int>(Section::kEnvLiveness)];
  const auto& sl = e.props[static_cast<int>(Section::kSysLiveness)];
  for (std::size_t i = 0; i < sl.size(); ++i) {
    if (!keep_sys_live || (*keep_sys_live)[i]) g.sys_live.push_back(sl[i]);
  }
  // an empty liveness section means []<>TRUE (slugs)
  if (g.env_live.empty()) g.env_live.push_back(bddtrue);
  if (g.sys_live.empty()) g.sys_live.push_back(bddtrue);
  return g;
}

// --- the system's fixpoint
// -------------------------------------------------------------------------

class Solver {
 public:
  Solver(SymbolicGame& sg, const Game& game, const SynthesisOptions& o)
      : sg_(sg), g_(game), o_(o) {}

  /** One entry of the last outer iteration: goal j, rank r, assumption i, X_{j,r,i}, Y_{j,r-1}. */
  struct Layer {
    int assumption;
    bdd x;
    bdd y_prev;
  };

  /** Turns the order probe on for Run (docs/synth.md, SynthesisOptions::order_probe_nodes). */
  void EnableOrderProbe() {
    probe_ = o_.order_probe_nodes > 0 && o_.static_variable_order && !o_.dynamic_reordering &&
             sg_.HasAlternativeOrder();
    probe_start_ = internal::BddManager::NodesProduced();
    next_probe_ = o_.order_probe_nodes;
  }
  int order_probes() const { return probes_; }

  bool Run(bool early, SynthesisStats* stats) {
    const int nj = static_cast<int>(g_.sys_live.size());
    const int ni = static_cast<int>(g_.env_live.size());
    if (o_.safety_shortcut && nj == 1 && ni == 1 && g_.sys_live[0] == bddtrue &&
        g_.env_live[0] == bddtrue) {
      return RunSafety(early, stats);
    }
    std::vector<bdd> not_a(static_cast<std::size_t>(ni));
    for (int i = 0; i < ni; ++i)
      not_a[static_cast<std::size_t>(i)] = !g_.env_live[static_cast<std::size_t>(i)];
    // recycled X values per (j, r, i)
    std::vector<std::vector<std::vector<bdd>>> prev(static_cast<std::size_t>(nj)),
        cur(static_cast<std::size_t>(nj));
    bdd z = bddtrue;
    const auto t0 = Clock::now();
    double next_report_s = 2.0;
    for (;;) {
      ++stats->outer_iterations;
      layers_.assign(static_cast<std::size_t>(nj), {});
      const bdd zp = sg_.ToNext(z);
      bdd znext = bddtrue;
      for (int j = 0; j < nj; ++j) {
        auto& cj = cur[static_cast<std::size_t>(j)];
        cj.clear();
        const bdd reach_goal = g_.sys_live[static_cast<std::size_t>(j)] & zp;
        bdd y = bddfalse;
        for (int r = 0;; ++r) {
          const bdd live = reach_goal | sg_.ToNext(y);
          bdd ynew = y;
          cj.emplace_back();
          for (int i = 0; i < ni; ++i) {
            const auto& pj = prev[static_cast<std::size_t>(j)];
            const bool recycled = o_.fixpoint_recycling && r < static_cast<int>(pj.size());
            bdd x =
                recycled ? pj[static_cast<std::size_t>(r)][static_cast<std::size_t>(i)] : bddtrue;
            // a TRUE assumption (¬A_i = FALSE): νX. cox(live) is cox(live), one step
            if (not_a[static_cast<std::size_t>(i)] == bddfalse) x = Cox(live);
            for (;;) {
              if (not_a[static_cast<std::size_t>(i)] == bddfalse) break;
              bdd xn = Cox(live | (sg_.ToNext(x) & not_a[static_cast<std::size_t>(i)]));
              if (recycled) xn &= x;
              if (xn == x) break;
              x = xn;
            }
            cj.back().push_back(x);
            ynew |= x;
            layers_[static_cast<std::size_t>(j)].push_back(Layer{i, x, y});
          }
          if (ynew == y) break;
          y = ynew;
        }
        znext &= y;
        if (early && !InitHolds(znext)) {
          stats->terminated_early = true;
          winning_ = znext;
          return false;
        }
      }
      if (o_.progress && Since(t0) > next_report_s) {
        // long runs only: a line every few seconds
        spdlog::info("synth: outer iteration {} ({:.1f} s, {} BDD nodes)", stats->outer_iterations,
                     Since(t0), bdd_getnodenum());
        next_report_s = Since(t0) + 5.0;
      }
      std::swap(prev, cur);
      if (znext == z) break;
      z = znext;
    }
    winning_ = z;
    return InitHolds(z);
  }

  /**
   * One system goal and one environment assumption, both TRUE: the game is a safety game and
   * W = νZ. cox(Z'), one cox per iteration instead of the nested Y and X loops (which would each
   * need a second cox to see their fixpoint). The layer kept for extraction, X = W with no
   * previous Y, is the one the nested loops would have found first.
   */
  bool RunSafety(bool early, SynthesisStats* stats) {
    if (o_.monotone_levels) {
      const std::vector<int> word = MonotoneWord();
      if (!word.empty()) return RunSafetyByLevels(word, early, stats);
    }
    bdd z = bddtrue;
    const auto t0 = Clock::now();
    double next_report_s = 2.0;
    for (;;) {
      ++stats->outer_iterations;
      const bdd znext = Cox(sg_.ToNext(z));
      if (early && !InitHolds(znext)) {
        stats->terminated_early = true;
        winning_ = znext;
        return false;
      }
      if (o_.progress && Since(t0) > next_report_s) {
        spdlog::info("synth: safety iteration {} ({:.1f} s, {} BDD nodes)", stats->outer_iterations,
                     Since(t0), bdd_getnodenum());
        next_report_s = Since(t0) + 5.0;
      }
      if (znext == z) break;
      z = znext;
    }
    winning_ = z;
    layers_.assign(1, {Layer{0, z, bddfalse}});
    return InitHolds(z);
  }

  /**
   * The widest word c (encoding bits, least significant first) that never decreases: some
   * cluster of ρ_e or of ρ_s implies c' ≥ c (e.g. a counter of the environment's errors), of 2
   * to kMaxLevelBits bits. Empty if none.
   */
  std::vector<int> MonotoneWord() const {
    std::vector<int> best;
    for (const std::vector<int>& w : sg_.Words()) {
      if (w.size() < 2 || w.size() <= best.size() || w.size() > kMaxLevelBits) continue;
      bdd ge = bddtrue;  // c' >= c, from the least significant bit up
      for (int b : w) {
        const bdd x = bdd_ithvar(SymbolicGame::Cur(b)), xn = bdd_ithvar(SymbolicGame::Next(b));
        ge = (xn & !x) | (bdd_biimp(xn, x) & ge);
      }
      bool implied = false;
      for (const auto* part : {&g_.env_trans, &g_.sys_trans}) {
        for (const bdd& c : part->clusters()) implied = implied || bdd_imp(c, ge) == bddtrue;
      }
      if (implied) best = w;
    }
    return best;
  }

  /** Each level's fixpoint starts again from all of its states, so the iterations add up over
   * the levels: with 32 levels (moving_obstacle 48x48_19, 5 bits) 352 iterations against 52 in
   * one fixpoint, more than the slices save; with 4 to 16 levels they gained. Two levels (a
   * Boolean that is never reset) gain nothing to pay the second fixpoint's start with
   * (factory_assembly 7x5_2_0 took 3× longer; docs/PERFORMANCE.md). */
  static constexpr std::size_t kMaxLevelBits = 4;

  /**
   * The safety game level by level of a word c that never decreases (MonotoneWord): a state with
   * c = v moves only to states with c ≥ v, so W ∧ (c = v) = νZ. (c = v) ∧ cox((Z ∨ W_{>v})'), with
   * W_{>v} the winning states of the levels above, solved first. Each level's fixpoint runs over
   * the states of that level only (its cox restricted to them), and takes only as many iterations
   * as that level needs. Early termination: the initial condition is checked against the levels
   * solved, the current iterate, and every state of the levels below (an over-approximation).
   */
  bool RunSafetyByLevels(const std::vector<int>& word, bool early, SynthesisStats* stats) {
    const int n = static_cast<int>(word.size());
    stats->monotone_levels = 1 << n;
    bdd above = bddfalse;     // W ∧ (c > v)
    bdd at_least = bddfalse;  // c > v, then c ≥ v
    const auto t0 = Clock::now();
    double next_report_s = 2.0;
    for (long v = (1L << n) - 1; v >= 0; --v) {
      bdd level = bddtrue;
      for (int i = 0; i < n; ++i) {
        const bdd x = bdd_ithvar(SymbolicGame::Cur(word[static_cast<std::size_t>(i)]));
        level &= ((v >> i) & 1) ? x : !x;
      }
      at_least |= level;
      bdd z = level;
      for (;;) {
        ++stats->outer_iterations;
        const bdd znext = Cox(sg_.ToNext(z | above), level);
        if (early && !InitHolds(znext | above | !at_least)) {
          stats->terminated_early = true;
          winning_ = znext | above | !at_least;
          return false;
        }
        if (o_.progress && Since(t0) > next_report_s) {
          spdlog::info("synth: safety iteration {}, level {} ({:.1f} s, {} BDD nodes)",
                       stats->outer_iterations, v, Since(t0), bdd_getnodenum());
          next_report_s = Since(t0) + 5.0;
        }
        if (znext == z) break;
        z = znext;
      }
      above |= z;
    }
    winning_ = above;
    layers_.assign(1, {Layer{0, above, bddfalse}});
    return InitHolds(above);
  }

  bool InitHolds(const bdd& w) const {
    if (o_.semantics == InitSemantics::kRobotics) {
      return bdd_imp(g_.env_init & g_.sys_init, w) == bddtrue;
    }
    return bdd_forall(bdd_imp(g_.env_init, bdd_exist(g_.sys_init & w, sg_.cur_out)), sg_.cur_in) ==
           bddtrue;
  }

  const bdd& winning() const { return winning_; }

  Strategy Extract(bool* truncated) {
    const int nj = static_cast<int>(g_.sys_live.size());
    const bdd wp = sg_.ToNext(winning_);
    // positional strategy per goal: each (state, next input) takes the first layer that answers it
    std::vector<bdd> strat(static_cast<std::size_t>(nj), bddfalse);
    for (int j = 0; j < nj; ++j) {
      const bdd goal = g_.sys_live[static_cast<std::size_t>(j)] & wp;
      bdd covered = bddfalse;
      for (const Layer& l : layers_[static_cast<std::size_t>(j)]) {
        const bdd target = goal | sg_.ToNext(l.y_prev) |
                           (sg_.ToNext(l.x) & !g_.env_live[static_cast<std::size_t>(l.assumption)]);
        const bdd t = g_.sys_trans.Conjoin(target);
        const bdd cases = g_.sys_trans.AndExists(target & g_.care) & !covered;
        strat[static_cast<std::size_t>(j)] |= cases & t;
        covered |= cases;
      }
    }
    Strategy s;
    s.kind = Strategy::Kind::kSystem;
    s.bits = sg_.bits();
    for (const auto& v : sg_.spec().variables()) s.variable_names.push_back(v.name);

    std::unordered_map<std::string, int> index;
    std::deque<int> todo;
    auto key = [](const std::vector<bool>& v, int goal) {
      std::string k(v.size(), '0');
      for (std::size_t b = 0; b < v.size(); ++b) k[b] = v[b] ? '1' : '0';
      return k + ":" + std::to_string(goal);
    };
    auto intern = [&](const std::vector<bool>& v, int goal, bool initial) {
      const std::string k = key(v, goal);
      const auto it = index.find(k);
      if (it != index.end()) return it->second;
      const int id = static_cast<int>(s.states.size());
      StrategyState st;
      st.values = v;
      st.goal = goal;
      st.initial = initial;
      s.states.push_back(std::move(st));
      index.emplace(k, id);
      todo.push_back(id);
      return id;
    };

    // initial states: slugs' default needs one good initial output per allowed initial input; the
    // robotics semantics needs every state allowed by both initial conditions
    std::vector<bool> vals;
    const bdd init = winning_ & g_.env_init & g_.sys_init;
    if (o_.semantics == InitSemantics::kRobotics) {
      bdd todo_init = init;
      while (todo_init != bddfalse && static_cast<int>(s.states.size()) < o_.max_strategy_states) {
        const bdd m = bdd_satoneset(todo_init, sg_.cur_all, bddfalse);
        sg_.ReadCube(m, false, &vals);
        intern(vals, 0, true);
        todo_init &= !m;
      }
      if (todo_init != bddfalse) *truncated = true;
    } else {
      bdd inputs = bdd_exist(init, sg_.cur_out);
      while (inputs != bddfalse && static_cast<int>(s.states.size()) < o_.max_strategy_states) {
        const bdd in = bdd_satoneset(inputs, sg_.cur_in, bddfalse);
        const bdd m = bdd_satoneset(init & in, sg_.cur_all, bddfalse);
        sg_.ReadCube(m, false, &vals);
        intern(vals, 0, true);
        inputs &= !in;
      }
      if (inputs != bddfalse) *truncated = true;
    }

    std::vector<bool> next_vals;
    while (!todo.empty()) {
      const int id = todo.front();
      todo.pop_front();
      const std::vector<bool> v = s.states[static_cast<std::size_t>(id)].values;
      const int j = s.states[static_cast<std::size_t>(id)].goal;
      const bdd sc = sg_.CurCube(v);
      bdd options =
          bdd_restrict(strat[static_cast<std::size_t>(j)], sc) & g_.env_trans.Restrict(sc);
      while (options != bddfalse) {
        const bdd m = bdd_satoneset(options, sg_.next_all, bddfalse);
        sg_.ReadCube(m, true, &next_vals);
        const bdd full = sc & m;
        int ng = j;
        bool first = true;
        while ((ng != j || first) &&
               bdd_restrict(g_.sys_live[static_cast<std::size_t>(ng)], full) == bddtrue) {
          ng = (ng + 1) % nj;
          first = false;
        }
        options &= !sg_.NextCube(next_vals, Player::kEnvironment);
        if (static_cast<int>(s.states.size()) >= o_.max_strategy_states &&
            index.find(key(next_vals, ng)) == index.end()) {
          *truncated = true;
          continue;
        }
        const int t = intern(next_vals, ng, false);
        s.states[static_cast<std::size_t>(id)].successors.push_back(t);
      }
    }
    s.truncated = *truncated;
    return s;
  }

 private:
  bool ProbeDue() const {
    return probe_ && internal::BddManager::NodesProduced() - probe_start_ >= next_probe_;
  }

  /**
   * The order probe (docs/synth.md): computes cox(@p t) in the current static order, then moves
   * every BDD to the other static order and computes the same function again, allowed at most
   * as many new BDD nodes as the first computation created. If it finishes within that, the
   * fixpoint goes on in the other order; otherwise every BDD moves back. Both computations start
   * with empty operation caches (a collection, or the reordering). The next probe comes once the
   * fixpoint has done kProbeGrowth times the work done so far (kProbeGrowthClear times after a
   * clear decision), so the probes cost a bounded share of the whole and follow the fixpoint as
   * its sets change.
   */
  bdd ProbeOrders(const bdd& t, const bdd& within) {
    ++probes_;
    using Order = SymbolicGame::Order;
    const Order first = sg_.order();
    const Order other = first == Order::kInterleaved ? Order::kGrouped : Order::kInterleaved;
    auto name = [](Order o) { return o == Order::kInterleaved ? "interleaved" : "grouped"; };
    sg_.manager().Collect();  // empties the operation caches, as the reordering below does
    const long w0 = internal::BddManager::NodesProduced();
    const bdd r = CoxOnce(t, within);
    const long first_work = internal::BddManager::NodesProduced() - w0;
    const double c0 = CpuSeconds();
    sg_.UseOrder(other);
    const double c1 = CpuSeconds();
    const long w1 = internal::BddManager::NodesProduced();
    bool other_wins = true;
    internal::SetWorkLimit(w1 + first_work);
    try {
      CoxOnce(t, within);  // the same function as r, computed in the other order
    } catch (const internal::WorkLimitReached&) {
      other_wins = false;
    }
    internal::SetWorkLimit(0);
    const long other_work = internal::BddManager::NodesProduced() - w1;
    // the limit is checked between operations, so a finished computation may have overshot it
    other_wins = other_wins && other_work < first_work;
    // the next probe once the fixpoint has done kProbeGrowth (or, after a clear decision,
    // kProbeGrowthClear) times the work done so far
    const bool clear = 2 * std::min(first_work, other_work) <= std::max(first_work, other_work);
    next_probe_ = (clear ? kProbeGrowthClear : kProbeGrowth) *
                  (internal::BddManager::NodesProduced() - probe_start_);
    const double c2 = CpuSeconds();
    if (!other_wins) sg_.UseOrder(first);
    const double c3 = CpuSeconds();
    if (o_.progress) {
      spdlog::info(
          "synth: order probe at cox {}: {} {} new nodes, {} {}{} -> {} (CPU s: reorder {:.2f}, "
          "trial {:.2f}, back {:.2f})",
          cox_calls_, name(first), first_work, name(other), other_wins ? "" : "over ", other_work,
          name(sg_.order()), c1 - c0, c2 - c1, c3 - c2);
    }
    return r;
  }

  /** cox(T) = ∀in'. (ρ_e → ∃out'. (ρ_s ∧ T ∧ care)), both over the partitions; with @p within
   * (a set of current states) the same function on those states only, FALSE elsewhere. */
  bdd Cox(const bdd& t, const bdd& within = bddtrue) {
    ++cox_calls_;
    if (ProbeDue()) return ProbeOrders(t, within);
    return CoxOnce(t, within);
  }
  bdd CoxOnce(const bdd& t, const bdd& within) const {
    internal::CheckWorkLimit();
    if (within == bddtrue) return g_.env_trans.ImpliesForall(g_.sys_trans.AndExists(t & g_.care));
    // outside `within` the ∀in' operand is TRUE, so the product there is trivial
    return within &
           g_.env_trans.ImpliesForall(g_.sys_trans.AndExists(t & g_.care & within) | !within);
  }
  long cox_calls_ = 0;

 public:
  long cox_calls() const { return cox_calls_; }

 private:
  SymbolicGame& sg_;
  const Game& g_;
  const SynthesisOptions& o_;
  bdd winning_;
  std::vector<std::vector<Layer>> layers_;
  static constexpr long kProbeGrowth = 2, kProbeGrowthClear = 16;
  bool probe_ = false;
  int probes_ = 0;
  long probe_start_ = 0, next_probe_ = 0;
};

// --- the environment's fixpoint and counter-strategy ---------------------------------------------

class EnvSolver {
 public:
  EnvSolver(SymbolicGame& sg, const Game& game, const SynthesisOptions& o)
      : sg_(sg), g_(game), o_(o) {}

  /** Computes ¬W with every layer the counter-strategy needs. */
  void Run() {
    const int nj = static_cast<int>(g_.sys_live.size());
    const int ni = static_cast<int>(g_.env_live.size());
    z_.assign(1, bddfalse);  // z_[0] = ∅, z_[r] after r iterations
    for (;;) {
      const bdd zp = sg_.ToNext(z_.back());
      RankData rd;
      bdd znew = z_.back();
      for (int j = 0; j < nj; ++j) {
        const bdd escape = (!g_.sys_live[static_cast<std::size_t>(j)]) | zp;
        bdd y = bddtrue;
        std::vector<std::vector<bdd>> layers;
        for (;;) {
          const bdd yp = sg_.ToNext(y);
          bdd ynew = bddtrue;
          layers.assign(static_cast<std::size_t>(ni), {});
          for (int i = 0; i < ni; ++i) {
            bdd x = bddfalse;
            for (;;) {
              const bdd xn =
                  CpreEnv(escape & yp & (g_.env_live[static_cast<std::size_t>(i)] | sg_.ToNext(x)));
              if (xn == x) break;
              layers[static_cast<std::size_t>(i)].push_back(xn);
              x = xn;
            }
            ynew &= x;
          }
          if (ynew == y) break;
          y = ynew;
        }
        rd.y.push_back(y);
        rd.x.push_back(std::move(layers));
        znew |= y;
      }
      if (znew == z_.back()) break;
      z_.push_back(znew);
      ranks_.push_back(std::move(rd));
    }
  }

  bdd losing() const { return z_.back(); }

  Strategy Extract(bool* truncated) {
    const int nj = static_cast<int>(g_.sys_live.size());
    const int ni = static_cast<int>(g_.env_live.size());
    Strategy s;
    s.kind = Strategy::Kind::kEnvironment;
    s.bits = sg_.bits();
    for (const auto& v : sg_.spec().variables()) s.variable_names.push_back(v.name);
    const bdd lose = losing();

    std::unordered_map<std::string, int> index;
    std::deque<int> todo;
    auto intern = [&](const std::vector<bool>& v, int j, int i, bool initial, bool stuck) {
      std::string k(v.size(), '0');
      for (std::size_t b = 0; b < v.size(); ++b) k[b] = v[b] ? '1' : '0';
      k += fmt::format(":{}:{}:{}", j, i, stuck ? 1 : 0);
      const auto it = index.find(k);
      if (it != index.end()) return it->second;
      const int id = static_cast<int>(s.states.size());
      StrategyState st;
      st.values = v;
      st.goal = j;
      st.env_goal = i;
      st.initial = initial;
      st.system_stuck = stuck;
      s.states.push_back(std::move(st));
      index.emplace(k, id);
      if (!stuck) todo.push_back(id);
      return id;
    };

    std::vector<bool> vals;
    // initial states
    if (o_.semantics == InitSemantics::kRobotics) {
      bdd todo_init = g_.env_init & g_.sys_init & lose;
      while (todo_init != bddfalse &&
             static_cast<int>(s.states.size()) < o_.max_answers_per_state) {
        const bdd m = bdd_satoneset(todo_init, sg_.cur_all, bddfalse);
        sg_.ReadCube(m, false, &vals);
        const bdd sc = sg_.CurCube(vals);
        const int r = Rank(sc);
        intern(vals, FirstGoal(sc, r), 0, true, false);
        todo_init &= !m;
      }
      if (todo_init != bddfalse) *truncated = true;
    } else {
      const bdd bad_in = g_.env_init & bdd_forall(bdd_imp(g_.sys_init, lose), sg_.cur_out);
      RAMPART_DEMAND(bad_in != bddfalse, "counter-strategy asked for a realizable specification");
      const bdd in = bdd_satoneset(bad_in, sg_.cur_in, bddfalse);
      bdd outs = g_.sys_init & in;
      if (outs == bddfalse) {
        sg_.ReadCube(in, false, &vals);
        intern(vals, 0, 0, true, true);
      }
      while (outs != bddfalse && static_cast<int>(s.states.size()) < o_.max_answers_per_state) {
        const bdd m = bdd_satoneset(outs, sg_.cur_all, bddfalse);
        sg_.ReadCube(m, false, &vals);
        const bdd sc = sg_.CurCube(vals);
        intern(vals, FirstGoal(sc, Rank(sc)), 0, true, false);
        outs &= !m;
      }
      if (outs != bddfalse) *truncated = true;
    }

    std::vector<bool> nv;
    while (!todo.empty()) {
      const int id = todo.front();
      todo.pop_front();
      const std::vector<bool> v = s.states[static_cast<std::size_t>(id)].values;
      const int j = s.states[static_cast<std::size_t>(id)].goal;
      const int i = s.states[static_cast<std::size_t>(id)].env_goal;
      const bdd sc = sg_.CurCube(v);
      const int r = Rank(sc);
      s.states[static_cast<std::size_t>(id)].rank = r;
      const RankData& rd = ranks_[static_cast<std::size_t>(r - 1)];
      const auto& layers = rd.x[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
      int k = 0;
      while (k < static_cast<int>(layers.size()) &&
             bdd_restrict(layers[static_cast<std::size_t>(k)], sc) != bddtrue) {
        ++k;
      }
      RAMPART_DEMAND(k < static_cast<int>(layers.size()),
                     "counter-strategy state outside its layer");
      const bdd xprev = k == 0 ? bddfalse : layers[static_cast<std::size_t>(k - 1)];
      const bdd target = ((!g_.sys_live[static_cast<std::size_t>(j)]) |
                          sg_.ToNext(z_[static_cast<std::size_t>(r - 1)])) &
                         sg_.ToNext(rd.y[static_cast<std::size_t>(j)]) &
                         (g_.env_live[static_cast<std::size_t>(i)] | sg_.ToNext(xprev));
      const bdd moves = g_.env_trans.Restrict(sc) &
                        bdd_restrict(g_.sys_trans.ImpliesForall(target | !g_.care), sc);
      RAMPART_DEMAND(moves != bddfalse, "counter-strategy has no move");
      const bdd in = bdd_satoneset(moves, sg_.next_in, bddfalse);
      bdd answers = g_.sys_trans.Restrict(sc & in);
      if (answers == bddfalse) {
        sg_.ReadCube(in, true, &nv);
        const int t = intern(nv, j, i, false, true);
        s.states[static_cast<std::size_t>(id)].successors.push_back(t);
        continue;
      }
      int count = 0;
      while (answers != bddfalse) {
        if (count++ >= o_.max_answers_per_state ||
            static_cast<int>(s.states.size()) >= o_.max_strategy_states) {
          *truncated = true;
          break;
        }
        const bdd m = bdd_satoneset(answers, sg_.next_out, bddfalse);
        answers &= !m;
        sg_.ReadCube(in & m, true, &nv);
        const bdd full = sc & in & m;
        int ni2 = i;
        if (bdd_restrict(g_.env_live[static_cast<std::size_t>(i)], full) == bddtrue)
          ni2 = (i + 1) % ni;
        const bdd nsc = sg_.CurCube(nv);
        const int nr = Rank(nsc);
        int nj2 = j;
        if (bdd_restrict(ranks_[static_cast<std::size_t>(nr - 1)].y[static_cast<std::size_t>(j)],
                         nsc) != bddtrue) {
          nj2 = FirstGoal(nsc, nr);
          ni2 = 0;
        }
        (void)nj;
        const int t = intern(nv, nj2, ni2, false, false);
        s.states[static_cast<std::size_t>(id)].successors.push_back(t);
      }
    }
    s.truncated = *truncated;
    return s;
  }

 private:
  struct RankData {
    std::vector<bdd> y;                            // per j
    std::vector<std::vector<std::vector<bdd>>> x;  // per j, i, k
  };

  /** cpre_env(T) = ∃in'. (ρ_e ∧ ∀out'. (ρ_s → T ∨ ¬care)), over the partitions. */
  bdd CpreEnv(const bdd& t) const {
    return g_.env_trans.AndExists(g_.sys_trans.ImpliesForall(t | !g_.care));
  }
  /** Smallest r ≥ 1 with the state in z_[r]. */
  int Rank(const bdd& sc) const {
    int lo = 1, hi = static_cast<int>(z_.size()) - 1;
    RAMPART_DEMAND(hi >= 1 && bdd_restrict(z_.back(), sc) == bddtrue,
                   "state is not losing for the system");
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (bdd_restrict(z_[static_cast<std::size_t>(mid)], sc) == bddtrue) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    return lo;
  }
  int FirstGoal(const bdd& sc, int r) const {
    const RankData& rd = ranks_[static_cast<std::size_t>(r - 1)];
    for (std::size_t j = 0; j < rd.y.size(); ++j) {
      if (bdd_restrict(rd.y[j], sc) == bddtrue) return static_cast<int>(j);
    }
    RAMPART_DEMAND(false, "losing state with no blocked goal");
    return 0;
  }

  SymbolicGame& sg_;
  const Game& g_;
  const SynthesisOptions& o_;
  std::vector<bdd> z_;
  std::vector<RankData> ranks_;
};

}  // namespace

SynthesisResult Synthesize(const Specification& spec, const SynthesisOptions& options) {
  const auto t0 = Clock::now();
  SynthesisResult result;
  SymbolicGame sg(spec, options.dynamic_reordering, options.static_variable_order,
                  options.interleave_words, options.max_memory_mb);
  const Encoded enc = EncodeAll(sg);
  const Game game = MakeGame(sg, enc, options.cluster_nodes);
  result.stats.bdd_vars = 2 * sg.num_bits();
  {
    Solver solver(sg, game, options);
    solver.EnableOrderProbe();
    const bool early = options.early_termination && !options.extract_counterstrategy;
    result.realizable = solver.Run(early, &result.stats);
    result.stats.order_probes = solver.order_probes();
    if (sg.HasAlternativeOrder() && !options.dynamic_reordering) {
      result.stats.variable_order =
          sg.order() == SymbolicGame::Order::kInterleaved ? "interleaved" : "grouped";
    }
    result.stats.cox_calls = solver.cox_calls();
    result.stats.trans_clusters = static_cast<int>(game.sys_trans.clusters().size());
    if (result.realizable && options.extract_strategy) {
      if (options.dynamic_reordering) sg.manager().DisableReordering();
      bool truncated = false;
      result.strategy = solver.Extract(&truncated);
    }
    if (!result.realizable && options.extract_counterstrategy) {
      EnvSolver env(sg, game, options);
      env.Run();
      RAMPART_DEMAND(env.losing() == !solver.winning(),
                     "the environment's fixpoint is not the complement of the system's");
      if (options.dynamic_reordering) sg.manager().DisableReordering();
      bool truncated = false;
      result.counterstrategy = env.Extract(&truncated);
    }
  }
  result.stats.peak_nodes = sg.manager().NodesInUse();
  result.stats.seconds = Since(t0);
  return result;
}

namespace {

std::string Located(const Property& p) {
  return p.where.source.empty() && p.where.line == 0
             ? p.text
             : fmt::format("{}: {}", p.where.ToString(), p.text);
}

// A run of the counter-strategy: follow first successors until a state repeats or the system is
// stuck.
std::string DescribeRun(const Specification& spec, const Strategy& cs,
                        const std::vector<const Property*>& live) {
  std::string out;
  const auto init = cs.InitialStates();
  if (init.empty()) return "  (the counter-strategy has no initial state)\n";
  std::vector<int> path;
  std::unordered_map<int, int> seen;
  int s = init.front();
  while (seen.find(s) == seen.end() && path.size() < 12) {
    seen[s] = static_cast<int>(path.size());
    path.push_back(s);
    const auto& st = cs.states[static_cast<std::size_t>(s)];
    if (st.system_stuck || st.successors.empty()) break;
    s = st.successors.front();
  }
  for (std::size_t k = 0; k < path.size(); ++k) {
    const auto& st = cs.states[static_cast<std::size_t>(path[k])];
    auto in = cs.Values(spec, path[k], Player::kEnvironment);
    std::string ins;
    for (const auto& [n, v] : in) ins += fmt::format("{}{}={}", ins.empty() ? "" : ", ", n, v);
    if (st.system_stuck) {
      out +=
          fmt::format("  step {}: the environment sets {} and the system has no allowed answer\n",
                      k, ins.empty() ? "(no inputs)" : ins);
      return out;
    }
    auto outv = cs.Values(spec, path[k], Player::kSystem);
    std::string outs;
    for (const auto& [n, v] : outv) outs += fmt::format("{}{}={}", outs.empty() ? "" : ", ", n, v);
    out += fmt::format("  step {}: inputs {}; the system answers {}\n", k, ins.empty() ? "-" : ins,
                       outs.empty() ? "-" : outs);
  }
  const auto& last = cs.states[static_cast<std::size_t>(path.back())];
  if (!last.successors.empty() && seen.count(last.successors.front())) {
    const int j = last.goal;
    out += fmt::format("  ... and from step {} it repeats forever", seen[last.successors.front()]);
    if (j >= 0 && j < static_cast<int>(live.size()) && live[static_cast<std::size_t>(j)]) {
      out += fmt::format(", so the system never again reaches the goal {}",
                         Located(*live[static_cast<std::size_t>(j)]));
    }
    out += "\n";
  } else if (!last.successors.empty()) {
    out += "  ... (the environment goes on; see the counter-strategy for the whole behaviour)\n";
  }
  return out;
}

}  // namespace

Explanation Explain(const Specification& spec, const SynthesisOptions& options,
                    double budget_seconds) {
  const auto t0 = Clock::now();
  Explanation ex;
  SymbolicGame sg(spec, options.dynamic_reordering, options.static_variable_order,
                  options.interleave_words, options.max_memory_mb);
  const Encoded enc = EncodeAll(sg);
  std::vector<bool> keep[kNumSections];
  const Section sys_sections[] = {Section::kSysLiveness, Section::kSysTrans, Section::kSysInit};
  for (Section s : sys_sections) keep[static_cast<int>(s)].assign(spec.section(s).size(), true);
  auto game_of = [&] {
    return MakeGame(sg, enc, options.cluster_nodes, &keep[static_cast<int>(Section::kSysInit)],
                    &keep[static_cast<int>(Section::kSysTrans)],
                    &keep[static_cast<int>(Section::kSysLiveness)]);
  };
  auto realizable = [&](const Game& g) {
    SynthesisStats st;
    Solver solver(sg, g, options);
    solver.EnableOrderProbe();  // the order it settles in is where the next check starts
    return solver.Run(true, &st);
  };
  RAMPART_THROW_IF(realizable(game_of()), (SourceLocation{}),
                   "the specification is realizable: nothing to explain");
  // deletion-based minimal unsatisfiable core: drop each formula whose removal keeps it
  // unrealizable
  for (Section s : sys_sections) {
    auto& k = keep[static_cast<int>(s)];
    for (std::size_t i = 0; i < k.size(); ++i) {
      if (Since(t0) > budget_seconds) {
        ex.minimal = false;
        break;
      }
      k[i] = false;
      if (realizable(game_of())) k[i] = true;
    }
  }
  for (Section s : {Section::kSysInit, Section::kSysTrans, Section::kSysLiveness}) {
    const auto& k = keep[static_cast<int>(s)];
    for (std::size_t i = 0; i < k.size(); ++i) {
      if (k[i]) ex.core.push_back({s, static_cast<int>(i)});
    }
  }
  // how the environment wins against the core
  const Game core = game_of();
  {
    SynthesisOptions o = options;
    EnvSolver env(sg, core, o);
    env.Run();
    bool truncated = false;
    ex.counterstrategy = env.Extract(&truncated);
  }
  std::vector<const Property*> live;
  for (std::size_t i = 0; i < spec.section(Section::kSysLiveness).size(); ++i) {
    if (keep[static_cast<int>(Section::kSysLiveness)][i])
      live.push_back(&spec.section(Section::kSysLiveness)[i]);
  }
  std::string text =
      fmt::format("these {} guarantee(s) cannot all be met{}:\n", ex.core.size(),
                  ex.minimal ? " (dropping any one of them makes the specification realizable)"
                             : " (search stopped at its time budget: the set may not be minimal)");
  if (ex.core.empty())
    text = "the environment wins even against no system formula but the integer range limits:\n";
  for (const auto& c : ex.core) {
    text += fmt::format("  [{}] {}\n", SectionName(c.section),
                        Located(spec.section(c.section)[static_cast<std::size_t>(c.index)]));
  }
  text += "an environment behaviour that defeats them:\n";
  text += DescribeRun(spec, *ex.counterstrategy, live);
  ex.text = std::move(text);
  return ex;
}

}  // namespace rampart::synth
