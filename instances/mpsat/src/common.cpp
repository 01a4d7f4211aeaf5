// Shared helpers of the MPSAT module: order positions, the leg view of a
// clause and the compatibility rule 4 of the spec (non-crossing clauses on
// one side of the variable line, paper Section 4.1 and Fig. 4), plus a
// portable seeded random source for the generators.
#include "internal.hpp"

#include <algorithm>
#include <cstdlib>

namespace crp::mpsat {
namespace detail {

std::vector<int> positions(const Formula& f) {
  std::vector<int> pos(static_cast<std::size_t>(std::max(f.num_vars, 0)) + 1, -1);
  if (f.order.empty()) {
    for (int v = 1; v <= f.num_vars; ++v) pos[v] = v - 1;
  } else {
    for (std::size_t p = 0; p < f.order.size(); ++p) pos[f.order[p]] = static_cast<int>(p);
  }
  return pos;
}

std::vector<Legs> clause_legs(const Formula& f) {
  const auto pos = positions(f);
  std::vector<Legs> out(f.clauses.size());
  for (std::size_t i = 0; i < f.clauses.size(); ++i) {
    out[i].positive = f.clauses[i].empty() || f.clauses[i][0] > 0;
    for (int l : f.clauses[i]) out[i].at.push_back(pos[std::abs(l)]);
    std::sort(out[i].at.begin(), out[i].at.end());
  }
  return out;
}

bool in_bounded_gap(const Legs& a, const Legs& b) {
  for (std::size_t g = 0; g + 1 < b.at.size(); ++g)
    if (b.at[g] <= a.lo() && a.hi() <= b.at[g + 1]) return true;
  return false;
}

std::uint64_t Rng::below(std::uint64_t n) {
  // Rejection sampling removes the modulo bias.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do x = gen();
  while (x >= limit);
  return x % n;
}

double Rng::unit() { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }

}  // namespace detail

std::vector<int> leg_positions(const Formula& f, std::size_t clause) {
  const auto pos = detail::positions(f);
  std::vector<int> at;
  for (int l : f.clauses.at(clause)) {
    const int v = std::abs(l);
    if (v < 1 || v > f.num_vars)
      throw InputError("leg_positions: clause " + std::to_string(clause + 1) + " has variable " +
                       std::to_string(v) + " outside 1.." + std::to_string(f.num_vars));
    at.push_back(pos[v]);
  }
  std::sort(at.begin(), at.end());
  return at;
}

bool compatible(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.empty() || b.empty()) return true;
  // Unbounded gaps: one span entirely left or right of the other
  // (touching at one variable is allowed).
  if (a.back() <= b.front() || b.back() <= a.front()) return true;
  auto inside = [](const std::vector<int>& x, const std::vector<int>& y) {
    for (std::size_t g = 0; g + 1 < y.size(); ++g)
      if (y[g] <= x.front() && x.back() <= y[g + 1]) return true;
    return false;
  };
  return inside(a, b) || inside(b, a);
}

}  // namespace crp::mpsat
