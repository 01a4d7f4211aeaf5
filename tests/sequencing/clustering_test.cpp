// Object clustering (paper Section 5.1): when the robot's position cannot
// matter (one exit, or zero travel between exits), astar splits the objects
// into interaction components and solves each apart. The decomposition must
// give the same optimum as a whole-instance dp solve, and must not apply when
// travel makes the position matter.
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <random>

namespace {

using crp::Instance;
using crp::Option;

crp::Result run(const crp::Problem& p, const std::string& spec) {
  return crp::solve(p, crp::parse_solver_spec(spec), crp::RunOptions{});
}

// `groups` independent piles of three objects whose cheap options form a
// requirement cycle, so no cheap removal is free at the start: in each pile
// one object must first go at its expensive price.
Instance piles(int groups, int exits, double travel, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> price(3, 9), cheap(1, 2), ex(0, exits - 1);
  Instance in;
  in.name = "piles";
  for (int e = 0; e < exits; ++e) in.exits.push_back("x" + std::to_string(e));
  in.exit_travel.assign(exits, std::vector<double>(exits, travel));
  for (int e = 0; e < exits; ++e) in.exit_travel[e][e] = 0;
  for (int g = 0; g < groups; ++g) {
    const int base = 3 * g;
    for (int i = 0; i < 3; ++i) {
      crp::Object o;
      o.name = "g" + std::to_string(g) + "_" + std::to_string(i);
      const int a = ex(rng), b = ex(rng);
      o.options = {Option{a, b, static_cast<double>(price(rng)), {}},
                   Option{b, a, static_cast<double>(cheap(rng)), {base + (i + 1) % 3}}};
      in.objects.push_back(o);
    }
  }
  return in;
}

}  // namespace

TEST_CASE("astar's cluster decomposition matches a whole-instance dp solve") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    INFO("seed=" << seed);
    const Instance in = piles(6, 1, 0.0, seed);  // 18 objects, one exit
    const crp::AbstractProblem p(in);
    REQUIRE(p.interactions().size() == 18);
    const auto dp = run(p, "dp");
    // Level 2: the landmarks (level 3) pay for every pile's cycle at the root
    // and close the search with no expansion at all (checked last).
    const auto split = run(p, "astar:bound=2");
    const auto whole = run(p, "astar:bound=2,clustering=0");
    REQUIRE(dp.status == crp::Status::optimal);
    REQUIRE(split.status == crp::Status::optimal);
    REQUIRE(whole.status == crp::Status::optimal);
    CHECK(split.cost == Approx(dp.cost).epsilon(1e-12));
    CHECK(whole.cost == Approx(dp.cost).epsilon(1e-12));
    CHECK(crp::plan_cost(p, split.steps) == split.cost);
    CHECK(split.steps.size() == 18);
    CHECK(split.lower_bound == Approx(dp.cost).epsilon(1e-12));
    // Solving six 3-object piles apart stores far fewer states than one
    // search over their product (dp stores 8^6 = 262144 sets).
    CHECK(dp.stored == 262144);
    CHECK(split.stored <= 8);  // one pile: 2^3 sets at one exit
    CHECK(split.expanded < whole.expanded);
    const auto lm = run(p, "astar:clustering=0");
    REQUIRE(lm.status == crp::Status::optimal);
    CHECK(lm.cost == Approx(dp.cost).epsilon(1e-12));
    CHECK(lm.expanded < whole.expanded);
  }
}

TEST_CASE("clustering applies with several exits at zero travel, not with positive travel") {
  const Instance zero = piles(5, 3, 0.0, 7);
  const crp::AbstractProblem pz(zero);
  const auto dz = run(pz, "dp");
  const auto az = run(pz, "astar");
  REQUIRE(az.status == crp::Status::optimal);
  CHECK(az.cost == Approx(dz.cost).epsilon(1e-12));
  CHECK(az.stored <= 24);  // each pile alone: 2^3 sets x 3 exits

  // With travel between exits, the piles interact through the robot's exit.
  const Instance far = piles(5, 3, 4.0, 7);
  const crp::AbstractProblem pf(far);
  const auto df = run(pf, "dp");
  const auto af = run(pf, "astar");
  REQUIRE(af.status == crp::Status::optimal);
  CHECK(af.cost == Approx(df.cost).epsilon(1e-12));
  const auto aw = run(pf, "astar:clustering=0");
  CHECK(af.expanded == aw.expanded);  // the same single search over the whole instance
  CHECK(af.stored == aw.stored);
}
