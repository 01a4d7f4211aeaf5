// `crp gen abstract`: seeded random crp-abstract v1 instances from the
// command line (docs/formats.md#generator), so users and benchmarks need not
// go through `crp bench`. Thin over crp::random_preset and crp::random_instance
// (instances/model); every flag maps onto one RandomSpec field, flags given
// explicitly override the preset, and bad values are UsageError (exit 2)
// naming the flag and the value, before anything is written.
#include "command.hpp"
#include "output.hpp"

#include <crp/error.hpp>
#include <crp/model.hpp>

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace crp::cli {
namespace {

struct GenArgs {
  std::string preset = "default", out = "-", cost, travel;
  RandomSpec v;  // the values of the flags (used only where a flag was given)
  bool cycles = false;
};

std::string num(double x) {
  std::ostringstream ss;
  ss << x;
  return ss.str();
}

void need_int(const char* flag, int x, int lo, int hi) {
  if (x < lo || x > hi)
    throw UsageError(std::string(flag) + " " + std::to_string(x) + ": must be in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
}

void need_prob(const char* flag, double p) {
  if (!(p >= 0 && p <= 1)) throw UsageError(std::string(flag) + " " + num(p) + ": must be a probability in [0, 1]");
}

// A range [lo, hi] of finite numbers >= 0; `lo_flag` and `hi_flag` name it.
void need_range(const char* lo_flag, const char* hi_flag, double lo, double hi) {
  if (!std::isfinite(lo) || lo < 0) throw UsageError(std::string(lo_flag) + " " + num(lo) + ": must be a finite number >= 0");
  if (!std::isfinite(hi) || hi < 0) throw UsageError(std::string(hi_flag) + " " + num(hi) + ": must be a finite number >= 0");
  if (lo > hi) throw UsageError(std::string(lo_flag) + " " + num(lo) + " exceeds " + hi_flag + " " + num(hi));
}

// "LO,HI" of --cost / --travel.
void parse_pair(const char* flag, const std::string& text, double& lo, double& hi) {
  const auto comma = text.find(',');
  const auto number = [&](const std::string& part, double& x) {
    const char* end = part.data() + part.size();
    auto [ptr, ec] = std::from_chars(part.data(), end, x);
    return ec == std::errc{} && ptr == end && !part.empty();
  };
  if (comma == std::string::npos || !number(text.substr(0, comma), lo) || !number(text.substr(comma + 1), hi))
    throw UsageError(std::string(flag) + " '" + text + "': must be LO,HI (two numbers)");
  const std::string f(flag);
  need_range((f + " LO").c_str(), (f + " HI").c_str(), lo, hi);
}

void validate(const RandomSpec& s) {
  need_int("--objects", s.objects, 0, 100000);
  need_int("--exits", s.exits, 1, 64);
  need_int("--min-options", s.min_options, 1, 16);
  need_int("--max-options", s.max_options, 1, 16);
  if (s.min_options > s.max_options)
    throw UsageError("--min-options " + std::to_string(s.min_options) + " exceeds --max-options " +
                     std::to_string(s.max_options));
  need_prob("--req-prob", s.req_prob);
  need_prob("--same-exit-prob", s.same_exit_prob);
  need_int("--max-requires", s.max_requires, 0, 100000);
  need_int("--window", s.window, 0, 100000);
  need_range("--cost-lo", "--cost-hi", s.cost_lo, s.cost_hi);
  need_range("--travel-lo", "--travel-hi", s.travel_lo, s.travel_hi);
}

// The preset, then every flag that was given on top of it.
RandomSpec spec_of(const GenArgs& a, const CLI::App& sub) {
  RandomSpec s;
  try {
    s = random_preset(a.preset);
  } catch (const UsageError& e) {
    throw UsageError(std::string("--preset: ") + e.what());
  }
  const auto given = [&](const char* flag) { return sub.count(flag) > 0; };
  if (given("--objects")) s.objects = a.v.objects;
  if (given("--exits")) s.exits = a.v.exits;
  if (given("--min-options")) s.min_options = a.v.min_options;
  if (given("--max-options")) s.max_options = a.v.max_options;
  if (given("--req-prob")) s.req_prob = a.v.req_prob;
  if (given("--max-requires")) s.max_requires = a.v.max_requires;
  if (given("--window")) s.window = a.v.window;
  if (given("--same-exit-prob")) s.same_exit_prob = a.v.same_exit_prob;
  if (given("--cost")) parse_pair("--cost", a.cost, s.cost_lo, s.cost_hi);
  if (given("--cost-lo")) s.cost_lo = a.v.cost_lo;
  if (given("--cost-hi")) s.cost_hi = a.v.cost_hi;
  if (given("--travel")) parse_pair("--travel", a.travel, s.travel_lo, s.travel_hi);
  if (given("--travel-lo")) s.travel_lo = a.v.travel_lo;
  if (given("--travel-hi")) s.travel_hi = a.v.travel_hi;
  if (a.cycles) s.allow_cycles = true;
  s.seed = a.v.seed;
  validate(s);
  return s;
}

int run_gen_abstract(const GenArgs& a, const CLI::App& sub) {
  const RandomSpec s = spec_of(a, sub);
  const Instance inst = random_instance(s);
  write_output(a.out, instance_to_json(inst).dump(1) + "\n");
  std::cerr << "crp gen abstract: preset=" << s.preset << " objects=" << s.objects << " exits=" << s.exits
            << " seed=" << s.seed << "\n";
  return kExitOk;
}

void add_gen_abstract(CLI::App& gen, int* exit_code) {
  auto a = std::make_shared<GenArgs>();
  CLI::App* sub = gen.add_subcommand("abstract", "a seeded random crp-abstract v1 instance (docs/formats.md#generator)");
  std::string names;
  for (const auto& n : random_preset_names()) names += (names.empty() ? "" : "|") + n;
  sub->add_option("--preset", a->preset, names + "; the flags below override it")->capture_default_str();
  sub->add_option("--objects", a->v.objects, "number of objects, 0..100000");
  sub->add_option("--exits", a->v.exits, "number of exits, 1..64");
  sub->add_option("--min-options", a->v.min_options, "fewest removal options per object, 1..16");
  sub->add_option("--max-options", a->v.max_options, "most removal options per object, min..16");
  sub->add_option("--req-prob", a->v.req_prob, "chance an option requires a given lower-ranked object, [0, 1]");
  sub->add_option("--max-requires", a->v.max_requires, "cap on the requirements of one option");
  sub->add_option("--window", a->v.window, "requirements are drawn among this many nearest lower ranks");
  sub->add_option("--same-exit-prob", a->v.same_exit_prob, "chance an option leaves where it enters, [0, 1]");
  CLI::Option* cost = sub->add_option("--cost", a->cost, "LO,HI: option costs uniform in [LO, HI], LO >= 0");
  sub->add_option("--cost-lo", a->v.cost_lo, "lowest option cost")->excludes(cost);
  sub->add_option("--cost-hi", a->v.cost_hi, "highest option cost")->excludes(cost);
  CLI::Option* travel = sub->add_option("--travel", a->travel, "LO,HI: exit travel uniform in [LO, HI], LO >= 0");
  sub->add_option("--travel-lo", a->v.travel_lo, "lowest exit travel")->excludes(travel);
  sub->add_option("--travel-hi", a->v.travel_hi, "highest exit travel")->excludes(travel);
  sub->add_flag("--cycles", a->cycles, "let requirements point upward too (the instance may have no plan)");
  sub->add_option("--seed", a->v.seed, "random seed (stored in meta.generator)")->capture_default_str();
  sub->add_option("-o,--output", a->out, "output file, - for stdout")->capture_default_str();
  sub->callback([a, sub, exit_code] { *exit_code = run_gen_abstract(*a, *sub); });
}

}  // namespace

void add_gen(CLI::App& root, int* exit_code) {
  CLI::App* gen = root.add_subcommand("gen", "generate seeded instances: abstract");
  gen->require_subcommand(1);
  add_gen_abstract(*gen, exit_code);
}

}  // namespace crp::cli
