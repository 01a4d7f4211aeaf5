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
#include <unordered_map>
#include <utility>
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
  // Bytes the next insert may add at its peak: a new block, or an index
  // rebuild (the old and the new index live side by side for a moment).
  std::uint64_t growth_bytes() const;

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
// starting from a given exit (docs/solvers.md "Bounds"; implemented in
// exit_bound.cpp).
//  - simple (level 0): sum over remaining objects of their cheapest option
//    bound (kit::remaining_bound, bound.hpp);
//  - exits (level 1, 2 <= |E| <= kMaxBoundExits): min over exit sets V
//    containing the current exit of [shortest walk from the exit visiting V
//    on travel* plus jumps enter->leave for the remaining options o entering
//    inside V, each weighted c(o) - m_k(V)] + sum over remaining objects k of
//    m_k(V), their cheapest option bound entering inside V;
//  - potentials (level 2): the same bound once more on costs reduced by exit
//    potentials pi (c(o) - pi_a + pi_b, travel*(x,y) - pi_x + pi_y, plus
//    pi_exit - pi_end). Any pi with pi_x - pi_y <= travel*(x,y) keeps it
//    admissible; pi is chosen for each expanded set by a few steps of ascent
//    on the dual of the robot-flow relaxation, so that a route forced back to
//    the same exit again and again is paid for.
// Incremental use (astar): prepare() does the work for an expanded set S
// once; successor() then bounds S + {k} in O(2^|E|) from that frame, using
// S's walk graphs (they include k's jumps, so the walks can only be shorter:
// still admissible) and S's sums minus k's terms.
//  - landmarks (level 3): level 2, plus on the plain view the requirement
//    landmarks of V (class Landmarks below), also with a single exit.
//  - key routes (level 4): level 3, plus on the plain view a route bound
//    that follows a few key objects exactly (class KeyRoutes below).
inline constexpr int kMaxBoundExits = 5;
inline constexpr int kBoundSimple = 0, kBoundExits = 1, kBoundPotentials = 2, kBoundLandmarks = 3, kBoundKeys = 4;

// The class of a requirement bound of object k for the key routes' split:
// 0 if it names a requirement (another object of 0..n-1), 1 if it names none.
inline int requirement_class(const RequirementBound& rb, int k, int n) {
  for (int r : rb.requires_)
    if (r >= 0 && r < n && r != k) return 0;
  return 1;
}

// ------------------------------------------------------------ KeyRoutes ---
// Level 4 (key_routes.cpp, docs/solvers.md "Key routes"). The exit-visiting
// walk forgets when things happen: the reduction's gray objects wait at M
// for a clause that is cheap only at L, so the robot must come back, and a
// cap taken by its outer handle sends it to L once more. A key route keeps a
// few key objects exact: from exit x, remove every key not yet gone, each by
// one of its requirement bounds (full cost, its requirements among the keys
// gone first, other requirements dropped), and visit every exit of V, on
// travel* plus the non-key jumps of G_V (all objects': more edges only
// shorten routes). The least cost is tabulated once per (class, V, keys
// gone, x) by a dynamic programme over (keys gone, exits visited, robot
// exit), whose every step adds a key or a visited exit. With a split key,
// class c allows it only its bounds of requirement_class c.
class KeyRoutes {
 public:
  static constexpr int kMaxKeys = 6;       // the first choice (pairs, related objects, split)
  static constexpr int kMaxAllKeys = 15;   // with the lock groups added after it
  KeyRoutes() = default;
  // t: travel*; opts: every object's bounds; rbs: their requirement bounds;
  // m[k * 2^|E| + V]: k's cheapest bound entering V (kInf: none).
  KeyRoutes(const std::vector<std::vector<double>>& t, const std::vector<std::vector<OptionBound>>& opts,
            const std::vector<std::vector<RequirementBound>>& rbs, const std::vector<double>& m, std::vector<int> keys,
            int split);
  bool active() const { return !keys_.empty(); }
  const std::vector<int>& keys() const { return keys_; }
  int key_of(int object) const { return key_of_.empty() ? -1 : key_of_[object]; }
  const std::vector<int>& key_of_all() const { return key_of_; }
  int split_object() const { return split_ < 0 ? -1 : keys_[split_]; }
  int classes() const { return split_ < 0 ? 1 : 2; }
  // The least route cost from exit x in V with the keys of mask `gone`
  // removed (bit i: keys()[i]); kInf when none exists.
  double route(int cls, int v, unsigned gone, int x) const {
    return q_[((static_cast<std::size_t>(cls) * subsets_ + v) * (1u << keys_.size()) + gone) * e_ + x];
  }

 private:
  int e_ = 0, subsets_ = 0, split_ = -1;
  std::vector<int> keys_, key_of_;
  std::vector<double> q_;
};

// ------------------------------------------------------------ Landmarks ---
// LM-cut on the delete-free task of one exit set V (landmarks.cpp, docs/
// solvers.md "Requirement landmarks"): facts "k removed" for the remaining
// objects, one action per requirement bound of k entering inside V, with its
// remaining requirements as preconditions and cost c - m_k(V) (a loop) or 0
// (a jump, whose excess the walk already spends). The value is added to the
// exit-visiting bound of V; kInf means no plan visits exactly V.
// With key routes (level 4) the task has a variant per class c: the keys'
// actions cost 0 (the key route pays their full cost) and the split key keeps
// only its requirement bounds of class c (requirement_class).
class Landmarks {
 public:
  static constexpr int kMaxCuts = 4096;
  Landmarks() = default;
  // rbs: every object's requirement bounds (Problem::requirement_bounds).
  explicit Landmarks(const std::vector<std::vector<RequirementBound>>& rbs);
  // false when no requirement bound names a requirement (the value is 0).
  bool active() const { return any_requirement_; }
  // The key routes' variants: key_of[k] >= 0 marks a key; split: the split
  // key's object id, or -1.
  void set_keys(const std::vector<int>& key_of, int split);
  // rem: the remaining objects; mk[i]: rem[i]'s cheapest bound entering V.
  // drop[i] gets the weight of the cuts holding an action of rem[i]: with
  // rem[i] removed next, bound - drop[i] is still admissible. On kInf,
  // drop[i] is kInf for the objects the task cannot remove and 0 for the
  // rest (removing one of the rest keeps the task unsolvable). cls: -1 the
  // plain task, else the key variant of class cls.
  double bound(const int* rem, int nrem, int v, const double* mk, double* drop, int cls = -1) const;

 private:
  struct Act {
    int enter, leave;
    double cost;
    int req_begin, req_end;  // into reqs_
    int cls;                 // requirement_class of the bound
  };
  void build_task(const int* rem, int nrem, int v, const double* mk, int cls) const;
  double hmax(int nrem) const;
  double one_cut(int nrem, double* drop) const;

  int n_ = 0;
  bool any_requirement_ = false;
  std::vector<int> key_of_;
  int split_ = -1;
  std::vector<std::vector<Act>> acts_;
  std::vector<int> reqs_;
  // Scratch of one call (the model serves one search at a time).
  mutable std::vector<int> local_, eff_, pre_begin_, pre_, pre_of_begin_, pre_of_, ach_begin_, ach_, fill_, fill2_;
  mutable std::vector<double> cost_, h_;
  mutable std::vector<char> done_, zone_;
  mutable std::vector<int> unsat_, pcf_, stack_, cut_, seen_;
  mutable std::vector<std::pair<double, int>> heap_;
  mutable int goal_fact_ = -1, cut_id_ = 0;
  mutable bool last_max_ = false;  // ties for the goal fact go to the last one
};

struct BoundFrame {
  static constexpr int kViews = 2;
  static constexpr int kSubsets = 1 << kMaxBoundExits;
  int views = 0;
  std::uint64_t bounded = 0, last_view_won = 0;    // successors bounded; those where the last view was the max
  double simple = 0.0;                              // sum of cheapest over objects not in S
  double pi[kViews][kMaxBoundExits] = {};           // the view's exit potentials
  double sum[kViews][kSubsets] = {};                // sum over objects not in S of finite m~_k(V)
  int blocked[kViews][kSubsets] = {};               // objects not in S with no bound entering V
  double walk[kViews][kSubsets][kMaxBoundExits] = {};  // W~_V(x) + tail - pi_end; kInf if x not in V
  // Level 3, plain view: the landmark value of V (kInf: no plan visits
  // exactly V) and, per object k, the weight lost when k goes next.
  bool landmarks = false;
  std::uint64_t landmark_frames = 0;  // prepared frames where some V's landmark part was not 0
  double lm[kSubsets] = {};
  std::vector<double> lm_drop;  // [v * n + k]; sized once per frame
  // Level 4, plain view: key_slots classes in use (0: no key remains, the
  // term is off), the keys gone, the remaining keys' sum of m_k(V) (taken out
  // of sum[0]), and per class the key variant's landmark value and weights,
  // computed when first needed (key_ready) for the remaining objects key_rem.
  int key_slots = 0;
  unsigned keys_gone = 0;
  double key_sum[kSubsets] = {};
  double key_lm[2][kSubsets] = {};
  bool key_ready[2][kSubsets] = {};
  bool key_counted = false;  // this frame is in landmark_frames already
  std::vector<int> key_rem;
  std::vector<double> key_drop;  // [(c * kSubsets + v) * n + k]
};

class BoundModel {
 public:
  // `ascent`: supergradient steps on the potentials per prepared set.
  BoundModel(const Problem& p, int level, int ascent = 24);
  // Level 4: the key routes in use (none when the choice at construction
  // found no key set that raises the root's bound). Tests may impose keys
  // (distinct object ids, at most KeyRoutes::kMaxAllKeys, else
  // std::invalid_argument) and a split key (an object of `keys`, or -1).
  const KeyRoutes& key_routes() const { return keys_; }
  void set_keys(std::vector<int> keys, int split);
  // Level 3 only: stop computing the landmarks (dropping a term of a sum of
  // admissible parts keeps the bound admissible).
  void drop_landmarks() { use_landmarks_ = false; }
  bool landmarks_possible() const { return use_landmarks_; }
  // The bound of (removed, exit), from scratch.
  double lower_bound(const ObjectSet& removed, int exit) const;
  // The work for set `removed` (the robot at `exit` picks the potentials);
  // `potentials` false skips the reduced view (level 1 only).
  void prepare(const ObjectSet& removed, int exit, BoundFrame& f, bool potentials = true) const;
  // The bound of the frame's own set with the robot at `exit`.
  double evaluate(BoundFrame& f, int exit) const;
  // The bound of the frame's set plus `object`, removed by a move entering
  // at `enter`, with the robot at `exit`. Counts in f how often the reduced
  // view decided the value.
  double successor(BoundFrame& f, int object, int exit, int enter) const;
  double simple(const ObjectSet& removed) const { return kit::remaining_bound(cheap_, removed); }
  // Free-removal threshold of object k: min over its bounds o of
  // c(o) - travel*(a_o, b_o) (docs/solvers.md "Free-removal rule").
  double free_threshold(int k) const { return free_thr_[k]; }
  bool exit_bound_active() const { return level_ >= kBoundExits; }
  // The potentials chosen at the root (nothing removed, the start exit).
  const std::vector<double>& root_potentials() const { return pi_root_; }

 private:
  void ascend(const int* rem, int nrem, int exit, double* pi, int iterations, double step0) const;
  double flow_dual(const int* rem, int nrem, int exit, const double* pi, double* grad) const;
  double reduced_min_in(int k, const double* pi, int v) const;
  void fill_view(const int* rem, int nrem, int view, BoundFrame& f) const;
  void fill_landmarks(const int* rem, int nrem, BoundFrame& f) const;
  void fill_keys(const ObjectSet& removed, const int* rem, int nrem, BoundFrame& f) const;
  // One exit set's inputs to its key term (see key_term); keyed_min fills
  // the classes' bases and the floor.
  struct KeyCandidate {
    int v;
    unsigned gone;
    double h1, nonkey, plain;  // plain: the level-3 term
    int slots = 0;             // classes in use
    double base[2] = {};       // per class, the key term before landmarks
    double floor = 0.0;        // max(plain, least base): a lower bound of the whole term
  };
  void key_bases(const BoundFrame& f, int exit, int object, KeyCandidate& k) const;
  double key_term(BoundFrame& f, const KeyCandidate& k, int object, int enter, double cutoff) const;
  double keyed_min(BoundFrame& f, KeyCandidate* cands, int count, int exit, int object, int enter) const;
  double key_landmarks(BoundFrame& f, int cls, int v) const;
  void choose_keys(int start);
  void add_lock_groups(int start);
  double key_root_value(const std::vector<int>& keys, int split, int start, bool with_landmarks);

  int n_ = 0, e_ = 1, level_ = 0, ascent_ = 24;
  double scale_ = 0.0;  // the largest travel*: the ascent's step unit
  std::vector<std::vector<double>> t_;
  kit::CheapestBound cheap_;
  std::vector<std::vector<OptionBound>> opts_;  // per object: its bounds
  std::vector<double> pi_root_;
  std::vector<double> free_thr_;
  Landmarks lm_;
  bool use_landmarks_ = false;
  std::vector<std::vector<RequirementBound>> rbs_;  // level >= 3: every object's requirement bounds
  std::vector<double> m_plain_;                     // [k * 2^|E| + V]: cheapest bound entering V
  KeyRoutes keys_;
  mutable std::vector<double> lm_mk_, lm_drop_;  // scratch of fill_landmarks
};

// ------------------------------------------------------------ BalanceBound ---
// The balance bound (balance.cpp, docs/solvers.md "Balance bound"): the least
// cost, over one bound option per remaining object, of the options plus the
// cheapest travel giving the robot's route its degrees, capped at theta.
// pi must be feasible potentials (pi_x - pi_y <= travel*(x, y)); they only
// steer the pruning, never the value. 2 <= |E| <= kMaxBoundExits, else 0.
class BalanceBound {
 public:
  BalanceBound() = default;
  explicit BalanceBound(const Problem& p);
  // A lower bound on every completion of (removed, exit); when the true
  // value is at least theta the result may be anything in [base, theta].
  double value(const ObjectSet& removed, int exit, const double* pi, double theta) const;

 private:
  struct Choice {
    int enter, leave;
    double cost, excess;
  };
  struct State {
    std::uint64_t key;
    double cost, excess;
  };
  double transport(const int* s) const;
  double route(std::uint64_t key, const int* fixed, int exit) const;

  int e_ = 0;
  std::uint64_t zero_ = 0;
  std::vector<double> t_;
  std::vector<std::vector<OptionBound>> opts_;
  // Scratch of one call (the model serves one search at a time).
  mutable std::vector<int> amb_;
  mutable std::vector<Choice> amb_opts_;
  mutable std::vector<double> red_;
  mutable std::vector<State> cur_, nxt_;
  mutable std::unordered_map<std::uint64_t, double> cache_;
};

// Is object k's move `m`, at exit `exit`, a free removal?
inline bool is_free_removal(const BoundModel& b, const Move& m, int exit) {
  return m.enter == exit && m.leave == exit && m.cost <= b.free_threshold(m.object);
}

}  // namespace crp::exact
