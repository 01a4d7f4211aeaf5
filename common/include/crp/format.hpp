// The one number formatter of printed output (the CLI's lines, the benchmark
// tables, the verification summaries): every printed double goes through one
// of these, so that the same value always prints the same way.
#pragma once
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace crp::fmt {

// The shortest text that reads back to exactly `x` ("8.5", "1e+20", "inf").
inline std::string shortest(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// Like `std::ostream << x` with the default flags (printf "%g": 6 significant
// digits), for lines whose format predates this header.
inline std::string general(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// `prec` digits after the point; "-" for NaN (no value), "inf" for infinity.
inline std::string fixed(double x, int prec) {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return "inf";
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", prec, x);
  return buf;
}

// A count for tables: "950", "12.3k" from 10^4, "1.25M" from 10^6; "-" for NaN.
inline std::string count(double x) {
  if (std::isnan(x)) return "-";
  if (x >= 1e6) return fixed(x / 1e6, 2) + "M";
  if (x >= 1e4) return fixed(x / 1e3, 1) + "k";
  return fixed(x, 0);
}

}  // namespace crp::fmt
