// Tests of `crp verify reduction` (paper Section 4.4, Theorem 1, Corollary 1):
// the harness passes a small random batch with the default (normalised)
// construction for 3 and 2 exits, finds and shrinks counterexamples to the
// paper's raw reading, its exhaustive plan-space search agrees with the
// exact solver, the CLI maps outcomes to exit codes and writes reports, and
// check_formula's stages stop where they should (unknown on an exhausted
// budget; every stage on a passing formula).
#include <catch2/catch.hpp>

#include <crp/check.hpp>
#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>
#include <crp/verify.hpp>
#include <crp/verify_geometric.hpp>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

namespace vr = crp::verify;

namespace {

std::vector<crp::mpsat::Formula> batch(int count, std::uint64_t seed) {
  std::vector<crp::mpsat::Formula> out;
  for (int k = 0; k < count; ++k) {
    crp::mpsat::GenSpec g;
    g.vars = 1 + k % 4;
    g.clauses = 2 + k % 5;
    g.seed = seed + static_cast<std::uint64_t>(k);
    out.push_back(crp::mpsat::generate(g));
  }
  return out;
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WEXITSTATUS(rc);
}

}  // namespace

TEST_CASE("verify reduction: a random batch passes every claim, 3 and 2 exits") {
  for (int exits : {3, 2}) {
    vr::Options opt;
    opt.params.exits = exits;
    opt.limits.max_states = 2'000'000;
    opt.dp_max_objects = 18;  // dp agrees with astar, and its plans are decoded too
    opt.permutations = 2;     // shuffled copies: other tie-breaking
    int sat = 0, unsat = 0, allplans = 0, models = 0;
    for (const auto& f : batch(40, 100)) {
      const auto c = vr::check_formula(f, opt);
      INFO(crp::mpsat::to_dimacs(f) << c.claim << ": " << c.message);
      REQUIRE(c.outcome == vr::Outcome::pass);
      (c.sat ? sat : unsat)++;
      allplans += c.allplans;
      models += c.models_checked;
    }
    CHECK(sat > 0);
    CHECK(unsat > 0);   // both sides of the threshold were exercised
    CHECK(allplans > 0);  // and the exhaustive plan space on some
    CHECK(models > 0);
  }
}

TEST_CASE("verify reduction: the raw paper reading fails, and the shrinker keeps a tiny failing formula") {
  vr::Options opt;
  opt.params.construction = crp::reduction::Construction::paper;
  // (x2) (-x2) with x1 unused, padded with clauses that do not matter.
  const auto f = crp::mpsat::parse("p cnf 3 4\n2 0\n-2 0\n2 3 0\n-3 0\n");
  const auto c = vr::check_formula(f, opt);
  REQUIRE(c.outcome == vr::Outcome::fail);
  REQUIRE(!c.bad_plan_json.empty());
  // The plan that breaks the claim replays as valid.
  const auto v = crp::check::check_plan_text(c.instance_json, c.bad_plan_json);
  CHECK(v.valid);
  const auto s = vr::shrink(f, opt, c.claim);
  CHECK(s.check.outcome == vr::Outcome::fail);
  CHECK(s.check.claim == c.claim);
  CHECK(s.formula.num_vars <= 2);
  CHECK(s.formula.clauses.size() <= 2);
  CHECK(s.tests > 0);
  // Re-checking the shrunk formula from scratch still fails the same way.
  const auto again = vr::check_formula(s.formula, opt);
  CHECK(again.outcome == vr::Outcome::fail);
  CHECK(again.claim == c.claim);
  // The default construction passes the same formula.
  CHECK(vr::check_formula(f, vr::Options{}).outcome == vr::Outcome::pass);
}

TEST_CASE("verify reduction: the threshold counterexample of the raw reading") {
  vr::Options opt;
  opt.params.construction = crp::reduction::Construction::paper;
  const auto f = crp::mpsat::parse("p cnf 2 2\n2 0\n-2 0\n");
  const auto c = vr::check_formula(f, opt);
  REQUIRE(c.outcome == vr::Outcome::fail);
  CHECK(c.claim == "threshold");
  CHECK(!c.sat);
  CHECK(c.opt <= c.threshold);
}

TEST_CASE("plan_space agrees with the exact solver and rebuilds witness plans") {
  for (const auto& f : batch(12, 7)) {
    const auto r = crp::reduction::reduce(f);
    if (r.instance.objects.size() > 16) continue;
    crp::AbstractProblem p(r.instance);
    const auto res = crp::solve(p, crp::parse_solver_spec("astar"), crp::RunOptions{});
    REQUIRE(res.status == crp::Status::optimal);
    std::vector<crp::Step> witness;
    int visited = 0;
    const auto ps = vr::plan_space(
        r.instance, r.cap, crp::kInf, [&](std::uint32_t, double) { return ++visited < 3; }, &witness);
    CHECK(std::abs(ps.opt - res.cost) <= 1e-9);
    CHECK(visited > 0);
    if (visited == 3) {  // stopped: a witness through the third cap state
      const auto v = crp::check::check_plan_text(crp::instance_to_json(r.instance).dump(),
                                                 crp::reduction::plan_json_text(r, witness, "w"));
      CHECK(v.valid);
    }
  }
}

TEST_CASE("crp verify reduction on the command line: exit codes, report, counterexample files") {
  const std::string dir = std::string(CRP_TEST_TMP) + "/verify-reduction";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream os(dir + "/unused.cnf");
    os << "p cnf 2 2\n2 0\n-2 0\n";
  }
  const std::string bin = CRP_BIN;
  CHECK(run(bin + " verify reduction " + dir + "/unused.cnf --random 5 --seed 3 --exits both --no-progress --report " +
            dir + "/ok.json > /dev/null 2>&1") == 0);
  std::ifstream is(dir + "/ok.json");
  const auto rep = nlohmann::json::parse(is);
  CHECK(rep["counts"]["pass"] == 12);
  CHECK(rep["counts"]["fail"] == 0);
  CHECK(rep["seed"] == 3);
  CHECK(rep["by_exits"].contains("2"));
  CHECK(run(bin + " verify reduction " + dir + "/unused.cnf --construction paper --no-progress --counterexample-dir " +
            dir + "/cex --report " + dir + "/bad.json > /dev/null 2>&1") == 1);
  CHECK(std::filesystem::exists(dir + "/cex/cex-0-e3.cnf"));
  CHECK(std::filesystem::exists(dir + "/cex/cex-0-e3.plan.json"));
  const auto shrunk = crp::mpsat::read_file(dir + "/cex/cex-0-e3.cnf");
  CHECK(shrunk.clauses.size() == 2);
  CHECK(run(bin + " verify reduction " + dir + "/missing.cnf > /dev/null 2>&1") == 3);
  CHECK(run(bin + " verify reduction --exits 4 " + dir + "/unused.cnf > /dev/null 2>&1") == 2);
}

TEST_CASE("verify reduction: the backward and lemma1 counterexamples of the raw reading") {
  vr::Options opt;
  opt.params.construction = crp::reduction::Construction::paper;
  // SAT, but G1 has no lime, so it goes free before the cap and decodes x1 = true.
  const auto back = vr::check_formula(crp::mpsat::parse("p cnf 2 2\n-1 0\n2 0\n"), opt);
  REQUIRE(back.outcome == vr::Outcome::fail);
  CHECK(back.claim == "backward");
  CHECK(back.sat);
  CHECK(crp::check::check_plan_text(back.instance_json, back.bad_plan_json).valid);
  // One-sided formula: no positive clause, no trip to L, OPT far below the bound.
  const auto one = vr::check_formula(crp::mpsat::parse("p cnf 1 1\n-1 0\n"), opt);
  REQUIRE(one.outcome == vr::Outcome::fail);
  CHECK(one.claim == "lemma1");
  CHECK(one.opt < one.bound);
  // The normalised construction passes both.
  CHECK(vr::check_formula(crp::mpsat::parse("p cnf 2 2\n-1 0\n2 0\n"), vr::Options{}).outcome == vr::Outcome::pass);
  CHECK(vr::check_formula(crp::mpsat::parse("p cnf 1 1\n-1 0\n"), vr::Options{}).outcome == vr::Outcome::pass);
}

TEST_CASE("check_formula: an exact solver out of budget is unknown, with no claim and no witness plan") {
  vr::Options opt;
  opt.limits.max_expansions = 1;
  const auto c = vr::check_formula(crp::mpsat::parse("p cnf 2 2\n1 2 0\n-1 -2 0\n"), opt);
  CHECK(c.outcome == vr::Outcome::unknown);
  CHECK(c.claim.empty());
  CHECK(c.bad_plan_json.empty());
  CHECK(c.message.find("astar stopped") == 0);
  CHECK(c.sat);  // the ground truth ran before the exact solve
  CHECK(c.opt == crp::kInf);
  CHECK(c.models_checked == 0);
  CHECK(!c.instance_json.empty());
}

TEST_CASE("check_formula: a passing formula runs every stage in order") {
  vr::Options opt;
  opt.dp_max_objects = 40;
  opt.permutations = 2;
  const auto c = vr::check_formula(crp::mpsat::parse("p cnf 2 2\n1 2 0\n-1 -2 0\n"), opt);
  REQUIRE(c.outcome == vr::Outcome::pass);
  CHECK(c.claim.empty());
  CHECK(c.sat);
  CHECK(c.allplans);               // small enough for the exhaustive plan space
  CHECK(c.opt >= c.bound);         // Lemma 1
  CHECK(c.opt <= c.threshold);     // Theorem 1, SAT side
  CHECK(c.models_checked == 2);    // x1 xor x2: two models, two forward plans
  // Decoded: the plan-space cap states, then astar, dp, two shuffles and the two forward plans.
  CHECK(c.plans_decoded > 6);
}

namespace {

// xor2's gadget scene with two exits, checked with one model's Lemma 1 plan
// and RRT* starting from `rrt_iterations` per leg (cap 16 times that).
crp::verify::GeoRun xor2_two_exits(unsigned rrt_iterations) {
  crp::verify::GeoOptions o;
  o.params.exits = 2;
  o.forward_max_models = 1;
  o.random_states = 2;
  o.replay.rrt_iterations = rrt_iterations;
  o.replay.exact = false;  // RRT* alone: the checker's exact planner confirms these legs (docs/replay-checker.md)
  o.limits.max_expansions = 400'000;
  const auto f = crp::mpsat::parse("p cnf 2 2\n1 2 0\n-1 -2 0\n", "xor2");
  return crp::verify::run_geometric({{"xor2", f}}, {2}, o, false, "", nullptr);
}

}  // namespace

TEST_CASE("verify --geometric: unconfirmed scene checks are counted apart and fail no claim", "[verify][geometric]") {
  // Two exits, a tiny RRT* budget (1 iteration, cap 16): the legs round the
  // bent wall stay unfound, the exact replay passes (docs/replay-checker.md).
  const crp::verify::GeoRun run = xor2_two_exits(1);
  CHECK(run.pass == 1);
  CHECK(run.fail == 0);
  CHECK(run.unconfirmed > 0);
  CHECK(run.summary.find(std::to_string(run.unconfirmed) + " scene checks unconfirmed") != std::string::npos);
  const auto rep = nlohmann::json::parse(run.report);
  CHECK(rep["counts"]["unconfirmed"] == run.unconfirmed);
  CHECK(rep["checks"][0]["unconfirmed_message"].get<std::string>().find("RRT*") != std::string::npos);
}

TEST_CASE("verify --geometric: RRT* sampling within the claim's ellipse confirms the bent legs", "[verify][geometric]") {
  // docs/replay-checker.md ("Where RRT* samples"): with 200 iterations (cap
  // 3200) and samples drawn from the whole 5-million-wide room, the legs of
  // xor2's two-exit Lemma 1 plan round the bent wall were not found; drawn
  // from the box around each leg's ellipse (length <= claim x (1 + tolerance)),
  // every leg is found and confirmed.
  const crp::verify::GeoRun run = xor2_two_exits(200);
  CHECK(run.pass == 1);
  CHECK(run.fail == 0);
  CHECK(run.unconfirmed == 0);
}
