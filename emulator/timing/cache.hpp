#pragma once
// A set-associative cache directory (tags only: the data lives in guest memory) with the 750's
// pseudo-LRU replacement for 8 ways (a 7-bit binary tree per set; invalid ways are filled first),
// or plain LRU-of-two for the 2-way L2.
#include <emmintrin.h>

#include <cstdint>
#include <vector>

#include "emulator/timing/profile.hpp"

namespace rp::emu::timing {

class Cache {
 public:
  struct Access {
    bool hit;
    bool castout;  // a dirty line was evicted to make room
  };

  explicit Cache(const CacheGeometry& g)
      : ways_(g.ways),
        set_mask_(g.size_bytes / (g.ways * g.line_bytes) - 1),
        tags_(size_t{set_mask_ + 1} * ways_, kInvalid),
        dirty_(tags_.size(), 0),
        plru_(set_mask_ + 1, 0),
        mru_line_(set_mask_ + 1, kInvalid),
        mru_dirty_(set_mask_ + 1, 0) {}

  // True when line is the most recently used line of its set (and already dirty for a store):
  // then access() would hit and leave the replacement state as it is, so it can be skipped.
  bool is_mru(uint32_t line, bool is_store) const {
    const uint32_t set = line & set_mask_;
    return mru_line_[set] == line && (!is_store || mru_dirty_[set]);
  }

  // line = address / 32. Marks the line dirty when is_store.
  Access access(uint32_t line, bool is_store) {
    const uint32_t set = line & set_mask_;
    uint32_t* tags = &tags_[size_t{set} * ways_];
    const int w = find_way(tags, line);
    if (w >= 0) {
      hit(set, static_cast<uint32_t>(w), line, is_store);
      return {true, false};
    }
    const uint32_t victim = choose_victim(set, tags);
    const size_t slot = size_t{set} * ways_ + victim;
    const bool castout = tags[victim] != kInvalid && dirty_[slot];
    tags[victim] = line;
    dirty_[slot] = is_store;
    touch(set, victim);
    mru_line_[set] = line;
    mru_dirty_[set] = is_store;
    return {false, castout};
  }

  // The MRU directory by set (what is_mru() reads), for a caller that checks it itself.
  const uint32_t* mru_lines() const { return mru_line_.data(); }
  const uint8_t* mru_dirty() const { return mru_dirty_.data(); }
  uint32_t set_mask() const { return set_mask_; }

  // access() when the line is present (true); nothing at all when it is not (false).
  bool access_if_hit(uint32_t line, bool is_store) {
    const uint32_t set = line & set_mask_;
    const int w = find_way(&tags_[size_t{set} * ways_], line);
    if (w < 0) return false;
    hit(set, static_cast<uint32_t>(w), line, is_store);
    return true;
  }

  void invalidate_all() {
    std::fill(tags_.begin(), tags_.end(), kInvalid);
    std::fill(dirty_.begin(), dirty_.end(), 0);
    std::fill(mru_line_.begin(), mru_line_.end(), kInvalid);
  }

 private:
  static constexpr uint32_t kInvalid = 0xFFFFFFFFu;

  void hit(uint32_t set, uint32_t w, uint32_t line, bool is_store) {
    touch(set, w);
    uint8_t& dirty = dirty_[size_t{set} * ways_ + w];
    if (is_store) dirty = 1;
    mru_line_[set] = line;
    mru_dirty_[set] = dirty;
  }

  // The way holding line, or -1. Eight ways compare in two SSE2 operations (the model's hottest
  // path after the instruction handlers).
  int find_way(const uint32_t* tags, uint32_t line) const {
    if (ways_ == 8) {
      const __m128i key = _mm_set1_epi32(static_cast<int>(line));
      const __m128i lo =
          _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(tags)), key);
      const __m128i hi =
          _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(tags + 4)), key);
      const int mask =
          _mm_movemask_ps(_mm_castsi128_ps(lo)) | (_mm_movemask_ps(_mm_castsi128_ps(hi)) << 4);
      return mask ? __builtin_ctz(static_cast<unsigned>(mask)) : -1;
    }
    for (uint32_t w = 0; w < ways_; ++w) {
      if (tags[w] == line) return static_cast<int>(w);
    }
    return -1;
  }

  // Tree bits: node 0 is the root, nodes 1-2 the halves, 3-6 the quarters. A bit set to 1 means
  // "the next victim is on the right". Touching a way points every node on its path away from it.
  void touch(uint32_t set, uint32_t w) {
    if (ways_ != 8) {
      plru_[set] = static_cast<uint8_t>(w == 0);  // two ways: remember the other one
      return;
    }
    uint8_t b = plru_[set];
    b = set_bit(b, 0, w < 4);
    b = set_bit(b, 1 + (w >> 2), (w & 2) == 0);
    b = set_bit(b, 3 + (w >> 1), (w & 1) == 0);
    plru_[set] = b;
  }
  uint32_t choose_victim(uint32_t set, const uint32_t* tags) const {
    for (uint32_t w = 0; w < ways_; ++w) {
      if (tags[w] == kInvalid) return w;
    }
    if (ways_ != 8) return plru_[set] % ways_;
    const uint8_t b = plru_[set];
    const uint32_t half = (b >> 0) & 1;
    const uint32_t quarter = (b >> (1 + half)) & 1;
    const uint32_t pair = half * 2 + quarter;
    const uint32_t leaf = (b >> (3 + pair)) & 1;
    return pair * 2 + leaf;
  }
  static uint8_t set_bit(uint8_t b, int i, bool v) {
    return static_cast<uint8_t>(v ? (b | (1u << i)) : (b & ~(1u << i)));
  }

  uint32_t ways_;
  uint32_t set_mask_;
  std::vector<uint32_t> tags_;
  std::vector<uint8_t> dirty_;
  std::vector<uint8_t> plru_;
  std::vector<uint32_t> mru_line_;
  std::vector<uint8_t> mru_dirty_;
};

}  // namespace rp::emu::timing
