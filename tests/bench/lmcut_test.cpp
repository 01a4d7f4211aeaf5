// Tests of the LM-cut measuring tool (bench/src/lmcut.cpp; docs/performance.md,
// "The root bound against LM-cut"): exact values on hand-made instances
// worked out from the definition (Helmert & Domshlak 2009) on the delete
// relaxation of the task `crp export pddl` writes, and admissibility against
// the optimum proved by dp on random small instances (paper Section 2's
// model). No times are asserted.
#include <crp/bench.hpp>
#include <crp/model.hpp>
#include <crp/problem.hpp>
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace {

crp::Instance from_text(const std::string& text) { return crp::parse_instance_text(text, "test"); }

crp::Result dp(const crp::Instance& in) {
  const crp::AbstractProblem p(in);
  return crp::solve(p, crp::parse_solver_spec("dp"), crp::RunOptions{});
}

// h+ by brute force: the cheapest plan of the delete relaxation, Dijkstra
// over sets of true facts (bit x: at(x), bit E + k: removed(k)), written
// from the task's definition in bench/src/lmcut.cpp. LM-cut <= h+ <= OPT.
double h_plus(const crp::Instance& in) {
  const int ne = static_cast<int>(in.exits.size()), n = static_cast<int>(in.objects.size());
  const auto tr = crp::travel_closure(in.exit_travel);
  const std::uint32_t goal = ((1u << n) - 1) << ne;
  std::vector<double> dist(std::size_t{1} << (ne + n), crp::kInf);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  auto offer = [&](std::uint32_t s, double d) {
    if (d < dist[s]) dist[s] = d, pq.push({d, s});
  };
  offer(1u << in.start, 0.0);
  while (!pq.empty()) {
    const auto [d, s] = pq.top();
    pq.pop();
    if (d > dist[s]) continue;
    if ((s & goal) == goal) return d;
    for (int x = 0; x < ne; ++x)
      for (int y = 0; y < ne; ++y)
        if ((s >> x & 1u) && x != y) offer(s | 1u << y, d + tr[x][y]);
    for (int k = 0; k < n; ++k)
      for (const auto& o : in.objects[k].options) {
        bool ok = (s >> o.enter) & 1u;
        for (int r : o.requires_) ok = ok && ((s >> (ne + r)) & 1u);
        if (ok) offer(s | 1u << o.leave | 1u << (ne + k), d + o.cost);
      }
  }
  return crp::kInf;
}

}  // namespace

TEST_CASE("lmcut: one object, one option: travel to its enter exit plus its cost") {
  // at(S) -> move(S, A) at 4 -> remove at 3: the cuts are {remove} (3), then {move(S, A)} (4).
  const auto in = from_text(R"({"format": "crp-abstract", "version": 1, "exits": ["S", "A"], "start": "S",
    "exit_travel": [[0, 4], [4, 0]],
    "objects": [{"name": "k", "options": [{"enter": "A", "leave": "A", "cost": 3}]}]})");
  const auto v = crp::bench::lmcut_initial(in);
  CHECK(v.h == 7.0);
  CHECK(v.hmax == 7.0);
  CHECK(v.cuts == 2);
  auto at_a = in;
  at_a.start = 1;
  CHECK(crp::bench::lmcut_initial(at_a).h == 3.0);
}

TEST_CASE("lmcut: independent objects add up where h^max takes the largest") {
  const auto in = from_text(R"({"format": "crp-abstract", "version": 1, "exits": ["M"], "start": "M",
    "objects": [{"name": "a", "options": [{"enter": "M", "leave": "M", "cost": 2}]},
                {"name": "b", "options": [{"enter": "M", "leave": "M", "cost": 3}]}]})");
  const auto v = crp::bench::lmcut_initial(in);
  CHECK(v.hmax == 3.0);
  CHECK(v.h == 5.0);
  CHECK(v.cuts == 2);
}

TEST_CASE("lmcut: a two-object chain with a requirement, below the optimum by the return trip") {
  // b (at R) requires a (at L); the robot starts at R, travel 5. Cuts by hand:
  // {remove-b} 1, then {remove-a} 1, then {move(R, L)} 5: h = 7. The relaxed
  // robot stays at R while it is at L, so the return trip (5) is not counted:
  // the optimum is 5 + 1 + 5 + 1 = 12.
  const auto in = from_text(R"({"format": "crp-abstract", "version": 1, "exits": ["L", "R"], "start": "R",
    "exit_travel": [[0, 5], [5, 0]],
    "objects": [{"name": "a", "options": [{"enter": "L", "leave": "L", "cost": 1}]},
                {"name": "b", "options": [{"enter": "R", "leave": "R", "cost": 1, "requires": ["a"]}]}]})");
  const auto v = crp::bench::lmcut_initial(in);
  CHECK(v.h == 7.0);
  CHECK(v.hmax == 7.0);
  CHECK(v.cuts == 3);
  const auto opt = dp(in);
  REQUIRE(opt.status == crp::Status::optimal);
  CHECK(opt.cost == 12.0);
}

TEST_CASE("lmcut: the spec's fig-example is exact, a cycle is infeasible, no objects is 0") {
  // fig-example: cuts {remove-b-0 9, remove-b-1 1.5} 1.5, {move(M, L), remove-b-0} 5,
  // {remove-a, remove-b-0} 2: h = 8.5, the optimum.
  const auto fig = crp::read_instance(std::string(CRP_SOURCE_DIR) + "/instances/data/fig-example.json");
  const auto v = crp::bench::lmcut_initial(fig);
  CHECK(v.h == Approx(8.5).margin(1e-12));
  CHECK(v.hmax == 6.5);
  CHECK(v.cuts == 3);
  const auto cyc = crp::read_instance(std::string(CRP_SOURCE_DIR) + "/instances/data/cycle-infeasible.json");
  CHECK(std::isinf(crp::bench::lmcut_initial(cyc).h));
  const auto none = from_text(R"({"format": "crp-abstract", "version": 1, "exits": ["M"], "start": "M",
    "objects": []})");
  CHECK(crp::bench::lmcut_initial(none).h == 0.0);
}

TEST_CASE("lmcut: never above the optimum dp proves, and at least h^max, on 80 random small instances") {
  int above_hmax = 0, infeasible = 0;
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    crp::RandomSpec s;
    s.objects = 1 + static_cast<int>(seed % 8);  // 1..8
    s.exits = 1 + static_cast<int>(seed % 4);    // 1..4
    s.max_options = 1 + static_cast<int>((seed / 4) % 3);
    s.req_prob = 0.15 + 0.1 * static_cast<double>(seed % 3);
    s.same_exit_prob = (seed % 2) ? 0.6 : 0.0;
    s.allow_cycles = seed % 7 == 0;
    s.seed = seed;
    const auto in = crp::random_instance(s);
    const auto v = crp::bench::lmcut_initial(in);
    const auto ref = dp(in);
    INFO("seed=" << seed << " n=" << s.objects << " exits=" << s.exits << " lmcut=" << v.h << " hmax=" << v.hmax
                 << " opt=" << ref.cost);
    if (ref.status == crp::Status::infeasible) {
      ++infeasible;
      continue;  // an unsolvable relaxation is infeasible; the converse need not hold
    }
    REQUIRE(ref.status == crp::Status::optimal);
    CHECK(v.h <= ref.cost * (1 + 1e-12) + 1e-12);
    CHECK(v.h >= v.hmax);
    if (v.h > v.hmax + 1e-9) ++above_hmax;
  }
  CHECK(above_hmax >= 40);  // the cuts add up, not just h^max
  CHECK(infeasible < 20);
}

TEST_CASE("lmcut: never above h+, the relaxation's own optimum, on 80 random tiny instances") {
  int equal = 0;
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    crp::RandomSpec s;
    s.objects = 1 + static_cast<int>(seed % 6);  // 1..6
    s.exits = 1 + static_cast<int>(seed % 3);    // 1..3
    s.max_options = 1 + static_cast<int>((seed / 3) % 3);
    s.req_prob = 0.3;
    s.same_exit_prob = (seed % 2) ? 0.6 : 0.0;
    s.seed = 1000 + seed;
    const auto in = crp::random_instance(s);
    const double hp = h_plus(in);
    const double lm = crp::bench::lmcut_initial(in).h;
    INFO("seed=" << s.seed << " lmcut=" << lm << " h+=" << hp);
    CHECK(lm <= hp * (1 + 1e-12) + 1e-12);
    if (lm >= hp - 1e-9) ++equal;
  }
  CHECK(equal >= 20);  // LM-cut is often exact on these
}

TEST_CASE("lmcut: an infinite LM-cut means dp finds no plan") {
  int infinite = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    crp::RandomSpec s;
    s.objects = 2 + static_cast<int>(seed % 6);
    s.exits = 1 + static_cast<int>(seed % 3);
    s.req_prob = 0.5;
    s.allow_cycles = true;
    s.seed = seed;
    const auto in = crp::random_instance(s);
    if (!std::isinf(crp::bench::lmcut_initial(in).h)) continue;
    ++infinite;
    INFO("seed=" << seed);
    CHECK(dp(in).status == crp::Status::infeasible);
  }
  CHECK(infinite >= 5);
}

TEST_CASE("lmcut rows: the root bound, the optimum and the summary line") {
  const auto fig = crp::read_instance(std::string(CRP_SOURCE_DIR) + "/instances/data/fig-example.json");
  const auto row = crp::bench::lmcut_row(fig, "fig-example", 30.0);
  CHECK(row.objects == 2);
  CHECK(row.lmcut == Approx(8.5).margin(1e-12));
  CHECK(row.proved);
  CHECK(row.optimum == 8.5);
  CHECK(row.root_bound <= row.optimum);
  CHECK(row.root_bound > 0.0);
  CHECK(row.after_root <= row.optimum);
  crp::bench::LmcutRow low{"low", 3, 10.0, 9.0, 10.0, 12.0, true};
  crp::bench::LmcutRow high{"high", 3, 10.0, 11.0, 11.0, 0.0, false};
  CHECK_FALSE(crp::bench::root_at_least_lmcut(low));
  CHECK(crp::bench::root_at_least_lmcut(high));
  const std::string md = crp::bench::lmcut_table({low, high});
  CHECK(md.find("| low | 3 | 10.00 | 9.00 | 0.900 | 10.00 | 12.00 |") != std::string::npos);
  CHECK(md.find("| high | 3 | 10.00 | 11.00 | 1.100 | 11.00 | not proved |") != std::string::npos);
  CHECK(md.find("h(root) >= LM-cut on 1 of 2 instances; worst h(root) / LM-cut 0.900 (low); "
                "lb at --max-states 2 >= LM-cut on 2 of 2") != std::string::npos);
}
