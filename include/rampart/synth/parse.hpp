/** @file
 * Readers for slugs' two specification formats.
 *
 * `.slugsin` (what the slugs synthesizer reads): one formula per line in prefix notation over
 * Boolean variables — `! a`, `& a b`, `| a b`, `^ a b`, `1`, `0`, `x` and `x'` (next value) — plus
 * memory buffers:
 * `$ N f_0 … f_{N-1}` evaluates the N subformulas in order, each of which may refer to an earlier
 * one of the same buffer as `? i`, and stands for the last. Sections `[INPUT] [OUTPUT] [ENV_INIT]
 * [SYS_INIT] [ENV_TRANS] [SYS_TRANS] [ENV_LIVENESS] [SYS_LIVENESS]`; lines starting with `#` are
 * comments.
 *
 * `.structuredslugs` (what slugs' compiler reads): the same sections; declarations `name` or
 * `name: lo...hi`; formulas in infix with, from loosest to tightest, `<->`, `->`, `^`, `|`, `&`,
 * the unary
 * `!` and `next(…)`/`X`, and atoms `TRUE`, `FALSE`, Boolean variables (primed or not), and
 * comparisons `e1 OP e2` (OP one of `= != < <= > >=`) of integer expressions built from integer
 * variables, numerals and
 * `+`. As in slugs' compiler, a line that is already a valid prefix formula over Boolean variables
 * is read as one. Integer values and comparisons mean what they say; the BDD encoding follows
 * slugs' (see spec.hpp).
 *
 * Both throw rampart::InputError with "source:line:column: problem" on bad input: an undeclared or
 * twice-declared variable, a primed variable where the section forbids it, an integer constant
 * outside the range of the variable it is compared with, an unknown section, unbalanced
 * parentheses, a misused `$`/`?`, a stray token, an empty file; a formula nested deeper than
 * kMaxFormulaDepth ("formula nested too deeply (limit 1000)", at the token that goes too deep:
 * every nesting counts, parentheses, prefix and unary operators, `$` buffers and operator chains);
 * more than kMaxVariables variables or kMaxEncodingBits encoding bits.
 */
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "rampart/synth/spec.hpp"

namespace rampart::synth {

/** Parses a `.slugsin` text. @p source names it in error messages. @throws InputError */
Specification ParseSlugsin(std::string_view text, const std::string& source = "<string>");

/** Parses a `.structuredslugs` text. @throws InputError */
Specification ParseStructuredSlugs(std::string_view text, const std::string& source = "<string>");

/** Reads a specification file, choosing the format by extension (`.slugsin`, or `.structuredslugs`
 * /
 * `.slugs`). @throws InputError if the file is unreadable, the extension unknown, or the text is
 * bad. */
Specification LoadSpecification(const std::filesystem::path& path);

}  // namespace rampart::synth
