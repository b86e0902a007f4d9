// The runner's parts below the command line: suites loaded strictly (line-numbered errors),
// streams and shards, the results database (round trip, one row per trial, refusals), merging,
// comparable records, and the prompt-only demonstrations (never the trial's own family).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "kecra/core/error.hpp"
#include "kecra/harness/demonstrations.hpp"
#include "kecra/runner/results_db.hpp"
#include "kecra/runner/suite.hpp"

namespace kecra::runner {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("kecra_runner_test_" + std::to_string(::getpid()) + "_" +
                                                 ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path File(const std::string& name, const std::string& text = "") const {
    const fs::path p = path_ / name;
    if (!text.empty()) std::ofstream(p) << text;
    return p;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

constexpr const char* kMinimal =
    "suite: tiny\n"
    "seed: 3\n"
    "categories:\n"
    "  single_arm: 2\n"
    "modes: [kecra]\n";

// The message of the InputError that loading `text` gives ("" when it loads).
std::string LoadError(const TempDir& dir, const std::string& text) {
  try {
    LoadSuite(dir.File("suite.yaml", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SuiteTest, Table1SuiteIsThePapersDesign) {
  const Suite suite = LoadSuite(FindSuite("table1"));
  EXPECT_EQ(suite.name, "table1");
  ASSERT_EQ(suite.categories.size(), 3u);
  for (const CategoryTrials& c : suite.categories) EXPECT_EQ(c.trials, 100);
  ASSERT_EQ(suite.variants.size(), 1u);
  EXPECT_EQ(suite.variants[0].modes.size(), 3u);
  EXPECT_TRUE(fs::is_regular_file(suite.variants[0].demonstrations));
  const std::vector<StreamSpec> streams = StreamsOf(suite);
  ASSERT_EQ(streams.size(), 9u);
  std::set<std::string> keys;
  for (const StreamSpec& s : streams) keys.insert(s.key);
  EXPECT_EQ(keys.size(), 9u);
  EXPECT_EQ(streams[0].key, "|single_arm|kecra|reference-planner-v1");
}

TEST(SuiteTest, EveryShippedSuiteLoads) {
  for (const char* name : {"table1", "smoke", "ablations", "demonstrations"}) {
    EXPECT_NO_THROW(LoadSuite(FindSuite(name))) << name;
  }
  const Suite ablations = LoadSuite(FindSuite("ablations"));
  ASSERT_EQ(ablations.variants.size(), 5u);
  EXPECT_TRUE(ablations.variants[1].oracle_perception);
  EXPECT_EQ(ablations.variants[2].memory.retrieval.k, 1);
  EXPECT_DOUBLE_EQ(ablations.variants[3].memory.retrieval.floor, 0.6);
  EXPECT_EQ(StreamsOf(ablations).size(), 10u);
}

TEST(SuiteTest, DefaultsAreFilledIn) {
  const TempDir dir;
  const Suite suite = LoadSuite(dir.File("suite.yaml", kMinimal));
  EXPECT_EQ(suite.seed, 3u);
  EXPECT_EQ(suite.variants.at(0).llm.backend, "reference");
  EXPECT_EQ(suite.variants[0].memory.retrieval.k, 5);
  EXPECT_EQ(suite.video, VideoPolicy::kNone);
  EXPECT_TRUE(suite.variants[0].demonstrations.empty());
  EXPECT_EQ(ResolvedSuite(suite)["variants"][0]["llm"]["model"], "reference-planner-v1");
}

TEST(SuiteTest, TheModelsTransportIsRecordedButNotPartOfTheSuitesIdentity) {
  Suite suite = LoadSuite(FindSuite("ablations"));
  for (SuiteVariant& v : suite.variants) v.llm.backend = "openai";
  const std::string hash = SuiteHash(suite);
  OverrideLlmTransport(suite, {"http://gpu-node:8000/v1", "cache/shard-2.db"});
  for (const SuiteVariant& v : suite.variants) {
    EXPECT_EQ(v.llm.base_url, "http://gpu-node:8000/v1");
    EXPECT_EQ(v.llm.cache_path, "cache/shard-2.db");
  }
  suite.variants[0].llm.timeout_s = 30;
  suite.variants[0].llm.cache_mode = llm::CacheMode::kReplay;
  EXPECT_EQ(SuiteHash(suite), hash);
  EXPECT_EQ(ResolvedSuite(suite)["variants"][1]["llm"]["cache"], "cache/shard-2.db");  // recorded all the same
  OverrideLlmTransport(suite, {});  // empty fields change nothing
  EXPECT_EQ(suite.variants[1].llm.base_url, "http://gpu-node:8000/v1");
  // What the model is, and how it is asked, is the suite's identity.
  Suite other_model = suite;
  other_model.variants[0].llm.model = "llama-3-70b";
  EXPECT_NE(SuiteHash(other_model), hash);
  Suite other_seed = suite;
  other_seed.variants[2].llm.seed = 7;
  EXPECT_NE(SuiteHash(other_seed), hash);
}

TEST(SuiteTest, ErrorsNameTheLineAndWhatWasExpected) {
  const TempDir dir;
  const std::string file = dir.File("suite.yaml").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {std::string(kMinimal) + "colour: red\n", ":6:1: unknown key 'colour' in the suite; expected one of suite,"},
      {"suite: tiny\ncategories:\n  single_arm: 2\nmodes: [kecra, full]\n", ":4:16: unknown mode 'full'; expected kecra, no-kg or prompt-only"},
      {"suite: tiny\ncategories:\n  single_arm: 0\n", ":3:15: categories.single_arm is 0, out of range; expected an integer in [1, 100000]"},
      {"suite: tiny\ncategories:\n  two_arm: 2\n", ":3:3: unknown category 'two_arm'"},
      {std::string(kMinimal) + "memory:\n  scope: file\n", ":7:10: memory.scope is 'file': a suite's streams run in parallel"},
      {std::string(kMinimal) + "memory:\n  scope: frozen\n", "memory.scope is frozen without a graph file"},
      {std::string(kMinimal) + "llm:\n  backend: gpt\n", ":7:12: llm.backend is 'gpt'; expected reference or openai"},
      {std::string(kMinimal) + "perception: lidar\n", ":6:13: perception is 'lidar'; expected rendered or oracle"},
      {std::string(kMinimal) + "demonstrations: nowhere.json\n", "demonstrations file 'nowhere.json' does not exist"},
      {std::string(kMinimal) + "variants:\n  - name: a\n  - name: a\n", ":8:11: variant 'a' twice"},
      {std::string(kMinimal) + "---\nsuite: second\n", ":6:1: a second YAML document in the suite file; expected one document per file"},
      {"suite: [tiny\n", "YAML syntax error"},
      {"- a list\n", ":1:1: the suite file is a list, not YAML keys; expected a map with keys suite, seed, categories"},
      {"seed: 1\ncategories: {single_arm: 1}\n", "missing required key 'suite' in the suite"},
      {std::string(kMinimal) + "video: some\n", ":6:8: video is 'some'; expected none, failures or all"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = LoadError(dir, text);
    EXPECT_NE(message.find(file), std::string::npos) << text << "\n -> " << message;
    EXPECT_NE(message.find(expected), std::string::npos) << text << "\n -> " << message;
  }
  EXPECT_EQ(LoadError(dir, kMinimal), "");
  EXPECT_THROW(FindSuite("no_such_suite"), InputError);
}

TEST(ShardTest, ShardsPartitionTheStreamsByCost) {
  const std::vector<StreamSpec> streams = StreamsOf(LoadSuite(FindSuite("table1")));
  for (int count = 1; count <= 4; ++count) {
    std::map<std::string, int> seen;
    std::vector<double> loads;
    for (int shard = 1; shard <= count; ++shard) {
      double load = 0;
      for (const StreamSpec& s : ShardOf(streams, shard, count)) {
        ++seen[s.key];
        load += s.expected_cost;
      }
      loads.push_back(load);
    }
    EXPECT_EQ(seen.size(), streams.size()) << count << " shards";
    for (const auto& [key, times] : seen) EXPECT_EQ(times, 1) << key;
    double heaviest_stream = 0;
    for (const StreamSpec& s : streams) heaviest_stream = std::max(heaviest_stream, s.expected_cost);
    EXPECT_LE(*std::max_element(loads.begin(), loads.end()) - *std::min_element(loads.begin(), loads.end()), heaviest_stream + 1e-9);
  }
  // The measured order of costs: long-horizon over cross-arm over single-arm, prompt-only (one
  // execution, no review rounds) the cheapest of each category.
  std::map<std::string, double> per_trial;
  for (const StreamSpec& s : streams) per_trial[scenario::CategoryName(s.category) + std::string(" ") + agent::AgentModeName(s.mode)] = s.expected_cost / s.trials;
  EXPECT_GT(per_trial.at("long_horizon kecra"), 2 * per_trial.at("single_arm kecra"));
  EXPECT_GT(per_trial.at("cross_arm kecra"), per_trial.at("single_arm kecra"));
  EXPECT_GT(per_trial.at("long_horizon kecra"), per_trial.at("cross_arm kecra"));
  for (const char* category : {"single_arm", "cross_arm", "long_horizon"}) {
    EXPECT_LT(per_trial.at(category + std::string(" prompt-only")), per_trial.at(category + std::string(" kecra"))) << category;
  }
  EXPECT_THROW(ShardOf(streams, 0, 2), InputError);
  EXPECT_THROW(ShardOf(streams, 3, 2), InputError);
  try {
    ShardOf(streams, 1, 10);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("10 shards for 9 streams"), std::string::npos) << e.what();
  }
}

// A fixed trial record.
harness::TrialResult Trial(int index, harness::TrialStatus status, int steps) {
  harness::TrialResult r;
  r.label = "single_arm/sa_01/v0/t" + std::to_string(index);
  r.thread_id = r.label;
  r.scenario = "sa_01";
  r.category = "single_arm";
  r.trial_index = index;
  r.instruction = "put the red cube on the blue cube";
  r.mode = "kecra";
  r.model = "reference planner (fixed)";
  r.status = status;
  r.steps = steps;
  r.detail = "red cube 0.4 cm from the blue cube's top centre";
  r.timings.total_s = 1.0 + index;
  r.verdicts.push_back({"red cube on top of blue cube", status == harness::TrialStatus::kSuccess, "measured"});
  return r;
}

RunRecord FixedRun(const std::string& suite_hash) {
  RunRecord run;
  run.suite_name = "tiny";
  run.suite_hash = suite_hash;
  run.suite = {{"suite", "tiny"}, {"seed", 3}};
  run.shard = "1/1";
  run.context.host = "host";
  run.context.revision = "abc1234";
  run.context.build = "Release";
  run.started_at = "2026-12-17T00:00:00Z";
  run.status = "finished";
  return run;
}

TEST(ResultsDbTest, TrialsRoundTripOnceEach) {
  const TempDir dir;
  auto db = ResultsDb::Open(dir.File("r.db"));
  const std::int64_t run = db->CopyRun(FixedRun("h"));
  harness::TrialResult first = Trial(0, harness::TrialStatus::kSuccess, 4);
  agent::AgentState episode;
  episode.instruction = first.instruction;
  episode.visits.push_back({"plan_tasks", 1, "1 task"});
  agent::LlmCall call;
  call.node = "plan_tasks";
  call.answer = "{}";
  call.prompt_tokens = 10;
  call.latency_s = 0.25;
  episode.llm_calls.push_back(call);
  first.episode = episode;
  first.retrievals.push_back({agent::RetrievalPoint::kPlanTasks, "put the red cube", "Example 1", {{"episode/1", "text", 0.9}}});
  EXPECT_TRUE(db->WriteTrial(run, "|single_arm|kecra|m", "", first, ""));
  EXPECT_FALSE(db->WriteTrial(run, "|single_arm|kecra|m", "", Trial(0, harness::TrialStatus::kCrash, 0), ""));
  EXPECT_TRUE(db->WriteTrial(run, "|single_arm|kecra|m", "", Trial(1, harness::TrialStatus::kGoalNotMet, 6), "videos/t1.mp4"));
  EXPECT_EQ(db->TrialCount(), 2);
  EXPECT_EQ(db->DoneTrials("|single_arm|kecra|m"), (std::set<int>{0, 1}));
  const std::vector<StoredTrial> trials = db->Trials();
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(nlohmann::json(trials[0].result), nlohmann::json(first));
  EXPECT_EQ(trials[1].video, "videos/t1.mp4");
  TrialFilter failures;
  failures.status = "goal_not_met";
  EXPECT_EQ(db->Trials(failures).size(), 1u);
  const std::vector<TrialSummary> summaries = db->Summaries();
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[1].status, "goal_not_met");
  EXPECT_EQ(summaries[1].steps, 6);
  // The episode's record is in its own tables too.
  sqlite::Database raw(dir.path() / "r.db", "test");
  sqlite::Statement calls(raw, "SELECT node, prompt_tokens, latency_s FROM llm_calls");
  ASSERT_TRUE(calls.Step());
  EXPECT_EQ(calls.Text(0), "plan_tasks");
  EXPECT_EQ(calls.Int(1), 10);
  sqlite::Statement hits(raw, "SELECT hit_count, best_similarity FROM retrievals");
  ASSERT_TRUE(hits.Step());
  EXPECT_EQ(hits.Int(0), 1);
  EXPECT_DOUBLE_EQ(hits.Double(1), 0.9);
}

TEST(ResultsDbTest, FaultsPerCallAreStoredAndVersionOneFilesStillRead) {
  const TempDir dir;
  const fs::path path = dir.path() / "r.db";
  harness::TrialResult failed = Trial(0, harness::TrialStatus::kLlmError, 1);
  agent::AgentState episode;
  agent::LlmCall call;
  call.node = "plan_tasks";
  call.attempts = 4;
  call.faults = {{1, llm::LlmErrorKind::kServer, 503, "HTTP 503: overloaded", 0.5},
                 {2, llm::LlmErrorKind::kTimeout, 0, "Operation timed out", 1.0},
                 {3, llm::LlmErrorKind::kRateLimited, 429, "HTTP 429: slow down", 1.0},
                 {4, llm::LlmErrorKind::kServer, 503, "HTTP 503: overloaded", 0.0}};
  call.error = llm::LlmErrorKind::kServer;
  call.error_message = "the LLM server failed (HTTP 503, 4 attempts)";
  episode.llm_calls.push_back(call);
  episode.llm_error = llm::LlmErrorKind::kServer;
  failed.episode = episode;
  harness::TrialResult bad_request = Trial(1, harness::TrialStatus::kLlmError, 1);
  bad_request.episode = agent::AgentState{};
  bad_request.episode->llm_error = llm::LlmErrorKind::kBadRequest;  // not transient: never re-run
  {
    auto db = ResultsDb::Open(path);
    const std::int64_t run = db->CopyRun(FixedRun("h"));
    ASSERT_TRUE(db->WriteTrial(run, "s", "", failed, "s_t0.mp4"));
    ASSERT_TRUE(db->WriteTrial(run, "s", "", bad_request, ""));
    ASSERT_TRUE(db->WriteTrial(run, "s", "", Trial(2, harness::TrialStatus::kSuccess, 4), ""));
    EXPECT_EQ(db->TransientLlmErrorTrials("s"), (std::set<int>{0}));
    EXPECT_EQ(db->Trials().at(0).result.episode->llm_calls.at(0).faults.size(), 4u);
  }
  {
    sqlite::Database raw(path, "test");
    sqlite::Statement row(raw, "SELECT attempts, faults, error FROM llm_calls");
    ASSERT_TRUE(row.Step());
    EXPECT_EQ(row.Int(0), 4);
    EXPECT_EQ(nlohmann::json::parse(row.Text(1)).size(), 4u);
    EXPECT_EQ(row.Text(2), "server");
    // The file as version 1 wrote it: no fault columns.
    raw.Exec("ALTER TABLE llm_calls DROP COLUMN attempts; ALTER TABLE llm_calls DROP COLUMN faults;"
             "ALTER TABLE llm_calls DROP COLUMN error; UPDATE results_meta SET value = '1' WHERE name = 'schema_version'");
  }
  {  // read as it is, not migrated
    auto db = ResultsDb::Open(path, sqlite::Access::kReadOnly);
    EXPECT_EQ(db->Trials().size(), 3u);
  }
  {
    sqlite::Database raw(path, "test", sqlite::Access::kReadOnly);
    EXPECT_EQ(raw.Meta("results_meta", "schema_version"), "1");
  }
  auto db = ResultsDb::Open(path);  // read-write: migrated to version 2
  EXPECT_EQ(db->TransientLlmErrorTrials("s"), (std::set<int>{0}));
  EXPECT_EQ(db->RemoveTrial("s", 0), "s_t0.mp4");
  EXPECT_EQ(db->RemoveTrial("s", 0), "");
  EXPECT_EQ(db->DoneTrials("s"), (std::set<int>{1, 2}));
  sqlite::Database raw(path, "test", sqlite::Access::kReadOnly);
  EXPECT_EQ(raw.Meta("results_meta", "schema_version"), "2");
  sqlite::Statement calls(raw, "SELECT count(*) FROM llm_calls WHERE trial_index = 0");
  ASSERT_TRUE(calls.Step());
  EXPECT_EQ(calls.Int(0), 0);  // removed with its trial
}

TEST(ResultsDbTest, OtherFilesAreRefused) {
  const TempDir dir;
  const fs::path text = dir.File("notes.db", "not a database at all, just words\n");
  EXPECT_THROW(ResultsDb::Open(text), StorageError);
  {
    auto db = ResultsDb::Open(dir.File("newer.db"));
  }
  {
    sqlite::Database raw(dir.path() / "newer.db", "test");
    raw.Exec("UPDATE results_meta SET value = '99' WHERE name = 'schema_version'");
  }
  try {
    ResultsDb::Open(dir.path() / "newer.db");
    FAIL();
  } catch (const StorageError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ResultsDb::Open(dir.path() / "missing.db", sqlite::Access::kReadOnly), StorageError);
  // Another kind of SQLite file (here shaped like a knowledge graph) is refused by what it holds,
  // read-only or not, and left as it was.
  {
    sqlite::Database raw(dir.path() / "graph.db", "test");
    raw.Exec("CREATE TABLE graph_meta(name TEXT PRIMARY KEY, value TEXT); CREATE TABLE nodes(id INTEGER PRIMARY KEY)");
  }
  for (const auto access : {sqlite::Access::kReadOnly, sqlite::Access::kReadWrite}) {
    try {
      ResultsDb::Open(dir.path() / "graph.db", access);
      FAIL() << "a graph file opened as a results database";
    } catch (const StorageError& e) {
      EXPECT_NE(std::string(e.what()).find("is not a kecra results database: it holds the tables graph_meta, nodes"), std::string::npos)
          << e.what();
    }
  }
  sqlite::Database raw(dir.path() / "graph.db", "test", sqlite::Access::kReadOnly);
  sqlite::Statement count(raw, "SELECT count(*) FROM sqlite_master WHERE type = 'table'");
  ASSERT_TRUE(count.Step());
  EXPECT_EQ(count.Int(0), 2);
  // An empty SQLite file read-only: nothing was ever written into it.
  { sqlite::Database empty(dir.path() / "empty.db", "test"); }
  EXPECT_THROW(ResultsDb::Open(dir.path() / "empty.db", sqlite::Access::kReadOnly), StorageError);
}

TEST(ResultsDbTest, ComparableRecordsLeaveOutTimings) {
  harness::TrialResult a = Trial(0, harness::TrialStatus::kSuccess, 4);
  harness::TrialResult b = a;
  b.timings.total_s = 99;
  agent::AgentState e;
  agent::LlmCall call;
  call.latency_s = 0.1;
  e.llm_calls.push_back(call);
  a.episode = e;
  e.llm_calls[0].latency_s = 0.7;
  b.episode = e;
  EXPECT_EQ(ComparableRecord(a), ComparableRecord(b));
  b.steps = 5;
  EXPECT_NE(ComparableRecord(a), ComparableRecord(b));
}

TEST(MergeTest, ShardsCombineOnceEachAndOtherSuitesAreRefused) {
  const TempDir dir;
  const fs::path a = dir.File("a.db"), b = dir.File("b.db"), other = dir.File("other.db");
  {
    auto da = ResultsDb::Open(a);
    const std::int64_t run = da->CopyRun(FixedRun("h"));
    da->WriteTrial(run, "|single_arm|kecra|m", "", Trial(0, harness::TrialStatus::kSuccess, 4), "");
    da->WriteTrial(run, "|single_arm|kecra|m", "", Trial(1, harness::TrialStatus::kSuccess, 4), "a_videos/t1.mp4");
    auto db = ResultsDb::Open(b);
    const std::int64_t run_b = db->CopyRun(FixedRun("h"));
    db->WriteTrial(run_b, "|single_arm|kecra|m", "", Trial(1, harness::TrialStatus::kSuccess, 4), "");  // a duplicate
    db->WriteTrial(run_b, "|single_arm|no-kg|m", "", Trial(0, harness::TrialStatus::kStepCap, 20), "");
    auto dother = ResultsDb::Open(other);
    dother->CopyRun(FixedRun("another suite"));
  }
  fs::create_directories(dir.path() / "merged");
  const MergeSummary s = MergeResults({a, b}, dir.path() / "merged" / "all.db", false);
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.trials, 3);
  EXPECT_EQ(s.duplicates, 1);
  EXPECT_EQ(s.differing, 0);
  auto merged = ResultsDb::Open(dir.path() / "merged" / "all.db", sqlite::Access::kReadOnly);
  const std::vector<StoredTrial> trials = merged->Trials();
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[1].video, "../a_videos/t1.mp4");  // re-based on the merged file's folder
  EXPECT_THROW(MergeResults({a, b}, dir.path() / "merged" / "all.db", false), InputError);  // exists
  try {
    MergeResults({a, other}, dir.path() / "x.db", false);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "x.db"));
  EXPECT_EQ(MergeResults({a, other}, dir.path() / "forced.db", true).trials, 2);
  EXPECT_TRUE(s.complete());
  // A stream that lists three trials and holds two (a shard that was stopped) is said to be short.
  {
    auto da = ResultsDb::Open(a);
    StreamRecord stream;
    stream.key = "|single_arm|kecra|m";
    stream.trials = 3;
    da->AddStreams({stream});
  }
  const MergeSummary short_of_one = MergeResults({a}, dir.path() / "short.db", false);
  EXPECT_EQ(short_of_one.missing, 1);
  ASSERT_EQ(short_of_one.incomplete.size(), 1u);
  EXPECT_EQ(short_of_one.incomplete[0], "|single_arm|kecra|m: 2 of 3 trials");
  EXPECT_FALSE(short_of_one.complete());
  EXPECT_EQ(short_of_one.Gaps(), "1 trials of the merged streams are missing (|single_arm|kecra|m: 2 of 3 trials)");
  EXPECT_THROW(MergeResults({a}, dir.path() / "refused.db", false, true), InputError);
  EXPECT_FALSE(fs::exists(dir.path() / "refused.db"));
}

harness::Demonstration Demo(const std::string& category, const std::string& family) {
  harness::Demonstration d;
  d.category = category;
  d.family = family;
  d.instruction = "instruction of " + family;
  d.environment = "Environment (perception: rendered RGB-D):\n- The red cube is here.";
  d.poses.push_back(vocab::Pose{});
  return d;
}

TEST(DemonstrationsTest, NeverTheTrialsOwnFamily) {
  harness::DemonstrationSet set;
  for (const char* f : {"sa_01", "sa_02", "sa_03", "sa_04"}) set.items.push_back(Demo("single_arm", f));
  set.items.push_back(Demo("cross_arm", "ca_01"));
  const std::string text = harness::DemonstrationsFor(set, "single_arm", "sa_02", 3);
  EXPECT_EQ(text.find("instruction of sa_02"), std::string::npos) << text;
  for (const char* f : {"sa_01", "sa_03", "sa_04"}) EXPECT_NE(text.find(std::string("instruction of ") + f), std::string::npos) << text;
  EXPECT_EQ(text.find("ca_01"), std::string::npos);
  EXPECT_NE(text.find("Demonstration 3\n"), std::string::npos);
  EXPECT_EQ(text.find("Demonstration 4"), std::string::npos);
  EXPECT_EQ(harness::DemonstrationsFor(set, "long_horizon", "lh_01"), "");
  EXPECT_EQ(harness::DemonstrationsFor(set, "cross_arm", "ca_01"), "");
}

TEST(DemonstrationsTest, OnlyFullModeSuccessesWithOneExecution) {
  harness::TrialResult r = Trial(0, harness::TrialStatus::kSuccess, 4);
  agent::AgentState e;
  e.instruction = r.instruction;
  e.environments = {"start", "after"};
  e.task_feedback = {"by on I meant on top"};
  e.executions.push_back({{vocab::Pose{}}, {}});
  r.episode = e;
  const auto d = harness::DemonstrationOf(r);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->environment, "start");
  EXPECT_EQ(d->feedback, e.task_feedback);
  r.mode = "no-kg";
  EXPECT_FALSE(harness::DemonstrationOf(r));
  r.mode = "kecra";
  r.status = harness::TrialStatus::kGoalNotMet;
  EXPECT_FALSE(harness::DemonstrationOf(r));
  r.status = harness::TrialStatus::kSuccess;
  r.episode->executions.push_back(r.episode->executions[0]);
  EXPECT_FALSE(harness::DemonstrationOf(r));
}

TEST(DemonstrationsTest, FilesRoundTripAndBadOnesAreNamed) {
  const TempDir dir;
  harness::DemonstrationSet set;
  set.provenance = {{"suite", "demonstrations"}};
  set.items.push_back(Demo("single_arm", "sa_01"));
  harness::SaveDemonstrations(set, dir.path() / "d.json");
  const harness::DemonstrationSet back = harness::LoadDemonstrations(dir.path() / "d.json");
  EXPECT_EQ(back.provenance, set.provenance);
  ASSERT_EQ(back.items.size(), 1u);
  EXPECT_EQ(back.items[0].instruction, "instruction of sa_01");
  const fs::path bad = dir.File("bad.json", "{\"demonstrations\": [{\"category\": \"single_arm\"}]}");
  try {
    harness::LoadDemonstrations(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json', demonstration 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(harness::LoadDemonstrations(dir.File("junk.json", "[1, 2")), InputError);
  EXPECT_THROW(harness::LoadDemonstrations(dir.path() / "missing.json"), InputError);
  EXPECT_NO_THROW(harness::LoadDemonstrations(harness::DefaultDemonstrationsPath()));
}

}  // namespace
}  // namespace kecra::runner
