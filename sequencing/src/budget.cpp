// The one run budget shared by every solver (see budget.hpp).
#include "budget.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace crp {

std::uint64_t default_max_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 8ull << 30;
  const std::uint64_t half = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
  return std::max<std::uint64_t>(half, 256ull << 20);
}

}  // namespace crp

namespace crp::kit {

namespace {
// Resident bytes of this process (/proc/self/statm), 0 where unknown.
std::uint64_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long size = 0, resident = 0;
  const int got = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  const long page = sysconf(_SC_PAGESIZE);
  return got == 2 && page > 0 ? resident * static_cast<std::uint64_t>(page) : 0;
}
}  // namespace

Budget::Budget(const Limits& lim, unsigned clock_every)
    : lim_(lim),
      clock_every_(clock_every == 0 ? 1 : clock_every),
      t0_(lim.started == std::chrono::steady_clock::time_point{} ? std::chrono::steady_clock::now() : lim.started),
      built_(std::chrono::steady_clock::now()) {}

double Budget::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

bool Budget::may_complete() const {
  return lim_.time_limit_s == kInf || elapsed() < lim_.time_limit_s + kCompletionGrace;
}

bool Budget::over_caps(std::uint64_t stored, std::uint64_t bytes) {
  if (!reason_.empty()) return true;
  if (stored >= lim_.max_states) reason_ = "state-limit";
  else if (bytes >= lim_.max_bytes) reason_ = "memory-limit";
  return !reason_.empty();
}

bool Budget::hit(std::uint64_t stored, std::uint64_t bytes) {
  if (!reason_.empty()) return true;
  if (expanded_ >= lim_.max_expansions) {
    reason_ = "expansion-limit";
    return true;
  }
  if (over_caps(stored, bytes)) return true;
  // The clock is read at every check (a vDSO call, tens of nanoseconds), so
  // a time limit is overshot by at most one expansion; /proc is read on
  // ticks only.
  const bool tick = checks_++ % clock_every_ == 0;
  if (tick && lim_.max_resident != UINT64_MAX && resident_bytes() >= lim_.max_resident)
    reason_ = "memory-limit";
  else if (lim_.time_limit_s != kInf && elapsed() + reserve() >= lim_.time_limit_s)
    reason_ = "time-limit";
  return !reason_.empty();
}

double Budget::seconds_per_expansion() const {
  if (expanded_ == 0) return 0.0;
  const double own = std::chrono::duration<double>(std::chrono::steady_clock::now() - built_).count();
  return own / static_cast<double>(expanded_);
}

double Budget::reserve() const {
  if (reserve_steps_ == 0) return 0.0;
  return std::min(0.5 * lim_.time_limit_s, seconds_per_expansion() * static_cast<double>(reserve_steps_));
}

bool Budget::can_complete(std::uint64_t steps) const {
  if (lim_.time_limit_s == kInf) return true;
  return elapsed() + seconds_per_expansion() * static_cast<double>(steps) < lim_.time_limit_s + kCompletionGrace;
}

bool Budget::spend(std::uint64_t stored, std::uint64_t bytes) {
  if (hit(stored, bytes)) return false;
  ++expanded_;
  return true;
}

bool Budget::hold(std::uint64_t stored, std::uint64_t bytes) { return !over_caps(stored, bytes); }

bool Budget::in_time() {
  if (reason_.empty() && lim_.time_limit_s != kInf && elapsed() >= lim_.time_limit_s) reason_ = "time-limit";
  return reason_.empty();
}

}  // namespace crp::kit
