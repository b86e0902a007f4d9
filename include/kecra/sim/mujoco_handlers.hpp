// MuJoCo's process-wide error and warning hooks, routed into kecra's exceptions and log.
#pragma once

namespace kecra::sim {

// Installs handlers once per process: MuJoCo errors throw SimulationError with MuJoCo's message
// (instead of printing "Press Enter to exit" and blocking), warnings go to the log. Idempotent.
void InstallMujocoHandlers();

}  // namespace kecra::sim
