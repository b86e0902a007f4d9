// `kecra chat [SCENARIO]`: a person talks to the assistant at the terminal. They type the
// instruction, see the proposed sub-tasks and the executed result (a rendered image is written
// at each checkpoint), and answer approve, a correction, "rewind N", "history" or "quit". When
// the episode ends, the scenario's goal is judged on the physics state.
#include <ctime>
#include <iostream>

#include "commands.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/text.hpp"
#include "kecra/harness/trial.hpp"
#include "kecra/operators/terminal_operator.hpp"
#include "session_options.hpp"

namespace kecra::cli {
namespace {

class ChatCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("chat", "Talk to the assistant at the terminal (you are the operator)");
    options_.images = "kecra_chat_images";
    options_.memory = "file";  // a person's sessions build one graph over time
    options_.kg_file = "kecra_kg.db";
    // (set before the shared options are added, so that --help shows these defaults)
    AddSessionOptions(*cmd, options_);
    cmd->add_option("--instruction", instruction_, "The instruction (default: asked at the prompt)");
    cmd->add_option("--thread", thread_, "Thread id in the checkpoint database (default: chat-<time>)");
    cmd->add_option("--resume", resume_, "Resume this thread from its last checkpoint instead of starting one")
        ->each([this](const std::string&) { resume_given_ = true; });
    return cmd;
  }

  int Run() override {
    if (resume_given_ && resume_.empty()) throw InputError("--resume needs the id of a thread in the checkpoint database");
    scenario::LoadedScenario loaded = scenario::LoadScenarioWithModel(scenario::FindScenario(options_.scenario));
    Session session = OpenSession(options_, std::move(loaded.model));
    auto& bench = session.bench;
    harness::Cell cell(*bench, loaded.scenario, options_.layout_seed, session.cell);
    operators::TerminalOperator op(std::cin, std::cout, &bench->checkpoints());
    std::cout << "kecra chat: scenario " << loaded.scenario.name << ", mode " << options_.mode << ", "
              << bench->chat().Describe() << "\nObjects on the table: " << Join(cell.objects())
              << "\nImages of each checkpoint go to " << options_.images << "/\n";
    agent::EpisodeResult episode;
    try {
      if (!resume_.empty()) {
        episode = cell.agent().ResumeThread(resume_, op);
      } else {
        if (thread_.empty()) thread_ = "chat-" + std::to_string(std::time(nullptr));
        for (;;) {  // ask again until the instruction names something on the table
          if (instruction_.empty()) {
            std::cout << "instruction> " << std::flush;
            if (!std::getline(std::cin, instruction_)) throw operators::OperatorQuit("no instruction given");
          }
          try {
            episode = cell.agent().RunEpisode(thread_, instruction_, op);
            break;
          } catch (const InputError& e) {
            std::cout << "note: " << e.what() << "\n";
            instruction_.clear();
          }
        }
      }
    } catch (const operators::OperatorQuit& quit) {
      std::cout << "\n" << quit.what() << " (kecra chat --resume THREAD --checkpoints " << options_.checkpoints << ")\n";
      return 0;
    }
    const harness::Judgement judged = harness::JudgeEpisode(cell, episode);
    std::cout << "\nepisode " << episode.thread_id << ": " << harness::TrialStatusName(judged.status) << " after "
              << episode.steps << " steps, " << episode.fixes << " pose fixes, " << episode.llm_calls << " LLM calls ("
              << agent::EpisodeStatusName(episode.status) << ")\n"
              << judged.detail << "\n";
    return judged.status == harness::TrialStatus::kSuccess ? 0 : 1;
  }

 private:
  SessionOptions options_;
  std::string instruction_, thread_, resume_;
  bool resume_given_ = false;
};

}  // namespace

std::unique_ptr<Command> MakeChatCommand() { return std::make_unique<ChatCommand>(); }

}  // namespace kecra::cli
