#pragma once
// Recordings give times as seconds and microseconds; hexpen keeps integer microseconds.
#include <cstdint>
#include <limits>
#include <optional>

namespace hexpen::input {

// seconds * 1e6 + microseconds, or nothing when either is negative, microseconds is not below
// 1e6, or the sum does not fit (a malformed recording must not overflow).
constexpr std::optional<std::int64_t> timestamp_us(long long seconds, long long microseconds) {
  if (seconds < 0 || microseconds < 0 || microseconds >= 1000000) return std::nullopt;
  if (seconds > (std::numeric_limits<std::int64_t>::max() - microseconds) / 1000000) return std::nullopt;
  return std::int64_t(seconds) * 1000000 + microseconds;
}

}  // namespace hexpen::input
