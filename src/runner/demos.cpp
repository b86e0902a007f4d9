#include "kecra/runner/demos.hpp"

#include <set>

#include "kecra/core/error.hpp"

namespace kecra::runner {

harness::DemonstrationSet ExtractDemonstrations(ResultsDb& db) {
  TrialFilter filter;
  filter.mode = "kecra";
  const std::vector<StoredTrial> trials = db.Trials(filter);
  if (trials.empty()) throw InputError(db.path().string() + " holds no trial of the full system (mode kecra) to extract demonstrations from");
  harness::DemonstrationSet set;
  std::set<std::string> families;
  int successes = 0;
  for (const StoredTrial& t : trials) {
    successes += t.result.status == harness::TrialStatus::kSuccess;
    auto demonstration = harness::DemonstrationOf(t.result);
    if (!demonstration || !families.insert(demonstration->category + "/" + demonstration->family).second) continue;
    set.items.push_back(std::move(*demonstration));
  }
  const TableContext context = db.Context();
  set.provenance = {{"made_by", "kecra demos extract"},
                    {"results", db.path().filename().string()},
                    {"suite", context.suite},
                    {"seed", context.seed},
                    {"revision", context.revision},
                    {"extracted_at", UtcNow()},
                    {"kecra_trials", trials.size()},
                    {"kecra_successes", successes},
                    {"rule", "the first full-mode success with one execution of each family, in stream and trial order; a trial is "
                             "never shown its own family's demonstration"}};
  return set;
}

}  // namespace kecra::runner
