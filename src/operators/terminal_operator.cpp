#include "kecra/operators/terminal_operator.hpp"

#include <istream>
#include <ostream>
#include <string>

#include "kecra/core/text.hpp"

namespace kecra::operators {

using dialogue::OperatorAnswer;

TerminalOperator::TerminalOperator(std::istream& in, std::ostream& out, graph::Checkpointer* checkpoints)
    : in_(in), out_(out), checkpoints_(checkpoints) {}

void TerminalOperator::Notify(const std::string& message) { out_ << "note: " << message << "\n"; }

OperatorAnswer TerminalOperator::ReadAnswer(const std::string& thread_id) {
  for (;;) {
    out_ << "[approve | your correction | rewind N | history | quit]> " << std::flush;
    std::string line;
    if (!std::getline(in_, line)) throw OperatorQuit("the input ended; the thread '" + thread_id + "' can be resumed");
    const std::string answer = Trim(line);
    const std::string lower = Lower(answer);
    if (answer.empty()) continue;
    if (lower == "approve" || lower == "yes" || lower == "y" || lower == "ok") return OperatorAnswer::Approve();
    if (lower == "quit" || lower == "exit") throw OperatorQuit("quit; the thread '" + thread_id + "' can be resumed");
    if (lower == "history") {
      if (!checkpoints_) {
        out_ << "no checkpoint store\n";
        continue;
      }
      for (const auto& info : checkpoints_->History(thread_id)) {
        out_ << "  checkpoint " << info.checkpoint_id << " (parent "
             << (info.parent_id ? std::to_string(*info.parent_id) : std::string("-")) << "): " << info.node << ", "
             << graph::CheckpointStatusName(info.status) << ", step " << info.step_count << "\n";
      }
      continue;
    }
    if (lower.rfind("rewind", 0) == 0) {
      try {
        return OperatorAnswer::Rewind(std::stoll(answer.substr(6)));
      } catch (const std::exception&) {
        out_ << "say 'rewind N' with a checkpoint number (see 'history')\n";
        continue;
      }
    }
    return OperatorAnswer::Correct(answer);
  }
}

OperatorAnswer TerminalOperator::ReviewTasks(const dialogue::TaskReview& review) {
  out_ << "\n" << dialogue::FormatTaskReview(review);
  return ReadAnswer(review.thread_id);
}

OperatorAnswer TerminalOperator::ReviewPoses(const dialogue::PoseReview& review) {
  out_ << "\n" << dialogue::FormatPoseReview(review);
  return ReadAnswer(review.thread_id);
}

}  // namespace kecra::operators
