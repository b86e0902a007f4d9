// Where kecra's data (assets/, scenarios/) lives.
#pragma once

#include <filesystem>

namespace kecra {

// The folder holding assets/ and scenarios/: $KECRA_DATA_DIR if set, else the source tree
// the binary was built from. Throws InputError if neither has an assets/ folder.
std::filesystem::path DataDir();

// A path under assets/, e.g. AssetPath("mjcf/scene.xml").
std::filesystem::path AssetPath(const std::filesystem::path& relative);

// The default scene's MJCF file.
std::filesystem::path DefaultSceneModelPath();

}  // namespace kecra
