#include "kecra/vocab/task.hpp"

#include <gtest/gtest.h>

#include "kecra/core/error.hpp"

namespace kecra::vocab {
namespace {

TEST(TaskListTest, ParsesStructuredSubTasksInsideProse) {
  const auto parse = ParseTaskList(R"(Sure! ```json
{"tasks": [{"action": "pick", "object": "red cube", "arm": "right", "description": "grab it"},
           {"action": "place", "object": "red cube", "arm": "right", "relation": "on_top", "reference": "blue cube", "description": "stack"}]}
```)");
  ASSERT_TRUE(parse.ok()) << parse.errors[0];
  ASSERT_EQ(parse.tasks.size(), 2u);
  EXPECT_EQ(parse.tasks[1].action, Action::kPlace);
  EXPECT_EQ(*parse.tasks[1].reference, "blue cube");
  EXPECT_EQ(ParseTaskList(FormatTaskList(parse.tasks)).tasks.size(), 2u);
  EXPECT_NE(DescribeTaskList(parse.tasks).find("2. place red cube on_top blue cube with the right arm"), std::string::npos);
}

TEST(TaskListTest, NamesEveryProblem) {
  const auto parse = ParseTaskList(R"({"tasks": [{"action": "fly", "object": "red cube", "arm": "right"},
      {"action": "place", "object": "red cube", "arm": "middle", "relation": "beside", "colour": 3}]})");
  ASSERT_FALSE(parse.ok());
  std::string all;
  for (const auto& e : parse.errors) all += e + "\n";
  EXPECT_NE(all.find("task 1: \"action\" must be one of"), std::string::npos) << all;
  EXPECT_NE(all.find("task 2 has an unknown field \"colour\""), std::string::npos) << all;
  EXPECT_NE(all.find("\"arm\" must be \"left\" or \"right\", got \"middle\""), std::string::npos) << all;
  EXPECT_NE(all.find("unknown relation \"beside\""), std::string::npos) << all;
  EXPECT_NE(all.find("needs \"relation\" and \"reference\""), std::string::npos) << all;
  EXPECT_FALSE(ParseTaskList("no json here").ok());
  EXPECT_FALSE(ParseTaskList("{\"tasks\": []}").ok());
  EXPECT_FALSE(ParseTaskList("{\"plan\": 1}").ok());
  // Over the limit: one error with the count, not one per task.
  std::string many = "{\"tasks\": [";
  for (std::size_t i = 0; i <= kMaxSubTasks; ++i) many += std::string(i ? "," : "") + R"({"action": "pick", "object": "red cube", "arm": "right"})";
  const auto too_many = ParseTaskList(many + "]}");
  ASSERT_EQ(too_many.errors.size(), 1u);
  EXPECT_EQ(too_many.errors[0], "\"tasks\" lists 65 sub-tasks; at most 64 per answer");
}

}  // namespace
}  // namespace kecra::vocab

namespace kecra::vocab {
namespace {

TEST(TaskListTest, JsonCodecRoundTripsTypedFields) {
  SubTask task;
  task.action = Action::kMove;
  task.object = "green cube";
  task.arm = Arm::kLeft;
  task.relation = Relation::kInFrontOf;
  task.reference = "purple cube";
  task.description = "slide it forward";
  const nlohmann::json j = task;
  EXPECT_EQ(j.at("arm"), "left");
  EXPECT_EQ(j.at("relation"), "in_front_of");
  EXPECT_EQ(j.get<SubTask>(), task);
  SubTask ready;
  ready.action = Action::kReady;
  ready.arm = Arm::kRight;
  EXPECT_EQ(nlohmann::json(ready).get<SubTask>(), ready);
  EXPECT_FALSE(nlohmann::json(ready).contains("relation"));
  EXPECT_THROW(nlohmann::json::parse(R"({"action": "pick", "object": "red cube", "arm": "up"})").get<SubTask>(), InputError);
}

TEST(TaskListTest, NameTablesGiveBothDirectionsForEveryValue) {
  for (const auto& row : kActionNames) EXPECT_EQ(ParseAction(ActionName(row.value)), row.value) << row.name;
  for (const auto& row : kRelationNames) EXPECT_EQ(ParseRelation(RelationName(row.value)), row.value) << row.name;
  for (const auto& row : kArmNames) EXPECT_EQ(ParseArm(ArmName(row.value)), row.value) << row.name;
  EXPECT_FALSE(ParseRelation("beside"));
  EXPECT_FALSE(ParseArm("middle"));
  EXPECT_EQ(OtherArm(Arm::kLeft), Arm::kRight);
  EXPECT_EQ(NameList(kRelationNames), "on_top, left_of, right_of, in_front_of, behind or at");
}

}  // namespace
}  // namespace kecra::vocab
