// `voronoi`: the multi-exit method of paper Section 5.4 (Fig. 9). The oracle
// assigns each object to the region of one exit (Problem::exit_regions(); the
// scene oracle uses geodesic distances, docs/heuristics.md#voronoi). The
// robot clears the regions one after another, each through its own exit with
// an inner single-exit method, travelling between exits along the outside of
// the boundary; every order of the regions is tried and the cheapest kept.
// Objects that cannot be removed inside their region when it is their turn
// (entangled with objects of a region not yet cleared, or with no option
// through their own exit) are left for a final pass in which the inner
// method works with every exit; their number is reported (`deferred`).
// The inner method runs through the registry on a restricted view of the
// oracle, so any registered solver can serve (greedy, lookahead, astar).
#include "configs.hpp"
#include "rollout.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace crp {
namespace {

// The oracle seen by the inner method: a subset `objs` of the objects, with
// `base` already removed, and the moves that enter and leave through `exit`
// only (exit < 0: every exit, as in the final pass).
class RegionView final : public Problem {
 public:
  RegionView(const Problem& p, const ObjectSet& base, std::vector<int> objs, int exit)
      : p_(p), base_(base), objs_(std::move(objs)), exit_(exit), local_(p.num_objects(), -1) {
    for (int i = 0; i < static_cast<int>(objs_.size()); ++i) local_[objs_[i]] = i;
    bounds_.resize(objs_.size());
    for (int i = 0; i < static_cast<int>(objs_.size()); ++i)
      for (const OptionBound& b : p_.bounds(objs_[i]))
        if (keeps(b.enter, b.leave)) bounds_[i].push_back({mapped(b.enter), mapped(b.leave), b.cost});
  }
  int num_objects() const override { return static_cast<int>(objs_.size()); }
  int num_exits() const override { return exit_ < 0 ? p_.num_exits() : 1; }
  int start() const override { return exit_ < 0 ? start_ : 0; }
  double travel(int from, int to) const override { return exit_ < 0 ? p_.travel(from, to) : 0.0; }
  void available(const ObjectSet& removed, std::vector<Move>& out) const override {
    ObjectSet global = base_;
    for (int i = 0; i < num_objects(); ++i)
      if (removed.has(i)) global.add(objs_[i]);
    scratch_.clear();
    p_.available(global, scratch_);
    for (const Move& m : scratch_)
      if (local_[m.object] >= 0 && !removed.has(local_[m.object]) && keeps(m.enter, m.leave))
        out.push_back({local_[m.object], m.option, mapped(m.enter), mapped(m.leave), m.cost});
  }
  const std::vector<OptionBound>& bounds(int object) const override { return bounds_[object]; }
  // Requirements on objects of `base` (gone) or outside the view are dropped.
  std::vector<RequirementBound> requirement_bounds(int object) const override {
    std::vector<RequirementBound> out;
    for (const RequirementBound& rb : p_.requirement_bounds(objs_[object])) {
      if (!keeps(rb.enter, rb.leave)) continue;
      RequirementBound m{mapped(rb.enter), mapped(rb.leave), rb.cost, {}};
      for (int r : rb.requires_)
        if (local_[r] >= 0) m.requires_.push_back(local_[r]);
      std::sort(m.requires_.begin(), m.requires_.end());
      out.push_back(std::move(m));
    }
    return out;
  }
  std::vector<std::vector<int>> interactions() const override {
    std::vector<std::vector<int>> all = p_.interactions(), out(objs_.size());
    for (int i = 0; i < num_objects(); ++i)
      for (int j : all[objs_[i]])
        if (local_[j] >= 0) out[i].push_back(local_[j]);
    return out;
  }
  std::string object_name(int k) const override { return p_.object_name(objs_[k]); }
  std::string exit_name(int e) const override { return p_.exit_name(exit_ < 0 ? e : exit_); }

  void set_start(int e) { start_ = e; }
  int global_object(int k) const { return objs_[k]; }
  int global_exit(int e) const { return exit_ < 0 ? e : exit_; }

 private:
  bool keeps(int enter, int leave) const { return exit_ < 0 || (enter == exit_ && leave == exit_); }
  int mapped(int e) const { return exit_ < 0 ? e : 0; }

  const Problem& p_;
  ObjectSet base_;
  std::vector<int> objs_;
  int exit_;
  int start_ = 0;
  std::vector<int> local_;
  std::vector<std::vector<OptionBound>> bounds_;
  mutable std::vector<Move> scratch_;  // reused buffer; the view serves one solver at a time
};

// The objects of `region` that can ever be removed through `exit` alone, in
// the state `removed` (by monotonicity, a closure: remove whatever is
// available through that exit until nothing changes; paper Proposition 1).
std::vector<int> removable_in_region(const Problem& p, ObjectSet removed, const std::vector<int>& region,
                                     int exit) {
  std::vector<char> in(p.num_objects(), 0), got(p.num_objects(), 0);
  for (int k : region) in[k] = 1;
  std::vector<Move> moves;
  for (bool grew = true; grew;) {
    grew = false;
    moves.clear();
    p.available(removed, moves);
    for (const Move& m : moves)
      if (in[m.object] && !got[m.object] && m.enter == exit && m.leave == exit) {
        got[m.object] = 1;
        removed.add(m.object);
        grew = true;
      }
  }
  std::vector<int> out;
  for (int k : region)
    if (got[k]) out.push_back(k);
  return out;
}

struct Tour {
  double cost = kInf;
  std::vector<Step> steps;
  int deferred = 0;
  bool complete = false;
};

// The caller's limits shared by every inner solve (one budget over the whole
// run, docs/solvers.md "Limits"): expansions and time are spent across the
// inner runs; states and bytes cap each inner run's peak. The first limit an
// inner run reports stops the search.
struct Shared {
  explicit Shared(const Limits& l) : lim(l), clock(l) {}
  Limits lim;
  kit::Budget clock;  // only its clock: the run's elapsed time and completion allowance
  std::uint64_t expanded = 0, stored = 0, peak_bytes = 0;
  std::string stop_reason;

  RunOptions for_inner(RunOptions opt) const {
    opt.limits = lim;
    if (lim.max_expansions != UINT64_MAX) opt.limits.max_expansions = lim.max_expansions - expanded;
    return opt;
  }
  void account(const Result& r) {
    expanded += r.expanded;
    stored = std::max(stored, r.stored);
    peak_bytes = std::max(peak_bytes, r.peak_bytes);
    // A run that proved its optimum as the limit was reached did not stop short.
    if (stop_reason.empty() && r.status != Status::optimal) stop_reason = r.stop_reason;
  }
};

// Runs the inner solver on a view and appends its steps (global indices,
// travel from `at` included in the first step). False when it found no plan.
bool run_inner(const RegionView& view, const SolverChoice& inner, const RunOptions& opt, const Problem& p,
               Shared& sh, int& at, Tour& t) {
  if (view.num_objects() == 0) return true;
  const Result r = solve(view, inner, sh.for_inner(opt));
  sh.account(r);
  if (r.status != Status::optimal && r.status != Status::feasible) return false;
  for (const Step& s : r.steps) {
    const int enter = view.global_exit(s.enter), leave = view.global_exit(s.leave);
    const double inner_travel = view.num_exits() == 1 ? 0.0 : view.travel(at, s.enter);
    const double c = s.cost - inner_travel + p.travel(at, enter);
    t.steps.push_back({view.global_object(s.object), s.option, enter, leave, c});
    t.cost += c;
    at = leave;
  }
  return true;
}

// One order of the regions: each region's removable objects through its own
// exit, then everything left with every exit.
Tour tour_for_order(const Problem& p, const std::vector<std::vector<int>>& region, const std::vector<int>& order,
                    const SolverChoice& inner, const RunOptions& opt, Shared& sh) {
  Tour t;
  t.cost = 0.0;
  ObjectSet removed(p.num_objects());
  int at = p.start();
  for (int e : order) {
    std::vector<int> objs = removable_in_region(p, removed, region[e], e);
    if (objs.empty()) continue;
    RegionView view(p, removed, objs, e);
    if (!run_inner(view, inner, opt, p, sh, at, t)) return t;
    for (int k : objs) removed.add(k);
  }
  std::vector<int> rest;
  for (int k = 0; k < p.num_objects(); ++k)
    if (!removed.has(k)) rest.push_back(k);
  t.deferred = static_cast<int>(rest.size());
  if (!rest.empty()) {
    RegionView view(p, removed, rest, -1);
    view.set_start(at);
    if (!run_inner(view, inner, opt, p, sh, at, t)) return t;
  }
  t.complete = true;
  return t;
}

Result run_voronoi(const Problem& p, const kit::VoronoiConfig& cfg, const RunOptions& opt) {
  const std::vector<int> owner = p.exit_regions();
  if (static_cast<int>(owner.size()) != p.num_objects())
    throw UsageError("voronoi needs exit regions from the oracle (a crp-scene); an abstract instance has none");
  const SolverChoice inner = parse_solver_spec(kit::voronoi_inner_names().at(static_cast<std::size_t>(cfg.inner)));
  std::vector<std::vector<int>> region(p.num_exits());
  for (int k = 0; k < p.num_objects(); ++k) region[owner[k]].push_back(k);

  Shared sh(opt.limits);
  std::vector<int> order(p.num_exits());
  std::iota(order.begin(), order.end(), 0);
  Tour best;
  bool any_infeasible = false;
  do {
    Tour t = tour_for_order(p, region, order, inner, opt, sh);
    if (t.complete && t.cost < best.cost) best = std::move(t);
    if (!t.complete && sh.stop_reason.empty()) any_infeasible = true;
  } while (sh.stop_reason.empty() && std::next_permutation(order.begin(), order.end()));

  Result r;
  r.expanded = sh.expanded;
  r.stored = std::max<std::uint64_t>(1, sh.stored);
  r.peak_bytes = sh.peak_bytes;
  r.stop_reason = sh.stop_reason;
  r.lower_bound = 0.0;
  if (best.complete) {
    r.status = Status::feasible;
    r.cost = best.cost;
    r.steps = std::move(best.steps);
    r.deferred = best.deferred;
  } else if (!sh.stop_reason.empty()) {
    // Stopped by a limit before any tour was complete: the greedy rollout
    // from the start, outside the budget but within the completion
    // allowance (docs/solvers.md, "Limits and what they return"); a dead
    // end proves that no plan exists (Proposition 1).
    std::vector<Step> steps;
    const kit::RolloutEnd end = kit::greedy_rollout(p, ObjectSet(p.num_objects()), p.start(), steps, nullptr, &sh.clock);
    if (end == kit::RolloutEnd::complete) {
      r.status = Status::feasible;
      r.cost = kit::steps_cost(steps);
      r.steps = std::move(steps);
    } else {
      r.status = end == kit::RolloutEnd::dead_end ? Status::infeasible : Status::unknown;
    }
  } else {
    // Without a limit, an inner method that finds no plan for the final
    // all-exit pass proves the instance infeasible (Proposition 1).
    r.status = any_infeasible ? Status::infeasible : Status::unknown;
  }
  return r;
}

}  // namespace

SolverInfo voronoi_solver() {
  SolverInfo info = kit::make_solver<kit::VoronoiConfig>(
      "voronoi", false,
      "multi-exit Voronoi method (paper Sec. 5.4): clear each exit's region through that exit with an inner "
      "method, regions in the cheapest order; entangled objects in a final all-exit pass (scenes only)",
      kit::voronoi_params(), run_voronoi);
  info.scenes_only = true;
  return info;
}

}  // namespace crp
