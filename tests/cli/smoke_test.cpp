// Smoke trials (label `smoke`): one Table 1 trial per category per mode, end to end with the
// reference planner, perception from rendered frames, real execution and the scripted operator.
// They check that a trial runs to a final status and prints its record, not that it succeeds.
#include <gtest/gtest.h>

#include <regex>

#include "run_command.hpp"

namespace kecra {
namespace {

using testing::RunKecra;

struct SmokeCase {
  const char* category;
  const char* mode;
};

class SmokeTrialTest : public ::testing::TestWithParam<SmokeCase> {};

TEST_P(SmokeTrialTest, RunsToAFinalStatus) {
  const auto [category, mode] = GetParam();
  const auto result = RunKecra(std::string("trial ") + category + " --index 0 --mode " + mode);
  std::smatch status;
  ASSERT_TRUE(std::regex_search(result.output, status,
                                std::regex("status: (success|goal_not_met|step_cap|invalid_output|llm_error|simulation_error|crash)")))
      << result.output;
  EXPECT_EQ(result.status, status[1] == "success" ? 0 : 1) << result.output;
  EXPECT_NE(result.output.find("operator: "), std::string::npos) << result.output;  // the instruction at least
  std::smatch steps;
  ASSERT_TRUE(std::regex_search(result.output, steps, std::regex("steps: ([0-9]+)"))) << result.output;
  if (std::string(mode) == "prompt-only") {
    EXPECT_EQ(steps[1], "1");
  } else if (status[1] == "success") {
    EXPECT_GE(std::stoi(steps[1]), 4);
    EXPECT_EQ(std::stoi(steps[1]) % 2, 0);  // 4 plus 2 per correction
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table1, SmokeTrialTest,
    ::testing::Values(SmokeCase{"single_arm", "kecra"}, SmokeCase{"single_arm", "no-kg"}, SmokeCase{"single_arm", "prompt-only"},
                      SmokeCase{"cross_arm", "kecra"}, SmokeCase{"cross_arm", "no-kg"}, SmokeCase{"cross_arm", "prompt-only"},
                      SmokeCase{"long_horizon", "kecra"}, SmokeCase{"long_horizon", "no-kg"},
                      SmokeCase{"long_horizon", "prompt-only"}),
    [](const ::testing::TestParamInfo<SmokeCase>& case_info) {
      std::string name = std::string(case_info.param.category) + "_" + case_info.param.mode;
      for (char& c : name) c = c == '-' ? '_' : c;
      return name;
    });

}  // namespace
}  // namespace kecra
