#pragma once
//! The keys of two space-filling curves over the cells of the binning grid, and the rank of
//! every cell along one of them: the storage orders `morton` and `hilbert` (storage_order.hpp).
//! Morton's curve interleaves the bits of the cell coordinates; Hilbert's never jumps
//! (consecutive cells share a face) but costs more to compute, which happens once per grid.
#include <granmix/cell_list.hpp>
#include <granmix/storage_order.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace granmix {

static_assert(CellGrid::kMaxCellsPerAxis <= (1 << 21), "the curve keys hold 21 bits per axis (63 in all)");

//! Bits per axis that hold every coordinate below n (at least 1).
KOKKOS_INLINE_FUNCTION int curve_bits(int n) {
  int bits = 1;
  while ((1 << bits) < n && bits < 21) ++bits;
  return bits;
}

//! Morton key: bit b of x, y, z at bits 3b, 3b + 1, 3b + 2.
KOKKOS_INLINE_FUNCTION std::uint64_t morton_key(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  std::uint64_t key = 0;
  for (int b = 0; b < bits; ++b) {
    key |= static_cast<std::uint64_t>((x >> b) & 1u) << (3 * b);
    key |= static_cast<std::uint64_t>((y >> b) & 1u) << (3 * b + 1);
    key |= static_cast<std::uint64_t>((z >> b) & 1u) << (3 * b + 2);
  }
  return key;
}

//! Hilbert key of a point of a 2^bits cube: J. Skilling's transform of the coordinates into the
//! "transposed" index (Programming the Hilbert curve, AIP Conf. Proc. 707, 381 (2004)), whose
//! bits, read from the top bit of each axis down, are the index.
KOKKOS_INLINE_FUNCTION std::uint64_t hilbert_key(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits) {
  std::uint32_t c[3] = {x, y, z};
  const std::uint32_t top = 1u << (bits - 1);
  // Undo the rotations and reflections of each level, from the coarsest down.
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t low = q - 1;
    for (int a = 0; a < 3; ++a) {
      if (c[a] & q) {
        c[0] ^= low;  // reflect the lower bits of the first axis
      } else {
        const std::uint32_t swap = (c[0] ^ c[a]) & low;  // exchange the lower bits with the first axis
        c[0] ^= swap;
        c[a] ^= swap;
      }
    }
  }
  // Gray code along the axes, then the correction that makes it the curve's order.
  c[1] ^= c[0];
  c[2] ^= c[1];
  std::uint32_t flip = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (c[2] & q) flip ^= q - 1;
  for (int a = 0; a < 3; ++a) c[a] ^= flip;
  std::uint64_t key = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int a = 0; a < 3; ++a) key = (key << 1) | ((c[a] >> b) & 1u);
  return key;
}

//! The position of every cell of the grid along the order (indexed by flat cell index), for the
//! curves; empty for `kept` and `cells`, which need no table. Host code, once per grid: the
//! cells of a grid that is not a power-of-two cube are ranked by their keys in the enclosing cube.
inline std::vector<int> cell_ranks(const CellGrid& grid, StorageOrder order) {
  if (order != StorageOrder::morton && order != StorageOrder::hilbert) return {};
  const int nc = grid.num_cells();
  const int bits = curve_bits(std::max(grid.nx, std::max(grid.ny, grid.nz)));
  std::vector<std::uint64_t> key(static_cast<std::size_t>(nc));
  for (int cz = 0; cz < grid.nz; ++cz)
    for (int cy = 0; cy < grid.ny; ++cy)
      for (int cx = 0; cx < grid.nx; ++cx)
        key[static_cast<std::size_t>(grid.flat(cx, cy, cz))] =
            order == StorageOrder::morton ? morton_key(cx, cy, cz, bits) : hilbert_key(cx, cy, cz, bits);
  std::vector<int> by_key(static_cast<std::size_t>(nc));
  std::iota(by_key.begin(), by_key.end(), 0);
  std::sort(by_key.begin(), by_key.end(), [&key](int a, int b) { return key[a] < key[b]; });  // keys are distinct
  std::vector<int> rank(static_cast<std::size_t>(nc));
  for (int r = 0; r < nc; ++r) rank[static_cast<std::size_t>(by_key[r])] = r;
  return rank;
}

}  // namespace granmix
