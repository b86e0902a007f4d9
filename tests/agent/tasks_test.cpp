#include "kecra/agent/tasks.hpp"

#include <gtest/gtest.h>

namespace kecra::agent {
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
}

}  // namespace
}  // namespace kecra::agent
