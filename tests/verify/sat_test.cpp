// Tests of the CryptoMiniSat ground truth (verify/sat/src/sat.cpp) against an
// independent brute force: satisfiability on 2500 seeded formulas (2000
// generated MPSAT formulas and 500 unrestricted random CNFs), every
// returned model checked, and all-model enumeration compared as sets.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>
#include <crp/sat.hpp>

#include <cstdlib>
#include <random>
#include <set>

namespace {

using Clauses = std::vector<std::vector<int>>;

bool satisfies(const Clauses& cs, const std::vector<bool>& a) {
  for (const auto& c : cs) {
    bool ok = false;
    for (int l : c) ok = ok || (l > 0 ? a[l] : !a[-l]);
    if (!ok) return false;
  }
  return true;
}

// Every satisfying assignment over 1..n, by counting through 2^n.
std::vector<std::vector<bool>> brute_models(int n, const Clauses& cs) {
  std::vector<std::vector<bool>> out;
  for (unsigned long bits = 0; bits < (1ul << n); ++bits) {
    std::vector<bool> a(static_cast<std::size_t>(n) + 1, false);
    for (int v = 1; v <= n; ++v) a[v] = bits >> (v - 1) & 1;
    if (satisfies(cs, a)) out.push_back(a);
  }
  return out;
}

Clauses random_cnf(std::mt19937_64& rng, int n, int m) {
  Clauses cs;
  for (int i = 0; i < m; ++i) {
    std::vector<int> c;
    const int k = 1 + static_cast<int>(rng() % 3);
    for (int j = 0; j < k; ++j) {
      const int v = 1 + static_cast<int>(rng() % n);
      c.push_back(rng() % 2 ? v : -v);  // repeats and tautologies allowed
    }
    cs.push_back(c);
  }
  return cs;
}

}  // namespace

TEST_CASE("sat: CryptoMiniSat agrees with brute force on 2000 MPSAT formulas", "[sat]") {
  int sat = 0, unsat = 0;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    crp::mpsat::GenSpec g;
    g.vars = 1 + static_cast<int>(seed % 12);
    g.clauses = static_cast<int>(seed % 37);
    g.window = static_cast<int>(seed % 4);
    g.planted = seed % 5 == 0;
    g.seed = seed;
    const auto f = crp::mpsat::generate(g);
    const auto a = crp::sat::solve(f.num_vars, f.clauses);
    const bool brute = !brute_models(f.num_vars, f.clauses).empty();
    INFO("seed " << seed << "\n" << crp::mpsat::to_dimacs(f));
    REQUIRE(a.satisfiable == brute);
    if (a.satisfiable) {
      REQUIRE(a.model.size() == static_cast<std::size_t>(f.num_vars) + 1);
      REQUIRE(satisfies(f.clauses, a.model));
    }
    (a.satisfiable ? sat : unsat)++;
  }
  // Both answers are exercised (the set includes UNSAT-rich sizes).
  CHECK(sat > 400);
  CHECK(unsat > 400);
}

TEST_CASE("sat: agrees with brute force on 500 unrestricted random CNFs", "[sat]") {
  std::mt19937_64 rng(2024);
  for (int i = 0; i < 500; ++i) {
    const int n = 1 + i % 10;
    const Clauses cs = random_cnf(rng, n, i % 40);
    const auto a = crp::sat::solve(n, cs);
    REQUIRE(a.satisfiable == !brute_models(n, cs).empty());
    if (a.satisfiable) REQUIRE(satisfies(cs, a.model));
  }
}

TEST_CASE("sat: all models equal the brute-force model set", "[sat]") {
  std::mt19937_64 rng(77);
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const int n = 1 + static_cast<int>(seed % 9);
    Clauses cs;
    if (seed % 2) {
      crp::mpsat::GenSpec g;
      g.vars = n;
      g.clauses = static_cast<int>(seed % 11);
      g.seed = seed;
      cs = crp::mpsat::generate(g).clauses;
    } else {
      cs = random_cnf(rng, n, static_cast<int>(seed % 9));
    }
    const auto got = crp::sat::all_models(n, cs);
    const auto want = brute_models(n, cs);
    REQUIRE(std::set<std::vector<bool>>(got.begin(), got.end()) == std::set<std::vector<bool>>(want.begin(), want.end()));
    REQUIRE(got.size() == want.size());  // no model twice
  }
}

TEST_CASE("sat: limits and edge cases", "[sat]") {
  CHECK(crp::sat::all_models(4, {}).size() == 16);
  CHECK(crp::sat::all_models(4, {}, 5).size() == 5);
  CHECK(crp::sat::all_models(0, {}).size() == 1);
  CHECK(crp::sat::solve(0, {}).satisfiable);
  CHECK_FALSE(crp::sat::solve(2, {{}}).satisfiable);  // the empty clause
  CHECK(crp::sat::all_models(2, {{1}, {-1}}).empty());
  CHECK_THROWS(crp::sat::solve(2, {{3}}));
  CHECK_THROWS(crp::sat::solve(2, {{0}}));
}
