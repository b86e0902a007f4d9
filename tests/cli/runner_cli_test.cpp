// `kecra run` and the results commands as a user runs them: the smoke suite gives the same trial
// rows run twice, with one worker or two, killed with SIGKILL at three random moments and
// resumed, stopped with Ctrl-C and resumed, and run as two shards merged; Table 1 in each format
// from a small fixed results database matches its expected file; bad input is one line and exit 2.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "kecra/harness/demonstrations.hpp"
#include "kecra/runner/results_db.hpp"
#include "run_command.hpp"

namespace kecra::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path Scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("kecra_runner_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// Removes the scratch folder when the test program ends.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(Scratch()); }
};
[[maybe_unused]] ::testing::Environment* const scratch_cleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

// Every trial row of a results database, as "stream|index" -> the record without timings.
std::map<std::string, json> Rows(const fs::path& db_path) {
  auto db = runner::ResultsDb::Open(db_path, sqlite::Access::kReadOnly);
  std::map<std::string, json> rows;
  for (const runner::StoredTrial& t : db->Trials()) {
    rows[t.stream_key + "|" + std::to_string(t.result.trial_index)] = runner::ComparableRecord(t.result);
  }
  return rows;
}

// The trials a results database holds now (0 while it is being created).
std::size_t StoredTrials(const fs::path& db) {
  try {
    return fs::exists(db) ? Rows(db).size() : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

// Starts `kecra run smoke --out DB ...` as a child process (output to a log file).
pid_t StartRun(const fs::path& db, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {KECRA_BINARY, "run", "smoke", "--out", db.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const pid_t pid = fork();
  if (pid == 0) {
    const int log = ::open((db.string() + ".log").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    setpgid(0, 0);  // its own process group, as a shell gives a job
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Waits for `pid` for at most `seconds`; its exit status, or -1 (then it is killed).
int WaitFor(pid_t pid, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

// The uninterrupted smoke run every other run is compared with: made once per build of the
// binary and shared by the test processes (ctest runs each test in its own), under a lock.
const fs::path& Reference() {
  static const fs::path db = [] {
    const fs::path dir = fs::path(KECRA_TEST_BINARY_DIR) / "runner_cli_reference";
    fs::create_directories(dir);
    const fs::path p = dir / "smoke.db";
    const int lock = ::open((dir / "lock").c_str(), O_RDWR | O_CREAT, 0644);
    flock(lock, LOCK_EX);
    bool fresh = fs::exists(p) && fs::last_write_time(p) > fs::last_write_time(KECRA_BINARY);
    if (fresh) {
      auto results = runner::ResultsDb::Open(p, sqlite::Access::kReadOnly);
      const auto runs = results->Runs();
      fresh = runs.size() == 1 && runs[0].status == "finished";
    }
    if (!fresh) {
      for (const char* suffix : {"", "-wal", "-shm", ".log"}) fs::remove(p.string() + suffix);
      const CommandResult r = RunKecra("run smoke --jobs 2 --out " + p.string());
      EXPECT_EQ(r.status, 0) << r.output;
    }
    flock(lock, LOCK_UN);
    ::close(lock);
    return p;
  }();
  return db;
}

TEST(RunnerCliTest, SmokeRunPrintsTable1AndTwoRunsGiveTheSameRows) {
  const CommandResult r = RunKecra("run smoke --jobs 2 --quiet --out " + (Scratch() / "again.db").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("## Table 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the offline reference planner, not a language model"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| KECRA (full) |"), std::string::npos) << r.output;
  const auto reference = Rows(Reference());
  EXPECT_EQ(reference.size(), 18u);
  // Prompt-only trials are shown the shipped demonstrations (never their own family's: runner_test).
  for (const auto& [key, record] : reference) {
    if (record.at("mode") != "prompt-only") continue;
    const std::string prompt = record.at("episode").at("llm_calls").at(0).at("messages").at(1).at("content");
    EXPECT_EQ(prompt.rfind("## Demonstrations\nDemonstration 1\n", 0), 0u) << key << "\n" << prompt.substr(0, 300);
  }
  EXPECT_EQ(Rows(Scratch() / "again.db"), reference);
}

TEST(RunnerCliTest, OneWorkerGivesTheSameRowsAsTwo) {
  const CommandResult r = RunKecra("run smoke --jobs 1 --quiet --out " + (Scratch() / "one_job.db").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Rows(Scratch() / "one_job.db"), Rows(Reference()));
}

TEST(RunnerCliTest, KilledThreeTimesAndResumedGivesTheSameRows) {
  const fs::path db = Scratch() / "killed.db";
  std::mt19937_64 random(20261217);
  std::uniform_real_distribution<double> moment(0.3, 4.0);  // the smoke run takes about 10 s on 2 cores
  std::vector<std::size_t> rows_after_kill;
  for (int kill_number = 0; kill_number < 3; ++kill_number) {
    const pid_t pid = StartRun(db, kill_number == 0 ? std::vector<std::string>{"--jobs", "2"} : std::vector<std::string>{"--jobs", "2", "--resume"});
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(random)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the workers follow their parent
    rows_after_kill.push_back(StoredTrials(db));
  }
  const CommandResult r = RunKecra("run smoke --jobs 2 --resume --quiet --out " + db.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Rows(db), Rows(Reference()));
  for (std::size_t i = 1; i < rows_after_kill.size(); ++i) EXPECT_GE(rows_after_kill[i], rows_after_kill[i - 1]);
  // Every run is recorded; the killed ones never ended.
  auto results = runner::ResultsDb::Open(db, sqlite::Access::kReadOnly);
  const auto runs = results->Runs();
  ASSERT_GE(runs.size(), 2u);
  EXPECT_EQ(runs.back().status, "finished");
  EXPECT_EQ(runs.front().status, "running");
}

TEST(RunnerCliTest, CtrlCStopsAfterTheTrialsInFlightAndResumes) {
  const fs::path db = Scratch() / "interrupted.db";
  const pid_t pid = StartRun(db, {"--jobs", "2"});
  // Once the first trial is stored (however loaded the machine is), Ctrl-C.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && StoredTrials(db) == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(-pid, SIGINT);  // the whole process group, as a terminal's Ctrl-C
  const int status = WaitFor(pid, 30.0);
  std::ifstream log(db.string() + ".log");
  const std::string output((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_EQ(status, 130) << output;
  EXPECT_NE(output.find("--resume"), std::string::npos) << output;
  const std::size_t stored = Rows(db).size();
  EXPECT_GT(stored, 0u);
  EXPECT_LT(stored, 18u);
  {
    auto results = runner::ResultsDb::Open(db, sqlite::Access::kReadOnly);
    EXPECT_EQ(results->Runs().back().status, "interrupted");
  }
  const CommandResult resumed = RunKecra("run smoke --resume --quiet --out " + db.string());
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("were already there"), std::string::npos) << resumed.output;
  EXPECT_EQ(Rows(db), Rows(Reference()));
}

// The worker processes of the run `pid` (its children).
std::vector<pid_t> Workers(pid_t pid) {
  std::ifstream children("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> out;
  for (pid_t child; children >> child;) out.push_back(child);
  return out;
}

TEST(RunnerCliTest, AWorkerThatDiesLeavesACrashRowAndTheSuiteGoesOn) {
  const fs::path db = Scratch() / "worker_killed.db";
  // With a cache, so that the crash row's model is seen to be named as the others' (without it).
  const pid_t pid = StartRun(db, {"--jobs", "2", "--llm-cache", (Scratch() / "worker_killed.cache").string()});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && StoredTrials(db) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the worker's next trial
  const std::vector<pid_t> workers = Workers(pid);
  ASSERT_FALSE(workers.empty());
  kill(workers.front(), SIGKILL);
  ASSERT_EQ(WaitFor(pid, 120.0), 0);
  const auto rows = Rows(db);
  EXPECT_EQ(rows.size(), 18u);
  int crashes = 0;
  for (const auto& [key, record] : rows) {
    if (record.at("status") != "crash") continue;
    ++crashes;
    EXPECT_NE(record.at("detail").get<std::string>().find("died of signal 9"), std::string::npos) << record.at("detail");
  }
  for (const auto& [key, record] : rows) EXPECT_EQ(record.at("model"), rows.begin()->second.at("model")) << key;
  EXPECT_LE(crashes, 1);  // the trial in flight (none when it died between two trials)
  std::ifstream log(db.string() + ".log");
  const std::string output((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(output.find("worker processes that died: 1"), std::string::npos) << output;
  auto results = runner::ResultsDb::Open(db, sqlite::Access::kReadOnly);
  EXPECT_EQ(results->Runs().back().status, "finished");
}

TEST(RunnerCliTest, TwoShardsMergedEqualTheUnshardedRun) {
  const fs::path a = Scratch() / "shard1.db", b = Scratch() / "shard2.db", merged = Scratch() / "merged.db";
  for (const auto& [shard, db] : {std::pair{"1/2", a}, std::pair{"2/2", b}}) {
    const CommandResult r = RunKecra(std::string("run smoke --quiet --jobs 1 --shard ") + shard + " --out " + db.string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  EXPECT_LT(Rows(a).size(), 18u);
  EXPECT_GT(Rows(a).size(), 0u);
  const CommandResult r = RunKecra("merge " + a.string() + " " + b.string() + " -o " + merged.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("18 trials, 0 duplicate"), std::string::npos) << r.output;
  EXPECT_EQ(Rows(merged), Rows(Reference()));
  const CommandResult same_table = RunKecra("table " + merged.string() + " --format csv");
  const CommandResult reference_table = RunKecra("table " + Reference().string() + " --format csv");
  ASSERT_EQ(same_table.status, 0) << same_table.output;
  const auto without_source = [](std::string csv) {  // the last column names the file
    std::string out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  EXPECT_EQ(without_source(same_table.output), without_source(reference_table.output));
  // The same rows as a user compares them: `kecra trials --records`, one JSON line per trial.
  const CommandResult records = RunKecra("trials --records " + merged.string());
  ASSERT_EQ(records.status, 0) << records.output;
  EXPECT_EQ(std::count(records.output.begin(), records.output.end(), '\n'), 18) << records.output;
  EXPECT_EQ(records.output, RunKecra("trials --records " + Reference().string()).output);
  EXPECT_EQ(json::parse(records.output.substr(0, records.output.find('\n'))).at("record").count("wall_s"), 0u);
  const CommandResult again = RunKecra("merge " + a.string() + " -o " + merged.string());
  EXPECT_EQ(again.status, 2) << again.output;
  // One shard alone lacks the other's trials: said, and with --complete refused.
  const fs::path half = Scratch() / "half.db";
  const CommandResult partial = RunKecra("merge " + a.string() + " -o " + half.string());
  ASSERT_EQ(partial.status, 0) << partial.output;
  EXPECT_NE(partial.output.find("not complete: no input holds shard 2/2"), std::string::npos) << partial.output;
  const CommandResult refused = RunKecra("merge --complete " + a.string() + " -o " + (Scratch() / "refused.db").string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("the suite is not complete: no input holds shard 2/2"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(Scratch() / "refused.db"));
  const CommandResult whole = RunKecra("merge --complete " + a.string() + " " + b.string() + " -o " + (Scratch() / "whole.db").string());
  EXPECT_EQ(whole.status, 0) << whole.output;
  EXPECT_EQ(whole.output.find("not complete"), std::string::npos) << whole.output;
}

TEST(RunnerCliTest, ShardsShowsTheDivisionAndAShardKeepsItsOwnCache) {
  const CommandResult plan = RunKecra("shards smoke 3");
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_NE(plan.output.find("9 streams, 18 trials"), std::string::npos) << plan.output;
  int trials = 0, lines = 0;
  std::istringstream in(plan.output);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("shard ", 0) != 0) continue;
    ++lines;
    trials += std::stoi(line.substr(line.find("streams, ") + 9));
  }
  EXPECT_EQ(lines, 3) << plan.output;
  EXPECT_EQ(trials, 18) << plan.output;
  // Each shard's cache is its own file, given at run time; the suite is the same suite.
  const fs::path db = Scratch() / "cached_shard.db", cache = Scratch() / "shard3.cache";
  const CommandResult run = RunKecra("run smoke --quiet --jobs 1 --shard 3/3 --llm-cache " + cache.string() + " --out " + db.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const CommandResult stats = RunKecra("llm cache stats --cache " + cache.string());
  ASSERT_EQ(stats.status, 0) << stats.output;
  EXPECT_EQ(stats.output.find(": 0 entries"), std::string::npos) << stats.output;
  const CommandResult merged = RunKecra("llm cache merge " + cache.string() + " -o " + (Scratch() / "all.cache").string());
  ASSERT_EQ(merged.status, 0) << merged.output;
  EXPECT_NE(merged.output.find(" added, 0 already there"), std::string::npos) << merged.output;
  const CommandResult resumed = RunKecra("run smoke --quiet --shard 3/3 --resume --out " + db.string());  // no cache now: the same suite
  EXPECT_EQ(resumed.status, 0) << resumed.output;
}

TEST(RunnerCliTest, VideosOfFailuresAreH264BesideTheDatabase) {
  const fs::path suite = Scratch() / "one_failure.yaml";
  std::ofstream(suite) << "suite: one_failure\nseed: 2025\ncategories:\n  long_horizon: 1\n  single_arm: 1\nmodes: [prompt-only]\n"
                          "demonstrations: demonstrations/table1.json\nvideo: failures\n";
  const fs::path db = Scratch() / "videos.db";
  const CommandResult r = RunKecra("run " + suite.string() + " --quiet --out " + db.string());
  ASSERT_EQ(r.status, 0) << r.output;
  auto results = runner::ResultsDb::Open(db, sqlite::Access::kReadOnly);
  int failures = 0;
  for (const runner::StoredTrial& t : results->Trials()) {
    if (t.result.status == harness::TrialStatus::kSuccess) {
      EXPECT_EQ(t.video, "") << t.result.label;
      continue;
    }
    ++failures;
    ASSERT_FALSE(t.video.empty()) << t.result.label;
    const fs::path video = Scratch() / t.video;
    ASSERT_TRUE(fs::is_regular_file(video)) << video;
    FILE* pipe = popen(("ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=codec_name,pix_fmt,nb_read_frames -of csv=p=0 '" +
                        video.string() + "'").c_str(),
                       "r");
    ASSERT_NE(pipe, nullptr);
    char line[256] = {0};
    const std::string info = fgets(line, sizeof(line), pipe) ? line : "";
    pclose(pipe);
    EXPECT_EQ(info.rfind("h264,yuv420p,", 0), 0u) << info;  // what browsers play
    EXPECT_GT(std::atoi(info.substr(info.rfind(',') + 1).c_str()), 30) << info;
  }
  EXPECT_GE(failures, 1);
  for (const auto& entry : fs::directory_iterator(Scratch() / "videos_videos")) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  }
}

// A results database of fixed records (no run of the planner): what the expected tables are made from.
fs::path FixedDatabase() {
  const fs::path dir = Scratch() / "fixed";
  fs::create_directories(dir);
  const fs::path path = dir / "fixed.db";
  if (fs::exists(path)) return path;
  auto db = runner::ResultsDb::Open(path);
  runner::RunRecord run;
  run.suite_name = "fixed";
  run.suite_hash = "0123456789abcdef";
  run.suite = {{"suite", "fixed"}, {"seed", 2025}};
  run.shard = "1/1";
  run.context.host = "testhost";
  run.context.revision = "fixedrev";
  run.context.build = "Release";
  run.started_at = "2026-12-17T00:00:00Z";
  run.status = "finished";
  const std::int64_t id = db->CopyRun(run);
  const std::map<std::string, std::vector<int>> steps = {  // negative: the trial failed with that many steps
      {"single_arm|kecra", {4, 4, 6, 4, -20}}, {"single_arm|no-kg", {4, 6, 6, -8}},  {"single_arm|prompt-only", {1, 1, -1, 1}},
      {"cross_arm|kecra", {4, 6, 4}},          {"cross_arm|no-kg", {6, -20, 8}},     {"cross_arm|prompt-only", {-1, -1, 1}},
      {"long_horizon|kecra", {6, 8, -12}},     {"long_horizon|no-kg", {8, -20, -14}}, {"long_horizon|prompt-only", {-1, -1}}};
  for (const auto& [cell, values] : steps) {
    const std::string category = cell.substr(0, cell.find('|')), mode = cell.substr(cell.find('|') + 1);
    for (std::size_t i = 0; i < values.size(); ++i) {
      harness::TrialResult r;
      r.label = category + "/family/v0/t" + std::to_string(i);
      r.scenario = "family";
      r.category = category;
      r.trial_index = static_cast<int>(i);
      r.mode = mode;
      r.model = "reference planner (reference-planner-v1, seed 1)";
      r.steps = std::abs(values[i]);
      r.status = values[i] > 0 ? harness::TrialStatus::kSuccess : (r.steps >= 20 ? harness::TrialStatus::kStepCap : harness::TrialStatus::kGoalNotMet);
      db->WriteTrial(id, "|" + cell + "|reference-planner-v1", "", r, "");
    }
  }
  return path;
}

TEST(RunnerCliTest, TableFormatsMatchTheirExpectedFiles) {
  FixedDatabase();
  const fs::path data = fs::path(KECRA_SOURCE_DIR) / "tests" / "runner" / "data";
  for (const auto& [format, file] : {std::pair{"md", "fixed_table1.md"}, std::pair{"csv", "fixed_table1.csv"}, std::pair{"latex", "fixed_table1.tex"}}) {
    const CommandResult r = RunKecra(std::string("table fixed.db --format ") + format, "/dev/null", (Scratch() / "fixed").string());
    ASSERT_EQ(r.status, 0) << r.output;
    if (std::getenv("KECRA_UPDATE_EXPECTED")) {
      std::ofstream(data / file) << r.output;
      continue;
    }
    std::ifstream in(data / file);
    const std::string expected((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(r.output, expected) << file;
  }
}

TEST(RunnerCliTest, TrialsAndDemonstrationsComeFromTheDatabase) {
  const CommandResult listed = RunKecra("trials " + Reference().string() + " --mode kecra");
  ASSERT_EQ(listed.status, 0) << listed.output;
  EXPECT_NE(listed.output.find("6 trials\n"), std::string::npos) << listed.output;
  EXPECT_NE(listed.output.find("single_arm kecra t0"), std::string::npos) << listed.output;
  const CommandResult compared = RunKecra("compare " + Reference().string() + " " + FixedDatabase().string());
  ASSERT_EQ(compared.status, 0) << compared.output;
  EXPECT_NE(compared.output.find("Leaderboard"), std::string::npos) << compared.output;  // two models
  EXPECT_EQ(RunKecra("compare " + Reference().string()).status, 2);
  const fs::path demos = Scratch() / "demos.json";
  const CommandResult extracted = RunKecra("demos extract " + Reference().string() + " -o " + demos.string());
  ASSERT_EQ(extracted.status, 0) << extracted.output;
  const harness::DemonstrationSet set = harness::LoadDemonstrations(demos);
  EXPECT_GT(set.items.size(), 0u);
  EXPECT_EQ(set.provenance.at("suite"), "smoke");
  std::set<std::string> families;
  for (const auto& d : set.items) EXPECT_TRUE(families.insert(d.family).second) << d.family;
}

TEST(RunnerCliTest, BadInputIsOneLineAndExitStatus2) {
  const std::string out = (Scratch() / "bad.db").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run no_such_suite --out " + out, "suite 'no_such_suite' not found"},
      {"run smoke --shard 3/2 --out " + out, "shard 3/2 is out of range"},
      {"run smoke --shard two --out " + out, "--shard 'two' is not K/N"},
      {"run smoke --shard 10/10 --out " + out, "10 shards for 9 streams"},
      {"shards smoke 10", "10 shards for 9 streams"},
      {"shards no_such_suite 2", "suite 'no_such_suite' not found"},
      {"shards smoke 0", "shard count 0 is out of range"},
      {"merge --complete " + Reference().string() + " -o " + Reference().string(), "exists"},
      {"run smoke --video sometimes --out " + out, "unknown --video 'sometimes'"},
      {"run smoke --out " + Reference().string(), "pass --resume to continue it"},
      {"run table1 --resume --out " + Reference().string(), "holds a run of another suite"},
      {"run smoke --out /no/such/folder/x.db", "no folder /no/such/folder"},
      {"table " + (Scratch() / "missing.db").string(), "does not exist"},
      {"table " + Reference().string() + " --format html", "unknown --format 'html'"},
      {"trials " + Reference().string() + " --status lost", "unknown --status 'lost'"},
      {"merge " + Reference().string() + " -o " + Reference().string(), "exists"},
  };
  for (const auto& [arguments, message] : cases) {
    const CommandResult r = RunKecra(arguments);
    EXPECT_EQ(r.status, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << arguments << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << arguments << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace kecra::testing
