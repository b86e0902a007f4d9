#include "kecra/runner/results_db.hpp"

#include <mujoco/mujoco.h>
#include <sqlite3.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <map>
#include <set>
#include <tuple>
#include <opencv2/core/version.hpp>

#include "kecra/core/build_info.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/stage_clock.hpp"
#include "kecra/core/text.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/scenario/scenario.hpp"

namespace kecra::runner {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kMeta = "results_meta";

// Version 1. Every JSON column holds what its name says, written by nlohmann_json.
const std::vector<sqlite::Migration> kMigrations = {
    {1,
     "CREATE TABLE runs(run_id INTEGER PRIMARY KEY, suite_name TEXT NOT NULL, suite_hash TEXT NOT NULL, suite TEXT NOT NULL,"
     "  shard TEXT NOT NULL, host TEXT NOT NULL, kecra_version TEXT NOT NULL, revision TEXT NOT NULL, build TEXT NOT NULL,"
     "  versions TEXT NOT NULL, command TEXT NOT NULL, started_at TEXT NOT NULL, ended_at TEXT, status TEXT NOT NULL);"
     "CREATE TABLE streams(stream_key TEXT PRIMARY KEY, suite_variant TEXT NOT NULL, category TEXT NOT NULL, mode TEXT NOT NULL,"
     "  model TEXT NOT NULL, first_index INTEGER NOT NULL, trials INTEGER NOT NULL, expected_cost REAL NOT NULL);"
     "CREATE TABLE trials(stream_key TEXT NOT NULL, trial_index INTEGER NOT NULL, run_id INTEGER NOT NULL REFERENCES runs(run_id),"
     "  suite_variant TEXT NOT NULL, category TEXT NOT NULL, mode TEXT NOT NULL, model TEXT NOT NULL, label TEXT NOT NULL,"
     "  thread_id TEXT NOT NULL, scenario TEXT NOT NULL, instruction_variant INTEGER NOT NULL, layout_seed TEXT NOT NULL,"
     "  instruction TEXT NOT NULL, operator TEXT NOT NULL, against_convention INTEGER NOT NULL, status TEXT NOT NULL,"
     "  detail TEXT NOT NULL, episode_status TEXT NOT NULL, steps INTEGER NOT NULL, fixes INTEGER NOT NULL,"
     "  llm_calls INTEGER NOT NULL, prompt_tokens INTEGER NOT NULL, completion_tokens INTEGER NOT NULL,"
     "  total_s REAL NOT NULL, llm_s REAL NOT NULL, execution_wall_s REAL NOT NULL, sim_s REAL NOT NULL, physics_s REAL NOT NULL,"
     "  rendering_s REAL NOT NULL, perception_s REAL NOT NULL, planner_s REAL NOT NULL, memory_s REAL NOT NULL,"
     "  database_s REAL NOT NULL, perception_tp INTEGER NOT NULL, perception_fp INTEGER NOT NULL, perception_fn INTEGER NOT NULL,"
     "  perception_mean_error_m REAL NOT NULL, perception_max_error_m REAL NOT NULL, verdicts TEXT NOT NULL,"
     "  perception TEXT NOT NULL, dialogue TEXT NOT NULL, retrievals TEXT NOT NULL, episode TEXT, video TEXT NOT NULL,"
     "  record TEXT NOT NULL, written_at TEXT NOT NULL, PRIMARY KEY(stream_key, trial_index));"
     "CREATE INDEX trials_status ON trials(status, category);"
     "CREATE TABLE node_events(stream_key TEXT NOT NULL, trial_index INTEGER NOT NULL, seq INTEGER NOT NULL, node TEXT NOT NULL,"
     "  steps INTEGER NOT NULL, outcome TEXT NOT NULL, PRIMARY KEY(stream_key, trial_index, seq));"
     "CREATE TABLE llm_calls(stream_key TEXT NOT NULL, trial_index INTEGER NOT NULL, seq INTEGER NOT NULL, node TEXT NOT NULL,"
     "  prompt_tokens INTEGER NOT NULL, completion_tokens INTEGER NOT NULL, latency_s REAL NOT NULL, from_cache INTEGER NOT NULL,"
     "  finish_reason TEXT NOT NULL, messages TEXT NOT NULL, answer TEXT NOT NULL, PRIMARY KEY(stream_key, trial_index, seq));"
     "CREATE TABLE retrievals(stream_key TEXT NOT NULL, trial_index INTEGER NOT NULL, seq INTEGER NOT NULL, point TEXT NOT NULL,"
     "  query TEXT NOT NULL, hit_count INTEGER NOT NULL, best_similarity REAL, hits TEXT NOT NULL, examples TEXT NOT NULL,"
     "  PRIMARY KEY(stream_key, trial_index, seq));"},
    // Version 2: every LLM call's HTTP attempts, its failed attempts (a JSON array of LlmFault)
    // and, for the call that failed, the error's kind. Version 1 files read as they are.
    {2,
     "ALTER TABLE llm_calls ADD COLUMN attempts INTEGER NOT NULL DEFAULT 1;"
     "ALTER TABLE llm_calls ADD COLUMN faults TEXT NOT NULL DEFAULT '[]';"
     "ALTER TABLE llm_calls ADD COLUMN error TEXT NOT NULL DEFAULT '';"}};
// The oldest version a read-only open reads without migrating it.
constexpr int kOldestReadableVersion = 1;

std::string Host() {
  char host[256] = "unknown";
  gethostname(host, sizeof(host) - 1);
  return host;
}

// Binds the parameters of a statement in order.
struct Binder {
  sqlite::Statement& statement;
  int index = 0;
  template <typename Value>
  Binder& operator()(const Value& value) {
    statement.Bind(++index, value);
    return *this;
  }
  Binder& Null() {
    statement.BindNull(++index);
    return *this;
  }
};

RunRecord RunFromRow(sqlite::Statement& row) {
  RunRecord run;
  run.run_id = row.Int(0);
  run.suite_name = row.Text(1);
  run.suite_hash = row.Text(2);
  run.suite = json::parse(row.Text(3));
  run.shard = row.Text(4);
  run.context.host = row.Text(5);
  run.context.kecra_version = row.Text(6);
  run.context.revision = row.Text(7);
  run.context.build = row.Text(8);
  run.context.versions = json::parse(row.Text(9));
  run.context.command = row.Text(10);
  run.started_at = row.Text(11);
  run.ended_at = row.IsNull(12) ? "" : row.Text(12);
  run.status = row.Text(13);
  return run;
}

}  // namespace

void SortCheckpointImages(std::vector<std::filesystem::path>& images) {
  const auto taken = [](const std::filesystem::path& image) {
    const std::string name = image.stem().string();
    const bool poses = name.find("confirm_poses_") != std::string::npos;
    int round = 0;
    try {
      round = std::stoi(name.substr(name.rfind('_') + 1));
    } catch (const std::exception&) {  // not a round number: the name alone orders it
    }
    return std::make_tuple(poses, round, name);
  };
  std::sort(images.begin(), images.end(), [&](const auto& a, const auto& b) { return taken(a) < taken(b); });
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

RunContext RunContext::Current(const std::string& command) {
  RunContext c;
  c.host = Host();
  c.kecra_version = build_info::kVersion;
  c.revision = build_info::kGitRevision;
  c.build = std::string(build_info::kBuildType) + ", " + build_info::kCompiler + ", GL " + build_info::kGlBackend;
  c.versions = {{"mujoco", mj_versionString()},
                {"sqlite", sqlite3_libversion()},
                {"opencv", CV_VERSION},
                {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                      std::to_string(NLOHMANN_JSON_VERSION_PATCH)}};
  c.command = command;
  return c;
}

std::unique_ptr<ResultsDb> ResultsDb::Open(const fs::path& path, sqlite::Access access) {
  auto db = std::make_unique<sqlite::Database>(path, "results database", access);
  // Another kind of SQLite file (a checkpoint store, a knowledge graph, an LLM cache) is refused
  // by what it holds, before anything is written into it.
  std::vector<std::string> tables;
  sqlite::Statement list(*db, "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name");
  while (list.Step()) tables.push_back(list.Text(0));
  if (!tables.empty() && std::find(tables.begin(), tables.end(), kMeta) == tables.end()) {
    throw StorageError(db->Where() + " is not a kecra results database: it holds the tables " + Abbreviated(Join(tables, ", ")) +
                       " and no " + kMeta);
  }
  if (tables.empty() && access == sqlite::Access::kReadOnly) {
    throw StorageError(db->Where() + " holds no tables: no run was ever written into it");
  }
  db->Migrate(kMeta, kMigrations, kOldestReadableVersion);
  return std::unique_ptr<ResultsDb>(new ResultsDb(std::move(db)));
}

ResultsDb::~ResultsDb() = default;

std::int64_t ResultsDb::BeginRun(const Suite& suite, const std::string& shard, const RunContext& context) {
  RunRecord run;
  run.suite_name = suite.name;
  run.suite_hash = SuiteHash(suite);
  run.suite = ResolvedSuite(suite);
  run.shard = shard;
  run.context = context;
  run.started_at = UtcNow();
  run.status = "running";
  return CopyRun(run);
}

std::int64_t ResultsDb::CopyRun(const RunRecord& run) {
  sqlite::Statement insert(*db_,
                           "INSERT INTO runs(suite_name, suite_hash, suite, shard, host, kecra_version, revision, build, versions, command,"
                           " started_at, ended_at, status) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?)");
  insert.Bind(1, run.suite_name).Bind(2, run.suite_hash).Bind(3, run.suite.dump()).Bind(4, run.shard).Bind(5, run.context.host);
  insert.Bind(6, run.context.kecra_version).Bind(7, run.context.revision).Bind(8, run.context.build).Bind(9, run.context.versions.dump());
  insert.Bind(10, run.context.command).Bind(11, run.started_at);
  if (run.ended_at.empty()) insert.BindNull(12); else insert.Bind(12, run.ended_at);
  insert.Bind(13, run.status);
  insert.Step();
  return db_->LastInsertId();
}

void ResultsDb::EndRun(std::int64_t run_id, const std::string& status) {
  sqlite::Statement update(*db_, "UPDATE runs SET ended_at = ?, status = ? WHERE run_id = ?");
  update.Bind(1, UtcNow()).Bind(2, status).Bind(3, run_id).Step();
}

std::vector<RunRecord> ResultsDb::Runs() {
  sqlite::Statement select(*db_,
                           "SELECT run_id, suite_name, suite_hash, suite, shard, host, kecra_version, revision, build, versions, command,"
                           " started_at, ended_at, status FROM runs ORDER BY run_id");
  std::vector<RunRecord> out;
  while (select.Step()) {
    try {
      out.push_back(RunFromRow(select));
    } catch (const json::exception& e) {
      throw Error(db_->Where() + ": run " + std::to_string(select.Int(0)) + " does not read back: " + e.what());
    }
  }
  return out;
}

void ResultsDb::AddStreams(const Suite& suite, const std::vector<StreamSpec>& streams) {
  std::vector<StreamRecord> records;
  for (const StreamSpec& s : streams) {
    records.push_back({s.key, suite.variants.at(static_cast<std::size_t>(s.variant)).name, scenario::CategoryName(s.category),
                       agent::AgentModeName(s.mode), s.model, s.first, s.trials, s.expected_cost});
  }
  AddStreams(records);
}

void ResultsDb::AddStreams(const std::vector<StreamRecord>& streams) {
  sqlite::Transaction transaction(*db_);
  sqlite::Statement insert(*db_,
                           "INSERT OR IGNORE INTO streams(stream_key, suite_variant, category, mode, model, first_index, trials, expected_cost)"
                           " VALUES(?,?,?,?,?,?,?,?)");
  for (const StreamRecord& s : streams) {
    insert.Reset();
    insert.Bind(1, s.key).Bind(2, s.suite_variant).Bind(3, s.category).Bind(4, s.mode).Bind(5, s.model);
    insert.Bind(6, std::int64_t{s.first}).Bind(7, std::int64_t{s.trials}).Bind(8, s.expected_cost);
    insert.Step();
  }
  transaction.Commit();
}

std::vector<StreamRecord> ResultsDb::Streams() {
  sqlite::Statement select(*db_,
                           "SELECT stream_key, suite_variant, category, mode, model, first_index, trials, expected_cost FROM streams"
                           " ORDER BY stream_key");
  std::vector<StreamRecord> out;
  while (select.Step()) {
    out.push_back({select.Text(0), select.Text(1), select.Text(2), select.Text(3), select.Text(4), static_cast<int>(select.Int(5)),
                   static_cast<int>(select.Int(6)), select.Double(7)});
  }
  return out;
}

bool ResultsDb::WriteTrial(std::int64_t run_id, const std::string& stream_key, const std::string& suite_variant,
                           const harness::TrialResult& r, const std::string& video) {
  const StageTimer timer(Stage::kDatabase);
  sqlite::Transaction transaction(*db_);
  {
    sqlite::Statement exists(*db_, "SELECT 1 FROM trials WHERE stream_key = ? AND trial_index = ?");
    exists.Bind(1, stream_key).Bind(2, std::int64_t{r.trial_index});
    if (exists.Step()) return false;
  }
  json record = r;
  const json episode = record.at("episode");
  record.erase("episode");  // stored once, in its own column
  sqlite::Statement insert(
      *db_,
      "INSERT INTO trials(stream_key, trial_index, run_id, suite_variant, category, mode, model, label, thread_id, scenario,"
      " instruction_variant, layout_seed, instruction, operator, against_convention, status, detail, episode_status, steps, fixes,"
      " llm_calls, prompt_tokens, completion_tokens, total_s, llm_s, execution_wall_s, sim_s, physics_s, rendering_s, perception_s,"
      " planner_s, memory_s, database_s, perception_tp, perception_fp, perception_fn, perception_mean_error_m, perception_max_error_m,"
      " verdicts, perception, dialogue, retrievals, episode, video, record, written_at)"
      " VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  Binder bind{insert};
  bind(stream_key)(std::int64_t{r.trial_index})(run_id)(suite_variant)(r.category);
  bind(r.mode)(r.model)(r.label)(r.thread_id)(r.scenario);
  bind(std::int64_t{r.variant})(std::to_string(r.layout_seed))(r.instruction)(r.operator_description);
  bind(std::int64_t{r.against_convention ? 1 : 0})(std::string(harness::TrialStatusName(r.status)))(r.detail);
  bind(r.episode_status)(std::int64_t{r.steps})(std::int64_t{r.fixes})(std::int64_t{r.llm_calls});
  bind(r.prompt_tokens)(r.completion_tokens);
  const harness::TrialTimings& t = r.timings;
  for (double seconds : {t.total_s, t.llm_s, t.execution_wall_s, t.sim_s, t.physics_s, t.rendering_s, t.perception_s, t.planner_s, t.memory_s,
                         t.database_s}) {
    bind(seconds);
  }
  bind(std::int64_t{r.perception.true_positives})(std::int64_t{r.perception.false_positives});
  bind(std::int64_t{r.perception.false_negatives})(r.perception.mean_position_error_m);
  bind(r.perception.max_position_error_m);
  bind(record.at("verdicts").dump())(record.at("perception").dump())(record.at("dialogue").dump());
  bind(record.at("retrievals").dump());
  if (r.episode) bind(episode.dump()); else bind.Null();
  bind(video)(record.dump())(UtcNow());
  insert.Step();
  if (r.episode) {
    const agent::AgentState& e = *r.episode;
    sqlite::Statement node(*db_, "INSERT INTO node_events(stream_key, trial_index, seq, node, steps, outcome) VALUES(?,?,?,?,?,?)");
    for (std::size_t k = 0; k < e.visits.size(); ++k) {
      node.Reset();
      node.Bind(1, stream_key).Bind(2, std::int64_t{r.trial_index}).Bind(3, static_cast<std::int64_t>(k)).Bind(4, e.visits[k].node);
      node.Bind(5, std::int64_t{e.visits[k].steps}).Bind(6, e.visits[k].outcome).Step();
    }
    sqlite::Statement call(*db_,
                           "INSERT INTO llm_calls(stream_key, trial_index, seq, node, prompt_tokens, completion_tokens, latency_s, from_cache,"
                           " finish_reason, messages, answer, attempts, faults, error) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    const json& calls = episode.at("llm_calls");
    for (std::size_t k = 0; k < e.llm_calls.size(); ++k) {
      const agent::LlmCall& c = e.llm_calls[k];
      call.Reset();
      call.Bind(1, stream_key).Bind(2, std::int64_t{r.trial_index}).Bind(3, static_cast<std::int64_t>(k)).Bind(4, c.node);
      call.Bind(5, c.prompt_tokens).Bind(6, c.completion_tokens).Bind(7, c.latency_s).Bind(8, std::int64_t{c.from_cache ? 1 : 0});
      call.Bind(9, c.finish_reason).Bind(10, calls.at(k).at("messages").dump()).Bind(11, c.answer);
      call.Bind(12, std::int64_t{c.attempts}).Bind(13, calls.at(k).at("faults").dump());
      call.Bind(14, std::string(c.error ? llm::LlmErrorKindName(*c.error) : "")).Step();
    }
  }
  sqlite::Statement retrieval(*db_,
                              "INSERT INTO retrievals(stream_key, trial_index, seq, point, query, hit_count, best_similarity, hits, examples)"
                              " VALUES(?,?,?,?,?,?,?,?,?)");
  for (std::size_t k = 0; k < r.retrievals.size(); ++k) {
    const agent::RetrievalRecord& q = r.retrievals[k];
    retrieval.Reset();
    retrieval.Bind(1, stream_key).Bind(2, std::int64_t{r.trial_index}).Bind(3, static_cast<std::int64_t>(k));
    retrieval.Bind(4, std::string(NameOf(agent::kRetrievalPointNames, q.point))).Bind(5, q.query);
    retrieval.Bind(6, static_cast<std::int64_t>(q.hits.size()));
    double best = -2.0;
    for (const auto& hit : q.hits) best = std::max(best, hit.similarity);
    if (q.hits.empty()) retrieval.BindNull(7); else retrieval.Bind(7, best);
    retrieval.Bind(8, record.at("retrievals").at(k).at("hits").dump()).Bind(9, q.examples).Step();
  }
  transaction.Commit();
  return true;
}

std::set<int> ResultsDb::DoneTrials(const std::string& stream_key) {
  sqlite::Statement select(*db_, "SELECT trial_index FROM trials WHERE stream_key = ?");
  select.Bind(1, stream_key);
  std::set<int> out;
  while (select.Step()) out.insert(static_cast<int>(select.Int(0)));
  return out;
}

std::set<int> ResultsDb::TransientLlmErrorTrials(const std::string& stream_key) {
  std::string kinds;
  for (const auto& row : llm::kLlmErrorKindNames) {
    if (llm::IsTransient(row.value)) kinds += std::string(kinds.empty() ? "" : ",") + "'" + row.name + "'";
  }
  sqlite::Statement select(*db_,
                           "SELECT trial_index FROM trials WHERE stream_key = ? AND status = 'llm_error' AND"
                           " json_extract(episode, '$.llm_error') IN (" + kinds + ")");
  select.Bind(1, stream_key);
  std::set<int> out;
  while (select.Step()) out.insert(static_cast<int>(select.Int(0)));
  return out;
}

std::string ResultsDb::RemoveTrial(const std::string& stream_key, int trial_index) {
  sqlite::Transaction transaction(*db_);
  std::string video;
  {
    sqlite::Statement select(*db_, "SELECT video FROM trials WHERE stream_key = ? AND trial_index = ?");
    select.Bind(1, stream_key).Bind(2, std::int64_t{trial_index});
    if (select.Step()) video = select.Text(0);
  }
  for (const char* table : {"trials", "node_events", "llm_calls", "retrievals"}) {
    sqlite::Statement remove(*db_, std::string("DELETE FROM ") + table + " WHERE stream_key = ? AND trial_index = ?");
    remove.Bind(1, stream_key).Bind(2, std::int64_t{trial_index}).Step();
  }
  transaction.Commit();
  return video;
}

std::int64_t ResultsDb::TrialCount() {
  sqlite::Statement count(*db_, "SELECT count(*) FROM trials");
  count.Step();
  return count.Int(0);
}

std::vector<StoredTrial> ResultsDb::Trials(const TrialFilter& filter) {
  sqlite::Statement select(*db_,
                           "SELECT stream_key, trial_index, suite_variant, run_id, video, record, episode FROM trials"
                           " WHERE (?1 = '' OR status = ?1) AND (?2 = '' OR category = ?2) AND (?3 = '' OR mode = ?3)"
                           " AND (?4 = '' OR stream_key = ?4) AND (?5 < 0 OR trial_index = ?5) ORDER BY stream_key, trial_index");
  select.Bind(1, filter.status).Bind(2, filter.category).Bind(3, filter.mode).Bind(4, filter.stream_key);
  select.Bind(5, std::int64_t{filter.trial_index});
  std::vector<StoredTrial> out;
  while (select.Step()) {
    StoredTrial t;
    t.stream_key = select.Text(0);
    t.suite_variant = select.Text(2);
    t.run_id = select.Int(3);
    t.video = select.Text(4);
    try {
      json record = json::parse(select.Text(5));
      record["episode"] = select.IsNull(6) ? json(nullptr) : json::parse(select.Text(6));
      t.result = record.get<harness::TrialResult>();
    } catch (const std::exception& e) {
      throw Error(db_->Where() + ": trial " + std::to_string(select.Int(1)) + " of stream '" + t.stream_key + "' does not read back: " +
                  e.what());
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<TrialRow> ResultsDb::Rows() {
  sqlite::Statement select(*db_,
                           "SELECT t.stream_key, t.suite_variant, t.category, t.mode, t.model, t.label, t.status, t.detail, t.video,"
                           " t.trial_index, t.steps, t.fixes, t.llm_calls, t.prompt_tokens, t.completion_tokens, t.perception_tp,"
                           " t.perception_fp, t.perception_fn, t.perception_mean_error_m, t.perception_max_error_m, t.total_s, t.run_id FROM trials t"
                           " LEFT JOIN streams s ON s.stream_key = t.stream_key ORDER BY s.rowid, t.trial_index");
  std::vector<TrialRow> out;
  while (select.Step()) {
    TrialRow r;
    r.stream_key = select.Text(0);
    r.suite_variant = select.Text(1);
    r.category = select.Text(2);
    r.mode = select.Text(3);
    r.model = select.Text(4);
    r.label = select.Text(5);
    r.status = select.Text(6);
    r.detail = select.Text(7);
    r.video = select.Text(8);
    r.trial_index = static_cast<int>(select.Int(9));
    r.steps = static_cast<int>(select.Int(10));
    r.fixes = static_cast<int>(select.Int(11));
    r.llm_calls = static_cast<int>(select.Int(12));
    r.prompt_tokens = select.Int(13);
    r.completion_tokens = select.Int(14);
    r.perception_tp = static_cast<int>(select.Int(15));
    r.perception_fp = static_cast<int>(select.Int(16));
    r.perception_fn = static_cast<int>(select.Int(17));
    r.perception_mean_error_m = select.Double(18);
    r.perception_max_error_m = select.Double(19);
    r.total_s = select.Double(20);
    r.run_id = select.Int(21);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<TrialSummary> ResultsDb::Summaries() {
  std::vector<TrialSummary> out;
  for (const TrialRow& r : Rows()) out.push_back({r.suite_variant, r.category, r.mode, r.model, r.status, r.steps});
  return out;
}

TableContext ResultsDb::Context() {
  TableContext c;
  c.source = path().string();
  std::set<std::string> suites, seeds, revisions, hosts;
  for (const RunRecord& run : Runs()) {
    suites.insert(run.suite_name);
    seeds.insert(run.suite.contains("seed") ? run.suite["seed"].dump() : "?");
    revisions.insert(run.context.revision);
    hosts.insert(run.context.host);
  }
  const auto joined = [](const std::set<std::string>& s) { return Join(std::vector<std::string>(s.begin(), s.end()), ", "); };
  c.suite = joined(suites);
  c.seed = joined(seeds);
  c.revision = joined(revisions);
  c.host = joined(hosts);
  return c;
}

json ComparableRecord(const harness::TrialResult& result) {
  json record = result;
  record.erase("timings");
  if (record["episode"].is_object()) {
    for (json& call : record["episode"]["llm_calls"]) {  // the transport's circumstances, not the trial's
      call.erase("latency_s");
      call.erase("attempts");
      call.erase("faults");
      call.erase("from_cache");  // a cached answer is the answer recorded earlier
    }
    for (json& execution : record["episode"]["executions"]) {
      if (execution.contains("report")) {
        execution["report"].erase("wall_seconds");
        execution["report"].erase("step_wall_seconds");
      }
    }
  }
  return record;
}

std::string MergeSummary::Gaps() const {
  std::vector<std::string> gaps;
  if (!missing_shards.empty()) gaps.push_back("no input holds shard " + Join(missing_shards, ", "));
  if (missing > 0) gaps.push_back(std::to_string(missing) + " trials of the merged streams are missing (" + Join(incomplete, "; ") + ")");
  return Join(gaps, "; ");
}

MergeSummary MergeResults(const std::vector<fs::path>& inputs, const fs::path& out, bool force, bool require_complete) {
  if (inputs.empty()) throw InputError("merge: no input databases");
  if (fs::exists(out)) throw InputError("merge: " + out.string() + " exists; the merged database must be a new file");
  std::vector<std::unique_ptr<ResultsDb>> sources;
  std::vector<std::vector<RunRecord>> runs;
  for (const fs::path& input : inputs) {
    if (!fs::is_regular_file(input)) throw InputError("merge: " + input.string() + " does not exist");
    sources.push_back(ResultsDb::Open(input, sqlite::Access::kReadOnly));
    runs.push_back(sources.back()->Runs());
    if (runs.back().empty()) throw InputError("merge: " + input.string() + " holds no run");
  }
  const RunRecord& first = runs[0][0];
  for (std::size_t i = 0; i < inputs.size() && !force; ++i) {
    for (const RunRecord& run : runs[i]) {
      if (run.suite_hash != first.suite_hash) {
        throw InputError("merge: " + inputs[i].string() + " holds a run of suite '" + run.suite_name + "' (" + run.suite_hash.substr(0, 12) +
                         "), " + inputs[0].string() + " one of '" + first.suite_name + "' (" + first.suite_hash.substr(0, 12) +
                         "); pass --force to merge different suites");
      }
      if (run.context.revision != first.context.revision || run.context.build != first.context.build) {
        throw InputError("merge: " + inputs[i].string() + " was made by " + run.context.revision + " (" + run.context.build + "), " +
                         inputs[0].string() + " by " + first.context.revision + " (" + first.context.build +
                         "); pass --force to merge results of different builds");
      }
    }
  }
  auto merged = ResultsDb::Open(out);
  MergeSummary summary;
  const fs::path out_dir = fs::absolute(out).parent_path();
  std::map<std::string, json> kept;  // "stream|index" -> comparable record
  for (std::size_t i = 0; i < sources.size(); ++i) {
    std::map<std::int64_t, std::int64_t> run_ids;
    for (const RunRecord& run : runs[i]) {
      run_ids[run.run_id] = merged->CopyRun(run);
      ++summary.runs;
    }
    merged->AddStreams(sources[i]->Streams());
    const fs::path in_dir = fs::absolute(inputs[i]).parent_path();
    for (const StoredTrial& t : sources[i]->Trials()) {
      std::string video = t.video;
      if (!video.empty()) video = fs::path(video).is_absolute() ? video : (in_dir / video).lexically_normal().lexically_relative(out_dir).string();
      const std::string id = t.stream_key + "|" + std::to_string(t.result.trial_index);
      if (merged->WriteTrial(run_ids.at(t.run_id), t.stream_key, t.suite_variant, t.result, video)) {
        kept[id] = ComparableRecord(t.result);
        ++summary.trials;
      } else {
        ++summary.duplicates;
        summary.differing += kept[id] != ComparableRecord(t.result);
      }
    }
  }
  std::set<std::string> shards;  // "K/N" of every input run
  int shard_count = 0;
  for (const std::vector<RunRecord>& input_runs : runs) {
    for (const RunRecord& run : input_runs) {
      shards.insert(run.shard);
      const std::size_t slash = run.shard.find('/');
      if (slash != std::string::npos) shard_count = std::max(shard_count, std::atoi(run.shard.c_str() + slash + 1));
    }
  }
  if (shard_count > kMaxShardCount) shard_count = 0;  // not a count kecra writes (a damaged record): not checked
  for (int k = 1; k <= shard_count; ++k) {
    const std::string shard = std::to_string(k) + "/" + std::to_string(shard_count);
    if (!shards.count(shard)) summary.missing_shards.push_back(shard);
  }
  for (const StreamRecord& stream : merged->Streams()) {
    int present = 0;
    for (int i = stream.first; i < stream.first + stream.trials; ++i) present += kept.count(stream.key + "|" + std::to_string(i)) > 0;
    if (present < stream.trials) {
      summary.missing += stream.trials - present;
      summary.incomplete.push_back(stream.key + ": " + std::to_string(present) + " of " + std::to_string(stream.trials) + " trials");
    }
  }
  if (require_complete && !summary.complete()) {
    merged.reset();  // closed before its files go
    std::error_code ignored;
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(out.string() + suffix, ignored);
    throw InputError("merge: the suite is not complete: " + summary.Gaps() + " (a shard has not finished?); nothing written");
  }
  return summary;
}

}  // namespace kecra::runner
