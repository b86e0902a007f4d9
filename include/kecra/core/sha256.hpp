// SHA-256 (FIPS 180-4) for content keys that must be the same on every machine, e.g. the LLM
// record/replay cache. Not meant for secrets: no constant-time guarantees.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace kecra {

// Incremental SHA-256: Update() any number of times, then Finish() once.
class Sha256 {
 public:
  Sha256();
  // Appends `size` bytes at `data` to the message.
  void Update(const void* data, std::size_t size);
  // Appends the bytes of `text` to the message.
  void Update(std::string_view text) { Update(text.data(), text.size()); }
  // Pads the message and returns the 32-byte digest; the object must not be used afterwards.
  std::array<std::uint8_t, 32> Finish();

 private:
  void Compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_{};
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

// SHA-256 digest of the bytes of `text`.
std::array<std::uint8_t, 32> Sha256Digest(std::string_view text);

// SHA-256 digest of the bytes of `text` as 64 lower-case hex digits.
std::string Sha256Hex(std::string_view text);

}  // namespace kecra
