# crp: a combinatorial reduction and verification toolkit for the clutter
# removal problem (Tang & Yu, "Taming Combinatorial Challenges in Clutter
# Removal"). This file wires the modules together in layer order
# (docs/architecture.md); each module owns its CMakeLists.txt and lists its
# sources explicitly. CGAL is confined to geometry/src/cgal_ops.cpp (compile cost).
cmake_minimum_required(VERSION 3.20)
project(crp VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CRP_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CRP_SANITIZE "Build crp's code with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CRP_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(cryptominisat5 REQUIRED)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(ompl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Warnings for crp's own code only (not for the packages' headers).
add_library(crp_warnings INTERFACE)
target_compile_options(crp_warnings INTERFACE -Wall -Wextra)

# Sanitizers (docs/testing.md): every crp target links crp_common, so the
# flags reach every library, test and binary of the project; the suppression
# files in tests/sanitize/ list what lies in the packages' own code.
add_library(crp_sanitize INTERFACE)
if(CRP_SANITIZE OR CRP_FUZZ)
  set(CRP_SAN_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer)
  if(CRP_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "CRP_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
    endif()
    list(APPEND CRP_SAN_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  target_compile_options(crp_sanitize INTERFACE ${CRP_SAN_FLAGS})
  target_link_options(crp_sanitize INTERFACE ${CRP_SAN_FLAGS})
endif()

# Header-only error types and exit codes every module may use.
add_library(crp_common INTERFACE)
target_include_directories(crp_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(crp_common INTERFACE crp_warnings crp_sanitize nlohmann_json::nlohmann_json)

add_subdirectory(instances)   # data layer: crp_model, crp_mpsat
add_subdirectory(sequencing)  # the Problem oracle and the solvers
add_subdirectory(geometry)    # scenes and their oracle (CGAL, Boost.Graph, Cairo)
add_subdirectory(reduction)   # MPSAT -> gadget instances (data only)
add_subdirectory(verify)      # the checkers and the reduction verifier
add_subdirectory(bench)       # the benchmark harnesses (crp_bench)
add_subdirectory(cli)         # the thin `crp` binary

if(CRP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
