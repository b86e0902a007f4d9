// `kecra serve [SCENARIO]`: the operator console and the results browser in a browser
// (docs/console.md). Parses the options, opens the session, prints where to point the browser,
// and serves until Ctrl-C or SIGTERM (the step in progress finishes and is checkpointed first; a
// second signal ends the process at once).
#include <pthread.h>
#include <signal.h>

#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "kecra/core/error.hpp"
#include "kecra/scenario/scenario.hpp"
#include "kecra/server/console.hpp"
#include "kecra/server/http_server.hpp"
#include "kecra/server/results_browser.hpp"
#include "session_options.hpp"

namespace kecra::cli {
namespace {

class ServeCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("serve", "The operator console and results browser in a web browser");
    options_.images = "kecra_console_images";
    options_.memory = "file";  // the console's episodes build one graph over time, as kecra chat's do
    options_.kg_file = "kecra_kg.db";
    // (set before the shared options are added, so that --help shows these defaults)
    AddSessionOptions(*cmd, options_);
    cmd->add_option("--port", serve_.port, "Port to listen on (0: any free port)")->capture_default_str();
    cmd->add_option("--bind", serve_.bind, "Address to listen on; any but loopback needs a token")->capture_default_str();
    cmd->add_option("--token", serve_.token, "Token every request must carry (made and printed when binding elsewhere)");
    cmd->add_option("--results", results_, "Results database for the results browser (/results)");
    return cmd;
  }

  int Run() override {
    // The signals are taken by one thread (below); every thread made from here on blocks them.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    sigaddset(&signals, SIGUSR1);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);

    if (serve_.token.empty() && !server::IsLoopback(serve_.bind)) serve_.token = server::NewToken();
    std::unique_ptr<server::ResultsBrowser> results;
    if (!results_.empty()) results = std::make_unique<server::ResultsBrowser>(results_);
    scenario::LoadedScenario loaded = scenario::LoadScenarioWithModel(scenario::FindScenario(options_.scenario));
    Session session = OpenSession(options_, std::move(loaded.model));
    server::ConsoleOptions console_options;
    console_options.scenario = options_.scenario;
    console_options.layout_seed = options_.layout_seed;
    console_options.cell = session.cell;
    console_options.cell.image_dir.clear();  // the console renders checkpoint images itself
    console_options.image_dir = options_.images;
    console_options.model = session.bench->chat().model_description();
    server::Console console(*session.bench, console_options);
    server::HttpServer http(console, results.get(), serve_);

    std::thread watcher([&http, signals] {
      int signal = 0;
      sigwait(&signals, &signal);
      if (signal == SIGUSR1) return;  // the server stopped by itself
      std::cerr << "kecra serve: stopping (a step in progress is finished first; signal again to stop at once)\n";
      http.Stop();
      sigset_t again;  // a second Ctrl-C or SIGTERM now takes its default action
      sigemptyset(&again);
      sigaddset(&again, SIGINT);
      sigaddset(&again, SIGTERM);
      pthread_sigmask(SIG_UNBLOCK, &again, nullptr);
      sigset_t wake;
      sigemptyset(&wake);
      sigaddset(&wake, SIGUSR1);
      sigwait(&wake, &signal);
    });

    const std::string where = "http://" + (serve_.bind == "0.0.0.0" ? std::string("127.0.0.1") : serve_.bind) + ":" +
                              std::to_string(http.port()) + "/";
    std::cout << "kecra serve: listening on " << where << " (scenario " << console.Info()["scenario"].get<std::string>()
              << ", " << console_options.model << ", threads in " << options_.checkpoints << ")\n";
    if (!serve_.token.empty()) std::cout << "kecra serve: token " << serve_.token << " (open " << where << "?token=" << serve_.token << ")\n";
    if (results) std::cout << "kecra serve: results of " << results_ << " at " << where << "results\n";
    std::cout << std::flush;
    const bool served = http.Run();
    pthread_kill(watcher.native_handle(), SIGUSR1);
    watcher.join();
    if (!served) throw Error("kecra serve: listening on " + where + " failed");
    std::cout << "kecra serve: stopped\n";
    return 0;
  }

 private:
  SessionOptions options_;
  server::ServeOptions serve_;
  std::string results_;
};

}  // namespace

std::unique_ptr<Command> MakeServeCommand() { return std::make_unique<ServeCommand>(); }

}  // namespace kecra::cli
