// Cross-checks spec rule 4 (compatibility: the span of one clause lies in a
// single gap of the other) against its geometric meaning in the paper's
// Fig. 4 drawing style: two same-side clauses are compatible iff they can be
// drawn as bars with vertical legs, for SOME heights and SOME left-to-right
// order of the legs at shared variables, without any crossing. Brute force
// over all pairs of clauses on 6 variables.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>

#include <algorithm>

namespace {

struct Bar {
  std::vector<double> legs;  // x of each leg
  int h;
  double lo() const { return *std::min_element(legs.begin(), legs.end()); }
  double hi() const { return *std::max_element(legs.begin(), legs.end()); }
};

bool crossing_free(const Bar& a, const Bar& b) {
  for (const auto* p : {&a, &b}) {
    const Bar& c = *p;
    const Bar& o = p == &a ? b : a;
    for (double x : o.legs)
      if (x > c.lo() && x < c.hi() && o.h >= c.h) return false;
  }
  if (a.h == b.h && !(a.hi() < b.lo() || b.hi() < a.lo())) return false;
  return true;
}

bool drawable(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> shared;
  for (int p : a)
    if (std::find(b.begin(), b.end(), p) != b.end()) shared.push_back(p);
  for (int mask = 0; mask < (1 << shared.size()); ++mask)
    for (auto [ha, hb] : {std::pair{1, 2}, std::pair{2, 1}, std::pair{1, 1}}) {
      Bar A{{}, ha}, B{{}, hb};
      for (int p : a) A.legs.push_back(1000.0 * p);
      for (int p : b) B.legs.push_back(1000.0 * p);
      // At a shared variable, one of the two legs is shifted right.
      for (std::size_t s = 0; s < shared.size(); ++s) {
        Bar& right = (mask >> s & 1) ? A : B;
        const auto& pos = &right == &A ? a : b;
        right.legs[std::find(pos.begin(), pos.end(), shared[s]) - pos.begin()] += 1;
      }
      if (crossing_free(A, B)) return true;
    }
  return false;
}

}  // namespace

TEST_CASE("rule 4 equals crossing-free drawability for every pair on 6 variables", "[mpsat][rule4]") {
  std::vector<std::vector<int>> cand;  // sorted positions, sizes 1..3
  for (int mask = 1; mask < 64; ++mask) {
    std::vector<int> c;
    for (int p = 0; p < 6; ++p)
      if (mask >> p & 1) c.push_back(p);
    if (c.size() <= 3) cand.push_back(c);
  }
  int compatible_pairs = 0, crossing_pairs = 0;
  for (std::size_t i = 0; i < cand.size(); ++i)
    for (std::size_t j = i; j < cand.size(); ++j) {
      const bool rule = crp::mpsat::compatible(cand[i], cand[j]);
      INFO("clause legs " << i << " and " << j);
      REQUIRE(rule == crp::mpsat::compatible(cand[j], cand[i]));
      REQUIRE(rule == drawable(cand[i], cand[j]));
      (rule ? compatible_pairs : crossing_pairs)++;
    }
  CHECK(crossing_pairs > 100);  // the check sees both answers
  CHECK(compatible_pairs > 100);
}
