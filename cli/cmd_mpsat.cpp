// `crp mpsat check|solve|gen|render|enum`: the command line of the MPSAT
// module (shared spec mpsat.md; paper Section 4.1). Thin shell over
// crp_mpsat (files, validation, embedding, generators, enumerator, drawing)
// and crp_sat (CryptoMiniSat ground truth). Exit codes: 0 ok, 2 usage,
// 3 invalid input; solve prints SAT-competition lines and exits 10 (SAT)
// or 20 (UNSAT) (kExitSat, kExitUnsat of crp/error.hpp).
#include "command.hpp"
#include "output.hpp"

#include <crp/error.hpp>
#include <crp/mpsat.hpp>
#include <crp/sat.hpp>

#include <filesystem>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>

namespace crp::cli {
namespace {

mpsat::Formula load(const std::string& path) {
  if (path == "-") {
    std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    return mpsat::parse(text, "<stdin>");
  }
  return mpsat::read_file(path);
}

std::string model_lines(const std::vector<bool>& model, int n) {
  // SAT-competition value lines, at most ~78 characters each.
  std::string out, line = "v";
  for (int v = 1; v <= n; ++v) {
    std::string lit = model[v] ? " " : " -";
    lit += std::to_string(v);
    if (line.size() + lit.size() > 78) {
      out += line + "\n";
      line = "v";
    }
    line += lit;
  }
  return out + line + " 0\n";
}

std::vector<double> parse_mix(const std::string& s) {
  std::vector<double> mix;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      mix.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError("--mix: '" + item + "' is not a number (expected p1,p2,p3)");
    }
  }
  if (mix.size() != 3) throw UsageError("--mix: expected three weights p1,p2,p3 for clause sizes 1,2,3, got '" + s + "'");
  for (double p : mix)
    if (!(p >= 0)) throw UsageError("--mix: weights must be >= 0, got '" + s + "'");
  if (!(mix[0] + mix[1] + mix[2] > 0)) throw UsageError("--mix: at least one weight must be positive");
  return mix;
}

void add_mpsat_check(CLI::App* mp, int* exit_code) {
  {
    auto* c = mp->add_subcommand("check", "validate an MPSAT file (exit 0 valid, 3 invalid)");
    auto file = std::make_shared<std::string>();
    c->add_option("FILE", *file, "DIMACS file with optional 'c mpsat-order' line ('-' = stdin)")->required();
    c->callback([file, exit_code] {
      const auto f = load(*file);
      int pos = 0;
      for (const auto& cl : f.clauses) pos += cl[0] > 0;
      std::cout << "valid MPSAT: " << f.num_vars << " variables, " << f.clauses.size() << " clauses (" << pos
                << " positive, " << f.clauses.size() - pos << " negative)\n";
      *exit_code = kExitOk;
    });
  }
}

void add_mpsat_solve(CLI::App* mp, int* exit_code) {
  {
    auto* c = mp->add_subcommand("solve", "decide satisfiability with CryptoMiniSat (exit 10 SAT, 20 UNSAT, 3 invalid)");
    auto file = std::make_shared<std::string>();
    c->add_option("FILE", *file, "MPSAT file ('-' = stdin)")->required();
    c->callback([file, exit_code] {
      const auto f = load(*file);
      const auto a = sat::solve(f.num_vars, f.clauses);
      if (a.satisfiable) {
        std::cout << "s SATISFIABLE\n" << model_lines(a.model, f.num_vars);
        *exit_code = kExitSat;
      } else {
        std::cout << "s UNSATISFIABLE\n";
        *exit_code = kExitUnsat;
      }
    });
  }
}

void add_mpsat_gen(CLI::App* mp, int* exit_code) {
  {
    auto* c = mp->add_subcommand("gen", "write a random valid MPSAT formula with its order line");
    struct Opts {
      int vars = 0, clauses = 0, window = 0;
      std::uint64_t seed = 0;
      std::string mix = "0.1,0.3,0.6", out;
      bool planted = false, random_order = false;
    };
    auto o = std::make_shared<Opts>();
    c->add_option("--vars", o->vars, "number of variables (>= 1)")->required()->check(CLI::Range(1, 1000000));
    c->add_option("--clauses", o->clauses, "number of clauses (>= 0)")->required()->check(CLI::Range(0, 10000000));
    c->add_option("--seed", o->seed, "random seed (written into the output)")->required();
    c->add_option("--mix", o->mix, "weights of clause sizes 1,2,3 (normalised)")->capture_default_str();
    c->add_option("--window", o->window, "largest leg distance of a clause in order positions (0 = no limit)")
        ->capture_default_str()
        ->check(CLI::Range(0, 1000000));
    c->add_flag("--planted", o->planted, "satisfiable by construction; the assignment is written as 'c planted ...'");
    c->add_flag("--random-order", o->random_order, "shuffle the variable order line (default: identity)");
    c->add_option("-o,--output", o->out, "output file (default: stdout)");
    c->callback([o, exit_code] {
      const auto mix = parse_mix(o->mix);
      mpsat::GenSpec spec;
      spec.vars = o->vars;
      spec.clauses = o->clauses;
      spec.p1 = mix[0];
      spec.p2 = mix[1];
      spec.p3 = mix[2];
      spec.planted = o->planted;
      spec.seed = o->seed;
      spec.window = o->window;
      spec.random_order = o->random_order;
      mpsat::GenReport rep;
      auto f = mpsat::generate(spec, &rep);
      std::ostringstream settings;
      settings << "mpsat-gen vars=" << o->vars << " clauses=" << o->clauses << " mix=" << o->mix
               << " window=" << o->window << " planted=" << (o->planted ? 1 : 0)
               << " random-order=" << (o->random_order ? 1 : 0) << " seed=" << o->seed << " shrunk=" << rep.shrunk;
      f.comments.push_back(settings.str());
      if (o->planted) {
        std::string line = "planted";
        for (int v = 1; v <= f.num_vars; ++v) line.append(rep.planted[v] ? " " : " -").append(std::to_string(v));
        f.comments.push_back(line);
      }
      write_output(o->out, mpsat::to_dimacs(f));
      if (!o->out.empty() && o->out != "-") std::cerr << "wrote " << o->out << " (seed " << o->seed << ")\n";
      *exit_code = kExitOk;
    });
  }
}

void add_mpsat_render(CLI::App* mp, int* exit_code) {
  {
    auto* c = mp->add_subcommand("render", "draw the embedding as in the paper's Fig. 4 (.svg, .png or .pdf)");
    auto file = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    c->add_option("FILE", *file, "MPSAT file ('-' = stdin)")->required();
    c->add_option("-o,--output", *out, "output drawing: OUT.svg, OUT.png or OUT.pdf")->required();
    c->callback([file, out, exit_code] {
      const auto f = load(*file);
      write_rendered(*out, [&](const std::string& tmp) { mpsat::render(f, tmp); });
      *exit_code = kExitOk;
    });
  }
}

void add_mpsat_enum(CLI::App* mp, int* exit_code) {
  {
    auto* c = mp->add_subcommand("enum", "enumerate every valid formula up to the given sizes and count SAT/UNSAT");
    struct Opts {
      int max_vars = 3, max_clauses = 4;
      std::string dir;
    };
    auto o = std::make_shared<Opts>();
    c->add_option("--max-vars", o->max_vars, "largest variable count")->capture_default_str()->check(CLI::Range(1, 8));
    c->add_option("--max-clauses", o->max_clauses, "largest clause count")->capture_default_str()->check(CLI::Range(0, 12));
    c->add_option("-o,--output-dir", o->dir, "also write every formula as DIR/v<N>-<index>.cnf");
    c->callback([o, exit_code] {
      const auto all = mpsat::enumerate(o->max_vars, o->max_clauses);
      if (!o->dir.empty()) {
        make_directories(o->dir);
      }
      std::map<std::pair<int, std::size_t>, std::pair<long, long>> table;  // (vars, clauses) -> (sat, unsat)
      long index = 0;
      for (const auto& f : all) {
        const bool s = sat::solve(f.num_vars, f.clauses).satisfiable;
        auto& cell = table[{f.num_vars, f.clauses.size()}];
        (s ? cell.first : cell.second)++;
        if (!o->dir.empty())
          write_output(o->dir + "/v" + std::to_string(f.num_vars) + "-" + std::to_string(index) + ".cnf", mpsat::to_dimacs(f));
        ++index;
      }
      std::cout << "vars clauses formulas sat unsat\n";
      long ts = 0, tu = 0;
      for (const auto& [k, v] : table) {
        std::cout << k.first << " " << k.second << " " << v.first + v.second << " " << v.first << " " << v.second << "\n";
        ts += v.first;
        tu += v.second;
      }
      std::cout << "total " << all.size() << " formulas (" << ts << " sat, " << tu << " unsat), max_vars=" << o->max_vars
                << " max_clauses=" << o->max_clauses << "\n";
      *exit_code = kExitOk;
    });
  }
}

}  // namespace

void add_mpsat(CLI::App& root, int* exit_code) {
  auto* mp = root.add_subcommand("mpsat", "monotone planar 3-SAT formulas (paper Section 4.1)");
  mp->require_subcommand(1);
  add_mpsat_check(mp, exit_code);
  add_mpsat_solve(mp, exit_code);
  add_mpsat_gen(mp, exit_code);
  add_mpsat_render(mp, exit_code);
  add_mpsat_enum(mp, exit_code);
}

}  // namespace crp::cli
