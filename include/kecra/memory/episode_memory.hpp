// Long-term memory (paper §3.3, Figure 4): every episode that reaches End is unfolded into its
// causal subgraph and added to the knowledge graph, and the full mode retrieves from it at Plan
// Tasks, Confirm Tasks and Confirm Poses. Only what the operator saw and said and what the agent
// produced goes in: the instruction, the environment descriptions, the task and pose lists, the
// corrections and the executions' events; never a scenario's goal or hidden preferences (the
// agent has neither).
//
// The subgraph of one episode (node kinds, → edge kinds):
//   Episode -HAS_INSTRUCTION-> Instruction -IN_ENVIRONMENT-> Environment
//   Instruction -PLANNED_AS-> TaskList[0] -CORRECTED_BY-> TaskFeedback[0] -REVISED_TO-> TaskList[1] ...
//   TaskList[last] -GENERATED-> PoseList[0] -CORRECTED_BY-> PoseFeedback[0] -REVISED_TO-> PoseList[1] ...
//   (an execution that failed or dropped an object: PoseList[j] -FAILED_WITH-> ExecutionFailure[j] -REVISED_TO-> ...)
//   PoseList[j] -PLANNED_IN-> Environment[j] for the environments perceived after executions
// Instruction, TaskFeedback, PoseFeedback and ExecutionFailure nodes carry embeddings of their
// text (the instruction, the operator's correction): the query at each point embeds the same
// kind of text.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/agent/agent.hpp"
#include "kecra/core/enum_names.hpp"
#include "kecra/kg/graph_store.hpp"
#include "kecra/llm/embedder.hpp"

namespace kecra::memory {

// Which graph a stream of trials uses.
enum class MemoryScope {
  kFresh,   // a new, empty graph in memory for this stream (a suite's default, as in the paper)
  kFile,    // a graph file, read and extended
  kFrozen,  // a graph file, read only: retrieval works, nothing is ever written
};
inline constexpr EnumName<MemoryScope> kMemoryScopeNames[] = {
    {MemoryScope::kFresh, "fresh"}, {MemoryScope::kFile, "file"}, {MemoryScope::kFrozen, "frozen"}};
static_assert(IsCompleteTable(kMemoryScopeNames));

// Parses "fresh", "file" or "frozen"; throws InputError naming the text otherwise.
MemoryScope ParseMemoryScope(std::string_view name);

// How retrieval chooses what it shows.
struct RetrievalOptions {
  int k = 5;                // at most this many examples per retrieval
  double floor = 0.35;      // hits below this cosine similarity are dropped
  int max_corrections = 3;  // Plan Tasks: a past episode is mature with at most this many corrections
  // Throws InputError naming the field for k < 0 or > 50, a floor outside [-1, 1], max_corrections < 0.
  void Validate() const;
};

struct MemorySettings {
  MemoryScope scope = MemoryScope::kFresh;
  std::filesystem::path file;  // kFile and kFrozen
  RetrievalOptions retrieval;
};

// Opens the graph that `settings` name: a new in-memory graph, the file (created if missing), or
// the file read-only. Throws InputError for a file scope without a file, StorageError for a file
// that cannot be used (not SQLite, a newer schema, missing when frozen).
std::unique_ptr<kg::GraphStore> OpenGraph(const MemorySettings& settings);

class EpisodeMemory;
// The memory `settings` name, over its own graph (OpenGraph), embedding with `embedder` (which
// must outlive it). Throws like OpenGraph and the EpisodeMemory constructor.
std::unique_ptr<EpisodeMemory> OpenMemory(const MemorySettings& settings, llm::Embedder& embedder);

// One node of an unfolded episode, before it is stored (embeddings are added by Remember).
struct UnfoldedNode {
  std::string kind;
  std::string key;
  nlohmann::json properties;
  std::string text;  // embedded when not empty
};

// One edge, by the keys of its ends.
struct UnfoldedEdge {
  std::string source, target, kind;
};

struct UnfoldedEpisode {
  std::string key;  // the Episode node's key: "episode/" + 16 hex digits of the content's SHA-256
  std::vector<UnfoldedNode> nodes;
  std::vector<UnfoldedEdge> edges;
};

// The causal subgraph of an ended episode (see the top of this file). The key depends on the
// thread and the episode's content only, so the same episode always unfolds the same way.
UnfoldedEpisode Unfold(const std::string& thread_id, const agent::AgentState& state);

// The knowledge graph as the agent's long-term memory. Thread safe as the graph and embedder are.
class EpisodeMemory final : public agent::LongTermMemory {
 public:
  // `graph` and `embedder` must outlive it. Throws InputError, before anything is written, when
  // the graph holds vectors of another embedder (another model id or dimension), and for bad options.
  EpisodeMemory(kg::GraphStore& graph, llm::Embedder& embedder, RetrievalOptions options);
  // The same over a graph it owns.
  EpisodeMemory(std::unique_ptr<kg::GraphStore> graph, llm::Embedder& embedder, RetrievalOptions options);

  agent::Retrieved PlanExamples(const std::string& instruction, const std::string& environment) override;
  agent::Retrieved TaskCorrectionExamples(const std::string& instruction, const std::string& correction) override;
  agent::Retrieved PoseCorrectionExamples(const std::string& instruction, const std::string& correction) override;
  // Unfolds the episode and stores it in one transaction (nothing when the graph is frozen or
  // the episode is already there). Throws llm::LlmError when embedding fails, StorageError when
  // the graph cannot be written; nothing is stored then.
  void Remember(const std::string& thread_id, const agent::AgentState& state) override;

  // Stores and returns the episode's key even when it was already stored; throws StorageError
  // for a frozen graph.
  std::string Store(const std::string& thread_id, const agent::AgentState& state);
  // The nearest nodes of `kind` (all embedded kinds when empty) to `text`, best first, with no
  // maturity filter (for `kecra kg search`).
  std::vector<kg::Hit> Search(const std::string& text, const std::string& kind, int k);

  const RetrievalOptions& options() const { return options_; }
  kg::GraphStore& graph() { return graph_; }

 private:
  // At most k hits at or above `floor` among the nodes of `kinds` for `text`, best first (ties by
  // id), accepted by `accept` (when set).
  std::vector<kg::Hit> Find(const std::string& text, const std::vector<std::string>& kinds, int k, double floor,
                            const std::function<bool(std::int64_t)>& accept);
  // Examples of past corrections among `kinds`: the list before, the feedback, the list after.
  agent::Retrieved Corrections(const std::string& correction, const std::vector<std::string>& kinds, const char* label);

  std::unique_ptr<kg::GraphStore> owned_;  // set by the owning constructor
  kg::GraphStore& graph_;
  llm::Embedder& embedder_;
  RetrievalOptions options_;
};

}  // namespace kecra::memory
