// Tests of the reduction (paper Section 4.2-4.4, Fig. 4-6, Lemma 1,
// Theorem 1, Corollary 1): object counts and roles for the paper's Fig. 4
// formula, meta keys, forward plans replayed by the independent checker,
// backward decoding of exact plans, the delicate cases (pure and unused
// variables, unit and duplicate clauses, the eps budget), two exits, the
// picture and the CLI, the object order and wiring of the layout, and the
// 'all' gray rule.
#include <catch2/catch.hpp>

#include <crp/check.hpp>
#include <crp/mpsat.hpp>
#include <crp/reduction.hpp>
#include <crp/sat.hpp>
#include <crp/solver.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <sys/wait.h>

namespace red = crp::reduction;

namespace {

const char* kFig4 =
    "c paper Fig. 4\np cnf 5 5\n1 2 0\n1 3 4 0\n1 4 5 0\n-1 -2 -3 0\n-3 -4 -5 0\n";

double sum(const std::vector<crp::Step>& s) {
  double t = 0;
  for (const auto& x : s) t += x.cost;
  return t;
}

crp::Result exact(const crp::Instance& inst) {
  crp::AbstractProblem p(inst);
  crp::RunOptions ro;
  ro.limits.max_states = 5'000'000;
  return crp::solve(p, crp::parse_solver_spec("astar"), ro);
}

int object(const red::Reduced& r, const std::string& name) {
  const int k = crp::object_index(r.instance, name);
  REQUIRE(k >= 0);
  return k;
}

std::vector<std::string> requires_names(const red::Reduced& r, int k, int option) {
  std::vector<std::string> out;
  for (int q : r.instance.objects[k].options[option].requires_) out.push_back(r.instance.objects[q].name);
  return out;
}

crp::check::Verdict replay(const red::Reduced& r, const std::vector<crp::Step>& steps) {
  return crp::check::check_plan_text(crp::instance_to_json(r.instance).dump(),
                                     red::plan_json_text(r, steps, "test"));
}

}  // namespace

TEST_CASE("Fig. 4: one object per gadget piece, named by role") {
  const auto f = crp::mpsat::parse(kFig4);
  const auto r = red::reduce(f);
  std::map<std::string, int> roles;
  for (const auto& o : r.instance.objects) roles[o.extra.at("role").get<std::string>()]++;
  CHECK(roles["green"] == 5);
  CHECK(roles["orange"] == 5);
  CHECK(roles["purple"] == 5);
  CHECK(roles["lime"] == 8);    // c1: 2, c2: 3, c3: 3
  CHECK(roles["yellow"] == 6);  // c4: 3, c5: 3
  CHECK(roles["clause"] == 5);
  CHECK(roles["cap"] == 1);
  CHECK(roles["gray-left"] == 1);
  CHECK(roles["gray-right"] == 1);
  CHECK(r.instance.objects.size() == 37);
  CHECK(r.instance.exits == std::vector<std::string>{"M", "L", "R"});
  for (const char* name : {"G3", "O3", "P3", "lime x3->c2", "yellow x3->c4", "clause c2", "cap", "gray-left", "gray-right"})
    CHECK(crp::object_index(r.instance, name) >= 0);
  // Section 4.2: G1's lowest part waits for the lowest lime, the one to x1's
  // leftmost positive connection c3 (the paper's o_l3); P1 for G1 or O1.
  CHECK(requires_names(r, object(r, "G1"), 1) == std::vector<std::string>{"lime x1->c3"});
  CHECK(requires_names(r, object(r, "O1"), 1) == std::vector<std::string>{"yellow x1->c4"});
  CHECK(r.instance.objects[object(r, "G1")].options[0].cost == 2 * r.params.w1);
  CHECK(requires_names(r, object(r, "P1"), 0) == std::vector<std::string>{"G1"});
  CHECK(requires_names(r, object(r, "P1"), 1) == std::vector<std::string>{"O1"});
  // The cap's inner handle waits for every purple; its outer handles for nothing.
  CHECK(r.instance.objects[r.cap].options[0].requires_.size() == 5);
  CHECK(r.instance.objects[r.cap].options[1].requires_.empty());
  CHECK(r.instance.objects[r.cap].options[1].cost == 2 * (r.params.w1 + r.params.w2));
  // Grays wait for the lowest-placed clause of their side.
  CHECK(requires_names(r, object(r, "gray-left"), 0) == std::vector<std::string>{"clause c3"});
  CHECK(requires_names(r, object(r, "gray-right"), 0) == std::vector<std::string>{"clause c4"});
}

TEST_CASE("meta keys and the numbers derived from n") {
  const auto f = crp::mpsat::parse(kFig4);
  const auto r = red::reduce(f);
  const auto& m = r.instance.meta;
  for (const char* key : {"vars", "clauses", "w1", "w2", "eps", "bound", "threshold", "unsat_gap"})
    REQUIRE(m.contains(key));
  CHECK(m["vars"] == 5);
  CHECK(m["clauses"] == 5);
  CHECK(m["w1"] == 1.0);
  CHECK(m["w2"] == 28.0);  // 4 (n + 2) w1
  CHECK(m["bound"] == 126.0);  // (2n + 4) w1 + 4 w2
  const double eps = m["eps"].get<double>();
  int e2 = 0;
  CHECK(std::frexp(eps, &e2) == 0.5);  // a power of two: exact sums
  CHECK(eps <= 1.0 / (4 * 37));
  CHECK(r.eps_removals == 37 - 5);
  CHECK(m["threshold"].get<double>() == 126.0 + 2 * eps * 32);
  CHECK(m["unsat_gap"].get<double>() == 2.0 - 2 * eps * 32);
  CHECK(m["unsat_gap"].get<double>() >= 1.0);  // eps budget below half the gap
  // The file round-trips through the reader.
  const auto back = crp::parse_instance_text(crp::instance_to_json(r.instance).dump());
  CHECK(back.objects.size() == r.instance.objects.size());
  CHECK(back.meta["threshold"] == m["threshold"]);
}

TEST_CASE("forward certificate: every model of Fig. 4 gives a checked plan of cost T") {
  const auto f = crp::mpsat::parse(kFig4);
  for (int exits : {3, 2}) {
    red::Params p;
    p.exits = exits;
    const auto r = red::reduce(f, p);
    const auto models = crp::sat::all_models(f.num_vars, f.clauses);
    REQUIRE(models.size() > 3);
    for (const auto& a : models) {
      const auto steps = red::forward_plan(r, a);
      const auto v = replay(r, steps);
      INFO(v.message);
      REQUIRE(v.valid);
      CHECK(v.cost == r.threshold);  // (2n+4) w1 + 4 w2 + 2 eps K, exactly
      const auto d = red::decode(r, steps);
      CHECK(d.cap_removed);
      CHECK(d.exactly_one);
      CHECK(d.assignment == a);
    }
  }
}

TEST_CASE("forward_plan rejects a non-satisfying or mis-sized assignment") {
  const auto f = crp::mpsat::parse(kFig4);
  const auto r = red::reduce(f);
  std::vector<bool> all_false(6, false);  // c1 = x1 v x2 fails
  CHECK_THROWS_AS(red::forward_plan(r, all_false), crp::InputError);
  CHECK_THROWS_WITH(red::forward_plan(r, all_false), Catch::Contains("c1"));
  CHECK_THROWS_AS(red::forward_plan(r, std::vector<bool>(3, true)), crp::InputError);
  red::Params bad;
  bad.exits = 4;
  CHECK_THROWS_AS(red::reduce(f, bad), crp::UsageError);
}

TEST_CASE("Fig. 4 solved exactly: OPT within [bound, T] and the plan decodes to a model") {
  const auto f = crp::mpsat::parse(kFig4);
  for (int exits : {3, 2}) {
    red::Params p;
    p.exits = exits;
    const auto r = red::reduce(f, p);
    const auto res = exact(r.instance);
    REQUIRE(res.status == crp::Status::optimal);
    CHECK(res.cost >= r.bound);
    CHECK(res.cost <= r.threshold);
    const auto d = red::decode(r, res.steps);
    CHECK(d.exactly_one);
    CHECK(red::satisfies(f, d.assignment));
    CHECK(replay(r, res.steps).valid);
  }
  red::Params two;
  two.exits = 2;
  const auto r2 = red::reduce(f, two);
  CHECK(r2.instance.exits == std::vector<std::string>{"M", "S"});
  CHECK(r2.bound == (2.0 * 5 + 2) * 1 + 2 * 28);
}

TEST_CASE("pure and unused variables are normalised away, and decoded back") {
  // x1 unused; x3 only positive (pure); x2 in both polarities.
  const auto f = crp::mpsat::parse("p cnf 3 3\n2 3 0\n-2 0\n2 0\n");
  // (x2 v x3) goes with pure x3; x2 then has both (x2) and (-x2): UNSAT core.
  const auto r = red::reduce(f);
  CHECK(r.n == 1);
  CHECK(r.m == 2);
  CHECK(r.forced[3] == 1);
  CHECK(!r.used[1]);
  CHECK(r.instance.meta["eliminated"].size() == 2);
  CHECK(r.instance.meta["input_vars"] == 3);
  const auto res = exact(r.instance);
  REQUIRE(res.status == crp::Status::optimal);
  CHECK(res.cost >= r.threshold + r.unsat_gap);  // UNSAT side of the gap

  const auto g = crp::mpsat::parse("p cnf 3 3\n1 2 0\n-2 0\n-3 -2 0\n");  // SAT, x1 pure, x3 pure
  const auto rg = red::reduce(g);
  const auto rr = exact(rg.instance);
  REQUIRE(rr.status == crp::Status::optimal);
  CHECK(rr.cost <= rg.threshold);
  const auto d = red::decode(rg, rr.steps);
  CHECK(d.assignment[1] == true);   // pure positive
  CHECK(d.assignment[3] == false);  // pure negative
  CHECK(red::satisfies(g, d.assignment));
}

TEST_CASE("the paper's raw reading breaks the threshold on an unused variable") {
  // (x2) and (-x2) are UNSAT; x1 occurs nowhere, so in the raw reading both G1
  // and O1 are free and the budget 2 n w1 buys both G2 and O2.
  const auto f = crp::mpsat::parse("p cnf 2 2\n2 0\n-2 0\n");
  red::Params paper;
  paper.construction = red::Construction::paper;
  const auto r = red::reduce(f, paper);
  CHECK(r.n == 2);
  const auto res = exact(r.instance);
  REQUIRE(res.status == crp::Status::optimal);
  CHECK(res.cost <= r.threshold);  // the claim fails
  const auto fixed = red::reduce(f);
  const auto rf = exact(fixed.instance);
  REQUIRE(rf.status == crp::Status::optimal);
  CHECK(rf.cost >= fixed.threshold + fixed.unsat_gap);
}

TEST_CASE("unit and duplicate clauses") {
  // Duplicate unit and 2-clauses are valid MPSAT (compatible with each other).
  const auto sat = crp::mpsat::parse("p cnf 2 5\n1 0\n1 0\n-1 -2 0\n-1 -2 0\n2 1 0\n");
  const auto r = red::reduce(sat);
  CHECK(r.m == 5);
  CHECK(crp::object_index(r.instance, "lime x1->c1") >= 0);
  CHECK(crp::object_index(r.instance, "lime x1->c2") >= 0);
  std::vector<bool> a{false, true, false};
  const auto steps = red::forward_plan(r, a);
  CHECK(replay(r, steps).valid);
  CHECK(sum(steps) <= r.threshold);
  const auto res = exact(r.instance);
  REQUIRE(res.status == crp::Status::optimal);
  CHECK(res.cost <= r.threshold);
  CHECK(red::satisfies(sat, red::decode(r, res.steps).assignment));

  const auto unsat = crp::mpsat::parse("p cnf 1 3\n1 0\n-1 0\n-1 0\n");
  const auto ru = red::reduce(unsat);
  const auto ur = exact(ru.instance);
  REQUIRE(ur.status == crp::Status::optimal);
  CHECK(ur.cost > ru.threshold);
  CHECK(ur.cost >= ru.threshold + ru.unsat_gap);
}

TEST_CASE("the eps budget: too large an eps is flagged, the default is not") {
  const auto f = crp::mpsat::parse(kFig4);
  CHECK(red::reduce(f).warnings.empty());
  red::Params p;
  p.eps = 0.1;  // 2 eps K = 6.4 > 2 w1
  const auto r = red::reduce(f, p);
  CHECK(r.unsat_gap < 0);
  CHECK(!r.warnings.empty());
  red::Params q;
  q.w2 = 2;  // w2 <= (n - 1) w1
  CHECK(!red::reduce(f, q).warnings.empty());
}

TEST_CASE("a plan with both literal objects before the cap is flagged by decode") {
  const auto f = crp::mpsat::parse("p cnf 1 2\n1 0\n-1 0\n");
  const auto r = red::reduce(f);
  std::vector<bool> before(r.instance.objects.size(), false);
  before[r.green[1]] = before[r.orange[1]] = true;
  const auto d = red::decode_set(r, before);
  CHECK(!d.exactly_one);
  CHECK(d.assignment[1] == true);
}

TEST_CASE("render writes an SVG and a PNG of the layout") {
  const auto f = crp::mpsat::parse(kFig4);
  const auto r = red::reduce(f);
  const std::string dir = std::string(CRP_TEST_TMP) + "/reduction";
  std::filesystem::create_directories(dir);
  red::render(r, dir + "/fig4.svg");
  red::render(r, dir + "/fig4.png");
  std::ifstream svg(dir + "/fig4.svg");
  std::string text((std::istreambuf_iterator<char>(svg)), {});
  CHECK(text.find("<svg") != std::string::npos);
  std::ifstream png(dir + "/fig4.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  CHECK(std::string(magic + 1, 3) == "PNG");
  CHECK_THROWS_AS(red::render(r, dir + "/fig4.gif"), crp::InputError);
}

TEST_CASE("crp reduce on the command line") {
  const std::string dir = std::string(CRP_TEST_TMP) + "/reduction";
  std::filesystem::create_directories(dir);
  {
    std::ofstream os(dir + "/fig4.cnf");
    os << kFig4;
  }
  const std::string bin = CRP_BIN;
  const std::string cmd = bin + " reduce " + dir + "/fig4.cnf --abstract " + dir + "/fig4.json --plan-for sat --plan " +
                          dir + "/fig4.plan.json > " + dir + "/out.txt 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const auto inst = crp::read_instance(dir + "/fig4.json");
  CHECK(inst.objects.size() == 37);
  const auto v = crp::check::check_plan_files(dir + "/fig4.json", dir + "/fig4.plan.json");
  CHECK(v.valid);
  CHECK(v.cost <= inst.meta["threshold"].get<double>());
  {
    std::ofstream os(dir + "/bad.cnf");
    os << "p cnf 2 1\n1 -2 0\n";  // not monotone
  }
  const std::string bad = bin + " reduce " + dir + "/bad.cnf --abstract " + dir + "/bad.json > /dev/null 2>&1";
  const int rc = std::system(bad.c_str());
  CHECK(WEXITSTATUS(rc) == 3);
  CHECK(!std::filesystem::exists(dir + "/bad.json"));
}

TEST_CASE("shipped reduced instances are what crp reduce produces today") {
  const std::string dir = std::string(CRP_SOURCE_DIR) + "/instances/data/";
  struct Case {
    std::string instance;
    int exits;
  };
  for (const Case& c : {Case{"reduced-unsat_units.json", 3}, Case{"reduced-unsat_units-2exits.json", 2}}) {
    INFO(c.instance);
    const auto shipped = crp::read_instance(dir + c.instance);
    red::Params p;
    p.exits = c.exits;
    const auto r = red::reduce(crp::mpsat::read_file(dir + "unsat_units.cnf"), p);
    auto fresh = crp::instance_to_json(r.instance);
    auto old = crp::instance_to_json(shipped);
    fresh.erase("name");
    old.erase("name");
    CHECK(fresh == old);
    // And the formula it came from is recorded in meta.
    CHECK(crp::mpsat::parse(shipped.meta.at("formula").get<std::string>()).clauses.size() == 2);
  }
}

TEST_CASE("object order and wiring follow the layout: Section 4.2 gadgets, then 4.3 connections and clauses, then 4.4 cap and grays") {
  const auto f = crp::mpsat::parse(kFig4);
  const auto r = red::reduce(f);
  const auto& objs = r.instance.objects;
  REQUIRE(objs.size() == 37);
  // Per variable G_i, O_i, P_i (Fig. 4 keeps every variable, in order).
  for (int i = 1; i <= 5; ++i) {
    CHECK(objs[3 * (i - 1)].name == "G" + std::to_string(i));
    CHECK(objs[3 * (i - 1) + 1].name == "O" + std::to_string(i));
    CHECK(objs[3 * (i - 1) + 2].name == "P" + std::to_string(i));
    CHECK(r.green[i] == 3 * (i - 1));
    CHECK(r.purple[i] == 3 * (i - 1) + 2);
  }
  // Then one connection per literal, clause by clause, in literal order.
  CHECK(objs[15].name == "lime x1->c1");
  CHECK(objs[16].name == "lime x2->c1");
  CHECK(objs[17].name == "lime x1->c2");
  CHECK(objs[28].name == "yellow x5->c5");
  // Then the clause objects, the cap and the two grays.
  for (int j = 0; j < 5; ++j) CHECK(objs[29 + j].name == "clause c" + std::to_string(j + 1));
  CHECK(r.cap == 34);
  CHECK(objs[35].name == "gray-left");
  CHECK(objs[36].name == "gray-right");
  // The options each piece gets, with the extras (default) and without.
  CHECK(objs[r.green[1]].options.size() == 5);
  CHECK(objs[15].options.size() == 5);
  CHECK(objs[29].options.size() == 2 * 4);  // c1 has two connections
  red::Params plain;
  plain.extras = false;
  const auto q = red::reduce(f, plain);
  CHECK(q.instance.objects[q.green[1]].options.size() == 2);
  CHECK(q.instance.objects[15].options.size() == 3);
  CHECK(q.instance.objects[29].options.size() == 2 * 2);
  // A clause's side exits need the cap gone; its outer option from M does not.
  CHECK(requires_names(q, 29, 0) == std::vector<std::string>{"lime x1->c1"});
  CHECK(requires_names(q, 29, 1) == std::vector<std::string>{"lime x1->c1", "cap"});
}

TEST_CASE("GrayRule::all: each gray waits for every clause of its side") {
  red::Params p;
  p.gray = red::GrayRule::all;
  const auto r = red::reduce(crp::mpsat::parse(kFig4), p);
  CHECK(requires_names(r, object(r, "gray-left"), 0) ==
        std::vector<std::string>{"clause c1", "clause c2", "clause c3"});
  CHECK(requires_names(r, object(r, "gray-right"), 0) == std::vector<std::string>{"clause c4", "clause c5"});
  CHECK(r.instance.meta["gray_rule"] == "all");
}
