// Helpers shared by the graph tests.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

namespace kecra::graph::testing {

// A fresh, empty folder under the system's temporary folder for one test.
inline std::filesystem::path FreshTempDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("kecra_graph_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                               std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs `statement`, expects it to throw `Exception` with every one of `parts` in its message.
#define KECRA_EXPECT_THROW_WITH(statement, Exception, ...)                                   \
  do {                                                                                        \
    try {                                                                                     \
      statement;                                                                              \
      ADD_FAILURE() << "expected " #Exception " from " #statement;                            \
    } catch (const Exception& error) {                                                        \
      for (const std::string& part : std::initializer_list<std::string>{__VA_ARGS__}) {        \
        EXPECT_NE(std::string(error.what()).find(part), std::string::npos)                    \
            << "message '" << error.what() << "' lacks '" << part << "'";                     \
      }                                                                                       \
    }                                                                                         \
  } while (false)

}  // namespace kecra::graph::testing
