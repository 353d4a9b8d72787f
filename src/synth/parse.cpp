// Readers for .slugsin (prefix) and .structuredslugs (infix) specifications. Both go line by line;
// every error names source:line:column.
#include "rampart/synth/parse.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <unordered_map>

#include "rampart/common/file.hpp"

namespace rampart::synth {

namespace {

struct Line {
  std::string_view text;  // trimmed
  int number = 0;         // 1-based
  int column = 1;         // 1-based column of text[0] in the raw line
};

std::vector<Line> SplitLines(std::string_view all) {
  std::vector<Line> out;
  int number = 0;
  std::size_t start = 0;
  while (start <= all.size()) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    std::string_view raw = all.substr(start, end - start);
    ++number;
    std::size_t b = 0;
    while (b < raw.size() && std::isspace(static_cast<unsigned char>(raw[b]))) ++b;
    std::size_t e = raw.size();
    while (e > b && std::isspace(static_cast<unsigned char>(raw[e - 1]))) --e;
    out.push_back(Line{raw.substr(b, e - b), number, static_cast<int>(b) + 1});
    if (end == all.size()) break;
    start = end + 1;
  }
  return out;
}

enum class Mode { kNone, kInput, kOutput, kFormula };

struct Header {
  Mode mode = Mode::kNone;
  Section section = Section::kEnvInit;
};

Header ParseHeader(const Line& line, const std::string& source) {
  static const std::pair<const char*, Header> kHeaders[] = {
      {"[INPUT]", {Mode::kInput, Section::kEnvInit}},
      {"[OUTPUT]", {Mode::kOutput, Section::kEnvInit}},
      {"[ENV_INIT]", {Mode::kFormula, Section::kEnvInit}},
      {"[SYS_INIT]", {Mode::kFormula, Section::kSysInit}},
      {"[ENV_TRANS]", {Mode::kFormula, Section::kEnvTrans}},
      {"[SYS_TRANS]", {Mode::kFormula, Section::kSysTrans}},
      {"[ENV_LIVENESS]", {Mode::kFormula, Section::kEnvLiveness}},
      {"[SYS_LIVENESS]", {Mode::kFormula, Section::kSysLiveness}},
  };
  for (const auto& [name, h] : kHeaders) {
    if (line.text == name) return h;
  }
  throw InputError(SourceLocation{source, line.number, line.column},
                   fmt::format("unknown section '{}': expected one of [INPUT] [OUTPUT] [ENV_INIT] "
                               "[SYS_INIT] [ENV_TRANS] [SYS_TRANS] [ENV_LIVENESS] [SYS_LIVENESS]",
                               line.text));
}

bool IsComment(std::string_view t) { return t.empty() || t[0] == '#'; }

struct Token {
  std::string_view text;
  int column = 0;  // 1-based, in the raw line
};

std::vector<Token> SplitWhitespace(const Line& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  const std::string_view t = line.text;
  while (i < t.size()) {
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
    if (i >= t.size()) break;
    std::size_t j = i;
    while (j < t.size() && !std::isspace(static_cast<unsigned char>(t[j]))) ++j;
    out.push_back(Token{t.substr(i, j - i), line.column + static_cast<int>(i)});
    i = j;
  }
  return out;
}

std::optional<std::int64_t> ToInt(std::string_view s) {
  if (s.empty() || s.size() > 15) return std::nullopt;
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// Names and usage rules shared by both readers.
class Context {
 public:
  Context(Specification* spec, std::string source) : spec_(spec), source_(std::move(source)) {}

  SourceLocation At(int line, int column) const { return SourceLocation{source_, line, column}; }

  void Declare(const std::string& name, Player owner, const SourceLocation& where) {
    RAMPART_THROW_IF(name.find('\'') != std::string::npos, where,
                     "variable name '{}' must not contain \"'\" (a prime marks the next value)",
                     name);
    spec_->AddBoolean(name, owner, where);
    index_[name] = static_cast<int>(spec_->variables().size()) - 1;
  }
  void DeclareInteger(const std::string& name, Player owner, std::int64_t lo, std::int64_t hi,
                      const SourceLocation& where) {
    RAMPART_THROW_IF(name.find('\'') != std::string::npos || name.find('@') != std::string::npos,
                     where, "integer variable name '{}' must not contain \"'\" or '@'", name);
    spec_->AddInteger(name, owner, lo, hi, where);
    index_[name] = static_cast<int>(spec_->variables().size()) - 1;
  }

  /** Resolves "name" or "name'" at @p where; checks the section rules. */
  std::pair<int, bool> Resolve(std::string_view token, Section section, const SourceLocation& where,
                               bool primed_by_context = false) const {
    bool primed = false;
    std::string name(token);
    if (!name.empty() && name.back() == '\'') {
      primed = true;
      name.pop_back();
    }
    RAMPART_THROW_IF(primed && primed_by_context, where,
                     "'{}' is primed inside next(...): a value cannot be two steps ahead", token);
    primed = primed || primed_by_context;
    const auto it = index_.find(name);
    RAMPART_THROW_IF(it == index_.end(), where, "undeclared variable '{}'", name);
    const Variable& v = spec_->variable(it->second);
    const char* who = v.owner == Player::kEnvironment ? "input" : "output";
    RAMPART_THROW_IF(primed && !SectionAllowsPrimed(section, v.owner), where,
                     "the next value {}' of {} '{}' is not allowed in [{}]", name, who, name,
                     SectionName(section));
    RAMPART_THROW_IF(!primed && !SectionAllowsCurrent(section, v.owner), where,
                     "{} '{}' is not allowed in [{}] (only inputs are)", who, name,
                     SectionName(section));
    return {it->second, primed};
  }

  bool IsInteger(std::string_view token) const {
    std::string name(token);
    if (!name.empty() && name.back() == '\'') name.pop_back();
    const auto it = index_.find(name);
    return it != index_.end() && spec_->variable(it->second).kind == Variable::Kind::kInteger;
  }
  bool IsBoolean(std::string_view token) const {
    std::string name(token);
    if (!name.empty() && name.back() == '\'') name.pop_back();
    const auto it = index_.find(name);
    return it != index_.end() && spec_->variable(it->second).kind == Variable::Kind::kBoolean;
  }

  Specification& spec() { return *spec_; }
  const Specification& spec() const { return *spec_; }
  const std::string& source() const { return source_; }

 private:
  Specification* spec_;
  std::string source_;
  std::unordered_map<std::string, int> index_;
};

// --- prefix formulas
// -------------------------------------------------------------------------------

class PrefixParser {
 public:
  PrefixParser(const Context& ctx, Section section, const Line& line)
      : ctx_(ctx), section_(section), line_(line), tokens_(SplitWhitespace(line)) {}

  Formula ParseLine() {
    Formula f = Parse();
    if (pos_ < tokens_.size()) {
      throw InputError(
          Where(tokens_[pos_]),
          fmt::format("stray token '{}' after a complete prefix formula", tokens_[pos_].text));
    }
    return f;
  }

 private:
  SourceLocation Where(const Token& t) const { return ctx_.At(line_.number, t.column); }
  SourceLocation End() const {
    return ctx_.At(line_.number, line_.column + static_cast<int>(line_.text.size()));
  }

  const Token& Next(const char* expected) {
    if (pos_ >= tokens_.size()) {
      throw InputError(End(), fmt::format("premature end of formula: expected {}", expected));
    }
    return tokens_[pos_++];
  }

  // Refuses, at @p at, a node over subformulas of depths @p a and @p b that would be deeper than
  // kMaxFormulaDepth.
  void Deepen(const Token& at, int a, int b = 0) const {
    if (std::max(a, b) + 1 > kMaxFormulaDepth) throw FormulaTooDeep(Where(at));
  }

  // Recursion depth is bounded separately from the depth of the result: '$' buffers nest without
  // adding a level to the formula.
  Formula Parse() {
    if (++depth_ > kMaxFormulaDepth)
      throw FormulaTooDeep(pos_ < tokens_.size() ? Where(tokens_[pos_]) : End());
    const Token& t = Next("an operator, a constant or a variable");
    Formula r = Formula::True();
    if (t.text == "!") {
      Formula a = Parse();
      Deepen(t, a.depth());
      r = Formula::Not(a);
    } else if (t.text == "&" || t.text == "|" || t.text == "^") {
      Formula a = Parse();
      Formula b = Parse();
      Deepen(t, a.depth(), b.depth());
      r = t.text == "&"   ? Formula::And(a, b)
          : t.text == "|" ? Formula::Or(a, b)
                          : Formula::Xor(a, b);
    } else if (t.text == "1") {
      r = Formula::True();
    } else if (t.text == "0") {
      r = Formula::False();
    } else if (t.text == "$") {
      const Token& n = Next("the size of the '$' buffer");
      const auto size = ToInt(n.text);
      RAMPART_THROW_IF(!size || *size <= 0, Where(n),
                       "'$' must be followed by a positive buffer size, got '{}'", n.text);
      RAMPART_THROW_IF(*size > static_cast<std::int64_t>(tokens_.size()), Where(n),
                       "'$ {}' announces more subformulas than the line has tokens", *size);
      buffers_.emplace_back();
      buffers_.back().reserve(static_cast<std::size_t>(*size));
      for (std::int64_t k = 0; k < *size; ++k) {
        Formula f = Parse();
        buffers_.back().push_back(std::move(f));
      }
      r = buffers_.back().back();
      buffers_.pop_back();
    } else if (t.text == "?") {
      RAMPART_THROW_IF(buffers_.empty(), Where(t), "'?' outside a '$' buffer");
      const Token& n = Next("the index of a '$' buffer entry");
      const auto index = ToInt(n.text);
      RAMPART_THROW_IF(!index || *index < 0, Where(n),
                       "'?' must be followed by a buffer index, got '{}'", n.text);
      const auto& buf = buffers_.back();
      RAMPART_THROW_IF(
          *index >= static_cast<std::int64_t>(buf.size()), Where(n),
          "'? {}' refers to an entry of the '$' buffer that is not defined yet (entries "
          "0..{} are)",
          *index, static_cast<int>(buf.size()) - 1);
      r = buf[static_cast<std::size_t>(*index)];
    } else {
      RAMPART_THROW_IF(ctx_.IsInteger(t.text), Where(t),
                       "'{}' is an integer variable; prefix formulas take Boolean variables",
                       t.text);
      const auto [var, primed] = ctx_.Resolve(t.text, section_, Where(t));
      r = Formula::Var(var, primed);
    }
    --depth_;
    return r;
  }

  const Context& ctx_;
  Section section_;
  const Line& line_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<std::vector<Formula>> buffers_;
  int depth_ = 0;
};

// --- infix formulas (structured slugs)
// -------------------------------------------------------------

enum class Tk {
  kWord,
  kNumber,
  kLParen,
  kRParen,
  kLBracket,
  kRBracket,
  kNot,
  kAnd,
  kOr,
  kXor,
  kImplies,
  kIff,
  kEq,
  kNe,
  kLt,
  kLe,
  kGt,
  kGe,
  kPlus,
  kMinus,
  kTimes,
  kNextOp,
  kTemporal,
  kEnd
};

struct InfixToken {
  Tk kind;
  std::string_view text;
  int column;
};

bool IsWordStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '@';
}
bool IsWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '@' ||
         c == '\'';
}

std::vector<InfixToken> TokenizeInfix(const Line& line, const Context& ctx) {
  std::vector<InfixToken> out;
  const std::string_view t = line.text;
  std::size_t i = 0;
  auto starts = [&](std::string_view s) { return t.substr(i, s.size()) == s; };
  while (i < t.size()) {
    const char c = t[i];
    const int col = line.column + static_cast<int>(i);
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (IsWordStart(c)) {
      std::size_t j = i;
      while (j < t.size() && IsWordChar(t[j])) ++j;
      const std::string_view w = t.substr(i, j - i);
      Tk k = Tk::kWord;
      if (w == "next" || w == "X") k = Tk::kNextOp;
      if (w == "F" || w == "G" || w == "U" || w == "W") k = Tk::kTemporal;
      out.push_back({k, w, col});
      i = j;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while (j < t.size() && std::isdigit(static_cast<unsigned char>(t[j]))) ++j;
      out.push_back({Tk::kNumber, t.substr(i, j - i), col});
      i = j;
      continue;
    }
    static const std::pair<const char*, Tk> kOps[] = {
        {"<-->", Tk::kIff},    {"<->", Tk::kIff},    {"-->", Tk::kImplies}, {"->", Tk::kImplies},
        {"!=", Tk::kNe},       {"<=", Tk::kLe},      {">=", Tk::kGe},       {"&&", Tk::kAnd},
        {"||", Tk::kOr},       {"/\\", Tk::kAnd},    {"\\/", Tk::kOr},      {"[]", Tk::kTemporal},
        {"<>", Tk::kTemporal}, {"()", Tk::kNextOp},  {"(", Tk::kLParen},    {")", Tk::kRParen},
        {"[", Tk::kLBracket},  {"]", Tk::kRBracket}, {"!", Tk::kNot},       {"~", Tk::kNot},
        {"&", Tk::kAnd},       {"|", Tk::kOr},       {"^", Tk::kXor},       {"=", Tk::kEq},
        {"<", Tk::kLt},        {">", Tk::kGt},       {"+", Tk::kPlus},      {"-", Tk::kMinus},
        {"*", Tk::kTimes},
    };
    bool matched = false;
    for (const auto& [s, k] : kOps) {
      if (starts(s)) {
        const std::size_t n = std::char_traits<char>::length(s);
        out.push_back({k, t.substr(i, n), col});
        i += n;
        matched = true;
        break;
      }
    }
    if (!matched) {
      throw InputError(ctx.At(line.number, col), fmt::format("unexpected character '{}'", c));
    }
  }
  out.push_back({Tk::kEnd, {}, line.column + static_cast<int>(t.size())});
  return out;
}

class InfixParser {
 public:
  InfixParser(const Context& ctx, Section section, const Line& line)
      : ctx_(ctx), section_(section), line_(line), toks_(TokenizeInfix(line, ctx)) {}

  Formula ParseLine() {
    Formula f = Iff();
    const InfixToken& t = Peek();
    if (t.kind == Tk::kRParen || t.kind == Tk::kRBracket) {
      throw InputError(Where(t),
                       fmt::format("unbalanced '{}': no matching opening parenthesis", t.text));
    }
    if (t.kind != Tk::kEnd) Fail(t, "an operator or the end of the formula");
    return f;
  }

 private:
  const InfixToken& Peek() const { return toks_[pos_]; }
  SourceLocation Where(const InfixToken& t) const { return ctx_.At(line_.number, t.column); }

  [[noreturn]] void Fail(const InfixToken& t, const std::string& expected) const {
    if (t.kind == Tk::kEnd)
      throw InputError(Where(t), fmt::format("premature end of formula: expected {}", expected));
    if (t.kind == Tk::kTemporal) {
      throw InputError(Where(t), fmt::format("temporal operator '{}' is not allowed inside a GR(1) "
                                             "formula (the section says whether it is initial, "
                                             "safety or liveness)",
                                             t.text));
    }
    throw InputError(Where(t), fmt::format("expected {}, found '{}'", expected, t.text));
  }

  // Every recursion (parentheses, '!', next, '+') passes through Unary or Sum, which count the
  // levels: at most kMaxFormulaDepth of them, whatever the depth of the formula built.
  void Guard() {
    if (++depth_ > kMaxFormulaDepth) throw FormulaTooDeep(Where(Peek()));
  }
  // Refuses, at @p at, a node over children of depths @p a and @p b deeper than kMaxFormulaDepth
  // (left-associative chains such as a & b & c … grow the formula without recursion).
  void Deepen(const InfixToken& at, int a, int b = 0) const {
    if (std::max(a, b) + 1 > kMaxFormulaDepth) throw FormulaTooDeep(Where(at));
  }

  // One left-associative level: operand (op operand)*.
  template <typename Operand, typename Make>
  Formula Chain(Tk op, Operand operand, Make make) {
    Formula a = (this->*operand)();
    while (Peek().kind == op) {
      const InfixToken& at = Peek();
      ++pos_;
      Formula b = (this->*operand)();
      Deepen(at, a.depth(), b.depth());
      a = make(a, b);
    }
    return a;
  }
  Formula Iff() { return Chain(Tk::kIff, &InfixParser::Implies, Formula::Iff); }
  Formula Implies() { return Chain(Tk::kImplies, &InfixParser::Xor, Formula::Implies); }
  Formula Xor() { return Chain(Tk::kXor, &InfixParser::Or, Formula::Xor); }
  Formula Or() { return Chain(Tk::kOr, &InfixParser::And, Formula::Or); }
  Formula And() { return Chain(Tk::kAnd, &InfixParser::Unary, Formula::And); }
  Formula Unary() {
    Guard();
    const InfixToken& t = Peek();
    Formula r = Formula::True();
    if (t.kind == Tk::kNot) {
      ++pos_;
      Formula a = Unary();
      Deepen(t, a.depth());
      r = Formula::Not(a);
    } else if (t.kind == Tk::kNextOp && !LooksLikeNumberAtom()) {
      RAMPART_THROW_IF(primed_, Where(t), "nested next operators are not allowed");
      RAMPART_THROW_IF(!SectionAllowsPrimed(section_, Player::kEnvironment), Where(t),
                       "next(...) is not allowed in [{}]", SectionName(section_));
      ++pos_;
      primed_ = true;
      r = Unary();
      primed_ = false;
    } else {
      r = Atom();
    }
    --depth_;
    return r;
  }

  bool LooksLikeNumberAtom() const {
    // next(x) with an integer x directly inside, used as an integer expression: "next(x) = 3"
    const InfixToken& t = Peek();
    if (t.kind != Tk::kNextOp || t.text == "()") return false;
    if (pos_ + 3 >= toks_.size()) return false;
    return toks_[pos_ + 1].kind == Tk::kLParen && toks_[pos_ + 2].kind == Tk::kWord &&
           ctx_.IsInteger(toks_[pos_ + 2].text) && toks_[pos_ + 3].kind == Tk::kRParen;
  }

  Formula Atom() {
    const InfixToken& t = Peek();
    switch (t.kind) {
      case Tk::kWord:
        if (t.text == "TRUE") {
          ++pos_;
          return Formula::True();
        }
        if (t.text == "FALSE") {
          ++pos_;
          return Formula::False();
        }
        if (ctx_.IsBoolean(t.text)) {
          ++pos_;
          const auto [var, primed] = ctx_.Resolve(t.text, section_, Where(t), primed_);
          return Formula::Var(var, primed);
        }
        if (ctx_.IsInteger(t.text)) return Comparison();
        {
          std::string name(t.text);
          if (!name.empty() && name.back() == '\'') name.pop_back();
          throw InputError(Where(t), fmt::format("undeclared variable '{}'", name));
        }
      case Tk::kNumber:
        return Comparison();
      case Tk::kNextOp:
        return Comparison();
      case Tk::kLParen:
      case Tk::kLBracket: {
        if (t.kind == Tk::kLParen) {
          // "(x + 1) = y" is a comparison; "(a | b)" a bracketed formula: try the former first.
          const std::size_t save = pos_;
          const int save_depth = depth_;
          try {
            return Comparison();
          } catch (const InputError&) {
            pos_ = save;
            depth_ = save_depth;
          }
        }
        const InfixToken& open = Peek();
        ++pos_;
        Formula f = Iff();
        const Tk close = open.kind == Tk::kLParen ? Tk::kRParen : Tk::kRBracket;
        if (Peek().kind != close) {
          if (Peek().kind == Tk::kEnd) {
            throw InputError(Where(open), fmt::format("unbalanced '{}': no matching '{}'",
                                                      open.text, close == Tk::kRParen ? ")" : "]"));
          }
          Fail(Peek(), close == Tk::kRParen ? "')'" : "']'");
        }
        ++pos_;
        return f;
      }
      default:
        Fail(t, "a variable, TRUE, FALSE, a comparison or '('");
    }
  }

  Formula Comparison() {
    const InfixToken& first = Peek();
    IntExpr a = Sum();
    const InfixToken& op = Peek();
    CompareOp cop;
    switch (op.kind) {
      case Tk::kEq:
        cop = CompareOp::kEq;
        break;
      case Tk::kNe:
        cop = CompareOp::kNe;
        break;
      case Tk::kLt:
        cop = CompareOp::kLt;
        break;
      case Tk::kLe:
        cop = CompareOp::kLe;
        break;
      case Tk::kGt:
        cop = CompareOp::kGt;
        break;
      case Tk::kGe:
        cop = CompareOp::kGe;
        break;
      default:
        Fail(op, fmt::format("a comparison operator (= != < <= > >=) after the integer expression "
                             "starting at column {}",
                             first.column));
    }
    ++pos_;
    const InfixToken& second = Peek();
    IntExpr b = Sum();
    CheckRange(a, b, second);
    CheckRange(b, a, first);
    Deepen(op, a.depth(), b.depth());
    return Formula::Compare(cop, a, b);
  }

  void CheckRange(const IntExpr& var, const IntExpr& c, const InfixToken& at) const {
    if (var.kind() != IntExpr::Kind::kVar || c.kind() != IntExpr::Kind::kConst) return;
    const Variable& v = ctx_.spec().variable(var.var());
    RAMPART_THROW_IF(c.value() < v.lo || c.value() > v.hi, Where(at),
                     "{} is out of the range {}...{} of '{}'", c.value(), v.lo, v.hi, v.name);
  }

  IntExpr Sum() {
    Guard();
    IntExpr a = Product();
    if (Peek().kind == Tk::kPlus) {
      const InfixToken& plus = Peek();
      ++pos_;
      IntExpr b = Sum();
      Deepen(plus, a.depth(), b.depth());
      a = IntExpr::Add(a, b);
    } else if (Peek().kind == Tk::kMinus) {
      throw InputError(Where(Peek()),
                       "subtraction is not supported (slugs does not support it either)");
    }
    --depth_;
    return a;
  }
  IntExpr Product() {
    IntExpr a = NumAtom();
    if (Peek().kind == Tk::kTimes) {
      throw InputError(Where(Peek()), "multiplication is not supported in integer expressions");
    }
    return a;
  }
  IntExpr NumAtom() {
    const InfixToken& t = Peek();
    if (t.kind == Tk::kNumber) {
      ++pos_;
      const auto v = ToInt(t.text);
      RAMPART_THROW_IF(!v, Where(t), "number '{}' is too large", t.text);
      return IntExpr::Const(*v);
    }
    if (t.kind == Tk::kWord) {
      RAMPART_THROW_IF(ctx_.IsBoolean(t.text), Where(t),
                       "'{}' is a Boolean variable, not an integer", t.text);
      RAMPART_THROW_IF(!ctx_.IsInteger(t.text), Where(t), "undeclared variable '{}'", t.text);
      ++pos_;
      const auto [var, primed] = ctx_.Resolve(t.text, section_, Where(t), primed_);
      return IntExpr::Var(var, primed);
    }
    if (t.kind == Tk::kNextOp && LooksLikeNumberAtom()) {
      RAMPART_THROW_IF(primed_, Where(t), "nested next operators are not allowed");
      pos_ += 2;
      primed_ = true;
      IntExpr e = NumAtom();
      primed_ = false;
      ++pos_;  // ')'
      return e;
    }
    if (t.kind == Tk::kLParen) {
      const InfixToken& open = t;
      ++pos_;
      IntExpr e = Sum();
      if (Peek().kind != Tk::kRParen) {
        if (Peek().kind == Tk::kEnd)
          throw InputError(Where(open), "unbalanced '(': no matching ')'");
        Fail(Peek(), "')'");
      }
      ++pos_;
      return e;
    }
    Fail(t, "an integer variable, a number or '('");
  }

  const Context& ctx_;
  Section section_;
  const Line& line_;
  std::vector<InfixToken> toks_;
  std::size_t pos_ = 0;
  bool primed_ = false;
  int depth_ = 0;
};

// slugs' compiler passes a line through unchanged when it is a valid prefix formula over Boolean
// variables and the operators | & ! 0 1 (isValidRecursiveSlugsProperty); we do the same.
bool IsPrefixLine(const Line& line, const Context& ctx) {
  const std::vector<Token> toks = SplitWhitespace(line);
  int stack = 0;
  for (auto it = toks.rbegin(); it != toks.rend(); ++it) {
    const std::string_view t = it->text;
    if (t == "|" || t == "&") {
      if (stack < 2) return false;
      --stack;
    } else if (t == "!") {
      if (stack < 1) return false;
    } else if (t == "0" || t == "1" || ctx.IsBoolean(t)) {
      ++stack;
    } else {
      return false;
    }
  }
  return stack == 1;
}

void ParseDeclaration(Context& ctx, const Line& line, Player owner, bool structured) {
  const SourceLocation at = ctx.At(line.number, line.column);
  const std::string_view t = line.text;
  const std::size_t colon = structured ? t.find(':') : std::string_view::npos;
  if (colon == std::string_view::npos) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      RAMPART_THROW_IF(std::isspace(static_cast<unsigned char>(t[i])),
                       ctx.At(line.number, line.column + static_cast<int>(i)),
                       "a variable declaration is one name per line, got '{}'", t);
    }
    ctx.Declare(std::string(t), owner, at);
    return;
  }
  auto trim = [](std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
  };
  const std::string_view name = trim(t.substr(0, colon));
  const std::string_view range = trim(t.substr(colon + 1));
  const SourceLocation range_at = ctx.At(line.number, line.column + static_cast<int>(colon) + 1);
  const std::size_t dots = range.find("...");
  RAMPART_THROW_IF(dots == std::string_view::npos, range_at,
                   "integer declaration must read 'name: lo...hi', got '{}'", t);
  const auto lo = ToInt(trim(range.substr(0, dots)));
  const auto hi = ToInt(trim(range.substr(dots + 3)));
  RAMPART_THROW_IF(
      !lo || !hi, range_at,
      "integer declaration must read 'name: lo...hi' with non-negative integer bounds, "
      "got '{}'",
      t);
  ctx.DeclareInteger(std::string(name), owner, *lo, *hi, at);
}

Specification ParseAny(std::string_view text, const std::string& source, bool structured) {
  Specification spec;
  Context ctx(&spec, source);
  Header mode;
  bool anything = false;
  for (const Line& line : SplitLines(text)) {
    if (IsComment(line.text)) continue;
    anything = true;
    if (line.text[0] == '[' && line.text.back() == ']' &&
        line.text.find(' ') == std::string_view::npos && line.text.size() > 2 &&
        line.text != "[]") {
      mode = ParseHeader(line, source);
      continue;
    }
    const SourceLocation at = ctx.At(line.number, line.column);
    switch (mode.mode) {
      case Mode::kNone:
        throw InputError(at,
                         "a line outside any section: the file must start with a section such as "
                         "[INPUT]");
      case Mode::kInput:
        ParseDeclaration(ctx, line, Player::kEnvironment, structured);
        break;
      case Mode::kOutput:
        ParseDeclaration(ctx, line, Player::kSystem, structured);
        break;
      case Mode::kFormula: {
        Formula f = (!structured || IsPrefixLine(line, ctx))
                        ? PrefixParser(ctx, mode.section, line).ParseLine()
                        : InfixParser(ctx, mode.section, line).ParseLine();
        spec.Add(mode.section, std::move(f), at, std::string(line.text));
        break;
      }
    }
  }
  RAMPART_THROW_IF(!anything, (SourceLocation{source, 1, 1}),
                   "empty specification: no section, variable or formula");
  return spec;
}

}  // namespace

Specification ParseSlugsin(std::string_view text, const std::string& source) {
  return ParseAny(text, source, false);
}

Specification ParseStructuredSlugs(std::string_view text, const std::string& source) {
  return ParseAny(text, source, true);
}

Specification LoadSpecification(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  RAMPART_THROW_IF(
      ext != "slugsin" && ext != "structuredslugs" && ext != "slugs", SourceLocation{path.string()},
      "unknown specification format '.{}': expected .slugsin or .structuredslugs", ext);
  const std::string text = ReadFileToString(path);
  return ext == "slugsin" ? ParseSlugsin(text, path.string())
                          : ParseStructuredSlugs(text, path.string());
}

}  // namespace rampart::synth
