// KECRA's state-graph agent (paper §3.2, Figure 3) on the graph engine: Plan Tasks → Confirm
// Tasks ⇄ → Generate Poses → (Pose Fix)* → execute → Confirm Poses ⇄ → End, with every step
// checkpointed (the typed AgentState and the world) so that a thread can be rewound or resumed
// after a crash. The agent is the system under test: it never sees the benchmark's goal or the
// operator's preferences, and it does not judge its own success (harness/trial.hpp does).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kecra/agent/episode.hpp"
#include "kecra/agent/prompts.hpp"
#include "kecra/agent/state.hpp"
#include "kecra/dialogue/operator.hpp"
#include "kecra/graph/runner.hpp"
#include "kecra/llm/chat_model.hpp"
#include "kecra/motion/executor.hpp"
#include "kecra/perception/pipeline.hpp"
#include "kecra/render/renderer.hpp"

namespace kecra::agent {

// Long-term memory (paper §3.3), filled by the knowledge graph (memory/episode_memory.hpp). The
// full mode asks it at the three retrieval points and hands it every episode that reaches End;
// no-kg and prompt-only never see it. Each retrieval returns the prompt's examples text (empty:
// nothing found) and the hits behind it, which the episode records.
class LongTermMemory {
 public:
  virtual ~LongTermMemory() = default;
  // Plan Tasks: final task and pose lists of similar, mature past episodes.
  virtual Retrieved PlanExamples(const std::string& instruction, const std::string& environment) = 0;
  // Confirm Tasks: past task corrections similar to `correction` (before → feedback → after).
  virtual Retrieved TaskCorrectionExamples(const std::string& instruction, const std::string& correction) = 0;
  // Confirm Poses: past pose-level corrections similar to `correction` (incorrect → feedback → corrected).
  virtual Retrieved PoseCorrectionExamples(const std::string& instruction, const std::string& correction) = 0;
  // An episode reached End on thread `thread_id`; `state` is its final state. Adding the same
  // episode again changes nothing. Throws kecra::Error when it cannot be stored.
  virtual void Remember(const std::string& thread_id, const AgentState& state) = 0;
};

struct AgentConfig {
  AgentMode mode = AgentMode::kKecra;
  std::string model = "reference";  // the chat model name sent in requests
  std::optional<double> temperature = 0.0;
  std::optional<std::int64_t> seed;
  int max_pose_fixes = 3;    // Pose Fix attempts per Generate Poses round
  int max_task_reasks = 2;   // re-asks after a malformed Plan Tasks answer
  int step_cap = 20;         // the paper's steps; the episode ends with kStepCap beyond it
  bool oracle_perception = false;  // ablation: describe the scene from ground truth
  std::vector<std::string> queries;  // object names perception looks for
  std::filesystem::path image_dir;   // where checkpoint images go (empty: none)
  std::string demonstrations;        // prompt-only: fixed demonstrations (text)
  motion::ExecutorOptions executor;  // speeds, timeouts, and an on_frame hook (e.g. a video)
};

// The parts an agent works with; all must outlive it.
struct AgentParts {
  const sim::SceneModel* scene = nullptr;
  sim::SceneState* world = nullptr;
  render::Renderer* renderer = nullptr;
  const perception::Perceiver* perceiver = nullptr;
  llm::ChatModel* chat = nullptr;
  graph::Checkpointer* checkpoints = nullptr;
  LongTermMemory* memory = nullptr;  // null: none; ignored unless the mode is kecra
  // The cell's scheduled disturbances: the executor (the arms' hardware) applies them during the
  // episode's first execution; the agent's nodes never read them.
  std::vector<motion::SlipEvent> slips;
};

// The outcome of one episode as the agent knows it.
struct EpisodeResult {
  std::string thread_id;
  std::int64_t checkpoint_id = 0;  // the last checkpoint of the episode
  EpisodeStatus status = EpisodeStatus::kInvalidOutput;
  std::string detail;  // why, in words (the LLM error, the pose problem, ...)
  int steps = 0;       // Plan Tasks, Confirm Tasks, Generate Poses, Confirm Poses visits (paper §4.1)
  int fixes = 0;       // Pose Fix calls (no human involved)
  int llm_calls = 0;
  AgentState state;    // the whole record: visits, LLM calls, answers, executions, retrievals
};

// What a checkpoint that waits for the operator shows them, built from its stored state and
// interrupt payload alone (the world and the image are the caller's to add).
struct CheckpointReview {
  enum class Kind { kTasks, kPoses };
  Kind kind = Kind::kTasks;
  dialogue::TaskReview task_review;  // kind kTasks: Confirm Tasks
  dialogue::PoseReview pose_review;  // kind kPoses: Confirm Poses (the last execution's poses and report)
  std::string message;               // a note for the operator (why an answer could not be used), may be empty
};

// The review at checkpoint `checkpoint_id` of `thread_id` from its `state` (AgentState JSON) and
// `interrupt` payload. Throws InputError when the payload names no known checkpoint node and
// kecra::Error for a state of another layout.
CheckpointReview ReviewAt(const std::string& thread_id, std::int64_t checkpoint_id, const nlohmann::json& state,
                          const nlohmann::json& interrupt);

class KecraAgent {
 public:
  // Builds the graph for `config.mode`. Throws InputError for missing parts or bad prompts.
  KecraAgent(AgentParts parts, AgentConfig config, PromptLibrary prompts);
  ~KecraAgent();

  // Runs a whole episode on a new thread, asking `op` at each checkpoint. Throws InputError,
  // before anything runs or is stored, for an empty instruction or one that names no object in view.
  EpisodeResult RunEpisode(const std::string& thread_id, const std::string& instruction, dialogue::Operator& op);
  // Rewind: resumes from an earlier checkpoint (a new branch; the world is restored), asking `op`
  // if that checkpoint waits for an answer, and runs to the end.
  EpisodeResult RewindTo(std::int64_t checkpoint_id, dialogue::Operator& op);
  // Resumes a thread after the process died, from its last checkpoint.
  EpisodeResult ResumeThread(const std::string& thread_id, dialogue::Operator& op);

  // Step-wise use: start (perceives first; throws InputError like RunEpisode), then answer
  // interrupts one at a time.
  graph::RunOutcome Start(const std::string& thread_id, const std::string& instruction);
  graph::RunOutcome Answer(const std::string& thread_id, const dialogue::OperatorAnswer& answer);
  graph::RunOutcome Rewind(std::int64_t checkpoint_id, const std::optional<dialogue::OperatorAnswer>& answer);
  // After the process died: runs on from the thread's latest checkpoint if it is pending, or
  // returns it as it is (interrupted, ended).
  graph::RunOutcome Continue(const std::string& thread_id);
  // Asks `op` about an interrupted outcome, with the review built from its checkpointed state.
  dialogue::OperatorAnswer Ask(const graph::RunOutcome& outcome, dialogue::Operator& op);
  // The episode's result as the outcome's state says.
  EpisodeResult ResultOf(const graph::RunOutcome& outcome) const;

  const AgentConfig& config() const { return config_; }

 private:
  class Nodes;
  // Asks the operator at every interrupt until the run ends; while `rewinding` (a checkpoint id,
  // 0 for none) is set, the answer resumes that checkpoint as a new branch.
  EpisodeResult Drive(graph::RunOutcome outcome, dialogue::Operator& op, std::int64_t rewinding = 0);
  // Hands an ended outcome's episode to long-term memory (when there is one); returns `outcome`.
  graph::RunOutcome Settle(graph::RunOutcome outcome);
  // The outcome stored at a checkpoint, with the world restored to it.
  graph::RunOutcome AsItWas(std::int64_t checkpoint_id);

  AgentParts parts_;
  AgentConfig config_;
  PromptLibrary prompts_;
  std::unique_ptr<Nodes> nodes_;
  graph::StateGraph graph_;
  std::unique_ptr<graph::WorldSnapshotter> snapshotter_;
  std::unique_ptr<graph::Runner> runner_;
};

}  // namespace kecra::agent
