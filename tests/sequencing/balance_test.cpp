// Tests of the balance bound (sequencing/src/balance.cpp, docs/solvers.md
// "Balance bound"). The test computes the bound's exact value itself, by
// brute force: every choice of one option per remaining object, and the
// cheapest travel for the route's degrees by shipping one unit at a time
// (memoised), with no code from the solver. Then: the solver's value equals
// it whenever it is below theta, never exceeds it, and never exceeds the
// exact cost to go; it is strictly tighter than the other bounds where the
// fractional relaxation splits an object; and astar with it proves the hard
// random family's optimum within a small counted budget.
#include "../../sequencing/src/exact_common.hpp"  // white-box: BalanceBound, BoundModel

#include "cost_to_go.hpp"
#include "solve_helpers.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <vector>

namespace {

using crp_test::kInfD;

// Cheapest shipping of the supplies s (sum 0) on the metric T, one unit at a
// time from any source to any sink.
struct Shipping {
  const std::vector<std::vector<double>>& T;
  std::map<std::vector<int>, double> memo;
  double operator()(std::vector<int> s) {
    int from = -1;
    for (int x = 0; x < static_cast<int>(s.size()); ++x)
      if (s[x] > 0) from = x;
    if (from < 0) return 0.0;
    const auto hit = memo.find(s);
    if (hit != memo.end()) return hit->second;
    double best = kInfD;
    for (int y = 0; y < static_cast<int>(s.size()); ++y) {
      if (s[y] >= 0) continue;
      std::vector<int> t = s;
      --t[from];
      ++t[y];
      best = std::min(best, T[from][y] + (*this)(t));
    }
    return memo[s] = best;
  }
};

// The balance value of (mask, exit), by enumeration.
double brute_balance(const crp::Instance& in, const std::vector<std::vector<double>>& T, unsigned mask, int exit) {
  const int n = static_cast<int>(in.objects.size()), E = static_cast<int>(in.exits.size());
  std::vector<int> rem;
  for (int k = 0; k < n; ++k)
    if (!((mask >> k) & 1)) rem.push_back(k);
  Shipping ship{T, {}};
  double best = kInfD;
  std::vector<int> pick(rem.size(), 0);
  while (true) {
    std::vector<int> d(E, 0);
    double c = 0.0;
    for (std::size_t i = 0; i < rem.size(); ++i) {
      const auto& o = in.objects[rem[i]].options[pick[i]];
      d[o.enter] += 1;
      d[o.leave] -= 1;
      c += o.cost;
    }
    for (int z = 0; z < E; ++z) {
      std::vector<int> s(E);
      for (int x = 0; x < E; ++x) s[x] = (x == exit) - (x == z) - d[x];
      best = std::min(best, c + ship(s));
    }
    std::size_t i = 0;
    while (i < rem.size() && ++pick[i] == static_cast<int>(in.objects[rem[i]].options.size())) pick[i++] = 0;
    if (i == rem.size()) break;
  }
  return best;
}

}  // namespace

TEST_CASE("the balance bound is its brute-force value below theta, and never above the exact cost to go") {
  long long states = 0, capped = 0;
  int tighter = 0;
  for (std::uint64_t seed = 1; seed <= 180; ++seed) {
    const crp::Instance in = crp_test::instance(seed);
    const crp::AbstractProblem p(in);
    const int n = p.num_objects(), E = p.num_exits();
    if (E < 2) continue;
    crp_test::CostToGo opt(in);
    const crp::exact::BalanceBound bal(p);
    const crp::exact::BoundModel b3(p, crp::exact::kBoundLandmarks);
    const std::vector<double> zero(E, 0.0);
    bool seed_tighter = false;
    for (unsigned mask = 0; mask < (1u << n); ++mask) {
      const crp::ObjectSet s = crp_test::set_of(mask, n);
      for (int e = 0; e < E; ++e) {
        const double v = opt(mask, e);
        if (v == kInfD) continue;
        ++states;
        const double exact = brute_balance(in, opt.T, mask, e);
        INFO("seed=" << seed << " mask=" << mask << " exit=" << e << " opt=" << v << " balance=" << exact);
        REQUIRE(exact <= v + 1e-9);  // the relaxation itself (the test's own check of the docs' proof)
        for (const double* pi : {b3.root_potentials().data(), zero.data()})
          for (const double theta : {kInfD, v + 1.0, v, 0.5 * v}) {
            const double got = bal.value(s, e, pi, theta);
            INFO("theta=" << theta << " got=" << got);
            CHECK(got <= exact + 1e-9);
            if (exact < theta) CHECK(got == Approx(exact).margin(1e-9));
            else ++capped;
          }
        if (exact > b3.lower_bound(s, e) + 1e-6) seed_tighter = true;
      }
    }
    tighter += seed_tighter;
  }
  CHECK(states > 3000);
  CHECK(capped > 1000);
  CHECK(tighter >= 10);  // instances where it beats every other level somewhere
}

TEST_CASE("an object split in halves: the fractional bound pays 7, the balance bound the optimum 8") {
  // Exits A (start) and B, travel 2. p: B -> A for 4, or A -> B for 2. q: A
  // -> B for 4. Any plan pays 8 (q and p's jump back, or both jumps out and
  // 2 of travel back). The robot-flow relaxation takes half of each of p's
  // options and pays 7; the exit-visiting bound pays 6.
  crp::Instance in;
  in.name = "split";
  in.exits = {"A", "B"};
  in.exit_travel = {{0, 2}, {2, 0}};
  crp::Object pp, q;
  pp.name = "p";
  pp.options = {crp::Option{1, 0, 4.0, {}}, crp::Option{0, 1, 2.0, {}}};
  q.name = "q";
  q.options = {crp::Option{0, 1, 4.0, {}}};
  in.objects = {pp, q};
  const crp::AbstractProblem p(in);
  const crp::ObjectSet none(2);
  const crp::exact::BoundModel b3(p, crp::exact::kBoundLandmarks);
  CHECK(crp::exact::BoundModel(p, crp::exact::kBoundExits).lower_bound(none, 0) == Approx(6.0));
  CHECK(b3.lower_bound(none, 0) <= 7.0 + 1e-9);
  CHECK(b3.lower_bound(none, 0) >= 6.5);
  CHECK(crp::exact::BalanceBound(p).value(none, 0, b3.root_potentials().data(), kInfD) == Approx(8.0));
  CHECK(crp_test::CostToGo(in)(0u, 0) == Approx(8.0));
}

TEST_CASE("the hard random family: with the balance bound astar proves the optimum in a counted budget") {
  // docs/performance.md: these chains of jumps with no travel left a plateau
  // of states a few hundredths under the optimum for every other bound.
  int proved_with = 0, proved_without = 0;
  for (const int n : {40, 50}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      crp::RandomSpec s = crp::random_preset("hard");
      s.objects = n;
      s.seed = seed;
      const crp::Instance in = crp::random_instance(s);
      const crp::AbstractProblem p(in);
      crp::Limits lim;
      lim.max_expansions = 40000;
      const auto with = crp_test::run(p, "astar", lim);
      const auto without = crp_test::run(p, "astar:balance=0", lim);
      INFO("n=" << n << " seed=" << seed);
      if (with.status == crp::Status::optimal) ++proved_with;
      if (without.status == crp::Status::optimal) ++proved_without;
      if (with.status == crp::Status::optimal && without.status == crp::Status::optimal)
        CHECK(crp_test::close(with.cost, without.cost));
      CHECK(with.lower_bound <= with.cost + 1e-9);
      if (without.status == crp::Status::optimal) CHECK(with.cost <= without.cost + 1e-9);
    }
  }
  CHECK(proved_with == 10);
  CHECK(proved_without <= 6);
}
