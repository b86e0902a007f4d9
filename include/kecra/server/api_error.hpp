// The error of a request to `kecra serve`: an HTTP status and a message naming what was wrong
// with the offending value; the server answers it as {"error": message}.
#pragma once

#include <string>

#include "kecra/core/error.hpp"

namespace kecra::server {

class ApiError : public Error {
 public:
  // `status` is the HTTP status (400, 404, 409, ...); `message` says what and where.
  ApiError(int status, const std::string& message) : Error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

}  // namespace kecra::server
