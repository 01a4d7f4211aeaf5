// Internal machinery shared by the two exact solvers, dp (paper Eq. (1)/(2),
// Sections 5.1 and 5.3) and astar: a compact hash table of removed sets kept
// in flat arenas (no per-state heap allocation, any number of objects), the
// exit-visiting lower bound of docs/solvers.md on top of the kit's
// sum-of-cheapest bound (bound.hpp), and the free-removal threshold. The
// budget, the greedy incumbent and the typed configs come from the solver
// kit (budget.hpp, rollout.hpp, configs.hpp). Not a public header: only
// dp.cpp, astar.cpp and the white-box tests include it.
#pragma once

#include "bound.hpp"
#include "budget.hpp"
#include "configs.hpp"
#include "rollout.hpp"

#include <crp/solver.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace crp::exact {

// ------------------------------------------------------------ SetTable ---
// Records of the removed set's words (ObjectSet::words() of an n-object set)
// followed by `payload_words` words of caller data, stored in blocks whose
// sizes double from 64 up to 65536 records, plus an open-addressing index of
// 32-bit record ids. Records are never moved or deleted, so ids are stable.
class SetTable {
 public:
  SetTable(int num_objects, int payload_words);
  SetTable(SetTable&&) = default;
  SetTable& operator=(SetTable&&) = default;

  std::uint64_t size() const { return size_; }
  // Id of the record with this key, or -1.
  std::int64_t find(const ObjectSet& key) const;
  // Id of the record with this key; `*inserted` tells whether it is new (its
  // payload is then zero-filled and must be initialised by the caller).
  std::uint32_t insert(const ObjectSet& key, bool* inserted);
  // Copies the key of record `id` into `out` (a set of the same size).
  void read_key(std::uint64_t id, ObjectSet& out) const { out.assign_words(locate(id)); }
  std::uint64_t* payload(std::uint64_t id) { return locate(id) + key_words_; }
  const std::uint64_t* payload(std::uint64_t id) const { return locate(id) + key_words_; }
  // Releases the unused tail of the last block and tightens the index.
  // Call only when the table is complete: no insert may follow.
  void shrink();
  // Capacity-based bytes of the arena blocks and the index.
  std::uint64_t bytes() const;

 private:
  std::uint64_t* locate(std::uint64_t id) const;
  std::uint64_t slot_of(std::uint64_t hash, std::uint64_t cap) const;
  std::uint64_t hash_record(std::uint64_t id) const { return ObjectSet::hash_words(locate(id), key_words_); }
  void rebuild_index(std::uint64_t new_cap);

  int key_words_ = 0;
  int rec_words_ = 1;
  std::uint64_t size_ = 0;
  std::uint64_t allocated_ = 0;  // records the blocks can hold
  std::vector<std::unique_ptr<std::uint64_t[]>> blocks_;
  std::vector<std::uint64_t> block_cap_;  // records per block (last may be shrunk)
  std::vector<std::uint32_t> index_;      // record id + 1, 0 = empty
};

// ------------------------------------------------------------ bounds ---
// Admissible lower bounds on the cost to remove every object not in a set,
// starting from a given exit (docs/solvers.md "Bounds").
//  - simple: sum over remaining objects of their cheapest option bound
//    (kit::remaining_bound, bound.hpp);
//  - exits (|E| <= kMaxBoundExits): min over exit sets V containing the
//    current exit of [shortest walk from the exit visiting V on travel* plus
//    jumps enter->leave for the remaining options o entering inside V, each
//    weighted c(o) - m_k(V)] + sum over remaining objects k of m_k(V), their
//    cheapest option bound entering inside V.
//  The simple bound is consistent; the exit bound is admissible (astar
//  reopens states, so consistency is not needed).
inline constexpr int kMaxBoundExits = 5;

class BoundModel {
 public:
  BoundModel(const Problem& p, bool use_exit_bound);
  double lower_bound(const ObjectSet& removed, int exit) const;
  double simple(const ObjectSet& removed) const { return kit::remaining_bound(cheap_, removed); }
  // Free-removal threshold of object k: min over its bounds o of
  // c(o) - travel*(a_o, b_o) (docs/solvers.md "Free-removal rule").
  double free_threshold(int k) const { return free_thr_[k]; }
  bool exit_bound_active() const { return use_exits_; }

 private:
  int n_ = 0, e_ = 1;
  bool use_exits_ = false;
  std::vector<std::vector<double>> t_;
  kit::CheapestBound cheap_;
  std::vector<double> min_in_;     // n * 2^E: cheapest bound entering inside V
  std::vector<std::vector<OptionBound>> moving_;  // per object: its bounds with enter != leave
  static constexpr int kMaxObjectsOnStack = 512;
  std::vector<double> free_thr_;
};

// Is object k's move `m`, at exit `exit`, a free removal?
inline bool is_free_removal(const BoundModel& b, const Move& m, int exit) {
  return m.enter == exit && m.leave == exit && m.cost <= b.free_threshold(m.object);
}

}  // namespace crp::exact
