// Internal helpers shared by the MPSAT translation units (reader, validator,
// embedding, generators, enumerator, renderer): the variable-to-position map
// of the order line and the leg view of a clause (paper Section 4.1: the
// variables lie on a line; a clause touches it at the positions of its
// variables). Not part of the public header.
#pragma once

#include <crp/mpsat.hpp>

#include <random>
#include <string>
#include <vector>

namespace crp::mpsat::detail {

// pos[v] for v in 1..N (index 0 unused); an empty order means identity.
// Assumes the order (if any) is a permutation of 1..N.
std::vector<int> positions(const Formula& f);

// A clause as seen by the embedding: side and sorted leg positions.
struct Legs {
  bool positive = true;
  std::vector<int> at;  // sorted positions
  int lo() const { return at.front(); }
  int hi() const { return at.back(); }
};
std::vector<Legs> clause_legs(const Formula& f);  // f must be valid

// Raw spec relation: the span of `a` lies inside a single BOUNDED gap of
// `b` (between two consecutive legs of b).
bool in_bounded_gap(const Legs& a, const Legs& b);

// Throws InputError naming the broken rule. `lines[i]` is the file line of
// clause i (empty when the formula was built in code); `p_line` the line of
// the p line (0 if none); `where` a "file:" prefix or "".
void validate_located(const Formula& f, const std::vector<int>& lines, int p_line, const std::string& where);

// Deterministic integers from a seeded mt19937_64 (whose output sequence is
// fixed by the C++ standard, unlike std::uniform_int_distribution).
struct Rng {
  std::mt19937_64 gen;
  explicit Rng(std::uint64_t seed) : gen(seed) {}
  std::uint64_t below(std::uint64_t n);  // uniform in [0, n), n > 0
  double unit();                          // uniform in [0, 1)
};

}  // namespace crp::mpsat::detail
