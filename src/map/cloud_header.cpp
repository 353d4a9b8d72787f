#include <fmt/format.h>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <vector>

#include "map/cloud_header_internal.hpp"

namespace rampart::map::internal {

namespace {

constexpr std::uint64_t kMaxPoints = 200'000'000;
// LZF (PCD's binary_compressed): a back reference of 3 bytes copies at most 264 bytes.
constexpr std::uint64_t kMaxLzfExpansion = 88;

std::vector<std::string> Words(const std::string& line) {
  std::istringstream ss(line);
  std::vector<std::string> w;
  for (std::string s; ss >> s;) w.push_back(s);
  return w;
}

bool ParseU64(const std::string& s, std::uint64_t* v) {
  if (s.empty() || s.size() > 18) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  *v = std::stoull(s);
  return true;
}

}  // namespace

std::string CheckPcdHeader(const std::string& bytes) {
  if (bytes.empty()) return "empty file";
  std::map<std::string, std::vector<std::string>> keys;
  std::size_t pos = 0;
  std::string data_kind;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) return "the header never reaches its DATA line";
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // PCL's header parser crashes on blank lines and on lines that start with white space
    if (line.empty() || line[0] == ' ' || line[0] == '\t' || line[0] == '\r') {
      return "blank or indented line in the header";
    }
    if (line[0] == '#') continue;
    const auto w = Words(line);
    if (w.empty()) return "blank or indented line in the header";
    if (w[0] == "DATA") {
      if (w.size() != 2) return "malformed DATA line";
      data_kind = w[1];
      break;
    }
    static const char* kKnown[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE",      "TYPE",
                                   "COUNT",   "WIDTH",  "HEIGHT",  "VIEWPOINT", "POINTS"};
    bool known = false;
    for (const char* k : kKnown) known |= (w[0] == k);
    if (!known) return fmt::format("not a PCD header line: '{}'", line.substr(0, 40));
    keys[w[0] == "COLUMNS" ? "FIELDS" : w[0]] = std::vector<std::string>(w.begin() + 1, w.end());
  }
  if (data_kind.empty()) return "no DATA line in the header";
  for (const char* k : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "POINTS"}) {
    if (!keys.count(k)) return fmt::format("the header has no {} line", k);
  }
  const std::size_t n = keys["FIELDS"].size();
  if (n == 0 || keys["SIZE"].size() != n || keys["TYPE"].size() != n ||
      (keys.count("COUNT") && keys["COUNT"].size() != n)) {
    return "FIELDS, SIZE, TYPE and COUNT do not list the same number of fields";
  }
  std::uint64_t point_bytes = 0, values_per_point = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t size = 0, count = 1;
    if (!ParseU64(keys["SIZE"][i], &size) || (size != 1 && size != 2 && size != 4 && size != 8)) {
      return fmt::format("field {} has size '{}' (expected 1, 2, 4 or 8)", keys["FIELDS"][i],
                         keys["SIZE"][i]);
    }
    const std::string& t = keys["TYPE"][i];
    if (t != "F" && t != "I" && t != "U")
      return fmt::format("field type '{}' (expected F, I or U)", t);
    if (t == "F" && size != 4 && size != 8) return "a float field must have size 4 or 8";
    if (keys.count("COUNT") &&
        (!ParseU64(keys["COUNT"][i], &count) || count == 0 || count > 4096)) {
      return fmt::format("field {} has count '{}'", keys["FIELDS"][i], keys["COUNT"][i]);
    }
    point_bytes += size * count;
    values_per_point += count;
  }
  std::uint64_t width = 0, height = 0, points = 0;
  if (keys["WIDTH"].size() != 1 || !ParseU64(keys["WIDTH"][0], &width) ||
      keys["HEIGHT"].size() != 1 || !ParseU64(keys["HEIGHT"][0], &height) ||
      keys["POINTS"].size() != 1 || !ParseU64(keys["POINTS"][0], &points)) {
    return "WIDTH, HEIGHT and POINTS must be non-negative integers";
  }
  if (width > kMaxPoints || height > kMaxPoints || width * height != points) {
    return fmt::format("WIDTH x HEIGHT ({} x {}) does not equal POINTS ({})", width, height,
                       points);
  }
  if (points > kMaxPoints) return fmt::format("{} points is more than this reader accepts", points);
  if (points == 0) return "the cloud has no points";
  const std::uint64_t remaining = bytes.size() - pos;
  if (data_kind == "ascii") {
    // every point is one line of exactly values_per_point numbers
    std::uint64_t seen = 0;
    while (seen < points && pos < bytes.size()) {
      std::size_t end = bytes.find('\n', pos);
      if (end == std::string::npos) end = bytes.size();
      const auto w = Words(bytes.substr(pos, end - pos));
      pos = end + 1;
      if (w.empty()) continue;
      if (w.size() != values_per_point) {
        return fmt::format("point {} has {} values, the header promises {}", seen + 1, w.size(),
                           values_per_point);
      }
      for (const auto& v : w) {
        char* stop = nullptr;
        std::strtod(v.c_str(), &stop);
        if (stop == v.c_str() || *stop != '\0') {
          return fmt::format("point {} has a value '{}' that is not a number", seen + 1,
                             v.substr(0, 20));
        }
      }
      ++seen;
    }
    if (seen < points)
      return fmt::format("truncated: {} points, the header promises {}", seen, points);
    return {};
  }
  if (data_kind == "binary") {
    if (remaining < points * point_bytes) {
      return fmt::format("truncated: {} bytes of binary data, the header promises {}", remaining,
                         points * point_bytes);
    }
    return {};
  }
  if (data_kind == "binary_compressed") {
    if (remaining < 8) return "truncated: no compressed data sizes after the header";
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, bytes.data() + pos, 4);
    std::memcpy(&uncompressed, bytes.data() + pos + 4, 4);
    if (uncompressed != points * point_bytes) {
      return fmt::format("compressed data unpacks to {} bytes, the header promises {}",
                         uncompressed, points * point_bytes);
    }
    if (compressed == 0 || compressed > remaining - 8) {
      return fmt::format("truncated: {} bytes of compressed data, the file holds {}", compressed,
                         remaining - 8);
    }
    // PCL allocates the uncompressed size before unpacking: an LZF token of at most 3 bytes
    // unpacks to at most 264, so a claim above 88 times the compressed size is a lie
    if (static_cast<std::uint64_t>(uncompressed) > kMaxLzfExpansion * compressed) {
      return fmt::format(
          "{} bytes of compressed data cannot unpack to {} bytes (LZF expands at most {} times)",
          compressed, uncompressed, kMaxLzfExpansion);
    }
    return {};
  }
  return fmt::format("unknown DATA kind '{}' (expected ascii, binary or binary_compressed)",
                     data_kind);
}

std::string CheckPlyHeader(const std::string& bytes) {
  if (bytes.rfind("ply\n", 0) != 0 && bytes.rfind("ply\r\n", 0) != 0) {
    return "not a PLY file (expected 'ply' on the first line)";
  }
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t fixed_bytes = 0;  // per item, when it has no list property
    bool has_list = false;
    std::vector<std::string> props;
  };
  std::vector<Element> elements;
  std::string format;
  std::size_t pos = bytes.find('\n') + 1;
  bool ended = false;
  auto type_size = [](const std::string& t) -> int {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
        t == "float32") {
      return 4;
    }
    if (t == "double" || t == "float64") return 8;
    return 0;
  };
  while (pos < bytes.size()) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) break;
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // PCL finds a line's keyword after any white space, then splits the line at spaces and tabs
    // only and asserts that the first piece is the keyword (obj_info): a line that begins with
    // other white space (a vertical tab) aborts the process
    if (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) {
      return fmt::format("a header line begins with white space: '{}'", line.substr(0, 60));
    }
    const auto w = Words(line);
    if (w.empty()) continue;
    if (w[0] == "end_header") {
      ended = true;
      break;
    }
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() != 3 ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian")) {
        return fmt::format("malformed format line '{}'", line.substr(0, 60));
      }
      format = w[1];
    } else if (w[0] == "element") {
      Element e;
      if (w.size() != 3 || !ParseU64(w[2], &e.count) || e.count > kMaxPoints) {
        return fmt::format("malformed element line '{}'", line.substr(0, 60));
      }
      e.name = w[1];
      elements.push_back(e);
    } else if (w[0] == "property") {
      if (elements.empty()) return "a property before any element";
      Element& e = elements.back();
      if (w.size() == 5 && w[1] == "list") {
        if (!type_size(w[2]) || !type_size(w[3]))
          return fmt::format("unknown list type in '{}'", line);
        e.has_list = true;
        e.props.push_back(w[4]);
      } else if (w.size() == 3 && type_size(w[1])) {
        e.fixed_bytes += type_size(w[1]);
        e.props.push_back(w[2]);
      } else {
        return fmt::format("malformed property line '{}'", line.substr(0, 60));
      }
    } else {
      return fmt::format("unknown header line '{}'", line.substr(0, 60));
    }
  }
  if (!ended) return "the header has no end_header line";
  if (format.empty()) return "the header has no format line";
  const Element* vertex = nullptr;
  for (const auto& e : elements) {
    if (e.name == "vertex") vertex = &e;
  }
  if (!vertex) return "no vertex element";
  auto has = [&](const char* p) {
    for (const auto& q : vertex->props) {
      if (q == p) return true;
    }
    return false;
  };
  if (!has("x") || !has("y") || !has("z")) return "the vertices have no x, y, z properties";
  if (vertex->has_list) return "list properties on vertices are not supported";
  if (vertex->count == 0) return "the cloud has no points";
  const std::uint64_t remaining = bytes.size() - pos;
  if (format == "ascii") {
    // every element item is one line
    std::uint64_t lines = 0;
    for (std::size_t i = pos; i < bytes.size(); ++i) lines += bytes[i] == '\n';
    if (pos < bytes.size() && bytes.back() != '\n') ++lines;
    std::uint64_t items = 0;
    for (const auto& e : elements) items += e.count;
    if (lines < items) {
      return fmt::format("truncated: {} data lines, the header promises {}", lines, items);
    }
    return {};
  }
  // binary: everything up to and including the vertices must be fixed-size and present
  std::uint64_t need = 0;
  for (const auto& e : elements) {
    if (e.has_list) {
      if (&e == vertex) return "list properties on vertices are not supported";
      if (need + vertex->count * vertex->fixed_bytes > remaining) break;
      return "binary PLY with list elements before the vertices is not supported";
    }
    need += e.count * e.fixed_bytes;
    if (&e == vertex) break;
  }
  if (need > remaining) {
    return fmt::format("truncated: {} bytes of binary data, the header promises at least {}",
                       remaining, need);
  }
  // PCL's PLY reader mishandles list elements after the vertices; accept only fixed-size files
  // there
  for (const auto& e : elements) {
    if (e.has_list) return "binary PLY with face/list elements is not supported (vertices only)";
  }
  return {};
}

}  // namespace rampart::map::internal
