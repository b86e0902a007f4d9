// An OpenAI-compatible server on loopback that answers with the reference planner and the offline
// embedder, and injects faults at seeded random requests: HTTP 500 and 503, 429 with Retry-After,
// a stall beyond the client's timeout, an answer cut off mid-body, garbage bytes in a 200 answer
// and a dropped connection. An "outage" makes every attempt of one request fail (503), so that
// the call fails for good. Every request is logged as one JSON line. The server echoes the bearer
// token it is sent into its answers and error bodies, as a careless proxy would, so that tests can
// check that the key is kept out of everything the client stores.
//
// Usage: kecra_fault_server --port-file F --log F [--port P] [--seed S] [--fault-rate R]
//                           [--outage-rate Q] [--stall-s X]
// Runs until SIGTERM or SIGINT. One request per connection (the client opens one per attempt).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/core/stable_hash.hpp"
#include "kecra/llm/offline_embedder.hpp"
#include "kecra/planner/reference_planner.hpp"

namespace {

using nlohmann::json;

std::atomic<bool> stopping{false};

void OnStop(int) { stopping = true; }

// The kinds of injected faults, as the log names them.
const std::vector<std::string> kFaults = {"http_500", "http_503", "http_429", "stall", "truncated", "garbage", "drop"};

struct Options {
  int port = 0;
  std::string port_file, log;
  std::uint64_t seed = 1;
  double fault_rate = 0.0, outage_rate = 0.0, stall_s = 3.0;
};

struct Request {
  std::string method, path, body, bearer;
};

// Reads one HTTP request (headers and a Content-Length body); false when the peer closed first.
bool ReadRequest(int fd, Request& request) {
  std::string data;
  char buffer[65536];
  std::size_t header_end = std::string::npos;
  while ((header_end = data.find("\r\n\r\n")) == std::string::npos) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return false;
    data.append(buffer, static_cast<std::size_t>(n));
  }
  const std::string head = data.substr(0, header_end);
  std::size_t length = 0;
  std::size_t line_start = 0;
  for (std::size_t line = 0;; ++line) {
    const std::size_t line_end = head.find("\r\n", line_start);
    const std::string text = head.substr(line_start, line_end == std::string::npos ? std::string::npos : line_end - line_start);
    if (line == 0) {
      const std::size_t space = text.find(' ');
      request.method = text.substr(0, space);
      request.path = text.substr(space + 1, text.find(' ', space + 1) - space - 1);
    } else {
      const std::size_t colon = text.find(':');
      std::string name = text.substr(0, colon);
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      std::string value = colon == std::string::npos ? "" : text.substr(colon + 1);
      value.erase(0, value.find_first_not_of(' '));
      if (name == "content-length") length = std::stoul(value);
      if (name == "authorization" && value.rfind("Bearer ", 0) == 0) request.bearer = value.substr(7);
    }
    if (line_end == std::string::npos) break;
    line_start = line_end + 2;
  }
  request.body = data.substr(header_end + 4);
  while (request.body.size() < length) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return false;
    request.body.append(buffer, static_cast<std::size_t>(n));
  }
  return true;
}

void SendAll(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

std::string Response(int status, const std::string& reason, const std::string& body, const std::string& extra_headers = "") {
  return "HTTP/1.1 " + std::to_string(status) + " " + reason + "\r\nContent-Type: application/json\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\nConnection: close\r\n" + extra_headers + "\r\n" + body;
}

class FaultServer {
 public:
  explicit FaultServer(Options options) : options_(std::move(options)), log_(options_.log, std::ios::app) {}

  // The answer body of a request without a fault.
  std::string Answer(const Request& request) {
    const json in = json::parse(request.body);
    if (request.path.find("/embeddings") != std::string::npos) {
      std::vector<std::string> texts;
      for (const json& text : in.at("input")) texts.push_back(text.get<std::string>());
      const kecra::llm::Embeddings embeddings = embedder_.Embed(texts);
      json data = json::array();
      for (std::size_t i = 0; i < embeddings.vectors.size(); ++i) {
        data.push_back({{"object", "embedding"}, {"index", i}, {"embedding", embeddings.vectors[i]}});
      }
      return json{{"object", "list"}, {"data", data}, {"model", in.value("model", "") + " " + request.bearer},
                  {"usage", {{"prompt_tokens", 0}, {"total_tokens", 0}}}}
          .dump();
    }
    kecra::llm::ChatRequest chat;
    chat.model = in.at("model").get<std::string>();
    chat.messages = in.at("messages").get<std::vector<kecra::llm::ChatMessage>>();
    const std::uint64_t seed = in.contains("seed") ? in["seed"].get<std::uint64_t>() : 1;
    const kecra::llm::ChatResponse answer = Planner(seed).Complete(chat);
    return json{{"id", "chatcmpl-" + request.bearer},
                {"object", "chat.completion"},
                {"model", chat.model},
                {"system_fingerprint", "fp-" + request.bearer},
                {"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", answer.text}}}, {"finish_reason", "stop"}}}},
                {"usage", {{"prompt_tokens", answer.usage.prompt_tokens}, {"completion_tokens", answer.usage.completion_tokens},
                           {"total_tokens", answer.usage.prompt_tokens + answer.usage.completion_tokens}}}}
        .dump();
  }

  // Serves one connection.
  void Serve(int fd) {
    Request request;
    if (!ReadRequest(fd, request)) {
      ::close(fd);
      return;
    }
    const bool chat = request.path.find("/chat/completions") != std::string::npos;
    const std::uint64_t body_hash = kecra::StableHash(request.body);
    std::string fault = "none";
    bool outage = false;
    std::int64_t seq = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      seq = next_seq_++;
      const int occurrence = seen_[body_hash]++;
      std::mt19937_64 random(kecra::HashCombine(kecra::HashCombine(options_.seed, body_hash), static_cast<std::uint64_t>(occurrence)));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      if (occurrence == 0) outages_[body_hash] = chat && unit(random) < options_.outage_rate;
      outage = outages_[body_hash];
      if (outage) {
        fault = "http_503";
      } else if (unit(random) < options_.fault_rate) {
        fault = kFaults[std::uniform_int_distribution<std::size_t>(0, kFaults.size() - 1)(random)];
      }
      log_ << json{{"seq", seq}, {"path", request.path}, {"fault", fault}, {"outage", outage}, {"authorized", !request.bearer.empty()},
                   {"body_hash", std::to_string(body_hash)}}
                  .dump()
           << "\n"
           << std::flush;
    }
    const std::string echo = " (request for key " + request.bearer + ")";
    if (fault == "none") {
      std::string body;
      try {
        body = Answer(request);
      } catch (const std::exception& e) {
        SendAll(fd, Response(400, "Bad Request", json{{"error", {{"message", std::string("cannot answer: ") + e.what()}}}}.dump()));
        ::close(fd);
        return;
      }
      SendAll(fd, Response(200, "OK", body));
    } else if (fault == "http_500") {
      SendAll(fd, Response(500, "Internal Server Error", json{{"error", {{"message", "injected internal error" + echo}}}}.dump()));
    } else if (fault == "http_503") {
      SendAll(fd, Response(503, "Service Unavailable", json{{"error", {{"message", "injected overload" + echo}}}}.dump()));
    } else if (fault == "http_429") {
      SendAll(fd, Response(429, "Too Many Requests", json{{"error", {{"message", "injected rate limit" + echo}}}}.dump(), "Retry-After: 1\r\n"));
    } else if (fault == "stall") {
      const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.stall_s);
      while (!stopping && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } else if (fault == "truncated") {
      const std::string full = Response(200, "OK", json{{"id", request.bearer}, {"padding", std::string(400, 'x')}}.dump());
      SendAll(fd, full.substr(0, full.size() - 200));
    } else if (fault == "garbage") {
      SendAll(fd, Response(200, "OK", "<html>proxy error" + echo + "</html>\x01\xff"));
    }  // "drop": nothing is sent
    ::close(fd);
  }

  int Run() {
    const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
    const int yes = 1;
    ::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<std::uint16_t>(options_.port));
    socklen_t length = sizeof address;
    if (::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listener, 64) != 0 ||
        ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
      std::fprintf(stderr, "fault server: cannot listen on port %d: %s\n", options_.port, std::strerror(errno));
      return 1;
    }
    {
      const std::string partial = options_.port_file + ".partial";
      std::ofstream(partial) << ntohs(address.sin_port) << "\n";
      std::rename(partial.c_str(), options_.port_file.c_str());  // whole or absent
    }
    std::vector<std::thread> threads;
    while (!stopping) {
      timeval wait{0, 100000};
      fd_set ready;
      FD_ZERO(&ready);
      FD_SET(listener, &ready);
      if (::select(listener + 1, &ready, nullptr, nullptr, &wait) <= 0) continue;
      const int fd = ::accept(listener, nullptr, nullptr);
      if (fd >= 0) threads.emplace_back([this, fd] { Serve(fd); });
    }
    ::close(listener);
    for (std::thread& t : threads) t.join();
    return 0;
  }

 private:
  kecra::llm::ChatModel& Planner(std::uint64_t seed) {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    auto& planner = planners_[seed];
    if (!planner) planner = kecra::planner::MakeReferencePlanner(seed);
    return *planner;
  }

  Options options_;
  std::ofstream log_;
  std::mutex mutex_, planner_mutex_;
  std::int64_t next_seq_ = 0;
  std::map<std::uint64_t, int> seen_;
  std::map<std::uint64_t, bool> outages_;
  std::map<std::uint64_t, std::unique_ptr<kecra::llm::ChatModel>> planners_;
  kecra::llm::OfflineEmbedder embedder_;
};

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--port") options.port = std::stoi(value);
    else if (flag == "--port-file") options.port_file = value;
    else if (flag == "--log") options.log = value;
    else if (flag == "--seed") options.seed = std::stoull(value);
    else if (flag == "--fault-rate") options.fault_rate = std::stod(value);
    else if (flag == "--outage-rate") options.outage_rate = std::stod(value);
    else if (flag == "--stall-s") options.stall_s = std::stod(value);
    else {
      std::fprintf(stderr, "fault server: unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  if (options.port_file.empty() || options.log.empty()) {
    std::fprintf(stderr, "fault server: --port-file and --log are required\n");
    return 2;
  }
  struct sigaction action {};
  action.sa_handler = OnStop;
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
  return FaultServer(std::move(options)).Run();
}
