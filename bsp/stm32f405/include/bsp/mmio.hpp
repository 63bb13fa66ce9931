// Memory-mapped register access. Register blocks are plain structs of `Reg` placed at
// their base address; drivers take a reference to the block, so host tests can hand them
// a RAM copy instead (the "fake register file").
#pragma once

#include <cstdint>

namespace bsp {

using Reg = volatile std::uint32_t;

template <typename Block>
inline Block& block_at(std::uintptr_t address) {
  return *reinterpret_cast<Block*>(address);  // NOLINT: that is what MMIO is
}

}  // namespace bsp
