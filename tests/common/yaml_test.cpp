#include "rampart/common/yaml.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace rampart {
namespace {

template <typename F>
std::string ErrorOf(F&& f) {
  return testing::InputErrorOf(std::forward<F>(f));
}

TEST(YamlFile, ReadsTypedFields) {
  const YamlFile dut = YamlFile::Parse("resolution: 0.05\nname: ledge\norigin: [1, 2]\n", "m.yaml");
  EXPECT_DOUBLE_EQ(dut.Required<double>(dut.root(), "resolution"), 0.05);
  EXPECT_EQ(dut.Required<std::string>(dut.root(), "name"), "ledge");
  EXPECT_EQ(dut.Sequence<double>(dut.root(), "origin", 2), (std::vector<double>{1, 2}));
  EXPECT_FALSE(dut.Optional<int>(dut.root(), "absent").has_value());
}

TEST(YamlFile, NamesLineAndColumnOfAWrongType) {
  const YamlFile dut = YamlFile::Parse("a: 1\nresolution: fine\n", "m.yaml");
  EXPECT_EQ(ErrorOf([&] { dut.Required<double>(dut.root(), "resolution"); }),
            "m.yaml:2:13: field 'resolution' must be a number, got 'fine'");
}

TEST(YamlFile, NamesAMissingField) {
  const YamlFile dut = YamlFile::Parse("a: 1\n", "m.yaml");
  EXPECT_EQ(ErrorOf([&] { dut.Required<double>(dut.root(), "resolution"); }),
            "m.yaml:1:1: missing field 'resolution'");
}

TEST(YamlFile, ReportsSyntaxErrorsWithTheirLine) {
  const std::string e = ErrorOf([] { YamlFile::Parse("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_EQ(e.rfind("bad.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("invalid YAML"), std::string::npos) << e;
}

TEST(YamlFile, RejectsUnknownKeysListingTheKnownOnes) {
  const YamlFile dut = YamlFile::Parse("image: a.png\nresolutoin: 1\n", "m.yaml");
  EXPECT_EQ(ErrorOf([&] {
              dut.RejectUnknownKeys(dut.root(), {"image", "resolution"});
            }),
            "m.yaml:2:1: unknown field 'resolutoin' (expected one of: image, resolution)");
}

TEST(YamlFile, RejectsAKeyThatIsNotAPlainWord) {
  // a map used as a key (a fuzzer's input to the library reader) is an input error, not a
  // YAML::Exception
  const YamlFile dut = YamlFile::Parse("? {a: 1}\n: 2\nimage: x\n", "m.yaml");
  EXPECT_EQ(ErrorOf([&] { dut.RejectUnknownKeys(dut.root(), {"image"}); }),
            "m.yaml:1:3: a field name must be a plain word");
}

TEST(YamlFile, RefusesDeepNestingWithoutCrashing) {
  // yaml-cpp's parser recurses per level and stops at a depth of 2000 (YAML::DeepRecursion);
  // 100 000 levels of flow sequences or mappings must end in an error, not a stack overflow
  for (const std::string& open : {std::string("["), std::string("{a: ")}) {
    std::string text = "x: ";
    for (int i = 0; i < 100000; ++i) text += open;
    EXPECT_NE(ErrorOf([&] { YamlFile::Parse(text, "deep.yaml"); }).find("deep.yaml:1:"),
              std::string::npos)
        << open;
  }
  // the guard counts four per flow level (about 500 levels pass); 400 levels are read (and
  // destroyed) whole
  std::string ok = "x: ";
  for (int i = 0; i < 400; ++i) ok += "[";
  for (int i = 0; i < 400; ++i) ok += "]";
  const YamlFile dut = YamlFile::Parse(ok, "deep.yaml");
  EXPECT_TRUE(dut.root()["x"].IsSequence());
}

TEST(YamlFile, RefusesTextLargerThanTheLimit) {
  constexpr std::size_t kMaxYamlBytes = std::size_t{4} << 20;  // src/common/yaml.cpp
  const std::string big = "x: [" + std::string(kMaxYamlBytes, ' ') + "]\n";
  EXPECT_EQ(ErrorOf([&] { YamlFile::Parse(big, "big.yaml"); }),
            "big.yaml: a YAML file of 4194310 bytes is larger than this reader accepts (4194304 "
            "bytes)");
  const std::string fits = "x: [" + std::string(kMaxYamlBytes - 6, ' ') + "]\n";
  EXPECT_TRUE(YamlFile::Parse(fits, "fits.yaml").root()["x"].IsSequence());
}

}  // namespace
}  // namespace rampart
