#include "kecra/operators/scripted_answers.hpp"

#include "kecra/core/error.hpp"

namespace kecra::operators {

dialogue::OperatorAnswer ScriptedAnswers::Next(const char* where) {
  if (next_ >= answers_.size()) {
    throw InputError(std::string("the scripted answer list ran out at ") + where + " (after " +
                     std::to_string(answers_.size()) + " answers)");
  }
  return answers_[next_++];
}

dialogue::OperatorAnswer ScriptedAnswers::ReviewTasks(const dialogue::TaskReview& review) {
  reviews_.push_back(dialogue::FormatTaskReview(review));
  return Next("Confirm Tasks");
}

dialogue::OperatorAnswer ScriptedAnswers::ReviewPoses(const dialogue::PoseReview& review) {
  reviews_.push_back(dialogue::FormatPoseReview(review));
  return Next("Confirm Poses");
}

}  // namespace kecra::operators
