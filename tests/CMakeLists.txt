# Catch2 (v2.13) test suite. The Catch main is compiled once (tests/main.cpp);
# each source module gets one test binary built from tests/<module>/*.cpp,
# and every TEST_CASE becomes its own ctest entry. Tests write only into the
# build tree (CRP_TEST_TMP) and find shipped data through CRP_SOURCE_DIR.
find_package(Catch2 REQUIRED)
include(Catch)

add_library(crp_catch_main STATIC main.cpp)
target_link_libraries(crp_catch_main PUBLIC Catch2::Catch2)

set(CRP_TEST_TMP ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${CRP_TEST_TMP})
get_filename_component(CRP_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

function(crp_test_module module)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${module} ${srcs})
  target_link_libraries(test_${module} PRIVATE crp_catch_main ${ARGN})
  target_compile_definitions(test_${module} PRIVATE
    CRP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CRP_TEST_TMP="${CRP_TEST_TMP}"
    CRP_SHARED_DIR="${CRP_SHARED_DIR}"
    CRP_BIN="$<TARGET_FILE:crp>")
  add_dependencies(test_${module} crp)
  catch_discover_tests(test_${module} TEST_PREFIX "${module}/" WORKING_DIRECTORY ${CRP_TEST_TMP})
endfunction()

crp_test_module(sequencing crp_sequencing)
if(TARGET crp_geometry)
  crp_test_module(verify crp_check crp_sat crp_verify crp_sequencing crp_mpsat crp_reduction crp_scene_check crp_geometry)
  target_compile_definitions(test_verify PRIVATE CRP_HAVE_GEOMETRY=1)
else()
  crp_test_module(verify crp_check crp_sat crp_verify crp_sequencing crp_mpsat crp_reduction crp_scene_check)
endif()
crp_test_module(instances crp_mpsat crp_sat)
crp_test_module(reduction crp_reduction crp_mpsat crp_sequencing crp_sat crp_check)
crp_test_module(cli crp_sequencing)
if(TARGET crp_geometry)
  crp_test_module(geometry crp_geometry crp_sequencing)
endif()
