// Tests of the independent plan checker (verify/check/src/check.cpp; docs/formats.md
// #checker): valid plans are accepted with their replayed cost; every kind of
// corruption (wrong cost, option, object, duplicate or missing step, violated
// requirement, wrong enter/leave, total mismatch, inconsistent status) is
// rejected; malformed files are "unreadable" (exit 3), and so are inputs past
// the limits of docs/formats.md "Input limits" (not a regular file, too
// large, too deep, 1e309, over 1024 exits), with bad values quoted by a short
// prefix. A property test replays
// plans of a registry solver on seeded random instances and checks that random
// single-field corruptions are always rejected.
#include <crp/check.hpp>
#include <crp/input.hpp>
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

using nlohmann::json;
using crp::check::check_plan_text;
using crp::check::Verdict;

namespace {

// The shared spec's example instance. Optimum: a (2), then b by option 1
// (travel M->L 5 + 1.5): 8.5.
const char* kFig = R"({
  "format": "crp-abstract", "version": 1, "name": "fig-example",
  "exits": ["M", "L", "R"], "start": "M",
  "exit_travel": [[0, 5, 5], [5, 0, 10], [5, 10, 0]],
  "objects": [
    {"name": "a", "options": [{"enter": "M", "leave": "M", "cost": 2.0, "requires": []}]},
    {"name": "b", "options": [
      {"enter": "M", "leave": "M", "cost": 9.0, "requires": []},
      {"enter": "L", "leave": "M", "cost": 1.5, "requires": ["a"]}
    ]}
  ]
})";

json good_plan() {
  return json::parse(R"({
    "format": "crp-plan", "version": 1, "instance": "fig-example",
    "solver": "hand", "params": {}, "seed": 1, "status": "optimal",
    "cost": 8.5, "lower_bound": 8.5,
    "steps": [
      {"object": "a", "option": 0, "enter": "M", "leave": "M", "cost": 2.0},
      {"object": "b", "option": 1, "enter": "L", "leave": "M", "cost": 6.5}
    ]
  })");
}

Verdict run(const json& plan, const std::string& inst = kFig) { return check_plan_text(inst, plan.dump()); }

bool has(const std::string& msg, const std::string& part) { return msg.find(part) != std::string::npos; }

void expect_invalid(const json& plan, const std::string& part, const std::string& inst = kFig) {
  Verdict v = run(plan, inst);
  INFO(plan.dump());
  INFO(v.message);
  CHECK(v.readable);
  CHECK_FALSE(v.valid);
  CHECK(has(v.message, part));
}

void expect_unreadable(const std::string& inst, const std::string& plan, const std::string& part) {
  Verdict v = check_plan_text(inst, plan);
  INFO(v.message);
  CHECK_FALSE(v.readable);
  CHECK_FALSE(v.valid);
  CHECK(has(v.message, part));
}

}  // namespace

TEST_CASE("a correct plan is valid and its replayed cost is returned") {
  Verdict v = run(good_plan());
  INFO(v.message);
  CHECK(v.readable);
  CHECK(v.valid);
  CHECK(v.cost == 8.5);
  CHECK(v.status == "optimal");
  // Another valid (non-optimal) order: b by option 0 first, then a.
  json p = good_plan();
  p["status"] = "feasible";
  p["steps"] = json::parse(R"([{"object": "b", "option": 0, "enter": "M", "leave": "M", "cost": 9},
                              {"object": "a", "option": 0, "enter": "M", "leave": "M", "cost": 2}])");
  p["cost"] = 11;
  v = run(p);
  CHECK(v.valid);
  CHECK(v.cost == 11.0);
}

TEST_CASE("costs agree within 1e-9 relative plus 1e-9 absolute") {
  json p = good_plan();
  p["steps"][1]["cost"] = 6.5 + 5e-10;
  p["cost"] = 8.5 + 5e-10;
  CHECK(run(p).valid);
  p["steps"][1]["cost"] = 6.5 + 1e-7;
  CHECK_FALSE(run(p).valid);
}

TEST_CASE("the checker uses the shortest-path closure of exit_travel") {
  // L->R is 10 directly but 2 through M: the step must cost 2 + 1.
  const char* inst = R"({"format": "crp-abstract", "version": 1, "exits": ["M", "L", "R"], "start": "L",
    "exit_travel": [[0, 1, 1], [1, 0, 10], [1, 10, 0]],
    "objects": [{"name": "x", "options": [{"enter": "R", "leave": "R", "cost": 1}]}]})";
  json p = json::parse(R"({"format": "crp-plan", "version": 1, "status": "feasible", "cost": 3,
    "steps": [{"object": "x", "option": 0, "enter": "R", "leave": "R", "cost": 3}]})");
  Verdict v = check_plan_text(inst, p.dump());
  INFO(v.message);
  CHECK(v.valid);
  p["steps"][0]["cost"] = 11;
  p["cost"] = 11;
  CHECK_FALSE(check_plan_text(inst, p.dump()).valid);
}

TEST_CASE("corrupted plans are rejected with the reason") {
  json p = good_plan();
  p["steps"][1]["cost"] = 1.5;  // travel omitted
  expect_invalid(p, "steps[1]: cost 1.5 but travel 5 + option cost 1.5 = 6.5");

  p = good_plan();
  p["steps"][1]["option"] = 2;
  expect_invalid(p, "steps[1]: option 2 out of range (object 'b' has 2 options)");
  p["steps"][1]["option"] = -1;
  expect_invalid(p, "option -1 out of range");

  p = good_plan();
  p["steps"][1]["option"] = 0;  // enter/leave/cost left as for option 1
  expect_invalid(p, "steps[1]: enter 'L' but option 0 of 'b' enters at 'M'");

  p = good_plan();
  p["steps"][0]["object"] = "zzz";
  expect_invalid(p, "steps[0]: unknown object 'zzz'");

  p = good_plan();
  p["steps"].push_back(p["steps"][0]);
  p["cost"] = 10.5;
  expect_invalid(p, "steps[2]: object 'a' was already removed at steps[0]");

  p = good_plan();
  p["steps"].erase(1);
  p["cost"] = 2.0;
  expect_invalid(p, "object 'b' is never removed");

  p = good_plan();  // b by option 1 before a: requirement violated
  p["steps"] = json::array({p["steps"][1], p["steps"][0]});
  expect_invalid(p, "steps[0]: option 1 of 'b' requires 'a', which is not yet removed");

  p = good_plan();
  p["steps"][0]["leave"] = "L";
  expect_invalid(p, "steps[0]: leave 'L' but option 0 of 'a' leaves at 'M'");
  p = good_plan();
  p["steps"][1]["enter"] = "M";
  expect_invalid(p, "steps[1]: enter 'M' but option 1 of 'b' enters at 'L'");

  p = good_plan();
  p["cost"] = 8.0;
  expect_invalid(p, "total cost 8 but the steps sum to 8.5");

  p = good_plan();
  p["instance"] = "other";
  expect_invalid(p, "the plan is for instance 'other' but the instance file is named 'fig-example'");
}

TEST_CASE("status and the other fields must be consistent") {
  json p = good_plan();
  p.erase("steps");
  expect_invalid(p, "status 'optimal' but the plan has no 'steps'");
  p["status"] = "feasible";
  expect_invalid(p, "status 'feasible' but the plan has no 'steps'");

  p = good_plan();
  p["status"] = "infeasible";
  expect_invalid(p, "status 'infeasible' but the plan has 'steps'");
  p["status"] = "unknown";
  expect_invalid(p, "status 'unknown' but the plan has 'steps'");

  p = good_plan();
  p.erase("cost");
  expect_invalid(p, "the plan has steps but no 'cost'");

  p = good_plan();
  p["lower_bound"] = 9.0;
  expect_invalid(p, "lower_bound 9 exceeds the plan's cost 8.5");

  // No steps: unknown is fine, a claimed cost is not, and infeasible must be true.
  json q = json::parse(R"({"format": "crp-plan", "version": 1, "status": "unknown", "lower_bound": 3})");
  CHECK(run(q).valid);
  q["cost"] = 8.5;
  expect_invalid(q, "status 'unknown' but the plan claims a cost");
  q.erase("cost");
  q["status"] = "infeasible";
  expect_invalid(q, "status 'infeasible' but the instance has a plan");
}

TEST_CASE("an infeasible claim is accepted only when no plan exists") {
  const char* cyc = R"({"format": "crp-abstract", "version": 1, "exits": ["X"], "start": "X",
    "objects": [
      {"name": "free", "options": [{"enter": "X", "leave": "X", "cost": 1}]},
      {"name": "p", "options": [{"enter": "X", "leave": "X", "cost": 1, "requires": ["q"]},
                                {"enter": "X", "leave": "X", "cost": 1, "requires": ["free", "r"]}]},
      {"name": "q", "options": [{"enter": "X", "leave": "X", "cost": 1, "requires": ["r"]}]},
      {"name": "r", "options": [{"enter": "X", "leave": "X", "cost": 1, "requires": ["p"]}]}]})";
  json q = json::parse(R"({"format": "crp-plan", "version": 1, "status": "infeasible"})");
  Verdict v = check_plan_text(cyc, q.dump());
  INFO(v.message);
  CHECK(v.valid);
  // Break the cycle (r no longer needs p): now a plan exists.
  std::string open = cyc;
  open.replace(open.rfind("\"requires\": [\"p\"]"), 17, "\"requires\": []");
  CHECK_FALSE(check_plan_text(open, q.dump()).valid);
}

TEST_CASE("malformed instance or plan files are unreadable (exit 3), not invalid") {
  std::string gp = good_plan().dump();
  expect_unreadable("{", gp, "instance: not valid JSON");
  expect_unreadable(kFig, "[1,", "plan: not valid JSON");
  expect_unreadable(kFig, "{\"cost\": 1e999}", "plan: not valid JSON");
  std::string inst = kFig;
  expect_unreadable(std::string(inst).replace(inst.find("crp-abstract"), 12, "crp-other"), gp,
                    "instance: format: expected \"crp-abstract\"");
  expect_unreadable(std::string(inst).replace(inst.find("\"version\": 1"), 12, "\"version\": 3"), gp,
                    "instance: version: expected 1");
  expect_unreadable(std::string(inst).replace(inst.find("\"cost\": 2.0"), 11, "\"cost\": -2"), gp,
                    "instance: objects[0].options[0].cost: expected a finite number >= 0");
  expect_unreadable(std::string(inst).replace(inst.find("[5, 0, 10]"), 10, "[5, 0]"), gp,
                    "instance: exit_travel[1]: expected a row of 3 numbers");
  expect_unreadable(std::string(inst).replace(inst.find("[\"a\"]"), 5, "[\"b\"]"), gp,
                    "instance: objects[1].options[1].requires[0]: an object cannot require itself");

  json p = good_plan();
  p["format"] = "crp-abstract";
  expect_unreadable(kFig, p.dump(), "plan: format: expected \"crp-plan\"");
  p = good_plan();
  p["version"] = 2;
  expect_unreadable(kFig, p.dump(), "plan: version: expected 1");
  p = good_plan();
  p["status"] = "solved";
  expect_unreadable(kFig, p.dump(), "plan: status: expected optimal, feasible, infeasible or unknown");
  p = good_plan();
  p["steps"][0].erase("enter");
  expect_unreadable(kFig, p.dump(), "plan: steps[0]: missing required field 'enter'");
  p = good_plan();
  p["steps"][1]["option"] = 1.5;
  expect_unreadable(kFig, p.dump(), "plan: steps[1].option: expected an integer option index");
  p = good_plan();
  p["cost"] = "8.5";
  expect_unreadable(kFig, p.dump(), "plan: cost: expected a number");
  p = good_plan();
  p["steps"] = json::object();
  expect_unreadable(kFig, p.dump(), "plan: steps: expected an array");
}

TEST_CASE("check_plan_files names the file it cannot read") {
  std::string dir = CRP_TEST_TMP;
  std::string inst = dir + "/check_test_inst.json";
  std::string plan = dir + "/check_test_plan.json";
  std::ofstream(inst) << kFig;
  std::ofstream(plan) << good_plan().dump();
  auto v = crp::check::check_plan_files(inst, plan);
  CHECK(v.valid);
  v = crp::check::check_plan_files(inst, dir + "/missing-plan.json");
  CHECK_FALSE(v.readable);
  CHECK(has(v.message, "missing-plan.json: cannot open file"));
  std::ofstream(plan) << "{";
  v = crp::check::check_plan_files(inst, plan);
  CHECK_FALSE(v.readable);
  CHECK(has(v.message, plan + ": not valid JSON"));
}

namespace {

// One random single-field corruption of a valid plan; each is invalid by
// construction (see the comments). Returns a short label.
std::string corrupt(json& plan, const crp::Instance& inst, std::mt19937_64& rng) {
  auto& steps = plan["steps"];
  const int n = static_cast<int>(steps.size());
  auto pick = [&](int m) { return static_cast<int>(rng() % static_cast<std::uint64_t>(m)); };
  const int i = pick(n);
  switch (pick(10)) {
    case 0:  // a step cost off by a clear margin
      steps[i]["cost"] = steps[i]["cost"].get<double>() + 0.25 + pick(4);
      return "step cost";
    case 1:  // the total off
      plan["cost"] = plan["cost"].get<double>() + 0.5;
      return "total";
    case 2: {  // option index out of range
      int k = crp::object_index(inst, steps[i]["object"].get<std::string>());
      steps[i]["option"] = static_cast<int>(inst.objects[k].options.size()) + pick(3);
      return "option range";
    }
    case 3:
      steps[i]["object"] = "not-an-object";
      return "unknown object";
    case 4: {  // a duplicated step (the object is then removed twice)
      json copy = steps[i];
      steps.insert(steps.begin() + i + 1, copy);
      return "duplicate";
    }
    case 5:  // a dropped step (that object is then never removed, or needed earlier)
      steps.erase(static_cast<std::size_t>(i));
      return "missing";
    case 6: {  // the enter exit renamed to another exit (or to a non-exit)
      std::string e = steps[i]["enter"].get<std::string>();
      std::string other = "no-such-exit";
      for (const auto& x : inst.exits)
        if (x != e) other = x;
      steps[i]["enter"] = other;
      return "enter";
    }
    case 7:
      plan["status"] = pick(2) ? "infeasible" : "unknown";
      return "status";
    case 8:
      plan.erase("cost");
      return "cost missing";
    default:
      plan["lower_bound"] = plan["cost"].get<double>() + 1.0;
      return "lower bound";
  }
}

}  // namespace

TEST_CASE("property: registry plans on random instances are valid and single corruptions are rejected") {
  const crp::SolverInfo* solver = crp::find_solver("greedy");
  if (!solver) solver = &crp::solver_registry().front();
  crp::SolverChoice choice;
  choice.info = solver;
  for (const auto& ps : solver->params) choice.params[ps.name] = ps.def;
  std::mt19937_64 rng(20240601);
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    crp::RandomSpec spec;
    spec.objects = 3 + static_cast<int>(seed % 8);
    spec.exits = 1 + static_cast<int>(seed % 3);
    spec.seed = seed;
    crp::Instance inst = crp::random_instance(spec);
    crp::AbstractProblem problem(inst);
    crp::RunOptions opt;
    opt.seed = seed;
    opt.limits.max_expansions = 200000;
    crp::Result r = crp::solve(problem, choice, opt);
    if (r.status != crp::Status::optimal && r.status != crp::Status::feasible) continue;
    const std::string inst_text = crp::instance_to_json(inst).dump();
    json plan = crp::plan_to_json(problem, inst.name, choice, opt, r);
    Verdict v = check_plan_text(inst_text, plan.dump());
    INFO("seed " << seed << ": " << v.message);
    REQUIRE(v.valid);
    CHECK(v.cost == Approx(r.cost).epsilon(1e-12));
    for (int t = 0; t < 5; ++t) {
      json bad = plan;
      std::string what = corrupt(bad, inst, rng);
      Verdict w = check_plan_text(inst_text, bad.dump());
      INFO("corruption " << what << ": " << bad.dump());
      CHECK(w.readable);
      CHECK_FALSE(w.valid);
    }
    ++checked;
  }
  CHECK(checked >= 100);
}

// ------------------------------------------- input limits (docs/formats.md, "Input limits") ---

namespace {

std::string limit_path(const std::string& name) {
  return std::string(CRP_TEST_TMP) + "/check_limits_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace

TEST_CASE("check_plan_files: a directory, a FIFO, a device and an oversized file are unreadable, one message each") {
  const std::string inst = limit_path("inst.json"), plan = limit_path("plan.json");
  std::ofstream(inst) << kFig;
  std::ofstream(plan) << good_plan().dump();
  REQUIRE(crp::check::check_plan_files(inst, plan).valid);

  const std::string fifo = limit_path("fifo");
  std::remove(fifo.c_str());
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);  // never opened: reading it would block without a writer
  const std::string big = limit_path("big.json");
  std::ofstream(big) << "{";
  std::filesystem::resize_file(big, crp::input::kMaxFileBytes + 1);  // sparse: costs no disk
  struct Case {
    std::string path, why;
  };
  for (const Case& c : {Case{CRP_TEST_TMP, "is a directory, not a file"},
                        Case{fifo, "not a regular file (a FIFO, socket or device)"},
                        Case{"/dev/null", "not a regular file (a FIFO, socket or device)"},
                        Case{big, "file too large"}}) {
    for (bool as_plan : {false, true}) {
      INFO(c.path << (as_plan ? " as the plan" : " as the instance"));
      const Verdict v = as_plan ? crp::check::check_plan_files(inst, c.path) : crp::check::check_plan_files(c.path, plan);
      CHECK_FALSE(v.readable);
      CHECK(v.message == c.path + ": " + c.why +
                             (c.why == "file too large" ? " (" + std::to_string(crp::input::kMaxFileBytes + 1) +
                                                              " bytes; the limit is " +
                                                              std::to_string(crp::input::kMaxFileBytes) + ")"
                                                        : ""));
      CHECK(v.message.find('\n') == std::string::npos);
    }
  }
  std::remove(fifo.c_str());
  std::remove(big.c_str());
}

TEST_CASE("checker: 1e309, NaN and deep nesting are unreadable; a bad value is quoted by a short prefix") {
  const std::string gp = good_plan().dump();
  std::string inst = kFig;
  // A number out of the range of a double, and JSON's missing NaN.
  expect_unreadable(std::string(inst).replace(inst.find("\"cost\": 2.0"), 11, "\"cost\": 1e309"), gp,
                    "instance: not valid JSON");
  expect_unreadable(std::string(inst).replace(inst.find("\"cost\": 2.0"), 11, "\"cost\": NaN"), gp,
                    "instance: not valid JSON");
  json p = good_plan();
  std::string pt = p.dump();
  expect_unreadable(kFig, std::string(pt).replace(pt.find("8.5"), 3, "1e309"), "plan: not valid JSON");
  // 300,000 nested arrays: refused while parsing, before any document is built.
  const std::string deep = std::string(300000, '[') + std::string(300000, ']');
  expect_unreadable(deep, gp, "instance: (document): nesting deeper than 256 levels");
  expect_unreadable(kFig, "{\"meta\": " + deep + "}", "plan: (document): nesting deeper than 256 levels");

  // A megabyte-long name is quoted by its first 60 characters and its length.
  const std::string huge(1000000, 'x');
  p = good_plan();
  p["steps"][0]["object"] = huge;
  Verdict v = run(p);
  CHECK(v.readable);
  CHECK_FALSE(v.valid);
  CHECK(has(v.message, "unknown object '" + huge.substr(0, 60) + "... (1000000 characters)'"));
  CHECK(v.message.size() < 200);
  p = good_plan();
  p["status"] = huge;
  v = run(p);
  CHECK_FALSE(v.readable);
  CHECK(v.message.size() < 200);
  // The JSON library's own message quotes the token it was reading: cut too.
  v = check_plan_text("{\"name\": \"" + huge + "\x01\"}", gp);
  CHECK_FALSE(v.readable);
  CHECK(has(v.message, "instance: not valid JSON"));
  CHECK(has(v.message, " characters)"));
  CHECK(v.message.size() < 400);
  v = check_plan_text("{\"cost\": 1" + std::string(1000, '0') + "e400}", gp);
  CHECK_FALSE(v.readable);
  CHECK(v.message.size() < 400);
}

TEST_CASE("checker: at most 1024 exits are read, and the feasibility test is linear in the requirements") {
  json inst = json::parse(kFig);
  inst["exits"] = json::array();
  for (int i = 0; i < 1025; ++i) inst["exits"].push_back("x" + std::to_string(i));
  inst["start"] = "x0";
  inst.erase("exit_travel");  // would be 1025 x 1025: refused before it is read
  Verdict v = check_plan_text(inst.dump(), good_plan().dump());
  CHECK_FALSE(v.readable);
  CHECK(v.message == "instance: exits: 1025 exits; at most 1024 are read");

  // A chain of 20,000 objects, object k requiring k + 1: one plan exists (in
  // reverse file order), so an infeasible claim is invalid; closing the chain
  // into a cycle makes the same claim valid.
  const int n = 20000;
  json chain = {{"format", "crp-abstract"}, {"version", 1}, {"exits", {"M"}}, {"start", "M"}, {"objects", json::array()}};
  for (int k = 0; k < n; ++k) {
    json req = k + 1 < n ? json::array({"o" + std::to_string(k + 1)}) : json::array();
    chain["objects"].push_back(
        {{"name", "o" + std::to_string(k)},
         {"options", {{{"enter", "M"}, {"leave", "M"}, {"cost", 1}, {"requires", req}}}}});
  }
  json claim = {{"format", "crp-plan"}, {"version", 1}, {"status", "infeasible"}};
  v = check_plan_text(chain.dump(), claim.dump());
  CHECK(v.readable);
  CHECK_FALSE(v.valid);
  CHECK(has(v.message, "status 'infeasible' but the instance has a plan"));
  chain["objects"][n - 1]["options"][0]["requires"] = json::array({"o0"});
  v = check_plan_text(chain.dump(), claim.dump());
  CHECK(v.valid);
}
