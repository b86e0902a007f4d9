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
  command.add_option("--embedding-model", o.embedding_model, "Embedding model for --llm openai (default text-embedding-3-small)");
  command.add_option("--memory", o.memory, "Long-term memory (kecra mode): fresh (a new graph), file (--kg, read and extended) or frozen (--kg, read only)")
      ->capture_default_str();
  command.add_option("--kg", o.kg_file, "Knowledge-graph file (SQLite) for --memory file or frozen");
  command.add_option("--kg-k", o.retrieval.k, "Examples per retrieval")->capture_default_str();
  command.add_option("--kg-floor", o.retrieval.floor, "Similarity floor of retrieval (cosine)")->capture_default_str();
  command.add_option("--kg-maturity", o.retrieval.max_corrections, "Plan Tasks retrieves past episodes with at most this many corrections")
      ->capture_default_str();
}

Session OpenSession(const SessionOptions& o, std::unique_ptr<sim::SceneModel> scene) {
  Session session;
  session.cell.mode = agent::ParseAgentMode(o.mode);  // bad options are reported before anything is opened
  session.cell.oracle_perception = o.oracle;
  session.cell.image_dir = o.images;
  memory::MemorySettings memory;
  memory.scope = memory::ParseMemoryScope(o.memory);
  memory.file = o.kg_file;
  memory.retrieval = o.retrieval;
  memory.retrieval.Validate();
  if (memory.scope == memory::MemoryScope::kFresh && !o.kg_file.empty()) {
    throw InputError("--kg " + o.kg_file + " is given with --memory fresh; use --memory file (read and extend it) or frozen (read only)");
  }
  harness::LlmSettings llm;
  llm.backend = o.llm;
  llm.model = o.model;
  llm.embedding_model = o.embedding_model;
  llm.base_url = o.base_url;
  llm.cache_path = o.cache_path;
  llm.cache_mode = llm::ParseCacheMode(o.cache_mode);
  llm.seed = o.llm_seed;
  // The files named by the options (checkpoints, cache, graph) are bad input when they do not
  // open: a folder, a missing folder, a file that is not SQLite or of a newer schema.
  try {
    session.bench = std::make_unique<harness::Workbench>(std::move(scene), harness::ChatBackend::Open(llm), o.checkpoints);
    if (session.cell.mode == agent::AgentMode::kKecra) {
      session.memory = memory::OpenMemory(memory, session.bench->chat().embedder());
      session.cell.memory = session.memory.get();
    }
  } catch (const StorageError& e) {
    throw InputError(e.what());
  }
  return session;
}

}  // namespace kecra::cli
