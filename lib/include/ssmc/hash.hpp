#pragma once
// FNV-1a, 64 bit (Fowler, Noll and Vo): the one hash of ssmc. It names seed streams (random.hpp),
// scenarios (scenario_hash), study cells (their keys) and checks checkpoint files against their
// manifest. Not cryptographic: it names things stably and detects accidental damage.
#include <cstdint>
#include <string>
#include <string_view>

namespace ssmc {

constexpr std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  std::uint64_t h = 0xCBF29CE484222325ULL;  // offset basis
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ULL;  // FNV prime
  }
  return h;
}

// fnv1a64 as 16 lower-case hex digits.
inline std::string fnv1a64_hex(std::string_view bytes) {
  constexpr char digits[] = "0123456789abcdef";
  std::uint64_t h = fnv1a64(bytes);
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) text[static_cast<std::size_t>(i)] = digits[h & 15U];
  return text;
}

}  // namespace ssmc
