// The `astar` solver: exact best-first search over (removed set, robot exit)
// for the CRP of paper Sections 2 and 5, with the paper's two structural
// speed-ups (Section 5.1: reachability, only available objects branch; object
// clustering, independent groups solved apart) and sound pruning rules proved
// in docs/solvers.md: an admissible, consistent bound (exact_common.hpp),
// dominance between exits of the same set, and the free-removal rule.
// Units: expanded = (set, exit) states expanded; stored = (set, exit) states
// holding a finite cost at the end of the run.
#include "exact_common.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace crp {
namespace {

using exact::SetTable;

struct Config {
  bool exit_bound = true;
  bool free_removal = true;
  bool dominance = true;
  bool clustering = true;
};

// Payload of one set record: for each exit x, three words:
//   [3x]   g (double bits; +inf = not reached)
//   [3x+1] parent set id (low 32) | parent exit (bits 32..47) | flags (48..63)
//   [3x+2] object (low 32) | option (high 32) of the move into this state
constexpr std::uint64_t kClosed = std::uint64_t{1} << 48;
constexpr std::uint64_t kHasParent = std::uint64_t{1} << 49;

struct Entry {
  double f, g;
  std::uint32_t set, exit;
};
// Heap order: least f first; ties: larger g (deeper), then lower ids.
bool worse(const Entry& a, const Entry& b) {
  if (a.f != b.f) return a.f > b.f;
  if (a.g != b.g) return a.g < b.g;
  if (a.set != b.set) return a.set > b.set;
  return a.exit > b.exit;
}

class Search {
 public:
  Search(const Problem& p, const Config& cfg, const Limits& lim)
      : p_(p), cfg_(cfg), budget_(lim), n_(p.num_objects()), E_(p.num_exits()),
        W_(std::max(1, (p.num_objects() + 63) / 64)), bounds_(p, cfg.exit_bound), nodes_(W_, 3 * E_) {}

  Result run();

 private:
  double g_of(std::uint64_t id, int x) const { return std::bit_cast<double>(nodes_.payload(id)[3 * x]); }
  bool dominated(std::uint64_t id, int e, double g) const;
  std::vector<Step> path_to(std::uint32_t id, int e) const;
  std::uint64_t bytes() const { return nodes_.bytes() + heap_.capacity() * sizeof(Entry); }

  const Problem& p_;
  Config cfg_;
  exact::Budget budget_;
  int n_, E_, W_;
  exact::BoundModel bounds_;
  SetTable nodes_;
  std::vector<Entry> heap_;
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

std::vector<Step> Search::path_to(std::uint32_t id, int e) const {
  // Collect (set id, exit) pairs back to the root, then replay forwards.
  std::vector<std::pair<std::uint32_t, int>> chain;
  std::uint32_t cid = id;
  int ce = e;
  while (true) {
    const std::uint64_t* pay = nodes_.payload(cid);
    const std::uint64_t link = pay[3 * ce + 1];
    if (!(link & kHasParent)) break;
    chain.emplace_back(cid, ce);
    cid = static_cast<std::uint32_t>(link & 0xffffffffu);
    ce = static_cast<int>((link >> 32) & 0xffffu);
  }
  std::reverse(chain.begin(), chain.end());
  std::vector<Step> steps;
  ObjectSet s(n_);
  std::memcpy(s.data(), nodes_.record(cid), sizeof(std::uint64_t) * s.words());
  int at = ce;
  std::vector<Move> moves;
  for (const auto& [nid, ne] : chain) {
    const std::uint64_t mv = nodes_.payload(nid)[3 * ne + 2];
    const int obj = static_cast<int>(mv & 0xffffffffu);
    const int opt = static_cast<int>(mv >> 32);
    moves.clear();
    p_.available(s, moves);
    const Move* m = nullptr;
    for (const auto& x : moves)
      if (x.object == obj && x.option == opt) m = &x;
    if (!m) throw std::logic_error("astar: stored move is not available (internal error)");
    steps.push_back(Step{obj, opt, m->enter, m->leave, p_.travel(at, m->enter) + m->cost});
    s.add(obj);
    at = m->leave;
  }
  return steps;
}

Result Search::run() {
  Result r;
  std::vector<Step> incumbent;
  if (!exact::greedy_complete(p_, ObjectSet(n_), p_.start(), incumbent)) {
    r.status = Status::infeasible;  // paper Prop. 1: greedy is stuck iff no plan exists
    r.lower_bound = kInf;
    return r;
  }
  double ub = plan_cost(p_, incumbent);
  if (n_ == 0) {
    r.status = Status::optimal;
    r.cost = r.lower_bound = 0.0;
    return r;
  }
  std::vector<std::uint64_t> key(W_, 0), key2(W_, 0);
  const int start = p_.start();
  double lb = bounds_.lower_bound(key.data(), start);
  std::uint64_t stored = 0, peak = 0;
  std::string stop;
  if (lb < ub) {
    bool ins = false;
    const std::uint32_t root = nodes_.insert(key.data(), &ins);
    std::uint64_t* pay = nodes_.payload(root);
    for (int x = 0; x < E_; ++x) pay[3 * x] = std::bit_cast<std::uint64_t>(kInf);
    pay[3 * start] = std::bit_cast<std::uint64_t>(0.0);
    stored = 1;
    heap_.push_back(Entry{lb, 0.0, root, static_cast<std::uint32_t>(start)});
  }
  ObjectSet cur(n_);
  std::vector<Move> moves;
  while (!heap_.empty()) {
    const Entry top = heap_.front();
    if (top.f >= ub) break;
    std::pop_heap(heap_.begin(), heap_.end(), worse);
    heap_.pop_back();
    std::uint64_t* pay = nodes_.payload(top.set);
    const int e = static_cast<int>(top.exit);
    if (std::bit_cast<double>(pay[3 * e]) != top.g || (pay[3 * e + 1] & kClosed)) continue;  // stale
    if (cfg_.dominance && dominated(top.set, e, top.g)) {
      pay[3 * e + 1] |= kClosed;
      continue;
    }
    const std::uint64_t b = bytes();
    peak = std::max(peak, b);
    stop = budget_.check(r.expanded, stored, b);
    if (!stop.empty()) {
      heap_.push_back(top);
      std::push_heap(heap_.begin(), heap_.end(), worse);
      break;
    }
    pay[3 * e + 1] |= kClosed;
    ++r.expanded;
    if ((r.expanded & 4095) == 0) {
      // Periodic rollout: complete the state being expanded greedily, which
      // tightens the incumbent (pruning, and the plan returned if stopped).
      std::vector<Step> steps = path_to(top.set, e);
      ObjectSet s(n_);
      std::memcpy(s.data(), nodes_.record(top.set), sizeof(std::uint64_t) * s.words());
      if (exact::greedy_complete(p_, s, e, steps)) {
        const double c = plan_cost(p_, steps);
        if (c < ub) {
          ub = c;
          incumbent = std::move(steps);
        }
      }
    }
    std::memcpy(key.data(), nodes_.record(top.set), sizeof(std::uint64_t) * W_);
    std::memcpy(cur.data(), key.data(), sizeof(std::uint64_t) * cur.words());
    const int depth = cur.count();
    moves.clear();
    p_.available(cur, moves);
    if (cfg_.free_removal) {
      // Free-removal rule: the first free move is the only successor.
      for (const auto& m : moves)
        if (exact::is_free_removal(bounds_, m, e)) {
          const Move keep = m;
          moves.assign(1, keep);
          break;
        }
    }
    for (const auto& m : moves) {
      const double g2 = top.g + p_.travel(e, m.enter) + m.cost;
      if (g2 >= ub) continue;
      if (depth + 1 == n_) {  // a complete plan, better than the incumbent
        incumbent = path_to(top.set, e);
        incumbent.push_back(Step{m.object, m.option, m.enter, m.leave, p_.travel(e, m.enter) + m.cost});
        ub = plan_cost(p_, incumbent);
        continue;
      }
      std::memcpy(key2.data(), key.data(), sizeof(std::uint64_t) * W_);
      exact::set_bit(key2.data(), m.object);
      const int e2 = m.leave;
      const double f2 = g2 + bounds_.lower_bound(key2.data(), e2);
      if (f2 >= ub) continue;
      const std::int64_t found = nodes_.find(key2.data());
      std::uint32_t id;
      if (found >= 0) {
        id = static_cast<std::uint32_t>(found);
        if (g_of(id, e2) <= g2) continue;
        if (cfg_.dominance && dominated(id, e2, g2)) continue;
      } else {
        bool ins = false;
        id = nodes_.insert(key2.data(), &ins);
        std::uint64_t* np = nodes_.payload(id);
        for (int x = 0; x < E_; ++x) np[3 * x] = std::bit_cast<std::uint64_t>(kInf);
      }
      std::uint64_t* np = nodes_.payload(id);
      if (std::bit_cast<double>(np[3 * e2]) == kInf) ++stored;
      np[3 * e2] = std::bit_cast<std::uint64_t>(g2);
      np[3 * e2 + 1] = kHasParent | (static_cast<std::uint64_t>(e) << 32) | top.set;  // open again
      np[3 * e2 + 2] = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(m.option)) << 32) |
                       static_cast<std::uint32_t>(m.object);
      heap_.push_back(Entry{f2, g2, id, static_cast<std::uint32_t>(e2)});
      std::push_heap(heap_.begin(), heap_.end(), worse);
    }
  }
  peak = std::max(peak, bytes());
  r.stored = stored;
  r.peak_bytes = peak;
  r.stop_reason = stop;
  if (stop.empty()) {
    // Every state with f < ub was expanded (or pruned soundly): ub is optimal.
    r.steps = std::move(incumbent);
    r.cost = ub;
    r.lower_bound = ub;
    r.status = Status::optimal;
    return r;
  }
  // Stopped: the least f on the open list is a proven lower bound. Try to
  // improve the incumbent by completing the most promising open state greedily.
  lb = ub;
  const Entry* best = nullptr;
  for (const auto& en : heap_) {
    lb = std::min(lb, en.f);
    if (std::bit_cast<double>(nodes_.payload(en.set)[3 * en.exit]) == en.g && (!best || worse(*best, en))) best = &en;
  }
  if (best) {
    std::vector<Step> steps = path_to(best->set, static_cast<int>(best->exit));
    ObjectSet s(n_);
    std::memcpy(s.data(), nodes_.record(best->set), sizeof(std::uint64_t) * s.words());
    if (exact::greedy_complete(p_, s, static_cast<int>(best->exit), steps)) {
      const double c = plan_cost(p_, steps);
      if (c < ub) {
        ub = c;
        incumbent = std::move(steps);
      }
    }
  }
  r.steps = std::move(incumbent);
  r.cost = ub;
  r.lower_bound = std::min(lb, ub);
  r.status = r.lower_bound >= r.cost ? Status::optimal : Status::feasible;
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

Result run_astar(const Problem& p, const ParamValues& params, const RunOptions& opt) {
  Config cfg;
  auto flag = [&](const char* k, bool def) {
    auto it = params.find(k);
    return it == params.end() ? def : it->second != 0.0;
  };
  cfg.exit_bound = flag("bound", true);
  cfg.free_removal = flag("free_removal", true);
  cfg.dominance = flag("dominance", true);
  cfg.clustering = flag("clustering", true);
  if (p.num_exits() > 0xffff) throw InputError("astar: at most 65535 exits are supported");

  std::uint64_t probe_expanded = 0;
  exact::Budget total(opt.limits);  // wall clock from the start, probe included
  if (cfg.clustering && p.num_objects() > 1 && position_irrelevant(p)) {
    // Finding the components can cost far more than an easy search (for a
    // scene, interactions() checks groups through the oracle), so a flat
    // search with a budget of n expansions goes first; most easy instances
    // close within it (the free-removal rule collapses them).
    {
      Limits probe = opt.limits;
      probe.max_expansions = std::min<std::uint64_t>(opt.limits.max_expansions, static_cast<std::uint64_t>(p.num_objects()));
      Search s(p, cfg, probe);
      Result r0 = s.run();
      if (r0.status == Status::optimal || r0.status == Status::infeasible || probe.max_expansions == opt.limits.max_expansions)
        return r0;
      probe_expanded = r0.expanded;
    }
    const auto comps = components(p);
    if (comps.size() > 1) {
      // Clustering (paper Section 5.1): with the robot position irrelevant,
      // the optimum is the sum of the components' optima.
      Result r;
      r.status = Status::optimal;
      r.cost = 0.0;
      r.lower_bound = 0.0;
      r.expanded = probe_expanded;
      for (const auto& comp : comps) {
        SubProblem sp(p, comp);
        Limits lim = opt.limits;
        if (lim.time_limit_s != kInf) lim.time_limit_s = std::max(0.0, lim.time_limit_s - total.elapsed());
        lim.max_expansions = opt.limits.max_expansions - std::min(opt.limits.max_expansions, r.expanded);
        Search s(sp, cfg, lim);
        Result c = s.run();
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
  }
  Limits lim = opt.limits;
  lim.max_expansions -= std::min(lim.max_expansions, probe_expanded);
  if (lim.time_limit_s != kInf) lim.time_limit_s = std::max(0.0, lim.time_limit_s - total.elapsed());
  Search s(p, cfg, lim);
  Result r = s.run();
  r.expanded += probe_expanded;
  return r;
}

}  // namespace

SolverInfo astar_solver() {
  return SolverInfo{
      .name = "astar",
      .exact = true,
      .summary =
          "exact best-first search over (removed set, exit) with an admissible exit-visiting bound, "
          "reachability, clustering, dominance pruning and the free-removal rule",
      .params = {
          {"bound", true, 1, 0, 1, "0: sum of cheapest options; 1: also the exit-visiting bound (|E| <= 5)"},
          {"free_removal", true, 1, 0, 1, "1: apply the free-removal rule (docs/solvers.md)"},
          {"dominance", true, 1, 0, 1, "1: prune (S,e) dominated by (S,e') with g' + travel*(e',e) <= g"},
          {"clustering", true, 1, 0, 1, "1: solve independent object groups apart when position is irrelevant"},
      },
      .run = run_astar,
  };
}

}  // namespace crp
