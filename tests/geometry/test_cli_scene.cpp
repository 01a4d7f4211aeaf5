// `crp scene gen|info|solve|render|import` end to end through the binary
// (CRP_BIN): exit codes (3 for a bad scene, 2 for bad usage) and outputs.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
int run(const std::string& args) {
  std::string cmd = std::string(CRP_BIN) + " " + args + " >/dev/null 2>&1";
  int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
std::string tmp(const std::string& name) { return std::string(CRP_TEST_TMP) + "/geometry-" + name; }
nlohmann::json load(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("crp scene gen, solve and render", "[cli]") {
  const std::string scene = tmp("srn6.json"), plan = tmp("srn6.plan.json"), png = tmp("srn6.png");
  std::filesystem::remove(png);
  REQUIRE(run("scene gen --setting SRN --objects 6 --exits 2 --size 700 --seed 4 -o " + scene) == 0);
  REQUIRE(run("scene info " + scene) == 0);
  REQUIRE(run("scene solve " + scene + " --solver astar -o " + plan) == 0);
  auto p = load(plan);
  CHECK(p["format"] == "crp-plan");
  CHECK(p["status"] == "optimal");
  CHECK(p["instance_format"] == "crp-scene");
  REQUIRE(p["steps"].size() == 6);
  double sum = 0;
  for (const auto& st : p["steps"]) {
    CHECK(st.contains("base"));
    CHECK(st["grasp"]["contacts"].size() == 2);
    CHECK(st["path_in"].size() >= 2);
    CHECK(st["path_out"].size() >= 2);
    sum += st["cost"].get<double>();
  }
  CHECK(sum == Approx(p["cost"].get<double>()));
  // The run's time counts from the command's start, so the oracle's build
  // is part of it (docs/solvers.md, "Limits and what they return").
  CHECK(p["time_s"].get<double>() >= p["oracle"]["build_s"].get<double>());
  REQUIRE(run("scene render " + scene + " " + plan + " -o " + png) == 0);
  CHECK(std::filesystem::file_size(png) > 1000);
  CHECK_FALSE(p.contains("execution_time_s"));
  // With a timing model the plan also estimates execution time.
  auto sj = load(scene);
  sj["timing"] = {{"speed", 250}, {"grasp_s", 6}, {"release_s", 4}};
  const std::string timed = tmp("srn6-timed.json"), tplan = tmp("srn6-timed.plan.json");
  {
    std::ofstream out(timed);
    out << sj.dump();
  }
  REQUIRE(run("scene solve " + timed + " --solver greedy -o " + tplan) == 0);
  auto q = load(tplan);
  CHECK(q["execution_time_s"].get<double>() == Approx(q["cost"].get<double>() / 250 + 6 * 10));
}

TEST_CASE("crp scene rejects bad scenes with exit code 3 and bad usage with 2", "[cli]") {
  const std::string bad = tmp("bad.json");
  {
    std::ofstream out(bad);
    out << R"({"format":"crp-scene","version":1,"workspace":[[0,0],[10,10],[10,0],[0,10]],
      "exits":[],"start":"S","robot":{"radius":1},"gripper":{"max_opening":1,"finger":{"width":1,"depth":1},"reach":1},
      "objects":[]})";
  }
  CHECK(run("scene info " + bad) == 3);
  CHECK(run("scene solve " + bad) == 3);
  CHECK(run("scene info " + tmp("does-not-exist.json")) == 3);
  CHECK(run("scene gen --setting QQQ -o " + tmp("x.json")) == 2);
  CHECK_FALSE(std::filesystem::exists(tmp("x.json")));
  CHECK(run("scene solve " + bad + " --solver nosuch") == 2);
}

TEST_CASE("crp render (top-level alias) draws a shipped scene and its plan; crp scene bench runs", "[cli]") {
  const std::string scene = std::string(CRP_SOURCE_DIR) + "/instances/data/scene-example.json";
  const std::string plan = tmp("example.plan.json"), png = tmp("example.png"), svg = tmp("example.svg");
  std::filesystem::remove(png);
  std::filesystem::remove(svg);
  REQUIRE(run("solve " + scene + " --solver astar -o " + plan) == 0);
  REQUIRE(run("render " + scene + " " + plan + " -o " + png) == 0);
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  CHECK(std::string(sig + 1, 3) == "PNG");
  REQUIRE(run("render " + scene + " -o " + svg) == 0);
  CHECK(std::filesystem::file_size(svg) > 500);
  CHECK(run("render " + scene + " " + scene + " -o " + png) == 3);  // a scene is not a plan
  CHECK(run("render " + scene) == 2);                                // no output given
  const std::string info = tmp("example-info.txt");
  REQUIRE(std::system((std::string(CRP_BIN) + " scene info " + scene + " --groups > " + info + " 2>&1").c_str()) == 0);
  std::ifstream inf(info);
  const std::string info_text((std::istreambuf_iterator<char>(inf)), std::istreambuf_iterator<char>());
  CHECK(info_text.find("independent groups: ") != std::string::npos);
  const std::string md = tmp("bench.md");
  std::filesystem::remove(md);
  REQUIRE(run("scene bench --settings SRN CRN --sizes 5 --seeds 1 --probes 2 --time-limit 30 -o " + md) == 0);
  std::ifstream b(md);
  std::string text((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  CHECK(text.find("| SRN | 5 | 1/1 |") != std::string::npos);
  CHECK(text.find("| CRN | 5 | 1/1 |") != std::string::npos);
  CHECK(run("scene bench --exact greedy --sizes 5 --seeds 1") == 2);  // greedy is not exact
  std::filesystem::remove(md);
  CHECK(run("scene bench --settings SRN XYZ --sizes 5 --seeds 1 -o " + md) == 2);  // rejected before any run
  CHECK_FALSE(std::filesystem::exists(md));
}

TEST_CASE("voronoi plans of a 3-exit SRN scene pass the replay checker; abstract instances are refused", "[cli]") {
  const std::string scene = tmp("srn10-3exits.json"), plan = tmp("srn10-3exits.voronoi.json");
  REQUIRE(run("scene gen --setting SRN --objects 10 --exits 3 --seed 5 -o " + scene) == 0);
  for (const char* inner : {"greedy", "astar"}) {
    INFO(inner);
    std::filesystem::remove(plan);
    REQUIRE(run("solve " + scene + " --solver voronoi:inner=" + inner + " -o " + plan) == 0);
    const auto p = load(plan);
    CHECK(p["status"] == "feasible");
    CHECK(p["deferred"].get<int>() >= 0);
    CHECK(p["params"]["inner"] == inner);
    CHECK(run("check " + scene + " " + plan) == 0);
  }
  const std::string out = tmp("abstract.voronoi.json");
  std::filesystem::remove(out);
  CHECK(run("solve " + std::string(CRP_SOURCE_DIR) + "/instances/data/fig-example.json --solver voronoi -o " + out) ==
        2);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("scene readers: a number out of range, deep nesting and a directory are input errors (exit 3)", "[cli]") {
  std::ifstream in(std::string(CRP_SOURCE_DIR) + "/instances/data/scene-srn15-2exits.json");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string big = tmp("radius-1e309.json"), deep = tmp("deep-meta.json");
  std::string b = text;
  const auto at = b.find("\"radius\": 30");
  REQUIRE(at != std::string::npos);
  b.replace(at, 12, "\"radius\": 1e309");
  std::ofstream(big) << b;
  std::string d = text.substr(0, text.rfind('}')) + ", \"meta\": " + std::string(300000, '[') +
                  std::string(300000, ']') + "}";
  std::ofstream(deep) << d;
  for (const std::string& f : {big, deep, std::string(CRP_TEST_TMP)}) {
    INFO(f);
    CHECK(run("scene info " + f) == 3);
    CHECK(run("render " + f + " -o " + tmp("never.png")) == 3);
    CHECK(run("solve " + f + " --solver greedy -o " + tmp("never.json")) == 3);
  }
  CHECK_FALSE(std::filesystem::exists(tmp("never.png")));
  CHECK_FALSE(std::filesystem::exists(tmp("never.json")));
}

TEST_CASE("scene import: a directory, a FIFO and a device are input errors (exit 3), no output", "[cli]") {
  const std::string fifo = tmp("import-fifo-" + std::to_string(::getpid()));
  std::remove(fifo.c_str());
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);  // never opened by the reader: stat comes first
  const std::string out = tmp("import-never.json");
  std::filesystem::remove(out);
  for (const std::string& f : {std::string(CRP_TEST_TMP), fifo, std::string("/dev/null")}) {
    INFO(f);
    CHECK(run("scene import " + f + " -o " + out) == 3);
  }
  CHECK_FALSE(std::filesystem::exists(out));
  std::remove(fifo.c_str());
}
