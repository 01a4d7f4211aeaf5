// Tests of the command-line contract of the shared spec (crp-abstract.md,
// "Command-line contract"; docs/formats.md#exit-codes): `crp solve`, `crp check`,
// `crp solvers` and `crp export pddl` are run as processes (CRP_BIN) on files
// under CRP_TEST_TMP, checking exit codes 0/1/2/3, that bad input gives one
// message on stderr, and that a failed command leaves no (partial) output file.
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

using nlohmann::json;

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

std::string tmp(const std::string& name) { return std::string(CRP_TEST_TMP) + "/cli_test_" + name; }
std::string data(const std::string& name) { return std::string(CRP_SOURCE_DIR) + "/instances/data/" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool exists(const std::string& path) { return static_cast<bool>(std::ifstream(path)); }

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Runs `crp ARGS` with stdout and stderr captured in files. The capture files
// are named by process id, because ctest runs test cases in parallel.
Run run_crp(const std::string& args) {
  const std::string id = std::to_string(::getpid());
  const std::string o = tmp("stdout-" + id + ".txt"), e = tmp("stderr-" + id + ".txt");
  std::string cmd = std::string("'") + CRP_BIN + "' " + args + " >'" + o + "' 2>'" + e + "'";
  int st = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string q(const std::string& path) { return "'" + path + "'"; }

}  // namespace

TEST_CASE("crp solvers lists every registered solver with its parameters") {
  Run r = run_crp("solvers");
  REQUIRE(r.code == 0);
  for (const auto& s : crp::solver_registry()) {
    INFO(s.name);
    CHECK(has(r.out, s.name + "  (" + (s.exact ? "exact" : "heuristic, not exact") +
                         (s.scenes_only ? ", scenes only)" : ")")));
    for (const auto& p : s.params)
      CHECK(has(r.out, "    " + p.name + "  " + (!p.choices.empty() ? "choice" : p.integer ? "integer" : "real")));
  }
  CHECK(has(r.out, "lookahead"));
  CHECK(has(r.out, "k  integer  default 3"));
  CHECK(has(r.out, "inner  choice  default greedy  one of greedy|lookahead|astar"));
}

TEST_CASE("crp solve writes a plan that crp check accepts, for every solver") {
  for (const auto& s : crp::solver_registry()) {
    INFO(s.name);
    if (s.scenes_only) continue;  // refused on abstract instances: tested in tests/geometry
    const std::string out = tmp("plan_" + s.name + ".json");
    std::remove(out.c_str());
    Run r = run_crp("solve " + q(data("three-exits.json")) + " --solver " + s.name + " --seed 7 -o " + q(out));
    REQUIRE(r.code == 0);
    json plan = json::parse(slurp(out));
    CHECK(plan["format"] == "crp-plan");
    CHECK(plan["solver"] == s.name);
    CHECK(plan["instance"] == "three-exits");
    CHECK(has(r.err, "seed="));
    if (s.exact) {
      CHECK(plan["status"] == "optimal");
      CHECK(plan["cost"].get<double>() == Approx(18.5));
    }
    Run c = run_crp("check " + q(data("three-exits.json")) + " " + q(out));
    CHECK(c.code == 0);
    CHECK(has(c.out, "valid cost="));
  }
}

TEST_CASE("crp solve to stdout: seed and solver parameters are stored") {
  Run r = run_crp("solve " + q(data("fig-example.json")) + " --solver dp --seed 42");
  REQUIRE(r.code == 0);
  json plan = json::parse(r.out);
  CHECK(plan["seed"] == 42);
  CHECK(plan["cost"] == 8.5);
  CHECK(plan["status"] == "optimal");
  r = run_crp("solve " + q(data("fig-example.json")) + " --solver lookahead:k=2");
  REQUIRE(r.code == 0);
  CHECK(json::parse(r.out)["params"]["k"] == 2);
}

TEST_CASE("crp solve proves the shipped cycle infeasible and crp check agrees") {
  const std::string out = tmp("cycle_plan.json");
  Run r = run_crp("solve " + q(data("cycle-infeasible.json")) + " --solver dp -o " + q(out));
  REQUIRE(r.code == 0);
  json plan = json::parse(slurp(out));
  CHECK(plan["status"] == "infeasible");
  CHECK_FALSE(plan.contains("steps"));
  Run c = run_crp("check " + q(data("cycle-infeasible.json")) + " " + q(out));
  CHECK(c.code == 0);
  CHECK(c.out == "valid status=infeasible\n");
}

TEST_CASE("crp solve: usage errors exit 2 and write nothing") {
  const std::string out = tmp("usage_plan.json");
  std::remove(out.c_str());
  for (const std::string& args :
       {std::string("--solver nope"), std::string("--solver lookahead:k=99"), std::string("--solver dp:x=1"),
        std::string("--solver lookahead:k=two"), std::string("--time-limit -1"), std::string("--time-limit abc"),
        std::string("--max-states 0"), std::string("--seed -5"), std::string("--bogus"),
        std::string("--max-memory 12X"), std::string("--max-memory 512K"), std::string("--max-memory -1G"),
        std::string("--max-memory 99999999999T")}) {
    INFO(args);
    Run r = run_crp("solve " + q(data("fig-example.json")) + " " + args + " -o " + q(out));
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK(has(r.err, "usage error"));
    CHECK(r.out.empty());
    CHECK_FALSE(exists(out));
  }
  CHECK(run_crp("solve").code == 2);
  CHECK(run_crp("").code == 2);
  CHECK(run_crp("frobnicate").code == 2);
}

TEST_CASE("crp solve --max-memory: a tiny cap stops astar cleanly with memory-limit and its bound") {
  const std::string out = tmp("memcap.json");
  // A 30-object hard instance needs far more than 1 MiB of tables; the
  // process itself holds more than 1M too, so the cap is met at once.
  const std::string inst = tmp("memcap-instance.json");
  crp::RandomSpec spec = crp::random_preset("hard");
  spec.objects = 30;
  write(inst, crp::instance_to_json(crp::random_instance(spec)).dump());
  Run r = run_crp("solve " + q(inst) + " --max-memory 1M -o " + q(out));
  REQUIRE(r.code == 0);
  const auto plan = nlohmann::json::parse(slurp(out));
  CHECK(plan["status"] == "feasible");
  CHECK(plan["stop_reason"] == "memory-limit");
  CHECK(plan["lower_bound"].get<double>() <= plan["cost"].get<double>());
  CHECK(run_crp("solve " + q(data("fig-example.json")) + " --max-memory 4G -o " + q(out)).code == 0);
}

TEST_CASE("crp solve: bad input exits 3 with one message naming the place and no output file") {
  json good = json::parse(slurp(data("fig-example.json")));
  struct Case {
    std::string text, expect;
  };
  json d1 = good;
  d1["objects"][1]["options"][1]["requires"][0] = "ghost";
  json d2 = good;
  d2["exit_travel"][1] = json::array({5, 0});
  json d3 = good;
  d3["version"] = 2;
  std::string overflow = good.dump();
  overflow.replace(overflow.find("9.0"), 3, "1e999");
  std::vector<Case> cases = {
      {"{\"format\": ", "not valid JSON"},
      {d1.dump(), "objects[1].options[1].requires[0]: unknown object 'ghost'"},
      {d2.dump(), "exit_travel[1]: matrix is not square"},
      {d3.dump(), "version: unsupported version 2"},
      {overflow, "objects[1].options[0].cost: not valid JSON"},
  };
  const std::string in = tmp("bad_instance.json");
  const std::string out = tmp("bad_plan.json");
  for (const auto& c : cases) {
    INFO(c.expect);
    write(in, c.text);
    write(out, "OLD");  // an existing file is left untouched
    Run r = run_crp("solve " + q(in) + " -o " + q(out));
    CHECK(r.code == 3);
    CHECK(lines(r.err) == 1);
    CHECK(has(r.err, in + ": "));
    CHECK(has(r.err, c.expect));
    CHECK(r.out.empty());
    CHECK(slurp(out) == "OLD");
    std::remove(out.c_str());
    r = run_crp("solve " + q(in) + " -o " + q(out));
    CHECK(r.code == 3);
    CHECK_FALSE(exists(out));
  }
  Run r = run_crp("solve " + q(tmp("does-not-exist.json")));
  CHECK(r.code == 3);
  CHECK(has(r.err, "cannot open file"));
  // An output path that cannot be written is reported, not crashed on.
  r = run_crp("solve " + q(data("fig-example.json")) + " -o " + q(tmp("no-such-dir/plan.json")));
  CHECK(r.code == 3);
  CHECK(has(r.err, "cannot write output file"));
}

TEST_CASE("crp check: 0 valid, 1 invalid, 3 unreadable, 2 usage") {
  const std::string inst = data("fig-example.json");
  const std::string plan = tmp("check_plan.json");
  REQUIRE(run_crp("solve " + q(inst) + " --solver dp -o " + q(plan)).code == 0);
  Run r = run_crp("check " + q(inst) + " " + q(plan));
  CHECK(r.code == 0);
  CHECK(r.out == "valid cost=8.5\n");

  json p = json::parse(slurp(plan));
  p["steps"][1]["cost"] = 1.5;
  const std::string bad = tmp("check_bad_plan.json");
  write(bad, p.dump());
  r = run_crp("check " + q(inst) + " " + q(bad));
  CHECK(r.code == 1);
  CHECK(has(r.out, "invalid: steps[1]: cost 1.5"));
  CHECK(lines(r.out) == 1);

  write(bad, "{\"format\": \"crp-plan\"");
  r = run_crp("check " + q(inst) + " " + q(bad));
  CHECK(r.code == 3);
  CHECK(lines(r.err) == 1);
  CHECK(has(r.err, bad + ": not valid JSON"));

  r = run_crp("check " + q(inst) + " " + q(tmp("missing.json")));
  CHECK(r.code == 3);
  CHECK(has(r.err, "cannot open file"));
  r = run_crp("check " + q(tmp("missing.json")) + " " + q(plan));
  CHECK(r.code == 3);

  CHECK(run_crp("check " + q(inst)).code == 2);
  CHECK(run_crp("check").code == 2);
}

TEST_CASE("crp export pddl writes both files and prints the scale, failures write neither") {
  const std::string dom = tmp("domain.pddl"), prob = tmp("problem.pddl");
  std::remove(dom.c_str());
  std::remove(prob.c_str());
  Run r = run_crp("export pddl " + q(data("fig-example.json")) + " " + q(dom) + " " + q(prob));
  REQUIRE(r.code == 0);
  CHECK(r.out == "scale=10\n");
  CHECK(has(slurp(dom), "(define (domain crp-fig-example)"));
  CHECK(has(slurp(prob), "(:metric minimize (total-cost))"));
  r = run_crp("export pddl " + q(data("fig-example.json")) + " " + q(dom) + " " + q(prob) + " --scale 1000");
  CHECK(r.code == 0);
  CHECK(r.out == "scale=1000\n");
  CHECK(has(slurp(dom), "(increase (total-cost) 1500)"));

  std::remove(dom.c_str());
  std::remove(prob.c_str());
  const std::string in = tmp("bad_export.json");
  write(in, "{\"format\": \"crp-abstract\", \"version\": 1}");
  r = run_crp("export pddl " + q(in) + " " + q(dom) + " " + q(prob));
  CHECK(r.code == 3);
  CHECK(lines(r.err) == 1);
  CHECK(has(r.err, "missing required field 'exits'"));
  CHECK_FALSE(exists(dom));
  CHECK_FALSE(exists(prob));
  for (const std::string& s : {std::string("-1"), std::string("0"), std::string("1e12"), std::string("x")}) {
    INFO(s);
    r = run_crp("export pddl " + q(data("fig-example.json")) + " " + q(dom) + " " + q(prob) + " --scale " + s);
    CHECK(r.code == 2);
    CHECK_FALSE(exists(dom));
    CHECK_FALSE(exists(prob));
  }
  CHECK(run_crp("export pddl " + q(data("fig-example.json")) + " " + q(dom)).code == 2);
  CHECK(run_crp("export").code == 2);
}

TEST_CASE("crp solve and crp check handle a 256-object instance") {
  crp::RandomSpec spec;
  spec.objects = 256;
  spec.exits = 3;
  spec.seed = 5;
  const std::string in = tmp("big256.json"), out = tmp("big256_plan.json");
  write(in, crp::instance_to_json(crp::random_instance(spec)).dump());
  Run r = run_crp("solve " + q(in) + " --solver greedy -o " + q(out));
  REQUIRE(r.code == 0);
  json plan = json::parse(slurp(out));
  CHECK(plan["steps"].size() == 256);
  Run c = run_crp("check " + q(in) + " " + q(out));
  CHECK(c.code == 0);
  CHECK(has(c.out, "valid cost="));
}
