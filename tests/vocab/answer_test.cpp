// The bound on one model answer: the task-list and pose-list readers refuse a longer one with one
// clear problem, and the kept copy of a long answer is cut at a character boundary, says how long
// the answer was, and stays over the bound so that no reader takes it.
#include <gtest/gtest.h>

#include "kecra/core/text.hpp"
#include "kecra/vocab/answer.hpp"
#include "kecra/vocab/pose.hpp"
#include "kecra/vocab/task.hpp"

namespace kecra::vocab {
namespace {

// A valid one-pose answer padded with spaces to `bytes` bytes.
std::string PoseAnswerOf(std::size_t bytes) {
  std::string text = "[[0.5, 0, 0.1, 0, 3.1416, 0, 0, 0]]";
  text.resize(bytes, ' ');
  return text;
}

TEST(AnswerBoundTest, ReadersRefuseAnswersOverTheBound) {
  EXPECT_TRUE(ParsePoseList(PoseAnswerOf(kMaxAnswerBytes)).ok());  // exactly at the bound
  const PoseListParse poses = ParsePoseList(PoseAnswerOf(kMaxAnswerBytes + 1));
  ASSERT_EQ(poses.issues.size(), 1u);
  EXPECT_EQ(poses.issues[0].kind, PoseIssueKind::kAnswerTooLong);
  EXPECT_EQ(poses.issues[0].Text(), AnswerTooLongProblem());
  EXPECT_NE(AnswerTooLongProblem().find("65536 bytes"), std::string::npos) << AnswerTooLongProblem();
  EXPECT_TRUE(poses.poses.empty());

  std::string tasks = R"({"tasks": [{"arm": "left", "action": "pick", "object": "red cube"}]})";
  tasks.resize(kMaxAnswerBytes + 10, ' ');
  const TaskListParse parse = ParseTaskList(tasks);
  ASSERT_EQ(parse.errors.size(), 1u);
  EXPECT_EQ(parse.errors[0], AnswerTooLongProblem());
  EXPECT_FALSE(AnswerTooLong(std::string(kMaxAnswerBytes, 'x')));
  EXPECT_TRUE(AnswerTooLong(std::string(kMaxAnswerBytes + 1, 'x')));
}

TEST(AnswerBoundTest, KeptAnswersAreCutAtACharacterAndStayOverTheBound) {
  EXPECT_EQ(KeptAnswer("short"), "short");
  // Two-byte characters straddling the bound: the cut never splits one.
  std::string long_answer = "a";
  while (long_answer.size() < 3 * kMaxAnswerBytes) long_answer += "\xc3\xa9";  // é
  const std::string kept = KeptAnswer(long_answer);
  EXPECT_FALSE(FirstInvalidUtf8(kept).has_value());
  EXPECT_GT(kept.size(), kMaxAnswerBytes);
  EXPECT_LT(kept.size(), kMaxAnswerBytes + 200);
  EXPECT_NE(kept.find("the answer was " + std::to_string(long_answer.size()) + " bytes"), std::string::npos);
  EXPECT_TRUE(AnswerTooLong(kept));
  EXPECT_EQ(ParsePoseList(kept).issues.at(0).kind, PoseIssueKind::kAnswerTooLong);
}

}  // namespace
}  // namespace kecra::vocab
