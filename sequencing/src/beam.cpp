// `beam`: beam search over removal layers, a breadth-limited relative of the
// paper's Section 5.1 search used as a Section 5.2 style heuristic. Layer L
// holds at most `width` states (removed set, exit) with |set| = L. Each state
// is expanded; children reaching the same (set, exit) are merged keeping the
// cheaper path g; the survivors are the `width` children with the smallest
// g + remaining bound (admissible: every remaining object costs at least its
// cheapest bound). When the width holds every state of every layer nothing is
// cut and this is the dynamic program of Eq. (2) layer by layer, hence exact
// (docs/heuristics.md); it still never claims `optimal`.
#include "heuristic_common.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace crp {
namespace {

// How a state was reached: its parent in the previous layer and the move.
struct Back {
  int parent = -1;
  int object = 0;
  int option = 0;
  int enter = 0;
  int leave = 0;
  double cost = 0.0;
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
};

std::uint64_t hash_state(const std::uint64_t* w, int words, int exit) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(exit);
  for (int i = 0; i < words; ++i) {
    h ^= w[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
  }
  return h ^ (h >> 33);
}

Result run_beam(const Problem& p, const ParamValues& pv, const RunOptions& opt) {
  Result r;
  const auto bounds = heur::object_bounds(p);
  r.lower_bound = bounds.total;
  if (!bounds.all_removable) {
    heur::set_infeasible(r);
    return r;
  }
  const int n = p.num_objects();
  const std::size_t width = static_cast<std::size_t>(heur::param(pv, "width", 64));
  heur::Budget budget(opt.limits);
  const int words = (n + 63) / 64;

  std::vector<std::vector<Back>> history;  // survivors' back pointers, per layer
  Layer cur;
  cur.words = words;
  cur.bits.assign(words, 0);
  cur.exit.push_back(p.start());
  cur.g.push_back(0.0);
  cur.h.push_back(bounds.total);
  cur.back.push_back(Back{});
  history.push_back(cur.back);

  std::vector<Move> scratch;
  std::vector<heur::Candidate> cand;
  std::uint64_t history_entries = 1;
  std::uint64_t peak_states = 1, peak_bytes = 0;
  const std::uint64_t state_bytes = words * 8u + sizeof(int) + 2 * sizeof(double) + sizeof(Back);

  for (int layer = 0; layer < n; ++layer) {
    Layer next;
    next.words = words;
    std::unordered_multimap<std::uint64_t, int> index;
    ObjectSet s(n);
    for (std::size_t i = 0; i < cur.size(); ++i) {
      if (!budget.spend()) {
        r.expanded = budget.expanded();
        heur::set_unknown(r, budget.reason());
        return r;
      }
      std::copy(cur.set(i), cur.set(i) + words, s.data());
      heur::candidates(p, s, cur.exit[i], scratch, cand);
      if (cand.empty()) {  // a reachable dead end proves that no plan exists (Prop. 1)
        r.expanded = budget.expanded();
        heur::set_infeasible(r);
        return r;
      }
      for (const auto& c : cand) {
        s.add(c.move.object);
        const double g = cur.g[i] + c.step;
        const int ex = c.move.leave;
        const std::uint64_t h = hash_state(s.data(), words, ex);
        int found = -1;
        auto range = index.equal_range(h);
        for (auto it = range.first; it != range.second; ++it) {
          const int j = it->second;
          if (next.exit[j] == ex && std::equal(s.data(), s.data() + words, next.set(j))) {
            found = j;
            break;
          }
        }
        const Back bk{static_cast<int>(i), c.move.object, c.move.option, c.move.enter, c.move.leave, c.step};
        if (found < 0) {
          const std::uint64_t held = cur.size() + next.size() + 1;
          const std::uint64_t bytes = held * state_bytes + history_entries * sizeof(Back) +
                                      index.size() * 32u;
          peak_states = std::max(peak_states, held);
          peak_bytes = std::max(peak_bytes, bytes);
          if (held > opt.limits.max_states || bytes > opt.limits.max_bytes) {
            r.expanded = budget.expanded();
            r.stored = peak_states;
            r.peak_bytes = peak_bytes;
            heur::set_unknown(r, held > opt.limits.max_states ? "state-limit" : "memory-limit");
            return r;
          }
          index.emplace(h, static_cast<int>(next.size()));
          next.bits.insert(next.bits.end(), s.data(), s.data() + words);
          next.exit.push_back(ex);
          next.g.push_back(g);
          next.h.push_back(cur.h[i] - bounds.min_cost[c.move.object]);
          next.back.push_back(bk);
        } else if (g < next.g[found]) {
          next.g[found] = g;
          next.back[found] = bk;
        }
        s.remove(c.move.object);
      }
    }
    // Keep the `width` best children by (f, g, order of first generation).
    std::vector<int> order(next.size());
    std::iota(order.begin(), order.end(), 0);
    auto better = [&](int a, int b) {
      const double fa = next.g[a] + next.h[a], fb = next.g[b] + next.h[b];
      if (fa != fb) return fa < fb;
      if (next.g[a] != next.g[b]) return next.g[a] < next.g[b];
      return a < b;
    };
    if (order.size() > width) {
      std::nth_element(order.begin(), order.begin() + width, order.end(), better);
      order.resize(width);
    }
    std::sort(order.begin(), order.end(), better);
    Layer kept;
    kept.words = words;
    for (int j : order) {
      kept.bits.insert(kept.bits.end(), next.set(j), next.set(j) + words);
      kept.exit.push_back(next.exit[j]);
      kept.g.push_back(next.g[j]);
      kept.h.push_back(next.h[j]);
      kept.back.push_back(next.back[j]);
    }
    history.push_back(kept.back);
    history_entries += kept.size();
    cur = std::move(kept);
  }

  // Every state of the last layer is complete; take the cheapest (first in rank).
  std::size_t best = 0;
  for (std::size_t i = 1; i < cur.size(); ++i)
    if (cur.g[i] < cur.g[best]) best = i;
  std::vector<Step> steps(n);
  int idx = static_cast<int>(best);
  for (int layer = n; layer >= 1; --layer) {
    const Back& bk = history[layer][idx];
    steps[layer - 1] = Step{bk.object, bk.option, bk.enter, bk.leave, bk.cost};
    idx = bk.parent;
  }
  r.expanded = budget.expanded();
  r.stored = peak_states;
  r.peak_bytes = peak_bytes;
  heur::set_plan(r, std::move(steps));
  return r;
}

}  // namespace

SolverInfo beam_solver() {
  return SolverInfo{
      .name = "beam",
      .exact = false,
      .summary =
          "beam search over removal layers: keep the `width` best (removed set, exit) states by "
          "g + remaining bound, merging duplicates",
      .params = {
          {"width", true, 64, 1, 100000, "states kept per layer"},
      },
      .run = run_beam,
  };
}

}  // namespace crp
