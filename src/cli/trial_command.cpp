// `kecra trial CATEGORY|FAMILY --index N --mode M`: one trial of the Table 1 benchmark with the
// scripted operator; prints the dialogue, the status, the steps and the fix count.
#include <iostream>

#include "commands.hpp"
#include "kecra/core/stable_hash.hpp"
#include "kecra/operators/scripted_operator.hpp"
#include "kecra/scenario/table1.hpp"
#include "session.hpp"
#include "video.hpp"

namespace kecra::cli {
namespace {

// Prints every review and answer as a dialogue, then forwards to the operator it wraps.
class Transcript final : public agent::Operator {
 public:
  Transcript(agent::Operator& inner, std::ostream& out) : inner_(inner), out_(out) {}
  agent::OperatorAnswer ReviewTasks(const agent::TaskReview& review) override {
    out_ << "assistant: proposed sub-tasks (round " << review.round << "):\n" << agent::DescribeTaskList(review.tasks);
    return Print(inner_.ReviewTasks(review));
  }
  agent::OperatorAnswer ReviewPoses(const agent::PoseReview& review) override {
    out_ << "assistant: executed " << review.poses.size() << " poses (round " << review.round << ")\n";
    if (review.execution) {
      for (const auto& event : review.execution->events) out_ << "  world: " << event.text << "\n";
    }
    return Print(inner_.ReviewPoses(review));
  }
  std::string Describe() const override { return inner_.Describe(); }

 private:
  agent::OperatorAnswer Print(agent::OperatorAnswer answer) {
    out_ << "operator: " << (answer.approved ? "approve" : answer.correction) << "\n";
    return answer;
  }
  agent::Operator& inner_;
  std::ostream& out_;
};

class TrialCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("trial", "Run one benchmark trial with the scripted operator");
    AddSessionOptions(*cmd, options_);
    options_.scenario = "single_arm";
    options_.checkpoints = ":memory:";
    cmd->add_option("--index", index_, "Trial index: selects family, variant and layout")->capture_default_str();
    cmd->add_option("--suite-seed", suite_seed_, "Seed of the suite (layouts, operator words)")->capture_default_str();
    cmd->add_option("--video", video_, "Record the executions to this .mp4 (PNG frames if no codec)");
    return cmd;
  }

  int Run() override {
    // A category (name or folder) picks family, variant and layout from the index; a family file
    // uses its own variants.
    const auto category = scenario::ParseCategory(options_.scenario);
    fs::path dir = category ? scenario::CategoryDir(*category) : fs::path(options_.scenario);
    if (!fs::is_directory(dir)) dir.clear();
    auto model = sim::SceneModel::LoadDefault();
    std::vector<scenario::Scenario> families;
    if (!dir.empty()) {
      families = scenario::LoadCategory(dir, *model);
    } else {
      families.push_back(scenario::LoadScenario(ResolveScenario(options_.scenario), *model));
    }
    const scenario::TrialSpec spec = scenario::SelectTrial(families, index_, suite_seed_);
    std::unique_ptr<Recorder> recorder;
    motion::ExecutorOptions executor;
    executor.on_frame = [&recorder](const sim::SceneState& state) {
      if (recorder) recorder->Record(state);
    };
    const scenario::Scenario chosen = *spec.scenario;
    auto session = OpenSession(options_, scenario::LoadedScenario{std::move(model), chosen}, spec.layout_seed, executor);
    const scenario::Scenario& s = session->loaded.scenario;
    if (!video_.empty()) recorder = std::make_unique<Recorder>(*session->loaded.model, video_, s.width, s.height, 30.0);

    operators::ScriptedOperator scripted(*session->loaded.model, s, SeedFor(suite_seed_, spec.label));
    scripted.SetWorld(session->world.get());
    Transcript op(scripted, std::cout);
    std::cout << "trial " << spec.label << " (" << s.path.string() << "), mode " << options_.mode << ", "
              << session->chat->Describe() << ", operator " << op.Describe() << "\n"
              << "operator: " << spec.instruction << "\n";
    const agent::EpisodeResult result = session->agent->RunEpisode(spec.label, spec.instruction, op);
    std::cout << "status: " << agent::EpisodeStatusName(result.status) << "\nsteps: " << result.steps
              << "\nfixes: " << result.fixes << "\nllm calls: " << result.llm_calls << "\ndetail: " << result.detail << "\n";
    if (recorder) std::cout << "video: " << recorder->count() << " frames to " << recorder->destination() << "\n";
    return result.status == agent::EpisodeStatus::kSuccess ? 0 : 1;
  }

 private:
  SessionOptions options_;
  int index_ = 0;
  std::uint64_t suite_seed_ = 2025;
  std::string video_;
};

}  // namespace

std::unique_ptr<Command> MakeTrialCommand() { return std::make_unique<TrialCommand>(); }

}  // namespace kecra::cli
