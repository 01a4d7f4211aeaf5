// Tests of the exact solvers' bounds (sequencing/src/exit_bound.cpp,
// docs/solvers.md "Bounds"): at every reachable state of small random
// instances, every bound level, from scratch and incrementally from the
// parent's frame, is never above the exact cost to go, which the test
// computes itself by memoised recursion over (removed set, exit) from the
// Instance data alone. The potentials stay feasible, and the potential bound
// and the requirement landmarks are strictly tighter on the instances they
// were built for.
#include "../../sequencing/src/exact_common.hpp"  // white-box: BoundModel

#include "bound_check.hpp"
#include "cost_to_go.hpp"

#include <catch2/catch.hpp>

#include <vector>

using crp_test::check_frame;
using crp_test::CostToGo;
using crp_test::instance;
using crp_test::kInfD;
using crp_test::object;
using crp_test::set_of;

TEST_CASE("every bound level, from scratch and from the parent's frame, is below the exact cost to go") {
  long long states = 0, successors = 0;
  int tighter = 0, tighter_lm = 0;
  for (std::uint64_t seed = 1; seed <= 180; ++seed) {
    const crp::Instance in = instance(seed);
    const crp::AbstractProblem p(in);
    CostToGo opt(in);
    const int n = p.num_objects(), E = p.num_exits();
    const crp::exact::BoundModel b0(p, crp::exact::kBoundSimple), b1(p, crp::exact::kBoundExits),
        b2(p, crp::exact::kBoundPotentials), b3(p, crp::exact::kBoundLandmarks);
    const crp::ObjectSet none(n);
    if (b2.lower_bound(none, p.start()) > b1.lower_bound(none, p.start()) + 1e-9) ++tighter;
    if (b3.lower_bound(none, p.start()) > b2.lower_bound(none, p.start()) + 1e-9) ++tighter_lm;
    CHECK(b3.lower_bound(none, p.start()) >= b2.lower_bound(none, p.start()) - 1e-9);
    for (unsigned mask = 0; mask < (1u << n); ++mask) {
      const crp::ObjectSet s = set_of(mask, n);
      for (int e = 0; e < E; ++e) {
        const double v = opt(mask, e);
        if (v == kInfD) continue;
        ++states;
        for (const auto* b : {&b0, &b1, &b2, &b3}) {
          INFO("seed=" << seed << " mask=" << mask << " exit=" << e << " opt=" << v);
          CHECK(b->lower_bound(s, e) <= v + 1e-9);
          successors += check_frame(p, *b, s, mask, e, opt);
        }
      }
    }
  }
  CHECK(states > 5000);
  CHECK(successors > 10000);
  CHECK(tighter >= 20);     // the potentials pay for routes that come back
  CHECK(tighter_lm >= 20);  // the landmarks pay for requirements
}

TEST_CASE("the root potentials are feasible: pi_x - pi_y <= travel*(x, y)") {
  int nonzero = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const crp::Instance in = instance(seed);
    const crp::AbstractProblem p(in);
    const crp::exact::BoundModel b(p, crp::exact::kBoundPotentials);
    const auto& pi = b.root_potentials();
    REQUIRE(static_cast<int>(pi.size()) == p.num_exits());
    bool any = false;
    for (int x = 0; x < p.num_exits(); ++x)
      for (int y = 0; y < p.num_exits(); ++y) {
        CHECK(pi[x] - pi[y] <= p.travel(x, y) + 1e-9);
        any = any || pi[x] != 0.0;
      }
    nonzero += any;
  }
  CHECK(nonzero >= 10);
}

TEST_CASE("a route forced back again and again: the potential bound is exact, the exit bound is not") {
  // Four objects, each removable only by entering at L and leaving at R
  // (cost 1); travel L-R is 5. The robot starts at L: it must come back
  // from R three times, so OPT = 4 + 3 * 5 = 19. The exit-visiting bound
  // sees one visit of L and R: 4 + 0.
  crp::Instance in;
  in.name = "back-and-forth";
  in.exits = {"L", "R"};
  in.exit_travel = {{0, 5}, {5, 0}};
  for (int k = 0; k < 4; ++k) {
    crp::Object o;
    o.name = "o" + std::to_string(k);
    o.options.push_back(crp::Option{0, 1, 1.0, {}});
    in.objects.push_back(o);
  }
  const crp::AbstractProblem p(in);
  const crp::ObjectSet none(4);
  CHECK(crp::exact::BoundModel(p, crp::exact::kBoundExits).lower_bound(none, 0) == Approx(4.0));
  CHECK(crp::exact::BoundModel(p, crp::exact::kBoundPotentials).lower_bound(none, 0) == Approx(19.0));
  CHECK(CostToGo(in)(0u, 0) == Approx(19.0));
}

TEST_CASE("a requirement cycle: the landmarks pay for breaking it, the other levels do not") {
  // One exit. G's cheap option needs L gone, L's cheap option needs G gone;
  // each costs 10 alone. OPT = 10 + 1: one of them is removed the dear way.
  crp::Instance in;
  in.name = "cycle";
  in.exits = {"M"};
  in.exit_travel = {{0}};
  in.objects.push_back(object("G", {crp::Option{0, 0, 10.0, {}}, crp::Option{0, 0, 1.0, {1}}}));
  in.objects.push_back(object("L", {crp::Option{0, 0, 1.0, {0}}, crp::Option{0, 0, 10.0, {}}}));
  const crp::AbstractProblem p(in);
  const crp::ObjectSet none(2);
  CHECK(crp::exact::BoundModel(p, crp::exact::kBoundPotentials).lower_bound(none, 0) == Approx(2.0));
  CHECK(crp::exact::BoundModel(p, crp::exact::kBoundLandmarks).lower_bound(none, 0) == Approx(11.0));
  CHECK(CostToGo(in)(0u, 0) == Approx(11.0));
  // From the frame: with G gone next, the cycle is broken (L costs 1).
  const crp::exact::BoundModel b(p, crp::exact::kBoundLandmarks);
  crp::exact::BoundFrame f;
  b.prepare(none, 0, f);
  CHECK(b.successor(f, 0, 0, 0) == Approx(1.0));
}

TEST_CASE("Lemma 1 in miniature: the inner handle needs every purple, a purple needs a literal object") {
  // Exits M (start) and S, travel 50. cap: inner (M, 0, needs P1 P2) or
  // outer (S, 100). P_i: (M, 0, needs G_i). G_i: far end (M, 4) or cheap
  // (M, 0, needs lime_i). lime_i: inner (M, 0, needs G_i) or outer (S, 0,
  // needs cap). So before the cap each G_i pays 4: OPT = 8 (never visit S).
  crp::Instance in;
  in.name = "lemma1-mini";
  in.exits = {"M", "S"};
  in.exit_travel = {{0, 50}, {50, 0}};
  // 0 cap, 1 P1, 2 P2, 3 G1, 4 G2, 5 lime1, 6 lime2
  in.objects.push_back(object("cap", {crp::Option{0, 0, 0.0, {1, 2}}, crp::Option{1, 1, 100.0, {}}}));
  in.objects.push_back(object("P1", {crp::Option{0, 0, 0.0, {3}}}));
  in.objects.push_back(object("P2", {crp::Option{0, 0, 0.0, {4}}}));
  in.objects.push_back(object("G1", {crp::Option{0, 0, 4.0, {}}, crp::Option{0, 0, 0.0, {5}}}));
  in.objects.push_back(object("G2", {crp::Option{0, 0, 4.0, {}}, crp::Option{0, 0, 0.0, {6}}}));
  in.objects.push_back(object("lime1", {crp::Option{0, 0, 0.0, {3}}, crp::Option{1, 1, 0.0, {0}}}));
  in.objects.push_back(object("lime2", {crp::Option{0, 0, 0.0, {4}}, crp::Option{1, 1, 0.0, {0}}}));
  const crp::AbstractProblem p(in);
  const crp::ObjectSet none(7);
  CHECK(crp::exact::BoundModel(p, crp::exact::kBoundPotentials).lower_bound(none, 0) == Approx(0.0));
  CHECK(crp::exact::BoundModel(p, crp::exact::kBoundLandmarks).lower_bound(none, 0) == Approx(8.0));
  CHECK(CostToGo(in)(0u, 0) == Approx(8.0));
}
