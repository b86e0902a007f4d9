// Extracting the prompt-only baseline's demonstrations from a results database (the paper:
// "demonstrations extracted from KECRA's own successful dialogues").
#pragma once

#include "kecra/harness/demonstrations.hpp"
#include "kecra/runner/results_db.hpp"

namespace kecra::runner {

// The first demonstration of each family (harness::DemonstrationOf: a full-mode success with one
// execution), in the order of the database's streams and trial indices, with the provenance
// (suite, seed, revision, the database, the trials looked at). Throws InputError when the
// database holds no full-mode trial.
harness::DemonstrationSet ExtractDemonstrations(ResultsDb& db);

}  // namespace kecra::runner
