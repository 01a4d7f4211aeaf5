// Public interface of the abstract-cost solver suite (paper Sections 2, 3.2
// and 5; file contract: docs/formats.md, after shared spec crp-abstract v1).
//
// Three layers, all plain data and free functions:
//  1. Instance: the crp-abstract model (exits, exit travel, objects with
//     removal options and requirement sets) and its JSON reader/writer.
//  2. Problem: the cost oracle every solver talks to. Given the removed set,
//     it lists the available removals. AbstractProblem implements it for an
//     Instance; the geometry pipeline implements it for scenes.
//  3. Solvers: one entry point (solve) and one registry whose parameter
//     table drives `crp solvers`, `--solver name:k=v` parsing and validation.
#pragma once

#include <crp/error.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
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

 private:
  int n_ = 0;
  std::vector<std::uint64_t> w_;
};

// ------------------------------------------------------ cost oracle ---

// One currently available removal. `cost` is the option's own cost c and
// excludes the exit travel travel*(robot exit, enter) that precedes it.
struct Move {
  int object = 0;
  int option = 0;
  int enter = 0;
  int leave = 0;
  double cost = 0.0;
};

// A lower bound, valid in every future state, on one way an object can be
// removed: entering at `enter`, leaving at `leave`, costing at least `cost`.
// For an abstract instance these are exactly its options.
struct OptionBound {
  int enter = 0;
  int leave = 0;
  double cost = 0.0;
};

class Problem {
 public:
  virtual ~Problem() = default;
  virtual int num_objects() const = 0;
  virtual int num_exits() const = 0;
  virtual int start() const = 0;
  // Shortest travel between exits outside the workspace (closed under paths).
  virtual double travel(int from, int to) const = 0;
  // Appends every removal available when exactly `removed` is gone.
  // Availability and costs are monotone: removing more never makes an
  // available option unavailable or more expensive.
  virtual void available(const ObjectSet& removed, std::vector<Move>& out) const = 0;
  // Lower bounds per object, valid whatever is removed (non-empty iff the
  // object could ever be removed).
  virtual const std::vector<OptionBound>& bounds(int object) const = 0;
  // Objects k and j "interact" when the availability or cost of one can
  // depend on whether the other is gone. Returns, for each object, the
  // objects it interacts with (symmetric closure is taken by the solvers).
  virtual std::vector<std::vector<int>> interactions() const = 0;
  // Human-readable names for messages and plans.
  virtual std::string object_name(int k) const = 0;
  virtual std::string exit_name(int e) const = 0;
};

// The cost oracle of a crp-abstract instance (requirements as bitsets).
class AbstractProblem final : public Problem {
 public:
  explicit AbstractProblem(const Instance& inst);
  int num_objects() const override;
  int num_exits() const override;
  int start() const override;
  double travel(int from, int to) const override;
  void available(const ObjectSet& removed, std::vector<Move>& out) const override;
  const std::vector<OptionBound>& bounds(int object) const override;
  std::vector<std::vector<int>> interactions() const override;
  std::string object_name(int k) const override;
  std::string exit_name(int e) const override;
  const Instance& instance() const { return *inst_; }

 private:
  struct Opt {
    int enter, leave;
    double cost;
    std::vector<std::pair<int, std::uint64_t>> req;  // (word index, mask), non-zero words only
  };
  const Instance* inst_;
  std::vector<std::vector<double>> travel_;
  std::vector<std::vector<Opt>> opts_;
  std::vector<std::vector<OptionBound>> bounds_;
};

// --------------------------------------------------------- solvers ---

enum class Status { optimal, feasible, infeasible, unknown };
std::string_view status_name(Status s);

struct Step {
  int object = 0;
  int option = 0;
  int enter = 0;
  int leave = 0;
  double cost = 0.0;  // includes travel*(previous exit, enter)
};

struct Result {
  Status status = Status::unknown;
  double cost = kInf;          // sum of step costs (kInf when no plan)
  double lower_bound = 0.0;    // proven lower bound on the optimum
  std::vector<Step> steps;
  std::uint64_t expanded = 0;  // states expanded (solver-specific unit, documented)
  std::uint64_t stored = 0;    // states stored at the peak
  std::uint64_t peak_bytes = 0;  // solver's own data structures at the peak
  double time_s = 0.0;
  std::string stop_reason;     // "", "time-limit", "state-limit", "memory-limit", ...
};

struct ParamSpec {
  std::string name;
  bool integer = false;
  double def = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  std::string help;
};

using ParamValues = std::map<std::string, double>;  // every declared param, defaults filled in

struct Limits {
  double time_limit_s = kInf;                 // wall clock, for users; tests use counts
  std::uint64_t max_states = 50'000'000;      // stored-state cap
  std::uint64_t max_bytes = 8ull << 30;       // memory cap for the solver's tables
  std::uint64_t max_expansions = UINT64_MAX;  // counted budget (deterministic)
};

struct RunOptions {
  std::uint64_t seed = 1;
  Limits limits;
};

struct SolverInfo {
  std::string name;
  bool exact = false;
  std::string summary;
  std::vector<ParamSpec> params;
  std::function<Result(const Problem&, const ParamValues&, const RunOptions&)> run;
};

// Every registered solver, in a fixed order.
const std::vector<SolverInfo>& solver_registry();
const SolverInfo* find_solver(std::string_view name);

struct SolverChoice {
  const SolverInfo* info = nullptr;
  ParamValues params;
};
// Parses "name" or "name:k=v,k2=v2" against the registry; unknown names,
// unknown keys, non-numbers and out-of-range values throw UsageError.
SolverChoice parse_solver_spec(std::string_view spec);

// Runs a solver and fills time_s. Checks nothing about the plan.
Result solve(const Problem& p, const SolverChoice& choice, const RunOptions& opt);

// Cost of a step sequence under the oracle semantics, or kInf if some step is
// unavailable. Used by heuristics; the independent checker is in verify/.
double plan_cost(const Problem& p, const std::vector<Step>& steps);

// crp-plan v1 for an abstract instance (names resolved through `p`).
nlohmann::json plan_to_json(const Problem& p, std::string_view instance_name,
                            const SolverChoice& choice, const RunOptions& opt,
                            const Result& r);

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
};
Instance random_instance(const RandomSpec& spec);

// PDDL export (classical planning with action costs). Costs are multiplied by
// `scale` and rounded; the returned scale is the one used.
struct PddlText {
  std::string domain;
  std::string problem;
  double scale = 1.0;
};
PddlText to_pddl(const Instance& inst, double scale = 0.0 /* 0: choose automatically */);

}  // namespace crp
