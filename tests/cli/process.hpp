// One way for the command-line tests to run `crp` as a process (CRP_BIN)
// and read what it wrote: stdout and stderr captured in files under the
// build tree (CRP_TEST_TMP), named by a per-file tag and the process id,
// since ctest runs the cases in parallel.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace crp::test {

struct Run {
  int code = -1;  // exit code, -1 on a signal
  std::string out, err;
};

inline std::string quoted(const std::string& path) { return "'" + path + "'"; }

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `crp ARGS`; `tag` names the capture files of the calling test file.
inline Run run_crp(const std::string& args, const std::string& tag) {
  const std::string base = std::string(CRP_TEST_TMP) + "/" + tag + "_";
  const std::string id = std::to_string(::getpid());
  const std::string o = base + "stdout-" + id + ".txt", e = base + "stderr-" + id + ".txt";
  const int st = std::system((quoted(CRP_BIN) + " " + args + " >" + quoted(o) + " 2>" + quoted(e)).c_str());
  Run r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

inline bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace crp::test
