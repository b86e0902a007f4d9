#include "session_options.hpp"

#include "kecra/core/error.hpp"

namespace kecra::cli {

void AddSessionOptions(CLI::App& command, SessionOptions& o) {
  command.add_option("scenario", o.scenario, "Scenario file, or a name under scenarios/")->capture_default_str();
  command.add_option("--seed", o.layout_seed, "Layout seed (randomised scenarios)")->capture_default_str();
  command.add_option("--mode", o.mode, "kecra, no-kg or prompt-only")->capture_default_str();
  command.add_option("--llm", o.llm, "reference (offline planner) or openai (any OpenAI-compatible server)")->capture_default_str();
  command.add_option("--model", o.model, "Chat model name for --llm openai (default gpt-4o)");
  command.add_option("--base-url", o.base_url, "OpenAI-compatible base URL (default $OPENAI_BASE_URL or OpenAI)");
  command.add_option("--cache", o.cache_path, "Record/replay cache file for LLM calls");
  command.add_option("--cache-mode", o.cache_mode, "off, read-write or replay (replay-only)")->capture_default_str();
  command.add_option("--llm-seed", o.llm_seed, "Seed of the reference planner / sent to the server")->capture_default_str();
  command.add_flag("--oracle", o.oracle, "Describe the scene from ground truth instead of perception (ablation)");
  command.add_option("--checkpoints", o.checkpoints, "Checkpoint database (SQLite)")->capture_default_str();
  command.add_option("--images", o.images, "Write the rendered scene at each checkpoint to this folder");
}

std::unique_ptr<harness::Workbench> OpenWorkbench(const SessionOptions& o, std::unique_ptr<sim::SceneModel> scene) {
  agent::ParseAgentMode(o.mode);  // a bad mode is reported before anything is opened
  harness::LlmSettings llm;
  llm.backend = o.llm;
  llm.model = o.model;
  llm.base_url = o.base_url;
  llm.cache_path = o.cache_path;
  llm.cache_mode = llm::ParseCacheMode(o.cache_mode);
  llm.seed = o.llm_seed;
  return std::make_unique<harness::Workbench>(std::move(scene), harness::ChatBackend::Open(llm), o.checkpoints);
}

harness::CellOptions CellOptionsOf(const SessionOptions& o) {
  harness::CellOptions cell;
  cell.mode = agent::ParseAgentMode(o.mode);
  cell.oracle_perception = o.oracle;
  cell.image_dir = o.images;
  return cell;
}

}  // namespace kecra::cli
