// Tests of the `crp verify reduction` campaign as a library call
// (crp::verify::run_campaign, verify/reduction/src/verify_campaign.cpp): the
// summary and report the command prints, usage errors before any check, and
// an unproved check (expansion budget) that makes the campaign fail without
// counterexample files.
#include <crp/error.hpp>
#include <crp/verify.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace {
std::string data(const std::string& name) { return std::string(CRP_SOURCE_DIR) + "/instances/data/" + name; }
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("run_campaign: the Fig. 4 formula with both exit counts passes with summary and report") {
  crp::verify::CampaignSpec spec;
  spec.files = {data("fig4.cnf")};
  spec.exits = "both";
  std::ostringstream log;
  std::vector<std::string> written;
  crp::verify::CampaignIO io;
  io.log = &log;
  io.write_file = [&](const std::string& path, const std::string&) { written.push_back(path); };
  const auto r = crp::verify::run_campaign(spec, io);
  CHECK(r.passed);
  CHECK(written.empty());
  CHECK(log.str().empty());
  CHECK(has(r.summary, "verify reduction: 1 formulas x exits both (construction normalised, seed 1): 2 pass, 0 fail, 0 unknown; 2 SAT, 0 UNSAT; "));
  CHECK(has(r.summary, "  largest sat: "));
  const auto rep = nlohmann::json::parse(r.report_json);
  CHECK(rep["format"] == "crp-verify-report");
  CHECK(rep["checks"] == 2);
  CHECK(rep["by_exits"]["2"]["pass"] == 1);
  CHECK(rep["by_exits"]["3"]["pass"] == 1);
  CHECK(rep["settings"]["files"][0] == data("fig4.cnf"));
}

TEST_CASE("run_campaign: random formulas are drawn from the seed and bad settings are usage errors") {
  crp::verify::CampaignSpec spec;
  spec.random = 4;
  spec.vars_max = 2;
  spec.clauses_max = 3;
  crp::verify::CampaignIO io;
  std::ostringstream log;
  io.log = &log;
  io.write_file = [](const std::string&, const std::string&) {};
  const auto a = crp::verify::run_campaign(spec, io);
  const auto b = crp::verify::run_campaign(spec, io);
  CHECK(a.passed);
  CHECK(has(a.summary, "verify reduction: 4 formulas x exits 3"));
  auto ra = nlohmann::json::parse(a.report_json), rb = nlohmann::json::parse(b.report_json);
  CHECK(ra["counts"] == rb["counts"]);
  CHECK(ra["largest"]["sat"]["dimacs"] == rb["largest"]["sat"]["dimacs"]);
  for (auto bad : {std::string("4"), std::string("")}) {
    auto s = spec;
    s.exits = bad;
    CHECK_THROWS_AS(crp::verify::run_campaign(s, io), crp::UsageError);
  }
  auto s = spec;
  s.construction = "raw";
  CHECK_THROWS_AS(crp::verify::run_campaign(s, io), crp::UsageError);
  s = spec;
  s.random = 0;
  CHECK_THROWS_AS(crp::verify::run_campaign(s, io), crp::UsageError);  // no formulas
  s = spec;
  s.files = {data("no-such.cnf")};
  CHECK_THROWS_AS(crp::verify::run_campaign(s, io), crp::InputError);
}

TEST_CASE("run_campaign: an exhausted expansion budget is unknown and the campaign does not pass") {
  crp::verify::CampaignSpec spec;
  spec.files = {data("fig4.cnf")};
  spec.max_expansions = 1;
  spec.allplans_max = 0;
  crp::verify::CampaignIO io;
  std::ostringstream log;
  io.log = &log;
  int writes = 0;
  io.write_file = [&](const std::string&, const std::string&) { ++writes; };
  const auto r = crp::verify::run_campaign(spec, io);
  CHECK_FALSE(r.passed);
  const auto rep = nlohmann::json::parse(r.report_json);
  CHECK(rep["counts"]["unknown"] == 1);
  CHECK(rep["unknown"].size() == 1);
  CHECK(writes == 0);
  CHECK(has(r.summary, "0 pass, 0 fail, 1 unknown"));
}
