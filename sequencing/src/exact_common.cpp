// Shared machinery of the exact solvers dp and astar (paper Sections 5.1 and
// 5.3): the flat-arena set table. The bounds are in exit_bound.cpp.
#include "exact_common.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace crp::exact {

// ============================================================ SetTable ===

namespace {
constexpr std::uint64_t kFirstBlock = 64;
constexpr int kDoublings = 10;                                            // 64 .. 65536
constexpr std::uint64_t kBigBlock = kFirstBlock << kDoublings;             // 65536
constexpr std::uint64_t kSmallTotal = kFirstBlock * ((1u << (kDoublings + 1)) - 1);  // 131008
}  // namespace

SetTable::SetTable(int num_objects, int payload_words)
    : key_words_(ObjectSet(num_objects).words()), rec_words_(key_words_ + payload_words) {
  index_.assign(64, 0);
}

std::uint64_t* SetTable::locate(std::uint64_t id) const {
  std::uint64_t b, off;
  if (id < kSmallTotal) {
    b = static_cast<std::uint64_t>(std::bit_width(id / kFirstBlock + 1) - 1);
    off = id - kFirstBlock * ((std::uint64_t{1} << b) - 1);
  } else {
    b = kDoublings + 1 + (id - kSmallTotal) / kBigBlock;
    off = (id - kSmallTotal) % kBigBlock;
  }
  return blocks_[b].get() + off * rec_words_;
}

std::uint64_t SetTable::slot_of(std::uint64_t h, std::uint64_t cap) const {
  return static_cast<std::uint64_t>((static_cast<unsigned __int128>(h) * cap) >> 64);
}

std::int64_t SetTable::find(const ObjectSet& key) const {
  const std::uint64_t cap = index_.size();
  std::uint64_t s = slot_of(key.hash(), cap);
  while (true) {
    const std::uint32_t v = index_[s];
    if (v == 0) return -1;
    if (key.equals_words(locate(v - 1))) return static_cast<std::int64_t>(v - 1);
    if (++s == cap) s = 0;
  }
}

void SetTable::rebuild_index(std::uint64_t new_cap) {
  std::vector<std::uint32_t> idx(new_cap, 0);
  for (std::uint64_t id = 0; id < size_; ++id) {
    std::uint64_t s = slot_of(hash_record(id), new_cap);
    while (idx[s] != 0)
      if (++s == new_cap) s = 0;
    idx[s] = static_cast<std::uint32_t>(id + 1);
  }
  index_.swap(idx);
}

std::uint32_t SetTable::insert(const ObjectSet& key, bool* inserted) {
  const std::uint64_t cap = index_.size();
  std::uint64_t s = slot_of(key.hash(), cap);
  while (true) {
    const std::uint32_t v = index_[s];
    if (v == 0) break;
    if (key.equals_words(locate(v - 1))) {
      *inserted = false;
      return v - 1;
    }
    if (++s == cap) s = 0;
  }
  // New record: make room in the arena.
  const std::uint64_t id = size_;
  if (id == allocated_) {
    const std::size_t b = blocks_.size();
    const std::uint64_t c = b <= static_cast<std::size_t>(kDoublings) ? (kFirstBlock << b) : kBigBlock;
    blocks_.emplace_back(new std::uint64_t[c * rec_words_]);
    block_cap_.push_back(c);
    allocated_ += c;
  }
  std::uint64_t* r = locate(id);
  key.store_words(r);
  std::memset(r + key_words_, 0, sizeof(std::uint64_t) * (rec_words_ - key_words_));
  index_[s] = static_cast<std::uint32_t>(id + 1);
  ++size_;
  *inserted = true;
  if (size_ * 2 > cap) rebuild_index(cap * 2);  // load factor <= 0.5 while growing
  return static_cast<std::uint32_t>(id);
}

void SetTable::shrink() {
  if (!blocks_.empty()) {
    std::uint64_t before = 0;
    for (std::size_t b = 0; b + 1 < blocks_.size(); ++b) before += block_cap_[b];
    const std::uint64_t used = size_ - before;
    if (used < block_cap_.back()) {
      std::unique_ptr<std::uint64_t[]> tight(new std::uint64_t[std::max<std::uint64_t>(used, 1) * rec_words_]);
      std::memcpy(tight.get(), blocks_.back().get(), sizeof(std::uint64_t) * used * rec_words_);
      blocks_.back() = std::move(tight);
      allocated_ -= block_cap_.back() - used;
      block_cap_.back() = used;
    }
  }
  const std::uint64_t tight_cap = std::max<std::uint64_t>(8, size_ + size_ / 4 + 1);  // load ~0.8 (lookups only)
  if (tight_cap < index_.size()) rebuild_index(tight_cap);
}

std::uint64_t SetTable::growth_bytes() const {
  std::uint64_t g = 0;
  if (size_ == allocated_) {
    const std::size_t b = blocks_.size();
    g += (b <= static_cast<std::size_t>(kDoublings) ? (kFirstBlock << b) : kBigBlock) * rec_words_ * sizeof(std::uint64_t);
  }
  if ((size_ + 1) * 2 > index_.size()) g += 2 * index_.size() * sizeof(std::uint32_t);
  return g;
}

std::uint64_t SetTable::bytes() const {
  return allocated_ * rec_words_ * sizeof(std::uint64_t) + index_.capacity() * sizeof(std::uint32_t) +
         blocks_.capacity() * sizeof(void*) + block_cap_.capacity() * sizeof(std::uint64_t);
}

}  // namespace crp::exact
