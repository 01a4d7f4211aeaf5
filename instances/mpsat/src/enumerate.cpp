// Exhaustive enumeration of small valid MPSAT formulas (paper Section 4.1),
// the input of exhaustive reduction checks. For each variable count n in
// 1..max_vars (identity order only: any other order is a relabelling of an
// identity-order formula), every multiset of at most max_clauses clauses
// (duplicate clauses included) whose same-side pairs are all compatible
// (spec rule 4). Literals are ascending by variable, and clauses follow one
// fixed canonical order, so no formula appears twice up to clause order.
#include "internal.hpp"

#include <functional>

namespace crp::mpsat {

std::vector<Formula> enumerate(int max_vars, int max_clauses) {
  constexpr std::size_t kMaxFormulas = 5'000'000;
  if (max_vars < 0 || max_clauses < 0)
    throw UsageError("mpsat enumerate: max_vars and max_clauses must be >= 0");
  std::vector<Formula> out;
  for (int n = 1; n <= max_vars; ++n) {
    // Canonical candidate list: positive before negative, then by size,
    // then lexicographic in the variables.
    std::vector<std::vector<int>> cand;
    std::vector<bool> cand_pos;
    for (int sign : {1, -1})
      for (int k = 1; k <= 3; ++k)
        for (int mask = 1; mask < (1 << n); ++mask) {
          if (__builtin_popcount(static_cast<unsigned>(mask)) != k) continue;
          std::vector<int> c;
          for (int v = 1; v <= n; ++v)
            if (mask >> (v - 1) & 1) c.push_back(sign * v);
          cand.push_back(c);
          cand_pos.push_back(sign > 0);
        }
    // Legs for identity order: position = variable - 1.
    std::vector<std::vector<int>> legs(cand.size());
    for (std::size_t i = 0; i < cand.size(); ++i)
      for (int l : cand[i]) legs[i].push_back(std::abs(l) - 1);
    // ok[i][j]: candidates i and j may appear together (also i == j).
    std::vector<std::vector<bool>> ok(cand.size(), std::vector<bool>(cand.size(), true));
    for (std::size_t i = 0; i < cand.size(); ++i)
      for (std::size_t j = 0; j < cand.size(); ++j)
        if (cand_pos[i] == cand_pos[j]) ok[i][j] = compatible(legs[i], legs[j]);

    std::vector<std::size_t> chosen;
    std::function<void(std::size_t)> rec = [&](std::size_t from) {
      Formula f;
      f.num_vars = n;
      for (int v = 1; v <= n; ++v) f.order.push_back(v);
      for (std::size_t c : chosen) f.clauses.push_back(cand[c]);
      out.push_back(std::move(f));
      if (out.size() > kMaxFormulas)
        throw UsageError("mpsat enumerate: more than " + std::to_string(kMaxFormulas) + " formulas; use smaller bounds");
      if (static_cast<int>(chosen.size()) == max_clauses) return;
      for (std::size_t c = from; c < cand.size(); ++c) {
        bool good = true;
        for (std::size_t d : chosen) good = good && ok[c][d];
        if (!good) continue;
        chosen.push_back(c);
        rec(c);  // c again: duplicates are part of the multiset
        chosen.pop_back();
      }
    };
    rec(0);
  }
  return out;
}

}  // namespace crp::mpsat
