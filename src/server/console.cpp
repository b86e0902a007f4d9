#include "kecra/server/console.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <functional>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "job_worker.hpp"
#include "kecra/agent/agent.hpp"
#include "kecra/core/build_info.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/log.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/stable_hash.hpp"
#include "kecra/core/text.hpp"
#include "kecra/harness/trial.hpp"
#include "kecra/perception/overlay.hpp"
#include "kecra/render/image_io.hpp"
#include "kecra/scenario/scenario.hpp"
#include "kecra/server/api_error.hpp"

namespace kecra::server {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kMetadataTag = "kecra serve";  // metadata["made_by"] of the console's threads

std::string Quoted(const std::string& text) { return "'" + text + "'"; }

// What a pending node does, in words (the activity of a busy thread).
std::string NodeActivity(const std::string& node) {
  if (node == "plan_tasks") return "planning sub-tasks";
  if (node == "generate_poses") return "generating poses";
  if (node == "pose_fix") return "fixing the poses";
  if (node == "execute") return "executing the poses";
  if (node == "prompt_only") return "planning poses";
  if (node == "confirm_tasks" || node == "confirm_poses") return "taking in the answer";
  return "running " + node;
}

// The request body's fields must be among `allowed`; throws ApiError 400 naming the first other.
void CheckFields(const json& request, const std::vector<std::string>& allowed) {
  if (!request.is_object()) throw ApiError(400, std::string("the request body must be a JSON object, not ") + request.type_name());
  for (const auto& field : request.items()) {
    if (std::find(allowed.begin(), allowed.end(), field.key()) == allowed.end()) {
      throw ApiError(400, "unknown field " + Quoted(field.key()) + "; expected " + Join(allowed, ", "));
    }
  }
}

// A required or optional text field, trimmed, of 1 to `max_bytes` bytes.
std::optional<std::string> TextField(const json& request, const char* key, std::size_t max_bytes, bool required) {
  if (!request.contains(key)) {
    if (required) throw ApiError(400, std::string("the field '") + key + "' is missing");
    return std::nullopt;
  }
  const json& value = request[key];
  if (!value.is_string()) throw ApiError(400, std::string("the field '") + key + "' must be a string, not " + value.type_name());
  std::string text = Trim(value.get<std::string>());
  if (text.empty()) throw ApiError(400, std::string("the field '") + key + "' is empty");
  if (text.size() > max_bytes) {
    throw ApiError(400, std::string("the field '") + key + "' has " + std::to_string(text.size()) + " bytes; at most " +
                            std::to_string(max_bytes) + " are allowed");
  }
  return text;
}

// The operator's answer in a request: {"approve": true} or {"correction": "..."}; nothing when
// neither is given and `required` is false.
std::optional<dialogue::OperatorAnswer> AnswerOf(const json& request, bool required) {
  const bool approve = request.contains("approve");
  const std::optional<std::string> correction = TextField(request, "correction", kMaxCorrectionBytes, false);
  if (approve && correction) throw ApiError(400, "give either 'approve' or 'correction', not both");
  if (approve) {
    if (request["approve"] != true) throw ApiError(400, "'approve' must be true (send a correction to disagree), not " + request["approve"].dump());
    return dialogue::OperatorAnswer::Approve();
  }
  if (correction) return dialogue::OperatorAnswer::Correct(*correction);
  if (required) throw ApiError(400, "the answer needs 'approve': true or a 'correction' in words");
  return std::nullopt;
}

std::int64_t CheckpointIdOf(const json& request) {
  if (!request.contains("checkpoint_id")) throw ApiError(400, "the field 'checkpoint_id' is missing");
  const json& value = request["checkpoint_id"];
  if (!value.is_number_integer() || value.get<std::int64_t>() <= 0) {
    throw ApiError(400, "'checkpoint_id' must be a positive integer, not " + value.dump());
  }
  return value.get<std::int64_t>();
}

// The review as the page shows it; `state` is the checkpoint's (for the environment after an
// execution, which a pose review does not carry).
json ReviewJson(const agent::CheckpointReview& review, const json& state) {
  if (review.kind == agent::CheckpointReview::Kind::kTasks) {
    const dialogue::TaskReview& r = review.task_review;
    return {{"kind", "tasks"},       {"checkpoint_id", r.checkpoint_id}, {"round", r.round},
            {"instruction", r.instruction}, {"environment", r.environment}, {"tasks", r.tasks},
            {"poses", json::array()}, {"execution", nullptr},            {"message", review.message}};
  }
  const dialogue::PoseReview& r = review.pose_review;
  return {{"kind", "poses"},        {"checkpoint_id", r.checkpoint_id}, {"round", r.round},
          {"instruction", r.instruction}, {"environment", state.value("environment", "")}, {"tasks", r.tasks},
          {"poses", r.poses},       {"execution", r.execution},          {"message", review.message}};
}

// The state as the page shows it: without the LLM messages (large, and not the operator's).
json StateForPage(json state) {
  if (!state.is_object()) return json::object();
  const std::size_t calls = state.contains("llm_calls") && state["llm_calls"].is_array() ? state["llm_calls"].size() : 0;
  state.erase("pose_conversation");
  state["llm_calls"] = calls;
  return state;
}

// A new thread id: "web-" and the UTC time, with a counter when one exists already.
std::string NewThreadId(graph::Checkpointer& checkpoints) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &utc);
  std::string id = std::string("web-") + stamp;
  for (int n = 2; checkpoints.HasThread(id) || checkpoints.ThreadMetadata(id); ++n) {
    id = std::string("web-") + stamp + "-" + std::to_string(n);
  }
  return id;
}

}  // namespace

// The console's record of one thread, beside what the checkpoint store holds.
struct Console::Live {
  std::string scenario;       // its scenario's name (the default for threads the console did not start)
  agent::AgentMode mode = agent::AgentMode::kKecra;
  std::uint64_t seed = 0;
  std::unique_ptr<harness::Cell> cell;  // on the agent worker only; null until needed
  std::uint64_t last_use = 0;
  bool busy = false;
  std::string activity;  // what the queued or running step does, in words
  std::string motion;    // while executing: how much motion has been simulated
  std::string error;     // the last step's failure (empty when it went well)
};

// What the history needs of a checkpoint, read once (checkpoints never change).
struct Console::Digest {
  int steps = 0;
  std::size_t answers = 0;
  json last_answer;  // "approve", the correction, or null (an answer that was ignored)
  std::string instruction;
  agent::AgentMode mode = agent::AgentMode::kKecra;
};

// The viewer's own world and renderers (viewer worker only).
struct Console::Viewer {
  explicit Viewer(const sim::SceneModel& scene) : world(scene), perceiver(perception::Perceiver::CreateDefault()) {}
  sim::SceneState world;
  std::map<std::pair<int, int>, std::unique_ptr<render::Renderer>> renderers;
  std::unique_ptr<perception::Perceiver> perceiver;
};

Console::Console(harness::Workbench& bench, ConsoleOptions options)
    : bench_(bench), checkpoints_(bench.checkpoints()), options_(std::move(options)) {
  const fs::path default_file = scenario::FindScenario(options_.scenario);
  auto loaded = std::make_unique<scenario::Scenario>(scenario::LoadScenario(default_file, bench_.scene()));
  default_scenario_ = loaded->name;
  scenarios_[default_scenario_] = std::move(loaded);
  scenario_files_[default_scenario_] = default_file;
  const fs::path model = scenario::ScenarioModelPath(default_file);
  std::error_code ignored;
  for (const auto& entry : fs::directory_iterator(DataDir() / "scenarios", ignored)) {
    if (entry.path().extension() != ".yaml" || scenario_files_.count(entry.path().stem().string())) continue;
    try {
      if (scenario::ScenarioModelPath(entry.path()) == model) scenario_files_[entry.path().stem().string()] = entry.path();
    } catch (const Error& e) {
      Log().warn("kecra serve: scenario {} is not offered: {}", entry.path().string(), e.what());
    }
  }
  for (const auto& [name, file] : scenario_files_) scenario_names_.push_back(name);
  viewer_ = std::make_unique<Viewer>(bench_.scene());
  viewer_worker_ = std::make_unique<JobWorker>();
  agent_worker_ = std::make_unique<JobWorker>();
}

Console::~Console() {
  agent_worker_.reset();  // runs what is queued: the steps' checkpoints are written
  viewer_worker_.reset();
  std::lock_guard<std::mutex> lock(mutex_);
  live_.clear();  // the cells, after the worker that used them stopped
}

json Console::Info() const {
  json modes = json::array();
  for (const auto& entry : agent::kAgentModeNames) modes.push_back(entry.name);
  return {{"version", build_info::kVersion},
          {"scenario", default_scenario_},
          {"scenarios", scenario_names_},
          {"modes", modes},
          {"mode", agent::AgentModeName(options_.cell.mode)},
          {"model", options_.model},
          {"memory", options_.cell.memory != nullptr}};
}

const scenario::Scenario& Console::ScenarioNamed(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = scenarios_.find(name);
  if (found == scenarios_.end()) {
    const auto file = scenario_files_.find(name);
    if (file == scenario_files_.end()) {
      throw ApiError(400, "unknown scenario " + Quoted(name) + "; expected one of " + Join(scenario_names_, ", "));
    }
    found = scenarios_.emplace(name, std::make_unique<scenario::Scenario>(scenario::LoadScenario(file->second, bench_.scene())))
                .first;
  }
  return *found->second;
}

void Console::RequireThread(const std::string& thread_id) {
  if (!checkpoints_.HasThread(thread_id)) {
    throw ApiError(404, "thread " + Quoted(thread_id) + " does not exist in " + checkpoints_.path().string());
  }
}

Console::Live& Console::LiveLocked(const std::string& thread_id) {
  auto found = live_.find(thread_id);
  if (found != live_.end()) return *found->second;
  auto live = std::make_unique<Live>();
  live->scenario = default_scenario_;
  live->seed = options_.layout_seed;
  const std::optional<json> metadata = checkpoints_.ThreadMetadata(thread_id);
  if (metadata && metadata->value("made_by", "") == kMetadataTag) {
    live->scenario = metadata->value("scenario", default_scenario_);
    live->seed = metadata->value("seed", options_.layout_seed);
    live->mode = agent::ParseAgentMode(metadata->value("mode", "kecra"));
  } else {  // a thread of `kecra chat` or `kecra trial`: its mode is in its state
    const std::vector<graph::CheckpointInfo> history = checkpoints_.History(thread_id);
    live->mode = DigestOf(history.front().checkpoint_id).mode;
  }
  return *live_.emplace(thread_id, std::move(live)).first->second;
}

const Console::Digest& Console::DigestOf(std::int64_t checkpoint_id) {
  auto found = digests_.find(checkpoint_id);
  if (found != digests_.end()) return *found->second;
  const graph::Checkpoint checkpoint = checkpoints_.Get(checkpoint_id);
  auto digest = std::make_unique<Digest>();
  const json& state = checkpoint.state;
  digest->steps = state.value("steps", 0);
  digest->instruction = state.value("instruction", "");
  digest->mode = agent::ParseAgentMode(state.value("mode", "kecra"));
  if (state.contains("answers") && state["answers"].is_array() && !state["answers"].empty()) {
    const json& last = state["answers"].back();
    digest->answers = state["answers"].size();
    if (!last.value("ignored", false)) {
      digest->last_answer = last.value("approved", false) ? json("approve") : json(last.value("correction", ""));
    }
  }
  return *digests_.emplace(checkpoint_id, std::move(digest)).first->second;
}

json Console::HistoryRow(const graph::CheckpointInfo& info, bool on_branch) {
  const Digest& digest = DigestOf(info.checkpoint_id);
  json answer = nullptr;  // the operator's answer this checkpoint's step took in
  if (info.parent_id && digest.answers > DigestOf(*info.parent_id).answers) answer = digest.last_answer;
  return {{"checkpoint_id", info.checkpoint_id},
          {"parent_id", info.parent_id ? json(*info.parent_id) : json(nullptr)},
          {"node", info.node},
          {"status", graph::CheckpointStatusName(info.status)},
          {"step_count", info.step_count},
          {"steps", digest.steps},
          {"created_at", info.created_at},
          {"on_branch", on_branch},
          {"answer", answer}};
}

json Console::SummaryOf(const std::string& thread_id, const std::vector<graph::CheckpointInfo>& history) {
  Live& live = LiveLocked(thread_id);
  const graph::CheckpointInfo& latest = history.back();
  const Digest& digest = DigestOf(latest.checkpoint_id);
  std::string status;
  std::string activity;
  if (live.busy) {
    status = "running";
    activity = live.activity;
    if (latest.status == graph::CheckpointStatus::kPending) activity = NodeActivity(latest.node);
    if (!live.motion.empty() && latest.node == "execute") activity += " (" + live.motion + ")";
  } else if (latest.status == graph::CheckpointStatus::kInterrupted) {
    status = latest.node == "confirm_tasks" ? "awaiting_tasks" : "awaiting_poses";
  } else if (latest.status == graph::CheckpointStatus::kEnded) {
    status = "ended";
  } else if (latest.status == graph::CheckpointStatus::kStepCap) {
    status = "step_cap";
  } else {
    status = live.error.empty() ? "stopped" : "failed";
  }
  return {{"id", thread_id},
          {"instruction", digest.instruction},
          {"scenario", live.scenario},
          {"mode", agent::AgentModeName(live.mode)},
          {"status", status},
          {"checkpoint_id", latest.checkpoint_id},
          {"steps", digest.steps},
          {"busy", live.busy},
          {"activity", activity},
          {"updated_at", latest.created_at}};
}

json Console::Summary(const std::string& thread_id) {
  RequireThread(thread_id);
  const std::vector<graph::CheckpointInfo> history = checkpoints_.History(thread_id);
  std::lock_guard<std::mutex> lock(mutex_);
  return SummaryOf(thread_id, history);
}

json Console::Threads() {
  std::vector<std::string> ids = checkpoints_.Threads();
  std::reverse(ids.begin(), ids.end());
  json threads = json::array();
  for (const std::string& id : ids) {
    if (threads.size() >= 500) break;  // the newest 500
    const std::vector<graph::CheckpointInfo> history = checkpoints_.History(id);
    std::lock_guard<std::mutex> lock(mutex_);
    threads.push_back(SummaryOf(id, history));
  }
  return {{"threads", threads}};
}

json Console::Thread(const std::string& thread_id) {
  RequireThread(thread_id);
  const std::vector<graph::CheckpointInfo> history = checkpoints_.History(thread_id);
  const graph::Checkpoint latest = checkpoints_.Get(history.back().checkpoint_id);
  const std::vector<std::int64_t> lineage = checkpoints_.Lineage(latest.info.checkpoint_id);
  const std::optional<json> metadata = checkpoints_.ThreadMetadata(thread_id);
  std::lock_guard<std::mutex> lock(mutex_);
  json view = SummaryOf(thread_id, history);
  const Live& live = LiveLocked(thread_id);
  view["error"] = live.error;
  view["review"] = nullptr;
  if (!live.busy && latest.info.status == graph::CheckpointStatus::kInterrupted) {
    view["review"] =
        ReviewJson(agent::ReviewAt(thread_id, latest.info.checkpoint_id, latest.state, latest.interrupt), latest.state);
  }
  json rows = json::array();
  for (const graph::CheckpointInfo& info : history) {
    rows.push_back(HistoryRow(info, std::find(lineage.begin(), lineage.end(), info.checkpoint_id) != lineage.end()));
  }
  view["history"] = rows;
  view["state"] = StateForPage(latest.state);
  view["outcome"] = nullptr;
  if (latest.info.status == graph::CheckpointStatus::kEnded || latest.info.status == graph::CheckpointStatus::kStepCap) {
    json outcome = {{"status", latest.state.value("status", latest.info.status == graph::CheckpointStatus::kStepCap ? "step_cap" : "")},
                    {"detail", latest.state.value("detail", "")},
                    {"steps", latest.state.value("steps", 0)},
                    {"fixes", latest.state.value("fixes", 0)},
                    {"llm_calls", view["state"]["llm_calls"]},
                    {"goal", nullptr}};
    const std::string key = std::to_string(latest.info.checkpoint_id);
    if (metadata && metadata->contains("outcomes") && (*metadata)["outcomes"].contains(key)) {
      outcome["goal"] = (*metadata)["outcomes"][key];
    }
    view["outcome"] = outcome;
  }
  return view;
}

graph::Checkpoint Console::CheckpointOfThread(const std::string& thread_id, std::int64_t checkpoint_id) {
  RequireThread(thread_id);
  graph::Checkpoint checkpoint;
  try {
    checkpoint = checkpoints_.Get(checkpoint_id);
  } catch (const InputError& e) {
    throw ApiError(404, e.what());
  }
  if (checkpoint.info.thread_id != thread_id) {
    throw ApiError(404, "checkpoint " + std::to_string(checkpoint_id) + " belongs to thread " +
                            Quoted(checkpoint.info.thread_id) + ", not to " + Quoted(thread_id));
  }
  return checkpoint;
}

json Console::Checkpoint(const std::string& thread_id, std::int64_t checkpoint_id) {
  const graph::Checkpoint checkpoint = CheckpointOfThread(thread_id, checkpoint_id);
  const std::vector<std::int64_t> lineage = checkpoints_.Lineage(checkpoints_.History(thread_id).back().checkpoint_id);
  std::lock_guard<std::mutex> lock(mutex_);
  json view = HistoryRow(checkpoint.info, std::find(lineage.begin(), lineage.end(), checkpoint_id) != lineage.end());
  view["review"] = checkpoint.info.status == graph::CheckpointStatus::kInterrupted
                       ? ReviewJson(agent::ReviewAt(thread_id, checkpoint_id, checkpoint.state, checkpoint.interrupt),
                                    checkpoint.state)
                       : json(nullptr);
  view["state"] = StateForPage(checkpoint.state);
  return view;
}

std::vector<graph::CheckpointInfo> Console::CheckpointsAfter(const std::string& thread_id, std::int64_t after) {
  std::vector<graph::CheckpointInfo> newer;
  for (graph::CheckpointInfo& info : checkpoints_.History(thread_id)) {
    if (info.checkpoint_id > after) newer.push_back(std::move(info));
  }
  return newer;
}

json Console::Start(const json& request) {
  CheckFields(request, {"instruction", "scenario", "mode", "seed"});
  const std::string instruction = *TextField(request, "instruction", kMaxInstructionBytes, true);
  const std::string scenario = request.contains("scenario") ? *TextField(request, "scenario", 200, true) : default_scenario_;
  ScenarioNamed(scenario);  // 400 for an unknown one, before anything is stored
  agent::AgentMode mode = options_.cell.mode;
  if (request.contains("mode")) {
    const std::string name = *TextField(request, "mode", 40, true);
    const auto parsed = ValueOf(agent::kAgentModeNames, name);
    if (!parsed) throw ApiError(400, "unknown mode " + Quoted(name) + "; expected " + NameList(agent::kAgentModeNames));
    mode = *parsed;
  }
  if (mode == agent::AgentMode::kKecra && options_.cell.memory == nullptr) {
    throw ApiError(400, "this server has no long-term memory (it was started in mode " +
                            std::string(agent::AgentModeName(options_.cell.mode)) + "); start it in mode kecra for threads in that mode");
  }
  std::uint64_t seed = options_.layout_seed;
  if (request.contains("seed")) {
    if (!request["seed"].is_number_unsigned()) throw ApiError(400, "'seed' must be a non-negative integer, not " + request["seed"].dump());
    seed = request["seed"].get<std::uint64_t>();
  }

  std::string thread_id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    thread_id = NewThreadId(checkpoints_);
    auto live = std::make_unique<Live>();
    live->scenario = scenario;
    live->mode = mode;
    live->seed = seed;
    live->busy = true;
    live->activity = "perceiving the scene and planning sub-tasks";
    live_[thread_id] = std::move(live);
    // Written before the first step, so that a server killed during it still knows the thread;
    // under the lock, so that a start at the same moment sees the id taken.
    checkpoints_.SetThreadMetadata(thread_id, {{"made_by", kMetadataTag},
                                               {"scenario", scenario},
                                               {"mode", agent::AgentModeName(mode)},
                                               {"seed", seed},
                                               {"instruction", instruction}});
  }
  int failure_status = 0;
  std::string failure;
  try {
    agent_worker_->Run([&] {
      harness::Cell& cell = CellFor(thread_id);
      JudgeIfEnded(thread_id, cell, cell.agent().Start(thread_id, instruction));
    });
  } catch (const InputError& e) {  // the instruction names nothing on the table: nothing was run
    failure_status = 400;
    failure = e.what();
  } catch (const std::exception& e) {
    failure_status = 500;
    failure = e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Live& live = *live_[thread_id];
    live.busy = false;
    live.activity.clear();
    live.error = failure;
    if (failure_status != 0 && !checkpoints_.HasThread(thread_id)) {  // it never started: nothing of it is kept
      live_.erase(thread_id);
      checkpoints_.ForgetThreadMetadata(thread_id);
      throw ApiError(failure_status, failure);
    }
  }
  return Thread(thread_id);
}

harness::Cell& Console::CellFor(const std::string& thread_id) {
  std::string scenario;
  std::uint64_t seed = 0;
  agent::AgentMode mode = agent::AgentMode::kKecra;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Live& live = LiveLocked(thread_id);
    live.last_use = ++use_counter_;
    if (live.cell) return *live.cell;
    scenario = live.scenario;
    seed = live.seed;
    mode = live.mode;
    // Keep at most kMaxLiveCells cells: drop the least recently used (the agent worker, which
    // alone uses cells, is here, so none is in use).
    std::vector<std::pair<std::uint64_t, Live*>> with_cells;
    for (auto& [id, other] : live_) {
      if (other->cell && id != thread_id) with_cells.emplace_back(other->last_use, other.get());
    }
    std::sort(with_cells.begin(), with_cells.end());
    for (std::size_t i = 0; i + kMaxLiveCells <= with_cells.size(); ++i) with_cells[i].second->cell.reset();
  }
  const scenario::Scenario& setting = ScenarioNamed(scenario);
  harness::CellOptions options = options_.cell;
  options.mode = mode;
  if (mode != agent::AgentMode::kKecra) options.memory = nullptr;
  options.executor.on_frame = [this, thread_id, last = -1.0](const sim::SceneState& world) mutable {
    if (world.time() - last < 0.25) return;  // a few updates per simulated second
    last = world.time();
    char motion[48];
    std::snprintf(motion, sizeof motion, "%.1f s of motion simulated", world.time());
    std::lock_guard<std::mutex> lock(mutex_);
    LiveLocked(thread_id).motion = motion;
  };
  auto cell = std::make_unique<harness::Cell>(bench_, setting, seed, options);
  std::lock_guard<std::mutex> lock(mutex_);
  Live& live = LiveLocked(thread_id);
  live.cell = std::move(cell);
  return *live.cell;
}

void Console::JudgeIfEnded(const std::string& thread_id, harness::Cell& cell, const graph::RunOutcome& outcome) {
  if (outcome.status == graph::RunStatus::kInterrupted) return;
  std::optional<json> metadata = checkpoints_.ThreadMetadata(thread_id);
  if (!metadata || metadata->value("made_by", "") != kMetadataTag) return;  // not the console's: its goal is not known here
  const harness::Judgement judged = harness::JudgeEpisode(cell, cell.agent().ResultOf(outcome));
  json verdicts = json::array();
  for (const harness::GoalVerdict& verdict : judged.verdicts) {
    verdicts.push_back({{"what", verdict.predicate}, {"holds", verdict.holds}, {"reason", verdict.reason}});
  }
  (*metadata)["outcomes"][std::to_string(outcome.checkpoint_id)] = {
      {"status", harness::TrialStatusName(judged.status)},
      {"holds", harness::GoalHolds(judged.verdicts)},
      {"detail", judged.detail},
      {"verdicts", verdicts}};
  checkpoints_.SetThreadMetadata(thread_id, *metadata);
}

json Console::Queue(const std::string& thread_id, const std::function<void()>& check, const std::string& activity,
                    std::function<graph::RunOutcome(harness::Cell&)> step) {
  RequireThread(thread_id);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Live& live = LiveLocked(thread_id);
    if (live.busy) {
      throw ApiError(409, "thread " + Quoted(thread_id) + " is busy (" + live.activity +
                              "); wait until it is done, then answer again");
    }
    check();  // the thread's state cannot change while we hold the lock and it is not busy
    live.busy = true;
    live.activity = activity;
    live.motion.clear();
    live.error.clear();
  }
  agent_worker_->Post([this, thread_id, step = std::move(step)] {
    std::string error;
    try {
      harness::Cell& cell = CellFor(thread_id);
      JudgeIfEnded(thread_id, cell, step(cell));
    } catch (const std::exception& e) {
      error = e.what();
      Log().error("kecra serve: a step of thread '{}' failed: {}", thread_id, error);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    Live& live = LiveLocked(thread_id);
    live.busy = false;
    live.activity.clear();
    live.motion.clear();
    live.error = error;
  });
  const std::vector<graph::CheckpointInfo> history = checkpoints_.History(thread_id);
  std::lock_guard<std::mutex> lock(mutex_);
  return {{"accepted", true}, {"thread", SummaryOf(thread_id, history)}};
}

json Console::Answer(const std::string& thread_id, const json& request) {
  CheckFields(request, {"approve", "correction"});
  const dialogue::OperatorAnswer answer = *AnswerOf(request, true);
  const auto check = [&] {
    const graph::CheckpointInfo latest = checkpoints_.History(thread_id).back();
    if (latest.status != graph::CheckpointStatus::kInterrupted) {
      throw ApiError(409, "thread " + Quoted(thread_id) + " is not waiting for an answer: its last checkpoint " +
                              std::to_string(latest.checkpoint_id) + " is " + graph::CheckpointStatusName(latest.status) +
                              " at " + latest.node);
    }
  };
  return Queue(thread_id, check, answer.approved ? "approved: running on" : "taking in the correction",
               [thread_id, answer](harness::Cell& cell) { return cell.agent().Answer(thread_id, answer); });
}

json Console::Rewind(const std::string& thread_id, const json& request) {
  CheckFields(request, {"checkpoint_id", "approve", "correction"});
  const std::int64_t checkpoint_id = CheckpointIdOf(request);
  const std::optional<dialogue::OperatorAnswer> answer = AnswerOf(request, false);
  const graph::CheckpointInfo target = CheckpointOfThread(thread_id, checkpoint_id).info;
  const std::string where = "checkpoint " + std::to_string(checkpoint_id);
  if (target.status == graph::CheckpointStatus::kEnded || target.status == graph::CheckpointStatus::kStepCap) {
    throw ApiError(409, where + " ended its branch (" + graph::CheckpointStatusName(target.status) +
                            "); rewind to one that waited for an answer or was about to run a step");
  }
  if (target.status == graph::CheckpointStatus::kInterrupted && !answer) {
    throw ApiError(400, where + " waits at " + target.node + ": send 'approve': true or a 'correction' with the rewind");
  }
  if (target.status == graph::CheckpointStatus::kPending && answer) {
    throw ApiError(400, where + " did not wait for an answer (it runs " + target.node + " next); rewind without one");
  }
  return Queue(thread_id, [] {}, "rewinding to " + where,
               [checkpoint_id, answer](harness::Cell& cell) { return cell.agent().Rewind(checkpoint_id, answer); });
}

json Console::Continue(const std::string& thread_id) {
  const auto check = [&] {
    const graph::CheckpointInfo latest = checkpoints_.History(thread_id).back();
    if (latest.status != graph::CheckpointStatus::kPending) {
      throw ApiError(409, "thread " + Quoted(thread_id) + " has nothing to continue: its last checkpoint " +
                              std::to_string(latest.checkpoint_id) + " is " + graph::CheckpointStatusName(latest.status) +
                              (latest.status == graph::CheckpointStatus::kInterrupted ? " (answer it instead)" : ""));
    }
  };
  return Queue(thread_id, check, "continuing after a stop",
               [thread_id](harness::Cell& cell) { return cell.agent().Continue(thread_id); });
}

fs::path Console::Image(const std::string& thread_id, std::int64_t checkpoint_id, bool detections) {
  const graph::Checkpoint checkpoint = CheckpointOfThread(thread_id, checkpoint_id);
  if (!checkpoint.world_snapshot) throw ApiError(404, "checkpoint " + std::to_string(checkpoint_id) + " has no world snapshot");
  // Named by the checkpoint alone (never by the request): id, and a hash of what makes it unique
  // across checkpoint files.
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(StableHash(checkpoint.info.thread_id + "@" + checkpoint.info.created_at)));
  const fs::path file = options_.image_dir / ("checkpoint-" + std::to_string(checkpoint_id) + "-" + hash +
                                              (detections ? "-detections" : "") + ".png");
  std::error_code ignored;
  if (fs::is_regular_file(file, ignored)) return file;
  std::string scenario;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scenario = LiveLocked(thread_id).scenario;
  }
  const scenario::Scenario& setting = ScenarioNamed(scenario);
  viewer_worker_->Run([&] {
    std::error_code missing;
    if (fs::is_regular_file(file, missing)) return;  // rendered by a request queued before this one
    Viewer& viewer = *viewer_;
    viewer.world.RestoreSnapshot(*checkpoint.world_snapshot);
    auto& renderer = viewer.renderers[{setting.width, setting.height}];
    if (!renderer) renderer = render::Renderer::Create(bench_.scene(), render::RenderOptions{setting.width, setting.height});
    fs::create_directories(options_.image_dir);
    fs::path partial = file;
    partial.replace_extension(".partial.png");
    if (!detections) {
      render::WriteRgb(partial, renderer->Render(viewer.world).rgb);
    } else {
      // Perception is asked for every object that is on the table in this world.
      std::vector<std::string> queries;
      const sim::SceneModel& scene = bench_.scene();
      for (std::size_t i = 0; i < scene.objects().size(); ++i) {
        if (viewer.world.ObjectPose(static_cast<int>(i)).position.z() > scene.table_top_z() - 0.01) {
          queries.push_back(scene.objects()[i].display_name);
        }
      }
      const render::Frame frame = renderer->Render(viewer.world, render::Channels{true, true, false});
      cv::Mat bgr;
      cv::cvtColor(perception::DrawOverlay(frame, viewer.perceiver->Perceive(frame, queries)), bgr, cv::COLOR_RGB2BGR);
      if (!cv::imwrite(partial.string(), bgr, {cv::IMWRITE_PNG_COMPRESSION, 3})) {
        throw Error("could not write " + partial.string());
      }
    }
    fs::rename(partial, file);
  });
  return file;
}

}  // namespace kecra::server
