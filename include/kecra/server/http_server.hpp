// The HTTP side of `kecra serve`: the operator console's page and JSON API over a Console, the
// results browser's over a ResultsBrowser (docs/console.md), with the safety rules: loopback
// unless a token is required, bounded bodies, JSON-only state changes from this origin, files
// from a fixed list only, and errors as {"error": "..."} with a 4xx or 5xx status.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace kecra::server {

class Console;
class ResultsBrowser;

struct ServeOptions {
  std::string bind = "127.0.0.1";  // the address to listen on
  int port = 8080;                 // 0: any free port (see HttpServer::port)
  // Required on every request but /api/health when not empty; must not be empty for an address
  // that is not loopback. Sent as "Authorization: Bearer T", "X-Kecra-Token: T" or the cookie
  // kecra_token (set by opening /?token=T).
  std::string token;
  std::size_t max_body_bytes = 64 * 1024;  // larger request bodies are refused with 413
  int threads = 24;                        // HTTP worker threads (event streams hold one each)
  int max_event_streams = 16;              // open event streams at once; more get 503
};

// True for 127.0.0.0/8, ::1 and "localhost".
bool IsLoopback(const std::string& address);
// A fresh random token of 32 hexadecimal digits (from the system's random device).
std::string NewToken();

class HttpServer {
 public:
  // Binds the address. `results` may be null (no results browser). Throws InputError for an
  // address other than loopback without a token, a port outside [0, 65535], or an address that
  // cannot be bound (in use, not this machine's).
  HttpServer(Console& console, ResultsBrowser* results, ServeOptions options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // The port it listens on.
  int port() const;
  // Serves requests until Stop(); returns false when listening failed.
  bool Run();
  // Stops serving (safe from any thread): open event streams end, Run returns.
  void Stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kecra::server
