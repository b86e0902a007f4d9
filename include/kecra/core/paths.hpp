// Where kecra's data (assets/, scenarios/) lives.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace kecra {

// The folder holding assets/ and scenarios/: $KECRA_DATA_DIR if set, else the source tree
// the binary was built from. Throws InputError if neither has an assets/ folder.
std::filesystem::path DataDir();

// A path under assets/, e.g. AssetPath("mjcf/scene.xml").
std::filesystem::path AssetPath(const std::filesystem::path& relative);

// The default scene's MJCF file.
std::filesystem::path DefaultSceneModelPath();

// Why `path` is not a regular file to read, as words after the path: "does not exist", "is a
// folder", "is a fifo", "is a character device", ...; empty when it is a regular file (or a link
// to one).
std::string WhyNotAFile(const std::filesystem::path& path);

// The most bytes of an input text file (docs/limits.md): YAML files (scenarios, suites) and pose files.
inline constexpr std::uintmax_t kMaxInputFileBytes = 1u << 20;

// The whole of the text file `path`, `what` naming it in messages ("pose file", "scenario file").
// Throws InputError for a path that is not a regular file (WhyNotAFile: a fifo is never read, so
// nothing hangs), a file over `max_bytes`, or one that cannot be read.
std::string ReadInputFile(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes = kMaxInputFileBytes);

}  // namespace kecra
