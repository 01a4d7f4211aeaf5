// SAT ground truth through CryptoMiniSat's C++ API: satisfiability, a model,
// and all models of small formulas (blocking clauses). Independent of the
// MPSAT reader and of the reduction: it sees only clauses.
#pragma once

#include <cstdint>
#include <vector>

namespace crp::sat {

struct Answer {
  bool satisfiable = false;
  std::vector<bool> model;  // model[v] for v in 1..num_vars (index 0 unused)
};

Answer solve(int num_vars, const std::vector<std::vector<int>>& clauses);

// All models (over all num_vars variables), at most `limit` of them.
std::vector<std::vector<bool>> all_models(int num_vars, const std::vector<std::vector<int>>& clauses,
                                          std::size_t limit = 1u << 20);

}  // namespace crp::sat
