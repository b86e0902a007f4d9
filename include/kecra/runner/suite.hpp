// Benchmark suites (bench/suites/*.yaml, docs/suites.md): which trials of which categories run
// in which modes, with which model, perception and memory, under one suite seed; and the streams
// a suite is run as. A stream is one (variant, category, mode, model) sequence of trials in index
// order; long-term memory accumulates within a stream and never across streams.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/agent/episode.hpp"
#include "kecra/core/enum_names.hpp"
#include "kecra/harness/chat_backend.hpp"
#include "kecra/memory/episode_memory.hpp"
#include "kecra/scenario/scenario.hpp"

namespace kecra::runner {

// Which trials get a video of their execution.
enum class VideoPolicy { kNone, kFailures, kAll };
inline constexpr EnumName<VideoPolicy> kVideoPolicyNames[] = {
    {VideoPolicy::kNone, "none"}, {VideoPolicy::kFailures, "failures"}, {VideoPolicy::kAll, "all"}};
static_assert(IsCompleteTable(kVideoPolicyNames));

// The trials of one category: indices first .. first + trials - 1 (scenario::SelectTrial).
struct CategoryTrials {
  scenario::Category category = scenario::Category::kSingleArm;
  int trials = 0;
  int first = 0;
};

// One setting of the system under test: the suite's own, or a named variant of it (an ablation).
struct SuiteVariant {
  std::string name;  // "" for the suite's own settings
  std::vector<agent::AgentMode> modes;
  harness::LlmSettings llm;
  bool oracle_perception = false;
  memory::MemorySettings memory;  // scope fresh or frozen (a suite's streams run in parallel)
  std::filesystem::path demonstrations;  // prompt-only demonstrations file (empty: none)
  int demonstrations_per_prompt = 3;
};

struct Suite {
  std::filesystem::path path;  // the file it was read from
  std::string name;
  std::string description;
  std::uint64_t seed = 2025;
  std::vector<CategoryTrials> categories;
  std::vector<SuiteVariant> variants;  // at least one; the suite's own settings are the first unless `variants` replaces them
  VideoPolicy video = VideoPolicy::kNone;
};

// One stream of a suite.
struct StreamSpec {
  std::string key;    // "variant|category|mode|model", unique in the suite
  std::string label;  // for people: "single_arm kecra", "oracle single_arm kecra"
  int variant = 0;  // index into Suite::variants
  scenario::Category category = scenario::Category::kSingleArm;
  agent::AgentMode mode = agent::AgentMode::kKecra;
  std::string model;  // the chat model name the stream sends
  int first = 0;
  int trials = 0;
  double expected_cost = 0.0;  // relative wall time (a single-arm kecra trial is 1)
};

// The most trials one category of a suite may run (a documented limit of the suite format).
inline constexpr int kMaxTrialsPerCategory = 100000;

// Reads a suite file strictly: unknown keys, wrong types, values out of range, unknown modes,
// categories, backends, cache modes, memory scopes or perception modes are InputErrors naming
// FILE:LINE:COL and what was expected. Relative demonstrations paths are under assets/; relative
// cache and graph paths are the working directory's.
Suite LoadSuite(const std::filesystem::path& path);
// A suite file, or a name under bench/suites/ ("table1" is bench/suites/table1.yaml). Throws
// InputError when neither exists.
std::filesystem::path FindSuite(const std::string& path_or_name);

// The suite's streams: for each variant, each category, each of its modes, in that order.
std::vector<StreamSpec> StreamsOf(const Suite& suite);
// The streams of shard `shard` (1-based) of `count`: whole streams, balanced by expected cost
// (longest first, each to the lightest shard; ties to the lower shard). Throws InputError for
// shard outside [1, count] or more shards than streams.
std::vector<StreamSpec> ShardOf(const std::vector<StreamSpec>& streams, int shard, int count);

// Where a suite's model is reached and its answers are kept, given at run time (a cluster job
// knows its server's address and its own cache file only then). Empty fields change nothing.
struct LlmTransport {
  std::string base_url;              // the OpenAI-compatible server, e.g. http://gpu-node:8000/v1
  std::filesystem::path cache_path;  // the record/replay cache file
};

// Sets `transport`'s non-empty fields in every variant of `suite` (the suite's own settings and
// each ablation). They are not part of SuiteHash: results of one suite stay one suite.
void OverrideLlmTransport(Suite& suite, const LlmTransport& transport);

// The suite resolved (every default filled in) as JSON: what a results database records, and
// what its identity hash is computed from.
nlohmann::json ResolvedSuite(const Suite& suite);
// SHA-256 hex of ResolvedSuite's compact dump without what cannot change a trial's result: the
// path, the description, the video policy and the transport of each variant's model (its base
// URL, cache file, cache mode and per-attempt timeout). Resume and merge compare it.
std::string SuiteHash(const Suite& suite);

}  // namespace kecra::runner
