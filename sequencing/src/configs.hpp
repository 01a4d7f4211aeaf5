// Every solver's typed configuration, declared once: the struct's default
// member initialisers are the defaults, and its table gives each parameter's
// name, range and help (params.hpp turns the table into the registry's
// ParamSpec list). To add a parameter, add a member and one table row here.
// Not a public header; the solvers and the white-box tests include it.
#pragma once

#include "params.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace crp::kit {

// dp (paper Eq. (1)/(2)) and greedy (Section 5.2) take no parameters.
struct DpConfig {};
inline ParamTable<DpConfig> dp_params() { return {}; }

struct GreedyConfig {};
inline ParamTable<GreedyConfig> greedy_params() { return {}; }

struct AstarConfig {
  int bound = 4;             // docs/solvers.md "Bounds": 0 simple, 1 exits, 2 + potentials, 3 + landmarks, 4 + key routes
  int ascent = 24;           // bound 2: supergradient steps per expanded set
  bool free_removal = true;  // docs/solvers.md "Free-removal rule"
  bool dominance = true;
  bool clustering = true;    // paper Section 5.1
  bool balance = true;       // docs/solvers.md "Balance bound"
  int canonical = 1;         // docs/solvers.md "Canonical runs"
};
inline ParamTable<AstarConfig> astar_params() {
  using C = AstarConfig;
  return {
      param(&C::bound, "bound", 0, 4,
            "0: sum of cheapest options; 1: also the exit-visiting bound (|E| <= 5); "
            "2: also that bound on costs reduced by exit potentials; "
            "3: also requirement landmarks (LM-cut on the options' excess costs); "
            "4: also key routes (a few objects followed in order, landmarks per class)"),
      param(&C::ascent, "ascent", 0, 1000, "bound 2: ascent steps on the potentials per expanded set"),
      param(&C::free_removal, "free_removal", 0, 1, "1: apply the free-removal rule (docs/solvers.md)"),
      param(&C::dominance, "dominance", 0, 1, "1: prune (S,e) dominated by (S,e') with g' + travel*(e',e) <= g"),
      param(&C::clustering, "clustering", 0, 1,
            "1: solve independent object groups apart when position is irrelevant"),
      param(&C::balance, "balance", 0, 1,
            "1: also the balance bound (options plus the travel their route's degrees need), "
            "evaluated when a state is expanded (2 <= |E| <= 5)"),
      param(&C::canonical, "canonical", 0, 2,
            "take loop removals at one exit in one canonical order (static costs, with free_removal): 1 in the "
            "root's run, and in every run while it splits almost no state; 2 in every run"),
  };
}

struct LookaheadConfig {
  int k = 3;              // horizon in removals
  bool estimate = true;   // add the admissible remaining bound at the horizon
};
inline ParamTable<LookaheadConfig> lookahead_params() {
  using C = LookaheadConfig;
  return {
      param(&C::k, "k", 1, 6, "search depth (horizon) in removals"),
      param(&C::estimate, "estimate", 0, 1,
            "cost-to-go added at the horizon: 0 none (paper), 1 admissible remaining bound"),
  };
}

struct BeamConfig {
  std::size_t width = 64;
};
inline ParamTable<BeamConfig> beam_params() {
  using C = BeamConfig;
  return {param(&C::width, "width", 1, 100000, "states kept per layer")};
}

struct MctsConfig {
  std::uint64_t iterations = 1000;
  double c = 1.0;          // UCT exploration constant
  std::uint64_t seed = 0;  // 0: use RunOptions::seed
  double epsilon = 0.1;    // rollout randomness
};
inline ParamTable<MctsConfig> mcts_params() {
  using C = MctsConfig;
  return {
      param(&C::iterations, "iterations", 1, 1e9, "UCT iterations (one rollout each)"),
      param(&C::c, "c", 0.0, 100.0, "exploration constant, applied to costs normalised to [0,1]"),
      param(&C::seed, "seed", 0, 9007199254740991.0, "PRNG seed for std::mt19937_64; 0 = use the run's --seed"),
      param(&C::epsilon, "epsilon", 0.0, 1.0,
            "rollout: chance of a uniformly random move instead of the least-excess one"),
  };
}

// voronoi (paper Section 5.4): the inner single-exit method, by name.
struct VoronoiConfig {
  int inner = 0;  // index into voronoi_inner_names()
};
inline const std::vector<std::string>& voronoi_inner_names() {
  static const std::vector<std::string> names{"greedy", "lookahead", "astar"};
  return names;
}
inline ParamTable<VoronoiConfig> voronoi_params() {
  using C = VoronoiConfig;
  return {choice(&C::inner, "inner", voronoi_inner_names(),
                 "single-exit method run in each exit's region (registry defaults)")};
}

}  // namespace crp::kit
