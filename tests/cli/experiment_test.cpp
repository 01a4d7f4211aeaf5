// Tests of `crp experiment` (cli/cmd_experiment.cpp, docs/experiments.md) run
// as a process (CRP_BIN): a CI-sized smoke run of every experiment with
// complete rows (and the plots when matplotlib is installed); a sweep killed
// midway and rerun on its output gives the rows of an uninterrupted run; the
// union of shards i/N is the unsharded sweep; merge rejects a malformed line
// with exit 3 naming file and line; bad options exit 2. Rows are compared
// without their timing and memory fields; no wall-clock thresholds.
#include "process.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using nlohmann::json;

namespace {

using crp::test::has;
using crp::test::Run;
using crp::test::slurp;

std::string tmp(const std::string& name) { return std::string(CRP_TEST_TMP) + "/experiment_test_" + name; }
std::string q(const std::string& path) { return crp::test::quoted(path); }
Run run_crp(const std::string& args) { return crp::test::run_crp(args, "experiment_test"); }

std::vector<json> rows_of(const std::string& path) {
  std::vector<json> out;
  std::istringstream is(slurp(path));
  std::string line;
  while (std::getline(is, line)) out.push_back(json::parse(line));
  return out;
}

// The rows without the fields the clock or the allocator decides.
std::vector<std::string> stable(const std::vector<json>& rows, bool sorted) {
  std::vector<std::string> out;
  for (json r : rows) {
    for (const char* k : {"time_s", "build_s", "gen_s", "peak_rss_kib", "peak_bytes"}) r.erase(k);
    out.push_back(r.dump());
  }
  if (sorted) std::sort(out.begin(), out.end());
  return out;
}

const char* kFields[] = {"experiment", "setting", "n", "repeat", "seed", "exits", "exit_placement", "solver",
                         "solver_name", "params", "solver_seed", "time_limit", "status", "stop_reason", "cost",
                         "lower_bound", "execution_time_s", "steps", "expanded", "oracle_queries", "peak_bytes",
                         "peak_rss_kib", "time_s", "build_s", "gen_s"};

// A sweep big enough to be killed in the middle: 3 sizes x 3 seeds x 2 solvers.
const std::string kSweep = "experiment fig12 --objects 3:5 --seeds 1:3 --solvers greedy astar --time-limit 600";

}  // namespace

TEST_CASE("crp experiment: a smoke run of every experiment writes complete rows (and plots)") {
  const std::string dir = tmp("smoke");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"fig11", "--settings SRN CRN --objects 3:4 --seeds 1:2 --time-limit 600"},
      {"fig12", "--objects 3,4 --seeds 1 --time-limit 600"},
      {"fig13", "--objects 4 --seeds 1:2 --time-limit 600"},
      {"badcase", "--objects 1:2 --time-limit 600"},
  };
  const std::vector<std::size_t> expect = {2 * 2 * 2, 2 * 4, 2 * 3, 2 * 2};
  std::string all;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string out = dir + "/" + runs[i].first + ".jsonl";
    const Run r = run_crp("experiment " + runs[i].first + " " + runs[i].second + " -o " + q(out));
    INFO(runs[i].first << ": " << r.err);
    REQUIRE(r.code == 0);
    const auto rows = rows_of(out);
    CHECK(rows.size() == expect[i]);
    for (const auto& row : rows) {
      for (const char* k : kFields) CHECK(row.contains(k));
      CHECK(row["experiment"] == runs[i].first);
      CHECK((row["status"] == "optimal" || row["status"] == "feasible"));
      if (row["status"] != "optimal") CHECK(row["stop_reason"] == "");
      CHECK(row["cost"].is_number());
      CHECK(row["steps"] == row["n"]);
    }
    all += slurp(out);
  }
  CHECK(rows_of(dir + "/fig13.jsonl")[0]["exits"] == 3);
  CHECK(rows_of(dir + "/fig13.jsonl")[0]["exit_placement"] == "random");
  CHECK(rows_of(dir + "/badcase.jsonl")[0]["execution_time_s"].is_number());
  // Debian's python3-matplotlib lives under /usr/bin/python3, which another
  // python3 first in PATH (pyenv, a venv) may not see.
  std::string py;
  for (const char* cand : {"/usr/bin/python3", "python3"})
    if (py.empty() && std::system((std::string(cand) + " -c 'import matplotlib' 2>/dev/null").c_str()) == 0) py = cand;
  if (py.empty()) WARN("matplotlib not installed: the plots are not checked (scripts/install-deps.sh)");
  if (!py.empty()) {
    std::ofstream(dir + "/all.jsonl") << all;
    const std::string cmd = py + " " + q(std::string(CRP_SOURCE_DIR) + "/scripts/plot-experiments.py") + " " +
                            q(dir + "/all.jsonl") + " -o " + q(dir + "/plots") + " >/dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    for (const char* fig : {"fig11", "fig12", "fig13", "badcase"})
      for (const char* ext : {".png", ".svg"}) {
        INFO(fig << ext);
        CHECK(std::filesystem::file_size(dir + "/plots/" + fig + ext) > 1000);
      }
  }
}

TEST_CASE("crp experiment: a sweep killed midway and rerun gives the uninterrupted rows") {
  const std::string whole = tmp("whole.jsonl"), killed = tmp("killed.jsonl");
  std::filesystem::remove(whole);
  std::filesystem::remove(killed);
  REQUIRE(run_crp(kSweep + " -o " + q(whole)).code == 0);
  const auto expected = rows_of(whole);
  REQUIRE(expected.size() == 18);

  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execl(CRP_BIN, CRP_BIN, "experiment", "fig12", "--objects", "3:5", "--seeds", "1:3", "--solvers", "greedy",
            "astar", "--time-limit", "600", "-o", killed.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once it has written two rows (polling the file, no clock).
  for (;;) {
    const std::string text = slurp(killed);
    if (std::count(text.begin(), text.end(), '\n') >= 2) break;
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) break;  // finished already: caught below
    ::usleep(1000);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  const std::size_t at_kill = rows_of(killed).size();
  CHECK(at_kill >= 2);
  REQUIRE(at_kill < expected.size());  // it was really stopped midway
  // A write cut short leaves a partial last line: the rerun must drop it.
  std::ofstream(killed, std::ios::app) << "{\"experiment\": \"fig1";
  const Run r = run_crp(kSweep + " -o " + q(killed));
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(has(r.err, "partial last line"));
  CHECK(has(r.out, std::to_string(at_kill) + " already present"));
  CHECK(stable(rows_of(killed), false) == stable(expected, false));
  // A third run on the complete file appends nothing.
  REQUIRE(run_crp(kSweep + " -o " + q(killed)).code == 0);
  CHECK(rows_of(killed).size() == expected.size());
}

TEST_CASE("crp experiment: the union of shards i/N is the unsharded sweep; merge orders and dedups") {
  const std::string whole = tmp("shard-whole.jsonl");
  std::filesystem::remove(whole);
  REQUIRE(run_crp(kSweep + " -o " + q(whole)).code == 0);
  std::string files;
  std::size_t sum = 0;
  for (int i = 0; i < 3; ++i) {
    const std::string f = tmp("shard-" + std::to_string(i) + ".jsonl");
    std::filesystem::remove(f);
    REQUIRE(run_crp(kSweep + " --shard " + std::to_string(i) + "/3 -o " + q(f)).code == 0);
    sum += rows_of(f).size();
    files += " " + q(f);
  }
  CHECK(sum == 18);
  const std::string merged = tmp("shard-merged.jsonl");
  REQUIRE(run_crp("experiment merge" + files + files + " " + q(whole) + " -o " + q(merged)).code == 0);
  CHECK(stable(rows_of(merged), true) == stable(rows_of(whole), true));
  CHECK(rows_of(merged).size() == 18);
  const std::string again = tmp("shard-merged2.jsonl");
  REQUIRE(run_crp("experiment merge " + q(whole) + " -o " + q(again)).code == 0);
  CHECK(stable(rows_of(again), false) == stable(rows_of(merged), false));  // one fixed order
}

TEST_CASE("crp experiment merge: a malformed line exits 3 naming file and line") {
  const std::string good = tmp("merge-good.jsonl"), bad = tmp("merge-bad.jsonl"), out = tmp("merge-out.jsonl");
  std::filesystem::remove(good);
  std::filesystem::remove(out);
  REQUIRE(run_crp("experiment badcase --objects 1 --solvers greedy -o " + q(good)).code == 0);
  const std::string line = slurp(good);
  std::ofstream(bad) << line << line.substr(0, line.size() / 2) << "\n" << line;
  const Run r = run_crp("experiment merge " + q(good) + " " + q(bad) + " -o " + q(out));
  CHECK(r.code == 3);
  CHECK(has(r.err, bad + ":2:"));
  CHECK(!std::filesystem::exists(out));
  std::ofstream(bad) << line << "{\"experiment\": \"fig12\"}\n";
  const Run missing = run_crp("experiment merge " + q(bad) + " -o " + q(out));
  CHECK(missing.code == 3);
  CHECK(has(missing.err, bad + ":2: missing field"));
}

TEST_CASE("crp experiment: bad options exit 2 with one message and write nothing") {
  const std::string out = tmp("bad-options.jsonl");
  std::filesystem::remove(out);
  for (const std::string& args :
       {std::string("--objects 5:1"), std::string("--seeds x"), std::string("--shard 3/3"), std::string("--shard 1"),
        std::string("--solvers nosuch"), std::string("--settings QQQ"), std::string("--time-limit 0"),
        std::string("--max-memory 12Q"), std::string("--exit-placement middle")}) {
    const Run r = run_crp("experiment fig12 " + args + " -o " + q(out));
    INFO(args << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(has(r.err, "usage error"));
    CHECK(!std::filesystem::exists(out));
  }
  CHECK(run_crp("experiment fig14 -o " + q(out)).code == 2);
}
