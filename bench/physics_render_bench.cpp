// Physics steps per second (the harness's stepping, a bare mj_step loop and mujoco-testspeed on the
// same model file) and off-screen render frames per second. Usage: physics_render_bench [repeats]
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <regex>

#include "bench_context.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/render/renderer.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::bench {
namespace {

constexpr int kSteps = 5000;

double HarnessStepsPerSecond(const sim::SceneModel& scene) {
  sim::SceneState state(scene);
  return kSteps / Seconds([&] { state.Step(kSteps); });
}

// Steps per second that MuJoCo's own mujoco-testspeed reports on the file, or 0 if unavailable.
double TestspeedStepsPerSecond(const std::string& path) {
  const std::string command = "mujoco-testspeed " + path + " " + std::to_string(kSteps) + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return 0.0;
  std::string output;
  char buffer[512];
  while (fgets(buffer, sizeof(buffer), pipe)) output += buffer;
  pclose(pipe);
  std::smatch match;
  if (std::regex_search(output, match, std::regex(R"(Steps per second\s*:\s*([0-9.]+))"))) {
    return std::stod(match[1]);
  }
  return 0.0;
}

double FramesPerSecond(const sim::SceneModel& scene, const render::RenderOptions& options,
                       render::Channels channels, int frames) {
  sim::SceneState state(scene);
  auto renderer = render::Renderer::Create(scene, options);
  renderer->Render(state, channels);  // warm-up: shader compilation, buffer allocation
  return frames / Seconds([&] {
    for (int i = 0; i < frames; ++i) renderer->Render(state, channels);
  });
}

}  // namespace
}  // namespace kecra::bench

int main(int argc, char** argv) {
  using namespace kecra;
  using namespace kecra::bench;
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  PrintContext("physics_render_bench");
  const std::string path = DefaultSceneModelPath().string();
  auto scene = sim::SceneModel::Load(path);
  std::cout << "# model: " << path << " (nq " << scene->mj()->nq << ", nv " << scene->mj()->nv << ", nu "
            << scene->mj()->nu << "), median of " << repeats << " repeats\n";

  std::vector<double> harness, bare, testspeed;
  for (int r = 0; r < repeats; ++r) {
    harness.push_back(HarnessStepsPerSecond(*scene));
    bare.push_back(BareStepsPerSecond(*scene));
    testspeed.push_back(TestspeedStepsPerSecond(path));
  }
  const double h = Median(harness), b = Median(bare), t = Median(testspeed);
  std::cout << std::fixed << std::setprecision(0) << "physics steps/s: harness " << h << ", bare mj_step " << b
            << ", mujoco-testspeed " << t << "\n"
            << std::setprecision(2) << "ratios: harness/bare " << h / b << ", bare/testspeed "
            << (t > 0 ? b / t : 0.0) << ", real-time factor (harness) "
            << h * scene->mj()->opt.timestep << "\n";

  struct Case {
    const char* name;
    int width, height;
    render::Channels channels;
    int msaa;
    bool shadows;
  };
  const Case cases[] = {
      {"640x360 rgb", 640, 360, {true, false, false}, 0, false},
      {"640x360 rgb+depth", 640, 360, {true, true, false}, 0, false},
      {"640x360 rgb+depth+labels", 640, 360, render::Channels::All(), 0, false},
      {"640x360 rgb, msaa 4 + shadows", 640, 360, {true, false, false}, 4, true},
      {"1280x720 rgb", 1280, 720, {true, false, false}, 0, false},
      {"1280x720 rgb+depth", 1280, 720, {true, true, false}, 0, false},
      {"1280x720 rgb+depth+labels", 1280, 720, render::Channels::All(), 0, false},
  };
  for (const Case& c : cases) {
    render::RenderOptions options{c.width, c.height};
    options.msaa_samples = c.msaa;
    options.shadows = c.shadows;
    std::vector<double> fps;
    for (int r = 0; r < repeats; ++r) fps.push_back(FramesPerSecond(*scene, options, c.channels, 20));
    std::cout << std::setprecision(1) << "render fps " << c.name << ": " << Median(fps) << "\n";
  }
  return 0;
}
