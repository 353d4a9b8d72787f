#include "rampart/common/yaml.hpp"

#include <algorithm>

#include "rampart/common/file.hpp"

namespace rampart {

namespace {
// The largest YAML text parsed: 4 MiB. rampart's YAML inputs (scenarios, libraries, structures,
// templates, native map headers) are a few kilobytes; yaml-cpp takes about 85 bytes of memory per
// byte of input, so the bound keeps a hostile file to a few hundred megabytes.
constexpr std::size_t kMaxYamlBytes = std::size_t{4} << 20;
}  // namespace

YamlFile YamlFile::Load(const std::filesystem::path& path) {
  return Parse(ReadFileToString(path), path.string());
}

YamlFile YamlFile::Parse(const std::string& text, const std::string& source) {
  RAMPART_THROW_IF(text.size() > kMaxYamlBytes, SourceLocation{source},
                   "a YAML file of {} bytes is larger than this reader accepts ({} bytes)",
                   text.size(), kMaxYamlBytes);
  try {
    YAML::Node root = YAML::Load(text);
    return YamlFile(std::move(root), source);
  } catch (const YAML::Exception& e) {
    SourceLocation where{source, e.mark.line + 1, e.mark.column + 1};
    if (e.mark.is_null()) where = SourceLocation{source};
    throw InputError(where, "invalid YAML: " + e.msg);
  }
}

SourceLocation YamlFile::Where(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return SourceLocation{source_};
  return SourceLocation{source_, m.line + 1, m.column + 1};
}

void YamlFile::RequireMap(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) RAMPART_THROW(Where(node), "{} must be a mapping of keys to values", what);
}

void YamlFile::RequireSequence(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) RAMPART_THROW(Where(node), "{} must be a list", what);
}

YAML::Node YamlFile::Child(const YAML::Node& node, const std::string& key) const {
  if (!node.IsMap()) RAMPART_THROW(Where(node), "expected a mapping with field '{}'", key);
  return node[key];
}

void YamlFile::RejectUnknownKeys(const YAML::Node& node,
                                 const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    // a key may itself be a map or a list in YAML ({a: 1}: x); ours are plain names
    if (!kv.first.IsScalar()) RAMPART_THROW(Where(kv.first), "a field name must be a plain word");
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      RAMPART_THROW(Where(kv.first), "unknown field '{}' (expected one of: {})", key, list);
    }
  }
}

}  // namespace rampart
