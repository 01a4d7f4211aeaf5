# libFuzzer targets for every reader and for plan replay (docs/testing.md).
# Built only with -DCRP_FUZZ=ON and clang; the libraries are instrumented
# through crp_sanitize (address, undefined, fuzzer-no-link). Run one with
#   bash tests/fuzz/run.sh BUILD_DIR TARGET RUNS
# (seed corpus: instances/data; findings become regression tests).
set(CRP_FUZZ_TARGETS abstract mpsat check scene import scene_check)
set(fuzz_abstract_LIBS crp_model)
set(fuzz_mpsat_LIBS crp_mpsat)
set(fuzz_check_LIBS crp_check)
set(fuzz_scene_LIBS crp_geometry)
set(fuzz_import_LIBS crp_geometry)
set(fuzz_scene_check_LIBS crp_scene_check)
foreach(t ${CRP_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE crp_common ${fuzz_${t}_LIBS})
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
