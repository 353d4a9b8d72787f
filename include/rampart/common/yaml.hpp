/** @file
 * Reading YAML input files (yaml-cpp) with errors that name the file, line and column.
 *
 * @code
 *   const YamlFile file = YamlFile::Load(path);
 *   const double res = file.Required<double>(file.root(), "resolution");
 *   const auto yaw = file.Optional<double>(file.root(), "yaw");
 * @endcode
 */
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rampart/common/error.hpp"

namespace rampart {

namespace internal {
template <typename T>
constexpr const char* YamlTypeName() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean";
  if constexpr (std::is_integral_v<T>) return "an integer";
  if constexpr (std::is_floating_point_v<T>) return "a number";
  if constexpr (std::is_same_v<T, std::string>) return "a string";
  return "a value of the expected type";
}
}  // namespace internal

class YamlFile {
 public:
  /** Parses @p path. @throws InputError with line and column on a syntax error or a missing file.
   */
  static YamlFile Load(const std::filesystem::path& path);
  /** Parses text; @p source names it in messages. */
  static YamlFile Parse(const std::string& text, const std::string& source);

  const YAML::Node& root() const { return root_; }
  const std::string& source() const { return source_; }
  /** The location of @p node in this file (1-based line and column). */
  SourceLocation Where(const YAML::Node& node) const;

  /** @throws InputError unless @p node is a map. */
  void RequireMap(const YAML::Node& node, const std::string& what) const;
  /** @throws InputError unless @p node is a sequence. */
  void RequireSequence(const YAML::Node& node, const std::string& what) const;

  /** node[key] converted to T. @throws InputError if missing or of the wrong type. */
  template <typename T>
  T Required(const YAML::Node& node, const std::string& key) const {
    const YAML::Node child = Child(node, key);
    if (!child) RAMPART_THROW(Where(node), "missing field '{}'", key);
    return As<T>(child, key);
  }

  /** node[key] converted to T, or nullopt if absent. @throws InputError if of the wrong type. */
  template <typename T>
  std::optional<T> Optional(const YAML::Node& node, const std::string& key) const {
    const YAML::Node child = Child(node, key);
    if (!child || child.IsNull()) return std::nullopt;
    return As<T>(child, key);
  }

  /** @p node converted to T; @p what names it in the message. */
  template <typename T>
  T As(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) {
      RAMPART_THROW(Where(node), "field '{}' must be {}", what, internal::YamlTypeName<T>());
    }
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      RAMPART_THROW(Where(node), "field '{}' must be {}, got '{}'", what,
                    internal::YamlTypeName<T>(), node.Scalar());
    }
  }

  /** A sequence of scalars. @throws InputError if not a sequence of T (or of the wrong length when
   * @p expected_size >= 0). */
  template <typename T>
  std::vector<T> Sequence(const YAML::Node& node, const std::string& key,
                          int expected_size = -1) const {
    const YAML::Node child = Child(node, key);
    if (!child) RAMPART_THROW(Where(node), "missing field '{}'", key);
    if (!child.IsSequence()) RAMPART_THROW(Where(child), "field '{}' must be a list", key);
    if (expected_size >= 0 && static_cast<int>(child.size()) != expected_size) {
      RAMPART_THROW(Where(child), "field '{}' must have {} elements, got {}", key, expected_size,
                    child.size());
    }
    std::vector<T> out;
    for (const auto& item : child) out.push_back(As<T>(item, key));
    return out;
  }

  /** Throws InputError for the first key of the map @p node that is not in @p allowed. */
  void RejectUnknownKeys(const YAML::Node& node, const std::vector<std::string>& allowed) const;

 private:
  YamlFile(YAML::Node root, std::string source)
      : root_(std::move(root)), source_(std::move(source)) {}
  YAML::Node Child(const YAML::Node& node, const std::string& key) const;

  YAML::Node root_;
  std::string source_;
};

}  // namespace rampart
