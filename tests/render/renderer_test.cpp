// Rendering agrees with the scene's geometry: colours, depth and labels at projected cube centres.
#include "kecra/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <unistd.h>

#include <filesystem>

#include "kecra/core/error.hpp"
#include "kecra/render/image_io.hpp"
#include "kecra/render/video.hpp"

namespace kecra::render {
namespace {

using sim::SceneModel;
using sim::SceneState;

const char* kCubes[] = {"red_cube", "blue_cube", "green_cube", "purple_cube"};

// Index of the cube whose colour is nearest (in chromaticity) to the pixel.
int NearestCubeColour(const SceneModel& scene, const cv::Vec3b& pixel) {
  const Vec3 p(pixel[0], pixel[1], pixel[2]);
  int best = -1;
  double best_distance = 1e9;
  for (const char* name : kCubes) {
    const int index = *scene.FindObject(name);
    const auto& rgba = scene.objects()[index].rgba;
    const Vec3 c(rgba[0], rgba[1], rgba[2]);
    const double distance = (p.normalized() - c.normalized()).norm();
    if (distance < best_distance) best_distance = distance, best = index;
  }
  return best;
}

// Depth along the optical axis to the first surface through pixel centre (u, v), by ray casting.
double RayCastDepth(const SceneState& state, const CameraModel& cam, double u, double v) {
  const Vec3 origin = cam.world_from_camera.translation();
  const Vec3 dir = cam.RayDirection(u, v);
  int geom = -1;
  const double distance = mj_ray(state.model().mj(), state.mj(), origin.data(), dir.data(), nullptr, 1, -1, &geom);
  return distance * dir.dot(cam.world_from_camera.linear().col(2));
}

class RendererTest : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(RendererTest, CubeCentresShowColourDepthAndLabel) {
  const auto [width, height] = GetParam();
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  auto renderer = Renderer::Create(*scene, {width, height});
  const Frame frame = renderer->Render(state, Channels::All());
  ASSERT_EQ(frame.rgb.cols, width);
  ASSERT_EQ(frame.rgb.rows, height);
  for (const char* name : kCubes) {
    const int index = *scene->FindObject(name);
    const auto pixel = frame.camera.Project(state.ObjectPose(index).position);
    ASSERT_TRUE(pixel) << name;
    const int u = static_cast<int>(pixel->x()), v = static_cast<int>(pixel->y());
    ASSERT_TRUE(u >= 0 && u < width && v >= 0 && v < height) << name;
    EXPECT_EQ(NearestCubeColour(*scene, frame.rgb.at<cv::Vec3b>(v, u)), index) << name;
    EXPECT_EQ(frame.labels.at<int>(v, u), index) << name;
    const double expected = RayCastDepth(state, frame.camera, u + 0.5, v + 0.5);
    EXPECT_NEAR(frame.depth.at<float>(v, u), expected, 0.005) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Resolutions, RendererTest,
                         ::testing::Values(std::make_pair(640, 360), std::make_pair(1280, 720)));

// Mean pixel position of an object's label, px.
Eigen::Vector2d LabelCentroid(const cv::Mat& labels, int object) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int v = 0; v < labels.rows; ++v) {
    for (int u = 0; u < labels.cols; ++u) {
      if (labels.at<int>(v, u) == object) sum += Eigen::Vector2d(u, v), ++count;
    }
  }
  EXPECT_GT(count, 0);
  return sum / std::max(count, 1);
}

TEST(RendererMotionTest, MovingACubeMovesItsPixels) {
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  auto renderer = Renderer::Create(*scene, {640, 360});
  const int red = *scene->FindObject("red_cube");
  const Frame before = renderer->Render(state, Channels::All());
  const Vec3 start = state.ObjectPose(red).position;
  const Vec3 moved = start + Vec3(0, 0.15, 0);  // world +y is image right
  state.SetObjectPose(red, moved);
  const Frame after = renderer->Render(state, Channels::All());
  const Eigen::Vector2d shift = LabelCentroid(after.labels, red) - LabelCentroid(before.labels, red);
  const Eigen::Vector2d expected = after.camera.Project(moved)->head<2>() - before.camera.Project(start)->head<2>();
  EXPECT_GT(shift.x(), 20.0);
  EXPECT_LT((shift - expected).norm(), 2.0);
  const auto old_centre = before.camera.Project(start);
  EXPECT_NE(after.labels.at<int>(static_cast<int>(old_centre->y()), static_cast<int>(old_centre->x())), red);
}

TEST(RendererMotionTest, LabelsStayExactWithMultisampling) {
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  RenderOptions options{640, 360};
  options.msaa_samples = 4;
  const Frame smooth = Renderer::Create(*scene, options)->Render(state, Channels::All());
  const Frame plain = Renderer::Create(*scene, {640, 360})->Render(state, Channels::All());
  EXPECT_EQ(cv::countNonZero(smooth.labels != plain.labels), 0);
}

TEST(RendererThreadsTest, TwoRenderersInTwoThreadsMatchOne) {
  auto scene = SceneModel::LoadDefault();
  SceneState reference_state(*scene);
  const Frame reference = Renderer::Create(*scene, {640, 360})->Render(reference_state, Channels::All());
  Frame results[2];
  std::thread threads[2];
  for (int t = 0; t < 2; ++t) {
    threads[t] = std::thread([&scene, &results, t] {
      SceneState state(*scene);
      auto renderer = Renderer::Create(*scene, {640, 360});
      for (int i = 0; i < 3; ++i) results[t] = renderer->Render(state, Channels::All());
    });
  }
  for (auto& thread : threads) thread.join();
  for (const Frame& frame : results) {
    EXPECT_EQ(cv::norm(frame.rgb, reference.rgb, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(frame.depth, reference.depth, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::countNonZero(frame.labels != reference.labels), 0);
  }
}

TEST(RendererOptionsTest, ZeroResolutionIsRejected) {
  auto scene = SceneModel::LoadDefault();
  EXPECT_THROW(Renderer::Create(*scene, {0, 360}), InputError);
  EXPECT_THROW(Renderer::Create(*scene, {640, -1}), InputError);
  RenderOptions bad_samples{640, 360};
  bad_samples.msaa_samples = 99;
  EXPECT_THROW(Renderer::Create(*scene, bad_samples), InputError);
}

}  // namespace
}  // namespace kecra::render

namespace kecra::render {
namespace {

// A still (a checkpoint snapshot of another size) goes into the video scaled, for its seconds.
TEST(VideoRecorderTest, StillsAreScaledIntoTheVideoForTheirSeconds) {
  auto scene = sim::SceneModel::LoadDefault();
  const sim::SceneState state(*scene);
  auto small = Renderer::Create(*scene, {320, 240});
  auto large = Renderer::Create(*scene, {640, 360});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("kecra_video_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  WriteRgb(dir / "still.png", large->Render(state).rgb);
  {
    VideoRecorder recorder(*small, dir / "v.mp4", 15.0);
    recorder.Record(state);
    EXPECT_EQ(recorder.count(), 1);
    EXPECT_TRUE(recorder.Still(dir / "still.png", 1.0));
    EXPECT_EQ(recorder.count(), 16);
    EXPECT_FALSE(recorder.Still(dir / "missing.png", 1.0));
    EXPECT_EQ(recorder.count(), 16);
    recorder.Hold(0.2, "done");
    EXPECT_EQ(recorder.count(), 19);
    EXPECT_EQ(recorder.codec(), "h264");
  }
  EXPECT_GT(std::filesystem::file_size(dir / "v.mp4"), 1000u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kecra::render
