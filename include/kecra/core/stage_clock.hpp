// Where a worker's time goes: wall time per stage of a trial (physics, rendering, perception,
// the planner, long-term memory, databases), accumulated per thread. A StageTimer charges the
// time of its scope to its stage, exclusive of nested timers (a nested stage's time is charged
// to the nested stage only), so the stages never count a second twice.
#pragma once

#include <array>
#include <cstddef>

#include "kecra/core/enum_names.hpp"

namespace kecra {

enum class Stage { kPhysics, kRendering, kPerception, kPlanner, kMemory, kDatabase };
inline constexpr EnumName<Stage> kStageNames[] = {{Stage::kPhysics, "physics"},       {Stage::kRendering, "rendering"},
                                                  {Stage::kPerception, "perception"}, {Stage::kPlanner, "planner"},
                                                  {Stage::kMemory, "memory"},         {Stage::kDatabase, "database"}};
static_assert(IsCompleteTable(kStageNames));
inline constexpr std::size_t kStageCount = std::size(kStageNames);

// Seconds per stage, indexed by Stage.
struct StageSeconds {
  std::array<double, kStageCount> seconds{};
  double operator[](Stage stage) const { return seconds[static_cast<std::size_t>(stage)]; }
  StageSeconds operator-(const StageSeconds& earlier) const;
};

// The time charged to each stage on this thread so far (timers still open included up to now).
StageSeconds ThreadStageSeconds();

// Charges the wall time of its scope to `stage` on this thread, minus nested timers' time.
class StageTimer {
 public:
  explicit StageTimer(Stage stage);
  ~StageTimer();
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  StageTimer* outer_;
  Stage stage_;
};

}  // namespace kecra
