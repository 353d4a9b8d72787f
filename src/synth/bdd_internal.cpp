#include "synth/bdd_internal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <map>
#include <set>
#include <unordered_set>

#include "rampart/common/error.hpp"
#include "rampart/synth/synthesis.hpp"

// kernel.c of BuDDy 2.4 exports it; bdd.h does not declare it
extern "C" void bdd_noderesize(int);

namespace rampart::synth::internal {

namespace {

std::mutex& BuddyMutex() {
  static std::mutex m;
  return m;
}

// BuDDy garbage-collects when its node table is full, and every collection empties the operation
// caches. Those caches are what makes the later iterations of a fixpoint cheap (each cox shares
// most of its subproblems with the previous one), so a collection in the middle of a long fixpoint
// costs about one iteration computed from scratch. A large table avoids collections but costs its
// set-up whether the spec needs it or not: about 92 bytes per node with the caches, written when
// allocated, and fresh memory is dear (on the 2-core virtual machines of docs/PERFORMANCE.md about
// 0.25 s of CPU per 100 MB). GrowthTarget (bdd_internal.hpp) is the policy; kMinFreePercent is
// BuDDy's own rule where that does not grow the table (from kLateGrowCap on).
constexpr int kInitialNodes = 1 << 16;
constexpr int kGrowCap = 1 << 22;
constexpr int kLateGrowCap = 1 << 24;
constexpr double kLateSeconds = 0.25;
constexpr int kMinFreePercent = 30;

struct GrowthState {
  double start_cpu = 0;
  bool active = false;   // off while dynamic reordering is on (its collections are not makenode's)
  bool growing = false;  // inside OnGbc's own resizes
  bool pending = false;  // OnGbc asked bdd_makenode for its one doubling
  int max_nodes = 0;     // 0: no limit
  long max_memory_mb = 0;
};
GrowthState g_growth;

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Called by bdd_gbc before (pre = 1) and after (pre = 0) a collection. bdd_makenode, the
// collection's caller, then doubles the table if at most "minfreenodes" per cent is free, and
// rehashes the node it is making. Growing further here is safe only together with that doubling
// (which recomputes the pending node's hash), hence minfreenodes = 100 whenever this grows;
// OnResize restores BuDDy's rule at that doubling.
void OnGbc(int pre, bddGbcStat* st) {
  if (pre || !g_growth.active) return;
  bdd_setminfreenodes(kMinFreePercent);
  if (g_growth.max_nodes > 0 && st->nodes >= g_growth.max_nodes - g_growth.max_nodes / 64 &&
      10L * st->freenodes < st->nodes) {
    // at the bound and collecting more and more often: give up. The exception unwinds through
    // BuDDy's C frames (compiled with unwind tables on this platform); what it leaves behind is
    // only ever shut down.
    g_growth.active = false;
    throw MemoryLimitError(g_growth.max_memory_mb);
  }
  const bool late = ThreadCpuSeconds() - g_growth.start_cpu >= kLateSeconds;
  const long target = GrowthTarget(st->nodes, st->freenodes, late, g_growth.max_nodes);
  if (target == 0) return;
  g_growth.growing = true;
  for (;;) {
    const long n = bdd_getallocnum();
    if (2 * n >= target - target / 64) break;  // (primes again)
    bdd_noderesize(1);
    if (bdd_getallocnum() <= n) break;  // at the node limit
  }
  g_growth.growing = false;
  g_growth.pending = true;
  bdd_setminfreenodes(100);
}

void OnResize(int, int) {
  if (g_growth.pending && !g_growth.growing) {
    g_growth.pending = false;
    bdd_setminfreenodes(kMinFreePercent);
  }
}

// BuDDy's default error handler prints and calls exit(); errors here mean a bug (or memory
// exhaustion), which we report as such. Throwing through BuDDy's C frames is not safe, so print and
// abort.
void OnBuddyError(int code) {
  if ((code == BDD_NODENUM || code == BDD_MEMORY) && g_growth.max_nodes > 0) {
    g_growth.active = false;
    throw MemoryLimitError(g_growth.max_memory_mb);
  }
  std::fprintf(stderr, "rampart: internal error in BuDDy: %s\n", bdd_errstring(code));
  std::abort();
}

}  // namespace

long GrowthTarget(long nodes, long free_nodes, bool late, long max_nodes) {
  // (BuDDy rounds sizes to primes, so a table grown to a cap may be a little under it)
  if (nodes >= kLateGrowCap - kLateGrowCap / 64) return 0;
  // a collection that freed most of the table is cheap and needs no growth: more than half of it
  // early on, more than three quarters once the game has run a while (its fixpoint is then likely
  // to run much longer, and each later collection costs an iteration from scratch)
  if (late ? 4 * free_nodes > 3 * nodes : 2 * free_nodes > nodes) return 0;
  // ×4 up to kGrowCap; from there only late, in steps of kGrowCap (BuDDy's largest single
  // increase): a fixpoint that fills a table of 4 M nodes runs long, and each collection of a
  // full table empties the caches, so the next iteration creates its nodes again from scratch
  long target = std::min<long>(4 * nodes, kGrowCap);
  if (nodes >= kGrowCap - kGrowCap / 64) {
    if (!late) return 0;
    target = std::min<long>(nodes + kGrowCap, kLateGrowCap);
  }
  if (max_nodes > 0) target = std::min(target, max_nodes);
  return target > nodes ? target : 0;
}

BddManager::BddManager(int num_vars, long max_memory_mb) : lock_(BuddyMutex()) {
  // the operation caches are sized with the table (one entry per 2 nodes), from the start
  bdd_init(kInitialNodes, kInitialNodes / 2);
  bdd_clear_error();
  bdd_error_hook(OnBuddyError);
  bdd_gbc_hook(OnGbc);
  bdd_resize_hook(OnResize);
  bdd_reorder_verbose(0);
  bdd_setmaxincrease(kGrowCap);
  bdd_setminfreenodes(kMinFreePercent);
  // a small cache makes the fixpoints several times slower (docs/PERFORMANCE.md)
  bdd_setcacheratio(2);
  bdd_setvarnum(num_vars < 2 ? 2 : num_vars);
  g_growth = GrowthState{};
  if (max_memory_mb > 0) {
    // a node is 20 bytes, and each of BuDDy's six operation caches holds one 24-byte entry per
    // two nodes: 92 bytes per node
    const long nodes = std::max(max_memory_mb * (1L << 20) / 92, 2L * kInitialNodes);
    g_growth.max_nodes = static_cast<int>(std::min(nodes, 1L << 30));
    g_growth.max_memory_mb = max_memory_mb;
    bdd_setmaxnodenum(g_growth.max_nodes);
  }
  g_growth.start_cpu = ThreadCpuSeconds();
  g_growth.active = true;
}

BddManager::~BddManager() {
  g_growth.active = false;
  SetWorkLimit(0);
  bdd_autoreorder(BDD_REORDER_NONE);
  bdd_done();
}

void BddManager::EnableReordering() {
  const int n = bdd_varnum();
  for (int v = 0; v + 1 < n; v += 2) bdd_intaddvarblock(v, v + 1, BDD_REORDER_FIXED);
  g_growth.active = false;
  bdd_setminfreenodes(kMinFreePercent);
  bdd_autoreorder(BDD_REORDER_SIFT);
}

void BddManager::DisableReordering() { bdd_autoreorder(BDD_REORDER_NONE); }

long BddManager::NodesInUse() const { return bdd_getnodenum(); }

long BddManager::NodesProduced() {
  bddStat st{};
  bdd_stats(&st);
  return st.produced;
}

void BddManager::Collect() {
  const bool was_active = g_growth.active;
  g_growth.active = false;
  bdd_gbc();
  g_growth.active = was_active;
}

void BddManager::SetOrder(const std::vector<int>& levels) {
  // reordering collects and resizes on its own terms; OnGbc's growth must stay out of it
  const bool was_active = g_growth.active;
  g_growth.active = false;
  bdd_setminfreenodes(kMinFreePercent);
  bdd_setvarorder(const_cast<int*>(levels.data()));
  g_growth.active = was_active;
}

namespace {
void CollectVars(const Formula& f, std::unordered_set<const void*>* seen, std::set<int>* vars);
void CollectIntVars(const IntExpr& e, std::unordered_set<const void*>* seen, std::set<int>* vars) {
  if (!seen->insert(e.id()).second) return;
  if (e.kind() == IntExpr::Kind::kVar) vars->insert(e.var());
  if (e.kind() == IntExpr::Kind::kAdd) {
    CollectIntVars(e.lhs(), seen, vars);
    CollectIntVars(e.rhs(), seen, vars);
  }
}
void CollectVars(const Formula& f, std::unordered_set<const void*>* seen, std::set<int>* vars) {
  if (!seen->insert(f.id()).second) return;
  switch (f.kind()) {
    case Formula::Kind::kTrue:
    case Formula::Kind::kFalse:
      return;
    case Formula::Kind::kVar:
      vars->insert(f.var());
      return;
    case Formula::Kind::kNot:
      CollectVars(f.lhs(), seen, vars);
      return;
    case Formula::Kind::kCompare:
      CollectIntVars(f.int_lhs(), seen, vars);
      CollectIntVars(f.int_rhs(), seen, vars);
      return;
    default:
      CollectVars(f.lhs(), seen, vars);
      CollectVars(f.rhs(), seen, vars);
  }
}
}  // namespace

namespace {
std::vector<int> Force(int n, const std::vector<std::vector<int>>& edges, int iterations);
}  // namespace

std::vector<int> ForceOrder(const Specification& spec, int iterations) {
  const int n = static_cast<int>(spec.variables().size());
  std::vector<std::vector<int>> edges;
  for (int s = 0; s < kNumSections; ++s) {
    for (const Property& p : spec.section(static_cast<Section>(s))) {
      std::unordered_set<const void*> seen;
      std::set<int> vars;
      CollectVars(p.formula, &seen, &vars);
      if (vars.size() >= 2) edges.emplace_back(vars.begin(), vars.end());
    }
  }
  return Force(n, edges, iterations);
}

namespace {
// FORCE over n items and hyperedges: the permutation of items after the given rounds
std::vector<int> Force(int n, const std::vector<std::vector<int>>& edges, int iterations) {
  std::vector<double> pos(static_cast<std::size_t>(n));
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    pos[static_cast<std::size_t>(v)] = v;
    order[static_cast<std::size_t>(v)] = v;
  }
  for (int it = 0; it < iterations && !edges.empty(); ++it) {
    std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
    std::vector<int> count(static_cast<std::size_t>(n), 0);
    for (const auto& e : edges) {
      double cog = 0;
      for (int v : e) cog += pos[static_cast<std::size_t>(v)];
      cog /= static_cast<double>(e.size());
      for (int v : e) {
        sum[static_cast<std::size_t>(v)] += cog;
        ++count[static_cast<std::size_t>(v)];
      }
    }
    std::vector<double> target(static_cast<std::size_t>(n));
    for (int v = 0; v < n; ++v) {
      const auto vs = static_cast<std::size_t>(v);
      target[vs] = count[vs] ? sum[vs] / count[vs] : pos[vs];
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return target[static_cast<std::size_t>(a)] < target[static_cast<std::size_t>(b)];
    });
    for (int r = 0; r < n; ++r)
      pos[static_cast<std::size_t>(order[static_cast<std::size_t>(r)])] = r;
  }
  return order;
}

// The words of the specification (docs/synth.md): an integer variable's bits, least significant
// first, or the Booleans `x@0.lo.hi`, `x@1`, … that slugs' compiler makes of an integer `x`.
struct Words {
  std::vector<std::vector<int>> bits;    // per word: encoding bits, least significant first
  std::vector<std::vector<int>> of_var;  // per variable: its words (one, or none if 0 bits)
};

Words FindWords(const Specification& spec, const std::vector<int>& first_bit) {
  Words w;
  w.of_var.resize(spec.variables().size());
  std::unordered_map<std::string, int> by_base;
  std::vector<std::vector<std::pair<long, int>>> slugs_bits;  // per word: (index, bit)
  for (std::size_t v = 0; v < spec.variables().size(); ++v) {
    const Variable& var = spec.variables()[v];
    const int nb = var.NumBits();
    if (nb == 0) continue;
    const std::size_t at = var.name.find('@');
    if (var.kind == Variable::Kind::kBoolean && at != std::string::npos && at > 0 &&
        at + 1 < var.name.size() && std::isdigit(static_cast<unsigned char>(var.name[at + 1]))) {
      const std::string base =
          var.name.substr(0, at) + (var.owner == Player::kEnvironment ? "/e" : "/s");
      const long index = std::strtol(var.name.c_str() + at + 1, nullptr, 10);
      auto [it, fresh] = by_base.emplace(base, static_cast<int>(slugs_bits.size()));
      if (fresh) slugs_bits.emplace_back();
      slugs_bits[static_cast<std::size_t>(it->second)].push_back({index, first_bit[v]});
      w.of_var[v].push_back(-1 - it->second);  // resolved below
      continue;
    }
    std::vector<int> bits;
    for (int i = 0; i < nb; ++i) bits.push_back(first_bit[v] + i);
    w.of_var[v].push_back(static_cast<int>(w.bits.size()));
    w.bits.push_back(std::move(bits));
  }
  std::vector<int> slugs_word(slugs_bits.size());
  for (std::size_t k = 0; k < slugs_bits.size(); ++k) {
    std::sort(slugs_bits[k].begin(), slugs_bits[k].end());
    std::vector<int> bits;
    for (const auto& [index, b] : slugs_bits[k]) bits.push_back(b);
    slugs_word[k] = static_cast<int>(w.bits.size());
    w.bits.push_back(std::move(bits));
  }
  for (auto& ws : w.of_var) {
    for (int& x : ws) {
      if (x < 0) x = slugs_word[static_cast<std::size_t>(-1 - x)];
    }
  }
  return w;
}

// Per AST node (memoised by identity): the sorted words it mentions; counts the node towards the
// pair when it mentions exactly two words of equal width (≥ 2 bits).
class PairCounter {
 public:
  PairCounter(const Words& w) : w_(w) {}
  const std::vector<int>& Of(const Formula& f) {
    const auto it = memo_.find(f.id());
    if (it != memo_.end()) return it->second;
    std::vector<int> r;
    switch (f.kind()) {
      case Formula::Kind::kTrue:
      case Formula::Kind::kFalse:
        break;
      case Formula::Kind::kVar:
        r = w_.of_var[static_cast<std::size_t>(f.var())];
        break;
      case Formula::Kind::kNot:
        r = Of(f.lhs());
        break;
      case Formula::Kind::kCompare:
        r = Merge(OfInt(f.int_lhs()), OfInt(f.int_rhs()));
        break;
      default:
        r = Merge(Of(f.lhs()), Of(f.rhs()));
    }
    Count(r);
    return memo_.emplace(f.id(), std::move(r)).first->second;
  }
  std::map<std::pair<int, int>, int> pairs;

 private:
  std::vector<int> OfInt(const IntExpr& e) {
    if (e.kind() == IntExpr::Kind::kVar) return w_.of_var[static_cast<std::size_t>(e.var())];
    if (e.kind() == IntExpr::Kind::kAdd) return Merge(OfInt(e.lhs()), OfInt(e.rhs()));
    return {};
  }
  static std::vector<int> Merge(const std::vector<int>& a, const std::vector<int>& b) {
    std::vector<int> r;
    std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(r));
    return r;
  }
  void Count(const std::vector<int>& ws) {
    int multi[2];
    int n = 0;
    for (int x : ws) {
      if (w_.bits[static_cast<std::size_t>(x)].size() < 2) continue;
      if (n == 2) return;
      multi[n++] = x;
    }
    if (n == 2 && w_.bits[static_cast<std::size_t>(multi[0])].size() ==
                      w_.bits[static_cast<std::size_t>(multi[1])].size()) {
      ++pairs[{multi[0], multi[1]}];
    }
  }
  const Words& w_;
  std::unordered_map<const void*, std::vector<int>> memo_;
};
}  // namespace

std::vector<int> WordInterleavedOrder(const Specification& spec, const std::vector<int>& first_bit,
                                      int iterations) {
  const Words w = FindWords(spec, first_bit);
  const int nw = static_cast<int>(w.bits.size());
  PairCounter counter(w);
  for (int s = 0; s < kNumSections; ++s) {
    for (const Property& p : spec.section(static_cast<Section>(s))) counter.Of(p.formula);
  }
  // greedy matching, most shared subformulas first
  std::vector<std::pair<int, std::pair<int, int>>> ranked;
  for (const auto& [pr, c] : counter.pairs) ranked.push_back({-c, pr});
  std::sort(ranked.begin(), ranked.end());
  std::vector<int> bundle_of(static_cast<std::size_t>(nw), -1);
  std::vector<std::vector<int>> bundles;  // words
  for (const auto& [c, pr] : ranked) {
    const auto a = static_cast<std::size_t>(pr.first), b = static_cast<std::size_t>(pr.second);
    if (bundle_of[a] >= 0 || bundle_of[b] >= 0) continue;
    bundle_of[a] = bundle_of[b] = static_cast<int>(bundles.size());
    bundles.push_back({pr.first, pr.second});
  }
  for (int x = 0; x < nw; ++x) {
    if (bundle_of[static_cast<std::size_t>(x)] >= 0) continue;
    bundle_of[static_cast<std::size_t>(x)] = static_cast<int>(bundles.size());
    bundles.push_back({x});
  }
  // FORCE over bundles, hyperedges = the top-level conjuncts of every formula
  std::vector<std::vector<int>> edges;
  std::vector<const Formula*> stack;
  for (int s = 0; s < kNumSections; ++s) {
    for (const Property& p : spec.section(static_cast<Section>(s))) {
      stack.assign(1, &p.formula);
      std::unordered_set<const void*> seen;  // shared conjunctions are split once
      while (!stack.empty()) {
        const Formula* f = stack.back();
        stack.pop_back();
        if (!seen.insert(f->id()).second) continue;
        if (f->kind() == Formula::Kind::kAnd) {
          stack.push_back(&f->lhs());
          stack.push_back(&f->rhs());
          continue;
        }
        std::set<int> bs;
        for (int x : counter.Of(*f)) bs.insert(bundle_of[static_cast<std::size_t>(x)]);
        if (bs.size() >= 2) edges.emplace_back(bs.begin(), bs.end());
      }
    }
  }
  std::vector<int> order;
  for (int b : Force(static_cast<int>(bundles.size()), edges, iterations)) {
    const auto& ws = bundles[static_cast<std::size_t>(b)];
    std::size_t width = 0;
    for (int x : ws) width = std::max(width, w.bits[static_cast<std::size_t>(x)].size());
    // most significant bits first: sets over two coordinates that depend on their difference and
    // on the walls, such as moving_obstacle's winning region, are smaller that way (24x24_7: 21 K
    // nodes against 48 K least significant first; docs/PERFORMANCE.md)
    for (std::size_t i = width; i-- > 0;) {
      for (int x : ws) {
        const auto& bits = w.bits[static_cast<std::size_t>(x)];
        if (i < bits.size()) order.push_back(bits[i]);
      }
    }
  }
  return order;
}

namespace {
int CountBits(const Specification& spec) {
  int n = 0;
  for (const auto& v : spec.variables()) n += v.NumBits();
  return n;
}
}  // namespace

std::vector<int> WordGroupedOrder(const Specification& spec, const std::vector<int>& first_bit,
                                  int iterations) {
  const Words w = FindWords(spec, first_bit);
  // each word at the mean position its variables have in the FORCE order of the variables
  const std::vector<int> force = ForceOrder(spec, iterations);
  std::vector<double> pos_of_bit(static_cast<std::size_t>(CountBits(spec)));
  for (std::size_t r = 0; r < force.size(); ++r) {
    const int v = force[r];
    for (int i = 0; i < spec.variable(v).NumBits(); ++i)
      pos_of_bit[static_cast<std::size_t>(first_bit[static_cast<std::size_t>(v)] + i)] =
          static_cast<double>(r);
  }
  std::vector<std::pair<double, int>> keyed;
  for (std::size_t x = 0; x < w.bits.size(); ++x) {
    double sum = 0;
    for (int b : w.bits[x]) sum += pos_of_bit[static_cast<std::size_t>(b)];
    keyed.push_back({sum / static_cast<double>(w.bits[x].size()), static_cast<int>(x)});
  }
  std::stable_sort(keyed.begin(), keyed.end());
  std::vector<int> order;
  for (const auto& [key, x] : keyed) {
    // most significant bit first, as in the interleaved order: the two orders then differ only by
    // the interleaving, and moving between them leaves each word's bits in place
    const auto& bits = w.bits[static_cast<std::size_t>(x)];
    order.insert(order.end(), bits.rbegin(), bits.rend());
  }
  return order;
}

// --- encoding
// ---------------------------------------------------------------------------------------

SymbolicGame::SymbolicGame(const Specification& spec, bool reordering, bool static_order,
                           bool interleave_words, long max_memory_mb)
    : mgr_(std::make_unique<BddManager>(2 * CountBits(spec), max_memory_mb)),
      spec_(spec),
      bits_(EncodingBits(spec)) {
  spec.Validate();
  std::set<std::string> names;
  for (const auto& b : bits_) {
    if (!names.insert(b.name).second) {
      throw InputError(
          spec.variable(b.variable).where,
          fmt::format("encoding bit '{}' of variable '{}' clashes with another variable's "
                      "name",
                      b.name, spec.variable(b.variable).name));
    }
  }
  int k = 0;
  for (const auto& v : spec.variables()) {
    first_bit_.push_back(k);
    k += v.NumBits();
  }
  if (static_order && num_bits() > 1) {
    // both orders put each current variable directly above its next copy. Interleaved: levels
    // follow the FORCE order of the bundles of words. Grouped: each word's bits together, most
    // significant first, the words in the FORCE order of the variables (WordGroupedOrder).
    for (int b : WordInterleavedOrder(spec, first_bit_)) {
      interleaved_levels_.push_back(Cur(b));
      interleaved_levels_.push_back(Next(b));
    }
    for (int b : WordGroupedOrder(spec, first_bit_)) {
      grouped_levels_.push_back(Cur(b));
      grouped_levels_.push_back(Next(b));
    }
    order_ = interleave_words ? Order::kInterleaved : Order::kGrouped;
    bdd_setvarorder((order_ == Order::kInterleaved ? interleaved_levels_ : grouped_levels_).data());
  }
  encoder_ = std::make_unique<FormulaEncoder>(spec, first_bit_);
  to_next_ = bdd_newpair();
  to_cur_ = bdd_newpair();
  cur_in = cur_out = next_in = next_out = bddtrue;
  for (int b = 0; b < num_bits(); ++b) {
    bdd_setpair(to_next_, Cur(b), Next(b));
    bdd_setpair(to_cur_, Next(b), Cur(b));
    if (bits_[static_cast<std::size_t>(b)].owner == Player::kEnvironment) {
      cur_in &= bdd_ithvar(Cur(b));
      next_in &= bdd_ithvar(Next(b));
    } else {
      cur_out &= bdd_ithvar(Cur(b));
      next_out &= bdd_ithvar(Next(b));
    }
  }
  cur_all = cur_in & cur_out;
  next_all = next_in & next_out;
  if (reordering) mgr_->EnableReordering();
}

std::vector<std::vector<int>> SymbolicGame::Words() const {
  return FindWords(spec_, first_bit_).bits;
}

void SymbolicGame::UseOrder(Order o) {
  if (o == order_ || !HasAlternativeOrder()) return;
  mgr_->SetOrder(o == Order::kInterleaved ? interleaved_levels_ : grouped_levels_);
  order_ = o;
}

SymbolicGame::~SymbolicGame() {
  encoder_.reset();
  bdd_freepair(to_next_);
  bdd_freepair(to_cur_);
}

FormulaEncoder::FormulaEncoder(const Specification& spec, std::vector<int> first_bit)
    : spec_(spec), first_bit_(std::move(first_bit)) {}

bdd SymbolicGame::Encode(const Formula& f) { return encoder_->Encode(f); }

FormulaEncoder SymbolicGame::EncoderFor(const Specification& other) const {
  std::unordered_map<std::string, int> index;
  for (std::size_t b = 0; b < bits_.size(); ++b) index[bits_[b].name] = static_cast<int>(b);
  std::vector<int> first;
  for (const Variable& v : other.variables()) {
    const auto names = v.BitNames();
    int f = -1;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto it = index.find(names[k]);
      RAMPART_THROW_IF(it == index.end(), v.where,
                       "encoding bit '{}' of '{}' is not in the other specification", names[k],
                       v.name);
      if (k == 0) f = it->second;
      RAMPART_THROW_IF(it->second != f + static_cast<int>(k), v.where,
                       "the encoding bits of '{}' are not consecutive in the other specification",
                       v.name);
    }
    first.push_back(f < 0 ? 0 : f);
  }
  return FormulaEncoder(other, std::move(first));
}

bdd FormulaEncoder::Encode(const Formula& f) {
  const auto it = memo_.find(f.id());
  if (it != memo_.end()) return it->second;
  bdd r;
  switch (f.kind()) {
    case Formula::Kind::kTrue:
      r = bddtrue;
      break;
    case Formula::Kind::kFalse:
      r = bddfalse;
      break;
    case Formula::Kind::kVar: {
      const int b = first_bit_[static_cast<std::size_t>(f.var())];
      r = bdd_ithvar(f.primed() ? SymbolicGame::Next(b) : SymbolicGame::Cur(b));
      break;
    }
    case Formula::Kind::kNot:
      r = !Encode(f.lhs());
      break;
    case Formula::Kind::kAnd:
      r = Encode(f.lhs()) & Encode(f.rhs());
      break;
    case Formula::Kind::kOr:
      r = Encode(f.lhs()) | Encode(f.rhs());
      break;
    case Formula::Kind::kXor:
      r = Encode(f.lhs()) ^ Encode(f.rhs());
      break;
    case Formula::Kind::kImplies:
      r = bdd_imp(Encode(f.lhs()), Encode(f.rhs()));
      break;
    case Formula::Kind::kIff:
      r = bdd_biimp(Encode(f.lhs()), Encode(f.rhs()));
      break;
    case Formula::Kind::kCompare: {
      std::vector<bdd> a = EncodeInt(f.int_lhs());
      std::vector<bdd> b = EncodeInt(f.int_rhs());
      const std::size_t w = std::max(a.size(), b.size());
      a.resize(w, bddfalse);
      b.resize(w, bddfalse);
      const CompareOp op = f.compare_op();
      if (op == CompareOp::kEq || op == CompareOp::kNe) {
        bdd eq = bddtrue;
        for (std::size_t i = 0; i < w; ++i) eq &= bdd_biimp(a[i], b[i]);
        r = op == CompareOp::kEq ? eq : !eq;
      } else {
        // lhs < rhs (or <=), scanning from the least significant bit: at each bit the higher bit
        // decides unless the two are equal there.
        const bool swap = op == CompareOp::kGt || op == CompareOp::kGe;
        const bool strict = op == CompareOp::kLt || op == CompareOp::kGt;
        const std::vector<bdd>& x = swap ? b : a;
        const std::vector<bdd>& y = swap ? a : b;
        bdd lt = strict ? bddfalse : bddtrue;
        for (std::size_t i = 0; i < w; ++i) lt = ((!x[i]) & y[i]) | (bdd_biimp(x[i], y[i]) & lt);
        r = lt;
      }
      break;
    }
  }
  memo_.emplace(f.id(), r);
  return r;
}

std::vector<bdd> FormulaEncoder::EncodeInt(const IntExpr& e) {
  const auto it = int_memo_.find(e.id());
  if (it != int_memo_.end()) return it->second;
  std::vector<bdd> r;
  auto constant = [](std::int64_t v) {
    std::vector<bdd> bitsv;
    while (v > 0) {
      bitsv.push_back((v & 1) ? bddtrue : bddfalse);
      v >>= 1;
    }
    return bitsv;
  };
  auto add = [](std::vector<bdd> a, std::vector<bdd> b) {
    const std::size_t w = std::max(a.size(), b.size());
    a.resize(w, bddfalse);
    b.resize(w, bddfalse);
    std::vector<bdd> s;
    bdd carry = bddfalse;
    for (std::size_t i = 0; i < w; ++i) {
      s.push_back(a[i] ^ b[i] ^ carry);
      carry = (a[i] & b[i]) | (carry & (a[i] | b[i]));
    }
    s.push_back(carry);
    return s;
  };
  switch (e.kind()) {
    case IntExpr::Kind::kConst:
      r = constant(e.value());
      break;
    case IntExpr::Kind::kVar: {
      const Variable& v = spec_.variable(e.var());
      const int b0 = first_bit_[static_cast<std::size_t>(e.var())];
      for (int i = 0; i < v.NumBits(); ++i)
        r.push_back(
            bdd_ithvar(e.primed() ? SymbolicGame::Next(b0 + i) : SymbolicGame::Cur(b0 + i)));
      if (v.lo != 0) r = add(r, constant(v.lo));
      break;
    }
    case IntExpr::Kind::kAdd:
      r = add(EncodeInt(e.lhs()), EncodeInt(e.rhs()));
      break;
  }
  int_memo_.emplace(e.id(), r);
  return r;
}

bdd FormulaEncoder::RangeLimits(Player owner, bool next) const {
  bdd all = bddtrue;
  for (const bdd& limit : RangeLimitList(owner, next)) all &= limit;
  return all;
}

std::vector<bdd> FormulaEncoder::RangeLimitList(Player owner, bool next) const {
  std::vector<bdd> all;
  for (std::size_t vi = 0; vi < spec_.variables().size(); ++vi) {
    const Variable& v = spec_.variables()[vi];
    if (v.owner != owner || v.kind != Variable::Kind::kInteger) continue;
    const int n = v.NumBits();
    const std::uint64_t count = static_cast<std::uint64_t>(v.hi - v.lo) + 1;
    if (n < 64 && (std::uint64_t{1} << n) == count) continue;
    // offset < count, from the least significant bit up (slugs' construction)
    bdd lt = bddfalse;
    for (int i = 0; i < n; ++i) {
      const int b = first_bit_[vi] + i;
      const bdd x = bdd_ithvar(next ? SymbolicGame::Next(b) : SymbolicGame::Cur(b));
      lt = ((count >> i) & 1) ? ((!x) | lt) : ((!x) & lt);
    }
    all.push_back(lt);
  }
  return all;
}

bdd SymbolicGame::CurCube(const std::vector<bool>& values) const {
  bdd c = bddtrue;
  for (int b = num_bits() - 1; b >= 0; --b) {
    c &= values[static_cast<std::size_t>(b)] ? bdd_ithvar(Cur(b)) : bdd_nithvar(Cur(b));
  }
  return c;
}

bdd SymbolicGame::NextCube(const std::vector<bool>& values, std::optional<Player> owner) const {
  bdd c = bddtrue;
  for (int b = num_bits() - 1; b >= 0; --b) {
    if (owner && bits_[static_cast<std::size_t>(b)].owner != *owner) continue;
    c &= values[static_cast<std::size_t>(b)] ? bdd_ithvar(Next(b)) : bdd_nithvar(Next(b));
  }
  return c;
}

void SymbolicGame::ReadCube(const bdd& cube, bool next, std::vector<bool>* values) const {
  values->assign(bits_.size(), false);
  bdd n = cube;
  while (n != bddtrue && n != bddfalse) {
    const int v = bdd_var(n);
    const bdd lo = bdd_low(n);
    const bool one = lo == bddfalse;
    if ((v % 2 == 1) == next) (*values)[static_cast<std::size_t>(v / 2)] = one;
    n = one ? bdd_high(n) : lo;
  }
}

// --- partitioned relations
// ------------------------------------------------------------------------

namespace {
// The variables of @p f that are in Q, by a walk over its nodes. (BuDDy's bdd_support keeps a
// static buffer that bdd_done frees without forgetting it, so it crashes in the second BuDDy
// session of a process.)
std::vector<int> SupportIn(const bdd& f, const std::vector<bool>& in_q) {
  std::vector<bool> seen_var(in_q.size(), false);
  std::unordered_set<int> seen;
  std::vector<bdd> todo{f};
  while (!todo.empty()) {
    const bdd n = todo.back();
    todo.pop_back();
    if (n == bddtrue || n == bddfalse || !seen.insert(n.id()).second) continue;
    seen_var[static_cast<std::size_t>(bdd_var(n))] = true;
    todo.push_back(bdd_low(n));
    todo.push_back(bdd_high(n));
  }
  std::vector<int> r;
  for (std::size_t v = 0; v < in_q.size(); ++v) {
    if (seen_var[v] && in_q[v]) r.push_back(static_cast<int>(v));
  }
  return r;
}
}  // namespace

ConjunctivePartition::ConjunctivePartition(const std::vector<bdd>& conjuncts, const bdd& quantified,
                                           int cluster_nodes)
    : quantified_(quantified) {
  const auto nv = static_cast<std::size_t>(bdd_varnum());
  std::vector<bool> in_q(nv, false);
  {
    int* vars = nullptr;
    int n = 0;
    bdd_scanset(quantified, vars, n);
    for (int i = 0; i < n; ++i) in_q[static_cast<std::size_t>(vars[i])] = true;
    std::free(vars);
  }
  std::vector<bdd> cs;
  for (const bdd& c : conjuncts) {
    if (c == bddfalse) {
      cs.assign(1, bddfalse);
      break;
    }
    if (c != bddtrue) cs.push_back(c);
  }
  const std::size_t m = cs.size();
  std::vector<std::vector<int>> sup(m);
  // occurrences of each Q-variable among the conjuncts not yet scheduled
  std::vector<int> occ(nv, 0);
  for (std::size_t k = 0; k < m; ++k) {
    sup[k] = SupportIn(cs[k], in_q);
    for (int v : sup[k]) ++occ[static_cast<std::size_t>(v)];
  }
  // greedy schedule: most variables freed, then fewest variables brought in, then the most
  // already in play (keeps related conjuncts together)
  std::vector<bool> used(m, false), live(nv, false);
  std::vector<std::size_t> order;
  for (std::size_t step = 0; step < m; ++step) {
    std::size_t best = m;
    long best_score = 0;
    for (std::size_t k = 0; k < m; ++k) {
      if (used[k]) continue;
      long freed = 0, fresh = 0, overlap = 0;
      for (int v : sup[k]) {
        const auto vs = static_cast<std::size_t>(v);
        if (occ[vs] == 1) ++freed;
        if (live[vs]) {
          ++overlap;
        } else {
          ++fresh;
        }
      }
      const long score = 10000 * freed - 100 * fresh + overlap;
      if (best == m || score > best_score) {
        best = k;
        best_score = score;
      }
    }
    used[best] = true;
    order.push_back(best);
    for (int v : sup[best]) {
      --occ[static_cast<std::size_t>(v)];
      live[static_cast<std::size_t>(v)] = true;
    }
  }
  // clusters: consecutive conjuncts of the schedule while the conjunction stays small
  bdd cur = bddtrue;
  bool open = false;
  for (std::size_t k : order) {
    if (!open) {
      cur = cs[k];
      open = true;
      continue;
    }
    if (cluster_nodes <= 0) {
      clusters_.push_back(cur);
      cur = cs[k];
      continue;
    }
    const bdd merged = cur & cs[k];
    if (bdd_nodecount(merged) > cluster_nodes) {
      clusters_.push_back(cur);
      cur = cs[k];
    } else {
      cur = merged;
    }
  }
  if (open) clusters_.push_back(cur);
  // each Q-variable goes with the last cluster that mentions it
  std::vector<int> last(nv, -1);
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    for (int v : SupportIn(clusters_[k], in_q))
      last[static_cast<std::size_t>(v)] = static_cast<int>(k);
  }
  cubes_.assign(clusters_.size(), bddtrue);
  for (std::size_t v = 0; v < nv; ++v) {
    if (!in_q[v]) continue;
    if (last[v] < 0) {
      unused_ &= bdd_ithvar(static_cast<int>(v));
    } else {
      cubes_[static_cast<std::size_t>(last[v])] &= bdd_ithvar(static_cast<int>(v));
    }
  }
}

namespace {
long g_work_limit = 0;
}  // namespace

void SetWorkLimit(long produced) { g_work_limit = produced; }

void CheckWorkLimit() {
  if (g_work_limit > 0 && BddManager::NodesProduced() > g_work_limit) throw WorkLimitReached{};
}

bdd ConjunctivePartition::AndExists(const bdd& t) const {
  if (clusters_.empty()) return bdd_exist(t, quantified_);
  bdd acc = bdd_exist(t, unused_);
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    CheckWorkLimit();
    acc = bdd_appex(acc, clusters_[k], bddop_and, cubes_[k]);
  }
  return acc;
}

bdd ConjunctivePartition::ImpliesForall(const bdd& t) const {
  if (clusters_.empty()) return bdd_forall(t, quantified_);
  bdd acc = bdd_forall(t, unused_);
  for (std::size_t k = 0; k < clusters_.size(); ++k) {
    CheckWorkLimit();
    acc = bdd_appall(clusters_[k], acc, bddop_imp, cubes_[k]);
  }
  return acc;
}

bdd ConjunctivePartition::Conjoin(const bdd& t) const {
  bdd acc = t;
  for (const bdd& c : clusters_) acc &= c;
  return acc;
}

bdd ConjunctivePartition::Restrict(const bdd& cube) const {
  bdd acc = bddtrue;
  for (const bdd& c : clusters_) acc &= bdd_restrict(c, cube);
  return acc;
}

long ConjunctivePartition::Nodes() const {
  long n = 0;
  for (const bdd& c : clusters_) n += bdd_nodecount(c);
  return n;
}

}  // namespace rampart::synth::internal
