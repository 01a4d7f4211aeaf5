// Tests of the command line's conventions (README "Exit codes",
// docs/formats.md "Outputs are atomic"; cli/output.hpp, cli/main.cpp):
// `--version`, an unknown command named in one line, `-` for stdout, atomic
// replacement of an existing file, unwritable paths and write errors (full
// device) giving kExitInput with no file left behind, the ordered command
// table of `--help`, symbolic links followed to their targets (the link kept),
// devices and FIFOs written in place, and a full stdout failing every
// command that prints. The binary runs as a process (CRP_BIN).
#include <crp/error.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Run {
  int code = -1;
  std::string out, err;
};

std::string tmp(const std::string& name) { return std::string(CRP_TEST_TMP) + "/conv_test_" + name; }
// A directory of one test case's own (so no other case's files are seen).
std::string own_dir(const std::string& name) {
  const std::string d = tmp("dir_" + name);
  fs::create_directories(d);
  return d;
}
std::string data(const std::string& name) { return std::string(CRP_SOURCE_DIR) + "/instances/data/" + name; }
std::string q(const std::string& path) { return "'" + path + "'"; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// `crp ARGS`, stdout and stderr captured (files named by process id: ctest
// runs the cases in parallel). `stdout_to` replaces the stdout capture.
Run run_crp(const std::string& args, const std::string& stdout_to = "") {
  const std::string id = std::to_string(::getpid());
  const std::string o = tmp("stdout-" + id + ".txt"), e = tmp("stderr-" + id + ".txt");
  const std::string cmd = q(CRP_BIN) + " " + args + " >" + q(stdout_to.empty() ? o : stdout_to) + " 2>" + q(e);
  const int st = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = stdout_to.empty() ? slurp(o) : "";
  r.err = slurp(e);
  return r;
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Temporary files the output helper left in `dir` (there must be none).
int leftovers(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += has(e.path().filename().string(), ".tmp-crp-");
  return n;
}

}  // namespace

TEST_CASE("crp --version prints the project version and exits 0") {
  Run r = run_crp("--version");
  CHECK(r.code == crp::kExitOk);
  CHECK(r.out == "crp 0.3.0\n");
  CHECK(r.err.empty());
}

TEST_CASE("an unknown command is named in one line and exits 2") {
  Run r = run_crp("bogus");
  CHECK(r.code == crp::kExitUsage);
  CHECK(r.err == "crp: usage error: unknown command 'bogus' (see crp --help)\n");
  CHECK(r.out.empty());
  r = run_crp("scene bogus --seed 3");
  CHECK(r.code == crp::kExitUsage);
  CHECK(r.err == "crp: usage error: unknown command 'scene bogus' (see crp scene --help)\n");
  r = run_crp("mpsat");  // a family without its verb: CLI11's own message, still usage
  CHECK(r.code == crp::kExitUsage);
}

TEST_CASE("crp --help lists the commands in the table's order") {
  Run r = run_crp("--help");
  REQUIRE(r.code == crp::kExitOk);
  std::size_t last = 0;
  for (const char* cmd : {"  solve ", "  check ", "  solvers ", "  export ", "  gen ", "  scene ", "  render ",
                          "  mpsat ", "  reduce ", "  verify ", "  bench "}) {
    INFO(cmd);
    const std::size_t at = r.out.find(cmd);
    REQUIRE(at != std::string::npos);
    CHECK(at > last);
    last = at;
  }
}

TEST_CASE("crp solve -o - writes the plan to stdout as -o FILE writes it") {
  const std::string file = tmp("dash_plan.json");
  Run f = run_crp("solve " + q(data("fig-example.json")) + " --solver dp -o " + q(file));
  REQUIRE(f.code == crp::kExitOk);
  Run r = run_crp("solve " + q(data("fig-example.json")) + " --solver dp -o -");
  REQUIRE(r.code == crp::kExitOk);
  auto a = nlohmann::json::parse(r.out), b = nlohmann::json::parse(slurp(file));
  a.erase("time_s");  // the only field that differs between two runs
  b.erase("time_s");
  CHECK(a == b);
  CHECK(a["cost"] == 8.5);
  CHECK_FALSE(fs::exists("-"));
}

TEST_CASE("an unwritable output path exits 3 and leaves no file") {
  const std::string dir = own_dir("unwritable");
  const std::string blocker = dir + "/not_a_dir";
  write(blocker, "a regular file");
  for (const std::string& out : {tmp("no-such-dir/plan.json"), blocker + "/plan.json"}) {
    INFO(out);
    Run r = run_crp("solve " + q(data("fig-example.json")) + " -o " + q(out));
    CHECK(r.code == crp::kExitInput);
    CHECK(has(r.err, "crp: input error: " + out + ": cannot write output file ("));
    CHECK(r.out.empty());
    CHECK_FALSE(fs::exists(out));
  }
  CHECK(slurp(blocker) == "a regular file");
  // A directory option over a regular file: an input error too, not an internal one.
  Run e = run_crp("mpsat enum --max-vars 1 --max-clauses 1 -o " + q(blocker + "/sub"));
  CHECK(e.code == crp::kExitInput);
  CHECK(has(e.err, "cannot create directory"));
  // Both PDDL files or neither.
  const std::string dom = dir + "/atomic_domain.pddl";
  fs::remove(dom);
  Run r = run_crp("export pddl " + q(data("fig-example.json")) + " " + q(dom) + " " + q(blocker + "/p.pddl"));
  CHECK(r.code == crp::kExitInput);
  CHECK_FALSE(fs::exists(dom));
  CHECK(leftovers(dir) == 0);
}

TEST_CASE("an existing file is replaced by a rename and kept when the run fails") {
  const std::string dir = own_dir("replace");
  const std::string out = dir + "/plan.json";
  write(out, "OLD");
  struct stat before {};
  REQUIRE(::stat(out.c_str(), &before) == 0);
  const std::string bad = dir + "/bad.json";
  write(bad, "{\"format\": \"crp-abstract\"");
  Run r = run_crp("solve " + q(bad) + " -o " + q(out));
  CHECK(r.code == crp::kExitInput);
  CHECK(slurp(out) == "OLD");
  r = run_crp("solve " + q(data("fig-example.json")) + " --solver dp -o " + q(out));
  REQUIRE(r.code == crp::kExitOk);
  CHECK(nlohmann::json::parse(slurp(out))["cost"] == 8.5);
  struct stat after {};
  REQUIRE(::stat(out.c_str(), &after) == 0);
  CHECK(after.st_ino != before.st_ino);  // a new file renamed into place, not rewritten
  CHECK(leftovers(dir) == 0);
  // Drawings (the renderer writes a temporary path) are replaced the same way.
  const std::string svg = dir + "/emb.svg";
  write(svg, "OLD");
  r = run_crp("mpsat render " + q(data("fig4.cnf")) + " -o " + q(svg));
  REQUIRE(r.code == crp::kExitOk);
  CHECK(has(slurp(svg), "<svg"));
  CHECK(leftovers(dir) == 0);
}

TEST_CASE("a write error (full device) exits 3 on a file option and on stdout") {
  if (!fs::exists("/dev/full")) {
    WARN("no /dev/full: skipped");
    return;
  }
  Run r = run_crp("solve " + q(data("fig-example.json")) + " -o /dev/full");
  CHECK(r.code == crp::kExitInput);
  CHECK(has(r.err, "crp: input error: /dev/full: cannot write output file ("));
  r = run_crp("solve " + q(data("fig-example.json")) + " -o -", "/dev/full");
  CHECK(r.code == crp::kExitInput);
  CHECK(has(r.err, "<stdout>: cannot write output"));
  r = run_crp("solvers", "/dev/full");  // plain printing is checked at exit too
  CHECK(r.code == crp::kExitInput);
  CHECK(has(r.err, "<stdout>"));
}

TEST_CASE("the exit codes are the documented numbers") {
  CHECK(crp::kExitOk == 0);
  CHECK(crp::kExitInvalid == 1);
  CHECK(crp::kExitUsage == 2);
  CHECK(crp::kExitInput == 3);
  CHECK(crp::kExitInternal == 4);
  CHECK(crp::kExitSat == 10);
  CHECK(crp::kExitUnsat == 20);
  // 10 and 20 from the binary (SAT-competition convention of crp mpsat solve).
  CHECK(run_crp("mpsat solve " + q(data("fig4.cnf"))).code == crp::kExitSat);
  CHECK(run_crp("mpsat solve " + q(data("unsat_units.cnf"))).code == crp::kExitUnsat);
}

TEST_CASE("an output through a symbolic link replaces the target in its own directory and keeps the link") {
  const std::string dir = own_dir("symlink"), elsewhere = own_dir("symlink_target");
  const std::string target = elsewhere + "/real.json", link = dir + "/link.json";
  write(target, "OLD");
  ::chmod(target.c_str(), 0640);
  fs::remove(link);
  fs::create_symlink(target, link);
  Run r = run_crp("solve " + q(data("fig-example.json")) + " --solver dp -o " + q(link));
  REQUIRE(r.code == crp::kExitOk);
  CHECK(fs::is_symlink(fs::symlink_status(link)));  // still a link ...
  CHECK(fs::read_symlink(link) == target);          // ... to the same file
  CHECK(nlohmann::json::parse(slurp(target))["cost"] == 8.5);
  struct stat st {};
  REQUIRE(::stat(target.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0640);  // the replaced file keeps its permissions
  CHECK(leftovers(dir) == 0);
  CHECK(leftovers(elsewhere) == 0);
  // A relative, dangling link: the file it names is created next to the link.
  const std::string rel = dir + "/rel.json";
  fs::remove(rel);
  fs::remove(dir + "/new.json");
  fs::create_symlink("new.json", rel);
  r = run_crp("gen abstract --objects 3 -o " + q(rel));
  REQUIRE(r.code == crp::kExitOk);
  CHECK(fs::is_symlink(fs::symlink_status(rel)));
  CHECK(nlohmann::json::parse(slurp(dir + "/new.json"))["format"] == "crp-abstract");
  // A failed run leaves the target as it was.
  write(target, "OLD");
  const std::string bad = dir + "/bad.json";
  write(bad, "{");
  r = run_crp("solve " + q(bad) + " -o " + q(link));
  CHECK(r.code == crp::kExitInput);
  CHECK(slurp(target) == "OLD");
  CHECK(fs::is_symlink(fs::symlink_status(link)));
}

TEST_CASE("an output to /dev/null or a FIFO is written in place: exit 0, the device stays a device") {
  Run r = run_crp("solve " + q(data("fig-example.json")) + " -o /dev/null");
  CHECK(r.code == crp::kExitOk);
  r = run_crp("export pddl " + q(data("fig-example.json")) + " /dev/null /dev/null");
  CHECK(r.code == crp::kExitOk);
  struct stat st {};
  REQUIRE(::stat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));

  const std::string dir = own_dir("fifo");
  const std::string fifo = dir + "/plan.fifo", got = dir + "/got.json";
  fs::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // A reader in the background (cat), the writer in the foreground.
  const std::string cmd = "cat " + q(fifo) + " > " + q(got) + " & " + q(CRP_BIN) + " solve " +
                          q(data("fig-example.json")) + " --solver dp -o " + q(fifo) + "; rc=$?; wait; exit $rc";
  const int status = std::system(cmd.c_str());  // run by sh
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(nlohmann::json::parse(slurp(got))["cost"] == 8.5);
  REQUIRE(::lstat(fifo.c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
  CHECK(leftovers(dir) == 0);
}

TEST_CASE("every command that prints exits 3 on a full stdout (/dev/full), with one message naming it") {
  if (!fs::exists("/dev/full")) {
    WARN("no /dev/full: skipped");
    return;
  }
  const std::string dir = own_dir("full");
  const std::string plan = dir + "/plan.json", mini = dir + "/mini.txt";
  REQUIRE(run_crp("solve " + q(data("fig-example.json")) + " --solver dp -o " + q(plan)).code == crp::kExitOk);
  write(mini, "30\n1\n4\n100 100\n100 130\n245 130\n245 100\n4\n0 0\n0 1000\n1000 1000\n1000 0\n");
  const std::string cnf = q(data("fig4.cnf"));
  const std::vector<std::string> commands = {
      "solve " + q(data("fig-example.json")),
      "check " + q(data("fig-example.json")) + " " + q(plan),
      "solvers",
      "export pddl " + q(data("fig-example.json")) + " " + q(dir + "/d.pddl") + " " + q(dir + "/p.pddl"),
      "gen abstract --objects 3",
      "mpsat check " + cnf,
      "mpsat solve " + cnf,  // satisfiable: 10 with a working stdout, never with a failed one
      "mpsat solve " + q(data("unsat_units.cnf")),
      "mpsat gen --vars 3 --clauses 3 --seed 1",
      "mpsat enum --max-vars 1 --max-clauses 1",
      "reduce " + cnf + " --abstract -",
      "reduce " + cnf + " --abstract " + q(dir + "/r.json"),  // its summary goes to stdout
      "verify reduction --random 1 --vars-max 2 --clauses-max 2 --no-progress --counterexample-dir " + q(dir + "/cex"),
      "bench --sizes 4 --seeds 1 --time-limit 5",
      "scene gen --setting SRN --objects 3 --exits 1 --seed 1",
      "scene import " + q(mini),
      "scene info " + q(data("scene-example.json")),
      "scene solve " + q(data("scene-example.json")) + " --solver greedy",
      "scene bench --settings SRN --sizes 3 --seeds 1 --exits 1 --probes 1",
  };
  for (const std::string& cmd : commands) {
    INFO(cmd);
    Run ok = run_crp(cmd);
    CHECK_FALSE(ok.out.empty());  // it does print
    Run r = run_crp(cmd, "/dev/full");
    CHECK(r.code == crp::kExitInput);
    // The failure is the run's last word on stderr, one line.
    const std::size_t last = r.err.rfind('\n', r.err.size() >= 2 ? r.err.size() - 2 : 0);
    const std::string tail = r.err.substr(last == std::string::npos ? 0 : last + 1);
    CHECK(tail == "crp: input error: <stdout>: cannot write output (write error)\n");
  }
}
