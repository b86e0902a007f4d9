#include "kecra/cli/app.hpp"

#include <mujoco/mujoco.h>

#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "kecra/core/build_info.hpp"
#include "kecra/core/error.hpp"
#include "kecra/render/renderer.hpp"

namespace kecra::cli {
namespace {

std::string command_line;

std::string VersionText() {
  return std::string("kecra ") + build_info::kVersion + " (" + build_info::kGitRevision + ", " +
         build_info::kBuildType + ", GL " + render::GlBackendName() + ")\nMuJoCo " +
         mj_versionString();
}

}  // namespace

const std::string& CommandLine() { return command_line; }

int RunApp(int argc, char** argv) {
  command_line.clear();
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  CLI::App app{"kecra: benchmark harness for the Knowledge-Enhanced Cobot Reasoning Assistant"};
  app.set_version_flag("--version", VersionText());
  app.require_subcommand(1);
  std::vector<std::pair<std::unique_ptr<Command>, CLI::App*>> commands;
  for (auto make : {MakeRenderCommand, MakeExecCommand, MakeChatCommand, MakeTrialCommand, MakeLlmCommand, MakeKgCommand, MakePerceiveCommand,
                    MakeRunCommand, MakeShardsCommand, MakeMergeCommand, MakeTableCommand, MakeCompareCommand, MakeTrialsCommand, MakeDemosCommand,
                    MakeReportCommand, MakeServeCommand}) {
    std::unique_ptr<Command> command = make();
    CLI::App* node = command->Register(app);
    commands.emplace_back(std::move(command), node);
  }

  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const auto& [command, node] : commands) {
      known = known || node->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + node->get_name();
    }
    if (!known) {
      std::cerr << "kecra: unknown command '" << argv[1] << "'; commands: " << names << " (run 'kecra --help')\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "kecra: " << e.what() << " (run 'kecra --help')\n";
    return kExitBadInput;
  }
  try {
    for (auto& [command, node] : commands) {
      if (node->parsed()) return command->Run();
    }
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "kecra: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const RenderError& e) {
    std::cerr << "kecra: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "kecra: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace kecra::cli
