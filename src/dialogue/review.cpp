#include <sstream>

#include "kecra/dialogue/operator.hpp"

namespace kecra::dialogue {

std::string FormatTaskReview(const TaskReview& review) {
  std::ostringstream out;
  out << "== Confirm Tasks (checkpoint " << review.checkpoint_id << ", round " << review.round << ")\n"
      << review.environment << "\nProposed sub-tasks:\n" << vocab::DescribeTaskList(review.tasks);
  if (!review.image.empty()) out << "Scene image: " << review.image.string() << "\n";
  return out.str();
}

std::string FormatPoseReview(const PoseReview& review) {
  std::ostringstream out;
  out << "== Confirm Poses (checkpoint " << review.checkpoint_id << ", round " << review.round << ")\n"
      << "Executed poses:\n" << vocab::FormatPoseList(review.poses) << "\n" << review.execution.Summary();
  if (!review.execution.dropped_objects.empty() && review.world != nullptr) {
    out << "Dropped:";
    for (const int object : review.execution.dropped_objects) {
      out << " " << review.world->model().objects().at(static_cast<std::size_t>(object)).display_name;
    }
    out << "\n";
  }
  if (!review.image.empty()) out << "Scene image: " << review.image.string() << "\n";
  return out.str();
}

}  // namespace kecra::dialogue
