#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "kecra/core/error.hpp"
#include "kecra/scenario/scenario.hpp"

namespace kecra::scenario {
namespace {

const sim::SceneModel& Scene() {
  static const std::unique_ptr<sim::SceneModel> scene = sim::SceneModel::LoadDefault();
  return *scene;
}

const Placement* Find(const std::vector<Placement>& layout, const std::string& name) {
  for (const Placement& p : layout) {
    if (p.object == name) return &p;
  }
  return nullptr;
}

bool Same(const std::vector<Placement>& a, const std::vector<Placement>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].object != b[i].object || a[i].position != b[i].position || a[i].yaw != b[i].yaw) return false;
  }
  return true;
}

TEST(LayoutTest, DefaultLayoutIsTheKeyframeAndIgnoresTheSeed) {
  const Scenario s = LoadScenario(ScenarioPath("default"), Scene());
  const auto a = SampleLayout(s, Scene(), 1);
  const auto b = SampleLayout(s, Scene(), 99);
  EXPECT_TRUE(Same(a, b));
  ASSERT_EQ(a.size(), 4u);  // the four cubes; the distractors stay on the floor
  EXPECT_EQ(Find(a, "beer_can"), nullptr);
  const Placement* red = Find(a, "red_cube");
  ASSERT_NE(red, nullptr);
  EXPECT_NEAR(red->position.x(), 0.50, 1e-12);
  EXPECT_NEAR(red->position.y(), -0.475, 1e-12);
  EXPECT_NEAR(red->position.z(), 1.04, 1e-9);
}

TEST(LayoutTest, DistractorsAreListedOnTheTable) {
  const Scenario s = LoadScenario(ScenarioPath("distractors"), Scene());
  const auto layout = SampleLayout(s, Scene(), 3);
  EXPECT_EQ(layout.size(), 6u);
  const Placement* can = Find(layout, "beer_can");
  ASSERT_NE(can, nullptr);
  EXPECT_NEAR(can->position.x(), 0.85, 1e-12);
  sim::SceneState state(Scene());
  ApplyLayout(layout, Scene(), state);
  const sim::BodyPose pose = state.ObjectPose(*Scene().FindObject("gear"));
  EXPECT_NEAR(pose.position.x(), 0.75, 1e-12);
  EXPECT_NEAR(pose.position.z(), 1.015 + 0.006, 1e-9);
  const Vec3 x_axis = pose.orientation * Vec3::UnitX();
  EXPECT_NEAR(std::atan2(x_axis.y(), x_axis.x()), 0.3, 1e-9);  // the yaw
  // It stays put on the table.
  state.StepFor(0.5);
  EXPECT_LT((state.ObjectPose(*Scene().FindObject("beer_can")).position - can->position).norm(), 0.005);
}

TEST(LayoutTest, RandomisedLayoutIsSeededAndRespectsZonesAndSeparation) {
  for (const char* name : {"pick_place_right", "pick_place_left", "handover", "long_horizon"}) {
    SCOPED_TRACE(name);
    const Scenario s = LoadScenario(ScenarioPath(name), Scene());
    ASSERT_TRUE(s.randomize);
    Scenario fixed = s;
    fixed.randomize.reset();
    const auto base = SampleLayout(fixed, Scene(), 0);
    EXPECT_TRUE(Same(SampleLayout(s, Scene(), 42), SampleLayout(s, Scene(), 42)));
    int differing = 0;
    const auto first = SampleLayout(s, Scene(), 0);
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      const auto layout = SampleLayout(s, Scene(), seed);
      ASSERT_EQ(layout.size(), base.size());
      if (seed > 0 && !Same(layout, first)) ++differing;
      for (std::size_t i = 0; i < layout.size(); ++i) {
        const Vec3& p = layout[i].position;
        const Vec3& d = base[i].position;
        EXPECT_LE(std::abs(p.x() - d.x()), s.randomize->jitter + 1e-12);
        EXPECT_LE(std::abs(p.y() - d.y()), s.randomize->jitter + 1e-12);
        EXPECT_DOUBLE_EQ(p.z(), d.z());
        for (const Zone& zone : s.randomize->zones) {
          if (zone.Contains(d.x(), d.y())) {
            EXPECT_TRUE(zone.Contains(p.x(), p.y())) << layout[i].object << " left zone " << zone.name;
            break;
          }
        }
        for (std::size_t j = i + 1; j < layout.size(); ++j) {
          const double sep = std::hypot(p.x() - layout[j].position.x(), p.y() - layout[j].position.y());
          EXPECT_GE(sep, s.randomize->min_separation) << layout[i].object << " vs " << layout[j].object;
        }
      }
    }
    EXPECT_EQ(differing, 199);
  }
}

TEST(LayoutTest, SeedOffsetChangesTheLayout) {
  Scenario s = LoadScenario(ScenarioPath("pick_place_right"), Scene());
  const auto a = SampleLayout(s, Scene(), 5);
  s.randomize->seed_offset = 1;
  EXPECT_FALSE(Same(a, SampleLayout(s, Scene(), 5)));
}

TEST(LayoutTest, UnsatisfiableSeparationIsAClearError) {
  const Scenario s = LoadScenario(std::filesystem::path(KECRA_SCENARIO_TEST_DATA) / "crowded.yaml", Scene());
  try {
    SampleLayout(s, Scene(), 1);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("crowded.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("cannot place"), std::string::npos) << message;
    EXPECT_NE(message.find("50.0 cm"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace kecra::scenario
