#include "kecra/core/stage_clock.hpp"

#include <chrono>

namespace kecra {
namespace {

using Clock = std::chrono::steady_clock;

struct ThreadClock {
  StageSeconds totals;
  StageTimer* open = nullptr;     // the innermost open timer
  Stage open_stage = Stage::kPhysics;
  Clock::time_point since{};      // when the innermost open timer last started counting
};

thread_local ThreadClock clock_of_thread;

// Charges the time since the last switch to the innermost open timer's stage.
void ChargeOpen(Clock::time_point now) {
  ThreadClock& c = clock_of_thread;
  if (c.open) c.totals.seconds[static_cast<std::size_t>(c.open_stage)] += std::chrono::duration<double>(now - c.since).count();
  c.since = now;
}

}  // namespace

StageSeconds StageSeconds::operator-(const StageSeconds& earlier) const {
  StageSeconds out;
  for (std::size_t i = 0; i < kStageCount; ++i) out.seconds[i] = seconds[i] - earlier.seconds[i];
  return out;
}

StageSeconds ThreadStageSeconds() {
  ChargeOpen(Clock::now());
  return clock_of_thread.totals;
}

StageTimer::StageTimer(Stage stage) : outer_(clock_of_thread.open), stage_(stage) {
  ChargeOpen(Clock::now());
  clock_of_thread.open = this;
  clock_of_thread.open_stage = stage;
}

StageTimer::~StageTimer() {
  ChargeOpen(Clock::now());
  clock_of_thread.open = outer_;
  clock_of_thread.open_stage = outer_ ? outer_->stage_ : Stage::kPhysics;
}

}  // namespace kecra
