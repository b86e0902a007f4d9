// Running a suite: its streams in long-lived worker processes (one scene model, renderer and
// chat backend each, kept across trials), trials in index order within a stream, every trial
// written to the results database in its own transaction by the parent process. A run can be
// interrupted (Ctrl-C: the trials in flight finish and are written) or killed at any moment and
// continued with `resume`; a worker that dies leaves a crash record for its trial in flight and is
// replaced. Memory is rebuilt for a continued stream from its stored episodes, in order, so a
// resumed run ends with the same trial rows as an uninterrupted one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kecra/runner/suite.hpp"

namespace kecra::runner {

// How far one stream is.
struct StreamProgress {
  std::string key;
  std::string label;  // StreamSpec::label
  int done = 0;       // trials in the database (earlier runs included)
  int total = 0;
  int successes = 0;  // among the trials done
  bool running = false;  // a worker has it now
};

// What the progress callback is told after every trial.
struct Progress {
  int done = 0;    // trials in the database for this shard
  int total = 0;
  int written_now = 0;  // trials this invocation wrote
  double elapsed_s = 0.0;
  double eta_s = -1.0;  // estimated seconds left (< 0: not known yet)
  std::vector<StreamProgress> streams;
  std::string last;  // the trial just written, e.g. "single_arm kecra t17 success, 6 steps, 1.2 s"
};

struct RunOptions {
  int jobs = 0;  // worker processes (0: the number of cores), at most the number of streams
  int shard = 1;
  int shard_count = 1;
  std::filesystem::path out;  // the results database
  bool resume = false;        // continue a database that already holds trials of this suite
  // With resume: first delete the trials that ended in a transient LLM error (the server was
  // down, timed out, rate limited or failed), with their videos, so that they run again. In a
  // memory stream the re-run trial remembers the stream's stored episodes before it; the later
  // trials keep their rows (they ran with the failed episode in memory, as it happened).
  bool retry_llm_errors = false;
  std::optional<VideoPolicy> video;  // overrides the suite's
  std::string command;        // the command line, for the run record
  std::function<void(const Progress&)> on_progress;  // after every trial (may be empty)
};

struct RunSummary {
  std::int64_t run_id = 0;
  int written = 0;      // trials this invocation wrote
  int already = 0;      // trials the database held before
  int total = 0;        // trials of the shard
  int retried = 0;      // trials deleted to run again (retry_llm_errors)
  int worker_deaths = 0;
  bool interrupted = false;
  double wall_s = 0.0;
  long worker_peak_rss_kb = 0;  // the largest peak resident set of a worker process (getrusage), KiB
};

// Runs the suite's shard into `options.out`. Throws InputError before anything runs for bad
// options (a shard out of range, a database that already holds trials without `resume`, or holds
// another suite's or another build's runs, retry_llm_errors without resume) and StorageError for a database that cannot be used.
// SIGINT and SIGTERM stop the run cleanly while it is running (a second one stops at once).
RunSummary RunSuite(const Suite& suite, const RunOptions& options);

}  // namespace kecra::runner
