// `kecra perceive`: render a tabletop layout, run perception for named objects, print the
// environment description and the metrics against ground truth, optionally write an overlay.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "kecra/cli/app.hpp"
#include "kecra/core/error.hpp"
#include "kecra/perception/description.hpp"
#include "kecra/perception/layout.hpp"
#include "kecra/perception/metrics.hpp"
#include "kecra/perception/overlay.hpp"
#include "kecra/perception/pipeline.hpp"
#include "kecra/render/image_io.hpp"
#include "kecra/render/renderer.hpp"
#include "kecra/scenario/scenario.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::cli {
namespace {

class PerceiveCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand(
        "perceive", "Render a layout, find the named objects and print the environment description");
    cmd->add_option("scenario", scenario_, "Scenario file or name (its layout, objects and camera size)");
    query_option_ = cmd->add_option("--query,-q", query_, "Objects to find, comma separated (default: the four cubes, "
                                                         "or the scenario's objects)");
    size_options_[0] = cmd->add_option("--width", options_.width, "Image width, px")->capture_default_str();
    size_options_[1] = cmd->add_option("--height", options_.height, "Image height, px")->capture_default_str();
    cmd->add_option("--seed", seed_, "Layout seed: the scenario's seeded layout, or without a scenario a random "
                                     "layout of the four cubes (default: the default layout)");
    cmd->add_option("--place", places_, "Put an object on the table: NAME=x,y (world m); repeatable");
    cmd->add_option("--overlay", overlay_, "Write an overlay image with masks, labels and scores (.png)");
    cmd->add_flag("--oracle", oracle_, "Describe the ground truth instead of perceiving (ablations)");
    return cmd;
  }

  int Run() override {
    std::unique_ptr<sim::SceneModel> scene;
    std::unique_ptr<sim::SceneState> state_owner;
    if (!scenario_.empty()) {
      scenario::LoadedScenario loaded = scenario::LoadScenarioWithModel(scenario::FindScenario(scenario_));
      scene = std::move(loaded.model);
      state_owner = std::make_unique<sim::SceneState>(*scene);
      const auto layout = scenario::SampleLayout(loaded.scenario, *scene, seed_ >= 0 ? static_cast<std::uint64_t>(seed_) : 0);
      scenario::ApplyLayout(layout, *scene, *state_owner);
      if (!size_options_[0]->count()) options_.width = loaded.scenario.width;
      if (!size_options_[1]->count()) options_.height = loaded.scenario.height;
      if (!query_option_->count()) {
        query_.clear();
        for (const auto& placement : layout) {
          query_ += (query_.empty() ? "" : ", ") + scene->objects()[*scene->FindObject(placement.object)].display_name;
        }
      }
    } else {
      scene = sim::SceneModel::LoadDefault();
      state_owner = std::make_unique<sim::SceneState>(*scene);
      if (seed_ >= 0) {
        perception::ApplyPlacements(*state_owner, perception::RandomCubeLayout(*scene, static_cast<std::uint64_t>(seed_)));
      }
    }
    sim::SceneState& state = *state_owner;
    options_.Validate();
    const std::vector<std::string> queries = perception::ParseQueryList(query_);
    std::vector<perception::Placement> extra;
    for (const std::string& text : places_) extra.push_back(perception::ParsePlacement(*scene, text));
    perception::ApplyPlacements(state, extra);

    auto renderer = render::Renderer::Create(*scene, options_);
    const render::Frame frame = renderer->Render(state, render::Channels::All());
    perception::PerceptionResult result;
    if (oracle_) {
      result = perception::PerceiveOracle(state, queries);
    } else {
      result = perception::Perceiver::CreateDefault()->Perceive(frame, queries);
    }
    std::cout << perception::DescribeEnvironment(*scene, result);
    for (const std::string& message : result.messages) std::cout << "note: " << message << "\n";
    std::cout << perception::FormatMetrics(perception::EvaluatePerception(state, result, frame.labels));
    if (!oracle_) {
      std::printf("Timings: segmentation %.2f ms, localisation %.2f ms, recognition %.2f ms (%d candidates)\n",
                  result.timings.segmentation_ms, result.timings.localisation_ms, result.timings.recognition_ms,
                  static_cast<int>(result.segmentation.candidates.size()));
    }
    if (!overlay_.empty()) {
      render::WriteRgb(overlay_, perception::DrawOverlay(frame, result));
      std::cout << "wrote " << overlay_ << "\n";
    }
    bool any_understood = false;
    for (const auto& match : result.matches) any_understood = any_understood || match.understood;
    if (queries.empty() || (!oracle_ && !any_understood)) return kExitBadInput;
    return kExitOk;
  }

 private:
  std::string scenario_, overlay_;
  CLI::Option* query_option_ = nullptr;
  CLI::Option* size_options_[2] = {nullptr, nullptr};
  std::string query_ = "red cube, blue cube, green cube, purple cube";
  std::vector<std::string> places_;
  long long seed_ = -1;
  render::RenderOptions options_;
  bool oracle_ = false;
};

}  // namespace

std::unique_ptr<Command> MakePerceiveCommand() { return std::make_unique<PerceiveCommand>(); }

}  // namespace kecra::cli
