// `mcts`: Monte Carlo Tree Search over removal steps, the paper's Section 5.2
// "Monte Carlo version of the multi-step best-first search" (UCT after
// Kocsis & Szepesvari, paper ref. [14]). One tree is grown from the start
// state for `iterations` iterations; each iteration selects a path by UCT on
// normalised plan costs (with progressive widening), expands one leaf, and
// completes the plan with an epsilon-greedy rollout (least-excess policy, see
// heuristic_common.hpp). The answer is the cheapest complete plan seen; a
// limit of the run budget (budget.hpp, the tree counting as the states held)
// stops it with the best plan so far. Two deterministic plans seed it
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

class Mcts {
 public:
  Mcts(const Problem& p, const heur::CheapestBound& b, const kit::MctsConfig& cfg, const RunOptions& opt)
      : p_(p), b_(b), cfg_(cfg), n_(p.num_objects()), rng_(cfg.seed != 0 ? cfg.seed : opt.seed),
        budget_(opt.limits), nodes_(1), set_(n_) {}
  Result run();

 private:
  enum class Out { ok, stopped, dead_end };
  double coin() { return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0); }
  // The walk of one iteration from the root.
  void reset_walk();
  void descend(int child);
  // One expansion (one call to Problem::available), holding the tree.
  bool expand_budget() { return budget_.spend(nodes_.size(), nodes_.size() * sizeof(Node)); }
  Out seed_plans();
  Out select_and_expand();
  Out expand(int cur);
  int uct_pick(int cur) const;
  Out rollout();
  void backup(bool leaf_terminal);
  void offer(double total);
  Result finish(Out out);

  const Problem& p_;
  const heur::CheapestBound& b_;
  kit::MctsConfig cfg_;
  int n_;
  std::mt19937_64 rng_;
  heur::Budget budget_;
  std::vector<Node> nodes_;
  std::vector<Move> scratch_;
  std::vector<heur::Candidate> cand_;
  std::vector<Step> best_steps_, steps_;
  std::vector<int> path_;
  ObjectSet set_;
  int exit_ = 0, removed_ = 0, cur_ = 0;
  double g_ = 0.0;
  double best_ = kInf, cmin_ = kInf, cmax_ = -kInf;
  std::uint64_t peak_bytes_ = 0;
};

void Mcts::reset_walk() {
  set_ = ObjectSet(n_);
  exit_ = p_.start();
  g_ = 0.0;
  removed_ = 0;
  steps_.clear();
  path_.assign(1, 0);
  cur_ = 0;
}

void Mcts::descend(int child) {
  const Node& c = nodes_[child];
  steps_.push_back(Step{c.object, c.option, c.enter, c.leave, c.step});
  set_.add(c.object);
  exit_ = c.leave;
  g_ += c.step;
  ++removed_;
  path_.push_back(child);
  cur_ = child;
}

// A complete plan of cost `total` was seen.
void Mcts::offer(double total) {
  if (total < best_) {
    best_ = total;
    best_steps_ = steps_;
  }
  cmin_ = std::min(cmin_, total);
  cmax_ = std::max(cmax_, total);
}

// Two deterministic complete plans seed the incumbent: plain greedy (so mcts
// is never worse than `greedy`) and the least-excess policy.
Mcts::Out Mcts::seed_plans() {
  for (int policy = 0; policy < 2; ++policy) {
    reset_walk();
    for (; removed_ < n_; ++removed_) {
      if (!expand_budget()) return Out::stopped;
      kit::candidates(p_, set_, exit_, scratch_, cand_);
      if (cand_.empty()) return Out::dead_end;
      const auto& c = cand_[policy == 0 ? 0 : heur::least_excess(cand_, b_)];
      steps_.push_back(kit::to_step(c));
      set_.add(c.move.object);
      exit_ = c.move.leave;
      g_ += c.step;
    }
    offer(g_);
  }
  return Out::ok;
}

// Expands leaf `cur` with every candidate (least-excess order) and descends
// into its first child.
Mcts::Out Mcts::expand(int cur) {
  if (!expand_budget()) return Out::stopped;
  kit::candidates(p_, set_, exit_, scratch_, cand_);
  if (cand_.empty()) return Out::dead_end;  // no plan exists (Prop. 1)
  heur::sort_by_excess(cand_, b_);
  peak_bytes_ = std::max<std::uint64_t>(peak_bytes_, (nodes_.size() + cand_.size()) * sizeof(Node));
  const int first = static_cast<int>(nodes_.size());
  for (const auto& c : cand_) {
    Node ch;
    ch.object = c.move.object;
    ch.option = c.move.option;
    ch.enter = c.move.enter;
    ch.leave = c.move.leave;
    ch.step = c.step;
    nodes_.push_back(ch);
  }
  nodes_[cur].first_child = first;
  nodes_[cur].num_children = static_cast<int>(cand_.size());
  nodes_[cur].expanded = true;
  descend(first);  // children are in greedy order; the first is unvisited
  return Out::ok;
}

// UCT over the children of `cur` whose subtrees are not yet enumerated, with
// progressive widening: a node visited N times offers only its first
// 1 + floor(sqrt(N)) children (least-excess order), more if those are done.
int Mcts::uct_pick(int cur) const {
  const Node& nd = nodes_[cur];
  int pick = -1;
  double pick_score = -kInf;
  const double log_n = std::log(static_cast<double>(std::max<std::uint64_t>(nd.visits, 1)));
  const double range = cmax_ - cmin_;
  const int allowed = 1 + static_cast<int>(std::sqrt(static_cast<double>(nd.visits)));
  for (int j = nd.first_child; j < nd.first_child + nd.num_children; ++j) {
    if (j - nd.first_child >= allowed && pick >= 0) break;
    const Node& ch = nodes_[j];
    if (ch.done) continue;
    if (ch.visits == 0) return j;
    const double mean = ch.sum / static_cast<double>(ch.visits);
    const double x = range > 0 ? (mean - cmin_) / range : 0.0;  // 0 best .. 1 worst
    const double score = (1.0 - x) + cfg_.c * std::sqrt(log_n / static_cast<double>(ch.visits));
    if (score > pick_score) {
      pick_score = score;
      pick = j;
    }
  }
  return pick;
}

Mcts::Out Mcts::select_and_expand() {
  while (removed_ < n_) {
    if (!nodes_[cur_].expanded) return expand(cur_);
    const int pick = uct_pick(cur_);
    if (pick < 0) break;  // unreachable: a node whose children are all done is done
    descend(pick);
  }
  return Out::ok;
}

// Epsilon-greedy completion under the remaining-bound policy.
Mcts::Out Mcts::rollout() {
  while (removed_ < n_) {
    if (!expand_budget()) return Out::stopped;
    kit::candidates(p_, set_, exit_, scratch_, cand_);
    if (cand_.empty()) return Out::dead_end;
    const std::size_t k = coin() < cfg_.epsilon ? static_cast<std::size_t>(rng_() % cand_.size())
                                                : heur::least_excess(cand_, b_);
    const auto& c = cand_[k];
    steps_.push_back(kit::to_step(c));
    set_.add(c.move.object);
    exit_ = c.move.leave;
    g_ += c.step;
    ++removed_;
  }
  return Out::ok;
}

void Mcts::backup(bool leaf_terminal) {
  offer(g_);
  for (int v : path_) {
    nodes_[v].visits += 1;
    nodes_[v].sum += g_;
  }
  if (!leaf_terminal) return;
  // Mark the enumerated leaf done and propagate upwards.
  for (std::size_t i = path_.size(); i-- > 0;) {
    Node& nd = nodes_[path_[i]];
    if (i + 1 == path_.size()) nd.done = true;
    else if (nd.expanded && ++nd.done_children == nd.num_children) nd.done = true;
    if (!nd.done) break;
  }
}

Result Mcts::finish(Out out) {
  Result r;
  r.lower_bound = b_.total;
  r.expanded = budget_.expanded();
  r.stored = nodes_.size();
  r.peak_bytes = peak_bytes_;
  if (out == Out::dead_end) {
    heur::set_infeasible(r);
  } else if (best_ < kInf) {
    heur::set_plan(r, best_steps_);
    if (out == Out::stopped) r.stop_reason = budget_.reason();
  } else if (out == Out::stopped) {  // stopped before the first complete plan: the walk so far, completed
    heur::finish_with_rollout(p_, r, steps_, budget_);
  } else {
    heur::set_unknown(r, "iteration-limit");
  }
  return r;
}

Result Mcts::run() {
  if (const Out out = seed_plans(); out != Out::ok) return finish(out);
  for (std::uint64_t it = 0; it < cfg_.iterations && !nodes_[0].done; ++it) {
    reset_walk();
    Out out = select_and_expand();
    const bool leaf_terminal = removed_ == n_;
    if (out == Out::ok) out = rollout();
    if (out != Out::ok) return finish(out);
    backup(leaf_terminal);
  }
  return finish(Out::ok);
}

Result run_mcts(const Problem& p, const kit::MctsConfig& cfg, const RunOptions& opt) {
  Result r;
  const auto bounds = kit::cheapest_bound(p);
  if (!heur::open_result(r, bounds)) return r;
  return Mcts(p, bounds, cfg, opt).run();
}

}  // namespace

SolverInfo mcts_solver() {
  return kit::make_solver<kit::MctsConfig>(
      "mcts", false,
      "Monte Carlo tree search (UCT, paper Sec. 5.2) with epsilon-greedy rollouts; returns the "
      "cheapest complete plan seen",
      kit::mcts_params(), run_mcts);
}

}  // namespace crp
