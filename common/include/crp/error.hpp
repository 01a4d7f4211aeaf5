// Error types shared by every module and mapped to exit codes by the CLI:
// InputError -> 3 (malformed file or value), UsageError -> 2 (bad command line).
// Kept tiny and header-only so that no module depends on another for them.
#pragma once
#include <stdexcept>
#include <string>

namespace crp {

// A malformed input file or value. The message names the rule and the place
// (a JSON path, a line number, a clause index). The CLI exits with code 3.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A bad command line (unknown solver, parameter out of range). Exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitInvalid = 1;   // crp check: the plan is invalid
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInput = 3;

}  // namespace crp
