// `kecra trial CATEGORY|FAMILY --index N --mode M`: one trial of the Table 1 benchmark with the
// scripted operator, run by the trial harness; prints the dialogue, the goal's verdicts, the
// status, the steps and the fix count.
#include <iostream>

#include "commands.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/stable_hash.hpp"
#include "kecra/core/text.hpp"
#include "kecra/core/units.hpp"
#include "kecra/harness/demonstrations.hpp"
#include "kecra/harness/trial.hpp"
#include "kecra/render/video.hpp"
#include "kecra/scenario/table1.hpp"
#include "session_options.hpp"

namespace kecra::cli {
namespace {

namespace fs = std::filesystem;

void PrintTurn(const harness::DialogueTurn& turn) {
  std::cout << (turn.speaker == "world" ? "  " : "") << turn.speaker << ": " << turn.text << "\n";
}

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
    CLI::Option* resume = cmd->add_flag(
        "--resume", resume_, "If the checkpoint database holds this trial's thread, continue it from its last checkpoint");
    cmd->add_flag("--restart", restart_, "If the checkpoint database holds this trial's thread, run the trial again on a new thread (label#2, ...)")
        ->excludes(resume);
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
      families.push_back(scenario::LoadScenario(scenario::FindScenario(options_.scenario), *model));
    }
    harness::TrialRequest request;
    request.spec = scenario::SelectTrial(families, index_, suite_seed_);
    request.operator_seed = SeedFor(suite_seed_, request.spec.label);
    request.existing = resume_ ? harness::ExistingThread::kResume
                               : (restart_ ? harness::ExistingThread::kRestart : harness::ExistingThread::kRefuse);
    request.on_turn = PrintTurn;
    Session session = OpenSession(options_, std::move(model));
    auto& bench = session.bench;
    try {
      harness::TrialThread(bench->checkpoints(), request);
    } catch (const InputError& e) {  // an earlier run of this trial is in the checkpoint database
      throw InputError(std::string(e.what()) + "; pass --resume to continue it, or --restart to run the trial again on a new thread");
    }
    const scenario::Scenario& s = *request.spec.scenario;
    harness::CellOptions& cell = session.cell;
    if (cell.mode == agent::AgentMode::kPromptOnly && fs::is_regular_file(harness::DefaultDemonstrationsPath()) && s.category) {
      // As in the Table 1 suite: demonstrations of the same category, never of the trial's own family.
      cell.demonstrations = harness::DemonstrationsFor(harness::LoadDemonstrations(harness::DefaultDemonstrationsPath()),
                                                       scenario::CategoryName(*s.category), s.name);
    }
    std::unique_ptr<render::VideoRecorder> recorder;
    if (!video_.empty()) {
      recorder = std::make_unique<render::VideoRecorder>(bench->RendererFor(s.width, s.height), video_, 30.0);
      recorder->SetCaption(request.spec.label + " " + options_.mode);
      cell.executor.on_frame = [&recorder](const sim::SceneState& state) { recorder->Record(state); };
    }
    std::cout << "trial " << request.spec.label << " (" << s.path.string() << "), mode " << options_.mode << ", "
              << bench->chat().Describe() << "\n";
    const harness::TrialResult r = harness::RunTrial(*bench, request, cell);
    std::cout << "scripted operator: " << r.operator_description << "\n";
    if (r.thread_id != r.label) std::cout << "thread: " << r.thread_id << "\n";
    std::cout << "perception: " << r.perception.true_positives << " of " << r.perception.objects.size()
              << " objects located, " << r.perception.false_positives << " false detections, mean error "
              << Cm(r.perception.mean_position_error_m) << " cm";
    std::vector<std::string> missed;
    for (const auto& object : r.perception.objects) {
      if (!object.correct) missed.push_back(object.query + (object.detected ? " (misplaced)" : " (not found)"));
    }
    std::cout << (missed.empty() ? "" : "; wrong: " + Join(missed)) << "\n";
    std::cout << "goal:\n";
    for (const auto& verdict : r.verdicts) {
      std::cout << "  [" << (verdict.holds ? "ok" : "FAIL") << "] " << verdict.predicate << ": " << verdict.reason << "\n";
    }
    std::cout << "status: " << harness::TrialStatusName(r.status) << "\nsteps: " << r.steps << "\nfixes: " << r.fixes
              << "\nllm calls: " << r.llm_calls << " (" << r.prompt_tokens << " prompt + " << r.completion_tokens
              << " completion tokens)\ndetail: " << r.detail << "\n";
;
    for (const auto& retrieval : r.retrievals) {
      std::cout << "retrieval at " << NameOf(agent::kRetrievalPointNames, retrieval.point) << ": " << retrieval.hits.size() << " hits";
      for (const auto& hit : retrieval.hits) std::cout << "; " << Fixed(hit.similarity, 2) << " \"" << hit.text << "\"";
      std::cout << "\n";
    }
    if (recorder) {
      recorder->Hold(1.5, r.label + " " + r.mode + ": " + harness::TrialStatusName(r.status));
      recorder->Close();
      std::cout << "video: " << recorder->count() << " frames (" << recorder->codec() << ") to " << recorder->destination().string() << "\n";
    }
    return r.status == harness::TrialStatus::kSuccess ? 0 : 1;
  }

 private:
  SessionOptions options_;
  int index_ = 0;
  std::uint64_t suite_seed_ = 2025;
  std::string video_;
  bool resume_ = false;
  bool restart_ = false;
};

}  // namespace

std::unique_ptr<Command> MakeTrialCommand() { return std::make_unique<TrialCommand>(); }

}  // namespace kecra::cli
