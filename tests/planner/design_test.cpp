#include "rampart/planner/design.hpp"

#include <gtest/gtest.h>

namespace rampart::planner {
namespace {

TEST(Resolve, UsesABehaviourOfTheCurrentConfiguration) {
  const DesignLibrary lib = DefaultDesignLibrary();
  const Resolution dut = Resolve(lib, "Car", 3, "drive", "flat", 0);
  ASSERT_EQ(dut.kind, Resolution::Kind::kBehaviour);
  EXPECT_EQ(dut.configuration, "Car");
  EXPECT_EQ(dut.behaviour->name, "drive");
}

TEST(Resolve, ReconfiguresWhenAnotherConfigurationHasTheBehaviour) {
  const DesignLibrary lib = DefaultDesignLibrary();
  const Resolution dut = Resolve(lib, "Car", 3, "pickUp", "flat", 0);
  ASSERT_EQ(dut.kind, Resolution::Kind::kReconfigure);
  EXPECT_EQ(dut.configuration, "Arm");
}

TEST(Resolve, AGapOrALedgeNoConfigurationManagesCallsForAugmentation) {
  const DesignLibrary lib = DefaultDesignLibrary();
  EXPECT_EQ(Resolve(lib, "Car", 3, "cross", "gap", 0.16).kind, Resolution::Kind::kAugment);
  EXPECT_EQ(Resolve(lib, "Car", 3, "climb", "ledge", 0.16).kind, Resolution::Kind::kAugment);
}

TEST(Resolve, ABridgeTooLongOrTooFewModulesFindsNoBehaviour) {
  const DesignLibrary lib = DefaultDesignLibrary();
  EXPECT_EQ(Resolve(lib, "Car", 3, "crossBridge", "bridge", 0.50).kind,
            Resolution::Kind::kImpossible);
  EXPECT_EQ(Resolve(lib, "Car", 2, "climbRamp", "ramp", 0.78).kind, Resolution::Kind::kImpossible);
}

TEST(Resolve, AnUnknownActionSaysWhichActionInWhichEnvironment) {
  const DesignLibrary lib = DefaultDesignLibrary();
  const Resolution dut = Resolve(lib, "Car", 3, "fly", "flat", 0);
  EXPECT_EQ(dut.kind, Resolution::Kind::kImpossible);
  EXPECT_EQ(dut.reason, "no behaviour for action fly in environment flat");
}

TEST(DefaultDesignLibrary, BridgesNeverExceedTheirLimitAndCountTheirPieces) {
  const DesignLibrary lib = DefaultDesignLibrary();
  for (const StructureDesign& s : lib.structures) {
    if (s.kind != "bridge") continue;
    EXPECT_LE(s.length_m, 0.48 + 1e-9) << s.name;
    EXPECT_EQ(s.Count(PieceKind::kWedge), 2) << s.name;
    EXPECT_GE(s.length_m - s.max_size_m, 0.04 - 1e-9) << s.name << ": support on both sides";
  }
}

}  // namespace
}  // namespace rampart::planner
