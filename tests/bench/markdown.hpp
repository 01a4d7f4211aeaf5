// The rows of a markdown table in a harness's output (crp bench, crp bench
// lmcut; docs/performance.md): shared by the bench tests that read them.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace crp::test {

inline std::vector<std::string> table_lines(const std::string& md) {
  std::vector<std::string> out;
  std::istringstream is(md);
  std::string line;
  while (std::getline(is, line))
    if (!line.empty() && line[0] == '|') out.push_back(line);
  return out;
}

}  // namespace crp::test
