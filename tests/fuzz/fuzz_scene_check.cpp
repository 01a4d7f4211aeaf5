// libFuzzer target: plan replay by the independent scene checker
// (verify/scene_check; docs/replay-checker.md), without RRT* re-planning.
// The input is a scene and a plan separated by a NUL byte (no NUL: a plan for
// a one-object room). Contract: check() never throws and never crashes.
#include <crp/scene_check.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace {
const char* kScene = R"({"format": "crp-scene", "version": 1,
  "workspace": [[0, 0], [600, 0], [600, 400], [0, 400]],
  "exits": [{"name": "E", "from": [250, 0], "to": [350, 0]}],
  "objects": [{"name": "box", "rectangle": {"center": [300, 250], "size": [120, 30], "angle": 0}}]})";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string scene = nul == std::string::npos ? std::string(kScene) : all.substr(0, nul);
  const std::string plan = nul == std::string::npos ? all : all.substr(nul + 1);
  crp::scene_check::Options opt;
  opt.replan = false;
  (void)crp::scene_check::check(scene, plan, opt);
  return 0;
}
