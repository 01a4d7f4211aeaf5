// The cost oracle every solver talks to (paper Section 3.2: "all the
// algorithms ... share common grasp planning and robot-base motion planning
// subroutines, and differ on how they use the information returned"). Given
// the removed set, a Problem lists the removals available now with their
// costs c_ij(k) of Eq. (2). AbstractProblem implements it for a crp-abstract
// Instance; geometry's SceneProblem implements it for scenes. The contract
// (monotonicity, bounds, interactions) is what the solvers may rely on.
#pragma once

#include <crp/model.hpp>

#include <string>
#include <utility>
#include <vector>

namespace crp {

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

// A lower bound that also names what must be gone first: every removal of
// the object that it covers enters at `enter`, leaves at `leave`, costs at
// least `cost` and needs every object of `requires_` removed before it (a
// subset of what the removal really needs; sorted, without the object).
// Every removal of the object is covered by at least one of its entries.
// The exact solvers' requirement landmarks (docs/solvers.md) rest on this.
struct RequirementBound {
  int enter = 0;
  int leave = 0;
  double cost = 0.0;
  std::vector<int> requires_;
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
  // The same lower bounds with their requirements (see RequirementBound).
  // The default lists bounds() with no requirements, which is always sound.
  virtual std::vector<RequirementBound> requirement_bounds(int object) const;
  // Objects k and j "interact" when the availability or cost of one can
  // depend on whether the other is gone. Returns, for each object, the
  // objects it interacts with (symmetric closure is taken by the solvers).
  virtual std::vector<std::vector<int>> interactions() const = 0;
  // True when a move costs the same in every state where it is available
  // and bounds(k) lists exactly k's options (same order, enter, leave and
  // cost as Move::option). astar's canonical runs (docs/solvers.md) reorder
  // removals, which is cost-neutral only then. The default is false.
  virtual bool static_costs() const { return false; }
  // For multi-exit methods (paper Section 5.4): per object, the exit whose
  // region holds it, or empty when the oracle knows no positions (abstract
  // instances). The scene oracle uses geodesic distances (docs/heuristics.md).
  virtual std::vector<int> exit_regions() const { return {}; }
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
  std::vector<RequirementBound> requirement_bounds(int object) const override;
  std::vector<std::vector<int>> interactions() const override;
  bool static_costs() const override { return true; }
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

// Cost of a step sequence under the oracle semantics, or kInf if some step is
// unavailable. Used by heuristics; the independent checker is in verify/.
double plan_cost(const Problem& p, const std::vector<Step>& steps);

}  // namespace crp
