#include "rampart/common/error.hpp"

namespace rampart {

std::string SourceLocation::ToString() const {
  if (line <= 0) return source;
  if (column <= 0) return fmt::format("{}:{}", source, line);
  return fmt::format("{}:{}:{}", source, line, column);
}

namespace {
std::string Compose(const SourceLocation& where, const std::string& problem) {
  const std::string prefix = where.ToString();
  return prefix.empty() ? problem : prefix + ": " + problem;
}
}  // namespace

InputError::InputError(SourceLocation where, const std::string& problem)
    : std::runtime_error(Compose(where, problem)), where_(std::move(where)), problem_(problem) {}

InputError::InputError(const std::string& problem)
    : std::runtime_error(problem), problem_(problem) {}

namespace internal {
void ThrowInternal(const char* condition, const char* file, int line, const std::string& detail) {
  std::string message =
      fmt::format("rampart internal error: ({}) failed at {}:{}", condition, file, line);
  if (!detail.empty()) message += ": " + detail;
  throw InternalError(message);
}
}  // namespace internal

}  // namespace rampart
