// The prompt-only baseline's demonstrations, made as the paper made them ("demonstrations
// extracted from KECRA's own successful dialogues"): from full-mode trials that succeeded with one
// execution (their pose list solved the task from the starting scene), each with the dialogue's
// instruction, the operator's corrections, the approved sub-tasks, the environment the poses were
// planned from and the poses. A trial is never shown a demonstration of its own family.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/harness/trial_result.hpp"
#include "kecra/vocab/pose.hpp"
#include "kecra/vocab/task.hpp"

namespace kecra::harness {

struct Demonstration {
  std::string category;       // e.g. "single_arm"
  std::string family;         // the scenario (family) name
  std::string source;         // the trial label it was extracted from
  std::string instruction;
  std::vector<std::string> feedback;  // the operator's corrections, in order
  std::vector<vocab::SubTask> tasks;  // the approved sub-tasks
  std::string environment;    // the description the poses were planned from
  std::vector<vocab::Pose> poses;     // the pose list that solved it
};

struct DemonstrationSet {
  nlohmann::json provenance = nlohmann::json::object();  // suite, seed, revision, results file, ...
  std::vector<Demonstration> items;                       // at most one per family, in extraction order
};

// Demonstrations shown per prompt-only prompt by default.
inline constexpr int kDemonstrationsPerPrompt = 3;

// The demonstration a trial's episode gives: a full-mode (kecra) success whose episode executed
// once; nullopt otherwise.
std::optional<Demonstration> DemonstrationOf(const TrialResult& trial);

// Reads a demonstrations file (JSON: {"provenance": {...}, "demonstrations": [...]}). Throws
// InputError naming the file and the entry for anything malformed (at most 10,000 entries).
DemonstrationSet LoadDemonstrations(const std::filesystem::path& path);
// Writes `set` as JSON to `path`. Throws InputError when the file cannot be written.
void SaveDemonstrations(const DemonstrationSet& set, const std::filesystem::path& path);
// assets/demonstrations/table1.json, the shipped set (see its provenance).
std::filesystem::path DefaultDemonstrationsPath();

// The demonstrations section text for a trial of `family` in `category`: the first `count`
// demonstrations of that category whose family differs, in the set's order, worded as
// "Demonstration N" blocks. Empty when there are none.
std::string DemonstrationsFor(const DemonstrationSet& set, const std::string& category, const std::string& family,
                              int count = kDemonstrationsPerPrompt);

}  // namespace kecra::harness
