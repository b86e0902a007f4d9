// Faults through a whole suite: `kecra run` of a small suite with `--llm openai` against the
// loopback fault server (the reference planner behind seeded 5xx, 429 with Retry-After, stalls past
// the timeout, cut-off and garbage answers, dropped connections, and outages that fail a call for
// good). Every trial ends with a closed status, the suite finishes, the results database records
// each fault of each call (compared kind by kind with the server's own log), `--resume` alone
// re-runs nothing, `--resume --retry-errors` against the healed server re-runs exactly the trials
// that ended in a transient LLM error and leaves every other row as it was, and the marker API key
// the server echoes into its answers appears in no file the runs and their report wrote (the
// database with its WAL, the log, videos and images, the report and its media) and in no output.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "kecra/runner/results_db.hpp"
#include "run_command.hpp"

namespace kecra::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kMarkerKey = "sk-kecra-marker-7f3a9c2e41d8b6";

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The fault server as a child process, stopped (SIGTERM) when this goes.
class FaultServer {
 public:
  FaultServer(const fs::path& dir, const std::string& name, int port, double fault_rate, double outage_rate) {
    port_file_ = dir / (name + ".port");
    log_ = dir / (name + ".jsonl");
    fs::remove(port_file_);
    pid_ = fork();
    if (pid_ == 0) {
      const std::string port_text = std::to_string(port), faults = std::to_string(fault_rate), outages = std::to_string(outage_rate);
      execl(KECRA_FAULT_SERVER, KECRA_FAULT_SERVER, "--port", port_text.c_str(), "--port-file", port_file_.c_str(), "--log", log_.c_str(),
            "--seed", "20261217", "--fault-rate", faults.c_str(), "--outage-rate", outages.c_str(), "--stall-s", "2.5", nullptr);
      _exit(127);
    }
    for (int i = 0; i < 200 && !fs::exists(port_file_); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream(port_file_) >> port_;
  }
  ~FaultServer() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  int port() const { return port_; }
  // The requests it logged.
  std::vector<json> Requests() const {
    std::vector<json> out;
    std::istringstream lines(ReadAll(log_));
    for (std::string line; std::getline(lines, line);) out.push_back(json::parse(line));
    return out;
  }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  fs::path port_file_, log_;
};

// The fault kind the client records for each kind the server injects.
std::string ClientKindOf(const std::string& injected) {
  static const std::map<std::string, std::string> kinds = {{"http_500", "server"},   {"http_503", "server"},
                                                           {"http_429", "rate_limited"}, {"stall", "timeout"},
                                                           {"truncated", "unreachable"}, {"drop", "unreachable"},
                                                           {"garbage", "malformed_response"}};
  return kinds.at(injected);
}

std::map<std::string, int> InjectedChatFaults(const std::vector<json>& requests) {
  std::map<std::string, int> out;
  for (const json& r : requests) {
    if (r["path"].get<std::string>().find("chat/completions") == std::string::npos || r["fault"] == "none") continue;
    ++out[ClientKindOf(r["fault"])];
  }
  return out;
}

std::map<std::string, int> RecordedFaults(const std::vector<runner::StoredTrial>& trials) {
  std::map<std::string, int> out;
  for (const runner::StoredTrial& t : trials) {
    if (!t.result.episode) continue;
    for (const agent::LlmCall& call : t.result.episode->llm_calls) {
      for (const llm::LlmFault& fault : call.faults) ++out[llm::LlmErrorKindName(fault.kind)];
    }
  }
  return out;
}

std::string Label(const runner::StoredTrial& t) { return t.stream_key + " t" + std::to_string(t.result.trial_index); }

std::map<std::string, runner::StoredTrial> ByLabel(const fs::path& db) {
  auto results = runner::ResultsDb::Open(db, sqlite::Access::kReadOnly);
  std::map<std::string, runner::StoredTrial> out;
  for (runner::StoredTrial& t : results->Trials()) out.emplace(Label(t), std::move(t));
  return out;
}

void WriteSuite(const fs::path& path, int port) {
  std::ofstream(path) << "suite: faults\n"
                         "description: the fault-injection test's suite\n"
                         "seed: 2025\n"
                         "categories:\n  single_arm: 2\n  cross_arm: 1\n  long_horizon: 1\n"
                         "modes: [kecra, no-kg, prompt-only]\n"
                         "llm:\n  backend: openai\n  model: fault-test-model\n  embedding_model: fault-test-embedder\n"
                         "  base_url: http://127.0.0.1:"
                      << port
                      << "/v1\n  timeout_s: 1.5\n"
                         "perception: rendered\nmemory:\n  scope: fresh\ndemonstrations: demonstrations/table1.json\nvideo: failures\n";
}

TEST(FaultSuiteTest, FaultsAreRecordedPerCallAndRetryErrorsRerunsOnlyTransientFailures) {
  const fs::path dir = fs::path(KECRA_TEST_BINARY_DIR) / "fault_suite";
  const fs::path run_dir = dir / "run";  // everything kecra writes, and nothing else
  fs::remove_all(dir);
  fs::create_directories(run_dir);
  setenv("OPENAI_API_KEY", kMarkerKey, 1);
  unsetenv("OPENAI_BASE_URL");
  const fs::path suite = dir / "faults.yaml";
  const fs::path db = run_dir / "faults.db";
  std::string outputs;

  int port = 0;
  std::map<std::string, runner::StoredTrial> before;
  std::set<std::string> transient;  // trials that ended in a transient LLM error
  {
    FaultServer server(dir, "faulty", 0, 0.45, 0.04);
    ASSERT_GT(server.port(), 0) << "the fault server did not start";
    port = server.port();
    WriteSuite(suite, port);
    const CommandResult r = RunKecra("run " + suite.string() + " --jobs 2 --quiet --out " + db.string());
    outputs += r.output;
    ASSERT_EQ(r.status, 0) << r.output;

    auto results = runner::ResultsDb::Open(db, sqlite::Access::kReadOnly);
    ASSERT_EQ(results->Runs().size(), 1u);
    EXPECT_EQ(results->Runs()[0].status, "finished");
    const std::vector<runner::StoredTrial> trials = results->Trials();
    ASSERT_EQ(trials.size(), 12u);
    std::map<std::string, int> statuses;
    for (const runner::StoredTrial& t : trials) {
      ++statuses[harness::TrialStatusName(t.result.status)];
      EXPECT_NE(t.result.status, harness::TrialStatus::kCrash) << Label(t) << ": " << t.result.detail;
      ASSERT_TRUE(t.result.episode) << Label(t);
      if (t.result.status == harness::TrialStatus::kLlmError) {
        ASSERT_TRUE(t.result.episode->llm_error) << Label(t) << ": an LLM error without its kind";
        if (llm::IsTransient(*t.result.episode->llm_error)) transient.insert(Label(t));
      }
    }
    const std::vector<json> requests = server.Requests();
    for (const json& request : requests) EXPECT_TRUE(request["authorized"].get<bool>()) << request.dump();
    const std::map<std::string, int> injected = InjectedChatFaults(requests);
    EXPECT_EQ(RecordedFaults(trials), injected) << "every injected fault of a chat call is recorded with its kind";
    EXPECT_GE(injected.size(), 4u) << "the seed should give most kinds of faults";
    EXPECT_FALSE(transient.empty()) << "the seed should give an outage that ends a trial";
    std::string summary;
    for (const auto& [status, count] : statuses) summary += status + " " + std::to_string(count) + ", ";
    for (const auto& [kind, count] : injected) summary += kind + " " + std::to_string(count) + ", ";
    std::cout << "fault-injected run: " << summary << requests.size() << " requests, " << transient.size()
              << " trials ended in a transient LLM error\n";
    before = ByLabel(db);
  }

  FaultServer healed(dir, "healed", port, 0.0, 0.0);
  ASSERT_EQ(healed.port(), port) << "the healed server must listen where the suite says";
  {  // --resume alone keeps every stored trial, failed ones included
    const CommandResult r = RunKecra("run " + suite.string() + " --jobs 2 --quiet --resume --out " + db.string());
    outputs += r.output;
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(healed.Requests().empty());
    EXPECT_EQ(ByLabel(db).size(), before.size());
  }
  const CommandResult r = RunKecra("run " + suite.string() + " --jobs 2 --quiet --resume --retry-errors --out " + db.string());
  outputs += r.output;
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(transient.size()) + " of them again after a transient LLM error"), std::string::npos) << r.output;
  EXPECT_FALSE(healed.Requests().empty());
  const std::map<std::string, runner::StoredTrial> after = ByLabel(db);
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [label, trial] : after) {
    const runner::StoredTrial& old = before.at(label);
    if (transient.count(label)) {
      EXPECT_GT(trial.run_id, old.run_id) << label << " was not run again";
      EXPECT_NE(trial.result.status, harness::TrialStatus::kLlmError) << label << ": " << trial.result.detail;
    } else {
      EXPECT_EQ(trial.run_id, old.run_id) << label << " was run again";
      EXPECT_EQ(runner::ComparableRecord(trial.result), runner::ComparableRecord(old.result)) << label;
    }
  }

  // The report of the run (every failed trial in full, with its dialogue and calls) too.
  const CommandResult report = RunKecra("report " + db.string() + " --failures 100 -o " + (run_dir / "report.html").string());
  outputs += report.output;
  EXPECT_EQ(report.status, 0) << report.output;
  EXPECT_TRUE(fs::exists(run_dir / "report.html"));

  // The key went to the server in every request and came back in its answers; it is in nothing kecra wrote.
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(run_dir)) {
    if (!entry.is_regular_file()) continue;
    ++files;
    EXPECT_EQ(ReadAll(entry.path()).find(kMarkerKey), std::string::npos) << entry.path() << " holds the API key";
  }
  EXPECT_GE(files, 2);  // the database and its log at least
  EXPECT_EQ(outputs.find(kMarkerKey), std::string::npos) << "the output shows the API key";
}

}  // namespace
}  // namespace kecra::testing
