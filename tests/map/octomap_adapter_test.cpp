// The OctoMap reader against crafted files: headers and trees that describe a grid of billions of
// cells, or a resolution that is not a length, are refused before the grid is allocated. The files
// are written byte by byte here, in the two formats liboctomap reads:
//  - .bt: a text header, then per inner node two bytes holding 2 bits per child (00 unknown,
//    01 occupied leaf, 10 free leaf, 11 inner node: its own two bytes follow, depth first);
//  - .ot: a text header, then per node a float log-odds value and one byte whose bit i says that
//    child i exists (its data follows, depth first).
#include "rampart/map/octomap_adapter.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "support/test_support.hpp"

namespace rampart::map {
namespace {

namespace fs = std::filesystem;

std::string BinaryHeader(const std::string& res, int nodes) {
  return "# Octomap OcTree binary file\nid OcTree\nsize " + std::to_string(nodes) + "\nres " + res +
         "\ndata\n";
}

// a root whose child 0 is an occupied leaf: one pruned node of 32 768 leaves a side
std::string OneCoarseLeafBt(const std::string& res) {
  return BinaryHeader(res, 2) + std::string("\x02\x00", 2);
}

// .ot: the same tree (root and its child 0, occupied)
std::string OneCoarseLeafOt(const std::string& res) {
  std::string s = "# Octomap OcTree file\nid OcTree\nsize 2\nres " + res + "\ndata\n";
  const float occupied = 3.5f;
  const auto node = [&](char children) {
    s.append(reinterpret_cast<const char*>(&occupied), sizeof occupied);
    s.push_back(children);
  };
  node('\x01');  // the root: child 0 exists
  node('\x00');  // child 0: a leaf
  return s;
}

std::string ErrorOf(const fs::path& file, const OctoMapOptions& options = {}) {
  try {
    ReadOctoMap(file, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OctoMapLimits, ACoarseLeafOfBillionsOfCellsIsRefusedBeforeTheGridIsMade) {
  const fs::path dir = testing::TempDir();
  for (const std::string name : {"coarse.bt", "coarse.ot"}) {
    const fs::path file = dir / name;
    WriteFileAtomically(file,
                        name.ends_with(".bt") ? OneCoarseLeafBt("0.1") : OneCoarseLeafOt("0.1"));
    const std::string e = ErrorOf(file);
    EXPECT_NE(e.find(file.string()), std::string::npos) << e;
    EXPECT_NE(e.find("a grid of 32768 x 32768 cells at 0.1 m"), std::string::npos) << e;
    EXPECT_NE(e.find("more than the 16777216 cells this reader makes (map::kMaxOctoMapCells)"),
              std::string::npos)
        << e;
  }
}

// a column of 16 occupied leaves of 4096 leaves a side, stacked in z (children 0 and 4 of every
// node down to depth 4): a grid of 4096² cells, each written 16 times
std::string StackedColumn(int depth = 0) {
  if (depth == 3) return std::string("\x02\x02", 2);  // children 0 and 4: occupied leaves
  return std::string("\x03\x03", 2) + StackedColumn(depth + 1) + StackedColumn(depth + 1);
}

TEST(OctoMapLimits, CoarseVoxelsStackedOverTheSameCellsAreRefusedBeforeTheGridIsFilled) {
  // 2^-7 m leaves, so that every size and position is exact: a tree ±256 m, voxels 32 m a side
  const fs::path file = fs::path(testing::TempDir()) / "stacked.bt";
  WriteFileAtomically(file, BinaryHeader("0.0078125", 31) + StackedColumn());
  EXPECT_EQ(ErrorOf(file), file.string() +
                               ": the occupied voxels cover 268566544 cells at 0.0078125 m counted "
                               "once a voxel (coarse voxels stacked over the same cells): more "
                               "than the 134217728 this reader fills (map::kMaxOctoMapFill)");
  // the lowest four voxels (centres below z = -128 m) stay within the limit
  OctoMapOptions o;
  o.z_max_m = -128.0;
  const ElevationMap m = ReadOctoMap(file, o);
  EXPECT_EQ(m.size_x(), 4096);
  EXPECT_EQ(m.size_y(), 4096);
  EXPECT_FLOAT_EQ(m.at(0, 0), -128.0f);  // the top of the fourth voxel
  EXPECT_FLOAT_EQ(m.at(4095, 4095), -128.0f);
}

TEST(OctoMapLimits, TheFuzzersTimeoutsAreRefusedQuickly) {
  // tests/data/octomap: inputs on which the rasterisation took more than 10 s under the fuzzer
  // (allocating a grid of 2^28 cells, rasterising into one of 2^27)
  for (const char* name : {"fuzz-timeout-fill.bt", "fuzz-timeout-grid.ot"}) {
    const fs::path file = testing::SourceDir() / "tests/data/octomap" / name;
    const std::string e = ErrorOf(file);
    EXPECT_EQ(e.rfind(file.string() + ": ", 0), 0u) << e;
    EXPECT_TRUE(e.find("map::kMaxOctoMapCells") != std::string::npos ||
                e.find("map::kMaxOctoMapFill") != std::string::npos)
        << e;
  }
}

TEST(OctoMapLimits, TheSameTreeAtACoarserResolutionIsRead) {
  const fs::path file = fs::path(testing::TempDir()) / "coarse-ok.bt";
  WriteFileAtomically(file, OneCoarseLeafBt("0.1"));
  OctoMapOptions o;
  o.resolution_m = 10.0;  // 3276.8 m / 10 m: 328 cells a side
  const ElevationMap m = ReadOctoMap(file, o);
  EXPECT_EQ(m.size_x(), 328);
  EXPECT_EQ(m.size_y(), 328);
  // the leaf covers the tree's lower octant: its top is at z = 0
  EXPECT_FLOAT_EQ(m.at(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(m.at(327, 327), 0.0f);
}

TEST(OctoMapLimits, AHeaderClaimingAHugeResolutionIsRefused) {
  const fs::path dir = testing::TempDir();
  // 1e6 m leaves: a tree 6.5e10 m wide, one cell per leaf at the tree's resolution, so 32 768²
  // cells
  const fs::path huge = dir / "huge-res.bt";
  WriteFileAtomically(huge, OneCoarseLeafBt("1e6"));
  const std::string e = ErrorOf(huge);
  EXPECT_NE(e.find(huge.string()), std::string::npos) << e;
  EXPECT_NE(e.find("map::kMaxOctoMapCells"), std::string::npos) << e;
}

TEST(OctoMapLimits, AResolutionThatIsNotALengthIsRefusedNamingTheFile) {
  const fs::path dir = testing::TempDir();
  for (const std::string res : {"0", "-0.1", "nan", "inf", "1e308"}) {
    for (const std::string ext : {".bt", ".ot"}) {
      const fs::path file = dir / ("res" + ext);
      WriteFileAtomically(file, ext == ".bt" ? OneCoarseLeafBt(res) : OneCoarseLeafOt(res));
      const std::string e = ErrorOf(file);
      EXPECT_EQ(e.rfind(file.string() + ": ", 0), 0u) << res << ext << ": " << e;
    }
  }
}

TEST(OctoMapLimits, TwoFinestLeavesAtOppositeCornersAreRefused) {
  // a path of inner nodes down to depth 16 in octant 0 and another in octant 7: the occupied
  // extent is the whole tree, 65 536 leaves a side
  const std::string root("\x03\xc0", 2);  // root: children 0 and 7 inner
  std::string down0, down7;
  for (int depth = 1; depth < 15; ++depth) down0 += std::string("\x03\x00", 2);  // child 0 inner
  down0 += std::string("\x02\x00", 2);  // depth 15: child 0 an occupied leaf
  for (int depth = 1; depth < 15; ++depth) down7 += std::string("\x00\xc0", 2);  // child 7 inner
  down7 += std::string("\x00\x80", 2);  // depth 15: child 7 an occupied leaf
  const fs::path file = fs::path(testing::TempDir()) / "corners.bt";
  WriteFileAtomically(file, BinaryHeader("0.05", 1 + 2 * 16) + root + down0 + down7);
  const std::string e = ErrorOf(file);
  EXPECT_NE(e.find(file.string()), std::string::npos) << e;
  EXPECT_NE(e.find("a grid of 65536 x 65536 cells at 0.05 m"), std::string::npos) << e;
}

TEST(OctoMapLimits, NodesNestedDeeperThanTheTreeAreRefusedBeforeLiboctomapRecurses) {
  const fs::path dir = testing::TempDir();
  // 500 000 levels of "child 0 is an inner node" (1 MB): liboctomap's reader recurses once per
  // level and overflows the stack; the tree has 16 levels
  std::string bt = BinaryHeader("0.1", 500001);
  for (int i = 0; i < 500000; ++i) bt += std::string("\x03\x00", 2);
  bt += std::string("\x02\x00", 2);
  WriteFileAtomically(dir / "deep.bt", bt);
  EXPECT_EQ(ErrorOf(dir / "deep.bt"),
            (dir / "deep.bt").string() +
                ": corrupt OctoMap data: nodes nested deeper than the tree's 16 levels");
  std::string ot = "# Octomap OcTree file\nid OcTree\nsize 500001\nres 0.1\ndata\n";
  const float value = 3.5f;
  for (int i = 0; i <= 500000; ++i) {
    ot.append(reinterpret_cast<const char*>(&value), sizeof value);
    ot.push_back(i < 500000 ? '\x01' : '\x00');
  }
  WriteFileAtomically(dir / "deep.ot", ot);
  EXPECT_EQ(ErrorOf(dir / "deep.ot"),
            (dir / "deep.ot").string() +
                ": corrupt OctoMap data: nodes nested deeper than the tree's 16 levels");
  // 16 levels exactly (leaves at depth 16) are read: TwoFinestLeavesAtOppositeCorners
}

TEST(OctoMapLimits, TruncatedDataAndAWrongNodeCountAreRefused) {
  const fs::path dir = testing::TempDir();
  WriteFileAtomically(dir / "cut.bt", BinaryHeader("0.1", 2) + "\x02");
  EXPECT_EQ(ErrorOf(dir / "cut.bt"),
            (dir / "cut.bt").string() + ": truncated OctoMap data: it ends inside node 1");
  std::string ot = OneCoarseLeafOt("0.1");
  ot.pop_back();
  WriteFileAtomically(dir / "cut.ot", ot);
  EXPECT_EQ(ErrorOf(dir / "cut.ot"),
            (dir / "cut.ot").string() + ": truncated OctoMap data: it ends inside node 2");
  WriteFileAtomically(dir / "count.bt", BinaryHeader("0.1", 9) + std::string("\x02\x00", 2));
  EXPECT_EQ(ErrorOf(dir / "count.bt"),
            (dir / "count.bt").string() +
                ": corrupt OctoMap data: the header claims 9 nodes, the data holds 2");
}

// .bt records depth first, every inner node with eight inner children down to depth 14 and eight
// occupied leaves under each node of depth 15, until @p bytes bytes are written
void FullTree(int depth, std::size_t bytes, std::string* out) {
  if (out->size() >= bytes) return;
  if (depth == 15) {
    out->append("\xaa\xaa");
    return;
  }
  out->append("\xff\xff");
  for (int i = 0; i < 8; ++i) FullTree(depth + 1, bytes, out);
}

TEST(OctoMapLimits, AFileOfMoreNodesThanTheLimitIsRefusedBeforeLiboctomapReadsIt) {
  // every two bytes add eight nodes: 2 * kMaxOctoMapNodes / 8 bytes reach the limit
  std::string data;
  FullTree(0, static_cast<std::size_t>(kMaxOctoMapNodes / 4 + 16), &data);
  const fs::path file = fs::path(testing::TempDir()) / "many.bt";
  WriteFileAtomically(file, BinaryHeader("0.1", 100) + data);
  EXPECT_EQ(ErrorOf(file), file.string() +
                               ": the tree has more than 8388608 nodes (limit 8388608, "
                               "map::kMaxOctoMapNodes)");
}

}  // namespace
}  // namespace rampart::map
