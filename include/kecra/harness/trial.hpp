// One benchmark trial, run and judged from outside the agent (the place OMPL's Benchmark has):
// set the scenario's seeded layout up at the cell, let the scripted operator (who knows the goal
// and the hidden preferences) answer at the checkpoints, run the episode, then judge the goal on
// the physics state after the episode ended. A trial that throws is a kCrash record; it never
// takes the caller down.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "kecra/harness/cell.hpp"
#include "kecra/harness/trial_result.hpp"
#include "kecra/scenario/table1.hpp"

namespace kecra::harness {

// What to do when the checkpoint store already holds the trial's thread (an earlier run of the
// same trial, finished or not; checkpoints are never deleted).
enum class ExistingThread {
  kRefuse,   // throw InputError naming the thread and its last checkpoint
  kResume,   // continue that thread from its last checkpoint (a finished one is judged again)
  kRestart,  // run the trial again on a new thread "<label>#2" (then #3, ...)
};

struct TrialRequest {
  scenario::TrialSpec spec;          // family, variant, instruction, layout seed, label (scenario::SelectTrial)
  std::uint64_t operator_seed = 0;   // seeds the scripted operator's words
  ExistingThread existing = ExistingThread::kRefuse;
  std::function<void(const DialogueTurn&)> on_turn;  // each line of the dialogue as it happens (may be empty)
};

// How an episode that ran at a cell turned out, judged from outside the agent.
struct Judgement {
  TrialStatus status = TrialStatus::kCrash;
  std::string detail;  // the verdicts' reasons when the episode ended normally, else why it stopped
  std::vector<GoalVerdict> verdicts;
};

// Judges `episode` at `cell` after it ended: the scenario's goal on the physics state now,
// combined with how the episode ended (an approved or executed episode succeeds when the goal holds).
Judgement JudgeEpisode(Cell& cell, const agent::EpisodeResult& episode);

// The thread a request runs on: the trial's label, or (kRestart, when the label's thread exists)
// the first free "<label>#N". Throws InputError naming the thread and its last checkpoint when it
// exists and the request says kRefuse.
std::string TrialThread(graph::Checkpointer& checkpoints, const TrialRequest& request);

// Runs one trial on the workbench. Throws InputError only for a bad request (no scenario, an
// existing thread with kRefuse); everything that goes wrong inside the trial is in the record.
TrialResult RunTrial(Workbench& bench, const TrialRequest& request, const CellOptions& options);

}  // namespace kecra::harness
