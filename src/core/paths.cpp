#include "kecra/core/paths.hpp"

#include <cstdlib>

#include "kecra/core/build_info.hpp"
#include "kecra/core/error.hpp"

namespace kecra {

std::filesystem::path DataDir() {
  if (const char* env = std::getenv("KECRA_DATA_DIR"); env && *env) {
    std::filesystem::path dir(env);
    if (!std::filesystem::is_directory(dir / "assets")) {
      throw InputError("KECRA_DATA_DIR='" + dir.string() +
                       "' has no assets/ folder; point it at a kecra checkout or unset it");
    }
    return dir;
  }
  std::filesystem::path dir(build_info::kSourceDataDir);
  if (!std::filesystem::is_directory(dir / "assets")) {
    throw InputError("kecra's data folder '" + dir.string() +
                     "' is gone; set KECRA_DATA_DIR to a folder holding assets/ and scenarios/");
  }
  return dir;
}

std::filesystem::path AssetPath(const std::filesystem::path& relative) {
  return DataDir() / "assets" / relative;
}

std::filesystem::path DefaultSceneModelPath() { return AssetPath("mjcf/scene.xml"); }

}  // namespace kecra
