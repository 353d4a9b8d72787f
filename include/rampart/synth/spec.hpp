/** @file
 * GR(1) specifications as values: variables, a small formula AST, the six formula sections.
 *
 * A GR(1) specification (Piterman, Pnueli, Sa'ar 2006; Bloem et al. 2012) is a game between an
 * environment, which sets the input variables, and a system, which sets the output variables. It
 * reads
 *
 *     (θ_e ∧ □ρ_e ∧ ⋀_i □◇A_i)  →  (θ_s ∧ □ρ_s ∧ ⋀_j □◇G_j)
 *
 * with the initial conditions θ_e (ENV_INIT, over current inputs) and θ_s (SYS_INIT, over current
 * inputs and outputs), the safety conditions ρ_e (ENV_TRANS, over current variables and next
 * inputs) and ρ_s (SYS_TRANS, over current and next variables), and the liveness conditions A_i
 * (ENV_LIVENESS, current and next variables, as slugs allows) and G_j (SYS_LIVENESS, current and
 * next variables). An empty liveness section means a single □◇TRUE, as in slugs.
 *
 * Variables are Boolean or bounded integers `x: lo...hi`. Integers are encoded as slugs encodes
 * them: ⌈log2(hi−lo+1)⌉ bits of the offset x−lo, least significant first, named `x@0.lo.hi`, `x@1`,
 * …; when the range is not a power of two the encoding adds the limit x ≤ hi to the owner's INIT
 * and TRANS sections (see `rampart/synth/encode` in the implementation and
 * tests/data/slugs/README.md).
 *
 * The `task` module builds specifications in code:
 * @code
 *   Specification spec;
 *   const int door = spec.AddBoolean("door_open", Player::kEnvironment);
 *   const int room = spec.AddInteger("room", Player::kSystem, 0, 4);
 *   spec.Add(Section::kSysTrans, Formula::Implies(Formula::Var(door), Formula::Compare(
 *       CompareOp::kEq, IntExpr::Var(room, true), IntExpr::Const(2))));
 *   spec.Add(Section::kSysLiveness, Formula::Compare(CompareOp::kEq, IntExpr::Var(room),
 * IntExpr::Const(0))); spec.Validate();
 * @endcode
 */
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rampart/common/error.hpp"

namespace rampart::synth {

/** Who sets a variable: the environment (inputs) or the system (outputs). */
enum class Player { kEnvironment, kSystem };

/** The six formula sections of a GR(1) specification, in slugs' names. */
enum class Section { kEnvInit, kSysInit, kEnvTrans, kSysTrans, kEnvLiveness, kSysLiveness };
inline constexpr int kNumSections = 6;

/** "ENV_INIT", "SYS_TRANS", …: the section's slugs name without brackets. */
const char* SectionName(Section s);
/** Whether formulas of @p s may refer to next-state values of @p owner's variables. */
bool SectionAllowsPrimed(Section s, Player owner);
/** Whether formulas of @p s may refer to current values of @p owner's variables (ENV_INIT: inputs
 * only). */
bool SectionAllowsCurrent(Section s, Player owner);

/** A declared variable. A Boolean has lo = 0, hi = 1 and kind kBoolean. */
struct Variable {
  enum class Kind { kBoolean, kInteger };
  std::string name;
  Player owner = Player::kEnvironment;
  Kind kind = Kind::kBoolean;
  std::int64_t lo = 0;   ///< smallest value (integers)
  std::int64_t hi = 1;   ///< largest value (integers), lo ≤ hi
  SourceLocation where;  ///< where it was declared, if parsed

  /** Bits of the encoding: 1 for a Boolean, ⌈log2(hi−lo+1)⌉ for an integer (0 when lo = hi). */
  int NumBits() const;
  /** The encoding's bit names: {name} for a Boolean, {"x@0.lo.hi", "x@1", …} for an integer. */
  std::vector<std::string> BitNames() const;
};

/**
 * The deepest formula or integer expression that can be built: the height of its tree, a leaf
 * counting 1 (so `!!a` has depth 3 and a chain `a & b & … ` of n operands depth n). Every recursive
 * pass over formulas (validation, printing, BDD encoding, model checking, destruction of the shared
 * nodes) recurses once per level, so bounding the height bounds their stack use: 1000 levels are
 * far above anything a person writes or slugs' compiler emits, and far below what an 8 MB stack
 * holds, also under AddressSanitizer. The factories below throw FormulaTooDeep rather than build a
 * deeper node; the readers (.slugsin, .structuredslugs, task files) report it at the offending
 * token.
 */
inline constexpr int kMaxFormulaDepth = 1000;

/** A Formula or IntExpr factory was asked for a node deeper than kMaxFormulaDepth. Its message is
 * "formula nested too deeply (limit 1000)"; readers rethrow it with the location. */
class FormulaTooDeep : public InputError {
 public:
  FormulaTooDeep();
  explicit FormulaTooDeep(SourceLocation where);
};

enum class CompareOp { kEq, kNe, kLt, kLe, kGt, kGe };
const char* CompareOpName(CompareOp op);

/** An integer expression: a constant, an integer variable (current or next value), or a sum.
 * Immutable, cheap to copy (shared nodes). */
class IntExpr {
 public:
  enum class Kind { kConst, kVar, kAdd };
  struct Node;

  static IntExpr Const(std::int64_t value);
  /** @p var indexes Specification::variables() and must be an integer variable. */
  static IntExpr Var(int var, bool primed = false);
  /** @throws FormulaTooDeep if the sum would be deeper than kMaxFormulaDepth. */
  static IntExpr Add(IntExpr a, IntExpr b);

  Kind kind() const;
  int depth() const;                              ///< height of the expression tree, 1 for a leaf
  const Node* id() const { return node_.get(); }  ///< identity of the shared node, for memoisation
  std::int64_t value() const;                     ///< kConst
  int var() const;                                ///< kVar
  bool primed() const;                            ///< kVar
  const IntExpr& lhs() const;                     ///< kAdd
  const IntExpr& rhs() const;                     ///< kAdd

 private:
  explicit IntExpr(std::shared_ptr<const Node> n) : node_(std::move(n)) {}
  std::shared_ptr<const Node> node_;
};

/** A propositional formula over current and next values of the variables. Immutable, cheap to copy.
 * The unary and binary factories throw FormulaTooDeep rather than build a formula deeper than
 * kMaxFormulaDepth. */
class Formula {
 public:
  enum class Kind { kTrue, kFalse, kVar, kNot, kAnd, kOr, kXor, kImplies, kIff, kCompare };
  struct Node;

  static Formula True();
  static Formula False();
  /** @p var indexes Specification::variables() and must be a Boolean variable. */
  static Formula Var(int var, bool primed = false);
  static Formula Not(Formula a);
  static Formula And(Formula a, Formula b);
  static Formula Or(Formula a, Formula b);
  static Formula Xor(Formula a, Formula b);
  static Formula Implies(Formula a, Formula b);
  static Formula Iff(Formula a, Formula b);
  static Formula Compare(CompareOp op, IntExpr a, IntExpr b);

  Kind kind() const;
  int depth() const;  ///< height of the formula tree (integer expressions included), 1 for a leaf
  /** Identity of the shared node (formulas read from `.slugsin` buffers share subformulas); for
   * memoisation. */
  const Node* id() const { return node_.get(); }
  int var() const;                 ///< kVar
  bool primed() const;             ///< kVar
  const Formula& lhs() const;      ///< unary and binary kinds (kNot: the operand)
  const Formula& rhs() const;      ///< binary kinds
  CompareOp compare_op() const;    ///< kCompare
  const IntExpr& int_lhs() const;  ///< kCompare
  const IntExpr& int_rhs() const;  ///< kCompare

 private:
  explicit Formula(std::shared_ptr<const Node> n) : node_(std::move(n)) {}
  std::shared_ptr<const Node> node_;
};

/** One formula of a section with where it came from, for error messages and explanations. */
struct Property {
  Formula formula;
  SourceLocation where;  ///< file and line (column 1) of the formula, if parsed
  std::string text;      ///< the source text of the formula (or a description when built in code)
};

/** The most variables a Specification declares. GR(1) specifications written by people or compiled
 * from task files have tens to hundreds; a BDD-based game over more than a few hundred encoding
 * bits is out of reach anyway. The bound keeps a file that declares millions of names from
 * exhausting memory and time (declarations are checked for duplicates) before synthesis starts. */
inline constexpr int kMaxVariables = 10000;
/** The most encoding bits a Specification's variables take together (a Boolean takes one, an
 * integer `x: lo...hi` ⌈log2(hi−lo+1)⌉). BuDDy recurses once per BDD variable, two per bit. */
inline constexpr int kMaxEncodingBits = 10000;

/**
 * A GR(1) specification: variables in declaration order (inputs and outputs may interleave) and the
 * formulas of each section. Regular value type.
 */
class Specification {
 public:
  Specification() = default;

  /** Declares a Boolean variable. @returns its index. @throws InputError if the name is taken or
   * invalid, or if kMaxVariables variables or kMaxEncodingBits bits are already declared. */
  int AddBoolean(const std::string& name, Player owner, SourceLocation where = {});
  /** Declares an integer variable with values lo…hi. @throws InputError if lo > hi, the name is
   * taken or invalid, or the variables would need more than kMaxEncodingBits bits. */
  int AddInteger(const std::string& name, Player owner, std::int64_t lo, std::int64_t hi,
                 SourceLocation where = {});
  /** Appends a formula to a section. The text defaults to the formula printed in infix form. */
  void Add(Section s, Formula f, SourceLocation where = {}, std::string text = "");

  const std::vector<Variable>& variables() const { return variables_; }
  const Variable& variable(int i) const { return variables_.at(static_cast<std::size_t>(i)); }
  const std::vector<Property>& section(Section s) const { return sections_[static_cast<int>(s)]; }
  std::vector<Property>& mutable_section(Section s) { return sections_[static_cast<int>(s)]; }
  /** Index of the variable called @p name, if declared. */
  std::optional<int> Find(const std::string& name) const;
  /** Number of encoding bits of one player's variables. */
  int NumBits(Player p) const;
  /** Number of encoding bits of all variables. */
  int TotalBits() const { return total_bits_; }

  /**
   * Checks every formula against the section rules (ENV_INIT only current inputs; ENV_TRANS no next
   * outputs; SYS_INIT no next values) and the variable kinds (Booleans in
   * Boolean positions, integers in integer positions, constants compared with a lone variable
   * inside its range).
   * @throws InputError at the offending formula's location naming the variable and the rule.
   */
  void Validate() const;

 private:
  std::vector<Variable> variables_;
  std::vector<Property> sections_[kNumSections];
  int total_bits_ = 0;  // the sum of variables_[i].NumBits()
};

/** The formula in structured-slugs infix syntax (fully parenthesised where needed). */
std::string ToString(const Formula& f, const Specification& spec);
std::string ToString(const IntExpr& e, const Specification& spec);

}  // namespace rampart::synth
