// `kecra chat [SCENARIO]`: a person talks to the assistant at the terminal. They type the
// instruction, see the proposed sub-tasks and the executed result (a rendered image is written
// at each checkpoint), and answer approve, a correction, "rewind N", "history" or "quit".
#include <iostream>

#include "commands.hpp"
#include "kecra/core/error.hpp"
#include "kecra/agent/terminal_operator.hpp"
#include "session.hpp"

namespace kecra::cli {
namespace {

class ChatCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("chat", "Talk to the assistant at the terminal (you are the operator)");
    AddSessionOptions(*cmd, options_);
    options_.images = "kecra_chat_images";
    cmd->add_option("--instruction", instruction_, "The instruction (default: asked at the prompt)");
    cmd->add_option("--thread", thread_, "Thread id in the checkpoint database (default: chat-<time>)");
    cmd->add_option("--resume", resume_, "Resume this thread from its last checkpoint instead of starting one");
    return cmd;
  }

  int Run() override {
    auto session = OpenSession(options_);
    agent::TerminalOperator op(std::cin, std::cout, session->checkpoints.get());
    std::cout << "kecra chat: scenario " << session->loaded.scenario.name << ", mode " << options_.mode << ", "
              << session->chat->Describe() << "\nObjects on the table: ";
    for (std::size_t i = 0; i < session->objects.size(); ++i) std::cout << (i ? ", " : "") << session->objects[i];
    std::cout << "\nImages of each checkpoint go to " << options_.images << "/\n";
    agent::EpisodeResult result;
    try {
      if (!resume_.empty()) {
        result = session->agent->ResumeThread(resume_, op);
      } else {
        if (thread_.empty()) thread_ = "chat-" + std::to_string(std::time(nullptr));
        for (;;) {  // ask again until the instruction names something on the table
          if (instruction_.empty()) {
            std::cout << "instruction> " << std::flush;
            if (!std::getline(std::cin, instruction_)) throw agent::OperatorQuit("no instruction given");
          }
          try {
            result = session->agent->RunEpisode(thread_, instruction_, op);
            break;
          } catch (const InputError& e) {
            std::cout << "note: " << e.what() << "\n";
            instruction_.clear();
          }
        }
      }
    } catch (const agent::OperatorQuit& quit) {
      std::cout << "\n" << quit.what() << " (kecra chat --resume THREAD --checkpoints " << options_.checkpoints << ")\n";
      return 0;
    }
    std::cout << "\nepisode " << result.thread_id << ": " << agent::EpisodeStatusName(result.status) << " after "
              << result.steps << " steps, " << result.fixes << " pose fixes, " << result.llm_calls << " LLM calls\n"
              << result.detail << "\n";
    return result.status == agent::EpisodeStatus::kSuccess ? 0 : 1;
  }

 private:
  SessionOptions options_;
  std::string instruction_, thread_, resume_;
};

}  // namespace

std::unique_ptr<Command> MakeChatCommand() { return std::make_unique<ChatCommand>(); }

}  // namespace kecra::cli
