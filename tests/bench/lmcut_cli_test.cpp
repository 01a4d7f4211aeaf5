// Tests of `crp bench lmcut FILE...` (cli/cmd_bench.cpp over
// crp::bench::run_lmcut; docs/performance.md, "The root bound against
// LM-cut") run as a process (CRP_BIN): one markdown row per file in the
// given order and a summary line on stdout, a progress line per file on
// stderr, and the usual exit codes for bad input (docs/formats.md#exit-codes).
#include <crp/error.hpp>

#include "../cli/process.hpp"

#include "markdown.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace {

using crp::test::has;
using crp::test::Run;

std::string data(const std::string& name) { return std::string(CRP_SOURCE_DIR) + "/instances/data/" + name; }
std::string q(const std::string& path) { return crp::test::quoted(path); }
Run run_crp(const std::string& args) { return crp::test::run_crp(args, "lmcut_cli_test"); }

using crp::test::table_lines;

}  // namespace

TEST_CASE("crp bench lmcut prints one row per instance and the summary") {
  const Run r = run_crp("bench lmcut " + q(data("fig-example.json")) + " " + q(data("three-exits.json")) +
                        " --time-limit 10");
  INFO(r.err);
  REQUIRE(r.code == crp::kExitOk);
  const auto rows = table_lines(r.out);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0] == "| instance | objects | LM-cut h(init) | astar h(root) | h(root) / LM-cut | "
                   "astar lb, --max-states 2 | optimum (astar) |");
  CHECK(has(rows[2], "| fig-example | 2 | 8.50 | "));
  CHECK(has(rows[2], " | 8.50 |"));
  CHECK(has(rows[3], "| three-exits | 5 | "));
  CHECK(has(rows[3], " | 18.50 |"));
  CHECK(has(r.out, "h(root) >= LM-cut on "));
  CHECK(has(r.out, " of 2 instances; worst h(root) / LM-cut "));
  CHECK(has(r.err, "fig-example objects=2 lmcut=8.5 "));
  CHECK(has(r.err, "three-exits objects=5 "));
}

TEST_CASE("crp bench lmcut: a missing file is an input error, no file or a bad limit a usage error") {
  CHECK(run_crp("bench lmcut " + q(data("no-such-file.json"))).code == crp::kExitInput);
  CHECK(run_crp("bench lmcut").code == crp::kExitUsage);
  CHECK(run_crp("bench lmcut " + q(data("fig-example.json")) + " --time-limit 0").code == crp::kExitUsage);
}
