// The results database of suite runs (SQLite; docs/results.md has the schema): runs with the
// resolved suite and the build and host context, streams, one row per trial with every field of
// the harness's TrialResult (and the whole record as JSON), the episode's node events, LLM calls
// and retrievals. Each trial is written in one transaction, so a run killed at any moment loses
// at most the trials in flight.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/core/sqlite.hpp"
#include "kecra/harness/trial_result.hpp"
#include "kecra/runner/suite.hpp"
#include "kecra/runner/table.hpp"

namespace kecra::runner {

// The schema version this build writes and reads.
inline constexpr int kResultsSchemaVersion = 2;

// Where and with what a run was made.
struct RunContext {
  std::string host;
  std::string kecra_version;
  std::string revision;
  std::string build;  // build type, compiler, GL backend
  nlohmann::json versions = nlohmann::json::object();  // mujoco, sqlite, opencv, nlohmann_json, yaml_cpp
  std::string command;  // the command line
  // The context of this process.
  static RunContext Current(const std::string& command);
};

struct RunRecord {
  std::int64_t run_id = 0;
  std::string suite_name;
  std::string suite_hash;
  nlohmann::json suite;  // ResolvedSuite
  std::string shard;     // "K/N" ("1/1" unsharded)
  RunContext context;
  std::string started_at, ended_at;  // UTC, ISO 8601 (ended_at empty while running or after a kill)
  std::string status;                // running, finished, interrupted, failed
};

// One row of the streams table.
struct StreamRecord {
  std::string key;
  std::string suite_variant;
  std::string category;
  std::string mode;
  std::string model;
  int first = 0;
  int trials = 0;
  double expected_cost = 0.0;
};

// One stored trial.
struct StoredTrial {
  std::string stream_key;
  std::string suite_variant;  // the suite variant's name ("" for none)
  std::int64_t run_id = 0;
  std::string video;          // the video file relative to the database's folder ("" for none)
  harness::TrialResult result;
};

// Which trials to read.
struct TrialFilter {
  std::string status;    // a TrialStatus name ("" any)
  std::string category;  // ("" any)
  std::string mode;      // ("" any)
  std::string stream_key;  // ("" any)
  int trial_index = -1;    // (-1 any)
};

// The scalar columns of one stored trial (no JSON parsed): what plots and listings need.
struct TrialRow {
  std::string stream_key, suite_variant, category, mode, model, label, status, detail, video;
  std::int64_t run_id = 0;  // the run that wrote it
  int trial_index = 0;
  int steps = 0, fixes = 0, llm_calls = 0;
  std::int64_t prompt_tokens = 0, completion_tokens = 0;
  int perception_tp = 0, perception_fp = 0, perception_fn = 0;
  double perception_mean_error_m = 0.0, perception_max_error_m = 0.0;
  double total_s = 0.0;
};

class ResultsDb {
 public:
  // Opens (read-write: creates) a results database. Throws StorageError for a file that is not
  // one (not SQLite, another schema version, a folder that does not exist).
  static std::unique_ptr<ResultsDb> Open(const std::filesystem::path& path, sqlite::Access access = sqlite::Access::kReadWrite);
  ~ResultsDb();

  const std::filesystem::path& path() const { return db_->path(); }

  // Records a new run of `suite` (shard "K/N") with `context`; returns its id.
  std::int64_t BeginRun(const Suite& suite, const std::string& shard, const RunContext& context);
  // Copies a run from another database (merge); returns the new id.
  std::int64_t CopyRun(const RunRecord& run);
  // Sets a run's end time and status.
  void EndRun(std::int64_t run_id, const std::string& status);
  std::vector<RunRecord> Runs();

  // Records the streams (idempotent by key).
  void AddStreams(const Suite& suite, const std::vector<StreamSpec>& streams);
  void AddStreams(const std::vector<StreamRecord>& streams);
  std::vector<StreamRecord> Streams();

  // Writes one trial, with its node events, LLM calls and retrievals, in one transaction. Returns
  // false (and writes nothing) when the database already holds that (stream, trial index).
  bool WriteTrial(std::int64_t run_id, const std::string& stream_key, const std::string& suite_variant,
                  const harness::TrialResult& result, const std::string& video);
  // The trial indices a stream already holds.
  std::set<int> DoneTrials(const std::string& stream_key);
  // The trials of `stream_key` that ended in an LLM error of a transient kind (unreachable,
  // timeout, rate_limited, server: llm::IsTransient), by the kind their episode records.
  std::set<int> TransientLlmErrorTrials(const std::string& stream_key);
  // Deletes one trial with its node events, LLM calls and retrievals in one transaction; returns
  // its video path as stored ("" for none, or when there was no such trial).
  std::string RemoveTrial(const std::string& stream_key, int trial_index);
  std::int64_t TrialCount();
  // Stored trials, ordered by stream key and trial index. Throws kecra::Error for a record that
  // does not read back, naming the stream and index.
  std::vector<StoredTrial> Trials(const TrialFilter& filter = {});
  // Every trial's scalar columns, in the suite's stream order, then by trial index.
  std::vector<TrialRow> Rows();
  // What tables need: one summary per trial (in the suite's stream order), and the context of the runs.
  std::vector<TrialSummary> Summaries();
  TableContext Context();

 private:
  explicit ResultsDb(std::unique_ptr<sqlite::Database> db) : db_(std::move(db)) {}
  std::unique_ptr<sqlite::Database> db_;
};

// Merges check that shards "K/N" with N up to this are all present (far above any suite's
// number of streams; a larger N is a damaged record and is not checked).
inline constexpr int kMaxShardCount = 100000;

struct MergeSummary {
  int runs = 0;
  int trials = 0;           // trials in the merged database
  int duplicates = 0;       // trials found in more than one input (kept once: the first)
  int differing = 0;        // of those, duplicates whose records differ beyond timings
  int missing = 0;          // trials the merged streams list that no input holds
  std::vector<std::string> incomplete;  // those streams, as "KEY: 3 of 4 trials"
  std::vector<std::string> missing_shards;  // shards "K/N" of the inputs' runs that no input holds
  // Whether the merge holds the whole suite: every shard, every trial of its streams.
  bool complete() const { return missing == 0 && missing_shards.empty(); }
  // What is missing, in words ("no input holds shard 2/3; 4 trials of the merged streams are
  // missing (KEY: 2 of 6 trials)"); empty when complete.
  std::string Gaps() const;
};

// Merges results databases (shards run anywhere) into a new database `out` (it must not exist):
// every run, stream and trial, each (stream, trial index) once. Throws InputError, writing
// nothing, for inputs of different suites or builds unless `force`, or for an `out` that exists.
// The summary names the shards of N that no input holds and counts the trials the merged
// streams lack (a shard that has not finished); with `require_complete` such a merge is an
// InputError saying what is missing, and `out` is removed.
MergeSummary MergeResults(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out, bool force,
                          bool require_complete = false);

// A trial record without what differs between identical runs (timings, LLM latencies, the
// transport's attempts and faults, whether an answer came from the cache, the run it was written
// by): what "the same trial rows" means.
nlohmann::json ComparableRecord(const harness::TrialResult& result);

// The current UTC time as "2026-12-17T04:05:06Z".
std::string UtcNow();

// Sorts a trial's checkpoint images (the PNGs in the folder named like its video without .mp4,
// named by the agent THREAD_NODE_ROUND.png) in the order they were taken: the task reviews by
// round, then the pose reviews by round.
void SortCheckpointImages(std::vector<std::filesystem::path>& images);

}  // namespace kecra::runner
