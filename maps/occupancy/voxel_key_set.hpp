#pragma once
// A set of voxel keys (OctoMap's three 16-bit key components packed into one 64-bit word) for the
// per-scan bookkeeping of the occupancy map and the frontier tracker: which voxels a scan's rays
// crossed, which voxels a viewpoint sees. Open addressing with linear probing; clear() costs the
// number of keys inserted, not the capacity, and the memory is kept, so a set reused scan after
// scan stops allocating once it has grown to the largest scan. Iteration order is insertion order
// (deterministic). Not thread-safe. No OctoMap include: the frontier tracker and the map share it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hero::maps {

// Key components (x, y, z), each 0 .. 65535 as OctoMap numbers them, in one word: x in the low 16
// bits, then y, then z.
using PackedKey = std::uint64_t;

constexpr PackedKey packKey(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return PackedKey{x} | (PackedKey{y} << 16) | (PackedKey{z} << 32);
}
constexpr std::uint32_t keyX(PackedKey k) {
  return static_cast<std::uint32_t>(k & 0xFFFFu);
}
constexpr std::uint32_t keyY(PackedKey k) {
  return static_cast<std::uint32_t>((k >> 16) & 0xFFFFu);
}
constexpr std::uint32_t keyZ(PackedKey k) {
  return static_cast<std::uint32_t>((k >> 32) & 0xFFFFu);
}

class VoxelKeySet {
 public:
  // Inserts k; true when it was not in the set.
  bool insert(PackedKey k) {
    if ((keys_.size() + 1) * 2 > slots_.size()) grow();
    std::size_t i = slot(k);
    while (slots_[i] != kEmpty) {
      if (slots_[i] == k) return false;
      i = (i + 1) & mask_;
    }
    slots_[i] = k;
    keys_.push_back(k);
    return true;
  }
  bool contains(PackedKey k) const {
    if (slots_.empty()) return false;
    std::size_t i = slot(k);
    while (slots_[i] != kEmpty) {
      if (slots_[i] == k) return true;
      i = (i + 1) & mask_;
    }
    return false;
  }
  void clear() {
    // Few keys in a large table: empty their slots one by one, else wipe the table.
    if (keys_.size() * 8 < slots_.size()) {
      for (PackedKey k : keys_) {
        std::size_t i = slot(k);
        while (slots_[i] != k) i = (i + 1) & mask_;
        slots_[i] = kEmpty;
      }
      // Every key is removed, so no probe chain is left broken (no tombstones needed).
    } else {
      std::fill(slots_.begin(), slots_.end(), kEmpty);
    }
    keys_.clear();
  }
  std::size_t size() const { return keys_.size(); }
  bool empty() const { return keys_.empty(); }
  // The keys in insertion order.
  const std::vector<PackedKey>& keys() const { return keys_; }

 private:
  static constexpr PackedKey kEmpty = ~PackedKey{0};  // never a key: bits 48..63 are zero in keys

  std::size_t slot(PackedKey k) const {
    // Fibonacci hashing spreads the neighbouring keys of a ray over the table.
    return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> shift_) & mask_;
  }
  void grow() {
    const std::size_t capacity = slots_.empty() ? 1024 : slots_.size() * 2;
    slots_.assign(capacity, kEmpty);
    mask_ = capacity - 1;
    shift_ = 64 - static_cast<int>(__builtin_ctzll(capacity));
    for (PackedKey k : keys_) {
      std::size_t i = slot(k);
      while (slots_[i] != kEmpty) i = (i + 1) & mask_;
      slots_[i] = k;
    }
  }

  std::vector<PackedKey> slots_;
  std::vector<PackedKey> keys_;
  std::size_t mask_ = 0;
  int shift_ = 64;
};

}  // namespace hero::maps
