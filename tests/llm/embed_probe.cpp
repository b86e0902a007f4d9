// Prints, for every argument, the offline embedder's vector as hex float bits on one line, so
// that two processes (or two machines) can be compared byte for byte.
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "kecra/llm/offline_embedder.hpp"

int main(int argc, char** argv) {
  kecra::llm::OfflineEmbedder embedder;
  std::printf("%s\n", embedder.ModelId().c_str());
  for (int i = 1; i < argc; ++i) {
    for (float value : embedder.Vector(argv[i])) {
      std::uint32_t bits = 0;
      std::memcpy(&bits, &value, sizeof bits);
      std::printf("%08x", static_cast<unsigned>(bits));
    }
    std::printf("\n");
  }
  return 0;
}
