// Per-frame latency of each perception stage (segmentation, localisation, recognition) and of the
// whole pipeline, at 640x360 and 1280x720, over seeded layouts of the four cubes plus the two
// distractors. Usage: perception_bench [frames_per_resolution]
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <vector>

#include "bench_context.hpp"
#include "kecra/perception/layout.hpp"
#include "kecra/perception/pipeline.hpp"
#include "kecra/render/renderer.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::bench {
namespace {

struct StageSamples {
  std::vector<double> segmentation, localisation, recognition, total;
  std::vector<double> candidates;
};

StageSamples Measure(const sim::SceneModel& scene, const perception::Perceiver& perceiver, int width, int height,
                     int frames) {
  const std::vector<std::string> queries = {"red cube",    "blue cube", "green cube",
                                            "purple cube", "beer can",  "gear"};
  auto renderer = render::Renderer::Create(scene, render::RenderOptions{width, height});
  sim::SceneState state(scene);
  StageSamples samples;
  for (int i = -1; i < frames; ++i) {  // i = -1: warm-up, not recorded
    state.ResetToReady();
    const std::uint64_t seed = static_cast<std::uint64_t>(i < 0 ? 0 : i);
    perception::ApplyPlacements(state, perception::RandomCubeLayout(scene, seed));
    perception::ApplyPlacements(state, {perception::OnTable(scene, *scene.FindObject("beer can"), 0.6, 0.0),
                                        perception::OnTable(scene, *scene.FindObject("gear"), 0.45, -0.1)});
    const render::Frame frame = renderer->Render(state, {true, true, false});
    perception::PerceptionResult result;
    const double seconds = Seconds([&] { result = perceiver.Perceive(frame, queries); });
    if (i < 0) continue;
    samples.segmentation.push_back(result.timings.segmentation_ms);
    samples.localisation.push_back(result.timings.localisation_ms);
    samples.recognition.push_back(result.timings.recognition_ms);
    samples.total.push_back(seconds * 1000.0);
    samples.candidates.push_back(static_cast<double>(result.segmentation.candidates.size()));
  }
  return samples;
}

}  // namespace
}  // namespace kecra::bench

int main(int argc, char** argv) {
  using namespace kecra;
  using namespace kecra::bench;
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 30;
  PrintContext("perception_bench");
  auto scene = sim::SceneModel::LoadDefault();
  auto perceiver = perception::Perceiver::CreateDefault();
  std::cout << "# " << frames << " frames per resolution (four cubes + beer can + gear, 6 queries), medians in ms\n";
  std::cout << std::fixed << std::setprecision(2);
  for (const auto& [w, h] : {std::pair{640, 360}, std::pair{1280, 720}}) {
    const StageSamples s = Measure(*scene, *perceiver, w, h, frames);
    std::cout << w << "x" << h << ": segmentation " << Median(s.segmentation) << " ms, localisation "
              << Median(s.localisation) << " ms, recognition " << Median(s.recognition) << " ms, total "
              << Median(s.total) << " ms (" << Median(s.candidates) << " candidates)\n";
  }
  return 0;
}
