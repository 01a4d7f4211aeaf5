// Seeded random abstract CRP instances for tests and benchmarks (docs/formats.md
// "Generator"), and the table of named presets (`crp gen abstract --preset`).
// Objects get a hidden rank; an option may require objects of nearby lower
// rank (a pile blocks what lies under it), so the instances are feasible
// unless allow_cycles lets requirements also point to higher ranks.
// Pure function of the spec: the PRNG and every draw are our own (portable).
#include <crp/model.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace crp {
namespace {

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t s) : g(s) {}
  double unit() { return static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0); }
  int below(int n) { return static_cast<int>(unit() * n); }  // 0..n-1
  int range(int lo, int hi) { return lo + below(hi - lo + 1); }
  double real(double lo, double hi) { return lo + (hi - lo) * unit(); }
};

double round2(double x) { return std::round(x * 100.0) / 100.0; }

}  // namespace

Instance random_instance(const RandomSpec& s) {
  if (s.objects < 0 || s.exits < 1 || s.min_options < 1 || s.max_options < s.min_options)
    throw UsageError("random_instance: need objects >= 0, exits >= 1, 1 <= min_options <= max_options");
  Rng rng(s.seed);
  Instance inst;
  inst.name = "random-n" + std::to_string(s.objects) + "-e" + std::to_string(s.exits) + "-s" +
              std::to_string(s.seed);
  for (int e = 0; e < s.exits; ++e) inst.exits.push_back("e" + std::to_string(e));
  inst.start = 0;
  inst.exit_travel.assign(s.exits, std::vector<double>(s.exits, 0.0));
  for (int i = 0; i < s.exits; ++i)
    for (int j = i + 1; j < s.exits; ++j)
      inst.exit_travel[i][j] = inst.exit_travel[j][i] = round2(rng.real(s.travel_lo, s.travel_hi));

  const int n = s.objects;
  std::vector<int> rank_to_obj(n);
  std::iota(rank_to_obj.begin(), rank_to_obj.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(rank_to_obj[i], rank_to_obj[rng.below(i + 1)]);
  std::vector<int> rank(n);
  for (int r = 0; r < n; ++r) rank[rank_to_obj[r]] = r;

  inst.objects.resize(n);
  for (int k = 0; k < n; ++k) inst.objects[k].name = "o" + std::to_string(k);
  for (int k = 0; k < n; ++k) {
    const int nopt = rng.range(s.min_options, s.max_options);
    for (int i = 0; i < nopt; ++i) {
      Option o;
      o.enter = rng.below(s.exits);
      o.leave = rng.unit() < s.same_exit_prob ? o.enter : rng.below(s.exits);
      o.cost = round2(rng.real(s.cost_lo, s.cost_hi));
      const int r = rank[k];
      const int lo = std::max(0, r - s.window);
      const int hi = s.allow_cycles ? std::min(n - 1, r + s.window) : r - 1;
      for (int q = lo; q <= hi && static_cast<int>(o.requires_.size()) < s.max_requires; ++q) {
        if (q == r) continue;
        if (rng.unit() < s.req_prob) o.requires_.push_back(rank_to_obj[q]);
      }
      std::sort(o.requires_.begin(), o.requires_.end());
      inst.objects[k].options.push_back(std::move(o));
    }
  }
  inst.meta = {{"generator", {{"kind", "random_instance"},
                              {"objects", s.objects},
                              {"exits", s.exits},
                              {"min_options", s.min_options},
                              {"max_options", s.max_options},
                              {"req_prob", s.req_prob},
                              {"max_requires", s.max_requires},
                              {"window", s.window},
                              {"same_exit_prob", s.same_exit_prob},
                              {"cost", {s.cost_lo, s.cost_hi}},
                              {"travel", {s.travel_lo, s.travel_hi}},
                              {"allow_cycles", s.allow_cycles},
                              {"seed", s.seed}}}};
  if (!s.preset.empty()) inst.meta["generator"]["preset"] = s.preset;
  return inst;
}

namespace {

struct Preset {
  const char* name;
  RandomSpec (*make)();
};

RandomSpec hard_spec() {
  RandomSpec s;
  s.exits = 3;
  s.min_options = 1;
  s.max_options = 3;
  s.same_exit_prob = 0.0;  // enter and leave uniform and independent
  s.req_prob = 0.15;
  s.window = 8;
  s.max_requires = 3;
  s.cost_lo = 1.0;
  s.cost_hi = 10.0;
  s.travel_lo = 1.0;
  s.travel_hi = 6.0;
  return s;
}

constexpr Preset kPresets[] = {
    {"default", [] { return RandomSpec{}; }},
    {"hard", hard_spec},
};

}  // namespace

std::vector<std::string> random_preset_names() {
  std::vector<std::string> out;
  for (const auto& p : kPresets) out.emplace_back(p.name);
  return out;
}

RandomSpec random_preset(std::string_view name) {
  for (const auto& p : kPresets)
    if (name == p.name) {
      RandomSpec s = p.make();
      s.preset = p.name;
      return s;
    }
  std::string valid;
  for (const auto& p : kPresets) valid += (valid.empty() ? "" : ", ") + std::string(p.name);
  throw UsageError("unknown preset '" + std::string(name) + "' (valid: " + valid + ")");
}

}  // namespace crp
