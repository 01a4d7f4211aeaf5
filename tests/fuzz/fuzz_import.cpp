// libFuzzer target: the importer of the paper's first author's test-case text
// format (docs/scene.md#import). Contract: a scene or crp::InputError.
#include <crp/geometry.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)crp::geo::import_authors(text, crp::geo::ImportOptions{}, "fuzz");
  } catch (const crp::InputError&) {
  }
  return 0;
}
