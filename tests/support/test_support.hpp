// Helpers shared by rampart's tests.
#pragma once

#include <spdlog/spdlog.h>

#include <filesystem>
#include <string>

#include "rampart/common/error.hpp"

namespace rampart::testing {

/** The message of the InputError @p f throws, or "(no error)" if it throws none. */
template <typename F>
std::string InputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/** The source tree (for data/ and tests/data/). */
std::filesystem::path SourceDir();
/** A fresh, empty directory for this test's outputs, under the build tree. */
std::filesystem::path TempDir();

/**
 * Declares, for the scope of the object, that the test expects warnings: the listener in
 * test_main.cpp otherwise fails any test that logs at warning level or above.
 */
class ExpectWarnings {
 public:
  ExpectWarnings();
  ~ExpectWarnings();
  ExpectWarnings(const ExpectWarnings&) = delete;
  ExpectWarnings& operator=(const ExpectWarnings&) = delete;
  /** Number of warnings logged while this object lived. */
  int count() const;
};

/** Warnings logged since the current test began (for the listener and ExpectWarnings). */
int WarningsSoFar();
bool WarningsExpected();
void ResetWarnings();

}  // namespace rampart::testing
