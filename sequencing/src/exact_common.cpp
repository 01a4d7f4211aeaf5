// Shared machinery of the exact solvers dp and astar (paper Sections 5.1 and
// 5.3): the flat-arena set table, and the exit-visiting bound and
// free-removal thresholds derived in docs/solvers.md.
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

std::uint64_t SetTable::bytes() const {
  return allocated_ * rec_words_ * sizeof(std::uint64_t) + index_.capacity() * sizeof(std::uint32_t) +
         blocks_.capacity() * sizeof(void*) + block_cap_.capacity() * sizeof(std::uint64_t);
}

// ============================================================ bounds ===

BoundModel::BoundModel(const Problem& p, bool use_exit_bound)
    : n_(p.num_objects()), e_(p.num_exits()), cheap_(kit::cheapest_bound(p)) {
  use_exits_ = use_exit_bound && e_ > 1 && e_ <= kMaxBoundExits;
  t_.assign(e_, std::vector<double>(e_, 0.0));
  for (int i = 0; i < e_; ++i)
    for (int j = 0; j < e_; ++j) t_[i][j] = p.travel(i, j);
  free_thr_.assign(n_, kInf);
  const int subsets = use_exits_ ? (1 << e_) : 1;
  min_in_.assign(static_cast<std::size_t>(n_) * subsets, kInf);
  moving_.assign(n_, {});
  for (int k = 0; k < n_; ++k) {
    for (const auto& b : p.bounds(k)) {
      free_thr_[k] = std::min(free_thr_[k], b.cost - t_[b.enter][b.leave]);
      if (use_exits_) {
        for (int v = 0; v < subsets; ++v)
          if ((v >> b.enter) & 1) {
            double& m = min_in_[static_cast<std::size_t>(k) * subsets + v];
            m = std::min(m, b.cost);
          }
        if (b.enter != b.leave) moving_[k].push_back(b);
      }
    }
    if (p.bounds(k).empty()) free_thr_[k] = -kInf;
  }
}

double BoundModel::lower_bound(const ObjectSet& removed, int exit) const {
  const double base = simple(removed);
  if (!use_exits_) return base;
  const int E = e_;
  const int subsets = 1 << E;
  double sum[1 << kMaxBoundExits];
  for (int v = 0; v < subsets; ++v) sum[v] = 0.0;
  int remaining[kMaxObjectsOnStack];
  int nrem = 0;
  std::vector<int> many;
  for (int k = 0; k < n_; ++k) {
    if (removed.has(k)) continue;
    const double* m = &min_in_[static_cast<std::size_t>(k) * subsets];
    for (int v = 0; v < subsets; ++v) sum[v] += m[v];
    if (moving_[k].empty()) continue;
    if (nrem < kMaxObjectsOnStack) remaining[nrem++] = k;
    else many.push_back(k);
  }
  double h = kInf;
  for (int v = 0; v < subsets; ++v) {
    if (!((v >> exit) & 1) || sum[v] == kInf) continue;
    // Walk graph for V: travel*, plus for each remaining option a -> b with a
    // in V a jump weighted by its excess over the object's cheapest in V.
    double d[kMaxBoundExits][kMaxBoundExits];
    for (int i = 0; i < E; ++i)
      for (int j = 0; j < E; ++j) d[i][j] = t_[i][j];
    auto add_jumps = [&](int k) {
      const double mk = min_in_[static_cast<std::size_t>(k) * subsets + v];
      for (const auto& b : moving_[k]) {
        if (!((v >> b.enter) & 1)) continue;
        const double w = b.cost - mk;
        if (w < d[b.enter][b.leave]) d[b.enter][b.leave] = w;
      }
    };
    for (int i = 0; i < nrem; ++i) add_jumps(remaining[i]);
    for (int k : many) add_jumps(k);
    for (int k = 0; k < E; ++k)
      for (int i = 0; i < E; ++i)
        for (int j = 0; j < E; ++j)
          if (d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
    // Held-Karp over the subsets of V: shortest walk from `exit` visiting V.
    double best[1 << kMaxBoundExits][kMaxBoundExits];
    for (int u = 0; u < subsets; ++u)
      for (int i = 0; i < E; ++i) best[u][i] = kInf;
    best[1 << exit][exit] = 0.0;
    for (int u = 0; u < subsets; ++u) {
      if ((u & ~v) || !((u >> exit) & 1)) continue;
      for (int last = 0; last < E; ++last) {
        const double b = best[u][last];
        if (b == kInf) continue;
        for (int x = 0; x < E; ++x) {
          if (((u >> x) & 1) || !((v >> x) & 1)) continue;
          double& nb = best[u | (1 << x)][x];
          nb = std::min(nb, b + d[last][x]);
        }
      }
    }
    double walk = kInf;
    for (int last = 0; last < E; ++last) walk = std::min(walk, best[v][last]);
    h = std::min(h, walk + sum[v]);
  }
  return std::max(base, h);
}

}  // namespace crp::exact
