# Catch2 (v2.13) test suite, mirroring the source tree. The Catch main is
# compiled once (main.cpp). Each module has a unit-test binary that links only
# the libraries it tests (and their references); tests that run the `crp`
# binary live in *_cli binaries, the only ones that wait for it. Every
# TEST_CASE is its own ctest entry. Tests write only into the build tree
# (CRP_TEST_TMP) and find shipped data through CRP_SOURCE_DIR.
find_package(Catch2 REQUIRED)
include(Catch)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # geometry/test_visgraph.cpp reads geometry/src headers

add_library(crp_catch_main STATIC main.cpp)
target_link_libraries(crp_catch_main PUBLIC Catch2::Catch2)

set(CRP_TEST_TMP ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${CRP_TEST_TMP})
get_filename_component(CRP_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

# crp_test(NAME PREFIX SOURCES... LIBS libs... [CLI])
function(crp_test name prefix)
  cmake_parse_arguments(T "CLI" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE crp_catch_main crp_warnings ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    CRP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CRP_TEST_TMP="${CRP_TEST_TMP}"
    CRP_SHARED_DIR="${CRP_SHARED_DIR}")
  if(T_CLI)
    target_compile_definitions(${name} PRIVATE CRP_BIN="$<TARGET_FILE:crp>")
    add_dependencies(${name} crp)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${prefix}/" WORKING_DIRECTORY ${CRP_TEST_TMP})
endfunction()

crp_test(test_common common SOURCES common/input_test.cpp LIBS crp_common crp_model crp_mpsat)

crp_test(test_instances instances
  SOURCES instances/abstract_io_test.cpp instances/pddl_test.cpp instances/manifest_test.cpp
          instances/mpsat_embed_test.cpp instances/mpsat_enumerate_test.cpp instances/mpsat_generate_test.cpp
          instances/mpsat_parse_test.cpp instances/mpsat_render_test.cpp instances/mpsat_rule4_test.cpp
          instances/random_preset_test.cpp
  LIBS crp_model crp_mpsat crp_sat crp_sequencing)
crp_test(test_instances_cli instances SOURCES instances/mpsat_cli_test.cpp LIBS crp_mpsat CLI)

crp_test(test_sequencing sequencing
  SOURCES sequencing/astar_test.cpp sequencing/balance_test.cpp sequencing/bound_test.cpp sequencing/key_routes_test.cpp sequencing/clustering_test.cpp sequencing/conformance_test.cpp
          sequencing/dp_test.cpp sequencing/foundation_test.cpp sequencing/greedy_trap_test.cpp
          sequencing/heuristics_test.cpp sequencing/kit_test.cpp sequencing/manifest_test.cpp
  LIBS crp_sequencing)

crp_test(test_geometry geometry
  SOURCES geometry/test_clusters.cpp geometry/test_generate.cpp geometry/test_generate_large.cpp
          geometry/test_base_model.cpp geometry/test_grasp_windows.cpp geometry/test_manifest_scenes.cpp geometry/test_oracle.cpp
          geometry/test_limits.cpp geometry/test_oracle_stages.cpp geometry/test_paths.cpp geometry/test_scene.cpp
          geometry/test_visgraph.cpp geometry/test_voronoi.cpp
  LIBS crp_geometry Eigen3::Eigen Boost::boost)  # Eigen, Boost.Graph: the white-box search test
crp_test(test_geometry_cli geometry SOURCES geometry/test_cli_scene.cpp LIBS nlohmann_json::nlohmann_json CLI)

crp_test(test_reduction reduction SOURCES reduction/reduce_test.cpp reduction/scene_test.cpp
  LIBS crp_reduction crp_mpsat crp_sequencing crp_sat crp_check CLI)

crp_test(test_verify verify SOURCES verify/check_test.cpp verify/differential_test.cpp verify/sat_test.cpp
  LIBS crp_check crp_sat crp_mpsat crp_sequencing)
crp_test(test_verify_cli verify SOURCES verify/scene_check_test.cpp verify/scene_mutation_test.cpp verify/verify_reduction_test.cpp
  verify/verify_geometric_test.cpp
  LIBS crp_scene_check crp_geometry crp_verify crp_check crp_mpsat crp_reduction nlohmann_json::nlohmann_json CLI)
target_include_directories(test_verify_cli SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(test_verify_cli PRIVATE ${OMPL_LIBRARIES})

crp_test(test_cli cli SOURCES cli/cli_test.cpp cli/conventions_test.cpp cli/experiment_test.cpp cli/gen_test.cpp
  LIBS crp_sequencing nlohmann_json::nlohmann_json CLI)
crp_test(test_cli_harness cli SOURCES cli/campaign_test.cpp LIBS crp_verify crp_mpsat)
crp_test(test_bench bench SOURCES bench/bench_test.cpp bench/experiment_test.cpp bench/lmcut_test.cpp
  LIBS crp_bench crp_sequencing)
crp_test(test_bench_cli bench SOURCES bench/lmcut_cli_test.cpp LIBS crp_common CLI)

# Behaviour lock: the README's and the demo's commands give the recorded
# transcript (tests/cli/golden.sh; timings blanked).
add_test(NAME cli/golden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden.sh
  $<TARGET_FILE:crp> ${CMAKE_SOURCE_DIR} ${CRP_TEST_TMP}/golden)
# No production function over 120 lines (docs/architecture.md, "Enforcement").
add_test(NAME architecture/function-length COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/function_lengths.py
  --limit 120 ${CMAKE_SOURCE_DIR}/bench ${CMAKE_SOURCE_DIR}/cli ${CMAKE_SOURCE_DIR}/common ${CMAKE_SOURCE_DIR}/geometry
  ${CMAKE_SOURCE_DIR}/instances ${CMAKE_SOURCE_DIR}/reduction ${CMAKE_SOURCE_DIR}/sequencing ${CMAKE_SOURCE_DIR}/verify)
# The include rules of docs/architecture.md, and the checker's own self-test
# (a deliberately wrong include must be caught).
add_test(NAME architecture/layers COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_layers.py
  ${CMAKE_SOURCE_DIR})
add_test(NAME architecture/layers-selftest COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layers_selftest.sh
  ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR} ${CRP_TEST_TMP}/layers-selftest)
