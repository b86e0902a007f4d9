// An operator that answers from a fixed list, in order (tests and scripted demos).
#pragma once

#include <string>
#include <vector>

#include "kecra/dialogue/operator.hpp"

namespace kecra::operators {

// Answers from a fixed list, in order; throws InputError when it runs out. Keeps every review it
// was shown, so that a test can check what the operator saw.
class ScriptedAnswers final : public dialogue::Operator {
 public:
  explicit ScriptedAnswers(std::vector<dialogue::OperatorAnswer> answers) : answers_(std::move(answers)) {}
  dialogue::OperatorAnswer ReviewTasks(const dialogue::TaskReview& review) override;
  dialogue::OperatorAnswer ReviewPoses(const dialogue::PoseReview& review) override;
  std::string Describe() const override { return "scripted-list"; }
  // How many answers were given.
  std::size_t used() const { return next_; }
  // Every review shown, as FormatTaskReview / FormatPoseReview wrote it, in order.
  const std::vector<std::string>& reviews() const { return reviews_; }

 private:
  dialogue::OperatorAnswer Next(const char* where);
  std::vector<dialogue::OperatorAnswer> answers_;
  std::size_t next_ = 0;
  std::vector<std::string> reviews_;
};

}  // namespace kecra::operators
