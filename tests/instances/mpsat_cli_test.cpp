// Tests of `crp mpsat check|solve|gen|render|enum` (shared spec mpsat.md):
// exit codes 0/2/3 and 10/20, SAT-competition output lines whose model
// satisfies the formula, seeds and planted assignments in gen's comments.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <sstream>

namespace {

struct Run {
  int code;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Run crp_run(const std::string& args) {
  const std::string dir = std::string(CRP_TEST_TMP) + "/mpsat_cli";
  std::filesystem::create_directories(dir);
  // Per-process capture files: ctest runs test cases in parallel processes.
  const std::string pid = std::to_string(::getpid());
  const std::string out = dir + "/out-" + pid + ".txt", err = dir + "/err-" + pid + ".txt";
  const std::string cmd = std::string("\"") + CRP_BIN + "\" " + args + " >\"" + out + "\" 2>\"" + err + "\"";
  const int st = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(st));
  return {WEXITSTATUS(st), slurp(out), slurp(err)};
}

std::string data(const std::string& name) { return std::string(CRP_SOURCE_DIR) + "/instances/data/" + name; }

std::string tmp(const std::string& name) { return std::string(CRP_TEST_TMP) + "/mpsat_cli/" + name; }

void write(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// Parses the "v ... 0" lines into an assignment and checks every clause.
bool model_satisfies(const std::string& out, const crp::mpsat::Formula& f) {
  std::vector<int> value(static_cast<std::size_t>(f.num_vars) + 1, 0);
  std::istringstream lines(out);
  std::string line;
  bool ended = false;
  while (std::getline(lines, line)) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream toks(line.substr(2));
    int l;
    while (toks >> l) {
      if (l == 0) {
        ended = true;
        break;
      }
      value[std::abs(l)] = l > 0 ? 1 : -1;
    }
  }
  if (!ended) return false;
  for (int v = 1; v <= f.num_vars; ++v)
    if (value[v] == 0) return false;
  for (const auto& c : f.clauses) {
    bool ok = false;
    for (int l : c) ok = ok || (l > 0 ? value[l] == 1 : value[-l] == -1);
    if (!ok) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("cli mpsat check: 0 valid, 3 invalid with the rule on stderr", "[mpsat][cli]") {
  auto r = crp_run("mpsat check " + data("fig4.cnf"));
  CHECK(r.code == 0);
  CHECK(r.out.find("5 variables, 5 clauses (3 positive, 2 negative)") != std::string::npos);
  r = crp_run("mpsat check " + data("bad_crossing.cnf"));
  CHECK(r.code == 3);
  CHECK(r.out.empty());
  CHECK(r.err.find("rule 4") != std::string::npos);
  write(tmp("garbage.cnf"), "p cnf 2 1\n1 two 0\n");
  r = crp_run("mpsat check " + tmp("garbage.cnf"));
  CHECK(r.code == 3);
  CHECK(r.err.find("garbage.cnf:2:") != std::string::npos);
  CHECK(crp_run("mpsat check " + tmp("missing.cnf")).code == 3);
  CHECK(crp_run("mpsat check").code == 2);
}

TEST_CASE("cli mpsat solve: SAT-competition lines, exit 10 / 20 / 3", "[mpsat][cli]") {
  auto r = crp_run("mpsat solve " + data("fig4.cnf"));
  CHECK(r.code == 10);
  CHECK(r.out.rfind("s SATISFIABLE\n", 0) == 0);
  CHECK(model_satisfies(r.out, crp::mpsat::read_file(data("fig4.cnf"))));
  r = crp_run("mpsat solve " + data("unsat_pairs.cnf"));
  CHECK(r.code == 20);
  CHECK(r.out == "s UNSATISFIABLE\n");
  r = crp_run("mpsat solve " + data("bad_mixed.cnf"));
  CHECK(r.code == 3);
  CHECK(r.out.empty());
  // Long models are split over several v lines.
  r = crp_run("mpsat gen --vars 120 --clauses 300 --seed 5 --planted -o " + tmp("big.cnf"));
  REQUIRE(r.code == 0);
  CHECK(r.err.find("seed 5") != std::string::npos);
  r = crp_run("mpsat solve " + tmp("big.cnf"));
  CHECK(r.code == 10);
  CHECK(model_satisfies(r.out, crp::mpsat::read_file(tmp("big.cnf"))));
  std::istringstream lines(r.out);
  std::string line;
  int v_lines = 0;
  while (std::getline(lines, line)) {
    CHECK(line.size() <= 80);
    v_lines += line.rfind("v ", 0) == 0;
  }
  CHECK(v_lines > 1);
}

TEST_CASE("cli mpsat gen: settings, seed and planted assignment in comments", "[mpsat][cli]") {
  auto r = crp_run("mpsat gen --vars 12 --clauses 20 --seed 42 --mix 0.2,0.3,0.5 --window 4");
  REQUIRE(r.code == 0);
  CHECK(r.out.find("c mpsat-gen vars=12 clauses=20 mix=0.2,0.3,0.5 window=4 planted=0 random-order=0 seed=42") !=
        std::string::npos);
  const auto f = crp::mpsat::parse(r.out);
  CHECK(f.clauses.size() == 20);
  CHECK(crp_run("mpsat gen --vars 12 --clauses 20 --seed 42 --mix 0.2,0.3,0.5 --window 4").out == r.out);
  CHECK(crp_run("mpsat gen --vars 12 --clauses 20 --seed 43 --mix 0.2,0.3,0.5 --window 4").out != r.out);

  r = crp_run("mpsat gen --vars 9 --clauses 30 --seed 3 --planted --random-order");
  REQUIRE(r.code == 0);
  const auto g = crp::mpsat::parse(r.out);
  const auto at = r.out.find("c planted ");
  REQUIRE(at != std::string::npos);
  std::istringstream toks(r.out.substr(at + 10, r.out.find('\n', at) - at - 10));
  std::vector<bool> a(10, false);
  int l, count = 0;
  while (toks >> l) {
    a[std::abs(l)] = l > 0;
    ++count;
  }
  CHECK(count == 9);
  for (const auto& c : g.clauses) {
    bool ok = false;
    for (int x : c) ok = ok || (x > 0 ? a[x] : !a[-x]);
    CHECK(ok);
  }
  CHECK(crp_run("mpsat gen --vars 5 --clauses 5").code == 2);  // --seed is required
  CHECK(crp_run("mpsat gen --vars 5 --clauses 5 --seed 1 --mix 1,x,1").code == 2);
  CHECK(crp_run("mpsat gen --vars 0 --clauses 5 --seed 1").code == 2);
}

TEST_CASE("cli mpsat render and enum", "[mpsat][cli]") {
  auto r = crp_run("mpsat render " + data("fig4.cnf") + " -o " + tmp("fig4.svg"));
  CHECK(r.code == 0);
  CHECK(slurp(tmp("fig4.svg")).find("<svg") != std::string::npos);
  CHECK(crp_run("mpsat render " + data("fig4.cnf") + " -o " + tmp("fig4.gif")).code == 2);
  CHECK(crp_run("mpsat render " + data("bad_count.cnf") + " -o " + tmp("bad.svg")).code == 3);
  r = crp_run("mpsat enum --max-vars 2 --max-clauses 2 -o " + tmp("enum"));
  CHECK(r.code == 0);
  CHECK(r.out.find("total ") != std::string::npos);
  // Every written file is a valid formula.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp("enum"))) {
    CHECK_NOTHROW(crp::mpsat::read_file(e.path().string()));
    ++files;
  }
  CHECK(r.out.find("total " + std::to_string(files) + " formulas") != std::string::npos);
  CHECK(static_cast<std::size_t>(files) == crp::mpsat::enumerate(2, 2).size());
}
