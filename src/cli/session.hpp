// What `kecra chat` and `kecra trial` share: a scenario loaded into a world with a renderer,
// perception, a chat model (the reference planner or an OpenAI-compatible server, optionally
// through the record/replay cache), a checkpoint store and the agent (private to the CLI).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "kecra/agent/agent.hpp"
#include "kecra/graph/checkpointer.hpp"
#include "kecra/llm/response_cache.hpp"

namespace kecra::cli {

struct SessionOptions {
  std::string scenario = "default";  // a file, or a name under scenarios/
  std::uint64_t layout_seed = 0;
  std::string mode = "kecra";        // kecra, no-kg, prompt-only
  std::string llm = "reference";     // reference or openai
  std::string model;                 // the chat model name (openai); default gpt-4o
  std::string base_url;              // overrides OPENAI_BASE_URL
  std::string cache_path;            // record/replay cache file (empty: none)
  std::string cache_mode = "read-write";
  std::uint64_t llm_seed = 1;
  bool oracle = false;
  std::string checkpoints = "kecra_checkpoints.db";
  std::string images;                // folder for checkpoint images (empty: none)
};

// Adds the shared options to a subcommand.
void AddSessionOptions(CLI::App& command, SessionOptions& options);

// The scenario's perturbations as executor slips (the scenario counts poses from 1).
std::vector<motion::SlipEvent> SlipsOf(const scenario::Scenario& scenario, const sim::SceneModel& scene);

// A scenario given as a path, or as a name under scenarios/ ("handover"); InputError if neither.
std::filesystem::path ResolveScenario(const std::string& argument);

struct Session {
  scenario::LoadedScenario loaded;
  std::unique_ptr<sim::SceneState> world;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<perception::Perceiver> perceiver;
  std::unique_ptr<llm::ResponseCache> cache;
  std::unique_ptr<llm::ChatModel> chat;
  std::unique_ptr<graph::Checkpointer> checkpoints;
  std::unique_ptr<agent::KecraAgent> agent;
  std::vector<std::string> objects;  // display names of the objects on the table
};

// Loads options.scenario, places its layout (options.layout_seed), lets it settle, builds the agent.
std::unique_ptr<Session> OpenSession(const SessionOptions& options);
// The same for a scenario already loaded, with its layout seed and the executor's options.
std::unique_ptr<Session> OpenSession(const SessionOptions& options, scenario::LoadedScenario loaded,
                                     std::uint64_t layout_seed, const motion::ExecutorOptions& executor = {});

}  // namespace kecra::cli
