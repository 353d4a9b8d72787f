// Count limits of the design library and structure readers: a file at a limit is read, one entry
// more is refused at that entry's line with the limit's name. The files are written here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/library/structure.hpp"
#include "support/test_support.hpp"

namespace rampart::library {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// a library of @p configurations configurations C0, C1, … (one a line, from line 3)
std::string Configurations(int configurations) {
  std::string y = "name: many\nconfigurations:\n";
  for (int i = 0; i < configurations; ++i)
    y += "  - {name: C" + std::to_string(i) + ", modules: 3, footprint_m: [0.3, 0.1]}\n";
  return y;
}

TEST(LibraryLimits, ConfigurationsBeyondTheLimitAreRefusedAtTheFirstOneTooMany) {
  const DesignLibrary at = DesignLibrary::Parse(Configurations(kMaxLibraryEntries), "many.yaml");
  EXPECT_EQ(at.configurations().size(), static_cast<std::size_t>(kMaxLibraryEntries));
  // configuration number 1001 is on line 2 + 1001
  EXPECT_THAT(
      ErrorOf([] { DesignLibrary::Parse(Configurations(kMaxLibraryEntries + 1), "m.yaml"); }),
      HasSubstr("m.yaml:1003:5: 'configurations' lists more than 1000 entries (limit 1000, "
                "library::kMaxLibraryEntries)"));
}

TEST(LibraryLimits, BehavioursReconfigurationsAndActionsHaveTheSameLimit) {
  const auto behaviours = [](int n) {
    std::string y = Configurations(1) + "behaviours:\n";  // the list starts on line 5
    for (int i = 0; i < n; ++i)
      y += "  - {name: b" + std::to_string(i) +
           ", configuration: C0, properties: [drive], environment: {type: flat}}\n";
    return y;
  };
  EXPECT_EQ(DesignLibrary::Parse(behaviours(kMaxLibraryEntries), "b.yaml").behaviours().size(),
            static_cast<std::size_t>(kMaxLibraryEntries));
  EXPECT_THAT(ErrorOf([&] { DesignLibrary::Parse(behaviours(kMaxLibraryEntries + 1), "b.yaml"); }),
              HasSubstr("b.yaml:1005:5: 'behaviours' lists more than 1000 entries"));

  // 40 configurations have 40 * 39 ordered pairs, enough for 1001 distinct reconfigurations
  const auto reconfigurations = [](int n) {
    std::string y = Configurations(40) + "reconfigurations:\n";  // the list starts on line 44
    for (int i = 0; i < n; ++i) {
      const int from = i / 39, to = (from + 1 + i % 39) % 40;
      y += "  - {from: C" + std::to_string(from) + ", to: C" + std::to_string(to) + "}\n";
    }
    return y;
  };
  EXPECT_EQ(DesignLibrary::Parse(reconfigurations(kMaxLibraryEntries), "r.yaml")
                .reconfigurations()
                .size(),
            static_cast<std::size_t>(kMaxLibraryEntries));
  EXPECT_THAT(
      ErrorOf([&] { DesignLibrary::Parse(reconfigurations(kMaxLibraryEntries + 1), "r.yaml"); }),
      HasSubstr("r.yaml:1044:5: 'reconfigurations' lists more than 1000 entries"));

  const auto actions = [](int n) {
    std::string y = Configurations(1) + "actions:\n";
    for (int i = 0; i < n; ++i) y += "  a" + std::to_string(i) + ": {properties: [drive]}\n";
    return y;
  };
  EXPECT_EQ(DesignLibrary::Parse(actions(kMaxLibraryEntries), "a.yaml").actions().size(),
            static_cast<std::size_t>(kMaxLibraryEntries));
  EXPECT_THAT(ErrorOf([&] { DesignLibrary::Parse(actions(kMaxLibraryEntries + 1), "a.yaml"); }),
              HasSubstr("a.yaml:1005:3: 'actions' lists more than 1000 entries"));
}

// a ramp for the shipped ledge-80 template with @p pieces wedges side by side (pieces from line 6)
std::string Ramp(const std::string& name, int pieces) {
  std::string y = "name: " + name + "\nkind: ramp\ntemplate: ledge-80\ntarget_m: 0.08\npieces:\n";
  for (int i = 0; i < pieces; ++i)
    y += "  - {kind: wedge, at: [0.04, " + std::to_string(0.08 * i) + ", 0]}\n";
  return y;
}

TEST(LibraryLimits, AStructureOfMorePiecesThanTheLimitIsRefusedAtThePieceTooMany) {
  const auto templates = characterize::LoadShippedTemplates();
  const fs::path dir = fs::path(testing::TempDir()) / "structure-limits";
  fs::create_directories(dir);
  WriteFileAtomically(dir / "wide.yaml", Ramp("wide", kMaxStructurePieces + 1));
  EXPECT_THAT(ErrorOf([&] { StructureLibrary::Load({dir / "wide.yaml"}, templates); }),
              HasSubstr((dir / "wide.yaml").string() +
                        ":106:5: structure 'wide' lists more than 100 pieces (limit 100, "
                        "library::kMaxStructurePieces)"));
  // at the limit the pieces are read (and this row of wedges is then judged on its own merits)
  WriteFileAtomically(dir / "wide.yaml", Ramp("wide", kMaxStructurePieces));
  EXPECT_THAT(ErrorOf([&] { StructureLibrary::Load({dir / "wide.yaml"}, templates); }),
              Not(HasSubstr("kMaxStructurePieces")));
  WriteFileAtomically(dir / "wide.yaml", Ramp("wide", 1));
  EXPECT_EQ(StructureLibrary::Load({dir / "wide.yaml"}, templates).structures().size(), 1u);
}

TEST(LibraryLimits, ADirectoryOfMoreStructureFilesThanTheLimitIsRefused) {
  const auto templates = characterize::LoadShippedTemplates();
  const fs::path dir = fs::path(testing::TempDir()) / "many-structures";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (int i = 0; i < kMaxStructures; ++i)
    WriteFileAtomically(dir / ("s" + std::to_string(10000 + i) + ".yaml"),
                        Ramp("s" + std::to_string(i), 1));
  EXPECT_EQ(StructureLibrary::Load({dir}, templates).structures().size(),
            static_cast<std::size_t>(kMaxStructures));
  WriteFileAtomically(dir / "s99999.yaml", Ramp("one-more", 1));
  EXPECT_EQ(
      ErrorOf([&] { StructureLibrary::Load({dir}, templates); }),
      dir.string() + ": more than 1000 structure files (limit 1000, library::kMaxStructures)");
}

}  // namespace
}  // namespace rampart::library
