// The agent's state: everything an episode has said, planned, executed and counted, in one typed
// struct that is checkpointed whole after every step (with the world). Every review the operator
// sees is built from it alone, so an interrupted, resumed or rewound thread shows exactly what an
// uninterrupted one would. One JSON codec (to_json / from_json) writes and reads it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/agent/episode.hpp"
#include "kecra/llm/chat_model.hpp"
#include "kecra/motion/executor.hpp"
#include "kecra/vocab/pose.hpp"
#include "kecra/vocab/task.hpp"

namespace kecra::agent {

// The version of the state's JSON layout; a checkpoint written with another one is refused with a
// message (start a new thread) instead of being misread.
inline constexpr int kAgentStateVersion = 3;

// One visit of a node, for the episode record.
struct NodeVisit {
  std::string node;
  int steps = 0;        // the paper's step count after the visit
  std::string outcome;  // e.g. "2 tasks", "approved", "valid", "3 problems"
};

// One call of the language model: answered (possibly after retried faults) or failed.
struct LlmCall {
  std::string node;
  std::vector<llm::ChatMessage> messages;
  std::string answer;  // empty for a failed call
  std::string finish_reason;
  std::int64_t prompt_tokens = 0;
  std::int64_t completion_tokens = 0;
  double latency_s = 0.0;
  bool from_cache = false;
  int attempts = 1;                   // HTTP attempts (0 for a cache hit or a backend without HTTP)
  std::vector<llm::LlmFault> faults;  // the failed attempts, in order (the last one too for a failed call)
  std::optional<llm::LlmErrorKind> error;  // set for a call that failed: the episode ended in an LLM error
  std::string error_message;          // what the failure said (without the API key)
};

// One answer of the operator at a checkpoint (approvals are recorded but never prompted).
struct AnswerRecord {
  std::string node;      // confirm_tasks or confirm_poses
  bool approved = false;
  std::string correction;
  bool ignored = false;  // an empty answer, asked again
};

// One execution: the poses that ran and what happened.
struct ExecutionRecord {
  std::vector<vocab::Pose> poses;
  motion::ExecutionReport report;
};

// Where in the graph retrieval was asked (paper, section 3.3).
enum class RetrievalPoint { kPlanTasks, kConfirmTasks, kConfirmPoses };
inline constexpr EnumName<RetrievalPoint> kRetrievalPointNames[] = {{RetrievalPoint::kPlanTasks, "plan_tasks"},
                                                                    {RetrievalPoint::kConfirmTasks, "confirm_tasks"},
                                                                    {RetrievalPoint::kConfirmPoses, "confirm_poses"}};
static_assert(IsCompleteTable(kRetrievalPointNames));

// One thing long-term memory found: the knowledge-graph node (an instruction or a past
// correction) and how similar its text is to the query.
struct RetrievalHit {
  std::string key;          // the node's key in the graph, e.g. "episode/3f2a…/task_feedback/0"
  std::string text;         // the text that matched
  double similarity = 0.0;  // cosine of the embeddings
};

// What a retrieval returns: the prompt's examples text and the hits behind it.
struct Retrieved {
  std::string examples;  // empty: nothing found (the prompt's section stays "None.")
  std::vector<RetrievalHit> hits;
};

// One retrieval: what was asked and what it returned.
struct RetrievalRecord {
  RetrievalPoint point = RetrievalPoint::kPlanTasks;
  std::string query;     // the instruction, or the correction at the confirm points
  std::string examples;
  std::vector<RetrievalHit> hits;
};

// One Pose Fix call: the problems shown to the model, in the pose round it happened.
struct PoseFixEvent {
  int pose_round = 0;
  std::vector<std::string> problems;
};

// A Plan Tasks answer that did not parse, shown to the model again with its problems.
struct TaskReask {
  std::string answer;
  std::vector<std::string> errors;
};

struct AgentState {
  AgentMode mode = AgentMode::kKecra;
  std::string instruction;
  std::string environment;  // the latest environment description (re-perceived after each execution round)
  // Every environment description, in order: [0] at the start, [j] the one pose round j planned from.
  std::vector<std::string> environments;

  std::vector<vocab::SubTask> tasks;   // the latest task list
  // Every task list shown at Confirm Tasks, in order: task_feedback[i] corrected task_lists[i].
  std::vector<std::vector<vocab::SubTask>> task_lists;
  std::vector<vocab::Pose> poses;      // the latest valid pose list (what Execute runs)
  std::vector<std::string> task_feedback;  // the operator's task corrections, in order
  std::vector<std::string> pose_feedback;  // the operator's corrections after executions
  std::vector<std::string> task_examples;  // retrieved examples shown at Plan Tasks
  std::vector<std::string> pose_examples;  // retrieved examples shown at Generate Poses

  std::optional<TaskReask> task_reask;            // set while a malformed task answer is re-asked
  std::vector<llm::ChatMessage> pose_conversation;  // Generate Poses and its Pose Fix turns
  std::vector<vocab::PoseIssue> pose_issues;        // what is wrong with the last pose answer
  std::vector<ExecutionRecord> executions;          // every execution, in order; the last feeds Confirm Poses;
                                                    // pose_feedback[j] followed executions[j]

  int steps = 0;             // the paper's steps: Plan Tasks, Confirm Tasks, Generate Poses, Confirm Poses visits
  int fixes = 0;             // Pose Fix calls in the episode
  int fixes_this_round = 0;  // Pose Fix calls since the last Generate Poses
  int task_reasks = 0;       // re-asks since the last task correction
  int task_round = 0;        // task corrections so far
  int pose_round = 0;        // pose corrections so far

  std::optional<EpisodeStatus> status;  // set when the episode ends
  std::string detail;                   // why it ended, in words
  std::optional<llm::LlmErrorKind> llm_error;  // the kind of LLM error that ended it (status llm_error)

  // The record: what happened, for results and the knowledge graph.
  std::vector<NodeVisit> visits;
  std::vector<LlmCall> llm_calls;
  std::vector<AnswerRecord> answers;
  std::vector<std::string> validation_errors;  // task-list and pose problems, worded
  std::vector<RetrievalRecord> retrievals;
  std::vector<PoseFixEvent> pose_fix_events;
};

void to_json(nlohmann::json& j, const RetrievalRecord& record);
// Throws nlohmann::json::exception or InputError (an unknown point) for a malformed record.
void from_json(const nlohmann::json& j, RetrievalRecord& record);
void to_json(nlohmann::json& j, const AgentState& state);
// Throws kecra::Error naming the field for a state this version cannot read (another layout
// version, a missing or mistyped field).
void from_json(const nlohmann::json& j, AgentState& state);

}  // namespace kecra::agent
