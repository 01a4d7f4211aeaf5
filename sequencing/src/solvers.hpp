// Internal: the factory of every registered solver (paper Section 5). The
// registry (registry.cpp) calls these in a fixed order; each solver's
// parameters are declared once, as a typed config in configs.hpp, and its
// factory turns that table into the ParamSpec list (params.hpp).
#pragma once
#include <crp/solver.hpp>

namespace crp {
SolverInfo dp_solver();         // dp.cpp        exact, Eq. (1)/(2)
SolverInfo astar_solver();      // astar.cpp     exact, best-first
SolverInfo greedy_solver();     // greedy.cpp    Section 5.2
SolverInfo lookahead_solver();  // lookahead.cpp Section 5.2, multi-step
SolverInfo beam_solver();       // beam.cpp
SolverInfo mcts_solver();       // mcts.cpp      Section 5.2, MCTS
SolverInfo voronoi_solver();    // voronoi.cpp   Section 5.4, multiple exits
}  // namespace crp
