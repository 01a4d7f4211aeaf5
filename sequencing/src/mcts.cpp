// `mcts`: Monte Carlo Tree Search over removal steps, the paper's Section 5.2
// "Monte Carlo version of the multi-step best-first search" (UCT after
// Kocsis & Szepesvari, paper ref. [14]). One tree is grown from the start
// state for `iterations` iterations; each iteration selects a path by UCT on
// normalised plan costs (with progressive widening), expands one leaf, and completes the plan with an
// epsilon-greedy rollout (least-excess policy, see heuristic_common.hpp). The
// answer is the cheapest complete plan seen. Two deterministic plans seed it
// (plain greedy and least-excess), so mcts is never worse than `greedy`.
// Deterministic: the only randomness is a std::mt19937_64 seeded with the
// `seed` parameter, or with RunOptions::seed when that parameter is 0.
#include "heuristic_common.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace crp {
namespace {

struct Node {
  int first_child = -1;  // children are contiguous: [first_child, first_child + num_children)
  int num_children = 0;
  int done_children = 0;
  int object = -1, option = 0, enter = 0, leave = 0;
  double step = 0.0;      // cost of the move into this node
  std::uint64_t visits = 0;
  double sum = 0.0;       // sum of the complete-plan costs backed up through this node
  bool expanded = false;
  bool done = false;      // the whole subtree is enumerated in the tree
};

Result run_mcts(const Problem& p, const ParamValues& pv, const RunOptions& opt) {
  Result r;
  const auto bounds = heur::object_bounds(p);
  r.lower_bound = bounds.total;
  if (!bounds.all_removable) {
    heur::set_infeasible(r);
    return r;
  }
  const int n = p.num_objects();
  const auto iterations = static_cast<std::uint64_t>(heur::param(pv, "iterations", 1000));
  const double c_explore = heur::param(pv, "c", 1.0);
  const double epsilon = heur::param(pv, "epsilon", 0.1);
  const auto seed_param = static_cast<std::uint64_t>(heur::param(pv, "seed", 0));
  const std::uint64_t seed = seed_param != 0 ? seed_param : opt.seed;
  std::mt19937_64 rng(seed);
  auto coin = [&] { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); };

  heur::Budget budget(opt.limits);
  std::vector<Node> nodes(1);
  std::vector<Move> scratch;
  std::vector<heur::Candidate> cand;
  std::vector<Step> best_steps, steps;
  std::vector<int> path;
  double best = kInf, cmin = kInf, cmax = -kInf;
  bool tree_full = false;
  std::uint64_t peak_bytes = 0;

  auto stopped = [&](const std::string& reason) {
    r.expanded = budget.expanded();
    r.stored = nodes.size();
    r.peak_bytes = peak_bytes;
    if (best < kInf) {
      heur::set_plan(r, best_steps);
      r.stop_reason = reason;
    } else {
      heur::set_unknown(r, reason);
    }
    return r;
  };
  auto dead_end = [&] {
    r.expanded = budget.expanded();
    r.stored = nodes.size();
    r.peak_bytes = peak_bytes;
    heur::set_infeasible(r);
    return r;
  };

  // Two deterministic complete plans seed the incumbent: plain greedy (so
  // mcts is never worse than `greedy`) and the least-excess policy.
  for (int policy = 0; policy < 2; ++policy) {
    ObjectSet set(n);
    int exit = p.start();
    steps.clear();
    double g = 0.0;
    for (int removed = 0; removed < n; ++removed) {
      if (!budget.spend()) return stopped(budget.reason());
      heur::candidates(p, set, exit, scratch, cand);
      if (cand.empty()) return dead_end();
      const auto& c = cand[policy == 0 ? 0 : heur::least_excess(cand, bounds)];
      steps.push_back(heur::to_step(c));
      set.add(c.move.object);
      exit = c.move.leave;
      g += c.step;
    }
    if (g < best) {
      best = g;
      best_steps = steps;
    }
    cmin = std::min(cmin, g);
    cmax = std::max(cmax, g);
  }

  for (std::uint64_t it = 0; it < iterations && !nodes[0].done; ++it) {
    ObjectSet set(n);
    int exit = p.start();
    double g = 0.0;
    int removed = 0;
    steps.clear();
    path.assign(1, 0);
    int cur = 0;
    auto descend = [&](int child) {
      const Node& c = nodes[child];
      steps.push_back(Step{c.object, c.option, c.enter, c.leave, c.step});
      set.add(c.object);
      exit = c.leave;
      g += c.step;
      ++removed;
      path.push_back(child);
      cur = child;
    };
    // Selection and expansion.
    while (removed < n) {
      if (!nodes[cur].expanded) {
        if (tree_full) break;
        if (!budget.spend()) return stopped(budget.reason());
        heur::candidates(p, set, exit, scratch, cand);
        if (cand.empty()) return dead_end();  // no plan exists (Prop. 1)
        heur::sort_by_excess(cand, bounds);
        const std::uint64_t bytes = (nodes.size() + cand.size()) * sizeof(Node);
        if (nodes.size() + cand.size() > opt.limits.max_states || bytes > opt.limits.max_bytes) {
          tree_full = true;  // keep iterating, with rollouts from the current leaves
          break;
        }
        peak_bytes = std::max(peak_bytes, bytes);
        const int first = static_cast<int>(nodes.size());
        for (const auto& c : cand) {
          Node ch;
          ch.object = c.move.object;
          ch.option = c.move.option;
          ch.enter = c.move.enter;
          ch.leave = c.move.leave;
          ch.step = c.step;
          nodes.push_back(ch);
        }
        nodes[cur].first_child = first;
        nodes[cur].num_children = static_cast<int>(cand.size());
        nodes[cur].expanded = true;
        descend(first);  // children are in greedy order; the first is unvisited
        break;
      }
      // UCT over the children whose subtrees are not yet enumerated.
      const Node& nd = nodes[cur];
      int pick = -1;
      double pick_score = -kInf;
      const double log_n = std::log(static_cast<double>(std::max<std::uint64_t>(nd.visits, 1)));
      const double range = cmax - cmin;
      // Progressive widening: a node visited N times offers only its first
      // 1 + floor(sqrt(N)) children (least-excess order), more if those are done.
      const int allowed = 1 + static_cast<int>(std::sqrt(static_cast<double>(nd.visits)));
      for (int j = nd.first_child; j < nd.first_child + nd.num_children; ++j) {
        if (j - nd.first_child >= allowed && pick >= 0) break;
        const Node& ch = nodes[j];
        if (ch.done) continue;
        if (ch.visits == 0) {
          pick = j;
          break;
        }
        const double mean = ch.sum / static_cast<double>(ch.visits);
        const double x = range > 0 ? (mean - cmin) / range : 0.0;  // 0 best .. 1 worst
        const double score =
            (1.0 - x) + c_explore * std::sqrt(log_n / static_cast<double>(ch.visits));
        if (score > pick_score) {
          pick_score = score;
          pick = j;
        }
      }
      if (pick < 0) break;  // unreachable: a node whose children are all done is done
      descend(pick);
    }
    // Rollout: epsilon-greedy completion under the remaining-bound policy.
    const bool leaf_terminal = removed == n;
    while (removed < n) {
      if (!budget.spend()) return stopped(budget.reason());
      heur::candidates(p, set, exit, scratch, cand);
      if (cand.empty()) return dead_end();
      const std::size_t k = coin() < epsilon ? static_cast<std::size_t>(rng() % cand.size())
                                             : heur::least_excess(cand, bounds);
      const auto& c = cand[k];
      steps.push_back(heur::to_step(c));
      set.add(c.move.object);
      exit = c.move.leave;
      g += c.step;
      ++removed;
    }
    // Backup.
    const double total = g;
    if (total < best) {
      best = total;
      best_steps = steps;
    }
    cmin = std::min(cmin, total);
    cmax = std::max(cmax, total);
    for (int v : path) {
      nodes[v].visits += 1;
      nodes[v].sum += total;
    }
    if (leaf_terminal) {
      // Mark the enumerated leaf done and propagate upwards.
      for (std::size_t i = path.size(); i-- > 0;) {
        Node& nd = nodes[path[i]];
        if (i + 1 == path.size()) nd.done = true;
        else if (nd.expanded && ++nd.done_children == nd.num_children) nd.done = true;
        if (!nd.done) break;
      }
    }
  }
  r.expanded = budget.expanded();
  r.stored = nodes.size();
  r.peak_bytes = peak_bytes;
  if (best < kInf) heur::set_plan(r, best_steps);
  else heur::set_unknown(r, "iteration-limit");
  return r;
}

}  // namespace

SolverInfo mcts_solver() {
  return SolverInfo{
      .name = "mcts",
      .exact = false,
      .summary =
          "Monte Carlo tree search (UCT, paper Sec. 5.2) with epsilon-greedy rollouts; returns the "
          "cheapest complete plan seen",
      .params = {
          {"iterations", true, 1000, 1, 1e9, "UCT iterations (one rollout each)"},
          {"c", false, 1.0, 0.0, 100.0, "exploration constant, applied to costs normalised to [0,1]"},
          {"seed", true, 0, 0, 9007199254740991.0,
           "PRNG seed for std::mt19937_64; 0 = use the run's --seed"},
          {"epsilon", false, 0.1, 0.0, 1.0, "rollout: chance of a uniformly random move instead of the least-excess one"},
      },
      .run = run_mcts,
  };
}

}  // namespace crp
