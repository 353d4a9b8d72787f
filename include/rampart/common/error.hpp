/** @file
 * Errors, in the three tiers of Drake's drake_assert.h:
 *
 *  - bad user input (a file, a flag, a spec) throws rampart::InputError, whose message names the
 * source (file), the line and column when known, and what was expected. Use RAMPART_THROW_IF /
 * RAMPART_THROW.
 *  - an invariant of rampart's own code that must hold in every build: RAMPART_DEMAND(cond), which
 *    throws rampart::InternalError (a bug in rampart, never the user's fault).
 *  - a debug-only check on a hot path: RAMPART_ASSERT(cond), compiled out when NDEBUG is defined.
 *
 * Only main() turns an exception into a message and an exit code (2 for InputError).
 */
#pragma once

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace rampart {

/** Where in an input a problem was found. Line and column are 1-based; 0 means unknown. */
struct SourceLocation {
  std::string source;  ///< file name, or a description such as "<string>" or "--resolution"
  int line = 0;
  int column = 0;

  /** "file:line:column", "file:line" or "file", depending on what is known. */
  std::string ToString() const;
};

/** Bad user input. what() is the full message "file:line:col: problem". */
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& problem);
  /** An error with no location (e.g. a bad combination of flags). */
  explicit InputError(const std::string& problem);

  const SourceLocation& where() const { return where_; }
  /** The message without the location prefix. */
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation where_;
  std::string problem_;
};

/** A broken invariant inside rampart: a bug, reported with the file and line of the check. */
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {
[[noreturn]] void ThrowInternal(const char* condition, const char* file, int line,
                                const std::string& detail);
}  // namespace internal

}  // namespace rampart

/** Throws rampart::InputError at @p where (a SourceLocation) with a fmt-formatted message. A braced
 * location with commas must be parenthesised: RAMPART_THROW((SourceLocation{file, line}), "…"). */
#define RAMPART_THROW(where, ...) throw ::rampart::InputError((where), ::fmt::format(__VA_ARGS__))

/** Throws rampart::InputError at @p where when @p cond holds. */
#define RAMPART_THROW_IF(cond, where, ...)       \
  do {                                           \
    if (cond) RAMPART_THROW(where, __VA_ARGS__); \
  } while (false)

/** Always-on invariant check: throws rampart::InternalError naming the condition, file and line. */
#define RAMPART_DEMAND(cond, ...)                                        \
  do {                                                                   \
    if (!(cond))                                                         \
      ::rampart::internal::ThrowInternal(#cond, __FILE__, __LINE__,      \
                                         ::fmt::format("" __VA_ARGS__)); \
  } while (false)

#ifdef NDEBUG
#define RAMPART_ASSERT(cond) \
  do {                       \
  } while (false)
#else
/** Debug-only invariant check (compiled out with NDEBUG); use on hot paths. */
#define RAMPART_ASSERT(cond) RAMPART_DEMAND(cond)
#endif
