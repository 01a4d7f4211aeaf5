// The one run budget shared by every solver (see budget.hpp).
#include "budget.hpp"

namespace crp::kit {

Budget::Budget(const Limits& lim, unsigned clock_every)
    : lim_(lim), clock_every_(clock_every == 0 ? 1 : clock_every), t0_(std::chrono::steady_clock::now()) {}

double Budget::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

bool Budget::over_caps(std::uint64_t stored, std::uint64_t bytes) {
  if (!reason_.empty()) return true;
  if (stored >= lim_.max_states) reason_ = "state-limit";
  else if (bytes >= lim_.max_bytes) reason_ = "memory-limit";
  return !reason_.empty();
}

bool Budget::hit(std::uint64_t stored, std::uint64_t bytes) {
  if (!reason_.empty()) return true;
  if (expanded_ >= lim_.max_expansions) reason_ = "expansion-limit";
  else if (over_caps(stored, bytes)) return true;
  else if (lim_.time_limit_s != kInf && checks_++ % clock_every_ == 0 && elapsed() >= lim_.time_limit_s)
    reason_ = "time-limit";
  return !reason_.empty();
}

bool Budget::spend(std::uint64_t stored, std::uint64_t bytes) {
  if (hit(stored, bytes)) return false;
  ++expanded_;
  return true;
}

bool Budget::hold(std::uint64_t stored, std::uint64_t bytes) { return !over_caps(stored, bytes); }

}  // namespace crp::kit
