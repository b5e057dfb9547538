#pragma once
//! Conversions of a double to an integer (a cell index, a count of cells or steps) that are
//! defined for every double.
//!
//! Converting a double that lies outside the integer type's range (beyond INT_MAX, +-inf or
//! NaN) is undefined behaviour in C++ ([conv.fpint]: "the behavior is undefined if the
//! truncated value cannot be represented in the destination type"); x86's cvttsd2si returns
//! INT_MIN for it, which a clamp applied after the conversion lets through. Each helper
//! therefore clamps in floating point first and converts only a value that fits.
#include <Kokkos_Macros.hpp>

#include <cmath>
#include <cstdint>

namespace granmix {

//! floor(c) clamped to [0, n - 1] (n >= 1): the cell of a coordinate c given in cell units.
//! NaN and everything below 0 give 0; everything at or above n (+inf included) gives n - 1.
KOKKOS_INLINE_FUNCTION int clamped_cell(double c, int n) {
  if (!(c >= 0)) return 0;
  if (!(c < static_cast<double>(n))) return n - 1;
  return static_cast<int>(c);  // 0 <= c < n: the truncation is floor(c) and fits
}

//! trunc(x) clamped to [lo, hi] (lo <= hi): a count derived from a ratio, e.g. the cells
//! along an axis. NaN gives lo.
KOKKOS_INLINE_FUNCTION int clamped_count(double x, int lo, int hi) {
  if (!(x >= static_cast<double>(lo))) return lo;
  if (!(x < static_cast<double>(hi))) return hi;
  return static_cast<int>(x);
}

//! llround(x) (half away from zero) clamped to [lo, hi] (lo <= hi, both within +-2^62): a count of steps or
//! rows from a ratio of times. NaN gives lo.
inline std::int64_t clamped_round(double x, std::int64_t lo, std::int64_t hi) {
  if (!(x >= static_cast<double>(lo))) return lo;
  if (!(x < static_cast<double>(hi))) return hi;
  return std::llround(x);  // |x| < 2^62: the result fits
}

}  // namespace granmix
