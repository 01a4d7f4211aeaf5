// The planar embedding of a valid MPSAT formula as data (paper Section 4.1,
// Fig. 4; Section 4.3 reads the "leftmost connection" of each variable to
// decide the clause gadgets' extension pieces). Variables sit on a line in
// order; positive clauses are drawn above, negative below, each as a bar at
// its height with one leg per variable. This file decides the heights and the
// left-to-right order of the legs at each variable; docs/mpsat.md states the
// rules, including the tie rules.
#include "internal.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace crp::mpsat {
namespace {

using detail::Legs;

// c is drawn inside d (same side): c's span lies in a bounded gap of d. A
// unit clause that sits on an END leg of d is drawn beside d's leg, outside
// d (see leg_rank), so it is not inside d. Duplicate 2-clauses lie in each
// other's gap; the lower clause index is the inner one.
bool nested(const std::vector<Legs>& L, std::size_t c, std::size_t d) {
  if (c == d || L[c].positive != L[d].positive) return false;
  if (!detail::in_bounded_gap(L[c], L[d])) return false;
  if (L[c].at.size() == 1 && (L[c].lo() == L[d].lo() || L[c].lo() == L[d].hi())) return false;
  if (detail::in_bounded_gap(L[d], L[c])) return c < d;
  return true;
}

// Sort key of clause c's leg at position p, left to right:
//  group 0: p is c's right end (c extends left): inner first, so shorter
//           spans first; equal spans: 3 legs before 2, then lower index;
//  group 1: unit clauses at p, by index;
//  group 2: p is c's middle leg (at most one clause per side);
//  group 3: p is c's left end (c extends right): outer first, so longer
//           spans first; equal spans: 2 legs before 3, then higher index.
std::tuple<int, int, int, int> leg_rank(const Legs& c, int p, int index) {
  const int k = static_cast<int>(c.at.size());
  if (k == 1) return {1, 0, 0, index};
  if (p == c.hi()) return {0, -c.lo(), -k, index};
  if (p == c.lo()) return {3, -c.hi(), k, -index};
  return {2, 0, 0, index};
}

}  // namespace

Embedding embed(const Formula& f) {
  validate(f);
  const auto legs = detail::clause_legs(f);
  const std::size_t m = legs.size();
  const int n = f.num_vars;
  Embedding e;
  e.position = detail::positions(f);
  e.position[0] = -1;
  e.positive.resize(m);
  for (std::size_t i = 0; i < m; ++i) e.positive[i] = legs[i].positive;

  // Heights: inner clauses have shorter (or equal) spans, so process by
  // span length; equal spans: more legs first, then lower index (the tie
  // rule of nested()).
  std::vector<std::size_t> by_size(m);
  std::iota(by_size.begin(), by_size.end(), 0);
  std::sort(by_size.begin(), by_size.end(), [&](std::size_t a, std::size_t b) {
    const int la = legs[a].hi() - legs[a].lo(), lb = legs[b].hi() - legs[b].lo();
    if (la != lb) return la < lb;
    if (legs[a].at.size() != legs[b].at.size()) return legs[a].at.size() > legs[b].at.size();
    return a < b;
  });
  e.height.assign(m, 1);
  for (std::size_t x = 0; x < m; ++x) {
    const std::size_t d = by_size[x];
    for (std::size_t y = 0; y < x; ++y) {
      const std::size_t c = by_size[y];
      if (nested(legs, c, d)) e.height[d] = std::max(e.height[d], e.height[c] + 1);
    }
  }

  // Leg orders per variable and side.
  e.pos_legs.assign(static_cast<std::size_t>(n) + 1, {});
  e.neg_legs.assign(static_cast<std::size_t>(n) + 1, {});
  std::vector<int> var_at(static_cast<std::size_t>(n), 0);
  for (int v = 1; v <= n; ++v) var_at[e.position[v]] = v;
  for (std::size_t i = 0; i < m; ++i)
    for (int p : legs[i].at) (legs[i].positive ? e.pos_legs : e.neg_legs)[var_at[p]].push_back(static_cast<int>(i));
  auto order_side = [&](std::vector<std::vector<int>>& side) {
    for (int v = 1; v <= n; ++v) {
      const int p = e.position[v];
      std::sort(side[v].begin(), side[v].end(),
                [&](int a, int b) { return leg_rank(legs[a], p, a) < leg_rank(legs[b], p, b); });
    }
  };
  order_side(e.pos_legs);
  order_side(e.neg_legs);
  e.leftmost_pos.assign(static_cast<std::size_t>(n) + 1, -1);
  e.leftmost_neg.assign(static_cast<std::size_t>(n) + 1, -1);
  for (int v = 1; v <= n; ++v) {
    if (!e.pos_legs[v].empty()) e.leftmost_pos[v] = e.pos_legs[v].front();
    if (!e.neg_legs[v].empty()) e.leftmost_neg[v] = e.neg_legs[v].front();
  }
  return e;
}

}  // namespace crp::mpsat
