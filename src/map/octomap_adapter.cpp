#include "rampart/map/octomap_adapter.hpp"

#include <fcntl.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"

namespace rampart::map {

namespace {

// liboctomap announces every tree it reads on std::cerr and reports corrupt data with
// fprintf(stderr); rampart reports problems itself, in one line. While a tree is read, both the C++
// stream and file descriptor 2 point at /dev/null. (Process-wide, hence the mutex: reads are short
// and rare.)
class SilenceStderr {
 public:
  SilenceStderr() : lock_(Mutex()), saved_buf_(std::cerr.rdbuf(sink_.rdbuf())) {
    std::fflush(stderr);
    saved_fd_ = ::dup(STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_WRONLY);
    if (devnull >= 0) {
      ::dup2(devnull, STDERR_FILENO);
      ::close(devnull);
    }
  }
  ~SilenceStderr() {
    std::fflush(stderr);
    if (saved_fd_ >= 0) {
      ::dup2(saved_fd_, STDERR_FILENO);
      ::close(saved_fd_);
    }
    std::cerr.rdbuf(saved_buf_);
  }
  SilenceStderr(const SilenceStderr&) = delete;
  SilenceStderr& operator=(const SilenceStderr&) = delete;

 private:
  static std::mutex& Mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::ostringstream sink_;
  std::streambuf* saved_buf_;
  int saved_fd_ = -1;
};

// The depth of liboctomap's trees: leaves at depth 16, inner nodes at depth 15 or less.
constexpr int kTreeDepth = 16;

// What liboctomap's header reader (AbstractOcTree::readHeader) takes from a file, read the same
// way (the same tokens and types), so that the data starts where it starts for liboctomap.
struct TreeHeader {
  std::string id;
  unsigned size = 0;  // the number of nodes the file claims
  double res = 0.0;
  std::size_t data = 0;  // offset of the first data byte
};

bool ReadHeaderAsOctomapDoes(std::istream& s, TreeHeader* h) {
  const auto skip_line = [&s] {
    char c;
    do {
      c = static_cast<char>(s.get());
    } while (s.good() && c != '\n');
  };
  std::string token;
  bool read = false;
  while (s.good() && !read) {
    s >> token;
    if (token == "data") {
      read = true;
      skip_line();
    } else if (token.compare(0, 1, "#") == 0) {
      skip_line();
    } else if (token == "id") {
      s >> h->id;
    } else if (token == "res") {
      s >> h->res;
    } else if (token == "size") {
      s >> h->size;
    } else {
      skip_line();
    }
  }
  if (!read) return false;
  const std::streamoff at = s.good() ? static_cast<std::streamoff>(s.tellg()) : -1;
  h->data = at < 0 ? std::string::npos : static_cast<std::size_t>(at);
  return true;
}

// Walks a tree's data as liboctomap will read it, without building anything: counts the nodes
// and checks that the data is all there and no deeper than the tree. liboctomap trusts both (it
// recurses once per level, reads past the end as garbage, and allocates every node it reads), so
// a file of a few megabytes could otherwise overflow the stack or claim gigabytes.
class TreeScan {
 public:
  enum class Result { kOk, kTruncated, kTooDeep, kTooManyNodes };

  TreeScan(const std::string& text, std::size_t begin)
      : p_(text.data() + begin), end_(text.data() + text.size()) {}

  // .bt (OccupancyOcTreeBase::readBinaryNode): an inner node is two bytes of 2 bits per child
  // (00 none, 01 free leaf, 10 occupied leaf, 11 inner node, whose record follows depth first)
  Result Binary() {
    nodes_ = 1;  // the root
    return BinaryNode(0);
  }
  // .ot (OcTreeBaseImpl::readNodesRecurs): each node is @p value_bytes bytes of data and one byte
  // whose bit i says child i follows, depth first
  Result Full(std::size_t value_bytes) {
    nodes_ = 1;
    return FullNode(0, value_bytes);
  }
  std::uint64_t nodes() const { return nodes_; }

 private:
  Result BinaryNode(int depth) {
    if (end_ - p_ < 2) return Result::kTruncated;
    const unsigned bits = static_cast<unsigned char>(p_[0]) |
                          (static_cast<unsigned>(static_cast<unsigned char>(p_[1])) << 8);
    p_ += 2;
    for (int i = 0; i < 8; ++i) {
      if ((bits >> (2 * i)) & 3u) ++nodes_;
    }
    if (nodes_ > static_cast<std::uint64_t>(kMaxOctoMapNodes)) return Result::kTooManyNodes;
    for (int i = 0; i < 8; ++i) {
      if (((bits >> (2 * i)) & 3u) != 3u) continue;
      if (depth + 1 >= kTreeDepth) return Result::kTooDeep;
      if (const Result r = BinaryNode(depth + 1); r != Result::kOk) return r;
    }
    return Result::kOk;
  }
  Result FullNode(int depth, std::size_t value_bytes) {
    if (static_cast<std::size_t>(end_ - p_) < value_bytes + 1) return Result::kTruncated;
    const unsigned children = static_cast<unsigned char>(p_[value_bytes]);
    p_ += value_bytes + 1;
    for (int i = 0; i < 8; ++i) {
      if (!((children >> i) & 1u)) continue;
      if (depth + 1 > kTreeDepth) return Result::kTooDeep;
      if (++nodes_ > static_cast<std::uint64_t>(kMaxOctoMapNodes)) return Result::kTooManyNodes;
      if (const Result r = FullNode(depth + 1, value_bytes); r != Result::kOk) return r;
    }
    return Result::kOk;
  }

  const char* p_;
  const char* end_;
  std::uint64_t nodes_ = 0;
};

// Refuses a file liboctomap cannot read safely or that would make more than kMaxOctoMapNodes
// nodes, before liboctomap reads it.
void ScanTree(const std::filesystem::path& path, bool binary) {
  const SourceLocation where{path.string()};
  const std::string text = ReadFileToString(path);
  std::istringstream in(text);
  std::string first_line;
  std::getline(in, first_line);
  const char* magic = binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
  RAMPART_THROW_IF(first_line.rfind(magic, 0) != 0, (SourceLocation{path.string(), 1}),
                   "not an OctoMap {} file (expected the '{}' header)", binary ? "binary" : ".ot",
                   magic);
  TreeHeader h;
  RAMPART_THROW_IF(!ReadHeaderAsOctomapDoes(in, &h), where,
                   "corrupt OctoMap header: no 'data' line");
  if (h.size == 0) return;  // liboctomap reads no data: an empty tree
  RAMPART_THROW_IF(h.data == std::string::npos, where, "truncated OctoMap file: no tree data");
  TreeScan scan(text, h.data);
  TreeScan::Result r;
  if (binary) {
    r = scan.Binary();
  } else {
    // the node data of the tree types rampart rasterises: a float log-odds, and a colour
    RAMPART_THROW_IF(h.id != "OcTree" && h.id != "ColorOcTree", where,
                     "unsupported OctoMap tree type '{}' (rampart reads OcTree and ColorOcTree)",
                     h.id);
    r = scan.Full(h.id == "ColorOcTree" ? sizeof(float) + 3 : sizeof(float));
  }
  switch (r) {
    case TreeScan::Result::kOk:
      break;
    case TreeScan::Result::kTruncated:
      RAMPART_THROW(where, "truncated OctoMap data: it ends inside node {}", scan.nodes());
    case TreeScan::Result::kTooDeep:
      RAMPART_THROW(where, "corrupt OctoMap data: nodes nested deeper than the tree's {} levels",
                    kTreeDepth);
    case TreeScan::Result::kTooManyNodes:
      RAMPART_THROW(where, "the tree has more than {} nodes (limit {}, map::kMaxOctoMapNodes)",
                    kMaxOctoMapNodes, kMaxOctoMapNodes);
  }
  RAMPART_THROW_IF(binary && scan.nodes() != h.size, where,
                   "corrupt OctoMap data: the header claims {} nodes, the data holds {}", h.size,
                   scan.nodes());
}

std::unique_ptr<octomap::AbstractOccupancyOcTree> ReadTree(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  RAMPART_THROW_IF(ext != "bt" && ext != "ot", SourceLocation{path.string()},
                   "expected an OctoMap .bt or .ot file, got '.{}'", ext);
  RequireRegularFile(path);
  ScanTree(path, ext == "bt");
  std::ifstream in(path, std::ios::binary);
  RAMPART_THROW_IF(!in, SourceLocation{path.string()}, "cannot open for reading");
  if (ext == "ot") {
    SilenceStderr quiet;
    std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
    auto* occ = dynamic_cast<octomap::AbstractOccupancyOcTree*>(tree.get());
    RAMPART_THROW_IF(!occ, SourceLocation{path.string()},
                     "not a readable occupancy OctoMap (.ot) file: bad header or data");
    tree.release();
    return std::unique_ptr<octomap::AbstractOccupancyOcTree>(occ);
  }
  // .bt: "# Octomap OcTree binary file" header; a ColorOcTree written as binary reads as an OcTree,
  // since binary files store occupancy only.
  std::string first_line;
  std::getline(in, first_line);
  RAMPART_THROW_IF(
      first_line.rfind("# Octomap OcTree binary file", 0) != 0, (SourceLocation{path.string(), 1}),
      "not an OctoMap binary file (expected the '# Octomap OcTree binary file' header)");
  in.seekg(0);
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  SilenceStderr quiet;
  RAMPART_THROW_IF(!tree->readBinary(in), SourceLocation{path.string()},
                   "corrupt or truncated OctoMap binary data");
  return tree;
}

template <typename Tree>
ElevationMap Rasterise(const Tree& tree, const std::filesystem::path& path, const OctoMapOptions& o,
                       OctoMapReport* report) {
  const double leaf = tree.getResolution();
  RAMPART_THROW_IF(!(std::isfinite(leaf) && leaf > 0), SourceLocation{path.string()},
                   "the tree's resolution (res) must be a positive number of metres, got {}", leaf);
  const double res = o.resolution_m.value_or(leaf);
  RAMPART_THROW_IF(!(std::isfinite(res) && res > 0), SourceLocation{"--resolution"},
                   "must be a positive number of metres, got {}", res);
  const double zlo = o.z_min_m.value_or(-INFINITY);
  double zhi = o.z_max_m.value_or(INFINITY);
  if (o.cut_ceiling && !o.z_max_m) {
    CeilingDetector detector;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it) || it.getZ() < zlo) continue;
      const double size = it.getSize();
      detector.Add(it.getZ() - size / 2, it.getZ() + size / 2, size * size);
    }
    const std::optional<Ceiling> ceiling = detector.Detect();
    if (ceiling) zhi = ceiling->cut_m;
    if (report) {
      report->ceiling_searched = true;
      report->ceiling = ceiling;
    }
  }
  RAMPART_THROW_IF(zhi < zlo, SourceLocation{"--z-max"}, "must not be below --z-min ({} < {})", zhi,
                   zlo);

  // extent of the occupied voxels that pass the cut
  Position2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  std::size_t occupied = 0;
  double fill = 0;  // cells the rasterisation below writes, at most (side + 1)² a voxel
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double z = it.getZ();
    if (z < zlo || z > zhi) continue;
    const double half = it.getSize() / 2;
    lo = lo.cwiseMin(Position2(it.getX() - half, it.getY() - half));
    hi = hi.cwiseMax(Position2(it.getX() + half, it.getY() + half));
    ++occupied;
    const double side = 2 * half < res ? 1.0 : std::floor(2 * half / res) + 1;
    fill += side * side;
  }
  RAMPART_THROW_IF(occupied == 0, SourceLocation{path.string()},
                   "no occupied voxel between z = {} and z = {} m", zlo, zhi);
  RAMPART_THROW_IF(!(lo.allFinite() && hi.allFinite()), SourceLocation{path.string()},
                   "the occupied voxels do not lie at finite coordinates (resolution {} m)", leaf);
  // the grid's size before it is allocated (as ElevationMap::Covering counts it)
  const double nx = std::max(1.0, std::ceil((hi.x() - lo.x()) / res - 1e-9));
  const double ny = std::max(1.0, std::ceil((hi.y() - lo.y()) / res - 1e-9));
  RAMPART_THROW_IF(nx * ny > static_cast<double>(kMaxOctoMapCells), SourceLocation{path.string()},
                   "the occupied voxels span {:.6g} x {:.6g} m, a grid of {:.0f} x {:.0f} cells at "
                   "{} m: more than the {} cells this reader makes (map::kMaxOctoMapCells); a "
                   "coarser --resolution or a --z-min/--z-max cut makes it smaller",
                   hi.x() - lo.x(), hi.y() - lo.y(), nx, ny, res, kMaxOctoMapCells);
  RAMPART_THROW_IF(fill > static_cast<double>(kMaxOctoMapFill), SourceLocation{path.string()},
                   "the occupied voxels cover {:.0f} cells at {} m counted once a voxel (coarse "
                   "voxels stacked over the same cells): more than the {} this reader fills "
                   "(map::kMaxOctoMapFill)",
                   fill, res, kMaxOctoMapFill);
  ElevationMap map = ElevationMap::Covering(lo, hi, res);
  auto heights = map.heights();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double z = it.getZ();
    if (z < zlo || z > zhi) continue;
    const double half = it.getSize() / 2;
    const float top = static_cast<float>(z + half);
    // every map cell whose centre lies under the voxel's footprint; a voxel smaller than a cell
    // marks the cell containing its centre
    Index amin, bmax;
    if (2 * half < res) {
      amin = bmax = map.UncheckedIndexAt(Position2(it.getX(), it.getY()));
    } else {
      amin =
          map.UncheckedIndexAt(Position2(it.getX() - half + res / 2, it.getY() - half + res / 2));
      bmax =
          map.UncheckedIndexAt(Position2(it.getX() + half - res / 2, it.getY() + half - res / 2));
    }
    amin = amin.max(Index(0, 0));
    bmax = bmax.min(Index(map.size_x() - 1, map.size_y() - 1));
    for (int iy = amin.y(); iy <= bmax.y(); ++iy) {
      for (int ix = amin.x(); ix <= bmax.x(); ++ix) {
        float& h = heights[map.LinearIndex(ix, iy)];
        if (std::isnan(h) || top > h) h = top;
      }
    }
  }
  return map;
}

}  // namespace

ElevationMap ReadOctoMap(const std::filesystem::path& path, const OctoMapOptions& options,
                         OctoMapReport* report) {
  std::unique_ptr<octomap::AbstractOccupancyOcTree> tree = ReadTree(path);
  if (auto* t = dynamic_cast<octomap::OcTree*>(tree.get()))
    return Rasterise(*t, path, options, report);
  if (auto* t = dynamic_cast<octomap::ColorOcTree*>(tree.get()))
    return Rasterise(*t, path, options, report);
  RAMPART_THROW(SourceLocation{path.string()}, "unsupported OctoMap tree type '{}'",
                tree->getTreeType());
}

}  // namespace rampart::map
