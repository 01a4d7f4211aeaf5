# verify/: checking code. The three checkers share no code with what they
# check and link nothing of crp but crp_common (docs/architecture.md):
#  crp_check       check/       replay of crp-plan files (nlohmann-json only)
#  crp_sat         sat/         CryptoMiniSat ground truth (clauses only)
#  crp_scene_check scene_check/ replay of scene plans with its own plain-double
#                               geometry and OMPL RRT* (no CGAL, no crp_geometry)
# and one composer:
#  crp_verify      reduction/   `crp verify reduction`: the reduction, exact
#                               solvers, CryptoMiniSat and the replay checker
add_library(crp_check STATIC check/src/check.cpp)
target_include_directories(crp_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/check/include)
target_link_libraries(crp_check PUBLIC crp_common PRIVATE nlohmann_json::nlohmann_json)

add_library(crp_sat STATIC sat/src/sat.cpp)
target_include_directories(crp_sat PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sat/include)
target_include_directories(crp_sat SYSTEM PRIVATE ${CRYPTOMINISAT5_INCLUDE_DIRS})
target_link_libraries(crp_sat PUBLIC crp_common PRIVATE ${CRYPTOMINISAT5_LIBRARIES})

add_library(crp_scene_check STATIC
  scene_check/src/scene_check.cpp
  scene_check/src/scene_exact.cpp
  scene_check/src/scene_geom.cpp
  scene_check/src/scene_read.cpp
  scene_check/src/scene_rrt.cpp)
target_include_directories(crp_scene_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene_check/include)
target_include_directories(crp_scene_check SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(crp_scene_check PUBLIC crp_common
  PRIVATE nlohmann_json::nlohmann_json ${OMPL_LIBRARIES})

add_library(crp_verify STATIC
  reduction/src/verify_campaign.cpp
  reduction/src/verify_geometric.cpp
  reduction/src/verify_lemmas.cpp
  reduction/src/verify_planspace.cpp
  reduction/src/verify_reduction.cpp)
target_include_directories(crp_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reduction/include)
# verify_geometric.hpp speaks of scenes and scene-check options: public.
target_link_libraries(crp_verify PUBLIC crp_reduction crp_sequencing crp_mpsat crp_geometry crp_scene_check
  PRIVATE crp_sat crp_check nlohmann_json::nlohmann_json)
