// The Table 1 suite of the paper (section 4.1): three categories of instruction families under
// scenarios/table1/{single_arm,cross_arm,long_horizon}/, one family per file, five linguistic
// variants each, and the deterministic choice of family, variant and layout for a trial index.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "kecra/scenario/scenario.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::scenario {

// The directory of a category's family files: <data dir>/scenarios/table1/<category name>.
std::filesystem::path CategoryDir(Category category);

// Loads every *.yaml file of a category directory, sorted by file name, against `scene`. Throws
// InputError for a file that does not load, a file whose category differs from the directory's
// name, two families with the same name, or an empty directory.
std::vector<Scenario> LoadCategory(const std::filesystem::path& dir, const sim::SceneModel& scene);

// What one trial of a category runs.
struct TrialSpec {
  int trial_index = 0;
  std::size_t family = 0;       // index into the category's families
  int variant = 0;              // index into the family's five instructions
  std::string instruction;      // that variant's text
  std::uint64_t layout_seed = 0;  // the seed for SampleLayout
  const Scenario* scenario = nullptr;  // points into the vector given to SelectTrial
  std::string label;            // e.g. "single_arm/red_on_blue/v2/t17"
};

// Instruction variants of every Table 1 family.
inline constexpr int kVariantsPerFamily = 5;

// Chooses a trial's family, variant and layout seed: family = index % F, variant =
// (index / F) % 5, layout seed = SeedFor(suite_seed, "table1/<family name>/<index>"). With 20
// families, 100 trials run every family on each of its five variants once, each on its own
// layout. Throws InputError for an empty family list, a negative index or a family without five
// instructions.
TrialSpec SelectTrial(const std::vector<Scenario>& category_families, int trial_index, std::uint64_t suite_seed);

// The relations a plan must make hold, in order: the family's steps, or else its goal's on_top and
// directional predicates (a stack expanded into on_top pairs, bottom first). upright, on_table
// and at predicates are left out.
std::vector<Predicate> RequiredRelations(const Scenario& scenario);

}  // namespace kecra::scenario
