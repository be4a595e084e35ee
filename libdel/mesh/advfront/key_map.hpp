#pragma once
// An open-addressing hash map from 64-bit keys to ints, for sets of mesh entities keyed by
// their sorted vertex ids (the improvement's memo of tried edges). std::unordered_map allocates
// a node per entry and chases a pointer per lookup. Here a lookup reads one or two neighbouring
// slots of one array (linear probing, Fibonacci hashing, at most half full counting erased
// slots). (The front's face table was one too, until the faces at a vertex proved cheaper.)
#include <cstddef>
#include <cstdint>
#include <vector>

namespace del::advfront {

class KeyMap {
 public:
  explicit KeyMap(std::size_t expected = 0) { rehash(capacity_for(expected)); }

  /// The value stored under `key`, or -1.
  [[nodiscard]] int find(std::uint64_t key) const {
    for (std::size_t i = slot_of(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key == key) return s.value;
      if (s.key == kEmpty) return -1;
    }
  }
  /// Stores `value` under `key` unless the key is there already (like emplace): returns the
  /// value found, or -1 when it stored. Keys kEmpty and kErased are reserved.
  int emplace(std::uint64_t key, int value) {
    if (2 * (size_ + erased_ + 1) > slots_.size()) rehash(capacity_for(size_ + 1));
    std::size_t target = SIZE_MAX;
    for (std::size_t i = slot_of(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key == key) return s.value;
      if (s.key == kErased && target == SIZE_MAX) target = i;
      if (s.key == kEmpty) {
        if (target == SIZE_MAX) target = i;
        break;
      }
    }
    if (slots_[target].key == kErased) --erased_;
    slots_[target] = {key, value};
    ++size_;
    return -1;
  }
  /// Removes `key`; does nothing when it is absent.
  void erase(std::uint64_t key) {
    for (std::size_t i = slot_of(key);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.key == key) {
        s.key = kErased;
        --size_;
        ++erased_;
        return;
      }
      if (s.key == kEmpty) return;
    }
  }
  [[nodiscard]] std::size_t size() const { return size_; }

  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::uint64_t kErased = ~std::uint64_t{0} - 1;

 private:
  struct Slot {
    std::uint64_t key = kEmpty;
    int value = -1;
  };
  static std::size_t capacity_for(std::size_t n) {
    std::size_t c = 16;
    while (c < 4 * n) c *= 2;  // a quarter full after a rehash, half full at most
    return c;
  }
  [[nodiscard]] std::size_t slot_of(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> shift_);
  }
  void rehash(std::size_t capacity) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c /= 2) --shift_;
    size_ = erased_ = 0;
    for (const Slot& s : old)
      if (s.key != kEmpty && s.key != kErased) emplace(s.key, s.value);
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0, erased_ = 0;
  int shift_ = 64;
};

}  // namespace del::advfront
