// The data layer of crp: the abstract CRP model of the paper (Section 2:
// exits, exit travel, objects with removal options and requirement sets, the
// cost c_ij(k) of Eq. (2)) and everything that is pure data about it, below
// every algorithm: the crp-abstract v1 reader and writer (docs/formats.md,
// after the shared spec crp-abstract.md), the crp-plan v1 writer, removed
// sets, the seeded random generator and the PDDL export. It knows no solver,
// no geometry and no command line (docs/architecture.md).
#pragma once

#include <crp/error.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace crp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------- model ---

struct Option {
  int enter = 0;               // exit index the robot enters through
  int leave = 0;               // exit index the object is carried out through
  double cost = 0.0;           // c >= 0, travel inside the workspace
  std::vector<int> requires_;  // object indices that must be removed first
};

struct Object {
  std::string name;
  std::vector<Option> options;
  nlohmann::json extra = nlohmann::json::object();  // unknown per-object fields, carried through
};

struct Instance {
  std::string name;                              // optional in the file; "" when absent
  std::vector<std::string> exits;
  int start = 0;
  std::vector<std::vector<double>> exit_travel;  // as given (|E| x |E|); {{0}} for one exit
  std::vector<Object> objects;
  nlohmann::json meta = nlohmann::json::object();
};

// Shortest-path closure of exit_travel (Floyd-Warshall): travel*(i, j).
std::vector<std::vector<double>> travel_closure(const std::vector<std::vector<double>>& m);

// crp-abstract v1. Every violation throws InputError whose message names the
// rule and the JSON path, e.g. "objects[3].options[1].requires[0]: unknown
// object 'q'". `source` (a file name) prefixes the message.
Instance parse_instance(const nlohmann::json& doc, std::string_view source = "");
Instance parse_instance_text(std::string_view text, std::string_view source = "");
Instance read_instance(const std::string& path);  // also InputError if unreadable
nlohmann::json instance_to_json(const Instance& inst);

int exit_index(const Instance& inst, std::string_view name);    // -1 if absent
int object_index(const Instance& inst, std::string_view name);  // -1 if absent

// ------------------------------------------------------- removed sets ---

// A dynamic bitset over object indices (no 64-object ceiling).
class ObjectSet {
 public:
  ObjectSet() = default;
  explicit ObjectSet(int n) : n_(n), w_((n + 63) / 64, 0) {}
  int size() const { return n_; }
  int words() const { return static_cast<int>(w_.size()); }
  bool has(int k) const { return (w_[k >> 6] >> (k & 63)) & 1u; }
  void add(int k) { w_[k >> 6] |= (std::uint64_t{1} << (k & 63)); }
  void remove(int k) { w_[k >> 6] &= ~(std::uint64_t{1} << (k & 63)); }
  int count() const;
  bool contains_all(const ObjectSet& other) const;  // other is a subset of *this
  const std::uint64_t* data() const { return w_.data(); }
  std::uint64_t* data() { return w_.data(); }
  bool operator==(const ObjectSet& o) const { return n_ == o.n_ && w_ == o.w_; }

  // Word-level access for solvers that keep sets in flat tables of words()
  // 64-bit words each (sequencing/src/exact_common.hpp, beam.cpp).
  void assign_words(const std::uint64_t* w) {
    for (std::size_t i = 0; i < w_.size(); ++i) w_[i] = w[i];
  }
  void store_words(std::uint64_t* w) const {
    for (std::size_t i = 0; i < w_.size(); ++i) w[i] = w_[i];
  }
  bool equals_words(const std::uint64_t* w) const {
    for (std::size_t i = 0; i < w_.size(); ++i)
      if (w_[i] != w[i]) return false;
    return true;
  }
  // A well-mixed hash of `words` words (splitmix64 finaliser per word).
  static std::uint64_t hash_words(const std::uint64_t* w, int words) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int i = 0; i < words; ++i) {
      std::uint64_t x = h ^ w[i];
      x ^= x >> 30;
      x *= 0xbf58476d1ce4e5b9ULL;
      x ^= x >> 27;
      x *= 0x94d049bb133111ebULL;
      x ^= x >> 31;
      h = x + static_cast<std::uint64_t>(i);
    }
    return h;
  }
  std::uint64_t hash() const { return hash_words(w_.data(), words()); }

 private:
  int n_ = 0;
  std::vector<std::uint64_t> w_;
};

// ------------------------------------------------------------- plans ---

// One removal of a plan: object k by option `option`, entering at `enter`,
// carried out at `leave`; `cost` includes travel*(previous exit, enter).
struct Step {
  int object = 0;
  int option = 0;
  int enter = 0;
  int leave = 0;
  double cost = 0.0;
};

// A crp-plan v1 document as plain data (docs/formats.md#crp-plan): names
// are resolved, numbers are as the producer measured them.
struct PlanRecord {
  struct NamedStep {
    std::string object;
    int option = 0;
    std::string enter, leave;
    double cost = 0.0;
  };
  std::string instance;
  std::string solver;
  nlohmann::json params = nlohmann::json::object();
  std::uint64_t seed = 1;
  std::string status = "unknown";    // optimal | feasible | infeasible | unknown
  double cost = kInf;                // written only with a plan (optimal, feasible)
  double lower_bound = kInf;         // written only when finite
  double time_s = 0.0;
  std::uint64_t expanded = 0, stored = 0, peak_bytes = 0;
  std::string stop_reason;           // written only when non-empty
  int deferred = -1;                 // voronoi's entangled objects; written only when >= 0
  std::vector<NamedStep> steps;      // written only with a plan
};
nlohmann::json plan_record_to_json(const PlanRecord& plan);

// ------------------------------------------------------ generators ---

// Random abstract instances (docs/formats.md#generator). Deterministic in seed.
struct RandomSpec {
  int objects = 10;
  int exits = 1;
  int min_options = 1;
  int max_options = 3;
  double req_prob = 0.15;   // chance that an option requires a given earlier-ranked object
  int max_requires = 3;     // cap on |R_o|
  int window = 8;           // requirements are drawn among the `window` nearest ranks (local piles)
  double same_exit_prob = 0.6;  // chance that an option enters and leaves at the same exit
  double cost_lo = 1.0;
  double cost_hi = 10.0;
  double travel_lo = 1.0;
  double travel_hi = 6.0;
  bool allow_cycles = false;  // when true, requirements may point "forward" (may be infeasible)
  std::uint64_t seed = 1;
  std::string preset;         // the preset it came from; stored as meta.generator.preset when set
};
Instance random_instance(const RandomSpec& spec);

// The named generator presets (docs/formats.md#generator), the one table of
// them: "default" (RandomSpec's defaults) and "hard" (3 exits, enter and leave
// drawn independently: the family where exact solvers struggle). The result
// has `preset` set to the name. An unknown name throws UsageError listing the
// valid ones.
RandomSpec random_preset(std::string_view name);
std::vector<std::string> random_preset_names();

// PDDL export (classical planning with action costs). Costs are multiplied by
// `scale` and rounded; the returned scale is the one used.
struct PddlText {
  std::string domain;
  std::string problem;
  double scale = 1.0;
};
PddlText to_pddl(const Instance& inst, double scale = 0.0 /* 0: choose automatically */);

}  // namespace crp
