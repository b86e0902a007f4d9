#include "kecra/sim/mujoco_handlers.hpp"

#include <mujoco/mujoco.h>

#include <mutex>
#include <string>

#include "kecra/core/error.hpp"
#include "kecra/core/log.hpp"

namespace kecra::sim {
namespace {

// MuJoCo calls this instead of printing and exiting; unwinding through MuJoCo's C frames is
// supported on this platform (Debian builds with unwind tables).
void ThrowOnMujocoError(const char* message) {
  throw SimulationError(std::string("MuJoCo error: ") + message);
}

void LogMujocoWarning(const char* message) { Log().warn("MuJoCo warning: {}", message); }

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowOnMujocoError;
    mju_user_warning = LogMujocoWarning;
  });
}

}  // namespace kecra::sim
