// The context every benchmark prints with its figures: host, build, versions (google/benchmark's
// habit of storing the run's context beside the numbers).
#pragma once

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "kecra/core/build_info.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::bench {

// The CPU model named in /proc/cpuinfo, or "unknown".
inline std::string CpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

// Prints the run's context as "# key: value" lines.
inline void PrintContext(const std::string& benchmark) {
  char host[256] = "unknown";
  gethostname(host, sizeof(host) - 1);
  std::cout << "# benchmark: " << benchmark << "\n# host: " << host << " (" << std::thread::hardware_concurrency()
            << " cpus, " << CpuModel() << ")\n# kecra: " << build_info::kVersion << " " << build_info::kGitRevision
            << " " << build_info::kBuildType << ", " << build_info::kCompiler << ", GL " << build_info::kGlBackend
            << "\n# MuJoCo: " << mj_versionString() << "\n";
}

// Wall-clock seconds taken by `work`.
template <typename Work>
double Seconds(Work&& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Mean of the values (0 for none).
inline double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

// Median of the values.
inline double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

// Steps per second of a bare mj_step loop on the scene's model from its ready keyframe (no
// controller, no checks): the reference the harness's own stepping is compared with.
inline double BareStepsPerSecond(const sim::SceneModel& scene, int steps = 5000) {
  mjData* d = mj_makeData(scene.mj());
  mj_resetDataKeyframe(scene.mj(), d, scene.ready_key());
  const double seconds = Seconds([&] {
    for (int i = 0; i < steps; ++i) mj_step(scene.mj(), d);
  });
  mj_deleteData(d);
  return steps / seconds;
}

}  // namespace kecra::bench
