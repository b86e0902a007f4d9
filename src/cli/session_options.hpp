// The options `kecra chat` and `kecra trial` share (the mode, the LLM backend and its cache, the
// perception mode, the checkpoint store, the image folder) and their translation into the
// harness's settings (private to the command line).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "kecra/harness/cell.hpp"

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

// The workbench the options describe, over `scene`. Throws InputError for a bad mode, backend or
// cache mode, and for a checkpoint file that cannot be opened.
std::unique_ptr<harness::Workbench> OpenWorkbench(const SessionOptions& options, std::unique_ptr<sim::SceneModel> scene);
// The cell options the options describe (throws InputError for an unknown mode).
harness::CellOptions CellOptionsOf(const SessionOptions& options);

}  // namespace kecra::cli
