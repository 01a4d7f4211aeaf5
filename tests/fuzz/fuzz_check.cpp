// libFuzzer target: the independent plan checker (verify/check; docs/formats.md
// "Checker"). The input is an instance and a plan separated by a NUL byte (no
// NUL: the input is a plan for the shipped two-object example). Contract:
// check_plan_text never throws; it answers readable/valid with a message.
#include <crp/check.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace {
const char* kInstance = R"({"format": "crp-abstract", "version": 1, "exits": ["M", "L"], "start": "M",
  "exit_travel": [[0, 3], [3, 0]],
  "objects": [{"name": "a", "options": [{"enter": "M", "leave": "M", "cost": 2, "requires": []}]},
              {"name": "b", "options": [{"enter": "M", "leave": "M", "cost": 9, "requires": []},
                                        {"enter": "L", "leave": "M", "cost": 1.5, "requires": ["a"]}]}]})";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string instance = nul == std::string::npos ? std::string(kInstance) : all.substr(0, nul);
  const std::string plan = nul == std::string::npos ? all : all.substr(nul + 1);
  const crp::check::Verdict v = crp::check::check_plan_text(instance, plan);
  if (!v.readable && v.valid) __builtin_trap();
  return 0;
}
