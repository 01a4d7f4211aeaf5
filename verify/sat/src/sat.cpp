// SAT ground truth for the MPSAT side of the reduction (paper Section 4.1):
// satisfiability, one model, and all models, decided by CryptoMiniSat's C++
// API. Deliberately independent: it includes only crp/sat.hpp and sees plain
// DIMACS clauses, so it can check the MPSAT reader, the generators and the
// reduction without sharing code with them.
#include <crp/sat.hpp>

#include <cryptominisat5/cryptominisat.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace crp::sat {
namespace {

// Builds a fresh single-threaded, silent solver loaded with the formula.
// Returns false when adding a clause already made it unsatisfiable (CMS
// reports this for the empty clause and for top-level contradictions).
bool load(CMSat::SATSolver& s, int num_vars, const std::vector<std::vector<int>>& clauses) {
  if (num_vars < 0) throw std::invalid_argument("crp::sat: negative variable count " + std::to_string(num_vars));
  s.set_verbosity(0);
  s.set_num_threads(1);
  s.new_vars(static_cast<std::size_t>(num_vars));
  bool ok = true;
  std::vector<CMSat::Lit> lits;
  for (std::size_t i = 0; i < clauses.size(); ++i) {
    lits.clear();
    for (int l : clauses[i]) {
      const int v = std::abs(l);
      if (l == 0 || v > num_vars)
        throw std::invalid_argument("crp::sat: clause " + std::to_string(i) + " has literal " + std::to_string(l) +
                                    " outside 1.." + std::to_string(num_vars));
      lits.emplace_back(static_cast<uint32_t>(v - 1), l < 0);
    }
    if (!s.add_clause(lits)) ok = false;  // keep validating the remaining literals
  }
  return ok;
}

std::vector<bool> read_model(const CMSat::SATSolver& s, int num_vars) {
  std::vector<bool> m(static_cast<std::size_t>(num_vars) + 1, false);
  const auto& model = s.get_model();
  for (int v = 1; v <= num_vars; ++v) m[v] = (model[v - 1] == CMSat::l_True);
  return m;
}

}  // namespace

Answer solve(int num_vars, const std::vector<std::vector<int>>& clauses) {
  CMSat::SATSolver s;
  Answer a;
  if (!load(s, num_vars, clauses)) return a;
  const CMSat::lbool r = s.solve();
  if (r == CMSat::l_True) {
    a.satisfiable = true;
    a.model = read_model(s, num_vars);
  } else if (r != CMSat::l_False) {
    throw std::runtime_error("crp::sat: CryptoMiniSat returned undefined (no limit was set)");
  }
  return a;
}

std::vector<std::vector<bool>> all_models(int num_vars, const std::vector<std::vector<int>>& clauses,
                                          std::size_t limit) {
  std::vector<std::vector<bool>> out;
  CMSat::SATSolver s;
  if (!load(s, num_vars, clauses)) return out;
  std::vector<CMSat::Lit> block;
  while (out.size() < limit) {
    const CMSat::lbool r = s.solve();
    if (r == CMSat::l_False) break;
    if (r != CMSat::l_True) throw std::runtime_error("crp::sat: CryptoMiniSat returned undefined during enumeration");
    out.push_back(read_model(s, num_vars));
    if (num_vars == 0) break;  // the single empty model
    // Blocking clause: at least one variable must differ from this model.
    block.clear();
    for (int v = 1; v <= num_vars; ++v)
      block.emplace_back(static_cast<uint32_t>(v - 1), out.back()[v]);
    if (!s.add_clause(block)) break;
  }
  return out;
}

}  // namespace crp::sat
