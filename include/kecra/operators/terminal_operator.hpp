// The operator for people: reads answers at the terminal. At each checkpoint it shows what a
// person needs (the proposed sub-tasks, or the executed poses with what happened, and the path of
// the rendered scene image) and reads one line: "approve" (or yes/ok/y), a correction in words,
// "rewind N" to go back to checkpoint N, "history" to list the thread's checkpoints, "quit".
#pragma once

#include <iosfwd>

#include "kecra/core/error.hpp"
#include "kecra/dialogue/operator.hpp"
#include "kecra/graph/checkpointer.hpp"

namespace kecra::operators {

// Thrown when the person types "quit" or the input ends; the episode stays in the checkpoint
// store and can be resumed later.
class OperatorQuit : public Error {
 public:
  using Error::Error;
};

class TerminalOperator final : public dialogue::Operator {
 public:
  // `checkpoints` (may be null) lets "history" list the thread's checkpoints.
  TerminalOperator(std::istream& in, std::ostream& out, graph::Checkpointer* checkpoints);
  dialogue::OperatorAnswer ReviewTasks(const dialogue::TaskReview& review) override;
  dialogue::OperatorAnswer ReviewPoses(const dialogue::PoseReview& review) override;
  std::string Describe() const override { return "terminal"; }
  void Notify(const std::string& message) override;

 private:
  dialogue::OperatorAnswer ReadAnswer(const std::string& thread_id);
  std::istream& in_;
  std::ostream& out_;
  graph::Checkpointer* checkpoints_;
};

}  // namespace kecra::operators
