#include "kecra/memory/episode_memory.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "kecra/core/error.hpp"
#include "kecra/core/sha256.hpp"
#include "kecra/core/stage_clock.hpp"
#include "kecra/core/text.hpp"
#include "kecra/core/units.hpp"

namespace kecra::memory {
namespace {

using nlohmann::json;

// Node and edge kinds.
constexpr const char* kEpisode = "Episode";
constexpr const char* kInstruction = "Instruction";
constexpr const char* kEnvironment = "Environment";
constexpr const char* kTaskList = "TaskList";
constexpr const char* kTaskFeedback = "TaskFeedback";
constexpr const char* kPoseList = "PoseList";
constexpr const char* kPoseFeedback = "PoseFeedback";
constexpr const char* kExecutionFailure = "ExecutionFailure";

std::string Index(const std::string& episode, const char* part, std::size_t i) {
  return episode + "/" + part + "/" + std::to_string(i);
}

// An execution the operator saw go wrong: it did not complete, or a cube slipped from a gripper.
bool Failed(const motion::ExecutionReport& report) { return !report.ok() || !report.dropped_objects.empty(); }

std::vector<std::string> EventTexts(const motion::ExecutionReport& report) {
  std::vector<std::string> out;
  for (const auto& issue : report.issues) out.push_back(issue.Text());
  for (const auto& event : report.events) out.push_back(event.text);
  return out;
}

std::string Plural(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

}  // namespace

MemoryScope ParseMemoryScope(std::string_view name) {
  if (const auto scope = ValueOf(kMemoryScopeNames, name)) return *scope;
  throw InputError("unknown memory scope '" + std::string(name) + "' (expected " + NameList(kMemoryScopeNames) + ")");
}

void RetrievalOptions::Validate() const {
  if (k < 0 || k > 50) throw InputError("retrieval k is " + std::to_string(k) + "; expected 0 to 50 examples");
  if (!(floor >= -1.0 && floor <= 1.0)) throw InputError("retrieval floor is " + std::to_string(floor) + "; expected a cosine similarity in [-1, 1]");
  if (max_corrections < 0) throw InputError("retrieval max_corrections is " + std::to_string(max_corrections) + "; expected 0 or more");
}

std::unique_ptr<kg::GraphStore> OpenGraph(const MemorySettings& settings) {
  if (settings.scope == MemoryScope::kFresh) return kg::GraphStore::Open(":memory:");
  if (settings.file.empty()) {
    throw InputError(std::string("memory scope '") + NameOf(kMemoryScopeNames, settings.scope) + "' needs a graph file");
  }
  return kg::GraphStore::Open(settings.file, settings.scope == MemoryScope::kFrozen ? sqlite::Access::kReadOnly : sqlite::Access::kReadWrite);
}

UnfoldedEpisode Unfold(const std::string& thread_id, const agent::AgentState& state) {
  json executions = json::array();
  for (const auto& e : state.executions) executions.push_back({{"poses", e.poses}, {"events", EventTexts(e.report)}});
  const json content = {{"thread", thread_id},
                        {"mode", agent::AgentModeName(state.mode)},
                        {"instruction", state.instruction},
                        {"environments", state.environments},
                        {"task_lists", state.task_lists},
                        {"task_feedback", state.task_feedback},
                        {"executions", executions},
                        {"pose_feedback", state.pose_feedback},
                        {"status", state.status ? agent::EpisodeStatusName(*state.status) : "unfinished"},
                        {"steps", state.steps}};
  UnfoldedEpisode out;
  const std::string ep = "episode/" + Sha256Hex(content.dump()).substr(0, 16);
  out.key = ep;
  const std::string outcome = state.status ? agent::EpisodeStatusName(*state.status) : "unfinished";
  const int corrections = static_cast<int>(state.task_feedback.size() + state.pose_feedback.size());
  std::vector<std::string> feedback = state.task_feedback;
  feedback.insert(feedback.end(), state.pose_feedback.begin(), state.pose_feedback.end());
  const std::size_t final_tasks = state.task_lists.empty() ? 0 : state.task_lists.size() - 1;

  json fixes = json::array();
  for (const auto& f : state.pose_fix_events) fixes.push_back({{"pose_round", f.pose_round}, {"problems", f.problems}});
  json retrievals = json::array();
  for (const auto& r : state.retrievals) {
    json hits = json::array();
    for (const auto& h : r.hits) hits.push_back({{"key", h.key}, {"text", h.text}, {"similarity", h.similarity}});
    retrievals.push_back({{"point", NameOf(agent::kRetrievalPointNames, r.point)}, {"query", r.query}, {"hits", hits}});
  }
  const auto node = [&](const char* kind, std::string key, json properties, std::string text = "") {
    out.nodes.push_back({kind, std::move(key), std::move(properties), std::move(text)});
  };
  const auto edge = [&](const std::string& from, const std::string& to, const char* kind) { out.edges.push_back({from, to, kind}); };
  // Properties every searchable node repeats, so that a hit is judged without walking the graph.
  const json about = {{"episode", ep}, {"instruction", state.instruction}, {"outcome", outcome}, {"corrections", corrections}};

  node(kEpisode, ep,
       {{"thread_id", thread_id}, {"mode", agent::AgentModeName(state.mode)}, {"outcome", outcome}, {"detail", state.detail},
        {"instruction", state.instruction}, {"steps", state.steps}, {"fixes", state.fixes}, {"corrections", corrections},
        {"task_corrections", state.task_feedback.size()}, {"pose_corrections", state.pose_feedback.size()},
        {"pose_fix_events", fixes}, {"retrievals", retrievals}, {"llm_calls", state.llm_calls.size()},
        {"final_tasks", state.task_lists.empty() ? json(nullptr) : json(Index(ep, "tasks", final_tasks))},
        {"final_poses", state.executions.empty() ? json(nullptr) : json(Index(ep, "poses", state.executions.size() - 1))}});
  json instruction = about;
  instruction["feedback"] = feedback;
  instruction["final_tasks"] = state.task_lists.empty() ? json(nullptr) : json(Index(ep, "tasks", final_tasks));
  instruction["final_poses"] = state.executions.empty() ? json(nullptr) : json(Index(ep, "poses", state.executions.size() - 1));
  node(kInstruction, ep + "/instruction", instruction, state.instruction);
  edge(ep, ep + "/instruction", "HAS_INSTRUCTION");
  for (std::size_t j = 0; j < state.environments.size(); ++j) {
    node(kEnvironment, Index(ep, "environment", j), {{"episode", ep}, {"index", j}, {"description", state.environments[j]}});
  }
  if (!state.environments.empty()) edge(ep + "/instruction", Index(ep, "environment", 0), "IN_ENVIRONMENT");

  for (std::size_t i = 0; i < state.task_lists.size(); ++i) {
    node(kTaskList, Index(ep, "tasks", i), {{"episode", ep}, {"index", i}, {"tasks", state.task_lists[i]}});
  }
  if (!state.task_lists.empty()) edge(ep + "/instruction", Index(ep, "tasks", 0), "PLANNED_AS");
  for (std::size_t i = 0; i < state.task_feedback.size(); ++i) {
    json props = about;
    props["index"] = i;
    props["correction"] = state.task_feedback[i];
    node(kTaskFeedback, Index(ep, "task_feedback", i), props, state.task_feedback[i]);
    if (i < state.task_lists.size()) edge(Index(ep, "tasks", i), Index(ep, "task_feedback", i), "CORRECTED_BY");
    if (i + 1 < state.task_lists.size()) edge(Index(ep, "task_feedback", i), Index(ep, "tasks", i + 1), "REVISED_TO");
  }

  for (std::size_t j = 0; j < state.executions.size(); ++j) {
    const auto& run = state.executions[j];
    json problems = json::array();
    int fixes_in_round = 0;
    for (const auto& f : state.pose_fix_events) {
      if (f.pose_round != static_cast<int>(j)) continue;
      ++fixes_in_round;
      problems.push_back(f.problems);
    }
    node(kPoseList, Index(ep, "poses", j),
         {{"episode", ep}, {"index", j}, {"poses", run.poses}, {"pose_fixes", fixes_in_round}, {"fix_problems", problems},
          {"execution", {{"status", motion::ExecutionStatusName(run.report.status)}, {"events", EventTexts(run.report)}}}});
    if (j < state.environments.size()) edge(Index(ep, "poses", j), Index(ep, "environment", j), "PLANNED_IN");
  }
  if (!state.executions.empty() && !state.task_lists.empty()) edge(Index(ep, "tasks", final_tasks), Index(ep, "poses", 0), "GENERATED");
  for (std::size_t j = 0; j < state.pose_feedback.size(); ++j) {
    const bool failed = j < state.executions.size() && Failed(state.executions[j].report);
    json props = about;
    props["index"] = j;
    props["correction"] = state.pose_feedback[j];
    if (j < state.executions.size()) {
      props["execution_status"] = motion::ExecutionStatusName(state.executions[j].report.status);
      props["events"] = EventTexts(state.executions[j].report);
    }
    node(failed ? kExecutionFailure : kPoseFeedback, Index(ep, "pose_feedback", j), props, state.pose_feedback[j]);
    if (j < state.executions.size()) edge(Index(ep, "poses", j), Index(ep, "pose_feedback", j), failed ? "FAILED_WITH" : "CORRECTED_BY");
    if (j + 1 < state.executions.size()) edge(Index(ep, "pose_feedback", j), Index(ep, "poses", j + 1), "REVISED_TO");
  }
  return out;
}

std::unique_ptr<EpisodeMemory> OpenMemory(const MemorySettings& settings, llm::Embedder& embedder) {
  settings.retrieval.Validate();  // before OpenGraph creates a file for options that will be refused
  return std::make_unique<EpisodeMemory>(OpenGraph(settings), embedder, settings.retrieval);
}

EpisodeMemory::EpisodeMemory(std::unique_ptr<kg::GraphStore> graph, llm::Embedder& embedder, RetrievalOptions options)
    : EpisodeMemory(*graph, embedder, options) {
  owned_ = std::move(graph);
}

EpisodeMemory::EpisodeMemory(kg::GraphStore& graph, llm::Embedder& embedder, RetrievalOptions options)
    : graph_(graph), embedder_(embedder), options_(options) {
  options_.Validate();
  const auto stored = graph_.Embedder();
  const int dimension = embedder_.Dimension();
  if (stored && (stored->first != embedder_.ModelId() || (dimension > 0 && dimension != stored->second))) {
    throw InputError(graph_.path().string() + " holds embeddings of '" + stored->first + "' (" + std::to_string(stored->second) +
                     " values); this run embeds with '" + embedder_.ModelId() + "' (" + std::to_string(dimension) +
                     " values): use a graph file made with the same embedder, or another file (nothing was written)");
  }
}

std::string EpisodeMemory::Store(const std::string& thread_id, const agent::AgentState& state) {
  const UnfoldedEpisode episode = Unfold(thread_id, state);
  if (graph_.read_only()) throw StorageError(graph_.path().string() + " is frozen (read-only): episode " + episode.key + " was not stored");
  if (graph_.FindNode(episode.key)) return episode.key;
  std::vector<std::string> texts;
  for (const auto& n : episode.nodes) {
    if (!n.text.empty()) texts.push_back(n.text);
  }
  const llm::Embeddings vectors = texts.empty() ? llm::Embeddings{} : embedder_.Embed(texts);
  if (vectors.vectors.size() != texts.size()) {
    throw StorageError("the embedder '" + embedder_.ModelId() + "' returned " + std::to_string(vectors.vectors.size()) +
                       " vectors for " + std::to_string(texts.size()) + " texts; episode " + episode.key + " was not stored");
  }
  graph_.Write([&] {
    std::map<std::string, std::int64_t> ids;
    std::size_t next_vector = 0;
    for (const auto& n : episode.nodes) {
      kg::NewNode add{n.kind, n.key, n.properties, n.text, std::nullopt};
      if (!n.text.empty()) add.embedding = kg::Embedding{embedder_.ModelId(), vectors.vectors[next_vector++]};
      ids[n.key] = graph_.AddNode(add);
    }
    for (const auto& e : episode.edges) graph_.AddEdge(ids.at(e.source), ids.at(e.target), e.kind);
  });
  return episode.key;
}

void EpisodeMemory::Remember(const std::string& thread_id, const agent::AgentState& state) {
  const StageTimer timer(Stage::kMemory);
  if (graph_.read_only()) return;  // frozen: read, never written
  Store(thread_id, state);
}

std::vector<kg::Hit> EpisodeMemory::Find(const std::string& text, const std::vector<std::string>& kinds, int k, double floor,
                                         const std::function<bool(std::int64_t)>& accept) {
  if (k <= 0 || !graph_.Embedder()) return {};
  const std::vector<float> query = embedder_.EmbedOne(text);
  std::vector<kg::Hit> hits;
  for (const std::string& kind : kinds) {
    const auto found = graph_.Search({kind, query, embedder_.ModelId(), k, floor, accept});
    hits.insert(hits.end(), found.begin(), found.end());
  }
  std::sort(hits.begin(), hits.end(), [](const kg::Hit& a, const kg::Hit& b) {
    return a.similarity != b.similarity ? a.similarity > b.similarity : a.node_id < b.node_id;
  });
  if (hits.size() > static_cast<std::size_t>(k)) hits.resize(static_cast<std::size_t>(k));
  return hits;
}

std::vector<kg::Hit> EpisodeMemory::Search(const std::string& text, const std::string& kind, int k) {
  const std::vector<std::string> kinds = kind.empty() ? std::vector<std::string>{kInstruction, kTaskFeedback, kPoseFeedback, kExecutionFailure}
                                                      : std::vector<std::string>{kind};
  return Find(text, kinds, k, -1.0, nullptr);
}

agent::Retrieved EpisodeMemory::PlanExamples(const std::string& instruction, const std::string&) {
  const StageTimer timer(Stage::kMemory);
  const auto mature = [&](std::int64_t id) {
    const kg::Node n = graph_.GetNode(id);
    return n.properties.value("outcome", "") == "approved" && n.properties.value("corrections", 0) <= options_.max_corrections &&
           n.properties.contains("final_tasks") && n.properties["final_tasks"].is_string();
  };
  agent::Retrieved out;
  int number = 0;
  for (const kg::Hit& hit : Find(instruction, {kInstruction}, options_.k, options_.floor, mature)) {
    const kg::Node n = graph_.GetNode(hit.node_id);
    const json& p = n.properties;
    const int corrections = p.value("corrections", 0);
    std::string block = "Example " + std::to_string(++number) + " (similarity " + Fixed(hit.similarity, 2) +
                        "; a past episode, approved after " + Plural(static_cast<std::size_t>(corrections), "correction", "corrections") + ")\n";
    block += "Instruction: " + p.value("instruction", "") + "\n";
    for (const auto& line : p.value("feedback", std::vector<std::string>{})) block += "Feedback: " + line + "\n";
    if (const auto tasks = graph_.FindNode(p["final_tasks"].get<std::string>())) {
      block += "Tasks: " + vocab::FormatTaskList(tasks->properties.at("tasks").get<std::vector<vocab::SubTask>>()) + "\n";
    }
    if (p.contains("final_poses") && p["final_poses"].is_string()) {
      if (const auto poses = graph_.FindNode(p["final_poses"].get<std::string>())) {
        block += "Poses: " + vocab::FormatPoseList(poses->properties.at("poses").get<std::vector<vocab::Pose>>()) + "\n";
      }
    }
    out.examples += (out.examples.empty() ? "" : "\n") + block;
    out.hits.push_back({n.key, n.text, hit.similarity});
  }
  return out;
}

agent::Retrieved EpisodeMemory::Corrections(const std::string& correction, const std::vector<std::string>& kinds, const char* label) {
  const StageTimer timer(Stage::kMemory);
  // A correction is shown with the list it corrected and the list it led to; one without both is no example.
  const auto lists = [&](const kg::Node& n) {
    const auto before = graph_.EdgesTo(n.id);
    const auto after = graph_.EdgesFrom(n.id, "REVISED_TO");
    return std::make_pair(before.empty() ? std::optional<kg::Node>() : graph_.GetNode(before.front().source),
                          after.empty() ? std::optional<kg::Node>() : graph_.GetNode(after.front().target));
  };
  const auto complete = [&](std::int64_t id) { return !graph_.EdgesTo(id).empty() && !graph_.EdgesFrom(id, "REVISED_TO").empty(); };
  agent::Retrieved out;
  int number = 0;
  for (const kg::Hit& hit : Find(correction, kinds, options_.k, options_.floor, complete)) {
    const kg::Node n = graph_.GetNode(hit.node_id);
    const auto [before, after] = lists(n);
    const bool tasks = before->kind == kTaskList;
    const auto list = [&](const kg::Node& l) {
      return tasks ? vocab::FormatTaskList(l.properties.at("tasks").get<std::vector<vocab::SubTask>>())
                   : vocab::FormatPoseList(l.properties.at("poses").get<std::vector<vocab::Pose>>());
    };
    std::string block = "Example " + std::to_string(++number) + " (similarity " + Fixed(hit.similarity, 2) + "; " + label + ")\n";
    block += "Instruction: " + n.properties.value("instruction", "") + "\n";
    block += "Before: " + list(*before) + "\n";
    if (n.kind == kExecutionFailure) {
      block += "Execution: " + Join(n.properties.value("events", std::vector<std::string>{}), "; ") + "\n";
    }
    block += "Feedback: " + n.properties.value("correction", "") + "\n";
    block += std::string(tasks ? "Tasks: " : "Poses: ") + list(*after) + "\n";
    out.examples += (out.examples.empty() ? "" : "\n") + block;
    out.hits.push_back({n.key, n.text, hit.similarity});
  }
  return out;
}

agent::Retrieved EpisodeMemory::TaskCorrectionExamples(const std::string&, const std::string& correction) {
  return Corrections(correction, {kTaskFeedback}, "a past task correction: the plan before, the feedback, the plan after");
}

agent::Retrieved EpisodeMemory::PoseCorrectionExamples(const std::string&, const std::string& correction) {
  return Corrections(correction, {kPoseFeedback, kExecutionFailure},
                     "a past pose correction: the incorrect poses, the feedback, the corrected poses");
}

}  // namespace kecra::memory
