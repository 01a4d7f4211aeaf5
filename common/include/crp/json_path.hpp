// JSON-path helpers shared by the strict file readers (crp-abstract in
// sequencing/src/io.cpp, crp-scene in geometry/src/scene.cpp): every rule
// violation is reported once, as "SOURCE: PATH: what", e.g.
// "scene.json: objects[2].polygon: self-intersecting" (docs/formats.md,
// docs/scene.md). The independent checkers in verify/ keep their own.
#pragma once

#include <crp/error.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace crp::json_path {

// "base[i]"
inline std::string at(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

// "base.key", or "key" at the document root.
inline std::string dot(const std::string& base, std::string_view key) {
  return base.empty() ? std::string(key) : base + "." + std::string(key);
}

// Throws InputError "source: path: what" ("(document)" for the root path).
[[noreturn]] inline void fail(std::string_view source, const std::string& path, const std::string& what) {
  std::string msg;
  if (!source.empty()) msg += std::string(source) + ": ";
  msg += (path.empty() ? std::string("(document)") : path) + ": " + what;
  throw InputError(msg);
}

}  // namespace crp::json_path
