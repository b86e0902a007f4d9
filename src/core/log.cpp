#include "kecra/core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <cstdlib>
#include <mutex>

namespace kecra {

spdlog::logger& Log() {
  static std::once_flag once;
  static std::shared_ptr<spdlog::logger> logger;  // spdlog's API hands out shared_ptr
  std::call_once(once, [] {
    logger = spdlog::stderr_color_mt("kecra");
    logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
    const char* level = std::getenv("KECRA_LOG_LEVEL");
    logger->set_level(level ? spdlog::level::from_str(level) : spdlog::level::info);
  });
  return *logger;
}

}  // namespace kecra
