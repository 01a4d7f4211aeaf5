// Tests of the `dp` solver (paper Eq. (1)/(2), sequencing/src/dp.cpp): it
// stores exactly the reachable (set, exit) states, stays within 32 bytes per
// stored state, honours counted budgets with a valid lower bound, proves
// infeasibility, and runs on 256-object instances.
#include "brute_force.hpp"

#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include "solve_helpers.hpp"

#include <cmath>

namespace {

using crp_test::run;

using crp::Instance;
using crp::Option;


Instance make(int n, int exits) {
  Instance in;
  in.name = "hand";
  for (int e = 0; e < exits; ++e) in.exits.push_back("x" + std::to_string(e));
  in.exit_travel.assign(exits, std::vector<double>(exits, 0.0));
  in.objects.resize(n);
  for (int k = 0; k < n; ++k) in.objects[k].name = "o" + std::to_string(k);
  return in;
}

}  // namespace

TEST_CASE("dp stores exactly the reachable states and expands each once") {
  // No requirements, one exit: all 2^10 sets are reachable.
  Instance in = make(10, 1);
  double sum = 0;
  for (int k = 0; k < 10; ++k) {
    in.objects[k].options = {Option{0, 0, 1.0 + k, {}}, Option{0, 0, 3.0 + k, {}}};
    sum += 1.0 + k;
  }
  const crp::AbstractProblem p(in);
  const auto r = run(p, "dp");
  CHECK(r.status == crp::Status::optimal);
  CHECK(r.cost == Approx(sum));
  CHECK(r.stored == 1024);
  CHECK(r.expanded == 1023);  // the full set is never expanded

  // A chain (k requires k-1): only the 11 prefixes are reachable.
  Instance ch = make(10, 1);
  for (int k = 0; k < 10; ++k) {
    ch.objects[k].options = {Option{0, 0, 2.0, {}}};
    if (k > 0) ch.objects[k].options[0].requires_ = {k - 1};
  }
  const crp::AbstractProblem pc(ch);
  const auto rc = run(pc, "dp");
  CHECK(rc.status == crp::Status::optimal);
  CHECK(rc.cost == Approx(20.0));
  CHECK(rc.stored == 11);
  CHECK(rc.expanded == 10);
}

TEST_CASE("dp uses at most 32 bytes per stored state") {
  for (int exits : {1, 3}) {
    INFO("exits=" << exits);
    crp::RandomSpec s;
    s.objects = 16;
    s.exits = exits;
    s.req_prob = 0.05;
    s.seed = 7;
    const auto in = crp::random_instance(s);
    const crp::AbstractProblem p(in);
    const auto r = run(p, "dp");
    REQUIRE(r.status == crp::Status::optimal);
    REQUIRE(r.stored > 20000);
    const double per_state = static_cast<double>(r.peak_bytes) / static_cast<double>(r.stored);
    INFO("bytes/state=" << per_state << " stored=" << r.stored);
    CHECK(per_state <= 32.0);
    CHECK(per_state >= 8.0);  // a cost is 8 bytes: smaller would mean the accounting is wrong
  }
}

TEST_CASE("dp under counted budgets returns a plan with a valid lower bound") {
  crp::RandomSpec s;
  s.objects = 12;
  s.exits = 3;
  s.seed = 11;
  const auto in = crp::random_instance(s);
  const crp::AbstractProblem p(in);
  const auto full = run(p, "dp");
  REQUIRE(full.status == crp::Status::optimal);
  const double opt = full.cost;
  auto check_stopped = [&](const crp::Result& r, const std::string& reason) {
    INFO("reason=" << reason << " lb=" << r.lower_bound << " cost=" << r.cost << " opt=" << opt);
    REQUIRE((r.status == crp::Status::feasible || r.status == crp::Status::optimal));
    CHECK(r.stop_reason == reason);
    CHECK(r.lower_bound <= opt * (1 + 1e-12));
    CHECK(r.cost >= opt * (1 - 1e-12));
    CHECK(crp::plan_cost(p, r.steps) == r.cost);
  };
  for (std::uint64_t budget : std::vector<std::uint64_t>{0, 1, 10, 200, 3000}) {
    crp::Limits lim;
    lim.max_expansions = budget;
    const auto r = run(p, "dp", lim);
    check_stopped(r, "expansion-limit");
    CHECK(r.expanded == budget);
  }
  crp::Limits states;
  states.max_states = 100;
  check_stopped(run(p, "dp", states), "state-limit");
  crp::Limits bytes;
  bytes.max_bytes = 20000;
  const auto rb = run(p, "dp", bytes);
  check_stopped(rb, "memory-limit");
  // The lower bound gets tighter as the budget grows (layers complete).
  crp::Limits small, large;
  small.max_expansions = 1;
  large.max_expansions = 20000;
  CHECK(run(p, "dp", small).lower_bound <= run(p, "dp", large).lower_bound);
}

TEST_CASE("dp proves infeasibility") {
  Instance in = make(3, 2);
  in.exit_travel = {{0, 1}, {1, 0}};
  in.objects[0].options = {Option{0, 0, 1, {1}}};
  in.objects[1].options = {Option{0, 1, 1, {2}}, Option{1, 1, 1, {2}}};
  in.objects[2].options = {Option{1, 0, 1, {0}}};
  const crp::AbstractProblem p(in);
  const auto r = run(p, "dp");
  CHECK(r.status == crp::Status::infeasible);
  CHECK(r.steps.empty());
  CHECK_FALSE(crp::test::brute_force(in).feasible);
}

TEST_CASE("dp handles 256-object instances") {
  // A 256-object chain over three exits: 257 reachable sets, solved exactly.
  Instance ch = make(256, 3);
  ch.exit_travel = {{0, 3, 4}, {3, 0, 5}, {4, 5, 0}};
  for (int k = 0; k < 256; ++k) {
    ch.objects[k].options = {Option{k % 3, (k + 1) % 3, 1.0 + (k % 7), {}},
                             Option{0, 0, 4.0 + (k % 5), {}}};
    if (k > 0)
      for (auto& o : ch.objects[k].options) o.requires_ = {k - 1};
  }
  // Read it back through the file format, as a user would.
  const Instance in = crp::parse_instance(crp::instance_to_json(ch), "chain256");
  const crp::AbstractProblem p(in);
  const auto r = run(p, "dp");
  REQUIRE(r.status == crp::Status::optimal);
  CHECK(r.stored <= 257 * 3);
  CHECK(crp::plan_cost(p, r.steps) == r.cost);
  // Independent optimum of the forced order: a DP over the robot's exit.
  std::vector<double> best(3, crp::kInf);
  best[0] = 0;
  for (int k = 0; k < 256; ++k) {
    std::vector<double> nb(3, crp::kInf);
    for (const auto& o : in.objects[k].options)
      for (int e = 0; e < 3; ++e)
        nb[o.leave] = std::min(nb[o.leave], best[e] + in.exit_travel[e][o.enter] + o.cost);
    best = nb;
  }
  CHECK(r.cost == Approx(*std::min_element(best.begin(), best.end())));

  // A random 256-object instance runs under a budget and still returns a plan.
  crp::RandomSpec s;
  s.objects = 256;
  s.exits = 3;
  s.seed = 3;
  const auto big = crp::random_instance(s);
  const crp::AbstractProblem pb(big);
  crp::Limits lim;
  lim.max_expansions = 2000;
  const auto rb = run(pb, "dp", lim);
  REQUIRE(rb.status == crp::Status::feasible);
  CHECK(rb.steps.size() == 256);
  CHECK(crp::plan_cost(pb, rb.steps) == rb.cost);
  CHECK(rb.lower_bound <= rb.cost);
  CHECK(rb.lower_bound > 0);
}
