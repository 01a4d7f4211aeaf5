// The `astar` solver: exact best-first search over (removed set, robot exit)
// for the CRP of paper Sections 2 and 5, with the paper's two structural
// speed-ups (Section 5.1: reachability, only available objects branch; object
// clustering, independent groups solved apart) and sound pruning rules proved
// in docs/solvers.md: an admissible, consistent bound (exact_common.hpp),
// dominance between exits of the same set, and the free-removal rule.
// Units: expanded = (set, exit) states expanded (the states inside a forced
// chain of free removals are stored, not expanded); stored = (set, exit)
// states holding a finite cost at the end of the run.
#include "exact_common.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <stdexcept>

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
  std::uint32_t set, exit;  // exit: the exit index, plus kBalanced once the balance bound is in f
};
constexpr std::uint32_t kBalanced = 1u << 31;
int exit_of(const Entry& en) { return static_cast<int>(en.exit & ~kBalanced); }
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
  }

  Result run();

 private:
  double g_of(std::uint64_t id, int x) const { return g_of_word(nodes_.payload(id)[x]); }
  bool dominated(std::uint64_t id, int e, double g) const;
  bool step_back(ObjectSet& s, int& at, double& g, bool closed_only, std::vector<Step>& rev) const;
  std::vector<Step> path_to(std::uint32_t id, int e) const;
  std::uint64_t bytes() const { return nodes_.bytes() + heap_.capacity() * sizeof(Entry); }
  // Room for one more state (a possible table block, index rebuild and heap
  // doubling) within the memory cap; otherwise the search stops and the
  // state's f stays in the answer's lower bound.
  bool room_for(double f) {
    const std::uint64_t heap_growth = heap_.size() == heap_.capacity() ? next_heap_capacity() * sizeof(Entry) : 0;
    if (budget_.hold(stored_, bytes() + nodes_.growth_bytes() + heap_growth)) return true;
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
  void relax(const Entry& top, const Move& m, int depth);
  void complete(std::uint32_t id, int e, const Move& m);
  std::int64_t open_state(int e2, double g2, double f2);
  const Move* first_free(const std::vector<Move>& moves, int e) const;
  std::int64_t store(int e2, double g2, double f);
  void follow_chain(const Entry& top, Move m, int depth);
  void improve_from(std::uint32_t id, int e);
  Result finish_stopped(Result r);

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
  exact::BoundFrame end_frame_;  // prepared for (end_id_, end_exit_), the last forced chain's end
  std::int64_t end_id_ = -1;
  int end_exit_ = 0;
  std::vector<Step> incumbent_;
  double ub_ = kInf;
  double lost_f_ = kInf;     // least f of a state dropped at the memory cap
  std::uint64_t stored_ = 0, peak_ = 0;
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
          rev.push_back(Step{m.object, m.option, m.enter, m.leave, p_.travel(x, m.enter) + m.cost});
          s = prev;
          at = x;
          g = gx;
          return true;
        }
      }
    }
  }
  return false;
}

std::vector<Step> Search::path_to(std::uint32_t id, int e) const {
  ObjectSet s(n_);
  nodes_.read_key(id, s);
  int at = e;
  double g = g_of(id, e);
  std::vector<Step> rev;
  while (s.count() > 0)
    if (!step_back(s, at, g, true, rev) && !step_back(s, at, g, false, rev))
      throw std::logic_error("astar: no stored predecessor (internal error)");
  std::reverse(rev.begin(), rev.end());
  return rev;
}

// Completes state (id, e) greedily; keeps the plan if it beats the incumbent.
void Search::improve_from(std::uint32_t id, int e) {
  std::vector<Step> steps = path_to(id, e);
  ObjectSet s(n_);
  nodes_.read_key(id, s);
  if (kit::greedy_rollout(p_, s, e, steps, nullptr, &budget_) != kit::RolloutEnd::complete) return;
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
    std::uint64_t* pay = nodes_.payload(top.set);
    const int e = exit_of(top);
    if (closed_word(pay[e]) || g_of_word(pay[e]) != top.g) continue;  // stale
    if (cfg_.dominance && dominated(top.set, e, top.g)) {
      pay[e] = closed_of(top.g);
      continue;
    }
    if (balance_on_ && !(top.exit & kBalanced)) {
      nodes_.read_key(top.set, cur_);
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
    pay[e] = closed_of(top.g);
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
  // Periodic rollout: complete the state being expanded greedily, which
  // tightens the incumbent (pruning, and the plan returned if stopped).
  if ((budget_.expanded() & 4095) == 0) improve_from(top.set, e);
  nodes_.read_key(top.set, cur_);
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
  if (end_id_ >= 0 && static_cast<std::uint32_t>(end_id_) == top.set && end_exit_ == e) {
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
  for (const auto& m : moves_) relax(top, m, depth);
}

// Offers the successor of `top` by move `m` (the set has `depth` objects).
// Its f is not raised to the parent's (pathmax): tried, it multiplied the
// reopened states (docs/solvers.md "Balance bound").
void Search::relax(const Entry& top, const Move& m, int depth) {
  const int e = exit_of(top);
  const double g2 = top.g + p_.travel(e, m.enter) + m.cost;
  if (g2 >= ub_) return;
  if (depth + 1 == n_) {  // a complete plan, better than the incumbent
    complete(top.set, e, m);
    return;
  }
  next_ = cur_;
  next_.add(m.object);
  const int e2 = m.leave;
  open_state(e2, g2, g2 + bounds_.successor(frame_, m.object, e2, m.enter));
}

// The incumbent becomes the plan to (id, e) followed by m.
void Search::complete(std::uint32_t id, int e, const Move& m) {
  incumbent_ = path_to(id, e);
  incumbent_.push_back(Step{m.object, m.option, m.enter, m.leave, p_.travel(e, m.enter) + m.cost});
  ub_ = plan_cost(p_, incumbent_);
}

// (next_, e2) reached with cost g2 and bound f2: stored open and pushed,
// unless the incumbent, a stored cost as good, a dominating exit or the
// memory cap stops it. Returns the state's id, or -1 when not pushed.
std::int64_t Search::open_state(int e2, double g2, double f2) {
  if (f2 >= ub_) return -1;
  const std::int64_t id = store(e2, g2, f2);
  if (id >= 0) push(Entry{f2, g2, static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(e2)});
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
std::int64_t Search::store(int e2, double g2, double f) {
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
  return id;
}

// A forced chain (docs/solvers.md "The free-removal rule"): the free move m
// is the only successor of (cur_, e), and the rule applies again at each
// state it leads to. The states inside the chain are stored closed with
// their costs (plans are rebuilt through them) but get no bound and no heap
// entry; the first state with no free move is opened with its bound from
// scratch, and never below f: an optimal completion from the chain's start
// runs through the chain (the rule's proof), so the true f cannot drop.
void Search::follow_chain(const Entry& top, Move m, int depth) {
  std::uint32_t id = top.set;
  int at = exit_of(top);
  double g = top.g;
  next_ = cur_;
  for (;;) {
    const double g2 = g + p_.travel(at, m.enter) + m.cost;
    if (g2 >= ub_) return;
    if (depth + 1 == n_) {
      complete(id, at, m);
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
      end_id_ = open_state(at, g2, f2);
      end_exit_ = at;
      return;
    }
    m = *free;
    const std::int64_t inner = store(at, g2, top.f);
    if (inner < 0) return;
    std::uint64_t* pay = nodes_.payload(static_cast<std::uint64_t>(inner));
    pay[at] = closed_of(g2);
    id = static_cast<std::uint32_t>(inner);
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
    if (g_of(en.set, exit_of(en)) == en.g && (!best || worse(*best, en))) best = &en;
  }
  if (best && budget_.can_complete(static_cast<std::uint64_t>(n_))) improve_from(best->set, exit_of(*best));
  r.steps = std::move(incumbent_);
  r.cost = ub_;
  r.lower_bound = std::min(lb, ub_);
  r.status = r.lower_bound >= r.cost ? Status::optimal : Status::feasible;
  // Completing the best open state can prove the optimum at the limit: then
  // no limit stopped the answer, and none is reported (docs/solvers.md).
  if (r.status == Status::optimal) r.stop_reason.clear();
  return r;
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
