#include "kecra/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "kecra/core/error.hpp"
#include "load_errors.hpp"
#include "kecra/core/paths.hpp"

namespace kecra::scenario {
namespace {

namespace fs = std::filesystem;
using testing::Data;
using testing::ErrorOf;
using testing::ExpectError;
using testing::Scene;


TEST(ScenarioLoadTest, EveryRepositoryScenarioLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(DataDir() / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(ScenarioModelPath(entry.path()), AssetPath("mjcf/scene.xml"));
    const Scenario s = LoadScenario(entry.path(), Scene());
    EXPECT_EQ(s.name, entry.path().stem().string());
    EXPECT_FALSE(s.description.empty());
    EXPECT_FALSE(s.goal.empty());
    EXPECT_GT(s.step_cap, 0);
    for (const Predicate& p : s.goal) EXPECT_FALSE(p.Describe().empty());
    // The layout sampler accepts every scenario.
    EXPECT_NO_THROW(SampleLayout(s, Scene(), 1));
  }
  EXPECT_GE(count, 7);
}

TEST(ScenarioLoadTest, RepositoryScenariosSayWhatTheBriefAsks) {
  const Scenario def = LoadScenario(ScenarioPath("default"), Scene());
  ASSERT_EQ(def.goal.size(), 1u);
  EXPECT_EQ(def.goal[0].kind, PredicateKind::kOnTop);
  EXPECT_EQ(def.goal[0].objects[0], "red_cube");
  EXPECT_EQ(def.goal[0].reference, "blue_cube");
  EXPECT_FALSE(def.randomize);
  EXPECT_EQ(def.width, 640);
  EXPECT_EQ(def.height, 360);

  EXPECT_TRUE(LoadScenario(ScenarioPath("pick_place_right"), Scene()).randomize);
  const Scenario left = LoadScenario(ScenarioPath("pick_place_left"), Scene());
  EXPECT_EQ(left.goal[0].objects[0], "green_cube");
  EXPECT_EQ(left.goal[0].reference, "purple_cube");
  ASSERT_TRUE(left.randomize);
  EXPECT_EQ(left.randomize->zones.size(), 2u);  // the default zones

  const Scenario handover = LoadScenario(ScenarioPath("handover"), Scene());
  EXPECT_EQ(handover.goal[0].reference, "purple_cube");

  const Scenario slip = LoadScenario(ScenarioPath("slip"), Scene());
  ASSERT_EQ(slip.perturbations.size(), 1u);
  EXPECT_EQ(slip.perturbations[0].during_pose, 3);
  EXPECT_EQ(slip.perturbations[0].mode, SlipMode::kLoosen);

  const Scenario distractors = LoadScenario(ScenarioPath("distractors"), Scene());
  ASSERT_EQ(distractors.layout.size(), 2u);
  EXPECT_EQ(distractors.layout[0].object, "beer_can");
  EXPECT_NEAR(distractors.layout[0].position.x(), 0.85, 1e-12);
  EXPECT_NEAR(distractors.layout[0].position.z(), 1.015 + 0.115, 1e-9);  // resting on the table
}

TEST(ScenarioLoadTest, FullSchemaParsesIntoTheStructs) {
  const Scenario s = LoadScenario(Data("full.yaml"), Scene());
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 180);
  EXPECT_EQ(s.step_cap, 12);
  ASSERT_EQ(s.layout.size(), 2u);
  EXPECT_EQ(s.layout[0].object, "red_cube");  // display name resolved
  EXPECT_NEAR(s.layout[0].yaw, 0.5, 1e-12);
  EXPECT_NEAR(s.layout[0].position.z(), 1.04, 1e-9);
  EXPECT_NEAR(s.layout[1].position.z(), 1.13, 1e-12);
  ASSERT_TRUE(s.randomize);
  EXPECT_EQ(s.randomize->seed_offset, 7u);
  EXPECT_EQ(s.randomize->max_tries, 50);
  ASSERT_EQ(s.goal.size(), 9u);
  EXPECT_NEAR(s.goal[0].vertical_tolerance, 0.005, 1e-12);
  EXPECT_EQ(s.goal[1].frame, Frame::kCamera);
  EXPECT_NEAR(s.goal[1].max, 0.15, 1e-12);
  EXPECT_EQ(s.goal[2].frame, Frame::kLeftArm);
  EXPECT_TRUE(std::isinf(s.goal[2].max));
  EXPECT_EQ(s.goal[3].frame, Frame::kRightArm);
  EXPECT_EQ(s.goal[4].kind, PredicateKind::kBehind);
  EXPECT_EQ(s.goal[4].frame, Frame::kWorld);
  EXPECT_NEAR(s.goal[5].position.z(), 1.04, 1e-9);
  EXPECT_EQ(s.goal[6].objects.size(), 3u);
  EXPECT_NEAR(s.goal[7].tolerance, 5.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(s.goal[8].objects[0], "gear");
  EXPECT_EQ(s.goal[0].line, 11);
  ASSERT_EQ(s.perturbations.size(), 2u);
  EXPECT_EQ(s.perturbations[0].during_pose, 3);
  EXPECT_NEAR(s.perturbations[0].opening, 0.6, 1e-12);
  EXPECT_FALSE(s.perturbations[0].at_time);
  EXPECT_EQ(s.perturbations[1].mode, SlipMode::kDisplace);
  EXPECT_NEAR(*s.perturbations[1].at_time, 4.0, 1e-12);
  EXPECT_NEAR(s.perturbations[1].offset.z(), -0.02, 1e-12);
  EXPECT_EQ(s.perturbations[1].line, 22);
}

TEST(ScenarioLoadTest, UnknownKeyNamesFileLineAndKey) { ExpectError("unknown_key.yaml", 5, {"unknown key 'colour'", "in scene"}); }

TEST(ScenarioLoadTest, WrongTypeNamesFileLineAndValue) {
  ExpectError("wrong_type.yaml", 4, {"scene.camera.width", "'wide'", "integer"});
}

TEST(ScenarioLoadTest, MissingFieldNamesFileLineAndKey) {
  ExpectError("missing_field.yaml", 5, {"missing required key 'reference'", "goal[1].on_top"});
  ExpectError("missing_goal.yaml", 1, {"missing required key 'goal'"});
}

TEST(ScenarioLoadTest, UnknownObjectNamesFileLineAndName) {
  ExpectError("unknown_object.yaml", 7, {"unknown object 'yellow_cube'", "red_cube"});
}

TEST(ScenarioLoadTest, YamlSyntaxErrorNamesFileAndLine) { ExpectError("syntax_error.yaml", 4, {"YAML syntax error"}); }

// A file that is not UTF-8 is refused at its first bad byte: yaml-cpp looped for minutes on this
// 35-byte file (found by fuzz_yaml_files).
TEST(ScenarioLoadTest, FileThatIsNotUtf8IsRefusedAtItsFirstBadByte) {
  ExpectError("not_utf8.yaml", 1, {"byte 0xFF is not UTF-8"});
  EXPECT_NE(ErrorOf("not_utf8.yaml").find("not_utf8.yaml:1:2:"), std::string::npos) << ErrorOf("not_utf8.yaml");
  ExpectError("control_character.yaml", 2, {"byte 0x01 is a control character"});
}

TEST(ScenarioLoadTest, BadValuesAreRejected) {
  ExpectError("bad_frame.yaml", 3, {"unknown frame 'robot'", "world, left_arm, right_arm, camera"});
  ExpectError("min_above_max.yaml", 7, {"min 0.2 > max 0.1"});
  ExpectError("negative_tolerance.yaml", 3, {"tolerance is negative (-0.01)"});
  ExpectError("bad_slip.yaml", 5, {"neither during_pose nor at_time"});
  ExpectError("duplicate_key.yaml", 5, {"duplicate key 'step_cap'"});
  ExpectError("bad_position.yaml", 4, {"scene.objects.gear.position is a list of 1 values", "[x, y]"});
  ExpectError("off_table.yaml", 4, {"(150.0, 0.0) cm is off the table"});
}

TEST(ScenarioLoadTest, MissingFileIsAnInputErrorNamingIt) {
  try {
    LoadScenario("/nonexistent/x.yaml", Scene());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml"), std::string::npos);
  }
  EXPECT_THROW(ScenarioModelPath("/nonexistent/x.yaml"), InputError);
}

TEST(ScenarioLoadTest, LoadWithModelLoadsTheNamedModel) {
  const LoadedScenario loaded = LoadScenarioWithModel(ScenarioPath("handover"));
  ASSERT_TRUE(loaded.model);
  EXPECT_EQ(loaded.scenario.name, "handover");
  EXPECT_EQ(loaded.model->objects().size(), 6u);
}

}  // namespace
}  // namespace kecra::scenario
