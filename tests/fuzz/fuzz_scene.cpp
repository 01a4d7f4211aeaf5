// libFuzzer target: the crp-scene reader and validator (docs/scene.md).
// Contract: a byte string is either not JSON (nlohmann's parse errors, which
// read_scene turns into input errors), or parses to a scene, or throws
// crp::InputError; a parsed scene writes back to JSON that parses again.
#include <crp/geometry.hpp>
#include <crp/input.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json doc;
  try {
    doc = crp::input::parse_json(text, "fuzz");
  } catch (const nlohmann::json::exception&) {
    return 0;
  } catch (const crp::InputError&) {
    return 0;
  }
  try {
    const crp::geo::Scene s = crp::geo::parse_scene(doc, "fuzz");
    (void)crp::geo::parse_scene(crp::geo::scene_to_json(s), "round-trip");
  } catch (const crp::InputError&) {
  }
  return 0;
}
