// `beam`: beam search over removal layers, a breadth-limited relative of the
// paper's Section 5.1 search used as a Section 5.2 style heuristic. Layer L
// holds at most `width` states (removed set, exit) with |set| = L. Each state
// is expanded; children reaching the same (set, exit) are merged keeping the
// cheaper path g; the survivors are the `width` children with the smallest
// g + remaining bound (admissible: every remaining object costs at least its
// cheapest bound). When the width holds every state of every layer nothing is
// cut and this is the dynamic program of Eq. (2) layer by layer, hence exact
// (docs/heuristics.md); it still never claims `optimal`. Stopped by a limit,
// it completes the best state of the last full layer greedily.
#include "heuristic_common.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace crp {
namespace {

// How a state was reached: its parent in the previous layer and the step.
struct Back {
  int parent = -1;
  Step step;
};

struct Layer {
  int words = 0;
  std::vector<std::uint64_t> bits;  // words per state, concatenated
  std::vector<int> exit;
  std::vector<double> g;
  std::vector<double> h;  // remaining bound of the state's set
  std::vector<Back> back;
  std::size_t size() const { return exit.size(); }
  const std::uint64_t* set(std::size_t i) const { return bits.data() + i * words; }
  void push(const ObjectSet& s, int ex, double gv, double hv, const Back& bk) {
    bits.resize(bits.size() + words);
    s.store_words(bits.data() + bits.size() - words);
    exit.push_back(ex);
    g.push_back(gv);
    h.push_back(hv);
    back.push_back(bk);
  }
  void push_from(const Layer& o, std::size_t j) {
    bits.insert(bits.end(), o.set(j), o.set(j) + words);
    exit.push_back(o.exit[j]);
    g.push_back(o.g[j]);
    h.push_back(o.h[j]);
    back.push_back(o.back[j]);
  }
};

std::uint64_t hash_state(const ObjectSet& s, int exit) {
  return s.hash() ^ (static_cast<std::uint64_t>(exit) * 0xff51afd7ed558ccdull);
}

// The search state of one run: the current layer, the survivors' back
// pointers per layer, and the accounting of what is held.
class Beam {
 public:
  Beam(const Problem& p, const heur::CheapestBound& b, const kit::BeamConfig& cfg, const Limits& lim)
      : p_(p), b_(b), width_(cfg.width), budget_(lim), n_(p.num_objects()), words_(ObjectSet(n_).words()),
        state_bytes_(words_ * 8u + sizeof(int) + 2 * sizeof(double) + sizeof(Back)) {
    cur_.words = words_;
    cur_.push(ObjectSet(n_), p.start(), 0.0, b.total, Back{});
    history_.push_back(cur_.back);
  }
  Result run();

 private:
  enum class Out { ok, stopped, dead_end };
  Out expand_layer(Layer& next);
  bool add_child(Layer& next, std::unordered_multimap<std::uint64_t, int>& index, const ObjectSet& s, int ex,
                 double g, double h, const Back& bk);
  Layer select(const Layer& next) const;
  std::vector<Step> path_to(std::size_t i) const;
  std::vector<Step> best_plan() const;
  Result finish(Result r, Out out) const;

  const Problem& p_;
  const heur::CheapestBound& b_;
  std::size_t width_;
  heur::Budget budget_;
  int n_, words_;
  std::uint64_t state_bytes_;
  Layer cur_;
  std::vector<std::vector<Back>> history_;  // survivors' back pointers, per layer
  std::uint64_t history_entries_ = 1;
  std::uint64_t peak_states_ = 1, peak_bytes_ = 0;
  std::vector<Move> scratch_;
  std::vector<heur::Candidate> cand_;
};

// Adds child (s, ex) to the next layer, or lowers the g of its duplicate.
// Returns false when holding one more state is refused by the budget.
bool Beam::add_child(Layer& next, std::unordered_multimap<std::uint64_t, int>& index, const ObjectSet& s, int ex,
                     double g, double h, const Back& bk) {
  const std::uint64_t key = hash_state(s, ex);
  auto range = index.equal_range(key);
  for (auto it = range.first; it != range.second; ++it) {
    const int j = it->second;
    if (next.exit[j] == ex && s.equals_words(next.set(j))) {
      if (g < next.g[j]) {
        next.g[j] = g;
        next.back[j] = bk;
      }
      return true;
    }
  }
  const std::uint64_t held = cur_.size() + next.size();
  const std::uint64_t fixed = history_entries_ * sizeof(Back) + index.size() * 32u;
  peak_states_ = std::max(peak_states_, held + 1);
  peak_bytes_ = std::max(peak_bytes_, (held + 1) * state_bytes_ + fixed);
  if (!budget_.hold(held, held * state_bytes_ + fixed)) return false;
  index.emplace(key, static_cast<int>(next.size()));
  next.push(s, ex, g, h, bk);
  return true;
}

// Expands every state of the current layer into `next` (duplicates merged).
Beam::Out Beam::expand_layer(Layer& next) {
  next.words = words_;
  std::unordered_multimap<std::uint64_t, int> index;
  ObjectSet s(n_);
  for (std::size_t i = 0; i < cur_.size(); ++i) {
    if (!budget_.spend(cur_.size() + next.size(), 0)) return Out::stopped;
    s.assign_words(cur_.set(i));
    kit::candidates(p_, s, cur_.exit[i], scratch_, cand_);
    if (cand_.empty()) return Out::dead_end;  // a reachable dead end proves that no plan exists (Prop. 1)
    for (const auto& c : cand_) {
      s.add(c.move.object);
      const Back bk{static_cast<int>(i), kit::to_step(c)};
      const bool ok = add_child(next, index, s, c.move.leave, cur_.g[i] + c.step,
                                cur_.h[i] - b_.min_cost[c.move.object], bk);
      s.remove(c.move.object);
      if (!ok) return Out::stopped;
    }
  }
  return Out::ok;
}

// The `width` best children by (f, g, order of first generation), in rank order.
Layer Beam::select(const Layer& next) const {
  std::vector<int> order(next.size());
  std::iota(order.begin(), order.end(), 0);
  auto better = [&](int a, int b) {
    const double fa = next.g[a] + next.h[a], fb = next.g[b] + next.h[b];
    if (fa != fb) return fa < fb;
    if (next.g[a] != next.g[b]) return next.g[a] < next.g[b];
    return a < b;
  };
  if (order.size() > width_) {
    std::nth_element(order.begin(), order.begin() + width_, order.end(), better);
    order.resize(width_);
  }
  std::sort(order.begin(), order.end(), better);
  Layer kept;
  kept.words = words_;
  for (int j : order) kept.push_from(next, j);
  return kept;
}

// The steps that reach state `i` of the current layer, from the start.
std::vector<Step> Beam::path_to(std::size_t i) const {
  const int depth = static_cast<int>(history_.size()) - 1;
  std::vector<Step> steps(static_cast<std::size_t>(depth));
  int idx = static_cast<int>(i);
  for (int layer = depth; layer >= 1; --layer) {
    const Back& bk = history_[layer][idx];
    steps[layer - 1] = bk.step;
    idx = bk.parent;
  }
  return steps;
}

// Every state of the last layer is complete; the cheapest is the plan.
std::vector<Step> Beam::best_plan() const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < cur_.size(); ++i)
    if (cur_.g[i] < cur_.g[best]) best = i;
  return path_to(best);
}

Result Beam::finish(Result r, Out out) const {
  r.expanded = budget_.expanded();
  if (out == Out::dead_end) {
    heur::set_infeasible(r);
    return r;
  }
  r.stored = peak_states_;
  r.peak_bytes = peak_bytes_;
  // Stopped inside a layer: the best-ranked state of the last full layer
  // (rank 0: smallest g + remaining bound), completed by the greedy rollout.
  if (out == Out::stopped) heur::finish_with_rollout(p_, r, path_to(0), budget_);
  else heur::set_plan(r, best_plan());
  return r;
}

Result Beam::run() {
  Result r;
  r.lower_bound = b_.total;
  for (int layer = 0; layer < n_; ++layer) {
    budget_.reserve_steps(static_cast<std::uint64_t>(n_ - layer));  // the fallback completes layer `layer`
    Layer next;
    const Out out = expand_layer(next);
    if (out != Out::ok) return finish(std::move(r), out);
    Layer kept = select(next);
    history_.push_back(kept.back);
    history_entries_ += kept.size();
    cur_ = std::move(kept);
  }
  return finish(std::move(r), Out::ok);
}

Result run_beam(const Problem& p, const kit::BeamConfig& cfg, const RunOptions& opt) {
  Result r;
  const auto bounds = kit::cheapest_bound(p);
  if (!heur::open_result(r, bounds)) return r;
  return Beam(p, bounds, cfg, opt.limits).run();
}

}  // namespace

SolverInfo beam_solver() {
  return kit::make_solver<kit::BeamConfig>(
      "beam", false,
      "beam search over removal layers: keep the `width` best (removed set, exit) states by "
      "g + remaining bound, merging duplicates",
      kit::beam_params(), run_beam);
}

}  // namespace crp
