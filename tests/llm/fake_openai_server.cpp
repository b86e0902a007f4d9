#include "fake_openai_server.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

namespace kecra::llm::testing {

struct FakeOpenAiServer::Impl {
  httplib::Server server;
  std::thread thread;
  int port = 0;
  mutable std::mutex mutex;
  std::condition_variable released;
  bool stopping = false;
  std::vector<CannedAnswer> answers{CannedAnswer{200, ChatAnswerBody("ok"), {}, false}};
  std::size_t next = 0;
  std::vector<ReceivedRequest> received;
};

FakeOpenAiServer::FakeOpenAiServer() : impl_(std::make_unique<Impl>()) {
  Impl* impl = impl_.get();
  impl->server.Post(".*", [impl](const httplib::Request& request, httplib::Response& response) {
    CannedAnswer answer;
    {
      std::unique_lock<std::mutex> lock(impl->mutex);
      ReceivedRequest copy{request.path, request.body, {}};
      for (const auto& [name, value] : request.headers) {
        std::string lower = name;
        std::transform(lower.begin(), lower.end(), lower.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        copy.headers[lower] = value;
      }
      impl->received.push_back(std::move(copy));
      answer = impl->answers[std::min(impl->next, impl->answers.size() - 1)];
      ++impl->next;
      if (answer.hang) {
        impl->released.wait_for(lock, std::chrono::seconds(10), [impl] { return impl->stopping; });
      }
    }
    response.status = answer.status;
    for (const auto& [name, value] : answer.headers) response.set_header(name.c_str(), value);
    response.set_content(answer.body, "application/json");
  });
  impl->port = impl->server.bind_to_any_port("127.0.0.1");
  if (impl->port <= 0) throw std::runtime_error("fake server: cannot bind a loopback port");
  impl->thread = std::thread([impl] { impl->server.listen_after_bind(); });
  for (int i = 0; i < 500 && !impl->server.is_running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

FakeOpenAiServer::~FakeOpenAiServer() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->released.notify_all();
  impl_->server.stop();
  impl_->thread.join();
}

void FakeOpenAiServer::Script(std::vector<CannedAnswer> answers) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->answers = std::move(answers);
  impl_->next = 0;
}

std::string FakeOpenAiServer::base_url() const {
  return "http://127.0.0.1:" + std::to_string(impl_->port) + "/v1";
}

int FakeOpenAiServer::port() const { return impl_->port; }

int FakeOpenAiServer::request_count() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return static_cast<int>(impl_->received.size());
}

std::vector<ReceivedRequest> FakeOpenAiServer::requests() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->received;
}

std::string ChatAnswerBody(const std::string& content, const std::string& finish_reason,
                           int prompt_tokens, int completion_tokens) {
  const nlohmann::json body = {
      {"id", "chatcmpl-test"},
      {"object", "chat.completion"},
      {"created", 1700000000},
      {"model", "fake-model-2024"},
      {"choices",
       {{{"index", 0},
         {"message", {{"role", "assistant"}, {"content", content}}},
         {"finish_reason", finish_reason}}}},
      {"usage",
       {{"prompt_tokens", prompt_tokens},
        {"completion_tokens", completion_tokens},
        {"total_tokens", prompt_tokens + completion_tokens}}}};
  return body.dump();
}

int ClosedLoopbackPort() {
  const int socket_fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (socket_fd < 0) throw std::runtime_error("cannot create a socket");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;  // any free port
  socklen_t length = sizeof address;
  if (::bind(socket_fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::getsockname(socket_fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    ::close(socket_fd);
    throw std::runtime_error("cannot bind a loopback port");
  }
  ::close(socket_fd);  // never listened on: connections are refused
  return ntohs(address.sin_port);
}

}  // namespace kecra::llm::testing
