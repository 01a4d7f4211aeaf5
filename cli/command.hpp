// The crp binary is a thin shell over the libraries. Each cli/cmd_*.cpp file
// registers its subcommands here through a static Registrar, so modules can
// add commands without touching main.cpp. Handlers return the process exit
// code; crp::InputError -> 3 and crp::UsageError -> 2 are mapped in main.cpp.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace crp::cli {

// Called once with the root app; it adds subcommands and sets, for each,
// a callback that stores the exit code into `*exit_code`.
using CommandAdder = std::function<void(CLI::App& root, int* exit_code)>;

std::vector<CommandAdder>& command_adders();

struct Registrar {
  explicit Registrar(CommandAdder adder) { command_adders().push_back(std::move(adder)); }
};

}  // namespace crp::cli
