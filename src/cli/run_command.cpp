// `kecra run`, `merge`, `table`, `compare`, `trials` and `demos`: the benchmark runner's commands.
// They parse options, call the runner and print; the work is in src/runner/.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "kecra/cli/app.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/text.hpp"
#include "kecra/core/units.hpp"
#include "kecra/harness/demonstrations.hpp"
#include "kecra/runner/demos.hpp"
#include "kecra/runner/results_db.hpp"
#include "kecra/runner/run.hpp"
#include "kecra/runner/table.hpp"

namespace kecra::cli {
namespace {

namespace fs = std::filesystem;

std::string Clock(double seconds) {
  if (seconds < 0) return "--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(text, sizeof(text), "%ld:%02ld", s / 60, s % 60);
  return text;
}

std::string Percent(int part, int whole) {
  char text[16];
  std::snprintf(text, sizeof(text), "%.0f%%", whole > 0 ? 100.0 * part / whole : 0.0);
  return text;
}

// A stream key "variant|category|mode|model" as a short label: "single_arm kecra" (with the variant).
std::string StreamLabel(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream in(key);
  for (std::string part; std::getline(in, part, '|');) parts.push_back(part);
  if (parts.size() < 3) return key;
  return (parts[0].empty() ? "" : parts[0] + " ") + parts[1] + " " + parts[2];
}

// Draws progress on a terminal (a bar and one line per stream, redrawn in place) or prints one
// plain line per trial (a log file, CI).
class ProgressPrinter {
 public:
  // `banner` is printed once, when the run has started (after its options were checked).
  ProgressPrinter(bool quiet, std::string banner) : terminal_(isatty(STDERR_FILENO) != 0), quiet_(quiet), banner_(std::move(banner)) {}

  void operator()(const runner::Progress& p) {
    if (quiet_) return;
    if (!banner_.empty()) std::cerr << banner_ << ", " << p.total << " trials (" << p.done << " already there)\n";
    banner_.clear();
    const std::string head = "[" + std::to_string(p.done) + "/" + std::to_string(p.total) + " " + Percent(p.done, p.total) + ", " +
                             Clock(p.elapsed_s) + " elapsed, ETA " + Clock(p.eta_s) + "]";
    if (!terminal_) {
      if (!p.last.empty()) std::cerr << head << " " << p.last << "\n";
      return;
    }
    std::ostringstream out;
    if (lines_ > 0) out << "\x1b[" << lines_ << "F";  // back to the block's first line
    constexpr int kWidth = 30;
    const int filled = p.total > 0 ? kWidth * p.done / p.total : 0;
    out << "\x1b[2K" << std::string(static_cast<std::size_t>(filled), '#') << std::string(static_cast<std::size_t>(kWidth - filled), '.')
        << " " << head << "\n";
    for (const runner::StreamProgress& s : p.streams) {
      out << "\x1b[2K  " << (s.running ? "> " : "  ") << s.label << ": " << s.done << "/" << s.total << ", success "
          << Percent(s.successes, s.done) << "\n";
    }
    out << "\x1b[2K  last: " << p.last << "\n";
    lines_ = static_cast<int>(p.streams.size()) + 2;
    std::cerr << out.str() << std::flush;
  }

 private:
  bool terminal_;
  bool quiet_;
  std::string banner_;
  int lines_ = 0;
};

std::string ReadTable(const fs::path& db_path, runner::TableFormat format) {
  auto db = runner::ResultsDb::Open(db_path, sqlite::Access::kReadOnly);
  return runner::FormatTable1(runner::BuildTable1(db->Summaries(), db->Context()), format);
}

runner::TableFormat FormatOf(const std::string& name) {
  const auto format = runner::ParseTableFormat(name == "markdown" ? "md" : name == "tex" ? "latex" : name);
  if (!format) throw InputError("unknown --format '" + name + "'; use md, csv or latex");
  return *format;
}

// Writes `text` to `path`, or to stdout when the path is empty.
void Emit(const std::string& text, const std::string& path) {
  if (path.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(path);
  if (!out || !(out << text)) throw InputError("cannot write '" + path + "'");
}

void RequireFile(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError("results database '" + path + "' does not exist");
}

class RunCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("run", "Run a benchmark suite (bench/suites/NAME.yaml or a file) into a results database, then print Table 1");
    cmd->add_option("suite", suite_, "Suite name under bench/suites/ (table1, smoke, ...) or a suite file")->required();
    cmd->add_option("--jobs,-j", jobs_, "Worker processes (default: the number of cores)");
    cmd->add_option("--shard", shard_, "Run shard K of N of the suite's streams, as K/N");
    cmd->add_option("--out,-o", out_, "Results database (default results/SUITE.db, or results/SUITE_shardKofN.db)");
    cmd->add_flag("--resume", resume_, "Continue a results database of this suite (its stored trials are kept)");
    cmd->add_flag("--retry-errors", retry_errors_,
                  "With --resume: run again the trials that ended in a transient LLM error (server down, timeout, rate limit, 5xx)");
    cmd->add_option("--video", video_, "Videos of trials: failures, all or none (default: the suite's)");
    cmd->add_option("--base-url", transport_.base_url,
                    "The OpenAI-compatible server of every variant (overrides the suite's llm.base_url; not part of the suite's identity)");
    cmd->add_option("--llm-cache", llm_cache_,
                    "The record/replay cache file of every variant (overrides llm.cache, e.g. one per shard; not part of the suite's identity)");
    cmd->add_flag("--quiet,-q", quiet_, "No progress output");
    cmd->add_option("--format", format_, "Format of the table printed at the end: md, csv or latex")->capture_default_str();
    return cmd;
  }

  int Run() override {
    runner::RunOptions options;
    runner::Suite suite = runner::LoadSuite(runner::FindSuite(suite_));
    transport_.cache_path = llm_cache_;
    runner::OverrideLlmTransport(suite, transport_);
    const runner::TableFormat format = FormatOf(format_);
    if (!shard_.empty()) {
      const std::size_t slash = shard_.find('/');
      try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        std::size_t used = 0;
        options.shard = std::stoi(shard_.substr(0, slash), &used);
        if (used != slash) throw std::invalid_argument("junk");
        options.shard_count = std::stoi(shard_.substr(slash + 1), &used);
        if (used != shard_.size() - slash - 1) throw std::invalid_argument("junk");
      } catch (const std::exception&) {
        throw InputError("--shard '" + shard_ + "' is not K/N (e.g. 2/4)");
      }
    }
    if (jobs_ < 0 || jobs_ > 256) throw InputError("--jobs " + std::to_string(jobs_) + " is out of range; expected 1..256 (0: the number of cores)");
    options.jobs = jobs_;
    if (!video_.empty()) {
      const auto policy = ValueOf(runner::kVideoPolicyNames, video_);
      if (!policy) throw InputError("unknown --video '" + video_ + "'; use " + NameList(runner::kVideoPolicyNames));
      options.video = *policy;
    }
    if (out_.empty()) {
      out_ = "results/" + suite.name +
             (options.shard_count > 1 ? "_shard" + std::to_string(options.shard) + "of" + std::to_string(options.shard_count) : "") + ".db";
      fs::create_directories("results");
    }
    options.out = out_;
    options.resume = resume_;
    options.retry_llm_errors = retry_errors_;
    options.command = CommandLine();
    ProgressPrinter printer(quiet_, "kecra run: suite " + suite.name + " (" + suite.path.string() + "), seed " + std::to_string(suite.seed) +
                                        " -> " + out_);
    options.on_progress = [&printer](const runner::Progress& p) { printer(p); };
    const runner::RunSummary summary = runner::RunSuite(suite, options);
    std::cerr << "kecra run: " << summary.written << " trials written" << (summary.already ? " (" + std::to_string(summary.already) + " were already there)" : "")
              << " in " << Clock(summary.wall_s) << ", worker peak RSS " << summary.worker_peak_rss_kb / 1024 << " MiB"
              << (summary.retried ? ", " + std::to_string(summary.retried) + " of them again after a transient LLM error" : "")
              << (summary.worker_deaths ? ", worker processes that died: " + std::to_string(summary.worker_deaths) : "")
              << "\n";
    if (summary.interrupted) {
      std::cerr << "kecra run: interrupted; continue with: kecra run " << suite_ << " --out " << out_ << " --resume\n";
      return 130;
    }
    std::cout << ReadTable(out_, format);
    return kExitOk;
  }

 private:
  std::string suite_, shard_, out_, video_, llm_cache_, format_ = "md";
  runner::LlmTransport transport_;
  int jobs_ = 0;
  bool resume_ = false, retry_errors_ = false, quiet_ = false;
};

// "9 streams, 18 trials, expected cost 26.4".
std::string Totals(const std::vector<runner::StreamSpec>& streams) {
  int trials = 0;
  double cost = 0.0;
  for (const runner::StreamSpec& s : streams) {
    trials += s.trials;
    cost += s.expected_cost;
  }
  return std::to_string(streams.size()) + " streams, " + std::to_string(trials) + " trials, expected cost " + Fixed(cost, 1);
}

// `kecra shards SUITE N`: how N shards would divide the suite, without running anything.
class ShardsCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("shards", "Show how a suite divides into N shards (whole streams, balanced by expected cost); runs nothing");
    cmd->add_option("suite", suite_, "Suite name under bench/suites/ or a suite file")->required();
    cmd->add_option("count", count_, "Number of shards")->required();
    return cmd;
  }
  int Run() override {
    const runner::Suite suite = runner::LoadSuite(runner::FindSuite(suite_));
    const std::vector<runner::StreamSpec> streams = runner::StreamsOf(suite);
    if (count_ < 1) throw InputError("shard count " + std::to_string(count_) + " is out of range; expected 1 to the number of streams");
    std::vector<std::vector<runner::StreamSpec>> shards;
    for (int k = 1; k <= count_; ++k) shards.push_back(runner::ShardOf(streams, k, count_));  // throws for a bad count
    std::cout << "suite " << suite.name << " (" << suite.path.string() << "): " << Totals(streams) << "; " << count_ << " shards\n";
    for (int k = 1; k <= count_; ++k) {
      const std::vector<runner::StreamSpec>& shard = shards[static_cast<std::size_t>(k - 1)];
      std::vector<std::string> labels;
      for (const runner::StreamSpec& s : shard) labels.push_back(s.label + " (" + std::to_string(s.trials) + ")");
      std::cout << "shard " << k << "/" << count_ << ": " << Totals(shard) << ": " << Join(labels, ", ") << "\n";
    }
    return kExitOk;
  }

 private:
  std::string suite_;
  int count_ = 1;
};

class MergeCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("merge", "Merge results databases (shards) into a new one");
    cmd->add_option("inputs", inputs_, "Results databases")->required();
    cmd->add_option("--out,-o", out_, "The merged database (a new file)")->required();
    cmd->add_flag("--force", force_, "Merge runs of different suites or builds");
    cmd->add_flag("--complete", complete_, "Refuse (and write nothing) unless every trial of the merged streams is there");
    return cmd;
  }
  int Run() override {
    const runner::MergeSummary s = runner::MergeResults(std::vector<fs::path>(inputs_.begin(), inputs_.end()), out_, force_, complete_);
    std::cout << "merged " << inputs_.size() << " databases into " << out_ << ": " << s.runs << " runs, " << s.trials << " trials, "
              << s.duplicates << " duplicate trials dropped";
    if (s.differing) std::cout << " (" << s.differing << " of them differ from the kept record beyond timings)";
    std::cout << "\n";
    if (!s.complete()) std::cout << "not complete: " << s.Gaps() << "\n";
    return kExitOk;
  }

 private:
  std::vector<std::string> inputs_;
  std::string out_;
  bool force_ = false, complete_ = false;
};

class TableCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("table", "Print Table 1 of a results database (success and mean steps with 95 % intervals, the paper's numbers beside)");
    cmd->add_option("results", db_, "Results database")->required();
    cmd->add_option("--format", format_, "md, csv or latex")->capture_default_str();
    cmd->add_option("--out,-o", out_, "Write to a file instead of stdout");
    return cmd;
  }
  int Run() override {
    RequireFile(db_);
    Emit(ReadTable(db_, FormatOf(format_)), out_);
    return kExitOk;
  }

 private:
  std::string db_, out_, format_ = "md";
};

class CompareCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("compare", "Compare results databases cell by cell against the first (and rank models)");
    cmd->add_option("results", dbs_, "Two or more results databases")->required()->expected(2, 64);
    cmd->add_option("--format", format_, "md, csv or latex")->capture_default_str();
    cmd->add_option("--out,-o", out_, "Write to a file instead of stdout");
    return cmd;
  }
  int Run() override {
    const runner::TableFormat format = FormatOf(format_);
    std::vector<runner::NamedResults> sets;
    for (const std::string& path : dbs_) {
      RequireFile(path);
      auto db = runner::ResultsDb::Open(path, sqlite::Access::kReadOnly);
      sets.push_back({fs::path(path).filename().string(), db->Context(), db->Summaries()});
    }
    Emit(runner::FormatComparison(sets, format), out_);
    return kExitOk;
  }

 private:
  std::vector<std::string> dbs_;
  std::string out_, format_ = "md";
};

class TrialsCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("trials", "List the trials of a results database with their status and reason");
    cmd->add_option("results", db_, "Results database")->required();
    cmd->add_option("--status", filter_.status, "Only this status (success, goal_not_met, step_cap, ...)");
    cmd->add_option("--category", filter_.category, "Only this category");
    cmd->add_option("--mode", filter_.mode, "Only this mode");
    cmd->add_flag("--records", records_,
                  "Print each trial as one JSON line without what differs between identical runs (timings, latencies, run ids): "
                  "two databases hold the same trials when these lines are equal");
    return cmd;
  }
  int Run() override {
    if (!filter_.status.empty() && !harness::ParseTrialStatus(filter_.status)) {
      throw InputError("unknown --status '" + filter_.status + "'; use " + NameList(harness::kTrialStatusNames));
    }
    RequireFile(db_);
    auto db = runner::ResultsDb::Open(db_, sqlite::Access::kReadOnly);
    int count = 0;
    if (records_) {
      for (const runner::StoredTrial& t : db->Trials(filter_)) {
        std::cout << nlohmann::json{{"stream", t.stream_key}, {"trial", t.result.trial_index}, {"record", runner::ComparableRecord(t.result)}}.dump()
                  << "\n";
      }
      return kExitOk;
    }
    for (const runner::StoredTrial& t : db->Trials(filter_)) {
      const harness::TrialResult& r = t.result;
      std::string detail = r.detail;
      if (detail.size() > 300) detail = detail.substr(0, 300) + "... (" + std::to_string(r.detail.size()) + " characters)";
      std::cout << StreamLabel(t.stream_key) << " t" << r.trial_index << "  " << r.label << "  " << harness::TrialStatusName(r.status)
                << ", " << r.steps << " steps, " << r.fixes << " fixes" << (t.video.empty() ? "" : ", video " + t.video) << "\n    \""
                << r.instruction << "\"\n    " << detail << "\n";
      ++count;
    }
    std::cout << count << " trials\n";
    return kExitOk;
  }

 private:
  std::string db_;
  runner::TrialFilter filter_;
  bool records_ = false;
};

class DemosCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand("demos", "Prompt-only demonstrations");
    cmd->require_subcommand(1);
    CLI::App* extract = cmd->add_subcommand("extract", "Extract demonstrations from the full system's successful one-execution episodes");
    extract->add_option("results", db_, "Results database")->required();
    extract->add_option("--out,-o", out_, "Demonstrations file to write (JSON)")->required();
    return cmd;
  }
  int Run() override {
    RequireFile(db_);
    auto db = runner::ResultsDb::Open(db_, sqlite::Access::kReadOnly);
    const harness::DemonstrationSet set = runner::ExtractDemonstrations(*db);
    harness::SaveDemonstrations(set, out_);
    std::cout << set.items.size() << " demonstrations (at most one per family) written to " << out_ << "\n";
    return kExitOk;
  }

 private:
  std::string db_, out_;
};

}  // namespace

std::unique_ptr<Command> MakeRunCommand() { return std::make_unique<RunCommand>(); }
std::unique_ptr<Command> MakeShardsCommand() { return std::make_unique<ShardsCommand>(); }
std::unique_ptr<Command> MakeMergeCommand() { return std::make_unique<MergeCommand>(); }
std::unique_ptr<Command> MakeTableCommand() { return std::make_unique<TableCommand>(); }
std::unique_ptr<Command> MakeCompareCommand() { return std::make_unique<CompareCommand>(); }
std::unique_ptr<Command> MakeTrialsCommand() { return std::make_unique<TrialsCommand>(); }
std::unique_ptr<Command> MakeDemosCommand() { return std::make_unique<DemosCommand>(); }

}  // namespace kecra::cli
