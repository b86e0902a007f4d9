#include "kecra/server/http_server.hpp"

#include <arpa/inet.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "kecra/core/error.hpp"
#include "kecra/core/log.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/text.hpp"
#include "kecra/server/api_error.hpp"
#include "kecra/server/console.hpp"
#include "kecra/server/results_browser.hpp"
// After Eigen (through console.hpp): httplib brings in <resolv.h>, whose `_res` macro would
// rename one of Eigen's parameters.
#include <httplib.h>

namespace kecra::server {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The only files served: request path (a pattern that matches itself alone) → file under
// assets/web/ and its type.
struct StaticFile {
  const char* path;
  const char* file;
  const char* type;
};
constexpr StaticFile kStaticFiles[] = {
    {"/", "index.html", "text/html; charset=utf-8"},
    {"/results", "results.html", "text/html; charset=utf-8"},
    {R"(/assets/common\.js)", "common.js", "text/javascript; charset=utf-8"},
    {R"(/assets/console\.js)", "console.js", "text/javascript; charset=utf-8"},
    {R"(/assets/console\.css)", "console.css", "text/css; charset=utf-8"},
    {R"(/assets/results\.js)", "results.js", "text/javascript; charset=utf-8"},
};

constexpr auto kEventPoll = std::chrono::milliseconds(200);
constexpr auto kEventKeepAlive = std::chrono::seconds(15);

std::string ReadWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string());
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void SendJson(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void SendError(httplib::Response& res, int status, const std::string& message) {
  SendJson(res, status, {{"error", message}});
}

// True when `given` is `secret` (not empty), compared in time independent of where they differ.
bool SameSecret(const std::string& given, const std::string& secret) {
  if (secret.empty() || given.size() != secret.size()) return false;
  unsigned char differ = 0;
  for (std::size_t i = 0; i < given.size(); ++i) differ |= static_cast<unsigned char>(given[i] ^ secret[i]);
  return differ == 0;
}

// The value of cookie `name` in a Cookie header, or "".
std::string CookieValue(const std::string& header, const std::string& name) {
  std::size_t at = 0;
  while (at < header.size()) {
    const std::size_t end = std::min(header.find(';', at), header.size());
    const std::string pair = Trim(header.substr(at, end - at));
    if (pair.compare(0, name.size() + 1, name + "=") == 0) return pair.substr(name.size() + 1);
    at = end + 1;
  }
  return "";
}

// The JSON body of a state-changing request; an empty body is {}.
json BodyOf(const httplib::Request& req) {
  if (Trim(req.body).empty()) return json::object();
  try {
    return json::parse(req.body);
  } catch (const json::parse_error& e) {
    throw ApiError(400, std::string("the request body is not valid JSON: ") + e.what());
  }
}

// A positive checkpoint or trial number from a path part.
std::int64_t NumberIn(const std::string& text, const char* what) {
  if (text.empty() || text.size() > 15 || text.find_first_not_of("0123456789") != std::string::npos) {
    throw ApiError(400, std::string(what) + " must be a number, not '" + text + "'");
  }
  return std::stoll(text);
}

// A count or index from a request (offset, limit, trial, image), capped at 2^30: beyond that it
// names nothing, and the readers refuse or find nothing.
int SmallNumberIn(const std::string& text, const char* what) {
  return static_cast<int>(std::min<std::int64_t>(NumberIn(text, what), std::int64_t{1} << 30));
}

// `path` without `suffix` when it ends with it.
bool StripSuffix(std::string& path, const std::string& suffix) {
  if (path.size() <= suffix.size() || path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  path.resize(path.size() - suffix.size());
  return true;
}

// The trailing "/NAME/N" of `path` (e.g. "/image/12"): N, with `path` cut before it; nothing otherwise.
std::optional<std::string> StripNumbered(std::string& path, const std::string& name) {
  const std::string marker = "/" + name + "/";
  const std::size_t at = path.rfind(marker);
  if (at == std::string::npos || at == 0) return std::nullopt;
  const std::string number = path.substr(at + marker.size());
  if (number.empty() || number.find('/') != std::string::npos) return std::nullopt;
  path.resize(at);
  return number;
}

}  // namespace

bool IsLoopback(const std::string& address) {
  if (address == "localhost" || address == "::1") return true;
  in_addr v4{};
  return inet_pton(AF_INET, address.c_str(), &v4) == 1 && (ntohl(v4.s_addr) >> 24) == 127;
}

std::string NewToken() {
  std::random_device device;
  static const char* digits = "0123456789abcdef";
  std::string token;
  for (int i = 0; i < 32; ++i) token.push_back(digits[device() % 16]);
  return token;
}

struct HttpServer::Impl {
  Impl(Console& c, ResultsBrowser* r, ServeOptions o) : console(c), results(r), options(std::move(o)) {}

  Console& console;
  ResultsBrowser* results;
  ServeOptions options;
  httplib::Server http;
  int port = 0;
  std::atomic<bool> stopping{false};
  std::atomic<int> streams{0};
  std::mutex stop_mutex;
  std::condition_variable stop_wake;

  // Runs `handler`, turning its errors into JSON answers.
  template <typename Handler>
  httplib::Server::Handler Guarded(Handler handler) {
    return [handler](const httplib::Request& req, httplib::Response& res) {
      try {
        handler(req, res);
      } catch (const ApiError& e) {
        SendError(res, e.status(), e.what());
      } catch (const InputError& e) {
        SendError(res, 400, e.what());
      } catch (const std::exception& e) {
        Log().error("kecra serve: {} {} failed: {}", req.method, req.path, e.what());
        SendError(res, 500, e.what());
      }
    };
  }

  // The checks every request passes before routing: the token, and for POST the type and origin.
  httplib::Server::HandlerResponse Admit(const httplib::Request& req, httplib::Response& res) {
    if (!options.token.empty() && req.path != "/api/health") {
      std::string given = req.get_header_value("X-Kecra-Token");
      const std::string authorization = req.get_header_value("Authorization");
      if (given.empty() && authorization.rfind("Bearer ", 0) == 0) given = authorization.substr(7);
      if (given.empty()) given = CookieValue(req.get_header_value("Cookie"), "kecra_token");
      if (req.path == "/" && req.has_param("token") && SameSecret(req.get_param_value("token"), options.token)) {
        res.set_header("Set-Cookie", "kecra_token=" + options.token + "; Path=/; HttpOnly; SameSite=Strict");
        res.set_redirect("/");
        return httplib::Server::HandlerResponse::Handled;
      }
      if (!SameSecret(given, options.token)) {
        SendError(res, 401, given.empty() ? "this server needs its token (printed when it started): send it as "
                                            "'Authorization: Bearer TOKEN' or open /?token=TOKEN once"
                                          : "the token sent is not this server's");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    if (req.method == "POST" || req.method == "PUT" || req.method == "DELETE" || req.method == "PATCH") {
      const std::string origin = req.get_header_value("Origin");
      const std::string own = "http://" + req.get_header_value("Host");
      if (!origin.empty() && origin != own) {
        SendError(res, 403, "requests that change state must come from this server's own pages (" + own +
                                "), not from " + origin);
        return httplib::Server::HandlerResponse::Handled;
      }
      const std::string type = req.get_header_value("Content-Type");
      if (type.rfind("application/json", 0) != 0) {
        SendError(res, 415, "a " + req.method + " request needs 'Content-Type: application/json'" +
                                (type.empty() ? std::string() : ", not '" + type + "'"));
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    return httplib::Server::HandlerResponse::Unhandled;
  }

  void SendFile(httplib::Response& res, const fs::path& file, const char* type, bool immutable) {
    res.set_content(ReadWhole(file), type);
    res.set_header("Cache-Control", immutable ? "max-age=31536000, immutable" : "no-cache");
  }

  // GET /api/threads/ID[/events|/image/CP|/checkpoints/CP]
  void GetThread(const httplib::Request& req, httplib::Response& res) {
    std::string rest = req.matches[1];
    if (StripSuffix(rest, "/events")) return Events(rest, res);
    if (const auto number = StripNumbered(rest, "image")) {
      const bool detections = req.has_param("detections") && req.get_param_value("detections") != "0";
      return SendFile(res, console.Image(rest, NumberIn(*number, "the checkpoint"), detections), "image/png", true);
    }
    if (const auto number = StripNumbered(rest, "checkpoints")) {
      return SendJson(res, 200, console.Checkpoint(rest, NumberIn(*number, "the checkpoint")));
    }
    SendJson(res, 200, console.Thread(rest));
  }

  // POST /api/threads/ID/answer|rewind|continue
  void PostThread(const httplib::Request& req, httplib::Response& res) {
    std::string rest = req.matches[1];
    const json body = BodyOf(req);
    if (StripSuffix(rest, "/answer")) return SendJson(res, 202, console.Answer(rest, body));
    if (StripSuffix(rest, "/rewind")) return SendJson(res, 202, console.Rewind(rest, body));
    if (StripSuffix(rest, "/continue")) {
      if (!body.is_object() || !body.empty()) throw ApiError(400, "continue takes an empty JSON object, not " + body.dump());
      return SendJson(res, 202, console.Continue(rest));
    }
    throw ApiError(404, "no route POST " + req.path + " (expected .../answer, .../rewind or .../continue)");
  }

  // Server-sent events of one thread: its summary, then each new checkpoint and activity.
  void Events(const std::string& thread_id, httplib::Response& res) {
    json summary = console.Summary(thread_id);  // 404 before the stream starts
    if (streams.fetch_add(1) >= options.max_event_streams) {
      streams.fetch_sub(1);
      throw ApiError(503, std::to_string(options.max_event_streams) + " event streams are open already; close a tab or poll");
    }
    struct Stream {
      json last;
      std::int64_t last_checkpoint = 0;
      bool first = true;
      std::chrono::steady_clock::time_point last_write = std::chrono::steady_clock::now();
    };
    auto stream = std::make_shared<Stream>();
    stream->last_checkpoint = summary.value("checkpoint_id", std::int64_t{0});
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, thread_id, stream](std::size_t, httplib::DataSink& sink) {
          const auto send = [&](const char* event, const json& data) {
            const std::string text = std::string("event: ") + event + "\ndata: " + data.dump() + "\n\n";
            stream->last_write = std::chrono::steady_clock::now();
            return sink.write(text.data(), text.size());
          };
          try {
            if (stream->first) {
              stream->first = false;
              stream->last = console.Summary(thread_id);
              return send("thread", stream->last);
            }
            {
              std::unique_lock<std::mutex> lock(stop_mutex);
              stop_wake.wait_for(lock, kEventPoll, [this] { return stopping.load(); });
            }
            if (stopping || !sink.is_writable()) {
              sink.done();
              return false;
            }
            for (const graph::CheckpointInfo& info : console.CheckpointsAfter(thread_id, stream->last_checkpoint)) {
              stream->last_checkpoint = info.checkpoint_id;
              if (!send("checkpoint", {{"checkpoint_id", info.checkpoint_id},
                                       {"node", info.node},
                                       {"status", graph::CheckpointStatusName(info.status)}})) {
                return false;
              }
            }
            json now = console.Summary(thread_id);
            if (now["busy"] != stream->last["busy"] || now["checkpoint_id"] != stream->last["checkpoint_id"] ||
                now["status"] != stream->last["status"]) {
              stream->last = now;
              return send("thread", now);
            }
            if (now["activity"] != stream->last["activity"]) {
              stream->last = now;
              return send("activity", {{"activity", now["activity"]}});
            }
            if (std::chrono::steady_clock::now() - stream->last_write > kEventKeepAlive) {
              stream->last_write = std::chrono::steady_clock::now();
              return sink.write(": keep-alive\n\n", 14);
            }
            return true;
          } catch (const std::exception& e) {
            Log().warn("kecra serve: the event stream of thread '{}' ended: {}", thread_id, e.what());
            sink.done();
            return false;
          }
        },
        [this](bool) { streams.fetch_sub(1); });
  }

  void Route() {
    http.new_task_queue = [n = options.threads] { return new httplib::ThreadPool(static_cast<std::size_t>(n)); };
    // SO_REUSEADDR only: httplib's default, SO_REUSEPORT, would let a second server bind the same
    // port and take half of its connections.
    http.set_socket_options([](socket_t sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    http.set_payload_max_length(options.max_body_bytes);
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) { return Admit(req, res); });
    http.set_error_handler(httplib::Server::HandlerWithResponse([this](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
      std::string message = "no route " + req.method + " " + req.path;
      if (res.status == 413) {
        message = "the request body is larger than " + std::to_string(options.max_body_bytes) + " bytes";
      } else if (res.status == 400) {
        message = "the request could not be read";
      } else if (res.status != 404) {
        message = "HTTP " + std::to_string(res.status) + " for " + req.method + " " + req.path;
      }
      SendError(res, res.status, message);
      return httplib::Server::HandlerResponse::Handled;
    }));
    for (const StaticFile& file : kStaticFiles) {
      http.Get(file.path, Guarded([file](const httplib::Request&, httplib::Response& res) {
                 res.set_content(ReadWhole(DataDir() / "assets" / "web" / file.file), file.type);
                 res.set_header("Cache-Control", "no-cache");
                 res.set_header("Content-Security-Policy",
                                "default-src 'self'; img-src 'self' blob:; media-src 'self'; object-src 'none'; "
                                "frame-ancestors 'none'");
               }));
    }
    http.Get("/api/health", Guarded([](const httplib::Request&, httplib::Response& res) { SendJson(res, 200, {{"ok", true}}); }));
    http.Get("/api/info", Guarded([this](const httplib::Request&, httplib::Response& res) {
               json info = console.Info();
               info["results"] = results != nullptr;
               SendJson(res, 200, info);
             }));
    http.Get("/api/threads", Guarded([this](const httplib::Request&, httplib::Response& res) {
               SendJson(res, 200, console.Threads());
             }));
    http.Post("/api/threads", Guarded([this](const httplib::Request& req, httplib::Response& res) {
                SendJson(res, 201, console.Start(BodyOf(req)));
              }));
    http.Get(R"(/api/threads/(.+))", Guarded([this](const httplib::Request& req, httplib::Response& res) { GetThread(req, res); }));
    http.Post(R"(/api/threads/(.+))", Guarded([this](const httplib::Request& req, httplib::Response& res) { PostThread(req, res); }));
    RouteResults();
  }

  ResultsBrowser& Results() {
    if (results == nullptr) throw ApiError(404, "this server was started without --results");
    return *results;
  }

  void RouteResults() {
    http.Get("/api/results/runs", Guarded([this](const httplib::Request&, httplib::Response& res) {
               SendJson(res, 200, Results().Runs());
             }));
    http.Get("/api/results/table1", Guarded([this](const httplib::Request&, httplib::Response& res) {
               SendJson(res, 200, Results().Table1());
             }));
    http.Get("/api/results/trials", Guarded([this](const httplib::Request& req, httplib::Response& res) {
               TrialQuery query;
               query.status = req.get_param_value("status");
               query.category = req.get_param_value("category");
               query.mode = req.get_param_value("mode");
               if (req.has_param("offset")) query.offset = SmallNumberIn(req.get_param_value("offset"), "offset");
               if (req.has_param("limit")) query.limit = SmallNumberIn(req.get_param_value("limit"), "limit");
               SendJson(res, 200, Results().Trials(query));
             }));
    // /api/results/trials/STREAM/INDEX[/images/N|/video]; a stream key may hold '/', so the
    // path is read from its end.
    http.Get(R"(/api/results/trials/(.+))", Guarded([this](const httplib::Request& req, httplib::Response& res) {
               std::string rest = "/" + std::string(req.matches[1]);
               const bool video = StripSuffix(rest, "/video");
               const std::optional<std::string> image = video ? std::nullopt : StripNumbered(rest, "images");
               const std::size_t slash = rest.rfind('/');
               if (slash == std::string::npos || slash == 0) throw ApiError(404, "no trial at " + req.path + " (expected /api/results/trials/STREAM/INDEX)");
               const std::string stream = rest.substr(1, slash - 1);
               const int index = SmallNumberIn(rest.substr(slash + 1), "the trial index");
               if (video) return SendFile(res, Results().TrialVideo(stream, index), "video/mp4", false);
               if (image) {
                 const int n = SmallNumberIn(*image, "the image number");
                 return SendFile(res, Results().TrialImage(stream, index, n), "image/png", false);
               }
               SendJson(res, 200, Results().Trial(stream, index));
             }));
  }
};

HttpServer::HttpServer(Console& console, ResultsBrowser* results, ServeOptions options)
    : impl_(std::make_unique<Impl>(console, results, std::move(options))) {
  const ServeOptions& o = impl_->options;
  if (o.port < 0 || o.port > 65535) throw InputError("--port " + std::to_string(o.port) + " is outside 0-65535");
  if (!IsLoopback(o.bind) && o.token.empty()) {
    throw InputError("binding to " + o.bind + " (not loopback) needs a token: give --token, or let kecra serve make one");
  }
  impl_->Route();
  if (o.port == 0) {
    impl_->port = impl_->http.bind_to_any_port(o.bind);
    if (impl_->port <= 0) throw InputError("cannot listen on " + o.bind + " (any port)");
  } else {
    if (!impl_->http.bind_to_port(o.bind, o.port)) {
      throw InputError("cannot listen on " + o.bind + ":" + std::to_string(o.port) + " (in use, or not an address of this machine)");
    }
    impl_->port = o.port;
  }
}

HttpServer::~HttpServer() { Stop(); }

int HttpServer::port() const { return impl_->port; }

bool HttpServer::Run() { return impl_->http.listen_after_bind(); }

void HttpServer::Stop() {
  {
    std::lock_guard<std::mutex> lock(impl_->stop_mutex);
    impl_->stopping = true;
  }
  impl_->stop_wake.notify_all();
  impl_->http.stop();
}

}  // namespace kecra::server
