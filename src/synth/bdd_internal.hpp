// BuDDy behind an RAII owner, and the symbolic form of a GR(1) game.
//
// BuDDy keeps one global manager per process (bdd_init/bdd_done) and is not thread-safe. BddManager
// is its only owner: constructing one takes a process-wide lock and initialises BuDDy, destroying
// it shuts BuDDy down and releases the lock. Every `bdd` value must die before its manager, so
// classes hold the manager as their first member.
#pragma once

#include <bdd.h>

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "rampart/synth/spec.hpp"
#include "rampart/synth/strategy.hpp"

namespace rampart::synth::internal {

/**
 * The node table's growth policy, applied after each garbage collection (bdd_internal.cpp names
 * the costs it balances): a table of @p nodes that the collection left with @p free_nodes free
 * grows ×4 — unless the collection freed more than half of it, or more than three quarters once
 * the game has run for a while (@p late: 0.25 s of CPU) — up to 4 M nodes; from there only late,
 * by 4 M nodes a step (under the same three quarters), up to 16 M nodes; always up to
 * @p max_nodes (> 0: the memory bound). Where it does not grow the table, BuDDy's own rule
 * applies (double when less than 30 % is free). @returns the size to grow to, or 0 for none.
 */
long GrowthTarget(long nodes, long free_nodes, bool late, long max_nodes);

class BddManager {
 public:
  /** Initialises BuDDy with @p num_vars variables and a small node table that grows with the
   * game's demand (bdd_internal.cpp names the policy). Blocks while another manager is alive.
   * @p max_memory_mb > 0 bounds the node table and its caches: when a garbage collection at that
   * bound frees less than a tenth of the table, the BuDDy operation under way is abandoned by
   * throwing MemoryLimitError (BuDDy is then fit only for shutdown, which the destructor does). */
  explicit BddManager(int num_vars, long max_memory_mb = 0);
  ~BddManager();
  BddManager(const BddManager&) = delete;
  BddManager& operator=(const BddManager&) = delete;

  /** Makes consecutive pairs (2k, 2k+1) reorder as blocks and turns on automatic sifting. */
  void EnableReordering();
  void DisableReordering();
  long NodesInUse() const;
  /** BDD nodes BuDDy has created since initialisation (a deterministic measure of work). */
  static long NodesProduced();
  /** Moves every live BDD to the variable order @p levels (level → variable) in place: handles,
   * cubes and renaming pairs stay valid; the operation caches are emptied. Not with reordering on.
   */
  void SetOrder(const std::vector<int>& levels);
  /** A garbage collection now (it empties the operation caches), outside the growth policy. */
  void Collect();

 private:
  std::unique_lock<std::mutex> lock_;
};

/** Encodes the formulas of one specification onto a layout of encoding bits (BuDDy variables 2k,
 * 2k+1 for bit k), memoising shared subformulas. */
/**
 * A static variable order for @p spec by the FORCE heuristic (Aloul, Markov, Sakallah 2003): each
 * formula is a hyperedge over the variables it mentions; repeatedly move every variable to the mean
 * centre of gravity of its hyperedges and re-rank. Variables that appear together end up close,
 * which keeps conjunctions of transition constraints small. @returns a permutation of variable
 * indices.
 */
std::vector<int> ForceOrder(const Specification& spec, int iterations = 40);

/**
 * A static order of the encoding bits (indices into EncodingBits) that interleaves related
 * integers. Words are the integers of @p spec — an integer variable, or the Booleans `x@0.lo.hi`,
 * `x@1`, … that slugs' compiler makes of an integer `x`. Two words of equal width are paired when
 * many subformulas mention exactly these two words (e.g. the adder and comparator of `robx <
 * obsx`, or `y0' = y0 + x0'`), greedily, most such subformulas first; a pair's bits are
 * interleaved, most significant first (a_{n-1} b_{n-1} … a_0 b_0), which keeps comparisons and sums
 * linear instead of exponential in the width; a single word's bits also go most significant
 * first. Pairs and single words are then ordered by FORCE over the top-level conjuncts.
 * @p first_bit: per variable, its first encoding bit.
 */
std::vector<int> WordInterleavedOrder(const Specification& spec, const std::vector<int>& first_bit,
                                      int iterations = 40);

/**
 * The grouped static order of the encoding bits: each word (as in WordInterleavedOrder) kept
 * together, most significant bit first, the words ordered by the mean position of their variables
 * in the FORCE order of the variables (ForceOrder).
 */
std::vector<int> WordGroupedOrder(const Specification& spec, const std::vector<int>& first_bit,
                                  int iterations = 40);

class FormulaEncoder {
 public:
  /** @p first_bit: per variable of @p spec, the layout index of its first encoding bit (its bits
   * are consecutive). */
  FormulaEncoder(const Specification& spec, std::vector<int> first_bit);
  bdd Encode(const Formula& f);
  /** The implicit range limits (offset < hi−lo+1) of the integer variables of @p owner, for current
   * or next values. TRUE when every range is a power of two. */
  bdd RangeLimits(Player owner, bool next) const;
  /** The same limits, one BDD per integer variable whose range is not a power of two. */
  std::vector<bdd> RangeLimitList(Player owner, bool next) const;

 private:
  std::vector<bdd> EncodeInt(const IntExpr& e);
  const Specification& spec_;
  std::vector<int> first_bit_;
  std::unordered_map<const void*, bdd> memo_;
  std::unordered_map<const void*, std::vector<bdd>> int_memo_;
};

/**
 * The specification as BDDs. Bit k of the encoding (EncodingBits order) is BuDDy variable 2k for
 * its current value and 2k+1 for its next value: current and next interleaved, so that renaming
 * between them is a shift by one level and the transition relations stay small.
 */
class SymbolicGame {
  // First member: constructed before and destroyed after every bdd below.
  std::unique_ptr<BddManager> mgr_;

 public:
  /** @throws InputError if the specification is invalid or two encoding bits share a name.
   * @p max_memory_mb: BddManager's bound (0: none). */
  explicit SymbolicGame(const Specification& spec, bool reordering = false,
                        bool static_order = false, bool interleave_words = false,
                        long max_memory_mb = 0);
  ~SymbolicGame();
  SymbolicGame(const SymbolicGame&) = delete;
  SymbolicGame& operator=(const SymbolicGame&) = delete;

  const Specification& spec() const { return spec_; }
  const std::vector<EncodingBit>& bits() const { return bits_; }

  /** The two static orders (docs/synth.md): words interleaved, or each word's bits kept
   * together (most significant first); both level → variable, both FORCE-ordered. */
  enum class Order { kInterleaved, kGrouped };
  /** Whether both static orders were computed and differ (the order probe can choose). */
  bool HasAlternativeOrder() const {
    return !interleaved_levels_.empty() && interleaved_levels_ != grouped_levels_;
  }
  Order order() const { return order_; }
  /** Moves every live BDD to @p o (requires HasAlternativeOrder()). */
  void UseOrder(Order o);
  int num_bits() const { return static_cast<int>(bits_.size()); }
  /** The words of the specification (as in WordInterleavedOrder): per word, its encoding bits,
   * least significant first. */
  std::vector<std::vector<int>> Words() const;
  BddManager& manager() { return *mgr_; }

  static int Cur(int bit) { return 2 * bit; }
  static int Next(int bit) { return 2 * bit + 1; }

  /** The BDD of @p f: current values on even variables, next values on odd ones. */
  bdd Encode(const Formula& f);
  /** The implicit range limits of the integer variables of @p owner: for current (init) or next
   * (trans) values. TRUE when every range is a power of two. */
  bdd RangeLimits(Player owner, bool next) { return encoder_->RangeLimits(owner, next); }
  /** RangeLimits split per integer variable (for partitioned transition relations). */
  std::vector<bdd> RangeLimitList(Player owner, bool next) {
    return encoder_->RangeLimitList(owner, next);
  }
  /** An encoder for another specification whose encoding bits carry the same names (e.g. a
   * `.structuredslugs` and the `.slugsin` made of it). @throws InputError if a bit is missing. */
  FormulaEncoder EncoderFor(const Specification& other) const;

  bdd ToNext(const bdd& cur) const { return bdd_replace(cur, to_next_); }
  bdd ToCur(const bdd& next) const { return bdd_replace(next, to_cur_); }

  // Cubes for quantification.
  bdd cur_in, cur_out, cur_all, next_in, next_out, next_all;

  /** A full-valuation cube of the current variables from @p values (EncodingBits order). */
  bdd CurCube(const std::vector<bool>& values) const;
  /** A cube over the next variables of @p owner's bits from @p values. */
  bdd NextCube(const std::vector<bool>& values, std::optional<Player> owner = std::nullopt) const;
  /** Reads a satisfying assignment (a cube from bdd_satoneset) into @p values for the variables it
   * fixes;
   * @p next chooses next (odd) or current (even) variables. Unfixed bits become false. */
  void ReadCube(const bdd& cube, bool next, std::vector<bool>* values) const;

 private:
  const Specification& spec_;
  std::vector<EncodingBit> bits_;
  std::vector<int> first_bit_;  // per variable
  bddPair* to_next_ = nullptr;
  bddPair* to_cur_ = nullptr;
  std::unique_ptr<FormulaEncoder> encoder_;
  std::vector<int> interleaved_levels_, grouped_levels_;
  Order order_ = Order::kGrouped;
};

/**
 * A conjunction ρ = C_1 ∧ … ∧ C_m kept as clusters, with an early-quantification schedule for a set
 * Q of variables (the conjunctively partitioned transition relations of Burch, Clarke, Long 1991;
 * the schedule of Ranjan et al., IWLS 1995). The conjuncts are ordered greedily — next the one that
 * lets the most variables of Q be quantified (no remaining conjunct mentions them), then the one
 * that brings the fewest new ones — and consecutive conjuncts are merged while their conjunction
 * has at most `cluster_nodes` nodes. Variable q ∈ Q is quantified with the last cluster that
 * mentions it, so that
 *
 *     AndExists(t)     = ∃Q. (t ∧ ρ)      = ∃Q_m. (C_m ∧ … ∃Q_1. (C_1 ∧ t))
 *     ImpliesForall(t) = ∀Q. (ρ → t)      = ∀Q_m. (¬C_m ∨ … ∀Q_1. (¬C_1 ∨ t))
 *
 * without ever building ρ whole (valid because no later cluster mentions Q_k).
 */
/** Thrown between BDD operations (never from inside BuDDy) once more nodes than the current work
 * limit have been created; see SetWorkLimit. BuDDy stays consistent. */
struct WorkLimitReached {};
/** From now on, the partition products and the fixpoints throw WorkLimitReached at their next
 * step once BddManager::NodesProduced() exceeds @p produced (0: no limit). */
void SetWorkLimit(long produced);
/** Throws WorkLimitReached if the work limit is set and exceeded. */
void CheckWorkLimit();

class ConjunctivePartition {
 public:
  ConjunctivePartition() = default;
  /** @p quantified: a cube of the variables Q. @p cluster_nodes ≤ 0 keeps every conjunct alone;
   * a huge value conjoins everything (the monolithic relation). */
  ConjunctivePartition(const std::vector<bdd>& conjuncts, const bdd& quantified, int cluster_nodes);

  /** ∃Q. (t ∧ ρ) */
  bdd AndExists(const bdd& t) const;
  /** ∀Q. (ρ → t) */
  bdd ImpliesForall(const bdd& t) const;
  /** t ∧ ρ (no quantification), conjoined cluster by cluster. */
  bdd Conjoin(const bdd& t) const;
  /** ρ with the variables of @p cube fixed (bdd_restrict per cluster, then conjoined). */
  bdd Restrict(const bdd& cube) const;

  const std::vector<bdd>& clusters() const { return clusters_; }
  /** Nodes of the clusters together (shared nodes counted once per cluster). */
  long Nodes() const;

 private:
  std::vector<bdd> clusters_;
  std::vector<bdd> cubes_;  // cubes_[k]: Q-variables last mentioned by cluster k
  bdd quantified_ = bddtrue;
  bdd unused_ = bddtrue;  // Q-variables no cluster mentions
};

}  // namespace rampart::synth::internal
