// libFuzzer target: the MPSAT reader (docs/mpsat.md), the embedding and the
// writer. Contract: a byte string parses or throws crp::InputError; a parsed
// formula embeds, and its DIMACS text parses back to the same clauses/order.
#include <crp/mpsat.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  crp::mpsat::Formula f;
  try {
    f = crp::mpsat::parse(text, "fuzz");
  } catch (const crp::InputError&) {
    return 0;
  }
  (void)crp::mpsat::embed(f);
  const crp::mpsat::Formula g = crp::mpsat::parse(crp::mpsat::to_dimacs(f), "round-trip");
  if (g.num_vars != f.num_vars || g.clauses != f.clauses) std::abort();
  return 0;
}
