// The subcommands of `kecra` (private to the command line component).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace kecra::cli {

// A subcommand: registers its options on the app, then runs once they are parsed.
class Command {
 public:
  virtual ~Command() = default;
  // Adds the subcommand and its options to `app`; returns the subcommand's CLI11 node.
  virtual CLI::App* Register(CLI::App& app) = 0;
  // Runs with the parsed options; returns an exit status. Throws kecra errors on failure.
  virtual int Run() = 0;
};

std::unique_ptr<Command> MakeRenderCommand();
std::unique_ptr<Command> MakeExecCommand();
std::unique_ptr<Command> MakeChatCommand();
std::unique_ptr<Command> MakeTrialCommand();
std::unique_ptr<Command> MakePerceiveCommand();
std::unique_ptr<Command> MakeLlmCommand();
std::unique_ptr<Command> MakeKgCommand();
std::unique_ptr<Command> MakeRunCommand();
std::unique_ptr<Command> MakeShardsCommand();
std::unique_ptr<Command> MakeMergeCommand();
std::unique_ptr<Command> MakeTableCommand();
std::unique_ptr<Command> MakeCompareCommand();
std::unique_ptr<Command> MakeTrialsCommand();
std::unique_ptr<Command> MakeDemosCommand();
std::unique_ptr<Command> MakeReportCommand();
std::unique_ptr<Command> MakeServeCommand();

// The command line kecra was started with (its words joined by spaces), for records.
const std::string& CommandLine();

}  // namespace kecra::cli
