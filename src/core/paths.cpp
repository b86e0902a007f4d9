#include "kecra/core/paths.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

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

std::string WhyNotAFile(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  switch (status.type()) {
    case fs::file_type::regular: return "";
    case fs::file_type::directory: return "is a folder, not a file";
    case fs::file_type::fifo: return "is a fifo, not a file";
    case fs::file_type::character: return "is a character device, not a file";
    case fs::file_type::block: return "is a block device, not a file";
    case fs::file_type::socket: return "is a socket, not a file";
    case fs::file_type::not_found: return "does not exist";
    default: return error ? "cannot be read (" + error.message() + ")" : "is not a regular file";
  }
}

std::string ReadInputFile(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes) {
  if (const std::string why = WhyNotAFile(path); !why.empty()) throw InputError(what + " '" + path.string() + "' " + why);
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > max_bytes) {
    throw InputError(what + " '" + path.string() + "' is " + std::to_string(size) + " bytes; the limit is " + std::to_string(max_bytes) +
                     " bytes (docs/limits.md)");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf())) {
    if (size == 0 && in) return "";
    throw InputError("cannot read the " + what + " '" + path.string() + "'");
  }
  return text.str();
}

}  // namespace kecra
