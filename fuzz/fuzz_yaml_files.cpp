// libFuzzer target: scenario and suite files as any bytes (the first byte picks which). A bad file
// is an InputError naming FILE:LINE:COL; nothing else may escape or crash. The bytes go through a
// private temporary file, as the loaders read files.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "kecra/core/error.hpp"
#include "kecra/runner/suite.hpp"
#include "kecra/scenario/scenario.hpp"
#include "kecra/sim/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::unique_ptr<kecra::sim::SceneModel> scene = kecra::sim::SceneModel::LoadDefault();
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("kecra_fuzz_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    if (data[0] % 2 == 0) {
      (void)kecra::scenario::LoadScenario(path, *scene);
    } else {
      (void)kecra::runner::LoadSuite(path);
    }
  } catch (const kecra::InputError&) {
  }
  return 0;
}
