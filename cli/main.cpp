// Entry point of the `crp` binary: builds the CLI11 app from every registered
// command module and maps errors to the documented exit codes
// (0 ok, 1 invalid plan, 2 usage, 3 input error; mpsat solve uses 10/20).
#include "command.hpp"

#include <crp/error.hpp>

#include <exception>
#include <iostream>

namespace crp::cli {
std::vector<CommandAdder>& command_adders() {
  static std::vector<CommandAdder> adders;
  return adders;
}
}  // namespace crp::cli

int main(int argc, char** argv) {
  CLI::App app{"crp: clutter removal problem toolkit (reduction, solvers, checkers)"};
  app.require_subcommand(1);
  int exit_code = 0;
  for (auto& add : crp::cli::command_adders()) add(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "crp: usage error: " << e.what() << "\n";
    return crp::kExitUsage;
  } catch (const crp::UsageError& e) {
    std::cerr << "crp: usage error: " << e.what() << "\n";
    return crp::kExitUsage;
  } catch (const crp::InputError& e) {
    std::cerr << "crp: input error: " << e.what() << "\n";
    return crp::kExitInput;
  } catch (const std::exception& e) {
    std::cerr << "crp: internal error: " << e.what() << "\n";
    return 4;
  }
  return exit_code;
}
