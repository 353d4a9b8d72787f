// The assembly plan as the executor runs it: the controller synthesized from the library names
// each construction action in the library's order, and moves on only when told it is done.
#include <gtest/gtest.h>

#include "planner/assembly_plan_internal.hpp"
#include "rampart/library/structure.hpp"

namespace rampart::planner::internal {
namespace {

void ExpectRunsItsSteps(const library::Structure& s) {
  SCOPED_TRACE(s.name);
  AssemblyPlanRun dut(s);
  const std::vector<library::AssemblyStep> steps = s.Steps();
  ASSERT_EQ(steps.size(), 2 * s.pieces.size());
  for (const library::AssemblyStep& want : steps) {
    const std::optional<library::AssemblyStep> at = dut.Current();
    ASSERT_TRUE(at.has_value());
    EXPECT_EQ(at->action, want.action);
    EXPECT_EQ(at->piece, want.piece);
    const int before = dut.state();
    dut.Done();
    EXPECT_NE(dut.state(), before) << "a finished action moves the plan on";
  }
  EXPECT_FALSE(dut.Current().has_value()) << "complete after the last placement";
  // complete stays complete
  dut.Done();
  EXPECT_FALSE(dut.Current().has_value());
}

TEST(AssemblyPlanRun, NamesEachPickUpAndPlacementInTheLibrarysOrderAndThenIsComplete) {
  const library::StructureLibrary lib = library::StructureLibrary::LoadShipped();
  for (const std::string name : {"bridge-160", "ramp-160", "ramp-240", "bridge-320"}) {
    const library::Structure* s = lib.Find(name);
    ASSERT_NE(s, nullptr) << name;
    ExpectRunsItsSteps(*s);
  }
  // generated ones: a three-wedge-high ramp, a six-piece bridge
  ExpectRunsItsSteps(library::DesignRamp(0.24, {}));
  ExpectRunsItsSteps(library::DesignBridge(0.40, {}));
}

TEST(AssemblyPlanRun, BridgePiecesGoDownFarthestFirst) {
  const library::StructureLibrary lib = library::StructureLibrary::LoadShipped();
  ASSERT_NE(lib.Find("bridge-160"), nullptr);
  const library::Structure& s = *lib.Find("bridge-160");
  AssemblyPlanRun dut(s);
  double last_x = 1e9;
  for (std::optional<library::AssemblyStep> at = dut.Current(); at; at = dut.Current()) {
    if (at->action.rfind("place", 0) == 0) {
      const double x = s.pieces[static_cast<std::size_t>(at->piece)].x_m;
      EXPECT_LT(x, last_x) << at->action << " piece " << at->piece + 1;
      last_x = x;
    }
    dut.Done();
  }
}

}  // namespace
}  // namespace rampart::planner::internal
