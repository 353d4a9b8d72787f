// The task language compiler (paper §III-C; LTLMoP structured English). See task.hpp.
#include "rampart/task/task.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>

#include "initial_check.hpp"
#include "rampart/common/file.hpp"

namespace rampart::task {

using synth::Formula;
using synth::Player;
using synth::Section;

namespace {

// --- tokens
// ---------------------------------------------------------------------------------------

struct Token {
  enum class Kind { kWord, kSymbol, kSection, kEnd };
  Kind kind = Kind::kEnd;
  std::string text;   // as written
  std::string lower;  // lower-case, for keywords
  int column = 1;
};

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool IsWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::vector<Token> Tokenize(const std::string& line, const SourceLocation& where) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == '#') break;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    Token t;
    t.column = static_cast<int>(i) + 1;
    if (IsWordChar(c)) {
      std::size_t j = i;
      while (j < line.size() && IsWordChar(line[j])) ++j;
      t.kind = Token::Kind::kWord;
      t.text = line.substr(i, j - i);
      i = j;
    } else if (c == '[') {
      const std::size_t j = line.find(']', i);
      RAMPART_THROW_IF(j == std::string::npos, (SourceLocation{where.source, where.line, t.column}),
                       "'[' without ']': expected a section such as [SYS_TRANS]");
      t.kind = Token::Kind::kSection;
      t.text = line.substr(i + 1, j - i - 1);
      i = j + 1;
    } else if (line.compare(i, 3, "<->") == 0) {
      t.kind = Token::Kind::kSymbol;
      t.text = "<->";
      i += 3;
    } else if (line.compare(i, 2, "->") == 0) {
      t.kind = Token::Kind::kSymbol;
      t.text = "->";
      i += 2;
    } else if (std::string_view("(),!&|':").find(c) != std::string_view::npos) {
      t.kind = Token::Kind::kSymbol;
      t.text = std::string(1, c);
      ++i;
    } else {
      RAMPART_THROW((SourceLocation{where.source, where.line, t.column}),
                    "unexpected character '{}': expected words, ',', '(', ')' or a formula "
                    "operator (! & | -> <->)",
                    std::string(1, c));
    }
    t.lower = Lower(t.text);
    out.push_back(std::move(t));
  }
  Token end;
  end.column = static_cast<int>(line.size()) + 1;
  out.push_back(end);
  return out;
}

// Words that can never name a proposition.
bool IsReserved(const std::string& lower) {
  static const char* kReserved[] = {"and", "or",   "not",  "true", "false", "you",
                                    "if",  "then", "next", "all",  "any"};
  for (const char* r : kReserved) {
    if (lower == r) return true;
  }
  return false;
}

const std::vector<std::string>& SentenceStarts() {
  static const std::vector<std::string> k = {
      "sensors", "actions",    "memory", "regions", "group", "env", "environment", "robot",
      "visit",   "infinitely", "always", "never",   "do",    "if",  "assume"};
  return k;
}

// --- the compiler
// ---------------------------------------------------------------------------------

enum class Tense { kPresent, kPast, kCurrent, kNext };  // kCurrent/kNext: raw formulas

// Where a formula goes decides what "present" and "past" mean.
enum class Context { kInit, kSysTrans, kEnvTrans, kLiveness };

struct Line {
  int number = 0;
  std::string text;
  std::vector<Token> tokens;
};

class Compiler {
 public:
  Compiler(std::string source, const CompileOptions& options)
      : source_(std::move(source)), options_(options) {}

  std::vector<Line> Split(const std::string& text) {
    std::vector<Line> lines;
    std::istringstream in(text);
    std::string s;
    int n = 0;
    while (std::getline(in, s)) {
      ++n;
      if (!s.empty() && s.back() == '\r') s.pop_back();
      Line l;
      l.number = n;
      l.text = s;
      l.tokens = Tokenize(s, At(n, 1));
      if (l.tokens.size() > 1) lines.push_back(std::move(l));
    }
    return lines;
  }

  // First pass: declarations, so that sentences may use names declared further down.
  void Declare(const std::vector<Line>& lines) {
    for (const Line& l : lines) {
      line_ = &l;
      pos_ = 0;
      const std::string& w = Peek().lower;
      if ((w == "sensors" || w == "actions" || w == "memory" || w == "regions") &&
          l.tokens[1].text == ":") {
        const PropositionKind kind = w == "sensors"   ? PropositionKind::kSensor
                                     : w == "actions" ? PropositionKind::kAction
                                     : w == "memory"  ? PropositionKind::kMemory
                                                      : PropositionKind::kRegion;
        pos_ = 2;
        for (const Token& t : NameList("a proposition name")) DeclareName(t, kind);
      } else if (w == "group") {
        Next();
        const Token name = ExpectName("a group name");
        if (Peek().text == ":") {
          Next();
        } else {
          ExpectWord("is");
        }
        std::vector<Token> members = NameList("a proposition name");
        RAMPART_THROW_IF(groups_.count(name.text) != 0, At(name), "group '{}' is defined twice",
                         name.text);
        std::vector<std::string>& g = groups_[name.text];
        group_where_[name.text] = At(name);
        for (const Token& m : members) g.push_back(m.text);
      } else if (l.tokens.size() > 3 && l.tokens[0].kind == Token::Kind::kWord &&
                 l.tokens[1].lower == "is" && l.tokens[2].lower == "set" &&
                 l.tokens[3].lower == "on") {
        const Token& m = l.tokens[0];
        if (kinds_.count(m.text) == 0) DeclareName(m, PropositionKind::kMemory);
      }
    }
    // group members must exist
    for (const auto& [name, members] : groups_) {
      for (const auto& m : members) {
        if (kinds_.count(m) == 0) {
          RAMPART_THROW(group_where_[name], "group '{}': unknown proposition '{}'{}", name, m,
                        Suggest(m));
        }
      }
    }
  }

  CompiledTask Compile(const std::vector<Line>& lines) {
    for (const Line& l : lines) {
      line_ = &l;
      pos_ = 0;
      nesting_ = 0;
      try {
        Sentence();
      } catch (const synth::FormulaTooDeep& e) {
        // a formula a sentence builds around the parsed ones (e.g. 'X is set on …') went too deep
        if (!e.where().source.empty()) throw;
        throw synth::FormulaTooDeep(LineStart());
      }
    }
    line_ = nullptr;
    Finish();
    CompiledTask out;
    out.propositions = props_;
    out.groups = groups_;
    out.source = source_;
    out.forbidden_actions = forbidden_;
    out.spec = std::move(spec_);
    out.spec.Validate();
    return out;
  }

  std::vector<std::string> Actions() const {
    std::vector<std::string> out;
    for (const auto& p : props_) {
      if (p.kind == PropositionKind::kAction) out.push_back(p.name);
    }
    return out;
  }

 private:
  // --- locations and tokens
  SourceLocation At(int line, int column) const { return {source_, line, column}; }
  SourceLocation At(const Token& t) const { return At(line_ ? line_->number : 0, t.column); }
  SourceLocation LineStart() const { return At(line_->number, line_->tokens.front().column); }
  const Token& Peek(int ahead = 0) const {
    const auto i = std::min(pos_ + static_cast<std::size_t>(ahead), line_->tokens.size() - 1);
    // a sentence part ends at limit_ (e.g. the condition before "and reset on")
    if (i >= limit_) return line_->tokens.back();
    return line_->tokens[i];
  }
  const Token& Next() {
    const Token& t = Peek();
    if (pos_ + 1 < line_->tokens.size()) ++pos_;
    return t;
  }
  bool AtEnd() const { return Peek().kind == Token::Kind::kEnd; }
  std::string Shown(const Token& t) const {
    return t.kind == Token::Kind::kEnd ? "end of line" : "'" + t.text + "'";
  }
  [[noreturn]] void Expected(const std::string& what) const {
    const Token& t = Peek();
    RAMPART_THROW(At(t), "{} not understood: expected {}",
                  AtEnd() ? "end of line" : "word " + Shown(t), what);
  }
  bool AcceptWord(const char* lower) {
    if (Peek().kind == Token::Kind::kWord && Peek().lower == lower) {
      Next();
      return true;
    }
    return false;
  }
  void ExpectWord(const char* lower) {
    if (!AcceptWord(lower)) Expected(fmt::format("'{}'", lower));
  }
  bool AcceptSymbol(const char* s) {
    if (Peek().kind == Token::Kind::kSymbol && Peek().text == s) {
      Next();
      return true;
    }
    return false;
  }
  void ExpectEnd() {
    if (!AtEnd()) Expected("the end of the sentence");
  }
  Token ExpectName(const std::string& what) {
    if (Peek().kind != Token::Kind::kWord || IsReserved(Peek().lower)) Expected(what);
    return Next();
  }
  std::vector<Token> NameList(const std::string& what) {
    std::vector<Token> out;
    out.push_back(ExpectName(what));
    while (AcceptSymbol(",") || AcceptWord("and")) out.push_back(ExpectName(what));
    ExpectEnd();
    return out;
  }

  // --- propositions
  std::vector<std::string> KnownNames() const {
    std::vector<std::string> out;
    for (const auto& p : props_) out.push_back(p.name);
    for (const auto& [g, m] : groups_) out.push_back(g);
    return out;
  }
  std::string Suggest(const std::string& word) const {
    const std::string near = Nearest(word, KnownNames());
    return near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near);
  }
  void DeclareName(const Token& t, PropositionKind kind) {
    RAMPART_THROW_IF(IsReserved(t.lower), At(t),
                     "'{}' is a reserved word and cannot name a proposition", t.text);
    if (auto it = kinds_.find(t.text); it != kinds_.end()) {
      const Proposition& p = props_[static_cast<std::size_t>(index_.at(t.text))];
      RAMPART_THROW(At(t), "proposition '{}' is declared twice (first as a {} at {})", t.text,
                    PropositionKindName(p.kind), p.where.ToString());
    }
    RAMPART_THROW_IF(static_cast<int>(props_.size()) >= kMaxPropositions, At(t),
                     "too many propositions: '{}' would be number {} (limit {})", t.text,
                     props_.size() + 1, kMaxPropositions);
    if (kind == PropositionKind::kRegion) {
      RAMPART_THROW_IF(++num_regions_ > kMaxRegions, At(t),
                       "too many regions: '{}' would be number {} (limit {})", t.text, num_regions_,
                       kMaxRegions);
    }
    Proposition p;
    p.name = t.text;
    p.kind = kind;
    p.where = At(t);
    p.variable = spec_.AddBoolean(
        t.text, kind == PropositionKind::kSensor ? Player::kEnvironment : Player::kSystem, p.where);
    kinds_[t.text] = kind;
    index_[t.text] = static_cast<int>(props_.size());
    props_.push_back(std::move(p));
  }
  const Proposition& Lookup(const Token& t) const {
    auto it = index_.find(t.text);
    if (it == index_.end()) {
      RAMPART_THROW(At(t), "unknown proposition '{}'{}", t.text, Suggest(t.text));
    }
    return props_[static_cast<std::size_t>(it->second)];
  }
  bool IsSystem(const Proposition& p) const { return p.kind != PropositionKind::kSensor; }

  // --- formulas
  Formula Atom(const Proposition& p, Tense tense, Context ctx, const Token& at) {
    bool primed = false;
    switch (tense) {
      case Tense::kCurrent:
        primed = false;
        break;
      case Tense::kNext:
        RAMPART_THROW_IF(ctx == Context::kInit, At(at),
                         "'{}': a next-state value has no meaning in an initial condition", p.name);
        primed = true;
        break;
      case Tense::kPast:
        RAMPART_THROW_IF(ctx == Context::kInit || ctx == Context::kLiveness, At(at),
                         "'you were …' (the previous step) has no meaning in {}",
                         ctx == Context::kInit ? "an initial condition" : "a goal");
        primed = false;
        past_seen_ = true;
        break;
      case Tense::kPresent:
        primed = ctx == Context::kSysTrans || (ctx == Context::kEnvTrans && !IsSystem(p));
        break;
    }
    return Formula::Var(p.variable, primed);
  }

  // Nesting is bounded twice. The recursion of the parser (parentheses and 'not' through Unary,
  // '->' through Implication) counts levels in nesting_, at most kMaxFormulaDepth; and a node is
  // built only if it stays within kMaxFormulaDepth (left-associative chains 'a and b and …' grow
  // the formula without recursion). Both refuse at the token that goes too deep.
  struct Nesting {
    Nesting(Compiler* c, const Token& at) : c_(c) {
      if (++c_->nesting_ > synth::kMaxFormulaDepth) throw synth::FormulaTooDeep(c_->At(at));
    }
    ~Nesting() { --c_->nesting_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;
    Compiler* c_;
  };
  void Deepen(const Token& at, const Formula& a) const { Deepen(at, a, a); }
  void Deepen(const Token& at, const Formula& a, const Formula& b) const {
    if (std::max(a.depth(), b.depth()) + 1 > synth::kMaxFormulaDepth)
      throw synth::FormulaTooDeep(At(at));
  }

  // expr := imp ('<->' imp)* ; imp := or ('->' imp)?
  Formula Expr(Context ctx, bool raw) {
    Formula f = Implication(ctx, raw);
    while (true) {
      const Token op = Peek();
      if (!AcceptSymbol("<->")) break;
      Formula g = Implication(ctx, raw);
      Deepen(op, f, g);
      f = Formula::Iff(f, g);
    }
    return f;
  }
  Formula Implication(Context ctx, bool raw) {
    Formula f = Disjunction(ctx, raw);
    const Token op = Peek();
    if (AcceptSymbol("->")) {
      const Nesting nest(this, op);
      Formula g = Implication(ctx, raw);
      Deepen(op, f, g);
      return Formula::Implies(f, g);
    }
    return f;
  }
  Formula Disjunction(Context ctx, bool raw) {
    Formula f = Conjunction(ctx, raw);
    while (true) {
      const Token op = Peek();
      if (!AcceptWord("or") && !AcceptSymbol("|")) break;
      Formula g = Conjunction(ctx, raw);
      Deepen(op, f, g);
      f = Formula::Or(f, g);
    }
    return f;
  }
  Formula Conjunction(Context ctx, bool raw) {
    Formula f = Unary(ctx, raw);
    while (true) {
      const Token op = Peek();
      if (!AcceptWord("and") && !AcceptSymbol("&")) break;
      Formula g = Unary(ctx, raw);
      Deepen(op, f, g);
      f = Formula::And(f, g);
    }
    return f;
  }
  Formula Unary(Context ctx, bool raw) {
    const Token op = Peek();
    const Nesting nest(this, op);
    if (AcceptWord("not") || AcceptSymbol("!")) {
      Formula a = Unary(ctx, raw);
      Deepen(op, a);
      return Formula::Not(a);
    }
    return Primary(ctx, raw);
  }
  Formula Group(const std::string& quantifier, Context ctx, Tense tense) {
    const Token g = ExpectName("a group name");
    auto it = groups_.find(g.text);
    if (it == groups_.end()) {
      const std::vector<std::string> names = [&] {
        std::vector<std::string> v;
        for (const auto& [n, m] : groups_) v.push_back(n);
        return v;
      }();
      const std::string near = Nearest(g.text, names);
      RAMPART_THROW(At(g), "unknown group '{}'{}", g.text,
                    near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near));
    }
    std::optional<Formula> f;
    for (const auto& m : it->second) {
      Token t = g;
      t.text = m;
      const Formula a = Atom(Lookup(t), tense, ctx, g);
      if (f) Deepen(g, *f, a);
      f = !f ? a : quantifier == "all" ? Formula::And(*f, a) : Formula::Or(*f, a);
    }
    return *f;
  }
  Formula Primary(Context ctx, bool raw) {
    const Token& t = Peek();
    if (AcceptSymbol("(")) {
      Formula f = Expr(ctx, raw);
      if (!AcceptSymbol(")")) Expected("')'");
      return f;
    }
    if (t.kind != Token::Kind::kWord) Expected("a proposition or a condition");
    if (t.lower == "true") {
      Next();
      return Formula::True();
    }
    if (t.lower == "false") {
      Next();
      return Formula::False();
    }
    if (t.lower == "next" && Peek(1).text == "(") {
      Next();
      Next();
      const Token& name = ExpectName("a proposition name");
      if (!AcceptSymbol(")")) Expected("')' closing next(");
      return Atom(Lookup(name), Tense::kNext, ctx, name);
    }
    if (t.lower == "all" || t.lower == "any") {
      const std::string q = Next().lower;
      return Group(q, ctx, raw ? Tense::kCurrent : Tense::kPresent);
    }
    if (t.lower == "you") {
      Next();
      Tense tense = Tense::kPresent;
      if (AcceptWord("were")) {
        tense = Tense::kPast;
      } else if (!AcceptWord("are")) {
        Expected("'are' or 'were' after 'you'");
      }
      const bool negated = AcceptWord("not");
      const Token& verb = Peek();
      PropositionKind want;
      if (AcceptWord("sensing")) {
        want = PropositionKind::kSensor;
      } else if (AcceptWord("activating") || AcceptWord("doing")) {
        want = PropositionKind::kAction;
      } else if (AcceptWord("in")) {
        want = PropositionKind::kRegion;
      } else {
        Expected("'sensing', 'activating', 'doing' or 'in'");
      }
      std::optional<Formula> f;
      if (Peek().lower == "all" || Peek().lower == "any") {
        const std::string q = Next().lower;
        f = Group(q, ctx, tense);
      } else {
        const Token& name = ExpectName("a proposition name");
        const Proposition& p = Lookup(name);
        const bool ok = want == PropositionKind::kAction
                            ? IsSystem(p) && p.kind != PropositionKind::kRegion
                            : p.kind == want;
        RAMPART_THROW_IF(!ok, At(name), "'{}' is a {}, not a {} ('you are {} …' needs a {})",
                         p.name, PropositionKindName(p.kind), PropositionKindName(want), verb.lower,
                         PropositionKindName(want));
        f = Atom(p, tense, ctx, name);
      }
      return negated ? Formula::Not(*f) : *f;
    }
    const Token name = ExpectName("a proposition or a condition");
    const Proposition& p = Lookup(name);
    if (AcceptSymbol("'")) return Atom(p, Tense::kNext, ctx, name);
    return Atom(p, raw ? Tense::kCurrent : Tense::kPresent, ctx, name);
  }

  // A formula that ends the sentence.
  Formula WholeFormula(Context ctx, bool raw = false) {
    past_seen_ = false;
    Formula f = Expr(ctx, raw);
    ExpectEnd();
    return f;
  }

  std::string Text() const {
    std::string s = line_->text;
    if (auto h = s.find('#'); h != std::string::npos) s = s.substr(0, h);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(0, 1);
    return s;
  }
  void Add(Section s, Formula f, const std::string& suffix = "") {
    spec_.Add(s, std::move(f), LineStart(), Text() + suffix);
  }
  // An invariant that also constrains the initial state, checked for contradictions at the end.
  void AddInvariant(const Formula& now, const Formula& next) {
    Add(Section::kSysTrans, next);
    Add(Section::kSysInit, now, " (initially)");
    invariants_.push_back({now, LineStart(), Text()});
  }

  // --- sentences
  void Sentence() {
    const Token& first = Peek();
    if (first.kind == Token::Kind::kSection) return RawFormula();
    const std::string w = first.lower;
    if ((w == "sensors" || w == "actions" || w == "memory" || w == "regions") &&
        Peek(1).text == ":")
      return;  // declared in the first pass
    if (w == "group") return;
    if (Peek(1).lower == "is" && Peek(2).lower == "set") return Memory();
    if (w == "env" || w == "environment" || w == "robot") return Starts();
    if (w == "visit") {
      Next();
      if (Peek().lower == "all" && Peek(1).kind == Token::Kind::kWord &&
          groups_.count(Peek(1).text) != 0) {
        Next();
        const Token g = Next();
        for (const auto& m : groups_.at(g.text)) {
          const Proposition& p = props_[static_cast<std::size_t>(index_.at(m))];
          Add(Section::kSysLiveness, Formula::Var(p.variable), fmt::format(" [{}]", m));
        }
        ExpectEnd();
        return;
      }
      return Add(Section::kSysLiveness, WholeFormula(Context::kLiveness));
    }
    if (w == "infinitely") {
      Next();
      ExpectWord("often");
      return Add(Section::kSysLiveness, WholeFormula(Context::kLiveness));
    }
    if (w == "always" || w == "never") {
      Next();
      const std::size_t start = pos_;
      Formula next = WholeFormula(Context::kSysTrans);
      if (w == "never") next = Formula::Not(next);
      if (past_seen_) return Add(Section::kSysTrans, next);
      pos_ = start;
      Formula now = WholeFormula(Context::kInit);
      if (w == "never") now = Formula::Not(now);
      return AddInvariant(now, next);
    }
    if (w == "do") return DoIff();
    if (w == "if") return IfThen();
    if (w == "assume") return Assume();
    const std::string near = Nearest(first.text, SentenceStarts());
    RAMPART_THROW(
        At(first),
        "sentence not understood at word '{}': expected a sentence starting with one of "
        "'Env starts with', 'Robot starts with', 'visit', 'infinitely often', 'do', 'if', "
        "'always', 'never', 'assume', 'group', 'X is set on', 'sensors:', 'actions:', "
        "'memory:', 'regions:' or a raw [SECTION] formula{}",
        first.text, near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near));
  }

  void RawFormula() {
    const Token sec = Next();
    static const std::pair<const char*, Section> kSections[] = {
        {"ENV_INIT", Section::kEnvInit},         {"SYS_INIT", Section::kSysInit},
        {"ENV_TRANS", Section::kEnvTrans},       {"SYS_TRANS", Section::kSysTrans},
        {"ENV_LIVENESS", Section::kEnvLiveness}, {"SYS_LIVENESS", Section::kSysLiveness}};
    for (const auto& [name, s] : kSections) {
      if (sec.text == name) {
        const Context ctx = s == Section::kEnvInit || s == Section::kSysInit ? Context::kInit
                            : s == Section::kEnvTrans                        ? Context::kEnvTrans
                            : s == Section::kSysTrans                        ? Context::kSysTrans
                                                                             : Context::kLiveness;
        Formula f = WholeFormula(ctx, /*raw=*/true);
        if (s == Section::kSysInit || s == Section::kEnvInit)
          invariants_.push_back({f, LineStart(), Text()});
        return Add(s, std::move(f));
      }
    }
    RAMPART_THROW(At(sec),
                  "unknown section '[{}]': expected [ENV_INIT], [SYS_INIT], [ENV_TRANS], "
                  "[SYS_TRANS], [ENV_LIVENESS] or [SYS_LIVENESS]",
                  sec.text);
  }

  void Starts() {
    const Token who = Next();
    const bool env = who.lower != "robot";
    ExpectWord("starts");
    if (!env && AcceptWord("in")) {
      const Token r = ExpectName("a region name");
      const Proposition& p = Lookup(r);
      RAMPART_THROW_IF(p.kind != PropositionKind::kRegion, At(r),
                       "'{}' is a {}, not a region ('Robot starts in' needs a region)", p.name,
                       PropositionKindName(p.kind));
      ExpectEnd();
      return Add(Section::kSysInit, Formula::Var(p.variable));
    }
    ExpectWord("with");
    std::map<std::string, bool>& values = env ? env_start_ : sys_start_;
    std::map<std::string, SourceLocation>& where = env ? env_start_where_ : sys_start_where_;
    (env ? env_start_line_ : sys_start_line_) = LineStart();
    if (Peek().lower == "false" || Peek().lower == "true") {
      (env ? env_default_ : sys_default_) = Next().lower == "true";
      ExpectEnd();
      return;
    }
    do {
      const bool value = !AcceptWord("not");
      const Token name = ExpectName("a proposition name, 'not' or 'false'");
      const Proposition& p = Lookup(name);
      RAMPART_THROW_IF(env && IsSystem(p), At(name),
                       "'{}' is a {}: 'Env starts with' lists sensors (use 'Robot starts with')",
                       p.name, PropositionKindName(p.kind));
      RAMPART_THROW_IF(!env && !IsSystem(p), At(name),
                       "'{}' is a sensor: 'Robot starts with' lists actions and memory (use 'Env "
                       "starts with')",
                       p.name);
      RAMPART_THROW_IF(p.kind == PropositionKind::kRegion, At(name),
                       "'{}' is a region: write 'Robot starts in {}'", p.name, p.name);
      if (auto it = values.find(p.name); it != values.end() && it->second != value) {
        RAMPART_THROW(At(name), "contradiction: '{}' starts {} here but {} at {}", p.name,
                      value ? "true" : "false", it->second ? "true" : "false",
                      where.at(p.name).ToString());
      }
      values[p.name] = value;
      where[p.name] = At(name);
    } while (AcceptSymbol(",") || AcceptWord("and"));
    ExpectEnd();
  }

  void Memory() {
    const Token m = Next();
    const Proposition& p = Lookup(m);
    RAMPART_THROW_IF(!IsSystem(p) || p.kind == PropositionKind::kRegion, At(m),
                     "'{}' is a {}: only memory and actions can be set and reset", p.name,
                     PropositionKindName(p.kind));
    ExpectWord("is");
    ExpectWord("set");
    ExpectWord("on");
    // conditions refer to the current step: memory remembers what has happened
    past_seen_ = false;
    for (std::size_t i = pos_; i + 1 < line_->tokens.size(); ++i) {
      if (line_->tokens[i].lower == "and" && line_->tokens[i + 1].lower == "reset") {
        limit_ = i;
        break;
      }
    }
    if (AtEnd()) Expected("a condition after 'set on'");
    Formula set = Disjunction(Context::kInit, true);
    if (!AtEnd()) Expected("'and reset on …' or the end of the sentence");
    limit_ = static_cast<std::size_t>(-1);
    std::optional<Formula> reset;
    if (AcceptWord("and")) {
      ExpectWord("reset");
      ExpectWord("on");
      reset = Disjunction(Context::kInit, true);
    }
    ExpectEnd();
    const Formula now = Formula::Var(p.variable);
    const Formula next = Formula::Var(p.variable, true);
    const Formula keep = reset ? Formula::And(now, Formula::Not(*reset)) : now;
    Add(Section::kSysTrans, Formula::Iff(next, Formula::Or(set, keep)));
  }

  void DoIff() {
    ExpectWord("do");
    const bool negated = AcceptWord("not");
    const Token a = ExpectName("an action name");
    const Proposition& p = Lookup(a);
    RequireDoable(p, a);
    ExpectWord("if");
    ExpectWord("and");
    ExpectWord("only");
    ExpectWord("if");
    Formula act = Formula::Var(p.variable, true);
    if (negated) act = Formula::Not(act);
    Add(Section::kSysTrans, Formula::Iff(act, WholeFormula(Context::kSysTrans)));
  }

  void RequireDoable(const Proposition& p, const Token& at) const {
    RAMPART_THROW_IF(!IsSystem(p), At(at),
                     "'{}' is a sensor: the robot cannot do it (only actions, memory and regions)",
                     p.name);
  }

  void IfThen() {
    ExpectWord("if");
    const Formula cond = Expr(Context::kSysTrans, false);
    AcceptSymbol(",");
    ExpectWord("then");
    Formula then = Formula::True();
    if (AcceptWord("do")) {
      const bool negated = AcceptWord("not");
      const Token a = ExpectName("an action name");
      const Proposition& p = Lookup(a);
      RequireDoable(p, a);
      then = Formula::Var(p.variable, true);
      if (negated) then = Formula::Not(then);
      while (AcceptWord("and")) {
        AcceptWord("do");
        const bool neg = AcceptWord("not");
        const Token b = ExpectName("an action name");
        const Proposition& q = Lookup(b);
        RequireDoable(q, b);
        Formula fb = Formula::Var(q.variable, true);
        then = Formula::And(then, neg ? Formula::Not(fb) : fb);
      }
      ExpectEnd();
    } else {
      then = WholeFormula(Context::kSysTrans);
    }
    Add(Section::kSysTrans, Formula::Implies(cond, then));
  }

  void Assume() {
    ExpectWord("assume");
    if (AcceptWord("always")) return Add(Section::kEnvTrans, WholeFormula(Context::kEnvTrans));
    if (AcceptWord("infinitely")) {
      ExpectWord("often");
      return Add(Section::kEnvLiveness, WholeFormula(Context::kLiveness));
    }
    Expected("'always' or 'infinitely often' after 'assume'");
  }

  // --- the end: initial conditions, regions, forbidden actions, contradictions
  void Finish() {
    for (int env = 1; env >= 0; --env) {
      const bool any = env ? (env_default_.has_value() || !env_start_.empty())
                           : (sys_default_.has_value() || !sys_start_.empty());
      if (!any) continue;
      const bool dflt = (env ? env_default_ : sys_default_).value_or(false);
      const auto& values = env ? env_start_ : sys_start_;
      const SourceLocation& line = env ? env_start_line_ : sys_start_line_;
      for (const auto& p : props_) {
        if ((p.kind == PropositionKind::kSensor) != static_cast<bool>(env)) continue;
        if (p.kind == PropositionKind::kRegion) continue;
        auto it = values.find(p.name);
        const bool v = it != values.end() ? it->second : dflt;
        const Formula lit = v ? Formula::Var(p.variable) : Formula::Not(Formula::Var(p.variable));
        const std::string text =
            fmt::format("{} starts with {}{}", env ? "Env" : "Robot", v ? "" : "not ", p.name);
        spec_.Add(env ? Section::kEnvInit : Section::kSysInit, lit, line, text);
        invariants_.push_back({lit, line, text});
      }
    }
    // regions: exactly one at a time
    std::vector<int> regions;
    for (const auto& p : props_) {
      if (p.kind == PropositionKind::kRegion) regions.push_back(p.variable);
    }
    if (!regions.empty()) {
      for (const bool primed : {false, true}) {
        std::optional<Formula> one;
        for (int r : regions) {
          Formula only = Formula::Var(r, primed);
          for (int q : regions) {
            if (q != r) only = Formula::And(only, Formula::Not(Formula::Var(q, primed)));
          }
          one = one ? Formula::Or(*one, only) : only;
        }
        const SourceLocation where = props_[0].where;
        spec_.Add(primed ? Section::kSysTrans : Section::kSysInit, *one,
                  SourceLocation{source_, 0, 0}, "the robot is in exactly one region");
        if (!primed) {
          region_invariant_ = invariants_.size();
          invariants_.push_back({*one, where, "the robot is in exactly one region"});
        }
      }
    }
    for (const auto& p : props_) {
      if (p.kind != PropositionKind::kAction || options_.impossible_actions.count(p.name) == 0)
        continue;
      const std::string text =
          fmt::format("always not {} (no behaviour of the design library satisfies it)", p.name);
      spec_.Add(Section::kSysInit, Formula::Not(Formula::Var(p.variable)), p.where, text);
      spec_.Add(Section::kSysTrans, Formula::Not(Formula::Var(p.variable, true)), p.where, text);
      invariants_.push_back({Formula::Not(Formula::Var(p.variable)), p.where, text});
      forbidden_.push_back(p.name);
    }
    CheckContradictions();
  }

  struct Invariant {
    Formula f;
    SourceLocation where;
    std::string text;
  };

  // The invariants (initial conditions, `always` invariants over present values, exactly one
  // region, forbidden actions) hold together in some initial state, else an error naming the first
  // one that cannot hold with those before it and, when there is one, an earlier one it cannot hold
  // with. One satisfiability check of all of them decides the common case; a contradiction is
  // located by bisecting for the shortest contradictory prefix, then checked pair by pair.
  void CheckContradictions() {
    detail::InitialStateCheck check(spec_.variables().size(), kMaxContradictionSteps);
    // what the check evaluates: each invariant's formula, or "exactly one of the regions"
    std::vector<detail::Constraint> constraints(invariants_.size());
    for (std::size_t i = 0; i < invariants_.size(); ++i) {
      if (i == region_invariant_) {
        for (const auto& p : props_) {
          if (p.kind == PropositionKind::kRegion) constraints[i].exactly_one.push_back(p.variable);
        }
      } else {
        constraints[i].formula = &invariants_[i].f;
      }
    }
    std::vector<const Invariant*> checking;  // the invariants of the check under way
    auto satisfiable = [&](std::vector<const Invariant*> invs) {
      checking = std::move(invs);
      std::vector<const detail::Constraint*> cs;
      cs.reserve(checking.size());
      for (const Invariant* inv : checking)
        cs.push_back(&constraints[static_cast<std::size_t>(inv - invariants_.data())]);
      return check.Satisfiable(cs);
    };
    auto prefix = [&](std::size_t n) {
      std::vector<const Invariant*> invs;
      for (std::size_t i = 0; i < n; ++i) invs.push_back(&invariants_[i]);
      return invs;
    };
    try {
      if (satisfiable(prefix(invariants_.size()))) return;
      std::size_t sat = 0, unsat = invariants_.size();  // prefix lengths
      while (unsat - sat > 1) {
        const std::size_t mid = sat + (unsat - sat) / 2;
        (satisfiable(prefix(mid)) ? sat : unsat) = mid;
      }
      const Invariant& inv = invariants_[unsat - 1];
      if (!satisfiable({&inv})) {
        RAMPART_THROW(inv.where, "contradiction: '{}' can never hold", inv.text);
      }
      for (std::size_t i = 0; i + 1 < unsat; ++i) {
        const Invariant& earlier = invariants_[i];
        if (!satisfiable({&earlier, &inv})) {
          RAMPART_THROW(inv.where,
                        "contradiction: '{}' cannot hold together with '{}' ({}): no initial state "
                        "satisfies both",
                        inv.text, earlier.text, earlier.where.ToString());
        }
      }
      RAMPART_THROW(inv.where,
                    "contradiction: '{}' cannot hold together with the initial conditions and "
                    "invariants before it",
                    inv.text);
    } catch (const detail::CheckBudgetExhausted& e) {
      const Invariant& at = *checking.at(e.constraint);
      RAMPART_THROW(at.where,
                    "contradiction check: '{}' and the initial conditions and invariants sharing "
                    "its propositions take more than {} steps to check (limit {}, "
                    "task::kMaxContradictionSteps)",
                    at.text, kMaxContradictionSteps, kMaxContradictionSteps);
    }
  }

  std::string source_;
  CompileOptions options_;
  synth::Specification spec_;
  std::vector<Proposition> props_;
  std::map<std::string, PropositionKind> kinds_;
  std::map<std::string, int> index_;
  std::map<std::string, std::vector<std::string>> groups_;
  std::map<std::string, SourceLocation> group_where_;
  std::map<std::string, bool> env_start_, sys_start_;
  std::map<std::string, SourceLocation> env_start_where_, sys_start_where_;
  SourceLocation env_start_line_, sys_start_line_;
  std::optional<bool> env_default_, sys_default_;
  std::vector<Invariant> invariants_;
  std::size_t region_invariant_ = static_cast<std::size_t>(-1);  // "exactly one region", if any
  std::vector<std::string> forbidden_;
  const Line* line_ = nullptr;
  std::size_t pos_ = 0;
  std::size_t limit_ = static_cast<std::size_t>(-1);
  bool past_seen_ = false;
  int nesting_ = 0;  // parser recursion levels, see Nesting
  int num_regions_ = 0;
};

}  // namespace

CompiledTask CompileTask(const std::string& text, const std::string& source,
                         const CompileOptions& options) {
  Compiler c(source, options);
  const std::vector<Line> lines = c.Split(text);
  RAMPART_THROW_IF(lines.empty(), (SourceLocation{source, 1, 1}),
                   "empty task: expected sentences such as 'visit goal'");
  c.Declare(lines);
  return c.Compile(lines);
}

std::vector<std::string> DeclaredActions(const std::string& text, const std::string& source) {
  Compiler c(source, {});
  c.Declare(c.Split(text));
  return c.Actions();
}

CompiledTask LoadTask(const std::filesystem::path& path, const CompileOptions& options) {
  return CompileTask(ReadFileToString(path), path.string(), options);
}

}  // namespace rampart::task
