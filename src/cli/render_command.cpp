// `kecra render`: the default scene, rendered off-screen to image files.
#include <cmath>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "kecra/core/error.hpp"
#include "kecra/render/image_io.hpp"
#include "kecra/render/renderer.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::cli {
namespace {

// The longest settle before a render (docs/limits.md): a scene is at rest after about 1 s.
constexpr double kMaxSettleSeconds = 60.0;

class RenderCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("render", "Render the scene camera off-screen to PNG files");
    cmd->add_option("--out,-o", out_, "RGB image to write (.png)")->required();
    cmd->add_option("--width", options_.width, "Image width, px")->capture_default_str();
    cmd->add_option("--height", options_.height, "Image height, px")->capture_default_str();
    cmd->add_option("--depth", depth_, "Also write metric depth as a 16-bit PNG in mm");
    cmd->add_option("--segmentation", labels_, "Also write per-pixel labels as a 16-bit PNG");
    cmd->add_option("--model", model_, "MJCF scene file (default: assets/mjcf/scene.xml)");
    cmd->add_option("--msaa", options_.msaa_samples, "Multisamples for RGB and depth (0-16)")
        ->capture_default_str();
    cmd->add_flag("--shadows", options_.shadows, "Render shadows");
    cmd->add_option("--settle", settle_, "Simulate this many seconds before rendering, s")
        ->capture_default_str();
    return cmd;
  }

  int Run() override {
    options_.Validate();
    if (!std::isfinite(settle_) || settle_ < 0.0 || settle_ > kMaxSettleSeconds) {
      throw InputError("--settle " + std::to_string(settle_) + " is out of range; expected 0 to " +
                       std::to_string(static_cast<int>(kMaxSettleSeconds)) + " simulated seconds");
    }
    auto scene = model_.empty() ? sim::SceneModel::LoadDefault() : sim::SceneModel::Load(model_);
    sim::SceneState state(*scene);
    if (settle_ > 0) state.StepFor(settle_);
    auto renderer = render::Renderer::Create(*scene, options_);
    const render::Channels channels{true, !depth_.empty(), !labels_.empty()};
    const render::Frame frame = renderer->Render(state, channels);
    render::WriteRgb(out_, frame.rgb);
    std::cout << "wrote " << out_ << " (" << options_.width << "x" << options_.height << " RGB)\n";
    if (channels.depth) {
      render::WriteDepthMillimetres(depth_, frame.depth, frame.camera.zfar);
      std::cout << "wrote " << depth_ << " (16-bit depth, mm)\n";
    }
    if (channels.labels) {
      render::WriteLabels(labels_, frame.labels);
      std::cout << "wrote " << labels_
                << " (16-bit labels: 0 background, 1 table, 2 robot, 10+i object i)\n";
    }
    return 0;
  }

 private:
  std::string out_, depth_, labels_, model_;
  render::RenderOptions options_;
  double settle_ = 0.0;
};

}  // namespace

std::unique_ptr<Command> MakeRenderCommand() { return std::make_unique<RenderCommand>(); }

}  // namespace kecra::cli
