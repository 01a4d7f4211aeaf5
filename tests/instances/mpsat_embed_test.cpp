// Tests of the MPSAT embedding (paper Section 4.1, Fig. 4; Section 4.3's
// leftmost connections): the Fig. 4 leg orders given in the paper, the tie
// rules, and, on every small formula and many random ones, an independent
// geometric check that bars at the computed heights with legs in the computed
// order draw without any crossing and that heights are exact nesting depths.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>

#include <algorithm>
#include <cstdlib>
#include <map>

using namespace crp::mpsat;

namespace {

Formula fig4() { return parse("p cnf 5 5\n1 2 0\n1 3 4 0\n1 4 5 0\n-1 -2 -3 0\n-3 -4 -5 0\n"); }

// A drawing rebuilt from the embedding alone: leg x = 1000 * position + slot
// (slots 0..k-1 left to right at a variable), bar y = height.
struct Drawing {
  std::vector<double> lo, hi;                  // bar x-range per clause
  std::vector<std::vector<double>> leg_x;      // per clause
};

Drawing draw(const Formula& f, const Embedding& e) {
  Drawing d;
  const std::size_t m = f.clauses.size();
  d.lo.assign(m, 1e9);
  d.hi.assign(m, -1e9);
  d.leg_x.assign(m, {});
  for (int side = 0; side < 2; ++side)
    for (int v = 1; v <= f.num_vars; ++v) {
      const auto& legs = side ? e.pos_legs[v] : e.neg_legs[v];
      for (std::size_t i = 0; i < legs.size(); ++i) {
        const double x = 1000.0 * e.position[v] + static_cast<double>(i);
        d.leg_x[legs[i]].push_back(x);
        d.lo[legs[i]] = std::min(d.lo[legs[i]], x);
        d.hi[legs[i]] = std::max(d.hi[legs[i]], x);
      }
    }
  return d;
}

// Fails the test (with the formula) if the drawing has a crossing, if a leg
// list is not exactly the clauses touching that variable, or if a height is
// not 1 + the largest height drawn inside that clause.
void check_embedding(const Formula& f) {
  INFO(to_dimacs(f));
  const Embedding e = embed(f);
  const std::size_t m = f.clauses.size();
  REQUIRE(e.height.size() == m);
  REQUIRE(e.pos_legs.size() == static_cast<std::size_t>(f.num_vars) + 1);
  // Leg lists hold exactly the touching clauses of that sign.
  for (int v = 1; v <= f.num_vars; ++v) {
    std::vector<int> want_pos, want_neg;
    for (std::size_t c = 0; c < m; ++c)
      for (int l : f.clauses[c])
        if (std::abs(l) == v) (l > 0 ? want_pos : want_neg).push_back(static_cast<int>(c));
    auto got_pos = e.pos_legs[v], got_neg = e.neg_legs[v];
    std::sort(got_pos.begin(), got_pos.end());
    std::sort(got_neg.begin(), got_neg.end());
    REQUIRE(got_pos == want_pos);
    REQUIRE(got_neg == want_neg);
    REQUIRE(e.leftmost_pos[v] == (e.pos_legs[v].empty() ? -1 : e.pos_legs[v].front()));
    REQUIRE(e.leftmost_neg[v] == (e.neg_legs[v].empty() ? -1 : e.neg_legs[v].front()));
  }
  const Drawing d = draw(f, e);
  for (std::size_t c = 0; c < m; ++c) {
    REQUIRE(e.positive[c] == (f.clauses[c][0] > 0));
    int want = 1;
    for (std::size_t o = 0; o < m; ++o) {
      if (o == c || e.positive[o] != e.positive[c]) continue;
      // Bar of c against each leg of o: a leg under the bar x-range must
      // end below it (o drawn inside c).
      for (double x : d.leg_x[o])
        if (x > d.lo[c] && x < d.hi[c]) REQUIRE(e.height[o] < e.height[c]);
      // Bars of equal height must not overlap.
      if (e.height[o] == e.height[c]) REQUIRE((d.hi[o] < d.lo[c] || d.hi[c] < d.lo[o]));
      // o is drawn inside c iff its x-range is inside c's.
      if (d.lo[o] > d.lo[c] && d.hi[o] < d.hi[c]) want = std::max(want, e.height[o] + 1);
    }
    REQUIRE(e.height[c] == want);
  }
}

}  // namespace

TEST_CASE("embed: Fig. 4 leg orders and leftmost connections as in the paper", "[mpsat][embed]") {
  const Embedding e = embed(fig4());
  CHECK(e.position == std::vector<int>{-1, 0, 1, 2, 3, 4});
  CHECK(e.positive == std::vector<bool>{true, true, true, false, false});
  CHECK(e.height == std::vector<int>{1, 2, 3, 1, 1});
  // Section 4.3: at x1 the positive legs are c3, c2, c1 from left to right.
  CHECK(e.pos_legs[1] == std::vector<int>{2, 1, 0});
  CHECK(e.leftmost_pos[1] == 2);
  CHECK(e.pos_legs[4] == std::vector<int>{1, 2});
  CHECK(e.leftmost_pos[4] == 1);
  CHECK(e.pos_legs[5] == std::vector<int>{2});
  CHECK(e.leftmost_pos[5] == 2);
  CHECK(e.pos_legs[3] == std::vector<int>{1});
  // Negative side, same left-to-right convention: at x3, c4 ends and c5 starts.
  CHECK(e.neg_legs[3] == std::vector<int>{3, 4});
  CHECK(e.leftmost_neg[3] == 3);
  CHECK(e.leftmost_neg[1] == 3);
  CHECK(e.leftmost_neg[5] == 4);
  check_embedding(fig4());
}

TEST_CASE("embed: tie rules (duplicates, equal spans, unit clauses)", "[mpsat][embed]") {
  SECTION("duplicate 2-clauses: the lower index is inner") {
    const auto e = embed(parse("p cnf 2 2\n1 2 0\n1 2 0\n"));
    CHECK(e.height == std::vector<int>{1, 2});
    CHECK(e.pos_legs[1] == std::vector<int>{1, 0});  // left end: outer first
    CHECK(e.pos_legs[2] == std::vector<int>{0, 1});  // right end: inner first
  }
  SECTION("same span, 3 legs inside 2 legs") {
    const auto e = embed(parse("p cnf 3 2\n-1 -2 -3 0\n-1 -3 0\n"));
    CHECK(e.height == std::vector<int>{1, 2});
    CHECK(e.neg_legs[1] == std::vector<int>{1, 0});
    CHECK(e.neg_legs[3] == std::vector<int>{0, 1});
    CHECK(e.leftmost_neg[1] == 1);
    CHECK(e.leftmost_neg[2] == 0);
  }
  SECTION("unit clauses sit after clauses ending there, before a middle leg, before clauses starting there") {
    const auto e = embed(parse("p cnf 5 6\n1 3 5 0\n3 0\n2 3 0\n3 4 0\n3 0\n1 2 0\n"));
    CHECK(e.pos_legs[3] == std::vector<int>{2, 1, 4, 0, 3});
    CHECK(e.height[1] == 1);
    CHECK(e.height[4] == 1);
    CHECK(e.height[0] == 2);
    const auto g = embed(parse("p cnf 2 2\n1 2 0\n2 0\n"));
    CHECK(g.pos_legs[2] == std::vector<int>{0, 1});
    CHECK(g.height == std::vector<int>{1, 1});  // the unit is beside, not inside
  }
  SECTION("unused variables") {
    const auto e = embed(parse("p cnf 4 1\n1 4 0\n"));
    CHECK(e.pos_legs[2].empty());
    CHECK(e.neg_legs[2].empty());
    CHECK(e.leftmost_pos[2] == -1);
    CHECK(e.leftmost_neg[4] == -1);
    CHECK(e.leftmost_pos[4] == 0);
  }
}

TEST_CASE("embed: follows the order line", "[mpsat][embed]") {
  // Fig. 4 with x2 and x5 swapped in the order: relabelled, same drawing.
  const auto f = parse("c mpsat-order 1 5 3 4 2\np cnf 5 5\n1 5 0\n1 3 4 0\n1 4 2 0\n-1 -5 -3 0\n-3 -4 -2 0\n");
  const auto e = embed(f);
  const auto r = embed(fig4());
  CHECK(e.position == std::vector<int>{-1, 0, 4, 2, 3, 1});
  CHECK(e.height == r.height);
  const int relabel[6] = {0, 1, 5, 3, 4, 2};
  for (int v = 1; v <= 5; ++v) {
    CHECK(e.pos_legs[relabel[v]] == r.pos_legs[v]);
    CHECK(e.neg_legs[relabel[v]] == r.neg_legs[v]);
  }
}

TEST_CASE("embed: planar drawing and exact heights on every formula up to 4 variables, 3 clauses", "[mpsat][embed]") {
  const auto all = enumerate(4, 3);
  REQUIRE(all.size() > 1000);
  for (const auto& f : all) check_embedding(f);
}

TEST_CASE("embed: planar drawing and exact heights on 400 generated formulas", "[mpsat][embed]") {
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    GenSpec g;
    g.vars = 2 + static_cast<int>(seed % 30);
    g.clauses = static_cast<int>(seed % 50);
    g.window = static_cast<int>(seed % 5);
    g.random_order = seed % 2 == 0;
    g.seed = seed;
    check_embedding(generate(g));
  }
}

TEST_CASE("embed: rejects an invalid formula", "[mpsat][embed]") {
  Formula f;
  f.num_vars = 4;
  f.clauses = {{1, 3}, {2, 4}};
  CHECK_THROWS_AS(embed(f), crp::InputError);
}
