// Perception on rendered frames of the default scene (640x360, OSMesa): random cube layouts,
// distractors, stacks, occlusion, the description text, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/perception/description.hpp"
#include "kecra/perception/layout.hpp"
#include "kecra/perception/metrics.hpp"
#include "kecra/perception/pipeline.hpp"
#include "kecra/render/renderer.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::perception {
namespace {

const std::vector<std::string> kCubes = {"red cube", "blue cube", "green cube", "purple cube"};

class PerceptionSceneTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = sim::SceneModel::LoadDefault().release();
    renderer_ = render::Renderer::Create(*scene_, render::RenderOptions{640, 360}).release();
    perceiver_ = Perceiver::CreateDefault().release();
  }
  static void TearDownTestSuite() {
    delete perceiver_;
    delete renderer_;
    delete scene_;
  }
  void SetUp() override { state_ = std::make_unique<sim::SceneState>(*scene_); }

  int Object(const std::string& name) const { return *scene_->FindObject(name); }
  render::Frame Render() { return renderer_->Render(*state_, render::Channels::All()); }
  void Place(const std::string& name, double x, double y, double z = -1) {
    Placement p = OnTable(*scene_, Object(name), x, y);
    if (z > 0) p.position.z() = z;
    ApplyPlacements(*state_, {p});
  }
  const PerceivedObject* Find(const PerceptionResult& r, const std::string& name) const {
    for (const auto& o : r.objects) {
      if (o.name == name) return &o;
    }
    return nullptr;
  }
  double PositionError(const PerceivedObject& o, const std::string& name) const {
    return (o.centre - state_->ObjectPose(Object(name)).position).norm();
  }

  static sim::SceneModel* scene_;
  static render::Renderer* renderer_;
  static Perceiver* perceiver_;
  std::unique_ptr<sim::SceneState> state_;
};
sim::SceneModel* PerceptionSceneTest::scene_ = nullptr;
render::Renderer* PerceptionSceneTest::renderer_ = nullptr;
Perceiver* PerceptionSceneTest::perceiver_ = nullptr;

TEST_F(PerceptionSceneTest, RandomCubeLayoutIsSeededAndRespectsZones) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const auto a = RandomCubeLayout(*scene_, seed), b = RandomCubeLayout(*scene_, seed);
    ASSERT_EQ(a.size(), 4u);
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].position, b[i].position);
      const Vec3& p = a[i].position;
      EXPECT_GE(p.x(), 0.4);
      EXPECT_LE(p.x(), 0.75);
      const bool right_arm = i < 2;
      EXPECT_GE(p.y(), right_arm ? -0.55 : 0.25);
      EXPECT_LE(p.y(), right_arm ? -0.25 : 0.55);
      for (size_t j = 0; j < i; ++j) EXPECT_GE((a[j].position - p).head<2>().norm(), 0.08);
    }
  }
  EXPECT_NE(RandomCubeLayout(*scene_, 1)[0].position, RandomCubeLayout(*scene_, 2)[0].position);
}

TEST_F(PerceptionSceneTest, FindsEveryCubeOnFiftyRandomLayouts) {
  double worst_position = 0.0, worst_size = 0.0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    state_->ResetToReady();
    ApplyPlacements(*state_, RandomCubeLayout(*scene_, seed));
    const render::Frame frame = Render();
    const PerceptionResult result = perceiver_->Perceive(frame, kCubes);
    const PerceptionMetrics m = EvaluatePerception(*state_, result, frame.labels);
    EXPECT_EQ(m.true_positives, 4) << "seed " << seed << "\n" << FormatMetrics(m);
    EXPECT_EQ(m.false_positives, 0) << "seed " << seed << "\n" << FormatMetrics(m);
    for (const ObjectMetrics& o : m.objects) {
      EXPECT_TRUE(o.correct) << "seed " << seed << " " << o.query;
      EXPECT_LT(o.position_error_m, 0.01) << "seed " << seed << " " << o.query;
      EXPECT_LT(o.size_error_m, 0.01) << "seed " << seed << " " << o.query;
      worst_position = std::max(worst_position, o.position_error_m);
      worst_size = std::max(worst_size, o.size_error_m);
    }
  }
  std::cout << "worst position error " << worst_position << " m, worst size error " << worst_size << " m\n";
}

TEST_F(PerceptionSceneTest, FindsEveryCubeAtNominalResolution) {
  auto renderer = render::Renderer::Create(*scene_, render::RenderOptions{1280, 720});
  for (std::uint64_t seed : {100u, 101u, 102u}) {
    state_->ResetToReady();
    ApplyPlacements(*state_, RandomCubeLayout(*scene_, seed));
    const render::Frame frame = renderer->Render(*state_, render::Channels::All());
    const PerceptionMetrics m = EvaluatePerception(*state_, perceiver_->Perceive(frame, kCubes), frame.labels);
    EXPECT_EQ(m.true_positives, 4) << "seed " << seed << "\n" << FormatMetrics(m);
    EXPECT_EQ(m.false_positives, 0) << "seed " << seed << "\n" << FormatMetrics(m);
    EXPECT_LT(m.max_position_error_m, 0.01) << FormatMetrics(m);
    EXPECT_LT(m.max_size_error_m, 0.01) << FormatMetrics(m);
  }
}

TEST_F(PerceptionSceneTest, DistractorsAreNotCalledCubesAndAbsentObjectsAreNotFound) {
  for (std::uint64_t seed : {3u, 17u, 42u}) {
    state_->ResetToReady();
    ApplyPlacements(*state_, RandomCubeLayout(*scene_, seed));
    Place("beer can", 0.6, 0.0);
    Place("gear", 0.45, -0.1);
    const render::Frame frame = Render();
    std::vector<std::string> queries = kCubes;
    queries.insert(queries.end(), {"beer can", "gear", "yellow cube"});
    const PerceptionResult result = perceiver_->Perceive(frame, queries);
    const PerceptionMetrics m = EvaluatePerception(*state_, result, frame.labels);
    EXPECT_EQ(m.true_positives, 6) << "seed " << seed << "\n" << FormatMetrics(m);
    EXPECT_EQ(m.false_positives, 0) << "seed " << seed << "\n" << FormatMetrics(m);
    EXPECT_EQ(Find(result, "yellow cube"), nullptr);
    // No cube query may land on a distractor.
    for (const std::string& cube : kCubes) {
      const PerceivedObject* o = Find(result, cube);
      ASSERT_NE(o, nullptr) << cube;
      EXPECT_LT(PositionError(*o, cube), 0.01) << cube;
    }
    // With only the distractors asked about as cubes, nothing is found.
    const PerceptionResult absent = perceiver_->Perceive(frame, {"yellow cube", "orange cube", "black cube"});
    EXPECT_TRUE(absent.objects.empty());
    EXPECT_EQ(absent.not_found.size(), 3u);
  }
}

TEST_F(PerceptionSceneTest, StackedCubesAreTwoObjectsFiveCentimetresApart) {
  Place("red cube", 0.55, -0.4, 1.04);
  Place("blue cube", 0.55, -0.4, 1.09);
  const render::Frame frame = Render();
  const PerceptionResult result = perceiver_->Perceive(frame, {"red cube", "blue cube"});
  const PerceivedObject* red = Find(result, "red cube");
  const PerceivedObject* blue = Find(result, "blue cube");
  ASSERT_NE(red, nullptr);
  ASSERT_NE(blue, nullptr);
  EXPECT_NE(red->candidate, blue->candidate);
  EXPECT_NEAR(blue->centre.z() - red->centre.z(), 0.05, 0.01);
  EXPECT_LT(PositionError(*red, "red cube"), 0.015);
  EXPECT_LT(PositionError(*blue, "blue cube"), 0.01);
}

TEST_F(PerceptionSceneTest, CubeBehindTheBeerCanIsFoundNearlyRightOrNotAtAll) {
  // The cube at (0.5, 0.1); the can on the camera ray to it, shifted sideways from fully hidden to clear.
  const Vec3 camera(1.5, 0.0, 2.0), cube(0.5, 0.1, 1.04);
  int found = 0;
  for (double shift : {0.0, 0.03, 0.05, 0.07, 0.09}) {
    state_->ResetToReady();
    Place("purple cube", cube.x(), cube.y());
    const double t = (camera.x() - 0.65) / (camera.x() - cube.x());
    Place("beer can", 0.65, camera.y() + t * (cube.y() - camera.y()) + shift);
    const render::Frame frame = Render();
    const PerceptionResult result = perceiver_->Perceive(frame, {"purple cube"});
    if (const PerceivedObject* o = Find(result, "purple cube")) {
      ++found;
      EXPECT_LT(PositionError(*o, "purple cube"), 0.02) << "shift " << shift;
    }
  }
  EXPECT_GE(found, 1);
}

TEST_F(PerceptionSceneTest, DescriptionOfTheDefaultLayoutMatchesTheCheckedInText) {
  Place("beer can", 0.6, 0.05);
  const render::Frame frame = Render();
  const std::vector<std::string> queries = {"red cube", "purple cube", "beer can", "yellow cube"};
  const std::string perceived = DescribeEnvironment(*scene_, perceiver_->Perceive(frame, queries));
  const std::string oracle = DescribeEnvironment(*scene_, PerceiveOracle(*state_, queries));
  for (const auto& [file, text] : {std::pair{"default_layout_perceived.txt", perceived},
                                   std::pair{"default_layout_oracle.txt", oracle}}) {
    const std::string path = std::string(KECRA_PERCEPTION_TEST_DATA) + "/" + file;
    if (std::getenv("KECRA_UPDATE_GOLDEN")) std::ofstream(path) << text;  // regenerate on purpose only
    std::ifstream in(path);
    ASSERT_TRUE(in) << file << "; got:\n" << text;
    std::stringstream expected;
    expected << in.rdbuf();
    EXPECT_EQ(text, expected.str()) << file;
  }
  EXPECT_EQ(perceived.rfind("Environment (perception: rendered RGB-D):\n", 0), 0u);
  EXPECT_EQ(oracle.rfind("Environment (oracle: ground truth):\n", 0), 0u);
}

TEST_F(PerceptionSceneTest, BadInputGivesMessagesAndEmptyResults) {
  const render::Frame frame = Render();
  const PerceptionResult empty_query = perceiver_->Perceive(frame, {});
  EXPECT_TRUE(empty_query.objects.empty());
  ASSERT_FALSE(empty_query.messages.empty());
  EXPECT_NE(empty_query.messages[0].find("empty query"), std::string::npos);

  const PerceptionResult unknown = perceiver_->Perceive(frame, {"flying spaghetti monster"});
  EXPECT_TRUE(unknown.objects.empty());
  ASSERT_FALSE(unknown.messages.empty());
  EXPECT_NE(unknown.messages[0].find("known"), std::string::npos) << unknown.messages[0];

  render::Frame black = frame;
  black.rgb = cv::Mat::zeros(frame.rgb.size(), CV_8UC3);
  black.depth = cv::Mat::zeros(frame.depth.size(), CV_32FC1);
  render::Frame far = frame;
  far.depth = cv::Mat(frame.depth.size(), CV_32FC1, cv::Scalar(frame.camera.zfar));
  render::Frame wall = frame;  // a flat surface facing the camera: no horizontal plane
  wall.depth = cv::Mat(frame.depth.size(), CV_32FC1, cv::Scalar(1.0));
  const render::Frame* bad_frames[] = {&black, &far, &wall, nullptr};
  for (const render::Frame* bad : bad_frames) {
    const render::Frame empty_frame;
    const PerceptionResult r = perceiver_->Perceive(bad ? *bad : empty_frame, kCubes);
    EXPECT_TRUE(r.objects.empty());
    EXPECT_EQ(r.not_found.size(), kCubes.size());
    ASSERT_FALSE(r.messages.empty());
    EXPECT_FALSE(r.segmentation.table.has_value());
  }
  EXPECT_NE(perceiver_->Perceive(far, kCubes).messages[0].find("no table in view"), std::string::npos);
}

TEST_F(PerceptionSceneTest, OracleReportsGroundTruthAndMetricsArePerfect) {
  ApplyPlacements(*state_, RandomCubeLayout(*scene_, 7));
  const PerceptionResult oracle = PerceiveOracle(*state_, {"red cube", "gear", "yellow cube"});
  ASSERT_EQ(oracle.objects.size(), 1u);  // the gear is under the table, there is no yellow cube
  EXPECT_EQ(oracle.not_found, (std::vector<std::string>{"gear", "yellow cube"}));
  EXPECT_NEAR(oracle.objects[0].size.x(), 0.05, 1e-9);
  const PerceptionMetrics m = EvaluatePerception(*state_, oracle, cv::Mat());
  EXPECT_EQ(m.true_positives, 1);
  EXPECT_EQ(m.false_positives, 0);
  EXPECT_EQ(m.false_negatives, 0);
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.recall, 1.0);
  EXPECT_NEAR(m.max_position_error_m, 0.0, 1e-12);
}

TEST_F(PerceptionSceneTest, PlacementParsingChecksNamesNumbersAndTable) {
  const Placement p = ParsePlacement(*scene_, "beer_can=0.6,0.1");
  EXPECT_EQ(p.object, Object("beer can"));
  EXPECT_NEAR(p.position.z(), scene_->table_top_z() + 0.115, 1e-9);
  EXPECT_EQ(ParsePlacement(*scene_, "beer can=0.6,0.1").object, p.object);
  EXPECT_THROW(ParsePlacement(*scene_, "beer_can"), InputError);
  EXPECT_THROW(ParsePlacement(*scene_, "unicorn=0.5,0"), InputError);
  EXPECT_THROW(ParsePlacement(*scene_, "gear=0.5,x"), InputError);
  EXPECT_THROW(ParsePlacement(*scene_, "gear=3,0"), InputError);
}

}  // namespace
}  // namespace kecra::perception
