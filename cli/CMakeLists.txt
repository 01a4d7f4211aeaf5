# The `crp` command-line tool: main.cpp plus one cmd_*.cpp per command family.
file(GLOB CRP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(crp ${CRP_CLI_SOURCES})
target_link_libraries(crp PRIVATE crp_common CLI11::CLI11 nlohmann_json::nlohmann_json
  crp_sequencing crp_check crp_mpsat crp_sat crp_reduction crp_verify crp_scene_check)
if(TARGET crp_geometry)
  target_link_libraries(crp PRIVATE crp_geometry)
  target_compile_definitions(crp PRIVATE CRP_HAVE_GEOMETRY=1)
endif()
