// Reading untrusted input files safely (docs/formats.md, "Limits"): every
// reader of crp (the data layer's, geometry's and the independent checkers')
// takes its bytes and its JSON through these few guards, so that a directory,
// a FIFO, a device, a huge file or a deeply nested document is rejected as an
// InputError (exit 3) before any data is built, and no error message echoes
// more than a short prefix of a bad value. Infrastructure only: no file
// format's meaning lives here.
#pragma once

#include <crp/error.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <sys/stat.h>

namespace crp::input {

inline constexpr std::size_t kMaxFileBytes = std::size_t{256} << 20;  // 256 MiB per input file
inline constexpr int kMaxJsonDepth = 256;                             // nesting of arrays and objects
inline constexpr std::size_t kQuoteChars = 60;                        // longest echo of a bad value

// At most kQuoteChars characters of `s`, with "..." and the full length when cut.
inline std::string quote(std::string_view s) {
  if (s.size() <= kQuoteChars) return std::string(s);
  return std::string(s.substr(0, kQuoteChars)) + "... (" + std::to_string(s.size()) + " characters)";
}

// A JSON value for an error message, cut to a short prefix. Dumping never
// fails (invalid UTF-8 is replaced) and never recurses deeper than a
// document that passed parse_json's depth limit.
inline std::string quote_value(const nlohmann::json& v) {
  return quote(std::string_view(v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
}

// A JSON library message (parse_error, out_of_range) cut for an error
// message: nlohmann quotes the whole token it was reading ("last read:
// '...'", "number overflow parsing '...'"), which can be a megabyte-long
// string or run of digits; that token is cut to kQuoteChars like any value.
inline std::string short_what(std::string_view what) {
  for (std::string_view marker : {std::string_view("last read: '"), std::string_view("parsing '")}) {
    const std::size_t at = what.find(marker);
    if (at == std::string_view::npos) continue;
    const std::size_t from = at + marker.size();
    const std::size_t to = what.rfind('\'');
    if (to == std::string_view::npos || to < from) break;
    return std::string(what.substr(0, from)) + quote(what.substr(from, to - from)) + std::string(what.substr(to));
  }
  if (what.size() <= 4 * kQuoteChars) return std::string(what);
  return std::string(what.substr(0, 4 * kQuoteChars)) + "... (" + std::to_string(what.size()) + " characters)";
}

// The whole content of a regular file. Throws InputError "PATH: why" when the
// path does not exist, is not a regular file (a directory, FIFO, socket or
// device), is larger than max_bytes, or cannot be read.
inline std::string read_file(const std::string& path, std::size_t max_bytes = kMaxFileBytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot open file");
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": not a regular file (a FIFO, socket or device)");
  if (static_cast<std::size_t>(st.st_size) > max_bytes)
    throw InputError(path + ": file too large (" + std::to_string(st.st_size) + " bytes; the limit is " +
                     std::to_string(max_bytes) + ")");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot open file");
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = text.empty() ? 0 : std::fread(text.data(), 1, text.size(), f);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw InputError(path + ": read error");
  text.resize(got);
  return text;
}

// Index of the first byte of `s` that does not belong to a well-formed UTF-8
// sequence (overlong forms, surrogates and code points above U+10FFFF count
// as ill-formed), or npos when all of `s` is valid UTF-8.
inline std::size_t first_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) { ++i; continue; }
    int len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c >= 0xE0 && c <= 0xEF) { len = 3; if (c == 0xE0) lo = 0xA0; if (c == 0xED) hi = 0x9F; }
    else if (c >= 0xF0 && c <= 0xF4) { len = 4; if (c == 0xF0) lo = 0x90; if (c == 0xF4) hi = 0x8F; }
    else return i;
    if (i + len > s.size()) return i;
    for (int k = 1; k < len; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (d < lo || d > hi) : (d < 0x80 || d > 0xBF)) return i;
    }
    i += len;
  }
  return std::string_view::npos;
}

// Thrown from the parser callback; turned into InputError by parse_json.
struct TooDeep {
  int depth;
};

// Parses JSON text, rejecting nesting deeper than max_depth while parsing
// (before the document is built). Syntax errors stay nlohmann::json's
// parse_error / out_of_range for the caller to locate; depth gives InputError
// "SOURCE: (document): nesting deeper than N levels".
inline nlohmann::json parse_json(std::string_view text, std::string_view source, int max_depth = kMaxJsonDepth) {
  auto guard = [max_depth](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    if ((event == nlohmann::json::parse_event_t::object_start ||
         event == nlohmann::json::parse_event_t::array_start) &&
        depth >= max_depth)
      throw TooDeep{depth};
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), guard);
  } catch (const TooDeep&) {
    std::string msg;
    if (!source.empty()) msg += std::string(source) + ": ";
    msg += "(document): nesting deeper than " + std::to_string(max_depth) + " levels of arrays and objects";
    throw InputError(msg);
  }
}

}  // namespace crp::input
