// The `astar` solver: exact best-first search over (removed set, robot exit)
// for the CRP of paper Sections 2 and 5, with the paper's two structural
// speed-ups (Section 5.1: reachability, only available objects branch; object
// clustering, independent groups solved apart) and sound pruning rules proved
// in docs/solvers.md: an admissible, consistent bound (exact_common.hpp),
// dominance between exits of the same set, and the free-removal rule.
// With static costs, runs of loop removals at one exit are searched in a
// canonical order only (docs/solvers.md "Canonical runs"): a state is then
// (set, exit, F), F the objects its run may no longer take by a loop.
// Units: expanded = states expanded (the states inside a forced chain of
// free removals are stored, not expanded); stored = states holding a finite
// cost at the end of the run.
#include "exact_common.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace crp {
namespace {

using exact::SetTable;

// Payload of one set record: one word per exit x, the double g(S, x) (+inf:
// not reached) with its sign bit as the closed flag (g >= 0, so -g marks a
// closed state). No parent links: plans are rebuilt backwards from the g
// values (Search::path_to), so a stored state costs 8 bytes per exit plus
// its key.
double g_of_word(std::uint64_t w) { return std::fabs(std::bit_cast<double>(w)); }
bool closed_word(std::uint64_t w) { return std::signbit(std::bit_cast<double>(w)); }
std::uint64_t open_word(double g) { return std::bit_cast<std::uint64_t>(g); }
std::uint64_t closed_of(double g) { return std::bit_cast<std::uint64_t>(-g); }

struct Entry {
  double f, g;
  // exit: the exit index, plus kBalanced once the balance bound is in f,
  // plus kRestricted when `set` is a record of the restricted table.
  std::uint32_t set, exit;
};
constexpr std::uint32_t kBalanced = 1u << 31;
constexpr std::uint32_t kRestricted = 1u << 30;
int exit_of(const Entry& en) { return static_cast<int>(en.exit & ~(kBalanced | kRestricted)); }
bool restricted(const Entry& en) { return (en.exit & kRestricted) != 0; }

// A stored state as one word: restricted flag, exit, record id (parents of
// restricted states, and of the states they lead to).
using StateRef = std::uint64_t;
constexpr StateRef kRefRestricted = StateRef{1} << 63;
StateRef ref_of(bool r, int exit, std::uint32_t id) {
  return (r ? kRefRestricted : 0) | (static_cast<StateRef>(exit) << 32) | id;
}
StateRef ref_of(const Entry& en) { return ref_of(restricted(en), exit_of(en), en.set); }
bool ref_restricted(StateRef r) { return (r & kRefRestricted) != 0; }
int ref_exit(StateRef r) { return static_cast<int>((r >> 32) & 0xffff); }
std::uint32_t ref_id(StateRef r) { return static_cast<std::uint32_t>(r); }
// Heap order: least f first; ties: larger g (deeper), then lower ids.
bool worse(const Entry& a, const Entry& b) {
  if (a.f != b.f) return a.f > b.f;
  if (a.g != b.g) return a.g < b.g;
  if (a.set != b.set) return a.set > b.set;
  return a.exit > b.exit;
}

class Search {
 public:
  Search(const Problem& p, const kit::AstarConfig& cfg, const Limits& lim)
      : p_(p), cfg_(cfg), budget_(lim, 256), n_(p.num_objects()), E_(p.num_exits()),
        bounds_(p, cfg.bound, cfg.ascent), nodes_(n_, E_), cur_(n_), next_(n_) {
    balance_on_ = cfg.balance && E_ >= 2 && E_ <= exact::kMaxBoundExits;
    if (balance_on_) balance_ = exact::BalanceBound(p);
    init_canonical();
  }

  Result run();

 private:
  double g_of(std::uint64_t id, int x) const { return g_of_word(nodes_.payload(id)[x]); }
  // The g word of a stored state (either table).
  std::uint64_t& word_of(StateRef r) {
    return ref_restricted(r) ? fnodes_.payload(ref_id(r))[0] : nodes_.payload(ref_id(r))[ref_exit(r)];
  }
  double g_of(StateRef r) const {
    return g_of_word(ref_restricted(r) ? fnodes_.payload(ref_id(r))[0] : nodes_.payload(ref_id(r))[ref_exit(r)]);
  }
  void read_set(StateRef r, ObjectSet& s) const;
  void read_state(const Entry& en);
  bool dominated(std::uint64_t id, int e, double g) const;
  bool dominated_restricted(std::int64_t id, int e, double g) const;
  bool step_back(ObjectSet& s, int& at, double& g, bool closed_only, std::vector<Step>& rev) const;
  void take_step(const Move& m, const ObjectSet& prev, int x, double gx, ObjectSet& s, int& at, double& g,
                 std::vector<Step>& rev) const;
  bool step_to(StateRef parent, ObjectSet& s, int& at, double& g, std::vector<Step>& rev) const;
  std::vector<Step> path_to(StateRef r) const;
  std::uint64_t bytes() const {
    return nodes_.bytes() + fnodes_.bytes() + main_parent_.size() * kParentEntryBytes + heap_.capacity() * sizeof(Entry);
  }
  // Room for one more state (a possible table block, index rebuild and heap
  // doubling) within the memory cap; otherwise the search stops and the
  // state's f stays in the answer's lower bound.
  bool room_for(double f) {
    const std::uint64_t heap_growth = heap_.size() == heap_.capacity() ? next_heap_capacity() * sizeof(Entry) : 0;
    const std::uint64_t table_growth = nodes_.growth_bytes() + (canon_ ? fnodes_.growth_bytes() : 0);
    if (budget_.hold(stored_, bytes() + table_growth + heap_growth)) return true;
    lost_f_ = std::min(lost_f_, f);
    return false;
  }
  // The open list grows by half of itself (not the library's doubling): at
  // the peak of a growth the old and the new array coexist.
  std::size_t next_heap_capacity() const { return heap_.capacity() + heap_.capacity() / 2 + 64; }
  void push(const Entry& en) {
    if (heap_.size() == heap_.capacity()) heap_.reserve(next_heap_capacity());
    heap_.push_back(en);
    std::push_heap(heap_.begin(), heap_.end(), worse);
  }
  void open_root();
  bool next_open(Entry& top);
  bool lifted_by_balance(const Entry& top);
  void expand(const Entry& top);
  void relax(const Entry& top, const Move& m, int depth, bool to_restricted);
  void complete(StateRef from, const Move& m);
  std::int64_t open_state(int e2, double g2, double f2, bool to_restricted, StateRef parent);
  const Move* first_free(const std::vector<Move>& moves, int e) const;
  std::int64_t store(int e2, double g2, double f, bool to_restricted, StateRef parent);
  std::int64_t store_restricted(int e2, double g2, double f, StateRef parent);
  void follow_chain(const Entry& top, Move m, int depth);
  void improve_from(StateRef r);
  Result finish_stopped(Result r);
  // Canonical runs (docs/solvers.md "Canonical runs").
  void init_canonical();
  bool orderable(int k, int x) const { return orderable_[static_cast<std::size_t>(k) * E_ + x] != 0; }
  void loops_at(int e);
  bool child_restriction(const Move& m, int e);
  void make_fkey(const ObjectSet& s, const ObjectSet& f, int e);

  const Problem& p_;
  kit::AstarConfig cfg_;
  kit::Budget budget_;
  int n_, E_;
  exact::BoundModel bounds_;
  exact::BoundFrame frame_;  // the bound's work for the set being expanded (and its counters)
  exact::BalanceBound balance_;
  bool balance_on_ = false;
  std::uint64_t balance_evals_ = 0, balance_lifts_ = 0;
  bool potentials_ = true;   // the reduced view is still in use
  SetTable nodes_;
  std::vector<Entry> heap_;
  ObjectSet cur_, next_;     // the set being expanded and its successor
  std::vector<Move> moves_, chain_moves_;
  bool views_checked_ = false;   // the 4096-expansion check of the views and landmarks is done
  exact::BoundFrame end_frame_;  // prepared for end_ref_ (while end_id_ >= 0), the last forced chain's end
  std::int64_t end_id_ = -1;
  std::vector<Step> incumbent_;
  double ub_ = kInf;
  double lost_f_ = kInf;     // least f of a state dropped at the memory cap
  std::uint64_t stored_ = 0, peak_ = 0;
  // Canonical runs. A restricted state (S, e, F), F not empty, is a record
  // of fnodes_ keyed by S's words, F's words and e, with two payload words:
  // its g (closed flag as above) and its parent's StateRef (the plan is
  // rebuilt along parents there). An unrestricted state reached from a
  // restricted one keeps that parent in main_parent_ (by id * E + exit).
  static constexpr std::uint64_t kParentEntryBytes = 48;  // an unordered_map node and its bucket share
  bool canon_ = false;
  std::vector<char> orderable_;  // [k * E + x]: k has exactly one non-free loop option at x
  SetTable fnodes_{1, 2};
  int set_words_ = 0;
  ObjectSet fkey_, cur_f_, next_f_;  // a restricted key; F of the state expanded and of its successor
  std::vector<int> loops_;           // orderable objects with a loop at the expanded state's exit
  std::unordered_map<std::uint64_t, StateRef> main_parent_;
  StateRef end_ref_ = 0;   // the last forced chain's end (valid while end_id_ >= 0)
  StateRef root_ref_ = 0;  // the root, or the end of its forced chain
  // canonical=2, or canonical=1 while restricted states have few
  // unrestricted twins (count_twin): the rule holds in every run.
  bool every_run_ = false;
  std::uint64_t restricted_stores_ = 0, twins_ = 0;
  void count_twin(std::int64_t id, int e2);
};

// (S, e) with cost g is dominated by (S, x) with cost g_x when
// g_x + travel*(x, e) <= g (ties broken towards the lower exit index so that
// two states never discard each other).
bool Search::dominated(std::uint64_t id, int e, double g) const {
  for (int x = 0; x < E_; ++x) {
    if (x == e) continue;
    const double gx = g_of(id, x);
    if (gx == kInf) continue;
    const double via = gx + p_.travel(x, e);
    if (via < g || (via == g && x < e)) return true;
  }
  return false;
}

// One step backwards from (s, at) with cost g: a stored predecessor
// (s - k, x) and a move of k leaving at `at` with g(s - k, x) + travel*(x,
// enter) + cost <= g, computed in the order relax() uses, so the state's own
// parent always qualifies (its g can only have dropped since). On success
// the step is appended to `rev` and (s, at, g) become the predecessor's.
// The backward walk's step: move m from (prev, x) with cost gx; (s, at, g)
// become the predecessor's.
void Search::take_step(const Move& m, const ObjectSet& prev, int x, double gx, ObjectSet& s, int& at, double& g,
                       std::vector<Step>& rev) const {
  rev.push_back(Step{m.object, m.option, m.enter, m.leave, p_.travel(x, m.enter) + m.cost});
  s = prev;
  at = x;
  g = gx;
}

bool Search::step_back(ObjectSet& s, int& at, double& g, bool closed_only, std::vector<Step>& rev) const {
  std::vector<Move> moves;
  for (int k = 0; k < n_; ++k) {
    if (!s.has(k)) continue;
    ObjectSet prev = s;
    prev.remove(k);
    const std::int64_t pid = nodes_.find(prev);
    if (pid < 0) continue;
    const std::uint64_t* pay = nodes_.payload(static_cast<std::uint64_t>(pid));
    bool any = false;
    for (int x = 0; x < E_; ++x) any = any || (g_of_word(pay[x]) < kInf && (!closed_only || closed_word(pay[x])));
    if (!any) continue;
    moves.clear();
    p_.available(prev, moves);
    for (const auto& m : moves) {
      if (m.object != k || m.leave != at) continue;
      for (int x = 0; x < E_; ++x) {
        const double gx = g_of_word(pay[x]);
        if (gx == kInf || (closed_only && !closed_word(pay[x]))) continue;
        if (gx + p_.travel(x, m.enter) + m.cost <= g) {
          take_step(m, prev, x, gx, s, at, g, rev);
          return true;
        }
      }
    }
  }
  return false;
}

// One step from (s, at, g) to a known stored parent: the move of the one
// object the parent's set lacks, leaving at `at`, with g(parent) +
// travel*(parent's exit, enter) + cost <= g (the parent's g can only have
// dropped since the child was stored).
bool Search::step_to(StateRef parent, ObjectSet& s, int& at, double& g, std::vector<Step>& rev) const {
  ObjectSet prev(n_);
  read_set(parent, prev);
  const int x = ref_exit(parent);
  const double gx = g_of(parent);
  int k = -1;
  for (int j = 0; j < n_ && k < 0; ++j)
    if (s.has(j) && !prev.has(j)) k = j;
  if (k < 0 || gx == kInf) return false;
  std::vector<Move> moves;
  p_.available(prev, moves);
  for (const auto& m : moves) {
    if (m.object != k || m.leave != at || gx + p_.travel(x, m.enter) + m.cost > g) continue;
    take_step(m, prev, x, gx, s, at, g, rev);
    return true;
  }
  return false;
}

std::vector<Step> Search::path_to(StateRef r) const {
  ObjectSet s(n_);
  read_set(r, s);
  int at = ref_exit(r);
  double g = g_of(r);
  bool in_restricted = ref_restricted(r);
  StateRef cur = r;
  std::vector<Step> rev;
  while (s.count() > 0) {
    if (in_restricted) {
      const StateRef parent = fnodes_.payload(ref_id(cur))[1];
      if (!step_to(parent, s, at, g, rev)) throw std::logic_error("astar: no stored parent (internal error)");
      cur = parent;
      in_restricted = ref_restricted(parent);
      continue;
    }
    if (step_back(s, at, g, true, rev) || step_back(s, at, g, false, rev)) continue;
    // An unrestricted state whose best parent is a restricted one.
    const std::int64_t id = nodes_.find(s);
    const auto it = id < 0 ? main_parent_.end() : main_parent_.find(static_cast<std::uint64_t>(id) * E_ + at);
    if (it == main_parent_.end() || !step_to(it->second, s, at, g, rev))
      throw std::logic_error("astar: no stored predecessor (internal error)");
    cur = it->second;
    in_restricted = ref_restricted(cur);
  }
  std::reverse(rev.begin(), rev.end());
  return rev;
}

void Search::read_set(StateRef r, ObjectSet& s) const {
  if (!ref_restricted(r)) {
    nodes_.read_key(ref_id(r), s);
    return;
  }
  ObjectSet key(fkey_.size());
  fnodes_.read_key(ref_id(r), key);
  s.assign_words(key.data());
}

// cur_ (and cur_f_ when canonical) become the set (and F) of `en`.
void Search::read_state(const Entry& en) {
  if (!restricted(en)) {
    nodes_.read_key(en.set, cur_);
    if (canon_) std::fill(cur_f_.data(), cur_f_.data() + cur_f_.words(), std::uint64_t{0});
    return;
  }
  fnodes_.read_key(en.set, fkey_);
  cur_.assign_words(fkey_.data());
  cur_f_.assign_words(fkey_.data() + set_words_);
}

// Completes a stored state greedily; keeps the plan if it beats the incumbent.
void Search::improve_from(StateRef r) {
  std::vector<Step> steps = path_to(r);
  ObjectSet s(n_);
  read_set(r, s);
  if (kit::greedy_rollout(p_, s, ref_exit(r), steps, nullptr, &budget_) != kit::RolloutEnd::complete) return;
  const double c = plan_cost(p_, steps);
  if (c < ub_) {
    ub_ = c;
    incumbent_ = std::move(steps);
  }
}

// The root (empty set at the start exit), unless its bound already meets the
// incumbent.
void Search::open_root() {
  const int start = p_.start();
  double lb = bounds_.lower_bound(cur_, start);
  std::uint32_t flag = 0;
  if (balance_on_ && lb < ub_) {  // the root's balance bound, so that a stop at the root reports it
    lb = std::max(lb, balance_.value(cur_, start, bounds_.root_potentials().data(), ub_));
    flag = kBalanced;
  }
  if (lb >= ub_) return;
  bool ins = false;
  const std::uint32_t root = nodes_.insert(cur_, &ins);
  std::uint64_t* pay = nodes_.payload(root);
  for (int x = 0; x < E_; ++x) pay[x] = open_word(kInf);
  pay[start] = open_word(0.0);
  stored_ = 1;
  heap_.push_back(Entry{lb, 0.0, root, static_cast<std::uint32_t>(start) | flag});
  root_ref_ = ref_of(false, start, root);
}

// Pops the next open state to expand into `top`, skipping stale and
// dominated entries. Returns false when the search is over: the heap is
// empty, its least f meets the incumbent, or the budget is spent (the state
// then goes back on the heap).
bool Search::next_open(Entry& top) {
  while (!heap_.empty()) {
    top = heap_.front();
    if (top.f >= ub_) return false;
    std::pop_heap(heap_.begin(), heap_.end(), worse);
    heap_.pop_back();
    std::uint64_t& word = word_of(ref_of(top));
    const int e = exit_of(top);
    if (closed_word(word) || g_of_word(word) != top.g) continue;  // stale
    const bool need_set = restricted(top) || balance_on_;
    if (need_set) read_state(top);
    if (cfg_.dominance && (restricted(top) ? dominated_restricted(nodes_.find(cur_), e, top.g) : dominated(top.set, e, top.g))) {
      word = closed_of(top.g);
      continue;
    }
    if (balance_on_ && !(top.exit & kBalanced)) {
      if (lifted_by_balance(top)) {  // back on the heap with a higher f, or dropped: not expanded
        if ((balance_lifts_ & 255) == 0 && !budget_.in_time()) return false;
        continue;
      }
    }
    const std::uint64_t b = bytes();
    peak_ = std::max(peak_, b);
    if (!budget_.spend(stored_, b)) {
      push(top);
      return false;
    }
    word = closed_of(top.g);
    return true;
  }
  return false;
}

// The balance bound is evaluated when a state is first taken off the heap
// (lazily: most generated states are never expanded), with its set in cur_.
// If it raises f, the state goes back on the heap with the higher f (or is
// dropped when that meets the incumbent) and true is returned; either way
// the state is not expanded now and no expansion is counted. Where it raised
// under 1% of the first 4096 evaluations, it is switched off (dropping a
// bound keeps the rest admissible).
bool Search::lifted_by_balance(const Entry& top) {
  if (balance_evals_ == 4096 && balance_lifts_ * 100 < balance_evals_) {
    balance_on_ = false;
    return false;
  }
  ++balance_evals_;
  // Only as far as needed: whether the state stays first on the heap. The
  // value is asked up to theta, a little past the next state's f (a small
  // theta leaves few undecided objects, so the evaluation is cheap). Capped
  // at theta, the state goes back with f = g + theta and is asked again
  // when it comes first again; below theta the value is exact and final.
  const double f_next = heap_.empty() ? top.f : std::max(top.f, heap_.front().f);
  const double theta = std::min(ub_ - top.g, f_next - top.g + (ub_ - top.f) / 16);
  const double hb = balance_.value(cur_, exit_of(top), bounds_.root_potentials().data(), theta);
  const double fb = top.g + hb;
  if (!(fb > top.f)) return false;
  ++balance_lifts_;
  if (fb >= ub_) return true;  // closed for good: it cannot beat the incumbent
  push(Entry{fb, top.g, top.set, hb < theta ? top.exit | kBalanced : top.exit});
  return true;
}

void Search::expand(const Entry& top) {
  const int e = exit_of(top);
  const StateRef self = ref_of(top);
  // Periodic rollout: complete the state being expanded greedily, which
  // tightens the incumbent (pruning, and the plan returned if stopped).
  if ((budget_.expanded() & 4095) == 0) improve_from(self);
  read_state(top);
  const int depth = cur_.count();
  moves_.clear();
  p_.available(cur_, moves_);
  if (cfg_.free_removal) {
    // Free-removal rule: the first free move is the only successor, and the
    // chain of such moves is followed at once.
    if (const Move* m = first_free(moves_, e)) {
      follow_chain(top, *m, depth);
      return;
    }
  }
  if (end_id_ >= 0 && end_ref_ == self) {
    // The frame made at the end of a forced chain, for this very state; the
    // counters stay with frame_.
    std::swap(frame_, end_frame_);
    frame_.bounded += end_frame_.bounded;
    frame_.last_view_won += end_frame_.last_view_won;
    frame_.landmark_frames += end_frame_.landmark_frames;
    end_frame_.bounded = end_frame_.last_view_won = end_frame_.landmark_frames = 0;
  } else {
    bounds_.prepare(cur_, e, frame_, potentials_);
  }
  end_id_ = -1;
  // The reduced view costs an ascent per expansion; where it has decided
  // under 1% of the successors' bounds after 4096 expansions (gadget
  // instances, where the exit-visiting bound is already the stronger), it
  // is switched off. Dropping a view only lowers h: still admissible.
  // (Checked once, at the first expansion past 4096 that prepares a frame:
  // expansions that start a forced chain prepare none.)
  const bool check = !views_checked_ && budget_.expanded() >= 4096;
  views_checked_ = views_checked_ || check;
  if (potentials_ && check && frame_.last_view_won * 100 < frame_.bounded) potentials_ = false;
  // The same for the landmarks: with acyclic requirements their value is 0
  // everywhere (every object's cheapest option in V can wait for its own
  // requirements' cheapest), so after 4096 expansions where under 1% of the
  // sets had a non-zero part, they are no longer computed.
  if (check && bounds_.landmarks_possible() && frame_.landmark_frames * 100 < 4096)
    bounds_.drop_landmarks();
  // The rule holds at the root (after its forced chain) and at restricted
  // states; at every other state too while every_run_ (see count_twin).
  const bool rule_here = canon_ && (restricted(top) || self == root_ref_ || every_run_);
  if (rule_here) loops_at(e);
  for (const auto& m : moves_) {
    bool to_restricted = false;
    if (canon_) {
      if (m.enter == e && m.leave == e && orderable(m.object, e) && cur_f_.has(m.object)) continue;
      to_restricted = rule_here && child_restriction(m, e);
    }
    relax(top, m, depth, to_restricted);
  }
}

// Offers the successor of `top` by move `m` (the set has `depth` objects),
// restricted by next_f_ when `to_restricted`. Its f is not raised to the
// parent's (pathmax): tried, it multiplied the reopened states
// (docs/solvers.md "Balance bound").
void Search::relax(const Entry& top, const Move& m, int depth, bool to_restricted) {
  const int e = exit_of(top);
  const double g2 = top.g + p_.travel(e, m.enter) + m.cost;
  if (g2 >= ub_) return;
  if (depth + 1 == n_) {  // a complete plan, better than the incumbent
    complete(ref_of(top), m);
    return;
  }
  next_ = cur_;
  next_.add(m.object);
  const int e2 = m.leave;
  open_state(e2, g2, g2 + bounds_.successor(frame_, m.object, e2, m.enter), to_restricted, ref_of(top));
}

// The incumbent becomes the plan to `from` followed by m.
void Search::complete(StateRef from, const Move& m) {
  incumbent_ = path_to(from);
  incumbent_.push_back(Step{m.object, m.option, m.enter, m.leave, p_.travel(ref_exit(from), m.enter) + m.cost});
  ub_ = plan_cost(p_, incumbent_);
}

// (next_, e2) (restricted by next_f_ when `to_restricted`) reached from
// `parent` with cost g2 and bound f2: stored open and pushed, unless the
// incumbent, a stored cost as good, a dominating state or the memory cap
// stops it. Returns the state's id, or -1 when not pushed.
std::int64_t Search::open_state(int e2, double g2, double f2, bool to_restricted, StateRef parent) {
  if (f2 >= ub_) return -1;
  const std::int64_t id = store(e2, g2, f2, to_restricted, parent);
  if (id >= 0)
    push(Entry{f2, g2, static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(e2) | (to_restricted ? kRestricted : 0)});
  return id;
}

// The first move of `moves` that the free-removal rule allows with the
// robot at e, or null.
const Move* Search::first_free(const std::vector<Move>& moves, int e) const {
  for (const auto& m : moves)
    if (exact::is_free_removal(bounds_, m, e)) return &m;
  return nullptr;
}

// Stores g2 for (next_, e2), open; -1 (nothing stored) when the table holds
// a cost as good, another exit dominates it, or there is no room.
std::int64_t Search::store(int e2, double g2, double f, bool to_restricted, StateRef parent) {
  if (to_restricted) return store_restricted(e2, g2, f, parent);
  const std::int64_t found = nodes_.find(next_);
  std::uint32_t id;
  if (found >= 0) {
    id = static_cast<std::uint32_t>(found);
    if (g_of(id, e2) <= g2) return -1;
    if (cfg_.dominance && dominated(id, e2, g2)) return -1;
    if (!room_for(f)) return -1;
  } else {
    if (!room_for(f)) return -1;
    bool ins = false;
    id = nodes_.insert(next_, &ins);
    std::uint64_t* np = nodes_.payload(id);
    for (int x = 0; x < E_; ++x) np[x] = open_word(kInf);
  }
  std::uint64_t* np = nodes_.payload(id);
  if (g_of_word(np[e2]) == kInf) ++stored_;
  np[e2] = open_word(g2);  // open (again)
  if (canon_) {
    const std::uint64_t slot = static_cast<std::uint64_t>(id) * E_ + e2;
    if (ref_restricted(parent))
      main_parent_[slot] = parent;
    else if (!main_parent_.empty())
      main_parent_.erase(slot);
  }
  return id;
}

// The restricted twin of store(): (next_, e2, next_f_).
std::int64_t Search::store_restricted(int e2, double g2, double f, StateRef parent) {
  const std::int64_t twin = nodes_.find(next_);  // the set's unrestricted record, or -1
  if (cfg_.canonical == 1) count_twin(twin, e2);
  if (cfg_.dominance && dominated_restricted(twin, e2, g2)) return -1;
  make_fkey(next_, next_f_, e2);
  const std::int64_t found = fnodes_.find(fkey_);
  if (found >= 0 && g_of_word(fnodes_.payload(static_cast<std::uint64_t>(found))[0]) <= g2) return -1;
  if (!room_for(f)) return -1;
  bool ins = false;
  const std::uint32_t id = fnodes_.insert(fkey_, &ins);
  std::uint64_t* np = fnodes_.payload(id);
  if (ins) ++stored_;
  np[0] = open_word(g2);
  np[1] = parent;
  return id;
}

// A forced chain (docs/solvers.md "The free-removal rule"): the free move m
// is the only successor of (cur_, e), and the rule applies again at each
// state it leads to. The states inside the chain are stored closed with
// their costs (plans are rebuilt through them) but get no bound and no heap
// entry; the first state with no free move is opened with its bound from
// scratch, and never below f: an optimal completion from the chain's start
// runs through the chain (the rule's proof), so the true f cannot drop.
// Free moves leave a run's restriction as it is (docs/solvers.md
// "Canonical runs").
void Search::follow_chain(const Entry& top, Move m, int depth) {
  StateRef at_ref = ref_of(top);
  const bool r = restricted(top);
  if (r) next_f_ = cur_f_;
  int at = exit_of(top);
  double g = top.g;
  next_ = cur_;
  for (;;) {
    const double g2 = g + p_.travel(at, m.enter) + m.cost;
    if (g2 >= ub_) return;
    if (depth + 1 == n_) {
      complete(at_ref, m);
      return;
    }
    next_.add(m.object);
    ++depth;
    at = m.leave;
    chain_moves_.clear();
    p_.available(next_, chain_moves_);
    const Move* free = first_free(chain_moves_, at);
    if (free == nullptr) {
      // The end's frame is kept: with ties going to the deeper state, it is
      // often the next one expanded, which then needs no frame of its own.
      bounds_.prepare(next_, at, end_frame_, potentials_);
      const double f2 = std::max(top.f, g2 + bounds_.evaluate(end_frame_, at));
      end_id_ = open_state(at, g2, f2, r, at_ref);
      if (end_id_ >= 0) end_ref_ = ref_of(r, at, static_cast<std::uint32_t>(end_id_));
      if (end_id_ >= 0 && ref_of(top) == root_ref_) root_ref_ = end_ref_;  // the root's run starts here
      return;
    }
    m = *free;
    const std::int64_t inner = store(at, g2, top.f, r, at_ref);
    if (inner < 0) return;
    at_ref = ref_of(r, at, static_cast<std::uint32_t>(inner));
    word_of(at_ref) = closed_of(g2);
    g = g2;
  }
}

// Stopped: the least f on the open list is a proven lower bound. Tries to
// improve the incumbent by completing the most promising open state greedily,
// when that fits the completion allowance.
Result Search::finish_stopped(Result r) {
  double lb = std::min(ub_, lost_f_);
  const Entry* best = nullptr;
  for (const auto& en : heap_) {
    lb = std::min(lb, en.f);
    if (g_of(ref_of(en)) == en.g && (!best || worse(*best, en))) best = &en;
  }
  if (best && budget_.can_complete(static_cast<std::uint64_t>(n_))) improve_from(ref_of(*best));
  r.steps = std::move(incumbent_);
  r.cost = ub_;
  r.lower_bound = std::min(lb, ub_);
  r.status = r.lower_bound >= r.cost ? Status::optimal : Status::feasible;
  // Completing the best open state can prove the optimum at the limit: then
  // no limit stopped the answer, and none is reported (docs/solvers.md).
  if (r.status == Status::optimal) r.stop_reason.clear();
  return r;
}

// ------------------------------------------------------------ canonical runs ---
// docs/solvers.md "Canonical runs". A run is a sequence of loop removals at
// the robot's exit with no travel between them; with static costs their
// order changes neither the cost nor what is available after the run. k is
// orderable at x when it has exactly one loop option at x that is not free.
// When a run takes a non-free loop of object k, every orderable j with a
// loop available then and j < k (every such j, if k is not orderable)
// joins F: the run may no longer take j by a loop (free moves stay allowed).
// A move with travel, or one that leaves the exit, ends the run (F = {}).
void Search::init_canonical() {
  canon_ = cfg_.canonical && cfg_.free_removal && p_.static_costs() && n_ > 0;
  if (!canon_) return;
  every_run_ = cfg_.canonical == 2;
  orderable_.assign(static_cast<std::size_t>(n_) * E_, 0);
  for (int k = 0; k < n_; ++k) {
    std::vector<int> count(E_, 0);
    for (const auto& b : p_.bounds(k))
      if (b.enter == b.leave && b.cost > bounds_.free_threshold(k)) ++count[b.enter];
    for (int x = 0; x < E_; ++x) orderable_[static_cast<std::size_t>(k) * E_ + x] = count[x] == 1;
  }
  set_words_ = ObjectSet(n_).words();
  fkey_ = ObjectSet((2 * set_words_ + 1) * 64);
  fnodes_ = SetTable(fkey_.size(), 2);
  cur_f_ = ObjectSet(n_);
  next_f_ = ObjectSet(n_);
}

// canonical=1: a restricted state whose set is also stored unrestricted at
// the same exit splits one state in two, each searched. On the reduced
// formulas that never happens (the runs at M are the only way to their
// sets); on random instances with many exits it does, 3-35 % of the
// restricted stores (docs/performance.md, "Canonical runs"), and the rule
// in every run costs more than it saves. So the rule starts in the root's
// run only, and holds in every run while at most 2 % of the restricted
// stores so far, checked every 256, have such a twin (any choice of where
// the rule holds is sound: docs/solvers.md).
void Search::count_twin(std::int64_t id, int e2) {
  ++restricted_stores_;
  if (id >= 0 && g_of(static_cast<std::uint64_t>(id), e2) < kInf) ++twins_;
  if ((restricted_stores_ & 255) == 0) every_run_ = twins_ * 50 <= restricted_stores_;
}

// loops_: the orderable objects with a loop move at e in moves_ (ascending).
void Search::loops_at(int e) {
  loops_.clear();
  for (const auto& m : moves_)
    if (m.enter == e && m.leave == e && orderable(m.object, e) && (loops_.empty() || loops_.back() != m.object))
      loops_.push_back(m.object);
}

// next_f_ for the successor by m from the expanded state (cur_, e, cur_f_);
// returns whether it is restricted (F not empty).
bool Search::child_restriction(const Move& m, int e) {
  if (m.enter != e || m.leave != e) return false;  // travel, or leaving e: a new run
  next_f_ = cur_f_;
  const bool ord = orderable(m.object, e);
  bool any = cur_f_.count() > 0;
  for (int j : loops_) {
    if (ord && j >= m.object) break;
    next_f_.add(j);
    any = true;
  }
  return any;
}

void Search::make_fkey(const ObjectSet& s, const ObjectSet& f, int e) {
  std::uint64_t* w = fkey_.data();
  for (int i = 0; i < set_words_; ++i) {
    w[i] = s.data()[i];
    w[set_words_ + i] = f.data()[i];
  }
  w[2 * set_words_] = static_cast<std::uint64_t>(e);
}

// A restricted state (at e, cost g) is dominated by an unrestricted state of
// its set (record id, -1: none) with g_x + travel*(x, e) <= g: any
// completion of the restricted state can be run from it.
bool Search::dominated_restricted(std::int64_t id, int e, double g) const {
  if (id < 0) return false;
  for (int x = 0; x < E_; ++x) {
    const double gx = g_of(static_cast<std::uint64_t>(id), x);
    if (gx != kInf && gx + p_.travel(x, e) <= g) return true;
  }
  return false;
}

Result Search::run() {
  Result r;
  const kit::RolloutEnd first = kit::greedy_rollout(p_, ObjectSet(n_), p_.start(), incumbent_, nullptr, &budget_);
  if (first == kit::RolloutEnd::stopped) return kit::no_plan_in_time(n_);
  if (first == kit::RolloutEnd::dead_end) {
    r.status = Status::infeasible;  // paper Prop. 1: greedy is stuck iff no plan exists
    r.lower_bound = kInf;
    return r;
  }
  ub_ = kit::steps_cost(incumbent_);
  if (n_ == 0) {
    r.status = Status::optimal;
    r.cost = r.lower_bound = 0.0;
    return r;
  }
  open_root();
  Entry top{};
  while (next_open(top)) expand(top);
  r.expanded = budget_.expanded();
  r.stored = stored_;
  r.peak_bytes = std::max(peak_, bytes());
  r.stop_reason = budget_.reason();
  if (budget_.stopped()) return finish_stopped(std::move(r));
  // Every state with f < ub was expanded (or pruned soundly): ub is optimal.
  r.steps = std::move(incumbent_);
  r.cost = ub_;
  r.lower_bound = ub_;
  r.status = Status::optimal;
  return r;
}

// ------------------------------------------------------------ clustering ---

// The objects of one interaction component as a Problem of their own. Objects
// outside the component never influence it, so they are reported as present.
class SubProblem final : public Problem {
 public:
  SubProblem(const Problem& base, std::vector<int> objs)
      : base_(base), objs_(std::move(objs)), local_(base.num_objects(), -1) {
    for (std::size_t i = 0; i < objs_.size(); ++i) local_[objs_[i]] = static_cast<int>(i);
  }
  int num_objects() const override { return static_cast<int>(objs_.size()); }
  int num_exits() const override { return base_.num_exits(); }
  int start() const override { return base_.start(); }
  double travel(int a, int b) const override { return base_.travel(a, b); }
  void available(const ObjectSet& removed, std::vector<Move>& out) const override {
    ObjectSet full(base_.num_objects());
    for (std::size_t i = 0; i < objs_.size(); ++i)
      if (removed.has(static_cast<int>(i))) full.add(objs_[i]);
    buf_.clear();
    base_.available(full, buf_);
    for (auto m : buf_)
      if (local_[m.object] >= 0) {
        m.object = local_[m.object];
        out.push_back(m);
      }
  }
  const std::vector<OptionBound>& bounds(int k) const override { return base_.bounds(objs_[k]); }
  // Requirements outside the component are dropped (a subset stays sound).
  std::vector<RequirementBound> requirement_bounds(int k) const override {
    std::vector<RequirementBound> out = base_.requirement_bounds(objs_[k]);
    for (auto& rb : out) {
      std::vector<int> mine;
      for (int r : rb.requires_)
        if (r >= 0 && r < static_cast<int>(local_.size()) && local_[r] >= 0) mine.push_back(local_[r]);
      std::sort(mine.begin(), mine.end());
      rb.requires_ = std::move(mine);
    }
    return out;
  }
  std::vector<std::vector<int>> interactions() const override { return {}; }  // unused here
  bool static_costs() const override { return base_.static_costs(); }
  std::string object_name(int k) const override { return base_.object_name(objs_[k]); }
  std::string exit_name(int e) const override { return base_.exit_name(e); }
  int base_index(int k) const { return objs_[k]; }

 private:
  const Problem& base_;
  std::vector<int> objs_;
  std::vector<int> local_;
  mutable std::vector<Move> buf_;
};

// Interaction components (symmetric closure of Problem::interactions), each
// sorted, ordered by their smallest object.
std::vector<std::vector<int>> components(const Problem& p) {
  const int n = p.num_objects();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const auto adj = p.interactions();
  for (int k = 0; k < n && k < static_cast<int>(adj.size()); ++k)
    for (int j : adj[k]) {
      if (j < 0 || j >= n) continue;
      const int a = find(k), b = find(j);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::vector<int>> comps;
  std::vector<int> which(n, -1);
  for (int k = 0; k < n; ++k) {
    const int root = find(k);
    if (which[root] < 0) {
      which[root] = static_cast<int>(comps.size());
      comps.emplace_back();
    }
    comps[which[root]].push_back(k);
  }
  return comps;
}

bool position_irrelevant(const Problem& p) {
  const int E = p.num_exits();
  for (int i = 0; i < E; ++i)
    for (int j = 0; j < E; ++j)
      if (p.travel(i, j) != 0.0) return false;
  return true;
}

// Limits for a search started after `spent` expansions of the same run (the
// clock is shared: every search counts from Limits::started).
Limits remaining(const Limits& lim, std::uint64_t spent) {
  Limits out = lim;
  out.max_expansions = lim.max_expansions - std::min(lim.max_expansions, spent);
  return out;
}

// Clustering (paper Section 5.1): with the robot position irrelevant, the
// optimum is the sum of the components' optima. `spent` expansions were
// already used by the probe.
Result solve_components(const Problem& p, const std::vector<std::vector<int>>& comps, const kit::AstarConfig& cfg,
                        const Limits& limits, std::uint64_t spent) {
  Result r;
  r.status = Status::optimal;
  r.cost = 0.0;
  r.lower_bound = 0.0;
  r.expanded = spent;
  for (const auto& comp : comps) {
    SubProblem sp(p, comp);
    Result c = Search(sp, cfg, remaining(limits, r.expanded)).run();
    if (c.status == Status::infeasible) {
      Result inf;
      inf.status = Status::infeasible;
      inf.lower_bound = kInf;
      inf.expanded = r.expanded + c.expanded;
      return inf;
    }
    r.expanded += c.expanded;
    r.stored = std::max(r.stored, c.stored);
    r.peak_bytes = std::max(r.peak_bytes, c.peak_bytes);
    if (r.stop_reason.empty()) r.stop_reason = c.stop_reason;
    if (c.status != Status::optimal) r.status = Status::feasible;
    r.lower_bound += c.lower_bound;
    for (auto st : c.steps) {
      st.object = sp.base_index(st.object);
      r.steps.push_back(st);
    }
  }
  r.cost = plan_cost(p, r.steps);
  r.lower_bound = std::min(r.lower_bound, r.cost);
  return r;
}

Result run_astar(const Problem& p, const kit::AstarConfig& cfg, const RunOptions& opt) {
  if (p.num_exits() > 0xffff) throw InputError("astar: at most 65535 exits are supported");
  std::uint64_t probe_expanded = 0;
  if (cfg.clustering && p.num_objects() > 1 && position_irrelevant(p)) {
    // Finding the components can cost far more than an easy search (for a
    // scene, interactions() checks groups through the oracle), so a flat
    // search with a budget of n expansions goes first; most easy instances
    // close within it (the free-removal rule collapses them).
    Limits probe = opt.limits;
    probe.max_expansions =
        std::min<std::uint64_t>(opt.limits.max_expansions, static_cast<std::uint64_t>(p.num_objects()));
    Result r0 = Search(p, cfg, probe).run();
    if (r0.status == Status::optimal || r0.status == Status::infeasible ||
        probe.max_expansions == opt.limits.max_expansions)
      return r0;
    probe_expanded = r0.expanded;
    const auto comps = components(p);
    if (comps.size() > 1) return solve_components(p, comps, cfg, opt.limits, probe_expanded);
  }
  Result r = Search(p, cfg, remaining(opt.limits, probe_expanded)).run();
  r.expanded += probe_expanded;
  return r;
}

}  // namespace

SolverInfo astar_solver() {
  return kit::make_solver<kit::AstarConfig>(
      "astar", true,
      "exact best-first search over (removed set, exit) with an admissible exit-visiting bound, "
      "reachability, clustering, dominance pruning and the free-removal rule",
      kit::astar_params(), run_astar);
}

}  // namespace crp
