// Every registered solver on a small generated scene at a tiny budget (paper
// Section 3.2's cost oracle; docs/solvers.md, "Limits and what they
// return"): stopped at 0 or 1 expansions or at time limit 0, each returns a
// complete plan of the stated cost, finished by the greedy rollout, never
// `unknown`. Counted limits only, apart from time 0, which is met at the
// first clock read.
#include <crp/geometry.hpp>
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace crp;
using namespace crp::geo;

TEST_CASE("every solver returns a complete plan on a scene at a tiny budget", "[limits]") {
  SceneGenSpec g;
  g.setting = "SRN";
  g.objects = 6;
  g.exits = 2;
  g.seed = 3;
  const SceneProblem sp(generate_scene(g));
  const ClusteredProblem p(sp);
  RunOptions full;
  const Result ref = solve(p, parse_solver_spec("dp"), full);
  REQUIRE(ref.status == Status::optimal);
  std::vector<Limits> tiny(3);
  tiny[0].max_expansions = 0;
  tiny[1].max_expansions = 1;
  tiny[2].time_limit_s = 0.0;
  for (const auto& info : solver_registry())
    for (std::size_t c = 0; c < tiny.size(); ++c) {
      INFO(info.name << " budget " << c);
      RunOptions opt;
      opt.limits = tiny[c];
      const Result r = solve(p, parse_solver_spec(info.name), opt);
      CHECK(r.status == Status::feasible);
      CHECK_FALSE(r.stop_reason.empty());
      REQUIRE(static_cast<int>(r.steps.size()) == p.num_objects());
      const double replayed = plan_cost(p, r.steps);
      CHECK(std::fabs(replayed - r.cost) <= 1e-9 * std::max(1.0, r.cost));
      CHECK(r.cost >= ref.cost * (1 - 1e-12));
    }
}
