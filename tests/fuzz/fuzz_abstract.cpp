// libFuzzer target: the crp-abstract reader (docs/formats.md) and its writer.
// Contract: any byte string either parses, or throws crp::InputError; a parsed
// instance writes back to JSON that parses to the same document. Anything
// else (another exception, a crash, a sanitizer report) is a finding.
#include <crp/model.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  crp::Instance inst;
  try {
    inst = crp::parse_instance_text(text, "fuzz");
  } catch (const crp::InputError&) {
    return 0;
  }
  const nlohmann::json doc = crp::instance_to_json(inst);
  const crp::Instance again = crp::parse_instance(doc, "round-trip");
  if (crp::instance_to_json(again) != doc) std::abort();
  return 0;
}
