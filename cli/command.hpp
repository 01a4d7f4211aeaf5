// The crp binary is a thin shell over the libraries. Each cli/cmd_*.cpp file
// exposes `add_*` functions that add its commands to a parent CLI11 app;
// main.cpp calls them from one ordered table (the order `crp --help` shows).
// Handlers store the process exit code (crp/error.hpp) into `*exit_code`;
// crp::InputError and crp::UsageError are mapped in main.cpp.
#pragma once
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace crp::cli {

// cmd_solve.cpp
void add_solve(CLI::App& root, int* exit_code);     // crp solve
void add_check(CLI::App& root, int* exit_code);     // crp check
void add_solvers(CLI::App& root, int* exit_code);   // crp solvers
void add_export(CLI::App& root, int* exit_code);    // crp export pddl
// The one `solve` verb: `crp solve` and `crp scene solve` (scene_only: the
// file is read as a crp-scene and the plan gets the oracle's statistics).
void add_solve_verb(CLI::App& parent, bool scene_only, int* exit_code);
// `--max-memory` sizes: bytes, or K/M/G/T (binary), at least 1M; UsageError otherwise.
std::uint64_t parse_memory_size(const std::string& text);

// cmd_gen.cpp
void add_gen(CLI::App& root, int* exit_code);       // crp gen abstract

// cmd_scene.cpp
void add_render(CLI::App& root, int* exit_code);    // crp render (alias of crp scene render)
void add_scene(CLI::App& root, int* exit_code);     // crp scene solve|gen|import|info|render|bench
// cmd_scene_bench.cpp
void add_scene_bench(CLI::App& scene, int* exit_code);

// cmd_mpsat.cpp, cmd_reduce.cpp, cmd_verify.cpp, cmd_bench.cpp
void add_mpsat(CLI::App& root, int* exit_code);
void add_reduce(CLI::App& root, int* exit_code);
void add_verify(CLI::App& root, int* exit_code);
void add_bench(CLI::App& root, int* exit_code);
// cmd_experiment.cpp
void add_experiment(CLI::App& root, int* exit_code);  // crp experiment fig11|fig12|fig13|badcase|merge

}  // namespace crp::cli
