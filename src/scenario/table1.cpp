#include "kecra/scenario/table1.hpp"

#include <algorithm>
#include <set>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/stable_hash.hpp"

namespace kecra::scenario {

std::filesystem::path CategoryDir(Category category) {
  return DataDir() / "scenarios" / "table1" / CategoryName(category);
}

std::vector<Scenario> LoadCategory(const std::filesystem::path& dir, const sim::SceneModel& scene) {
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(dir.string() + ": not a directory; expected a Table 1 category directory of *.yaml files");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string() + ": no *.yaml files; expected at least one instruction family");
  const auto expected = ParseCategory(dir.filename().string());
  std::vector<Scenario> out;
  std::set<std::string> names;
  for (const auto& file : files) {
    Scenario s = LoadScenario(file, scene);
    if (!s.category) {
      throw InputError(file.string() + ":1:1: no category; expected category: " +
                       (expected ? CategoryName(*expected) : "single_arm, cross_arm or long_horizon"));
    }
    if (expected && *s.category != *expected) {
      throw InputError(file.string() + ":1:1: category " + CategoryName(*s.category) + " in directory " +
                       dir.filename().string() + "; expected category: " + CategoryName(*expected));
    }
    if (!names.insert(s.name).second) {
      throw InputError(file.string() + ":1:1: family name '" + s.name + "' used twice in " + dir.string() +
                       "; expected unique names (they seed the layouts)");
    }
    out.push_back(std::move(s));
  }
  return out;
}

TrialSpec SelectTrial(const std::vector<Scenario>& category_families, int trial_index, std::uint64_t suite_seed) {
  if (category_families.empty()) throw InputError("SelectTrial: no families; expected a loaded category");
  if (trial_index < 0) throw InputError("SelectTrial: trial index " + std::to_string(trial_index) + "; expected >= 0");
  const int families = static_cast<int>(category_families.size());
  TrialSpec t;
  t.trial_index = trial_index;
  t.family = static_cast<std::size_t>(trial_index % families);
  t.variant = (trial_index / families) % kVariantsPerFamily;
  t.scenario = &category_families[t.family];
  if (t.scenario->instructions.size() != static_cast<std::size_t>(kVariantsPerFamily)) {
    throw InputError(t.scenario->path.string() + ": family '" + t.scenario->name + "' has " +
                     std::to_string(t.scenario->instructions.size()) + " instructions; expected 5");
  }
  t.instruction = t.scenario->instructions[static_cast<std::size_t>(t.variant)];
  t.layout_seed = SeedFor(suite_seed, "table1/" + t.scenario->name + "/" + std::to_string(trial_index));
  const std::string category = t.scenario->category ? CategoryName(*t.scenario->category) : "none";
  t.label = category + "/" + t.scenario->name + "/v" + std::to_string(t.variant) + "/t" + std::to_string(trial_index);
  return t;
}

std::vector<Predicate> RequiredRelations(const Scenario& scenario) {
  std::vector<Predicate> source;
  if (!scenario.steps.empty()) {
    for (const Step& step : scenario.steps) source.insert(source.end(), step.predicates.begin(), step.predicates.end());
  } else {
    source = scenario.goal;
  }
  std::vector<Predicate> out;
  for (const Predicate& p : source) {
    if (p.kind == PredicateKind::kStacked) {
      for (std::size_t i = 1; i < p.objects.size(); ++i) {
        Predicate on = p;
        on.kind = PredicateKind::kOnTop;
        on.objects = {p.objects[i]};
        on.reference = p.objects[i - 1];
        out.push_back(on);
      }
    } else if (p.kind == PredicateKind::kOnTop || WorldDirection(p.kind) != Vec3::Zero()) {
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace kecra::scenario
