#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <strata/mapping/tile.hpp>

namespace strata::mapping {
namespace {

std::uint32_t block_capacity(std::uint32_t n) {
  std::uint32_t c = 1;
  while (c < n) c <<= 1;
  return n == 0 ? 0 : c;
}

constexpr std::size_t kMaxPoolEntries = (std::size_t{1} << 24) - 1;  // 24-bit offsets

}  // namespace

Tile::Tile(int size_log2)
    : size_log2_(size_log2), slots_(static_cast<std::size_t>(1) << (2 * size_log2), 0u) {}

void Tile::set_patches(int local, const Patch* patches, int n) {
  assert(n >= 0 && n <= 255);
  std::uint32_t& slot = slots_[static_cast<std::size_t>(local)];
  const std::uint32_t old_n = slot & 0xff;
  const std::uint32_t un = static_cast<std::uint32_t>(n);
  std::uint32_t offset = slot >> 8;
  if (block_capacity(un) != block_capacity(old_n)) {
    garbage_ += block_capacity(old_n);
    if (pool_.size() + block_capacity(un) > kMaxPoolEntries) {
      compact();
      if (pool_.size() + block_capacity(un) > kMaxPoolEntries) {
        throw std::length_error("Tile::set_patches: more than 16M patches in one tile");
      }
    }
    offset = static_cast<std::uint32_t>(pool_.size());
    pool_.resize(pool_.size() + block_capacity(un));
    if (un == 0) offset = 0;
  }
  std::copy(patches, patches + n, pool_.begin() + offset);
  slot = (offset << 8) | un;
  live_ = live_ - old_n + un;
  if (garbage_ > 1024 && garbage_ * 2 > pool_.size()) compact();
}

void Tile::compact() {
  std::vector<Patch> pool;
  std::size_t needed = 0;
  for (const std::uint32_t slot : slots_) needed += block_capacity(slot & 0xff);
  pool.reserve(needed);
  for (std::uint32_t& slot : slots_) {
    const std::uint32_t n = slot & 0xff;
    if (n == 0) {
      slot = 0;
      continue;
    }
    const std::uint32_t offset = static_cast<std::uint32_t>(pool.size());
    const auto first = pool_.begin() + (slot >> 8);
    pool.insert(pool.end(), first, first + n);
    pool.resize(pool.size() + block_capacity(n) - n);
    slot = (offset << 8) | n;
  }
  pool_.swap(pool);
  garbage_ = 0;
}

void Tile::shrink_to_fit() {
  if (garbage_ > 0) compact();
  pool_.shrink_to_fit();
}

std::size_t Tile::memory_bytes() const {
  return sizeof(Tile) + slots_.capacity() * sizeof(std::uint32_t) +
         pool_.capacity() * sizeof(Patch);
}

}  // namespace strata::mapping
