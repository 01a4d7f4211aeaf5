// A measuring tool for astar's root bound (docs/solvers.md, "Bounds";
// docs/performance.md, "The root bound against LM-cut"): the LM-cut value
// (Helmert & Domshlak, ICAPS 2009) of the *whole* planning task that
// `crp export pddl` writes (instances/model/src/pddl.cpp; docs/formats.md,
// "PDDL export"), computed at the initial state, so that the root bound can
// be compared with the standard admissible planning heuristic without Fast
// Downward. It is written from the paper's description and shares nothing
// with the solvers' own requirement landmarks (sequencing/src/landmarks.cpp
// works on a different, requirement-only task): an independent measurement.
//
// The delete relaxation of the task (paper Section 2's model, Eq. (2) step
// costs, unscaled): facts at(x) per exit and removed(k) per object; at(start)
// holds initially; the goal is every removed(k). Actions: move(x, y), x != y,
// cost travel*(x, y), pre at(x), add at(y); remove-k-o per object k and option
// o, cost c_o, pre at(enter_o) and removed(r) for r in requires_o, add
// at(leave_o) and removed(k). The PDDL's present(k) is only ever deleted, so
// it is true throughout the relaxation and is left out. A zero-cost goal
// action (pre: the goal facts, add: a fact G) makes the goal one fact.
#include <crp/bench.hpp>
#include <crp/error.hpp>
#include <crp/format.hpp>
#include <crp/model.hpp>
#include <crp/problem.hpp>
#include <crp/solver.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <ostream>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace crp::bench {
namespace {

// The delete-relaxed STRIPS task. Fact ids: at(x) = x, removed(k) = E + k,
// G = E + n.
struct Task {
  int facts = 0;
  int init = 0;  // at(start), the only initial fact
  int goal = 0;  // G
  std::vector<std::vector<int>> pre, add;
  std::vector<double> cost;
  std::vector<std::vector<int>> pre_of;  // fact -> actions needing it
  std::vector<std::vector<int>> add_of;  // fact -> actions adding it
};

void add_action(Task& t, std::vector<int> pre, std::vector<int> add, double cost) {
  const int a = static_cast<int>(t.cost.size());
  std::sort(pre.begin(), pre.end());
  pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
  for (int f : pre) t.pre_of[f].push_back(a);
  for (int f : add) t.add_of[f].push_back(a);
  t.pre.push_back(std::move(pre));
  t.add.push_back(std::move(add));
  t.cost.push_back(cost);
}

Task relaxed_task(const Instance& inst) {
  const int ne = static_cast<int>(inst.exits.size());
  const int n = static_cast<int>(inst.objects.size());
  const auto tr = travel_closure(inst.exit_travel);
  Task t;
  t.facts = ne + n + 1;
  t.init = inst.start;
  t.goal = ne + n;
  t.pre_of.resize(t.facts);
  t.add_of.resize(t.facts);
  for (int x = 0; x < ne; ++x)
    for (int y = 0; y < ne; ++y)
      if (x != y) add_action(t, {x}, {y}, tr[x][y]);
  for (int k = 0; k < n; ++k)
    for (const Option& o : inst.objects[k].options) {
      std::vector<int> pre{o.enter};
      for (int r : o.requires_) pre.push_back(ne + r);
      std::vector<int> add{ne + k};
      if (o.leave != o.enter) add.push_back(o.leave);  // as the PDDL export writes it
      add_action(t, std::move(pre), std::move(add), o.cost);
    }
  std::vector<int> goal_pre;
  for (int k = 0; k < n; ++k) goal_pre.push_back(ne + k);
  add_action(t, std::move(goal_pre), {t.goal}, 0.0);
  return t;
}

// h^max of every fact and action under `cost`, and the precondition-choice
// function: pcf[a] is a precondition of a with maximal h^max (the one the
// generalised Dijkstra settles last), the initial fact for an action without
// preconditions, -1 for an action that is never reached.
struct Hmax {
  std::vector<double> fact, act;
  std::vector<int> pcf;
};

void compute_hmax(const Task& t, const std::vector<double>& cost, Hmax& h) {
  const std::size_t na = cost.size();
  h.fact.assign(t.facts, kInf);
  h.act.assign(na, kInf);
  h.pcf.assign(na, -1);
  std::vector<std::size_t> missing(na);
  std::vector<char> done(t.facts, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  auto reach = [&](int a, double v, int chosen) {
    h.act[a] = v;
    h.pcf[a] = chosen;
    for (int e : t.add[a])
      if (v + cost[a] < h.fact[e]) {
        h.fact[e] = v + cost[a];
        pq.push({h.fact[e], e});
      }
  };
  h.fact[t.init] = 0.0;
  pq.push({0.0, t.init});
  for (std::size_t a = 0; a < na; ++a) {
    missing[a] = t.pre[a].size();
    if (missing[a] == 0) reach(static_cast<int>(a), 0.0, t.init);
  }
  while (!pq.empty()) {
    const auto [v, f] = pq.top();
    pq.pop();
    if (done[f] || v > h.fact[f]) continue;
    done[f] = 1;
    for (int a : t.pre_of[f])
      if (--missing[a] == 0) reach(a, v, f);
  }
}

// One cut of the justification graph (edges pcf(a) -> each effect of a,
// weight cost(a)): the goal zone is every fact from which G is reached by
// zero-cost edges; the cut is every reached action whose pcf is reachable
// from the initial fact without entering the zone and which adds a zone fact.
std::vector<int> find_cut(const Task& t, const std::vector<double>& cost, const Hmax& h) {
  std::vector<char> zone(t.facts, 0);
  std::vector<int> stack{t.goal};
  zone[t.goal] = 1;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int a : t.add_of[f]) {
      const int p = h.pcf[a];
      if (p < 0 || cost[a] != 0.0 || zone[p]) continue;
      zone[p] = 1;
      stack.push_back(p);
    }
  }
  std::vector<std::vector<int>> by_pcf(t.facts);
  for (std::size_t a = 0; a < cost.size(); ++a)
    if (h.pcf[a] >= 0) by_pcf[h.pcf[a]].push_back(static_cast<int>(a));
  std::vector<char> seen(t.facts, 0), in_cut(cost.size(), 0);
  std::vector<int> cut;
  seen[t.init] = 1;
  stack.assign(1, t.init);
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int a : by_pcf[f])
      for (int e : t.add[a]) {
        if (zone[e]) {
          if (!in_cut[a]) in_cut[a] = 1, cut.push_back(a);
        } else if (!seen[e]) {
          seen[e] = 1;
          stack.push_back(e);
        }
      }
  }
  return cut;
}

std::string cell(double x) { return std::isinf(x) ? "inf" : fmt::fixed(x, 2); }

}  // namespace

LmcutValue lmcut_initial(const Instance& inst) {
  const Task t = relaxed_task(inst);
  std::vector<double> cost = t.cost;
  Hmax h;
  LmcutValue out;
  compute_hmax(t, cost, h);
  out.hmax = h.fact[t.goal];
  if (std::isinf(out.hmax)) {  // the relaxation has no plan, so neither has the task
    out.h = kInf;
    return out;
  }
  // Each round zeroes at least the cheapest cut action (c - c == 0 exactly),
  // so there are at most as many rounds as actions.
  while (h.fact[t.goal] > 0.0) {
    const std::vector<int> cut = find_cut(t, cost, h);
    if (cut.empty() || out.cuts > static_cast<int>(cost.size()))
      throw std::logic_error("lmcut: no cut, or more rounds than actions, although h^max(goal) > 0");
    double m = kInf;
    for (int a : cut) m = std::min(m, cost[a]);
    if (!(m > 0.0)) throw std::logic_error("lmcut: a cut with a zero-cost action");
    for (int a : cut) cost[a] -= m;
    out.h += m;
    ++out.cuts;
    compute_hmax(t, cost, h);
  }
  return out;
}

LmcutRow lmcut_row(const Instance& inst, const std::string& name, double time_limit) {
  LmcutRow row;
  row.name = name;
  row.objects = static_cast<int>(inst.objects.size());
  const LmcutValue v = lmcut_initial(inst);
  row.lmcut = v.h;
  const AbstractProblem prob(inst);
  const SolverChoice astar = parse_solver_spec("astar");
  // Nothing expanded: the lower bound is min(greedy plan, h(root)), the
  // root bound of docs/solvers.md "Bounds" (with no expansion allowed, the
  // flat search that runs before clustering answers).
  RunOptions root;
  root.limits.max_expansions = 0;
  row.root_bound = solve(prob, astar, root).lower_bound;
  // `crp solve --max-states 2`: the root is expanded, one successor stored,
  // the state limit stops the search, and the lower bound is the least f
  // among the root's successors (docs/solvers.md, "astar").
  RunOptions step;
  step.limits.max_states = 2;
  row.after_root = solve(prob, astar, step).lower_bound;
  RunOptions full;
  full.limits.time_limit_s = time_limit;
  const Result r = solve(prob, astar, full);
  row.proved = r.status == Status::optimal || r.status == Status::infeasible;
  row.optimum = r.status == Status::optimal ? r.cost : kInf;
  return row;
}

namespace {
bool at_least(double bound, double lmcut) {
  if (std::isinf(lmcut)) return std::isinf(bound);
  return bound >= lmcut - 1e-9 * std::max(1.0, std::fabs(lmcut));
}
}  // namespace

bool root_at_least_lmcut(const LmcutRow& r) { return at_least(r.root_bound, r.lmcut); }

std::string lmcut_table(const std::vector<LmcutRow>& rows) {
  std::ostringstream md;
  md << "| instance | objects | LM-cut h(init) | astar h(root) | h(root) / LM-cut | astar lb, --max-states 2 | "
        "optimum (astar) |\n"
     << "|---|---|---|---|---|---|---|\n";
  int ok = 0, ok_after = 0;
  double worst = kInf;
  std::string worst_name;
  for (const auto& r : rows) {
    const double ratio = r.lmcut > 0.0 && !std::isinf(r.lmcut) ? r.root_bound / r.lmcut : NAN;
    md << "| " << r.name << " | " << r.objects << " | " << cell(r.lmcut) << " | " << cell(r.root_bound) << " | "
       << fmt::fixed(ratio, 3) << " | " << cell(r.after_root) << " | "
       << (!r.proved ? std::string("not proved") : std::isinf(r.optimum) ? std::string("infeasible")
                                                                         : cell(r.optimum))
       << " |\n";
    ok += root_at_least_lmcut(r);
    ok_after += at_least(r.after_root, r.lmcut);
    if (!std::isnan(ratio) && ratio < worst) worst = ratio, worst_name = r.name;
  }
  md << "\nh(root) >= LM-cut on " << ok << " of " << rows.size() << " instances";
  if (!worst_name.empty()) md << "; worst h(root) / LM-cut " << fmt::fixed(worst, 3) << " (" << worst_name << ")";
  md << "; lb at --max-states 2 >= LM-cut on " << ok_after << " of " << rows.size() << "\n";
  return md.str();
}

std::string run_lmcut(const std::vector<std::string>& files, double time_limit, std::ostream& log) {
  if (!(time_limit > 0.0)) throw UsageError("bench lmcut: --time-limit must be positive");
  std::vector<LmcutRow> rows;
  for (const auto& f : files) {
    std::string name = f.substr(f.find_last_of('/') + 1);
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) name.resize(name.size() - 5);
    rows.push_back(lmcut_row(read_instance(f), name, time_limit));
    const LmcutRow& r = rows.back();
    log << "  " << name << " objects=" << r.objects << " lmcut=" << fmt::shortest(r.lmcut)
        << " root=" << fmt::shortest(r.root_bound) << " after-root=" << fmt::shortest(r.after_root)
        << " optimum=" << (r.proved ? fmt::shortest(r.optimum) : std::string("not-proved")) << "\n";
  }
  return lmcut_table(rows);
}

}  // namespace crp::bench
