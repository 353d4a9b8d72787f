#include "rampart/synth/spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <unordered_set>

namespace rampart::synth {

// --- nodes
// -----------------------------------------------------------------------------------------

FormulaTooDeep::FormulaTooDeep() : FormulaTooDeep(SourceLocation{}) {}
FormulaTooDeep::FormulaTooDeep(SourceLocation where)
    : InputError(std::move(where),
                 fmt::format("formula nested too deeply (limit {})", kMaxFormulaDepth)) {}

struct IntExpr::Node {
  Kind kind = Kind::kConst;
  int depth = 1;
  std::int64_t value = 0;
  int var = -1;
  bool primed = false;
  std::optional<IntExpr> a, b;
};

struct Formula::Node {
  Kind kind = Kind::kTrue;
  int depth = 1;
  int var = -1;
  bool primed = false;
  std::optional<Formula> a, b;
  CompareOp op = CompareOp::kEq;
  std::optional<IntExpr> ia, ib;
};

IntExpr IntExpr::Const(std::int64_t value) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::kConst;
  n->value = value;
  return IntExpr(std::move(n));
}
IntExpr IntExpr::Var(int var, bool primed) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::kVar;
  n->var = var;
  n->primed = primed;
  return IntExpr(std::move(n));
}
namespace {
// The depth of a node over children of depths @p a and @p b; refuses to exceed kMaxFormulaDepth.
int DepthOver(int a, int b) {
  const int d = std::max(a, b) + 1;
  if (d > kMaxFormulaDepth) throw FormulaTooDeep();
  return d;
}
}  // namespace

IntExpr IntExpr::Add(IntExpr a, IntExpr b) {
  const int depth = DepthOver(a.depth(), b.depth());
  auto n = std::make_shared<Node>();
  n->depth = depth;
  n->kind = Kind::kAdd;
  n->a = std::move(a);
  n->b = std::move(b);
  return IntExpr(std::move(n));
}
IntExpr::Kind IntExpr::kind() const { return node_->kind; }
int IntExpr::depth() const { return node_->depth; }
std::int64_t IntExpr::value() const { return node_->value; }
int IntExpr::var() const { return node_->var; }
bool IntExpr::primed() const { return node_->primed; }
const IntExpr& IntExpr::lhs() const { return *node_->a; }
const IntExpr& IntExpr::rhs() const { return *node_->b; }

namespace {
Formula::Node Leaf(Formula::Kind k) {
  Formula::Node n;
  n.kind = k;
  return n;
}
}  // namespace

Formula Formula::True() { return Formula(std::make_shared<Node>(Leaf(Kind::kTrue))); }
Formula Formula::False() { return Formula(std::make_shared<Node>(Leaf(Kind::kFalse))); }
Formula Formula::Var(int var, bool primed) {
  auto n = std::make_shared<Node>(Leaf(Kind::kVar));
  n->var = var;
  n->primed = primed;
  return Formula(std::move(n));
}
Formula Formula::Not(Formula a) {
  const int depth = DepthOver(a.depth(), 0);
  auto n = std::make_shared<Node>(Leaf(Kind::kNot));
  n->depth = depth;
  n->a = std::move(a);
  return Formula(std::move(n));
}
#define RAMPART_SYNTH_BINARY(Name, K)                  \
  Formula Formula::Name(Formula a, Formula b) {        \
    const int depth = DepthOver(a.depth(), b.depth()); \
    auto n = std::make_shared<Node>(Leaf(Kind::K));    \
    n->depth = depth;                                  \
    n->a = std::move(a);                               \
    n->b = std::move(b);                               \
    return Formula(std::move(n));                      \
  }
RAMPART_SYNTH_BINARY(And, kAnd)
RAMPART_SYNTH_BINARY(Or, kOr)
RAMPART_SYNTH_BINARY(Xor, kXor)
RAMPART_SYNTH_BINARY(Implies, kImplies)
RAMPART_SYNTH_BINARY(Iff, kIff)
#undef RAMPART_SYNTH_BINARY
Formula Formula::Compare(CompareOp op, IntExpr a, IntExpr b) {
  const int depth = DepthOver(a.depth(), b.depth());
  auto n = std::make_shared<Node>(Leaf(Kind::kCompare));
  n->depth = depth;
  n->op = op;
  n->ia = std::move(a);
  n->ib = std::move(b);
  return Formula(std::move(n));
}
Formula::Kind Formula::kind() const { return node_->kind; }
int Formula::depth() const { return node_->depth; }
int Formula::var() const { return node_->var; }
bool Formula::primed() const { return node_->primed; }
const Formula& Formula::lhs() const { return *node_->a; }
const Formula& Formula::rhs() const { return *node_->b; }
CompareOp Formula::compare_op() const { return node_->op; }
const IntExpr& Formula::int_lhs() const { return *node_->ia; }
const IntExpr& Formula::int_rhs() const { return *node_->ib; }

// --- names
// -----------------------------------------------------------------------------------------

const char* SectionName(Section s) {
  switch (s) {
    case Section::kEnvInit:
      return "ENV_INIT";
    case Section::kSysInit:
      return "SYS_INIT";
    case Section::kEnvTrans:
      return "ENV_TRANS";
    case Section::kSysTrans:
      return "SYS_TRANS";
    case Section::kEnvLiveness:
      return "ENV_LIVENESS";
    case Section::kSysLiveness:
      return "SYS_LIVENESS";
  }
  return "?";
}

bool SectionAllowsPrimed(Section s, Player owner) {
  switch (s) {
    case Section::kEnvInit:
    case Section::kSysInit:
      return false;
    case Section::kEnvTrans:
      return owner == Player::kEnvironment;
    // slugs (a188d83) lets both liveness sections name every next value: a liveness condition is a
    // set of transitions
    case Section::kEnvLiveness:
    case Section::kSysTrans:
    case Section::kSysLiveness:
      return true;
  }
  return false;
}

bool SectionAllowsCurrent(Section s, Player owner) {
  return s != Section::kEnvInit || owner == Player::kEnvironment;
}

const char* CompareOpName(CompareOp op) {
  switch (op) {
    case CompareOp::kEq:
      return "=";
    case CompareOp::kNe:
      return "!=";
    case CompareOp::kLt:
      return "<";
    case CompareOp::kLe:
      return "<=";
    case CompareOp::kGt:
      return ">";
    case CompareOp::kGe:
      return ">=";
  }
  return "?";
}

int Variable::NumBits() const {
  if (kind == Kind::kBoolean) return 1;
  int bits = 0;
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo);
  while (bits < 63 && (std::uint64_t{1} << bits) <= span) ++bits;
  return bits;
}

std::vector<std::string> Variable::BitNames() const {
  if (kind == Kind::kBoolean) return {name};
  std::vector<std::string> out;
  for (int i = 0; i < NumBits(); ++i) {
    out.push_back(i == 0 ? fmt::format("{}@0.{}.{}", name, lo, hi) : fmt::format("{}@{}", name, i));
  }
  return out;
}

// --- specification
// ---------------------------------------------------------------------------------

namespace {
void CheckName(const std::string& name, const SourceLocation& where) {
  RAMPART_THROW_IF(name.empty(), where, "empty variable name");
  const bool ok_first = std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_' ||
                        name[0] == '.' || name[0] == '@';
  bool ok = ok_first;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '@'))
      ok = false;
  }
  RAMPART_THROW_IF(
      !ok, where,
      "invalid variable name '{}': expected a letter, '_', '.' or '@' followed by letters, digits, "
      "'_', '.' or '@'",
      name);
  static const char* kReserved[] = {"TRUE", "FALSE", "X", "F", "G", "U", "W", "next"};
  for (const char* r : kReserved) {
    RAMPART_THROW_IF(name == r, where, "'{}' is a reserved word and cannot name a variable", name);
  }
}
}  // namespace

int Specification::AddBoolean(const std::string& name, Player owner, SourceLocation where) {
  RAMPART_THROW_IF(static_cast<int>(variables_.size()) >= kMaxVariables, where,
                   "too many variables: '{}' would be number {} (limit {})", name,
                   variables_.size() + 1, kMaxVariables);
  RAMPART_THROW_IF(TotalBits() + 1 > kMaxEncodingBits, where,
                   "too many variables: '{}' would bring the encoding to {} bits (limit {})", name,
                   TotalBits() + 1, kMaxEncodingBits);
  CheckName(name, where);
  if (auto prev = Find(name)) {
    const SourceLocation& first = variables_[static_cast<std::size_t>(*prev)].where;
    RAMPART_THROW_IF(first.source.empty() && first.line == 0, where,
                     "variable '{}' is declared twice", name);
    RAMPART_THROW(where, "variable '{}' is declared twice (first at {})", name, first.ToString());
  }
  Variable v;
  v.name = name;
  v.owner = owner;
  v.where = std::move(where);
  variables_.push_back(std::move(v));
  total_bits_ += 1;
  return static_cast<int>(variables_.size()) - 1;
}

int Specification::AddInteger(const std::string& name, Player owner, std::int64_t lo,
                              std::int64_t hi, SourceLocation where) {
  RAMPART_THROW_IF(lo > hi, where, "integer variable '{}': empty range {}...{} (lo must be <= hi)",
                   name, lo, hi);
  RAMPART_THROW_IF(lo < 0, where,
                   "integer variable '{}': negative lower bound {} (slugs' encoding is unsigned)",
                   name, lo);
  RAMPART_THROW_IF(hi - lo > (std::int64_t{1} << 40), where,
                   "integer variable '{}': range {}...{} is too large", name, lo, hi);
  const int i = AddBoolean(name, owner, where);
  Variable& v = variables_[static_cast<std::size_t>(i)];
  v.kind = Variable::Kind::kInteger;
  v.lo = lo;
  v.hi = hi;
  total_bits_ += v.NumBits() - 1;
  if (total_bits_ > kMaxEncodingBits) {
    const int bits = v.NumBits();
    const int total = total_bits_;
    total_bits_ -= bits;
    variables_.pop_back();
    RAMPART_THROW(where,
                  "too many variables: integer '{}' ({} bits) would bring the encoding to {} "
                  "bits (limit {})",
                  name, bits, total, kMaxEncodingBits);
  }
  return i;
}

void Specification::Add(Section s, Formula f, SourceLocation where, std::string text) {
  if (text.empty()) text = ToString(f, *this);
  sections_[static_cast<int>(s)].push_back(
      Property{std::move(f), std::move(where), std::move(text)});
}

std::optional<int> Specification::Find(const std::string& name) const {
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    if (variables_[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

int Specification::NumBits(Player p) const {
  int n = 0;
  for (const auto& v : variables_) {
    if (v.owner == p) n += v.NumBits();
  }
  return n;
}

namespace {

struct Validator {
  const Specification& spec;
  Section section;
  const Property& prop;
  // subformulas already checked: formulas read from '$' buffers share nodes, and a DAG of depth d
  // can stand for a tree of 2^d nodes
  mutable std::unordered_set<const void*> seen = {};

  void Fail(const std::string& msg) const {
    throw InputError(prop.where, fmt::format("[{}] {}: {}", SectionName(section), prop.text, msg));
  }
  void CheckVar(int var, bool primed, Variable::Kind expected) const {
    if (var < 0 || var >= static_cast<int>(spec.variables().size())) {
      Fail(fmt::format("variable index {} is not declared", var));
    }
    const Variable& v = spec.variable(var);
    if (v.kind != expected) {
      Fail(fmt::format("'{}' is {} but is used as {}", v.name,
                       v.kind == Variable::Kind::kBoolean ? "Boolean" : "an integer",
                       expected == Variable::Kind::kBoolean ? "a Boolean" : "an integer"));
    }
    const char* who = v.owner == Player::kEnvironment ? "input" : "output";
    if (primed && !SectionAllowsPrimed(section, v.owner)) {
      Fail(fmt::format("the next value {}' of {} '{}' is not allowed in [{}]", v.name, who, v.name,
                       SectionName(section)));
    }
    if (!primed && !SectionAllowsCurrent(section, v.owner)) {
      Fail(fmt::format("{} '{}' is not allowed in [{}] (only inputs are)", who, v.name,
                       SectionName(section)));
    }
  }
  void Int(const IntExpr& e) const {
    if (!seen.insert(e.id()).second) return;
    switch (e.kind()) {
      case IntExpr::Kind::kConst:
        if (e.value() < 0) Fail(fmt::format("negative constant {}", e.value()));
        return;
      case IntExpr::Kind::kVar:
        CheckVar(e.var(), e.primed(), Variable::Kind::kInteger);
        return;
      case IntExpr::Kind::kAdd:
        Int(e.lhs());
        Int(e.rhs());
        return;
    }
  }
  void RangeCheck(const IntExpr& var, const IntExpr& c) const {
    if (var.kind() != IntExpr::Kind::kVar || c.kind() != IntExpr::Kind::kConst) return;
    const Variable& v = spec.variable(var.var());
    if (c.value() < v.lo || c.value() > v.hi) {
      Fail(fmt::format("{} is out of the range {}...{} of '{}'", c.value(), v.lo, v.hi, v.name));
    }
  }
  void Visit(const Formula& f) const {
    if (!seen.insert(f.id()).second) return;
    switch (f.kind()) {
      case Formula::Kind::kTrue:
      case Formula::Kind::kFalse:
        return;
      case Formula::Kind::kVar:
        CheckVar(f.var(), f.primed(), Variable::Kind::kBoolean);
        return;
      case Formula::Kind::kNot:
        Visit(f.lhs());
        return;
      case Formula::Kind::kCompare:
        Int(f.int_lhs());
        Int(f.int_rhs());
        RangeCheck(f.int_lhs(), f.int_rhs());
        RangeCheck(f.int_rhs(), f.int_lhs());
        return;
      default:
        Visit(f.lhs());
        Visit(f.rhs());
        return;
    }
  }
};

int Precedence(Formula::Kind k) {
  switch (k) {
    case Formula::Kind::kIff:
      return 1;
    case Formula::Kind::kImplies:
      return 2;
    case Formula::Kind::kXor:
      return 3;
    case Formula::Kind::kOr:
      return 4;
    case Formula::Kind::kAnd:
      return 5;
    default:
      return 9;
  }
}

std::string VarName(const Specification& spec, int var, bool primed) {
  std::string n = var >= 0 && var < static_cast<int>(spec.variables().size())
                      ? spec.variable(var).name
                      : fmt::format("v{}", var);
  return primed ? n + "'" : n;
}

std::string Print(const Formula& f, const Specification& spec, int parent) {
  const int p = Precedence(f.kind());
  auto wrap = [&](std::string s) { return p < parent ? "(" + s + ")" : s; };
  switch (f.kind()) {
    case Formula::Kind::kTrue:
      return "TRUE";
    case Formula::Kind::kFalse:
      return "FALSE";
    case Formula::Kind::kVar:
      return VarName(spec, f.var(), f.primed());
    case Formula::Kind::kNot:
      return "!" + Print(f.lhs(), spec, 10);
    case Formula::Kind::kCompare:
      return wrap(ToString(f.int_lhs(), spec) + " " + CompareOpName(f.compare_op()) + " " +
                  ToString(f.int_rhs(), spec));
    default:
      break;
  }
  const char* op = f.kind() == Formula::Kind::kAnd       ? " & "
                   : f.kind() == Formula::Kind::kOr      ? " | "
                   : f.kind() == Formula::Kind::kXor     ? " ^ "
                   : f.kind() == Formula::Kind::kImplies ? " -> "
                                                         : " <-> ";
  // left-associative printing: the right operand of a same-precedence operator gets parentheses
  return wrap(Print(f.lhs(), spec, p) + op + Print(f.rhs(), spec, p + 1));
}

}  // namespace

void Specification::Validate() const {
  for (int s = 0; s < kNumSections; ++s) {
    for (const Property& p : sections_[s])
      Validator{*this, static_cast<Section>(s), p}.Visit(p.formula);
  }
}

std::string ToString(const IntExpr& e, const Specification& spec) {
  switch (e.kind()) {
    case IntExpr::Kind::kConst:
      return std::to_string(e.value());
    case IntExpr::Kind::kVar:
      return VarName(spec, e.var(), e.primed());
    case IntExpr::Kind::kAdd: {
      std::string r = ToString(e.rhs(), spec);
      if (e.rhs().kind() == IntExpr::Kind::kAdd) r = "(" + r + ")";
      return ToString(e.lhs(), spec) + "+" + r;
    }
  }
  return "?";
}

std::string ToString(const Formula& f, const Specification& spec) { return Print(f, spec, 0); }

}  // namespace rampart::synth
