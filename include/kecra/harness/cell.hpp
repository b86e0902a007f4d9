// The cell a trial runs in: the long-lived parts a worker keeps across trials (Workbench: the scene
// model, renderers, perception, the chat model, the checkpoint store, the prompts) and one
// scenario set up on them (Cell: its seeded layout settled in physics, its perturbations as slips,
// the agent over the world). The cell, not the agent, holds the scenario and judges its goal.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kecra/agent/agent.hpp"
#include "kecra/graph/checkpointer.hpp"
#include "kecra/harness/chat_backend.hpp"
#include "kecra/harness/step_monitor.hpp"
#include "kecra/harness/trial_result.hpp"
#include "kecra/motion/executor.hpp"
#include "kecra/perception/pipeline.hpp"
#include "kecra/render/renderer.hpp"
#include "kecra/scenario/scenario.hpp"

namespace kecra::harness {

// The scenario's perturbations as executor slips (the scenario counts poses from 1, the executor
// from 0). Throws InputError for an object the scene lacks.
std::vector<motion::SlipEvent> SlipsOf(const scenario::Scenario& scenario, const sim::SceneModel& scene);

// What one worker keeps for all its trials. Not thread safe: one per worker.
class Workbench {
 public:
  // `checkpoints` is the checkpoint database (":memory:" for none kept). Loads the prompts from
  // assets/prompts/. Throws InputError for unusable files.
  Workbench(std::unique_ptr<sim::SceneModel> scene, std::unique_ptr<ChatBackend> chat,
            const std::filesystem::path& checkpoints);
  ~Workbench();

  const sim::SceneModel& scene() const { return *scene_; }
  // The renderer for images of width × height px, made on first use (one GL context each).
  render::Renderer& RendererFor(int width, int height);
  const perception::Perceiver& perceiver() const { return *perceiver_; }
  ChatBackend& chat() { return *chat_; }
  // Replaces the chat backend (a stream of another model). Throws InputError for null.
  void UseChat(std::unique_ptr<ChatBackend> chat);
  graph::Checkpointer& checkpoints() { return *checkpoints_; }
  // Replaces the checkpoint store (a suite's stream starts on a fresh ":memory:" one). Throws
  // StorageError for a file that cannot be used.
  void UseCheckpoints(const std::filesystem::path& checkpoints);
  const agent::PromptLibrary& prompts() const { return prompts_; }

 private:
  std::unique_ptr<sim::SceneModel> scene_;
  std::unique_ptr<ChatBackend> chat_;
  std::unique_ptr<graph::Checkpointer> checkpoints_;
  std::unique_ptr<perception::Perceiver> perceiver_;
  std::map<std::pair<int, int>, std::unique_ptr<render::Renderer>> renderers_;
  agent::PromptLibrary prompts_;
};

struct CellOptions {
  agent::AgentMode mode = agent::AgentMode::kKecra;
  bool oracle_perception = false;     // ablation: describe the scene from ground truth
  std::filesystem::path image_dir;    // checkpoint images (empty: none)
  motion::ExecutorOptions executor;   // speeds, timeouts, an on_frame hook (a video)
  // Long-term memory for the full mode (must outlive the cell; null: none). A stream of trials
  // shares one, so knowledge accumulates in trial order; no-kg and prompt-only never touch it.
  agent::LongTermMemory* memory = nullptr;
  // Prompt-only: the demonstrations shown (text, see harness/demonstrations.hpp; empty: none, and
  // the prompt then has no demonstrations section).
  std::string demonstrations;
};

// One scenario at the cell. The workbench and the scenario must outlive it.
class Cell {
 public:
  // Places the scenario's layout drawn with `layout_seed`, lets it settle (0.3 s simulated) and
  // builds the agent in `options.mode` with the scenario's step cap and slips; the steps of a
  // multi-step family are watched at every executor frame (and `options.executor.on_frame`, if
  // set, still runs). Throws InputError for a layout that cannot be drawn.
  Cell(Workbench& bench, const scenario::Scenario& scenario, std::uint64_t layout_seed, const CellOptions& options);
  ~Cell();

  agent::KecraAgent& agent() { return *agent_; }
  sim::SceneState& world() { return *world_; }
  const scenario::Scenario& scenario() const { return scenario_; }
  // Display names of the objects on the table, in layout order (what perception is asked for).
  const std::vector<std::string>& objects() const { return objects_; }

  // Looks at the world now for the multi-step family's steps (reviews call it; Judge does).
  void ObserveSteps() { steps_.Observe(*world_); }
  // The scenario judged now: one verdict per step (done in order at some moment, see
  // StepMonitor), then one per goal predicate on the physics state.
  std::vector<GoalVerdict> Judge();
  // What perception makes of the scene now against ground truth.
  PerceptionCheck CheckPerception() const;

 private:
  Workbench& bench_;
  const scenario::Scenario& scenario_;
  bool oracle_perception_ = false;
  std::unique_ptr<sim::SceneState> world_;
  StepMonitor steps_;
  std::vector<std::string> objects_;
  std::unique_ptr<agent::KecraAgent> agent_;
};

// True when every verdict holds (an empty goal holds).
bool GoalHolds(const std::vector<GoalVerdict>& verdicts);

}  // namespace kecra::harness
