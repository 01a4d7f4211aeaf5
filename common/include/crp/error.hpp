// Error types shared by every module and the process exit codes of the `crp`
// binary (docs/formats.md#exit-codes). Kept tiny and header-only so that no
// module depends on another for them. The CLI maps InputError to kExitInput
// and UsageError to kExitUsage; every other exception is kExitInternal.
#pragma once
#include <stdexcept>
#include <string>

namespace crp {

// A malformed input file or value, or an output file that cannot be written.
// The message names the rule and the place (a JSON path, a line number, a
// clause index, the output path). The CLI exits with kExitInput.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A bad command line (unknown command or solver, parameter out of range). The
// CLI exits with kExitUsage.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Every exit code the `crp` binary uses.
inline constexpr int kExitOk = 0;        // success; crp check: the plan is valid
inline constexpr int kExitInvalid = 1;   // crp check: invalid plan; crp verify: a claim failed (or is unknown)
inline constexpr int kExitUsage = 2;     // bad command line
inline constexpr int kExitInput = 3;     // unreadable or malformed input, or an output that cannot be written
inline constexpr int kExitInternal = 4;  // an unexpected exception (a bug)
// crp check on a scene: exact replay found nothing wrong, but the RRT*
// cross-check could not confirm it (no path within the budget, a cost outside
// the tolerance without an exact witness, a claim of infeasibility).
inline constexpr int kExitUnconfirmed = 5;
inline constexpr int kExitSat = 10;      // crp mpsat solve: satisfiable (SAT-competition convention)
inline constexpr int kExitUnsat = 20;    // crp mpsat solve: unsatisfiable

}  // namespace crp
