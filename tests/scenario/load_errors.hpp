// Test helpers shared by the scenario tests: the default scene, the broken files under data/,
// and checks on the load errors they give.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kecra/core/error.hpp"
#include "kecra/scenario/scenario.hpp"

namespace kecra::scenario::testing {

// The default scene, loaded once per test binary.
inline const sim::SceneModel& Scene() {
  static const std::unique_ptr<sim::SceneModel> scene = sim::SceneModel::LoadDefault();
  return *scene;
}

// A file under tests/scenario/data/.
inline std::filesystem::path Data(const std::string& name) {
  return std::filesystem::path(KECRA_SCENARIO_TEST_DATA) / name;
}

// Loads a broken file and returns the InputError's message ("" if none was thrown).
inline std::string ErrorOf(const std::string& name) {
  try {
    LoadScenario(Data(name), Scene());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The file fails to load with an error naming it, the 1-based `line`, every fragment, and what was expected.
inline void ExpectError(const std::string& file, int line, const std::vector<std::string>& fragments) {
  const std::string message = ErrorOf(file);
  ASSERT_FALSE(message.empty()) << file << " loaded without an error";
  EXPECT_NE(message.find(Data(file).string() + ":" + std::to_string(line) + ":"), std::string::npos)
      << "wanted line " << line << " in: " << message;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(message.find(fragment), std::string::npos) << "wanted '" << fragment << "' in: " << message;
  }
  EXPECT_NE(message.find("expected"), std::string::npos) << message;
}

}  // namespace kecra::scenario::testing
