#include "rampart/task/task.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/synth/check.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/synth/strategy.hpp"
#include "rampart/synth/synthesis.hpp"
#include "support/test_support.hpp"

namespace rampart::task {
namespace {

using synth::Section;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

synth::SynthesisResult Synth(const synth::Specification& spec) {
  synth::SynthesisOptions o;
  o.semantics = synth::InitSemantics::kRobotics;
  return synth::Synthesize(spec, o);
}

// Compiles @p text expecting an InputError; returns its message.
std::string ErrorOf(const std::string& text, const CompileOptions& options = {}) {
  try {
    CompileTask(text, "bad.task", options);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

std::vector<std::string> Texts(const synth::Specification& spec, Section s) {
  std::vector<std::string> out;
  for (const auto& p : spec.section(s)) out.push_back(synth::ToString(p.formula, spec));
  return out;
}

std::vector<std::filesystem::path> ShippedTasks() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(testing::SourceDir() / "data/tasks")) {
    if (e.path().extension() == ".task") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(TaskLanguage, EveryShippedTaskCompilesToARealizableSpecificationWhoseControllerChecks) {
  const auto tasks = ShippedTasks();
  ASSERT_GE(tasks.size(), 4u);
  for (const auto& path : tasks) {
    SCOPED_TRACE(path.string());
    const CompiledTask dut = LoadTask(path);
    const auto r = Synth(dut.spec);
    ASSERT_TRUE(r.realizable);
    ASSERT_TRUE(r.strategy);
    const synth::CheckReport check =
        synth::CheckStrategy(dut.spec, *r.strategy, synth::InitSemantics::kRobotics);
    EXPECT_TRUE(check.ok()) << check.ToString();
  }
}

TEST(TaskLanguage, ExperimentOneSensesWithInputsAndActsWithOutputs) {
  const CompiledTask dut = LoadTask(testing::SourceDir() / "data/tasks/experiment1.task");
  EXPECT_THAT(dut.Names(PropositionKind::kSensor),
              ElementsAre("pink_drawer", "drawer_open", "on_drawer", "second_drawer_open"));
  EXPECT_THAT(
      dut.Names(PropositionKind::kAction),
      ElementsAre("explore", "open_drawer", "climb_drawer", "open_second_drawer", "inspect"));
  EXPECT_THAT(dut.Names(PropositionKind::kMemory), ElementsAre("inspected"));
  for (const auto& p : dut.propositions) {
    EXPECT_EQ(dut.spec.variable(p.variable).owner, p.kind == PropositionKind::kSensor
                                                       ? synth::Player::kEnvironment
                                                       : synth::Player::kSystem)
        << p.name;
  }
}

TEST(TaskLanguage, ExperimentOneControllerOpensClimbsOpensAndInspectsInOrder) {
  const CompiledTask task = LoadTask(testing::SourceDir() / "data/tasks/experiment1.task");
  const auto r = Synth(task.spec);
  ASSERT_TRUE(r.strategy);
  synth::StrategyStepper dut(task.spec, *r.strategy);
  synth::Assignment in = {
      {"pink_drawer", 0}, {"drawer_open", 0}, {"on_drawer", 0}, {"second_drawer_open", 0}};
  ASSERT_TRUE(dut.Start(in));
  auto out = dut.Step(in);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("explore"), 1);
  const std::vector<std::pair<std::string, std::string>> script = {
      {"pink_drawer", "open_drawer"},
      {"drawer_open", "climb_drawer"},
      {"on_drawer", "open_second_drawer"},
      {"second_drawer_open", "inspect"}};
  for (const auto& [sensed, expected] : script) {
    in[sensed] = 1;
    out = dut.Step(in);
    ASSERT_TRUE(out) << sensed;
    for (const char* a :
         {"explore", "open_drawer", "climb_drawer", "open_second_drawer", "inspect"}) {
      EXPECT_EQ(out->at(a), a == expected ? 1 : 0) << "after sensing " << sensed << ": " << a;
    }
  }
  out = dut.Step(in);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("inspected"), 1);
}

TEST(TaskLanguage, DoIfAndOnlyIfSpeaksOfTheNextStateAndWereOfTheCurrent) {
  const CompiledTask dut = CompileTask(
      "sensors: e, f\nactions: a, b\n"
      "Do a if and only if you are sensing e and you are not activating b\n"
      "If you were sensing f then do b\n",
      "t");
  EXPECT_THAT(Texts(dut.spec, Section::kSysTrans), ElementsAre("a' <-> e' & !b'", "f -> b'"));
}

TEST(TaskLanguage, MemoryIsSetAndResetAndSetWins) {
  const CompiledTask dut = CompileTask(
      "sensors: hazardous_item\nactions: pick_up, drop\n"
      "carrying_item is set on pick_up and reset on drop\n",
      "t");
  ASSERT_NE(dut.Find("carrying_item"), nullptr);
  EXPECT_EQ(dut.Find("carrying_item")->kind, PropositionKind::kMemory);
  EXPECT_THAT(Texts(dut.spec, Section::kSysTrans),
              ElementsAre("carrying_item' <-> pick_up | carrying_item & !drop"));
}

TEST(TaskLanguage, StartsWithSetsTheListedAndFalsifiesTheRest) {
  const CompiledTask dut = CompileTask(
      "sensors: e, f\nactions: a, b\nEnv starts with f\nRobot starts with false\n", "t");
  EXPECT_THAT(Texts(dut.spec, Section::kEnvInit), ElementsAre("!e", "f"));
  EXPECT_THAT(Texts(dut.spec, Section::kSysInit), ElementsAre("!a", "!b"));
}

TEST(TaskLanguage, GroupsAreVisitedOneGoalPerMember) {
  const CompiledTask dut =
      CompileTask("regions: r1, r2, r3\ngroup rooms is r1, r2, r3\nvisit all rooms\n", "t");
  EXPECT_THAT(Texts(dut.spec, Section::kSysLiveness), ElementsAre("r1", "r2", "r3"));
  EXPECT_TRUE(Synth(dut.spec).realizable);
}

TEST(TaskLanguage, RegionsAreExclusive) {
  const std::string e = ErrorOf("regions: r1, r2\nalways r1 and r2\n");
  EXPECT_THAT(e, HasSubstr("contradiction: 'the robot is in exactly one region' cannot hold "
                           "together with 'always r1 and r2' (bad.task:2:1)"));
}

TEST(TaskLanguage, RawFormulasGoToTheirSection) {
  const CompiledTask dut = CompileTask(
      "sensors: e\nactions: a\n[ENV_TRANS] e -> e'\n[SYS_LIVENESS] a | !e\n"
      "assume infinitely often e\n",
      "t");
  EXPECT_THAT(Texts(dut.spec, Section::kEnvTrans), ElementsAre("e -> e'"));
  EXPECT_THAT(Texts(dut.spec, Section::kSysLiveness), ElementsAre("a | !e"));
  EXPECT_THAT(Texts(dut.spec, Section::kEnvLiveness), ElementsAre("e"));
}

TEST(TaskLanguage, UnknownPropositionNamesLineWordAndNearestProposition) {
  const std::string e = ErrorOf(
      "sensors: pink_drawer\nactions: open_drawer\n\n"
      "Do open_drawer if and only if you are sensing pink_drawr\n");
  EXPECT_THAT(e, HasSubstr("bad.task:4:47"));
  EXPECT_THAT(e, HasSubstr("unknown proposition 'pink_drawr'"));
  EXPECT_THAT(e, HasSubstr("did you mean 'pink_drawer'?"));
}

TEST(TaskLanguage, SentenceOutsideTheLanguageNamesTheWordAndSuggestsASentence) {
  const std::string e = ErrorOf("actions: a\nvist a\n");
  EXPECT_THAT(e, HasSubstr("bad.task:2:1"));
  EXPECT_THAT(e, HasSubstr("sentence not understood at word 'vist'"));
  EXPECT_THAT(e, HasSubstr("did you mean 'visit'?"));
}

TEST(TaskLanguage, WordNotUnderstoodInsideASentenceIsNamed) {
  const std::string e = ErrorOf("sensors: e\nactions: a\nIf you are sensing e than do a\n");
  EXPECT_THAT(e, HasSubstr("bad.task:3:22"));
  EXPECT_THAT(e, HasSubstr("word 'than' not understood: expected 'then'"));
}

TEST(TaskLanguage, ContradictionAtCompileTimeNamesBothLines) {
  const std::string e = ErrorOf("actions: a\nRobot starts with a\nalways not a\n");
  EXPECT_THAT(e, HasSubstr("bad.task:2:1: contradiction: 'Robot starts with a' cannot hold "
                           "together with 'always not a' (bad.task:3:1)"));
}

TEST(TaskLanguage, ContradictoryStartValuesAreAnError) {
  const std::string e = ErrorOf("actions: a\nRobot starts with a, not a\n");
  EXPECT_THAT(e, HasSubstr("bad.task:2:26: contradiction: 'a' starts false here but true"));
}

TEST(TaskLanguage, ASensorCannotBeDone) {
  EXPECT_THAT(ErrorOf("sensors: e\nDo e if and only if true\n"),
              HasSubstr("'e' is a sensor: the robot cannot do it"));
}

TEST(TaskLanguage, PastTenseInAGoalIsAnError) {
  EXPECT_THAT(ErrorOf("sensors: e\nvisit you were sensing e\n"),
              HasSubstr("has no meaning in a goal"));
}

TEST(TaskLanguage, DuplicateDeclarationIsAnError) {
  EXPECT_THAT(ErrorOf("sensors: e\nactions: e\n"),
              HasSubstr("bad.task:2:10: proposition 'e' is declared twice (first as a sensor at "
                        "bad.task:1:10)"));
}

TEST(TaskLanguage, UnknownRawSectionIsAnError) {
  EXPECT_THAT(ErrorOf("actions: a\n[SYS_TRNS] a\n"), HasSubstr("unknown section '[SYS_TRNS]'"));
}

TEST(TaskLanguage, EmptyTaskIsAnError) {
  EXPECT_THAT(ErrorOf("# nothing\n\n"), HasSubstr("bad.task:1:1: empty task"));
}

TEST(TaskLanguage, ImpossibleActionsBecomeAlwaysNotAndCanMakeATaskUnrealizable) {
  const std::string text = "actions: fly, walk\nRobot starts with false\nvisit fly\nvisit walk\n";
  EXPECT_TRUE(Synth(CompileTask(text, "t").spec).realizable);
  CompileOptions o;
  o.impossible_actions = {"fly", "not_in_this_task"};
  const CompiledTask dut = CompileTask(text, "t", o);
  EXPECT_THAT(dut.forbidden_actions, ElementsAre("fly"));
  EXPECT_THAT(Texts(dut.spec, Section::kSysTrans), ElementsAre("!fly'"));
  const auto r = Synth(dut.spec);
  EXPECT_FALSE(r.realizable);  // a verdict, not an error
  const synth::Explanation why = synth::Explain(dut.spec, {synth::InitSemantics::kRobotics});
  EXPECT_THAT(why.text, HasSubstr("fly"));
}

TEST(TaskLanguage, UnrealizableTaskIsAVerdictNotAnError) {
  // the environment may never show the goal
  const CompiledTask dut = CompileTask("sensors: goal\nactions: go\nvisit goal\n", "t");
  EXPECT_FALSE(Synth(dut.spec).realizable);
}

TEST(TaskLanguage, SlugsinOutputParsesBackToAnEquallyRealizableSpecification) {
  for (const auto& path : ShippedTasks()) {
    SCOPED_TRACE(path.string());
    const CompiledTask dut = LoadTask(path);
    const synth::Specification back = synth::ParseSlugsin(ToSlugsin(dut.spec), "back");
    EXPECT_EQ(back.variables().size(), dut.spec.variables().size());
    for (const auto s : {Section::kEnvInit, Section::kSysInit, Section::kEnvTrans,
                         Section::kSysTrans, Section::kEnvLiveness, Section::kSysLiveness}) {
      EXPECT_EQ(back.section(s).size(), dut.spec.section(s).size());
    }
    EXPECT_EQ(Synth(back).realizable, Synth(dut.spec).realizable);
    const synth::Specification structured =
        synth::ParseStructuredSlugs(ToStructuredSlugs(dut.spec), "back");
    EXPECT_EQ(Synth(structured).realizable, Synth(dut.spec).realizable);
  }
}

TEST(TaskLanguage, DeclaredActionsReadsOnlyTheDeclarations) {
  EXPECT_THAT(DeclaredActions("actions: a, b\nsensors: e\nthis is not parsed\n", "t"),
              ElementsAre("a", "b"));
}

TEST(TaskLanguage, NearestFindsCloseWordsOnly) {
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(Nearest("pink_drawr", {"pink_drawer", "drawer_open"}), "pink_drawer");
  EXPECT_EQ(Nearest("xyz", {"pink_drawer"}), "");
}

}  // namespace
}  // namespace rampart::task
