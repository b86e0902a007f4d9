#include "kecra/runner/run.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "kecra/core/error.hpp"
#include "kecra/core/log.hpp"
#include "kecra/core/stable_hash.hpp"
#include "kecra/core/text.hpp"
#include "kecra/harness/demonstrations.hpp"
#include "kecra/harness/trial.hpp"
#include "kecra/render/video.hpp"
#include "kecra/runner/results_db.hpp"
#include "kecra/scenario/table1.hpp"

namespace kecra::runner {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// ------------------------------------------------------------------ signals

volatile std::sig_atomic_t stop_requests = 0;  // parent: SIGINT/SIGTERM count; worker: SIGTERM seen

void CountStop(int) { stop_requests = stop_requests + 1; }

// Counts SIGINT and SIGTERM as stop requests and ignores SIGPIPE (a worker that died is seen
// through its pipe, not by a signal) while it lives; restores the previous handlers after.
class StopSignals {
 public:
  StopSignals() {
    stop_requests = 0;
    struct sigaction action {};
    action.sa_handler = CountStop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
    action.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &action, &old_pipe_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGPIPE, &old_pipe_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {}, old_pipe_ {};
};

// ------------------------------------------------------------------ pipes

// Writes all of `line` and a newline; false when the reader is gone.
bool WriteLine(int fd, const std::string& line) {
  const std::string text = line + "\n";
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads one line (blocking); nullopt at end of file.
std::optional<std::string> ReadLine(int fd, std::string& buffer) {
  for (;;) {
    if (const std::size_t newline = buffer.find('\n'); newline != std::string::npos) {
      std::string line = buffer.substr(0, newline);
      buffer.erase(0, newline + 1);
      return line;
    }
    char chunk[65536];
    const ssize_t n = ::read(fd, chunk, sizeof(chunk));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;
    buffer.append(chunk, static_cast<std::size_t>(n));
  }
}

// A file-name-safe stem for a trial's media (its video STEM.mp4, its checkpoint images in STEM/).
std::string MediaStem(const std::string& stream_key, int trial_index) {
  std::string name;
  for (char c : stream_key) name += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  name.erase(0, name.find_first_not_of('_'));  // a suite without variants: the key starts with '|'
  return name + "_t" + std::to_string(trial_index);
}

// ------------------------------------------------------------------ the worker process

constexpr int kVideoWidth = 320, kVideoHeight = 240;
constexpr int kVideoFrameStride = 2;  // every other executor frame (15 fps of simulated time)

// What a worker keeps across streams: the scene model, the workbench (renderers, perception,
// prompts) and, per settings, the chat backend; the Table 1 families; demonstrations files.
class Worker {
 public:
  Worker(const Suite& suite, fs::path db_path, fs::path video_dir, VideoPolicy video, int result_fd)
      : suite_(suite), db_path_(std::move(db_path)), video_dir_(std::move(video_dir)), video_(video), result_fd_(result_fd) {}

  // Runs every trial of `stream` the database does not hold yet; false when told to stop.
  bool RunStream(const StreamSpec& stream) {
    const SuiteVariant& variant = suite_.variants.at(static_cast<std::size_t>(stream.variant));
    Prepare(variant);
    const std::vector<scenario::Scenario>& families = Families(stream.category);
    std::unique_ptr<memory::EpisodeMemory> memory;
    harness::CellOptions cell;
    cell.mode = stream.mode;
    cell.oracle_perception = variant.oracle_perception;
    std::vector<StoredTrial> stored;  // in trial order
    {
      auto db = ResultsDb::Open(db_path_, sqlite::Access::kReadOnly);
      TrialFilter filter;
      filter.stream_key = stream.key;
      stored = db->Trials(filter);
    }
    std::set<int> done;
    for (const StoredTrial& t : stored) done.insert(t.result.trial_index);
    if (stream.mode == agent::AgentMode::kKecra) {
      memory = memory::OpenMemory(variant.memory, bench_->chat().embedder());
      cell.memory = memory.get();
    }
    // The stream's knowledge before trial `index`: its stored episodes of earlier trials,
    // remembered in trial order (the trials run now remember their own as they end).
    std::size_t remembered = 0;
    const auto remember_before = [&](int index) {
      for (; remembered < stored.size() && stored[remembered].result.trial_index < index; ++remembered) {
        const harness::TrialResult& t = stored[remembered].result;
        if (memory && t.episode) memory->Remember(t.thread_id, *t.episode);
      }
    };
    const harness::DemonstrationSet* demonstrations =
        stream.mode == agent::AgentMode::kPromptOnly && !variant.demonstrations.empty() ? &Demonstrations(variant.demonstrations) : nullptr;
    for (int index = stream.first; index < stream.first + stream.trials; ++index) {
      if (done.count(index)) continue;
      if (stop_requests) return false;
      remember_before(index);
      harness::TrialRequest request;
      request.spec = scenario::SelectTrial(families, index, suite_.seed);
      request.operator_seed = SeedFor(suite_.seed, request.spec.label);
      WriteLine(result_fd_, json{{"type", "start"}, {"stream", stream.key}, {"trial_index", index}, {"label", request.spec.label},
                                 {"scenario", request.spec.scenario->name}, {"instruction", request.spec.instruction},
                                 {"variant", request.spec.variant}, {"layout_seed", request.spec.layout_seed},
                                 {"model", bench_->chat().model_description()}}
                                .dump());
      harness::CellOptions options = cell;
      if (demonstrations) {
        options.demonstrations = harness::DemonstrationsFor(*demonstrations, scenario::CategoryName(stream.category),
                                                            request.spec.scenario->name, variant.demonstrations_per_prompt);
      }
      bench_->UseCheckpoints(":memory:");  // a fresh store per trial keeps the worker's memory flat
      std::unique_ptr<render::VideoRecorder> recorder;
      fs::path partial, final_video, images;
      if (video_ != VideoPolicy::kNone) {
        const std::string stem = MediaStem(stream.key, index);
        final_video = video_dir_ / (stem + ".mp4");
        partial = video_dir_ / (stem + ".partial.mp4");
        images = video_dir_ / stem;  // the checkpoint images, kept with the video
        std::error_code ignored;
        fs::remove_all(images, ignored);  // a trial re-run after a crash starts with none
        options.image_dir = images;
        recorder = std::make_unique<render::VideoRecorder>(bench_->RendererFor(kVideoWidth, kVideoHeight), partial, 30.0 / kVideoFrameStride);
        recorder->SetCaption(stream.label + " t" + std::to_string(index));
        options.executor.on_frame = [&recorder, frame = 0](const sim::SceneState& state) mutable {
          if (frame++ % kVideoFrameStride == 0) recorder->Record(state);
        };
      }
      const harness::TrialResult result = harness::RunTrial(*bench_, request, options);
      std::string video;
      if (recorder) {
        if (recorder->count() == 0) {
          // Nothing was executed (e.g. a step cap in the task dialogue): the video shows the
          // checkpoints' snapshots instead, a second each, in the order they were taken.
          std::vector<fs::path> stills;
          std::error_code ignored;
          for (const auto& entry : fs::directory_iterator(images, ignored)) stills.push_back(entry.path());
          std::sort(stills.begin(), stills.end(), [](const fs::path& a, const fs::path& b) {
            const std::string x = a.filename().string(), y = b.filename().string();
            return x.size() != y.size() ? x.size() < y.size() : x < y;  // confirm_tasks_2 before confirm_tasks_10
          });
          for (const fs::path& still : stills) recorder->Still(still, 1.0);
        }
        recorder->Hold(1.5, stream.label + " t" + std::to_string(index) + ": " + harness::TrialStatusName(result.status));
        recorder->Close();
        const bool keep = video_ == VideoPolicy::kAll || result.status != harness::TrialStatus::kSuccess;
        std::error_code ignored;
        if (keep && recorder->count() > 0 && fs::exists(partial)) {
          fs::rename(partial, final_video, ignored);
          video = fs::relative(final_video, db_path_.parent_path().empty() ? fs::path(".") : db_path_.parent_path(), ignored).string();
          if (video.empty()) video = final_video.string();
        } else {
          fs::remove(partial, ignored);
          fs::remove_all(images, ignored);
        }
      }
      if (!WriteLine(result_fd_, json{{"type", "trial"}, {"stream", stream.key}, {"video", video}, {"result", result}}.dump())) {
        _exit(3);  // the parent is gone
      }
    }
    return true;
  }

 private:
  // The workbench with the variant's chat backend (reopened when the settings change).
  void Prepare(const SuiteVariant& variant) {
    const harness::LlmSettings& l = variant.llm;
    const std::string settings = Join({l.backend, l.model, l.embedding_model, l.base_url, l.cache_path.string(),
                                       llm::CacheModeName(l.cache_mode), std::to_string(l.seed)}, "|");
    if (!bench_) {
      bench_ = std::make_unique<harness::Workbench>(sim::SceneModel::LoadDefault(), harness::ChatBackend::Open(variant.llm), ":memory:");
    } else if (settings != chat_settings_) {
      bench_->UseChat(harness::ChatBackend::Open(variant.llm));
    }
    chat_settings_ = settings;
  }

  const std::vector<scenario::Scenario>& Families(scenario::Category category) {
    auto& families = families_[category];
    if (families.empty()) families = scenario::LoadCategory(scenario::CategoryDir(category), bench_->scene());
    return families;
  }

  const harness::DemonstrationSet& Demonstrations(const fs::path& path) {
    auto& set = demonstrations_[path.string()];
    if (!set) set = std::make_unique<harness::DemonstrationSet>(harness::LoadDemonstrations(path));
    return *set;
  }

  const Suite& suite_;
  fs::path db_path_, video_dir_;
  VideoPolicy video_;
  int result_fd_;
  std::unique_ptr<harness::Workbench> bench_;
  std::string chat_settings_;
  std::map<scenario::Category, std::vector<scenario::Scenario>> families_;
  std::map<std::string, std::unique_ptr<harness::DemonstrationSet>> demonstrations_;
};

// The worker process's main loop: one stream index per line on `job_fd` until it closes.
[[noreturn]] void WorkerMain(const Suite& suite, const std::vector<StreamSpec>& streams, int job_fd, int result_fd, const fs::path& db,
                             const fs::path& video_dir, VideoPolicy video) {
  int status = 0;
  try {
    Worker worker(suite, db, video_dir, video, result_fd);
    std::string buffer;
    while (const auto line = ReadLine(job_fd, buffer)) {
      const std::size_t index = std::stoul(*line);
      const bool finished = worker.RunStream(streams.at(index));
      WriteLine(result_fd, json{{"type", "stream_end"}, {"stream", streams.at(index).key}, {"finished", finished}}.dump());
      if (!finished) break;
    }
  } catch (const std::exception& e) {
    WriteLine(result_fd, json{{"type", "error"}, {"message", e.what()}}.dump());
    status = 2;
  }
  _exit(status);  // never the parent's destructors or atexit handlers
}

// ------------------------------------------------------------------ the parent

struct WorkerHandle {
  pid_t pid = -1;
  int job_fd = -1;     // parent writes stream indices
  int result_fd = -1;  // parent reads messages
  std::string buffer;
  int stream = -1;     // the stream it runs (-1: idle)
  json in_flight;      // the "start" message of the trial it runs (null: none)
  bool stopping = false;
};

// Forks one worker. Everything the parent holds open stays unused in the child.
WorkerHandle Spawn(const Suite& suite, const std::vector<StreamSpec>& streams, const fs::path& db, const fs::path& video_dir,
                   VideoPolicy video, const std::vector<WorkerHandle>& others) {
  int jobs[2], results[2];
  if (pipe2(jobs, O_CLOEXEC) != 0 || pipe2(results, O_CLOEXEC) != 0) throw Error(std::string("cannot create a pipe: ") + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw Error(std::string("cannot start a worker process: ") + std::strerror(errno));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // a parent killed with -9 takes its workers along
    if (getppid() != parent) _exit(4);
    struct sigaction action {};
    action.sa_handler = SIG_IGN;  // Ctrl-C reaches the whole process group: the parent decides
    sigaction(SIGINT, &action, nullptr);
    action.sa_handler = SIG_DFL;  // a write to a parent that is gone ends the worker
    sigaction(SIGPIPE, &action, nullptr);
    action.sa_handler = CountStop;  // the parent's stop request: finish the trial in flight
    sigaction(SIGTERM, &action, nullptr);
    stop_requests = 0;
    for (const WorkerHandle& other : others) {
      if (other.job_fd >= 0) ::close(other.job_fd);
      if (other.result_fd >= 0) ::close(other.result_fd);
    }
    ::close(jobs[1]);
    ::close(results[0]);
    WorkerMain(suite, streams, jobs[0], results[1], db, video_dir, video);
  }
  ::close(jobs[0]);
  ::close(results[1]);
  WorkerHandle w;
  w.pid = pid;
  w.job_fd = jobs[1];
  w.result_fd = results[0];
  return w;
}

// The crash record of a trial whose worker process died while running it.
harness::TrialResult DeadWorkerRecord(const json& start, const StreamSpec& stream, int wait_status) {
  harness::TrialResult r;
  r.label = start.at("label").get<std::string>();
  r.thread_id = r.label;
  r.scenario = start.at("scenario").get<std::string>();
  r.category = scenario::CategoryName(stream.category);
  r.trial_index = start.at("trial_index").get<int>();
  r.variant = start.at("variant").get<int>();
  r.layout_seed = start.at("layout_seed").get<std::uint64_t>();
  r.instruction = start.at("instruction").get<std::string>();
  r.mode = agent::AgentModeName(stream.mode);
  r.model = start.at("model").get<std::string>();
  r.status = harness::TrialStatus::kCrash;
  r.detail = WIFSIGNALED(wait_status) ? "the worker process died of signal " + std::to_string(WTERMSIG(wait_status)) + " (" +
                                            strsignal(WTERMSIG(wait_status)) + ") during the trial"
                                      : "the worker process exited with status " + std::to_string(WEXITSTATUS(wait_status)) +
                                            " during the trial";
  return r;
}

// Checks that `db` may take this run: empty, or (with resume) holding runs of the same suite
// and build only.
void CheckResumable(ResultsDb& db, const Suite& suite, const RunOptions& options, const RunContext& context) {
  const std::int64_t trials = db.TrialCount();
  const std::vector<RunRecord> runs = db.Runs();
  if (!options.resume && (trials > 0 || !runs.empty())) {
    throw InputError(db.path().string() + " already holds " + std::to_string(trials) + " trials of " + std::to_string(runs.size()) +
                     " runs; pass --resume to continue it, or choose another --out");
  }
  const std::string hash = SuiteHash(suite);
  const std::string shard = std::to_string(options.shard) + "/" + std::to_string(options.shard_count);
  for (const RunRecord& run : runs) {
    if (run.suite_hash != hash) {
      throw InputError(db.path().string() + " holds a run of another suite ('" + run.suite_name + "', hash " + run.suite_hash.substr(0, 12) +
                       "; this one is '" + suite.name + "', " + hash.substr(0, 12) + "): results of different suites are not resumed");
    }
    if (run.context.revision != context.revision || run.context.build != context.build) {
      throw InputError(db.path().string() + " holds a run made by another build (" + run.context.revision + ", " + run.context.build +
                       "; this is " + context.revision + ", " + context.build + "): continue it with that build, or choose another --out");
    }
    if (run.shard != shard) {
      throw InputError(db.path().string() + " holds shard " + run.shard + " of the suite, not " + shard);
    }
  }
}

// Deletes the trials of `streams` that ended in a transient LLM error, with their videos and
// checkpoint images (`STEM.mp4` and `STEM/` beside the database); returns how many.
int RemoveTransientLlmErrors(ResultsDb& db, const std::vector<StreamSpec>& streams) {
  int removed = 0;
  const fs::path folder = db.path().parent_path();
  for (const StreamSpec& s : streams) {
    for (const int index : db.TransientLlmErrorTrials(s.key)) {
      const std::string video = db.RemoveTrial(s.key, index);
      if (!video.empty()) {
        fs::path file = fs::path(video).is_absolute() ? fs::path(video) : folder / video;
        std::error_code ignored;
        fs::remove(file, ignored);
        fs::remove_all(file.replace_extension(), ignored);
      }
      Log().info("{} t{}: ended in a transient LLM error; it runs again", s.label, index);
      ++removed;
    }
  }
  return removed;
}

}  // namespace

RunSummary RunSuite(const Suite& suite, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<StreamSpec> streams = ShardOf(StreamsOf(suite), options.shard, options.shard_count);
  if (options.out.empty()) throw InputError("no results database given (--out)");
  if (options.out.has_parent_path() && !fs::is_directory(options.out.parent_path())) {
    throw InputError("cannot write " + options.out.string() + ": no folder " + options.out.parent_path().string());
  }
  const VideoPolicy video = options.video.value_or(suite.video);
  fs::path video_dir = options.out;
  video_dir.replace_extension();
  video_dir += "_videos";
  const RunContext context = RunContext::Current(options.command);
  if (options.retry_llm_errors && !options.resume) {
    throw InputError("--retry-errors re-runs trials of a results database that is continued: pass --resume too");
  }

  RunSummary summary;
  std::vector<StreamProgress> progress;
  {  // checked and read before any worker exists; the workers open their own connections
    auto db = ResultsDb::Open(options.out);
    CheckResumable(*db, suite, options, context);
    db->AddStreams(suite, streams);
    if (options.retry_llm_errors) summary.retried = RemoveTransientLlmErrors(*db, streams);
    for (const StreamSpec& s : streams) {
      StreamProgress p;
      p.key = s.key;
      p.label = s.label;
      p.total = s.trials;
      TrialFilter filter;
      filter.stream_key = s.key;
      for (const StoredTrial& t : db->Trials(filter)) {
        ++p.done;
        p.successes += t.result.status == harness::TrialStatus::kSuccess;
      }
      summary.already += p.done;
      summary.total += p.total;
      progress.push_back(p);
    }
  }
  if (video != VideoPolicy::kNone) fs::create_directories(video_dir);
  std::deque<int> queue;  // streams with work left, most expensive first
  std::vector<int> order(streams.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return streams[a].expected_cost > streams[b].expected_cost; });
  double cost_left = 0.0;  // expected cost of the trials still to run
  for (int i : order) {
    const StreamProgress& p = progress[static_cast<std::size_t>(i)];
    const double per_trial = streams[i].expected_cost / std::max(1, streams[i].trials);
    cost_left += per_trial * (p.total - p.done);
    if (p.done < p.total) queue.push_back(i);
  }
  const double cost_at_start = cost_left;

  const StopSignals signals;
  auto db = ResultsDb::Open(options.out);
  summary.run_id = db->BeginRun(suite, std::to_string(options.shard) + "/" + std::to_string(options.shard_count), context);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, std::min<int>(options.jobs > 0 ? options.jobs : cores, static_cast<int>(queue.size())));
  std::vector<WorkerHandle> workers;
  const auto assign = [&](WorkerHandle& w) {
    if (queue.empty() || stop_requests) {
      if (w.job_fd >= 0) ::close(w.job_fd);  // no more work: the worker exits
      w.job_fd = -1;
      w.stream = -1;
      return;
    }
    w.stream = queue.front();
    queue.pop_front();
    progress[static_cast<std::size_t>(w.stream)].running = true;
    WriteLine(w.job_fd, std::to_string(w.stream));
  };
  for (int j = 0; j < jobs && !queue.empty(); ++j) {
    workers.push_back(Spawn(suite, streams, options.out, video_dir, video, workers));
    assign(workers.back());
  }
  const auto report = [&](const std::string& last) {
    if (!options.on_progress) return;
    Progress p;
    for (const StreamProgress& s : progress) {
      p.done += s.done;
      p.total += s.total;
    }
    p.written_now = summary.written;
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cost_done_now = cost_at_start - cost_left;
    if (cost_done_now > 0) p.eta_s = p.elapsed_s * cost_left / cost_done_now;
    p.streams = progress;
    p.last = last;
    options.on_progress(p);
  };
  report("");
  bool stop_sent = false, hard_stop = false;
  std::string worker_error;
  while (!workers.empty()) {
    if (stop_requests && !stop_sent) {
      stop_sent = true;
      queue.clear();
      for (WorkerHandle& w : workers) kill(w.pid, SIGTERM);
      Log().warn("stopping: the trials in flight finish and are written (Ctrl-C again to stop at once)");
    }
    if (stop_requests > 1 && !hard_stop) {
      hard_stop = true;  // the trials in flight are lost, not recorded as crashes
      for (WorkerHandle& w : workers) kill(w.pid, SIGKILL);
    }
    std::vector<pollfd> fds;
    for (const WorkerHandle& w : workers) fds.push_back({w.result_fd, POLLIN, 0});
    const int ready = poll(fds.data(), fds.size(), 500);
    if (ready < 0 && errno != EINTR) throw Error(std::string("poll: ") + std::strerror(errno));
    for (std::size_t k = 0; k < workers.size(); ++k) {
      if (ready <= 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      WorkerHandle& w = workers[k];
      char chunk[65536];
      const ssize_t n = ::read(w.result_fd, chunk, sizeof(chunk));
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        w.buffer.append(chunk, static_cast<std::size_t>(n));
        std::size_t newline;
        while ((newline = w.buffer.find('\n')) != std::string::npos) {
          const json message = json::parse(w.buffer.substr(0, newline));
          w.buffer.erase(0, newline + 1);
          const std::string type = message.at("type").get<std::string>();
          if (type == "start") {
            w.in_flight = message;
          } else if (type == "trial") {
            const harness::TrialResult result = message.at("result").get<harness::TrialResult>();
            const StreamSpec& s = streams[static_cast<std::size_t>(w.stream)];
            if (db->WriteTrial(summary.run_id, s.key, suite.variants[static_cast<std::size_t>(s.variant)].name, result,
                               message.at("video").get<std::string>())) {
              ++summary.written;
              StreamProgress& p = progress[static_cast<std::size_t>(w.stream)];
              ++p.done;
              p.successes += result.status == harness::TrialStatus::kSuccess;
              cost_left -= s.expected_cost / std::max(1, s.trials);
            }
            w.in_flight = nullptr;
            char seconds[32];
            std::snprintf(seconds, sizeof(seconds), "%.1f s", result.timings.total_s);
            report(s.label + " t" + std::to_string(result.trial_index) + " " + harness::TrialStatusName(result.status) + ", " +
                   std::to_string(result.steps) + " steps, " + seconds);
          } else if (type == "stream_end") {
            progress[static_cast<std::size_t>(w.stream)].running = false;
            if (!message.at("finished").get<bool>()) w.stopping = true;
            assign(w);
          } else if (type == "error") {
            worker_error = message.at("message").get<std::string>();
          }
        }
        continue;
      }
      // The worker closed its end: it exited (done, stopped, or died).
      int status = 0;
      waitpid(w.pid, &status, 0);
      ::close(w.result_fd);
      if (w.job_fd >= 0) ::close(w.job_fd);
      const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (!clean && w.stream >= 0) {
        ++summary.worker_deaths;
        const StreamSpec& s = streams[static_cast<std::size_t>(w.stream)];
        progress[static_cast<std::size_t>(w.stream)].running = false;
        if (!worker_error.empty()) {
          for (WorkerHandle& other : workers) kill(other.pid, SIGTERM);
          stop_requests = stop_requests + 1;
        } else {
          if (!w.in_flight.is_null() && !hard_stop) {  // a crash record for the trial it died in
            const harness::TrialResult crash = DeadWorkerRecord(w.in_flight, s, status);
            if (db->WriteTrial(summary.run_id, s.key, suite.variants[static_cast<std::size_t>(s.variant)].name, crash, "")) {
              ++summary.written;
              ++progress[static_cast<std::size_t>(w.stream)].done;
              cost_left -= s.expected_cost / std::max(1, s.trials);
            }
            report(s.label + " t" + std::to_string(crash.trial_index) + " crash: " + crash.detail);
          }
          if (!stop_requests) queue.push_front(w.stream);  // the stream goes on in a new worker
        }
      }
      workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(k));
      if (!queue.empty() && !stop_requests && static_cast<int>(workers.size()) < jobs) {
        workers.push_back(Spawn(suite, streams, options.out, video_dir, video, workers));
        assign(workers.back());
      }
      break;  // the handles moved: poll again
    }
  }
  summary.interrupted = stop_requests > 0;
  struct rusage usage {};
  if (getrusage(RUSAGE_CHILDREN, &usage) == 0) summary.worker_peak_rss_kb = usage.ru_maxrss;
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  db->EndRun(summary.run_id, !worker_error.empty() ? "failed" : summary.interrupted ? "interrupted" : "finished");
  if (!worker_error.empty()) throw Error("a worker could not run its stream: " + worker_error);
  return summary;
}

}  // namespace kecra::runner
