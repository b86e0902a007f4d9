// The process-wide logger: spdlog to standard error, level from KECRA_LOG_LEVEL (default "info").
#pragma once

#include <spdlog/spdlog.h>

namespace kecra {

// Returns kecra's logger; created on first use, thread safe.
spdlog::logger& Log();

}  // namespace kecra
