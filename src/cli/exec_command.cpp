// `kecra exec SCENARIO POSES.json`: runs a pose list in physics on a scenario and prints the goal's
// verdicts; optionally records the scene camera to a video (or a PNG sequence without a codec).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/harness/cell.hpp"
#include "kecra/motion/executor.hpp"
#include "kecra/render/video.hpp"
#include "kecra/scenario/predicates.hpp"
#include "kecra/scenario/scenario.hpp"

namespace kecra::cli {
namespace {

namespace fs = std::filesystem;

class ExecCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("exec", "Run a pose list in physics on a scenario and judge its goal");
    cmd->add_option("scenario", scenario_, "Scenario file, or a name under scenarios/ (e.g. handover)")->required();
    cmd->add_option("poses", poses_, "JSON pose list: [[x, y, z, roll, pitch, yaw, arm, gripper], ...]")->required();
    cmd->add_option("--seed", seed_, "Layout seed (randomised scenarios); default: the scenario's seed 0")->capture_default_str();
    cmd->add_option("--video", video_, "Record the scene camera to this .mp4 (PNG frames if no codec)");
    cmd->add_option("--fps", fps_, "Video frame rate")->capture_default_str();
    return cmd;
  }

  int Run() override {
    const fs::path path = scenario::FindScenario(scenario_);
    scenario::LoadedScenario loaded = scenario::LoadScenarioWithModel(path);
    const sim::SceneModel& scene = *loaded.model;
    const scenario::Scenario& s = loaded.scenario;

    const motion::PoseListParse parse = motion::ParsePoseList(ReadInputFile(poses_, "pose file"));
    if (!parse.ok()) {
      std::string message = "pose file '" + poses_ + "' is malformed:";
      for (const auto& issue : parse.issues) message += " " + issue.Text() + ";";
      throw InputError(message);
    }

    sim::SceneState state(scene);
    scenario::ApplyLayout(scenario::SampleLayout(s, scene, seed_), scene, state);
    state.StepFor(0.3);  // let the cubes settle

    motion::ExecutorOptions options;
    std::unique_ptr<render::Renderer> renderer;
    std::unique_ptr<render::VideoRecorder> recorder;
    if (!video_.empty()) {
      renderer = render::Renderer::Create(scene, {s.width, s.height});
      recorder = std::make_unique<render::VideoRecorder>(*renderer, video_, fps_);
      options.frame_interval = 1.0 / fps_;
      options.on_frame = [&recorder](const sim::SceneState& st) { recorder->Record(st); };
    }
    motion::Executor executor(scene, options);
    const motion::ExecutionReport report = executor.Execute(state, parse.poses, harness::SlipsOf(s, scene));
    std::cout << "scenario " << s.name << " (" << path.string() << "), layout seed " << seed_ << "\n" << report.Summary();
    if (report.status == motion::ExecutionStatus::kRejected) {
      std::cerr << "kecra: the pose list was rejected before anything moved (see the issues above)\n";
      return 2;
    }
    state.StepFor(0.5);
    const scenario::GoalResult goal = scenario::EvaluateGoal(s.goal, scene, state);
    std::cout << "goal:\n";
    for (std::size_t i = 0; i < goal.results.size(); ++i) {
      std::cout << "  [" << (goal.results[i].holds ? "ok" : "FAIL") << "] " << s.goal[i].Describe() << ": "
                << goal.results[i].reason << "\n";
    }
    std::cout << "verdict: " << (goal.all_hold && report.ok() ? "goal met" : "goal not met") << " (wall "
              << report.wall_seconds << " s, simulated " << report.sim_seconds << " s)\n";
    if (recorder) {
      recorder->Close();
      std::cout << "video: " << recorder->count() << " frames (" << recorder->codec() << ") to " << recorder->destination().string() << "\n";
    }
    return goal.all_hold && report.ok() ? 0 : 1;
  }

 private:
  std::string scenario_, poses_, video_;
  std::uint64_t seed_ = 0;
  double fps_ = 30.0;
};

}  // namespace

std::unique_ptr<Command> MakeExecCommand() { return std::make_unique<ExecCommand>(); }

}  // namespace kecra::cli
