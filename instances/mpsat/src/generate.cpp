// Seeded generators of valid MPSAT formulas (paper Section 4.1): random
// non-crossing clause families with a clause-size mix and a locality window,
// and a planted mode that is satisfiable by construction. Constructive
// sampling: each clause is drawn, then kept only if it is compatible (spec
// rule 4) with the clauses already on its side. Adjacent pairs and unit
// clauses are compatible with everything, so a fallback always exists and
// generation never fails or loops. docs/mpsat.md gives the measured mix.
#include "internal.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace crp::mpsat {
namespace {

constexpr int kTries = 64;  // draws per clause size before shrinking

}  // namespace

Formula generate(const GenSpec& spec, GenReport* report) {
  if (spec.vars < 1) throw UsageError("mpsat generate: vars must be >= 1, got " + std::to_string(spec.vars));
  if (spec.clauses < 0) throw UsageError("mpsat generate: clauses must be >= 0, got " + std::to_string(spec.clauses));
  if (spec.window < 0) throw UsageError("mpsat generate: window must be >= 0, got " + std::to_string(spec.window));
  const double mix[3] = {spec.p1, spec.p2, spec.p3};
  for (double p : mix)
    if (!(p >= 0.0) || !std::isfinite(p)) throw UsageError("mpsat generate: clause-size mix entries must be finite and >= 0");
  const int n = spec.vars;
  const double total = mix[0] + mix[1] + mix[2];
  if (!(total > 0)) throw UsageError("mpsat generate: the clause-size mix gives no weight to any size");

  detail::Rng rng(spec.seed);
  GenReport rep;
  // Planted assignment over positions first (mapped to variables at the end).
  std::vector<bool> truth_at(static_cast<std::size_t>(n), false);
  bool any_true = true, any_false = true;
  if (spec.planted) {
    any_true = any_false = false;
    for (int p = 0; p < n; ++p) {
      truth_at[p] = rng.below(2) == 1;
      (truth_at[p] ? any_true : any_false) = true;
    }
  }
  auto satisfied = [&](bool positive, const std::vector<int>& at) {
    if (!spec.planted) return true;
    for (int p : at)
      if (truth_at[p] == positive) return true;
    return false;
  };

  std::vector<std::vector<int>> side[2];  // [0] negative, [1] positive
  std::vector<std::pair<bool, std::vector<int>>> drawn;
  auto fits = [&](bool positive, const std::vector<int>& at) {
    if (!satisfied(positive, at)) return false;
    for (const auto& o : side[positive])
      if (!compatible(at, o)) return false;
    return true;
  };

  std::vector<int> at, pool;
  for (int i = 0; i < spec.clauses; ++i) {
    double r = rng.unit() * total;
    int k = 1;
    while (k < 3 && r >= mix[k - 1]) r -= mix[k++ - 1];
    while (k > 1 && mix[k - 1] <= 0) --k;  // rounding guard
    k = std::min(k, n);                    // fewer than 3 variables: capped
    bool positive = rng.below(2) == 1;
    if (!any_true) positive = false;
    if (!any_false) positive = true;
    bool placed = false;
    for (int size = k; size >= 2 && !placed; --size) {
      const int w = std::min(n - 1, std::max(spec.window > 0 ? spec.window : n - 1, size - 1));
      for (int t = 0; t < kTries && !placed; ++t) {
        const int lo = static_cast<int>(rng.below(static_cast<std::uint64_t>(n - size + 1)));
        const int top = std::min(n - 1, lo + w);
        pool.resize(static_cast<std::size_t>(top - lo));
        std::iota(pool.begin(), pool.end(), lo + 1);
        // Partial Fisher-Yates: size-1 distinct positions after lo.
        for (int s = 0; s < size - 1; ++s)
          std::swap(pool[s], pool[s + rng.below(pool.size() - s)]);
        at.assign(1, lo);
        at.insert(at.end(), pool.begin(), pool.begin() + (size - 1));
        std::sort(at.begin(), at.end());
        placed = fits(positive, at);
      }
      if (!placed && size == 2) {
        // Adjacent pairs cross nothing; in planted mode take one that
        // contains a satisfying variable (one exists since both sides of
        // the assignment are non-empty where this side is allowed).
        const int start = static_cast<int>(rng.below(static_cast<std::uint64_t>(n - 1)));
        for (int s = 0; s < n - 1 && !placed; ++s) {
          const int lo = (start + s) % (n - 1);
          at = {lo, lo + 1};
          placed = fits(positive, at);
        }
      }
      if (!placed) ++rep.shrunk;
    }
    if (!placed) {
      // Unit clauses cross nothing; planted: on a satisfying variable.
      const int start = static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
      for (int s = 0; s < n && !placed; ++s) {
        at = {(start + s) % n};
        placed = fits(positive, at);
      }
    }
    side[positive].push_back(at);
    drawn.emplace_back(positive, at);
  }

  Formula f;
  f.num_vars = n;
  f.order.resize(static_cast<std::size_t>(n));
  std::iota(f.order.begin(), f.order.end(), 1);
  if (spec.random_order)
    for (int p = n - 1; p > 0; --p) std::swap(f.order[p], f.order[rng.below(static_cast<std::uint64_t>(p) + 1)]);
  for (const auto& [positive, legs] : drawn) {
    std::vector<int> c;
    for (int p : legs) c.push_back(positive ? f.order[p] : -f.order[p]);
    f.clauses.push_back(c);
  }
  if (spec.planted) {
    rep.planted.assign(static_cast<std::size_t>(n) + 1, false);
    for (int p = 0; p < n; ++p) rep.planted[f.order[p]] = truth_at[p];
  }
  validate(f);  // an internal invariant; cheap next to generation
  if (report) *report = rep;
  return f;
}

Formula generate(const GenSpec& spec) { return generate(spec, nullptr); }

}  // namespace crp::mpsat
