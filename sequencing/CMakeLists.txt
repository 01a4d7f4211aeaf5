# crp_sequencing: the cost-oracle contract (include/crp/problem.hpp) and every
# solver behind one registry (include/crp/solver.hpp); paper Sections 3.2 and 5.
# Depends on the data layer only.
add_library(crp_sequencing STATIC
  src/astar.cpp
  src/balance.cpp
  src/beam.cpp
  src/bound.cpp
  src/budget.cpp
  src/dp.cpp
  src/exact_common.cpp
  src/exit_bound.cpp
  src/greedy.cpp
  src/heuristic_common.cpp
  src/landmarks.cpp
  src/key_routes.cpp
  src/lookahead.cpp
  src/mcts.cpp
  src/plan.cpp
  src/problem.cpp
  src/registry.cpp
  src/rollout.cpp
  src/voronoi.cpp)
target_include_directories(crp_sequencing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crp_sequencing PUBLIC crp_model)
