// The options `kecra chat` and `kecra trial` share (the mode, the LLM backend and its cache, the
// perception mode, the checkpoint store, the image folder, long-term memory) and their
// translation into the harness's settings (private to the command line).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "kecra/harness/cell.hpp"
#include "kecra/memory/episode_memory.hpp"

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
  std::string embedding_model;       // openai embeddings (default text-embedding-3-small)
  std::string memory = "fresh";      // fresh, file or frozen (kecra mode)
  std::string kg_file;               // the knowledge-graph file (file, frozen)
  memory::RetrievalOptions retrieval;
};

// What a session opened: the workbench, long-term memory (kecra mode only) and the cell options
// that use it.
struct Session {
  std::unique_ptr<harness::Workbench> bench;
  std::unique_ptr<memory::EpisodeMemory> memory;
  harness::CellOptions cell;
};

// Adds the shared options to a subcommand.
void AddSessionOptions(CLI::App& command, SessionOptions& options);

// The session the options describe, over `scene`. Throws InputError for a bad mode, backend,
// cache mode or memory scope, StorageError for a checkpoint or graph file that cannot be used
// (and InputError for a graph of another embedder), before anything runs.
Session OpenSession(const SessionOptions& options, std::unique_ptr<sim::SceneModel> scene);

}  // namespace kecra::cli
