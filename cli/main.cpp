// Entry point of the `crp` binary: the ordered command table, `--version`,
// and the mapping of errors to the exit codes of crp/error.hpp
// (docs/formats.md#exit-codes).
#include "command.hpp"
#include "output.hpp"

#include <crp/error.hpp>

#include <exception>
#include <iostream>
#include <new>
#include <string>

namespace {

using AddCommand = void (*)(CLI::App& root, int* exit_code);

// The commands in the order `crp --help` lists them: the abstract-instance
// contract and its generator first, then the geometry, the reduction and the
// harnesses.
constexpr AddCommand kCommands[] = {
    crp::cli::add_solve,  crp::cli::add_check,  crp::cli::add_solvers, crp::cli::add_export,
    crp::cli::add_gen,    crp::cli::add_scene,  crp::cli::add_render,  crp::cli::add_mpsat,
    crp::cli::add_reduce, crp::cli::add_verify, crp::cli::add_bench,
    crp::cli::add_experiment,
};

// The first command word that names no subcommand ("bogus" in `crp bogus`,
// "scene bogus" in `crp scene bogus`), or "" when the words are all known.
std::string unknown_command(CLI::App& app, int argc, char** argv, std::string* parent) {
  CLI::App* cur = &app;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') break;
    auto subs = cur->get_subcommands([](CLI::App*) { return true; });
    if (subs.empty()) break;
    CLI::App* next = nullptr;
    for (CLI::App* s : subs)
      if (s->check_name(word)) next = s;
    if (!next) {
      *parent = path;
      return path.empty() ? word : path + " " + word;
    }
    path = path.empty() ? word : path + " " + word;
    cur = next;
  }
  return "";
}

int run(int argc, char** argv) {
  CLI::App app{"crp: clutter removal problem toolkit (reduction, solvers, checkers)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("crp ") + CRP_VERSION, "print the version and exit");
  int exit_code = crp::kExitOk;
  for (AddCommand add : kCommands) add(app, &exit_code);
  std::string parent;
  const std::string unknown = unknown_command(app, argc, argv, &parent);
  if (!unknown.empty())
    throw crp::UsageError("unknown command '" + unknown + "' (see crp " + (parent.empty() ? "" : parent + " ") +
                          "--help)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    throw crp::UsageError(e.what());
  }
  crp::cli::check_stdout();
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const crp::UsageError& e) {
    std::cerr << "crp: usage error: " << e.what() << "\n";
    return crp::kExitUsage;
  } catch (const crp::InputError& e) {
    std::cerr << "crp: input error: " << e.what() << "\n";
    return crp::kExitInput;
  } catch (const std::bad_alloc&) {  // outside a solver (those stop at memory-limit): reading, building, writing
    std::cerr << "crp: out of memory (std::bad_alloc): the input is too large for this machine's memory\n";
    return crp::kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "crp: internal error: " << e.what() << "\n";
    return crp::kExitInternal;
  }
}
