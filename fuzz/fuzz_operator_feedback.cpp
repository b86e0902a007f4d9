// libFuzzer target: operator feedback, what a person types at the checkpoints of `kecra chat`, over
// any bytes. The bytes are the terminal's input. TerminalOperator reads them line by line into
// answers (approve, a correction, rewind N, history, quit) at Confirm Tasks and then, once the
// tasks are approved, at Confirm Poses, as the agent asks; a rewind is looked up in a checkpoint
// store of the thread, as the agent does. The corrections go into the prompt the agent sends next
// (Plan Tasks after Confirm Tasks, Generate Poses after Confirm Poses, worded as the agent words
// them); the last such prompt of each checkpoint, which holds all of its corrections, is read
// back and answered by the reference planner, which interprets the feedback, and its answer is
// parsed as the agent parses it. Every step gives an interpretation or a kecra::Error, never a
// crash; and the answers keep their shape (an approval carries no text, a correction is one
// trimmed, non-empty line, never one of the command words).
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "kecra/agent/prompts.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/text.hpp"
#include "kecra/dialogue/operator.hpp"
#include "kecra/graph/checkpointer.hpp"
#include "kecra/llm/chat_model.hpp"
#include "kecra/operators/terminal_operator.hpp"
#include "kecra/planner/prompt.hpp"
#include "kecra/planner/reference_planner.hpp"
#include "kecra/vocab/pose.hpp"
#include "kecra/vocab/task.hpp"

namespace {

using kecra::dialogue::OperatorAnswer;

constexpr const char* kThread = "fuzz/operator-feedback";
constexpr const char* kInstruction = "Put the red cube beside the blue cube, then stack the green cube on the purple cube.";
// At most this many answers are read per input: the agent's step cap (20) ends an episode after
// at most nine correction rounds (an answer and a new plan each).
constexpr int kMaxAnswers = 10;

// The environment as perception describes the default layout of the Table 1 cell.
constexpr const char* kEnvironment =
    "Environment (perception: rendered RGB-D):\n"
    "- The red cube is 0.051 m long, 0.050 m wide and 0.050 m high; its centre is at (0.500, -0.975, 0.010) m in "
    "the left arm's base frame and at (0.500, 0.025, 0.010) m in the right arm's base frame.\n"
    "- The blue cube is 0.050 m long, 0.051 m wide and 0.050 m high; its centre is at (0.600, -0.900, 0.010) m in "
    "the left arm's base frame and at (0.600, 0.100, 0.010) m in the right arm's base frame.\n"
    "- The green cube is 0.050 m long, 0.050 m wide and 0.049 m high; its centre is at (0.700, 0.000, 0.010) m in "
    "the left arm's base frame and at (0.700, 1.000, 0.010) m in the right arm's base frame.\n"
    "- The purple cube is 0.050 m long, 0.050 m wide and 0.050 m high; its centre is at (0.500, -0.100, 0.010) m in "
    "the left arm's base frame and at (0.500, 0.900, 0.010) m in the right arm's base frame.\n";

// The plan the operator reviews at Confirm Tasks (and approves before Confirm Poses).
constexpr const char* kPlan =
    R"({"tasks": [)"
    R"({"action": "pick", "object": "red cube", "arm": "right"},)"
    R"({"action": "place", "object": "red cube", "arm": "right", "relation": "left_of", "reference": "blue cube"},)"
    R"({"action": "pick", "object": "green cube", "arm": "left"},)"
    R"({"action": "place", "object": "green cube", "arm": "left", "relation": "on_top", "reference": "purple cube"}]})";

// A pose answer read as the agent reads it: the JSON in the text, else the text, as a pose list.
kecra::vocab::PoseListParse ReadPoses(const std::string& answer) {
  const auto extracted = kecra::vocab::ExtractJson(answer);
  return kecra::vocab::ParsePoseList(extracted ? extracted->dump() : answer);
}

// Everything that stays the same from one input to the next: the prompts, the planner, the
// reviews shown and a checkpoint store holding the thread the operator is answering in.
struct Fixture {
  kecra::agent::PromptLibrary prompts = kecra::agent::PromptLibrary::LoadDefault();
  kecra::planner::ReferencePlanner planner;
  kecra::graph::Checkpointer checkpoints{":memory:"};
  kecra::dialogue::TaskReview task_review;
  kecra::dialogue::PoseReview pose_review;

  Fixture() {
    const kecra::vocab::TaskListParse plan = kecra::vocab::ParseTaskList(kPlan);
    if (!plan.ok()) __builtin_trap();
    task_review.instruction = pose_review.instruction = kInstruction;
    task_review.environment = kEnvironment;
    task_review.tasks = pose_review.tasks = plan.tasks;
    task_review.thread_id = pose_review.thread_id = kThread;
    // The poses shown at Confirm Poses are the planner's own for the approved plan.
    const kecra::vocab::PoseListParse poses = ReadPoses(planner.Answer(PoseRequest({})));
    if (!poses.ok()) __builtin_trap();
    pose_review.poses = poses.poses;
    task_review.checkpoint_id = Checkpoint(std::nullopt, "confirm_tasks");
    pose_review.checkpoint_id = Checkpoint(task_review.checkpoint_id, "confirm_poses");
    Checkpoint(pose_review.checkpoint_id, "end");
  }

  // Appends a checkpoint of the thread (interrupted at a confirm node, else ended); its id.
  std::int64_t Checkpoint(std::optional<std::int64_t> parent, const std::string& node) {
    kecra::graph::NewCheckpoint checkpoint;
    checkpoint.thread_id = kThread;
    checkpoint.parent_id = parent;
    checkpoint.node = node;
    checkpoint.state = {{"instruction", kInstruction}};
    if (node != "end") {
      checkpoint.status = kecra::graph::CheckpointStatus::kInterrupted;
      checkpoint.interrupt = {{"checkpoint", node}};
    } else {
      checkpoint.status = kecra::graph::CheckpointStatus::kEnded;
    }
    return checkpoints.Append(checkpoint);
  }

  // The Plan Tasks request after corrections at Confirm Tasks, worded as the agent words them.
  kecra::llm::ChatRequest PlanRequest(const std::vector<std::string>& corrections) const {
    std::vector<std::string> feedback;
    for (const std::string& c : corrections) feedback.push_back("The operator rejected an earlier plan and said: \"" + c + "\"");
    return Request("plan_tasks", {{"environment", kEnvironment},
                                  {"examples", "None."},
                                  {"previous_plan", kecra::vocab::FormatTaskList(task_review.tasks)},
                                  {"feedback", Section(feedback)},
                                  {"instruction", kInstruction}});
  }

  // The Generate Poses request after corrections at Confirm Poses, worded as the agent words them.
  kecra::llm::ChatRequest PoseRequest(const std::vector<std::string>& corrections) const {
    std::vector<std::string> feedback;
    for (const std::string& c : corrections) feedback.push_back("After the previous execution the operator said: \"" + c + "\"");
    return Request("generate_poses", {{"environment", kEnvironment},
                                      {"tasks", kecra::vocab::FormatTaskList(pose_review.tasks)},
                                      {"examples", "None."},
                                      {"feedback", Section(feedback)},
                                      {"instruction", kInstruction}});
  }

 private:
  static std::string Section(const std::vector<std::string>& lines) {
    return lines.empty() ? "None." : kecra::Join(lines, "\n");
  }

  kecra::llm::ChatRequest Request(const std::string& node, const std::map<std::string, std::string>& values) const {
    kecra::llm::ChatRequest request;
    request.model = "reference";
    request.messages = {{kecra::llm::Role::kSystem, prompts.Template(node + ".system")},
                        {kecra::llm::Role::kUser, prompts.Render(node + ".user", values)}};
    return request;
  }
};

// Traps unless the answer has one of the three shapes and its text is what the operator meant.
void CheckShape(const OperatorAnswer& answer) {
  if (answer.approved) {
    if (!answer.correction.empty() || answer.rewind_to) __builtin_trap();
    return;
  }
  if (answer.rewind_to) {
    if (!answer.correction.empty()) __builtin_trap();
    return;
  }
  const std::string& text = answer.correction;
  if (text.empty() || text != kecra::Trim(text) || text.find('\n') != std::string::npos) __builtin_trap();
  const std::string lower = kecra::Lower(text);
  for (const char* word : {"approve", "yes", "y", "ok", "quit", "exit", "history"}) {
    if (lower == word) __builtin_trap();
  }
  if (lower.rfind("rewind", 0) == 0) __builtin_trap();  // a rewind without a number is asked again
}

// The agent's next step after the corrections: the request read back as the reference planner
// reads it (one feedback line per correction: a correction is one line, so it cannot end its
// section early or start another), the planner's answer, in which the feedback is interpreted,
// and that answer parsed as the agent parses it (a task list or a pose list).
void Interpret(Fixture& fixture, const kecra::llm::ChatRequest& request, std::size_t corrections, bool tasks) {
  if (kecra::planner::ReadPrompt(request).feedback.size() != corrections) __builtin_trap();
  try {
    const std::string answer = fixture.planner.Complete(request).text;
    if (tasks) {
      const kecra::vocab::TaskListParse parse = kecra::vocab::ParseTaskList(answer);
      if (parse.ok() && parse.tasks.size() > kecra::vocab::kMaxSubTasks) __builtin_trap();
    } else {
      (void)ReadPoses(answer);
    }
  } catch (const kecra::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture fixture;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out;
  kecra::operators::TerminalOperator terminal(in, out, &fixture.checkpoints);
  std::vector<std::string> task_corrections, pose_corrections;
  bool at_poses = false;
  try {
    for (int answers = 0; answers < kMaxAnswers; ++answers) {
      out.str("");
      const OperatorAnswer answer =
          at_poses ? terminal.ReviewPoses(fixture.pose_review) : terminal.ReviewTasks(fixture.task_review);
      CheckShape(answer);
      if (answer.rewind_to) {  // the agent looks the checkpoint up and tells the operator when it cannot
        try {
          if (fixture.checkpoints.Get(*answer.rewind_to).info.thread_id != kThread) __builtin_trap();
        } catch (const kecra::InputError& e) {
          terminal.Notify(e.what());
        }
        continue;
      }
      if (answer.approved) {
        if (at_poses) break;
        at_poses = true;
        continue;
      }
      (at_poses ? pose_corrections : task_corrections).push_back(answer.correction);
    }
  } catch (const kecra::Error&) {  // quit, or the input ended: the thread stays resumable
  }
  // The last prompt of each checkpoint holds every correction made there.
  if (!task_corrections.empty()) Interpret(fixture, fixture.PlanRequest(task_corrections), task_corrections.size(), true);
  if (!pose_corrections.empty()) Interpret(fixture, fixture.PoseRequest(pose_corrections), pose_corrections.size(), false);
  return 0;
}
