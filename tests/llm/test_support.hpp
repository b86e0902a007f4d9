// Helpers shared by the llm tests.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "kecra/llm/chat_model.hpp"

namespace kecra::llm::testing {

// A fresh, empty folder under the system's temporary folder for one test.
inline std::filesystem::path FreshTempDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("kecra_llm_" + std::string(info->test_suite_name()) + "_" +
                               info->name() + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A chat model that answers "echo: <last message>" and counts its calls.
class EchoChatModel final : public ChatModel {
 public:
  explicit EchoChatModel(std::atomic<int>* calls) : calls_(calls) {}
  ChatResponse Complete(const ChatRequest& request) override {
    ++*calls_;
    ChatResponse response;
    response.text = "echo: " + request.messages.back().content;
    response.finish_reason = "stop";
    response.model = request.model;
    response.usage = {3, 2, 5};
    response.attempts = 1;
    return response;
  }
  std::string Describe() const override { return "echo"; }

 private:
  std::atomic<int>* calls_;
};

}  // namespace kecra::llm::testing
