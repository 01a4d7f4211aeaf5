# verify/: checking code that shares nothing with what it checks.
#  crp_check  - replay of crp-plan files (depends on nlohmann-json only)
#  crp_sat    - CryptoMiniSat ground truth (depends on CryptoMiniSat only)
#  crp_verify - `crp verify reduction`: cross-validates reduction + exact
#               solvers against CryptoMiniSat and the replay checker.
set(V ${CMAKE_CURRENT_SOURCE_DIR})
add_library(crp_check STATIC ${V}/src/check.cpp)
target_include_directories(crp_check PUBLIC ${V}/include)
target_link_libraries(crp_check PUBLIC crp_common PRIVATE nlohmann_json::nlohmann_json)

add_library(crp_sat STATIC ${V}/src/sat.cpp)
target_include_directories(crp_sat PUBLIC ${V}/include)
target_include_directories(crp_sat PRIVATE ${CRYPTOMINISAT5_INCLUDE_DIRS})
target_link_libraries(crp_sat PUBLIC crp_common PRIVATE ${CRYPTOMINISAT5_LIBRARIES})

file(GLOB CRP_VERIFY_SOURCES CONFIGURE_DEPENDS ${V}/src/verify_*.cpp)
# verify_geometric.cpp (the gadget scenes) needs the scene oracle.
# (geometry/ is added after verify/, so test for its directory, as the root does.)
set(CRP_VERIFY_GEOMETRY OFF)
if(EXISTS ${CMAKE_SOURCE_DIR}/geometry/CMakeLists.txt)
  set(CRP_VERIFY_GEOMETRY ON)
endif()
if(NOT CRP_VERIFY_GEOMETRY)
  list(FILTER CRP_VERIFY_SOURCES EXCLUDE REGEX "verify_geometric")
endif()
if(CRP_VERIFY_SOURCES)
  add_library(crp_verify STATIC ${CRP_VERIFY_SOURCES})
else()
  add_library(crp_verify INTERFACE)
endif()
if(CRP_VERIFY_SOURCES)
  target_include_directories(crp_verify PUBLIC ${V}/include)
  target_link_libraries(crp_verify PUBLIC crp_common PRIVATE crp_reduction crp_sequencing crp_mpsat
    crp_sat crp_check nlohmann_json::nlohmann_json)
  if(CRP_VERIFY_GEOMETRY)
    target_link_libraries(crp_verify PUBLIC crp_geometry crp_reduction crp_scene_check)
  endif()
endif()

# crp_scene_check - `crp check scene.json plan.json`: replays scene plans with
# its own plain-double geometry and re-plans every leg with OMPL RRT*. It must
# not link crp_geometry, crp_sequencing or CGAL (independent verification).
find_package(ompl REQUIRED)
add_library(crp_scene_check STATIC ${V}/src/scene_check.cpp ${V}/src/scene_rrt.cpp ${V}/src/scene_geom.cpp
  ${V}/src/scene_read.cpp)
target_include_directories(crp_scene_check PUBLIC ${V}/include)
target_include_directories(crp_scene_check SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(crp_scene_check PUBLIC crp_common PRIVATE nlohmann_json::nlohmann_json ${OMPL_LIBRARIES})
