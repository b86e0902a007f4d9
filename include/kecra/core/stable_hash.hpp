// Stable hashing for seeds: the same bytes give the same value on every machine and compiler
// (std::hash gives no such promise).
#pragma once

#include <cstdint>
#include <string_view>

namespace kecra {

// 64-bit FNV-1a hash of the bytes of `text`.
std::uint64_t StableHash(std::string_view text);

// Mixes `value` into `seed` (splitmix64 finaliser over the sum); order matters.
std::uint64_t HashCombine(std::uint64_t seed, std::uint64_t value);

// Seed for a random generator from a base seed and a label, e.g. SeedFor(suite_seed, "layout/3").
std::uint64_t SeedFor(std::uint64_t base_seed, std::string_view label);

}  // namespace kecra
