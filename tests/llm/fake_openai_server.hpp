// A fake OpenAI-compatible HTTP server on 127.0.0.1 for tests: serves canned answers in order and
// records every request it received.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kecra::llm::testing {

// One canned answer.
struct CannedAnswer {
  int status = 200;
  std::string body;
  std::map<std::string, std::string> headers;
  bool hang = false;  // never answer (until the server is destroyed)
};

// A request the server received.
struct ReceivedRequest {
  std::string path;
  std::string body;
  std::map<std::string, std::string> headers;  // names lower-cased
};

// Serves POST requests on a free loopback port from a thread of its own.
class FakeOpenAiServer {
 public:
  FakeOpenAiServer();
  ~FakeOpenAiServer();

  // Answers to give, in order; the last one repeats once the others are used.
  void Script(std::vector<CannedAnswer> answers);
  // "http://127.0.0.1:PORT/v1"
  std::string base_url() const;
  int port() const;
  // Number of requests received so far.
  int request_count() const;
  // Copies of the requests received so far.
  std::vector<ReceivedRequest> requests() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A chat completion answer body in OpenAI's format.
std::string ChatAnswerBody(const std::string& content, const std::string& finish_reason = "stop",
                           int prompt_tokens = 11, int completion_tokens = 5);

// A loopback port on which nothing listens (bound once, then closed).
int ClosedLoopbackPort();

}  // namespace kecra::llm::testing
