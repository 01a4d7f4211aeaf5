// Conformance of every registered solver against the brute-force reference
// (tests/sequencing/brute_force.hpp) on 1200 seeded random instances with
// n = 1..8, 1-3 exits, 1-3 options per object and random requirements, some
// with requirement cycles (docs/formats.md). Exact solvers must match the
// reference exactly (status, and cost within 1e-9 relative); every other
// solver must report infeasibility where the reference does, and otherwise a
// plan whose replayed cost equals its reported cost and is >= the optimum.
#include "brute_force.hpp"

#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include "solve_helpers.hpp"

#include <cmath>
#include <sstream>

namespace {

using crp_test::close;


crp::RandomSpec spec_for(std::uint64_t seed) {
  crp::RandomSpec s;
  s.seed = seed;
  s.objects = 1 + static_cast<int>(seed % 8);
  s.exits = 1 + static_cast<int>((seed / 8) % 3);
  s.min_options = 1;
  s.max_options = 1 + static_cast<int>((seed / 24) % 3);
  const double probs[] = {0.1, 0.3, 0.6};
  s.req_prob = probs[(seed / 72) % 3];
  s.allow_cycles = (seed % 5) == 0;
  s.window = 4 + static_cast<int>(seed % 5);
  return s;
}

std::string describe(const crp::RandomSpec& s) {
  std::ostringstream os;
  os << "seed=" << s.seed << " n=" << s.objects << " exits=" << s.exits << " max_options=" << s.max_options
     << " req_prob=" << s.req_prob << " cycles=" << s.allow_cycles;
  return os.str();
}

}  // namespace

TEST_CASE("every solver agrees with the brute-force reference on 1200 random instances", "[conformance]") {
  constexpr std::uint64_t kInstances = 1200;
  int infeasible = 0, multi_exit = 0, heuristic_gaps = 0;
  for (std::uint64_t seed = 1; seed <= kInstances; ++seed) {
    const crp::RandomSpec spec = spec_for(seed);
    const crp::Instance inst = crp::random_instance(spec);
    const crp::AbstractProblem abstract(inst);
    const crp_test::WithRegions with_regions(abstract);
    const auto ref = crp::test::brute_force(inst);
    if (!ref.feasible) ++infeasible;
    if (spec.exits > 1) ++multi_exit;
    crp::RunOptions opt;
    opt.seed = seed;
    for (const auto& info : crp::solver_registry()) {
      INFO(describe(spec) << " solver=" << info.name);
      const crp::Problem& prob = info.scenes_only ? static_cast<const crp::Problem&>(with_regions) : abstract;
      crp::SolverChoice choice = crp::parse_solver_spec(info.name);
      const crp::Result r = crp::solve(prob, choice, opt);
      if (!ref.feasible) {
        CHECK(r.status == crp::Status::infeasible);
        continue;
      }
      REQUIRE((r.status == crp::Status::optimal || r.status == crp::Status::feasible));
      const double replay = crp::plan_cost(prob, r.steps);
      REQUIRE(std::isfinite(replay));
      CHECK(close(replay, r.cost));
      if (info.exact) {
        CHECK(r.status == crp::Status::optimal);
        CHECK(close(r.cost, ref.cost));
        CHECK(close(r.lower_bound, ref.cost));
      } else {
        CHECK(r.cost >= ref.cost * (1 - 1e-9));
        if (r.cost > ref.cost * (1 + 1e-9)) ++heuristic_gaps;
        CHECK(r.lower_bound <= ref.cost * (1 + 1e-9));
      }
    }
  }
  // The sample must exercise infeasibility, several exits, and heuristics that
  // miss the optimum (otherwise the ">=" checks above would be vacuous).
  CHECK(infeasible >= 20);
  CHECK(multi_exit >= 600);
  CHECK(heuristic_gaps >= 20);
}

TEST_CASE("the brute-force reference itself is right on hand-checked instances", "[conformance]") {
  // fig-example of the spec: a (M->M, 2); b either M->M 9 or L->M 1.5 after a.
  const char* text = R"({"format":"crp-abstract","version":1,"name":"fig-example",
    "exits":["M","L","R"],"start":"M","exit_travel":[[0,5,5],[5,0,10],[5,10,0]],
    "objects":[{"name":"a","options":[{"enter":"M","leave":"M","cost":2.0,"requires":[]}]},
               {"name":"b","options":[{"enter":"M","leave":"M","cost":9.0,"requires":[]},
                                      {"enter":"L","leave":"M","cost":1.5,"requires":["a"]}]}]})";
  const auto inst = crp::parse_instance_text(text, "fig-example");
  const auto ref = crp::test::brute_force(inst);
  REQUIRE(ref.feasible);
  CHECK(ref.cost == Approx(8.5));  // a (2), then M->L (5) and b via L (1.5)
  CHECK(ref.permutations == 2);

  // A requirement cycle: infeasible, no complete order.
  const char* cyc = R"({"format":"crp-abstract","version":1,"exits":["M"],"start":"M",
    "objects":[{"name":"a","options":[{"enter":"M","leave":"M","cost":1,"requires":["b"]}]},
               {"name":"b","options":[{"enter":"M","leave":"M","cost":1,"requires":["a"]}]}]})";
  const auto ci = crp::parse_instance_text(cyc, "cycle");
  const auto cr = crp::test::brute_force(ci);
  CHECK_FALSE(cr.feasible);
  CHECK(cr.permutations == 0);

  // Travel closure: direct M->L is 10 but M->R->L is 2; the reference must use 2.
  const char* tri = R"({"format":"crp-abstract","version":1,"exits":["M","L","R"],"start":"M",
    "exit_travel":[[0,10,1],[10,0,1],[1,1,0]],
    "objects":[{"name":"a","options":[{"enter":"L","leave":"L","cost":1,"requires":[]}]}]})";
  const auto ti = crp::parse_instance_text(tri, "triangle");
  CHECK(crp::test::brute_force(ti).cost == Approx(3.0));
}
