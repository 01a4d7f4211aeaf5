// Differential tests at volume (docs/testing.md, "Differential tests"): random
// small abstract instances (3-9 objects, 1-3 exits, some with requirement
// cycles and so no plan) go through every exact solver of the registry
// (SolverInfo::exact), the permutation enumerator of
// tests/sequencing/brute_force.hpp (n <= 8; it shares no code with the
// solvers) and the independent checker crp_check, which replays each plan
// from the written files. Every pair must agree: feasibility, the optimum
// (1e-9 relative), a valid replay at the claimed cost. The smoke part (2000
// instances) runs with the suite; the `[.volume]` case runs
// CRP_DIFF_COUNT instances (default 100000) from CRP_DIFF_SEED (default 1).
#include "../sequencing/brute_force.hpp"

#include <crp/check.hpp>
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace crp;

bool agree(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)}); }

// Instance number `i` of the campaign that starts at `seed`: its shape drawn
// from its own generator, its content from random_instance (portable draws).
RandomSpec spec_for(std::uint64_t seed, std::uint64_t i) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + i);
  auto pick = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1)); };
  RandomSpec rs;
  rs.objects = pick(3, 9);
  rs.exits = pick(1, 3);
  rs.min_options = 1;
  rs.max_options = pick(1, 3);
  rs.req_prob = 0.1 * pick(0, 6);
  rs.max_requires = pick(0, 3);
  rs.window = pick(1, 8);
  rs.same_exit_prob = 0.25 * pick(0, 4);
  rs.allow_cycles = pick(0, 4) == 0;  // one in five may have no plan
  rs.seed = rng();
  return rs;
}

struct Tally {
  std::uint64_t instances = 0, feasible = 0, infeasible = 0, brute_checked = 0, plans_replayed = 0;
  std::vector<std::string> disagreements;  // the first few, for the report
  std::uint64_t disagreement_count = 0;
  void disagree(const std::string& what) {
    if (disagreements.size() < 10) disagreements.push_back(what);
    ++disagreement_count;
  }
};

// One instance through every exact solver, the enumerator and the checker.
void run_one(const RandomSpec& rs, std::uint64_t i, Tally& t) {
  const Instance inst = random_instance(rs);
  const AbstractProblem p(inst);
  const std::string inst_text = instance_to_json(inst).dump();
  std::ostringstream where;
  where << "instance " << i << " (objects " << rs.objects << ", exits " << rs.exits << ", generator seed "
        << rs.seed << (rs.allow_cycles ? ", cycles" : "") << ")";
  bool have_ref = false, ref_feasible = false;
  double ref_cost = 0.0;
  std::string ref_name;
  auto compare = [&](const std::string& name, bool feasible, double cost) {
    if (!have_ref) {
      have_ref = true, ref_feasible = feasible, ref_cost = cost, ref_name = name;
      return;
    }
    if (feasible != ref_feasible || (feasible && !agree(cost, ref_cost)))
      t.disagree(where.str() + ": " + name + " says " + (feasible ? std::to_string(cost) : "infeasible") + ", " +
                 ref_name + " says " + (ref_feasible ? std::to_string(ref_cost) : "infeasible"));
  };
  if (rs.objects <= 8) {
    const test::BruteResult b = test::brute_force(inst);
    compare("brute force", b.feasible, b.cost);
    ++t.brute_checked;
  }
  RunOptions opt;
  for (const auto& info : solver_registry()) {
    if (!info.exact) continue;
    const SolverChoice choice = parse_solver_spec(info.name);
    const Result r = solve(p, choice, opt);
    if (r.status != Status::optimal && r.status != Status::infeasible) {
      t.disagree(where.str() + ": " + info.name + " ended " + std::string(status_name(r.status)) + " without a limit");
      continue;
    }
    compare(info.name, r.status == Status::optimal, r.cost);
    const check::Verdict v = check::check_plan_text(inst_text, plan_to_json(p, inst.name, choice, opt, r).dump());
    ++t.plans_replayed;
    if (!v.valid) t.disagree(where.str() + ": crp_check rejects the " + info.name + " plan: " + v.message);
    else if (r.status == Status::optimal && !agree(v.cost, r.cost))
      t.disagree(where.str() + ": crp_check replays the " + info.name + " plan at " + std::to_string(v.cost) +
                 ", the solver claims " + std::to_string(r.cost));
  }
  ++t.instances;
  ++(ref_feasible ? t.feasible : t.infeasible);
}

Tally run_campaign(std::uint64_t count, std::uint64_t seed) {
  Tally t;
  for (std::uint64_t i = 0; i < count; ++i) run_one(spec_for(seed, i), i, t);
  return t;
}

std::uint64_t env_or(const char* name, std::uint64_t def) {
  const char* v = std::getenv(name);
  if (!v || !*v) return def;
  char* end = nullptr;
  const unsigned long long x = std::strtoull(v, &end, 10);
  return end && *end == '\0' ? x : def;
}

void report(const Tally& t, std::uint64_t seed) {
  std::cerr << "differential: seed " << seed << ", " << t.instances << " instances (" << t.feasible << " feasible, "
            << t.infeasible << " infeasible), " << t.brute_checked << " against brute force, " << t.plans_replayed
            << " plans replayed by crp_check, " << t.disagreement_count << " disagreements\n";
  for (const auto& d : t.disagreements) std::cerr << "  " << d << "\n";
}

}  // namespace

TEST_CASE("differential smoke: exact solvers, brute force and crp_check agree on 2000 random instances") {
  const Tally t = run_campaign(2000, 1);
  report(t, 1);
  CHECK(t.disagreement_count == 0);
  CHECK(t.instances == 2000);
  // The campaign covers both outcomes and both sides of the enumerator's size limit.
  CHECK(t.infeasible > 50);
  CHECK(t.feasible > 1000);
  CHECK(t.brute_checked > 1000);
  CHECK(t.brute_checked < t.instances);
  std::uint64_t exact = 0;
  for (const auto& info : solver_registry()) exact += info.exact;
  CHECK(exact >= 2);
  CHECK(t.plans_replayed == exact * t.instances);
}

TEST_CASE("differential volume: CRP_DIFF_COUNT random instances from CRP_DIFF_SEED", "[.volume]") {
  const std::uint64_t count = env_or("CRP_DIFF_COUNT", 100000), seed = env_or("CRP_DIFF_SEED", 1);
  const Tally t = run_campaign(count, seed);
  report(t, seed);
  CHECK(t.disagreement_count == 0);
  CHECK(t.instances == count);
}
