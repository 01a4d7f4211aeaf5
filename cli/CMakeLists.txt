# The `crp` command-line tool: a thin shell over the libraries. main.cpp holds
# the ordered command table; one cmd_*.cpp per command family.
add_executable(crp
  main.cpp
  output.cpp
  cmd_bench.cpp
  cmd_experiment.cpp
  cmd_gen.cpp
  cmd_mpsat.cpp
  cmd_reduce.cpp
  cmd_scene.cpp
  cmd_scene_bench.cpp
  cmd_solve.cpp
  cmd_verify.cpp)
target_compile_definitions(crp PRIVATE CRP_VERSION="${PROJECT_VERSION}")
target_link_libraries(crp PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json
  crp_model crp_mpsat crp_sequencing crp_geometry crp_reduction
  crp_check crp_sat crp_scene_check crp_verify crp_bench)
