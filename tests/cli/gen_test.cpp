// Tests of `crp gen abstract` (docs/formats.md#generator; cli/cmd_gen.cpp)
// run as a process (CRP_BIN): the output is a function of the flags and the
// seed (same seed, same bytes), the hard preset and explicit overrides reach
// meta.generator, the instance is one `crp solve` accepts, and every bad
// value exits 2 with one line naming the flag and leaves no output file.
#include <crp/error.hpp>

#include "process.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using nlohmann::json;

namespace {

using crp::test::has;
using crp::test::Run;
using crp::test::slurp;

std::string tmp(const std::string& name) { return std::string(CRP_TEST_TMP) + "/gen_test_" + name; }
std::string q(const std::string& path) { return crp::test::quoted(path); }
Run run_crp(const std::string& args) { return crp::test::run_crp(args, "gen_test"); }

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST_CASE("crp gen abstract: same seed same bytes, another seed another instance") {
  const std::string a = tmp("a.json"), b = tmp("b.json"), c = tmp("c.json");
  REQUIRE(run_crp("gen abstract --objects 30 --exits 2 --seed 5 -o " + q(a)).code == crp::kExitOk);
  REQUIRE(run_crp("gen abstract --objects 30 --exits 2 --seed 5 -o " + q(b)).code == crp::kExitOk);
  Run c_run = run_crp("gen abstract --objects 30 --exits 2 --seed 6 -o " + q(c));
  REQUIRE(c_run.code == crp::kExitOk);
  CHECK(c_run.err == "crp gen abstract: preset=default objects=30 exits=2 seed=6\n");
  CHECK(slurp(a) == slurp(b));
  CHECK(slurp(a) != slurp(c));
  Run to_stdout = run_crp("gen abstract --objects 30 --exits 2 --seed 5");  // default -o -
  REQUIRE(to_stdout.code == crp::kExitOk);
  CHECK(to_stdout.out == slurp(a));
  const json doc = json::parse(slurp(a));
  CHECK(doc["format"] == "crp-abstract");
  CHECK(doc["objects"].size() == 30);
  CHECK(doc["meta"]["generator"]["seed"] == 5);
  CHECK(doc["meta"]["generator"]["preset"] == "default");
  // A plan exists (no --cycles) and the toolkit reads the file.
  Run solved = run_crp("solve " + q(a) + " --solver greedy -o " + q(tmp("a.plan.json")));
  CHECK(solved.code == crp::kExitOk);
}

TEST_CASE("crp gen abstract: the hard preset, and explicit flags override it") {
  const std::string h = tmp("hard.json");
  REQUIRE(run_crp("gen abstract --preset hard --objects 40 --seed 2 -o " + q(h)).code == crp::kExitOk);
  json doc = json::parse(slurp(h));
  CHECK(doc["exits"].size() == 3);
  CHECK(doc["meta"]["generator"]["preset"] == "hard");
  CHECK(doc["meta"]["generator"]["same_exit_prob"] == 0.0);
  CHECK(doc["meta"]["generator"]["exits"] == 3);
  int changed = 0;
  for (const auto& o : doc["objects"])
    for (const auto& opt : o["options"]) changed += opt["enter"] != opt["leave"];
  CHECK(changed > 0);

  const std::string o = tmp("override.json");
  Run r = run_crp("gen abstract --preset hard --objects 40 --exits 5 --same-exit-prob 1 --cost 2,3 --seed 2 -o " + q(o));
  REQUIRE(r.code == crp::kExitOk);
  CHECK(has(r.err, "preset=hard objects=40 exits=5 seed=2"));
  doc = json::parse(slurp(o));
  CHECK(doc["exits"].size() == 5);
  CHECK(doc["meta"]["generator"]["preset"] == "hard");
  CHECK(doc["meta"]["generator"]["same_exit_prob"] == 1.0);
  CHECK(doc["meta"]["generator"]["window"] == 8);  // not overridden: the preset's
  for (const auto& obj : doc["objects"])
    for (const auto& opt : obj["options"]) {
      CHECK(opt["enter"] == opt["leave"]);
      CHECK(opt["cost"].get<double>() >= 2.0);
      CHECK(opt["cost"].get<double>() <= 3.0);
    }
}

TEST_CASE("crp gen abstract: bad values exit 2 with one line naming the flag and write nothing") {
  const std::string out = tmp("bad.json");
  const std::pair<const char*, const char*> cases[] = {
      {"--objects 100001", "--objects 100001"},
      {"--objects -1", "--objects -1"},
      {"--exits 0", "--exits 0"},
      {"--exits 65", "--exits 65"},
      {"--min-options 0", "--min-options 0"},
      {"--max-options 17", "--max-options 17"},
      {"--min-options 3 --max-options 2", "--min-options 3 exceeds --max-options 2"},
      {"--req-prob 1.5", "--req-prob 1.5"},
      {"--same-exit-prob -0.1", "--same-exit-prob -0.1"},
      {"--window -1", "--window -1"},
      {"--max-requires -2", "--max-requires -2"},
      {"--cost 5,1", "--cost LO 5 exceeds --cost HI 1"},
      {"--cost 1", "--cost '1'"},
      {"--cost-lo -1", "--cost-lo -1"},
      {"--cost-hi inf", "--cost-hi inf"},
      {"--travel-lo 7", "--travel-lo 7 exceeds --travel-hi 6"},
      {"--preset harder", "--preset: unknown preset 'harder' (valid: default, hard)"},
      {"--cost 1,2 --cost-lo 1", "--cost"},
  };
  for (const auto& [args, named] : cases) {
    INFO(args);
    std::filesystem::remove(out);
    Run r = run_crp(std::string("gen abstract ") + args + " -o " + q(out));
    CHECK(r.code == crp::kExitUsage);
    CHECK(lines(r.err) == 1);
    CHECK(has(r.err, "crp: usage error: "));
    CHECK(has(r.err, named));
    CHECK(r.out.empty());
    CHECK_FALSE(std::filesystem::exists(out));
  }
  CHECK(run_crp("gen").code == crp::kExitUsage);  // the family without its verb
}
