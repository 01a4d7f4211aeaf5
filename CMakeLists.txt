# crp: a combinatorial reduction and verification toolkit for the clutter
# removal problem (Tang & Yu, "Taming Combinatorial Challenges in Clutter
# Removal"). This file wires the modules together; each module owns its own
# CMakeLists.txt. CGAL is confined to geometry/ .cpp files (compile cost).
cmake_minimum_required(VERSION 3.20)
project(crp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CRP_BUILD_TESTS "Build the Catch2 test suite" ON)

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(cryptominisat5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_compile_options(-Wall -Wextra)

# Header-only bits every module may use (error types).
add_library(crp_common INTERFACE)
target_include_directories(crp_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/include)

add_subdirectory(sequencing)
add_subdirectory(instances)
add_subdirectory(verify)
add_subdirectory(reduction)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/CMakeLists.txt)
  add_subdirectory(geometry)
endif()
add_subdirectory(cli)

if(CRP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
