// Tests of the MPSAT generators (paper Section 4.1 instances for the
// reduction): always valid, deterministic in the seed, honouring the size
// mix and the window, planted formulas satisfied by their written
// assignment, and the documented UNSAT-rich settings of docs/mpsat.md
// reaching at least 30% UNSAT over 1000 seeds (decided by CryptoMiniSat).
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>
#include <crp/sat.hpp>

#include <cstdlib>

using namespace crp::mpsat;

namespace {
bool satisfies(const Formula& f, const std::vector<bool>& a) {
  for (const auto& c : f.clauses) {
    bool ok = false;
    for (int l : c) ok = ok || (l > 0 ? a[l] : !a[-l]);
    if (!ok) return false;
  }
  return true;
}
}  // namespace

TEST_CASE("generate: valid, round-trips, deterministic", "[mpsat][gen]") {
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    GenSpec g;
    g.vars = 1 + static_cast<int>(seed % 60);
    g.clauses = static_cast<int>(seed % 90);
    g.window = static_cast<int>(seed % 4);
    g.random_order = seed % 3 == 0;
    g.seed = seed;
    const Formula f = generate(g);
    REQUIRE(f.num_vars == g.vars);
    REQUIRE(static_cast<int>(f.clauses.size()) == g.clauses);
    const std::string text = to_dimacs(f);
    const Formula back = parse(text);  // validates every rule
    REQUIRE(back.clauses == f.clauses);
    REQUIRE(to_dimacs(generate(g)) == text);
  }
  GenSpec a, b;
  a.vars = b.vars = 20;
  a.clauses = b.clauses = 30;
  b.seed = a.seed + 1;
  CHECK(to_dimacs(generate(a)) != to_dimacs(generate(b)));
}

TEST_CASE("generate: size mix and window", "[mpsat][gen]") {
  GenSpec g;
  g.vars = 40;
  g.clauses = 200;
  g.p1 = 1;
  g.p2 = g.p3 = 0;
  for (const auto& c : generate(g).clauses) REQUIRE(c.size() == 1);
  g.p1 = 0;
  g.p2 = 1;
  for (const auto& c : generate(g).clauses) REQUIRE(c.size() == 2);
  // Mostly 3-clauses with a short window on a long line: few shrink.
  g.p2 = 0;
  g.p3 = 1;
  g.window = 3;
  g.clauses = 30;
  GenReport rep;
  const auto f = generate(g, &rep);
  int threes = 0;
  for (std::size_t i = 0; i < f.clauses.size(); ++i) {
    const auto legs = leg_positions(f, i);
    REQUIRE(legs.back() - legs.front() <= 3);
    threes += f.clauses[i].size() == 3;
  }
  CHECK(threes + rep.shrunk == 30);
  CHECK(threes >= 20);
  // No weight on size 1: no unit clauses (the unit-free UNSAT-rich setting).
  g.p1 = 0;
  g.p2 = 0.6;
  g.p3 = 0.4;
  g.window = 2;
  g.vars = 12;
  g.clauses = 50;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    g.seed = seed;
    for (const auto& c : generate(g).clauses) REQUIRE(c.size() >= 2);
  }
  // Fewer than 3 variables: sizes are capped, never an invalid clause.
  g.vars = 2;
  for (const auto& c : generate(g).clauses) REQUIRE(c.size() <= 2);
}

TEST_CASE("generate: bad specs are usage errors", "[mpsat][gen]") {
  GenSpec g;
  g.vars = 0;
  CHECK_THROWS_AS(generate(g), crp::UsageError);
  g.vars = 3;
  g.clauses = -1;
  CHECK_THROWS_AS(generate(g), crp::UsageError);
  g.clauses = 3;
  g.p1 = g.p2 = g.p3 = 0;
  CHECK_THROWS_AS(generate(g), crp::UsageError);
  g.p1 = -1;
  CHECK_THROWS_AS(generate(g), crp::UsageError);
}

TEST_CASE("generate: planted formulas are satisfied by the planted assignment", "[mpsat][gen]") {
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    GenSpec g;
    g.vars = 1 + static_cast<int>(seed % 80);
    g.clauses = 3 * g.vars + static_cast<int>(seed % 7);
    g.planted = true;
    g.window = static_cast<int>(seed % 3);
    g.random_order = seed % 2 == 1;
    g.seed = seed;
    GenReport rep;
    const auto f = generate(g, &rep);
    REQUIRE(rep.planted.size() == static_cast<std::size_t>(g.vars) + 1);
    REQUIRE(satisfies(f, rep.planted));
  }
  // Large instances stay fast and have a known answer.
  GenSpec big;
  big.vars = 300;
  big.clauses = 900;
  big.planted = true;
  big.seed = 7;
  GenReport rep;
  const auto f = generate(big, &rep);
  CHECK(satisfies(f, rep.planted));
  CHECK(crp::sat::solve(f.num_vars, f.clauses).satisfiable);
}

TEST_CASE("generate: the documented UNSAT-rich settings give >= 30% UNSAT over 1000 seeds", "[mpsat][gen]") {
  struct Setting {
    int vars, clauses, window;
    double p1, p2, p3;
  };
  // docs/mpsat.md, "Measured SAT/UNSAT mix".
  for (const Setting s : {Setting{10, 30, 0, 0.1, 0.3, 0.6}, Setting{12, 50, 2, 0.0, 0.6, 0.4}}) {
    int unsat = 0;
    for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
      GenSpec g;
      g.vars = s.vars;
      g.clauses = s.clauses;
      g.window = s.window;
      g.p1 = s.p1;
      g.p2 = s.p2;
      g.p3 = s.p3;
      g.seed = seed;
      const auto f = generate(g);
      unsat += !crp::sat::solve(f.num_vars, f.clauses).satisfiable;
    }
    INFO("vars=" << s.vars << " clauses=" << s.clauses << " unsat=" << unsat);
    CHECK(unsat >= 300);
    CHECK(unsat <= 700);  // and both sides stay well represented
  }
}
