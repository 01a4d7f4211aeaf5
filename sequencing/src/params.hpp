// Typed solver configurations (docs/solvers.md, docs/heuristics.md): each
// solver declares a config struct whose default member initialisers are its
// parameters' defaults, and one table of {name, member, range, help}. From
// that single declaration come the registry's ParamSpec list (what
// `crp solvers` prints), the `--solver name:k=v` checks of
// parse_solver_spec, the plan's `params`, and the typed config the solver
// reads. Not a public header.
#pragma once

#include <crp/solver.hpp>

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace crp::kit {

// One declared parameter of config C.
template <class C>
struct Param {
  ParamSpec spec;                          // default taken from C{}
  std::function<void(C&, double)> set;     // stores a checked value
  std::function<double(const C&)> get;     // reads it back as a number
};

template <class C>
using ParamTable = std::vector<Param<C>>;

// Declares member `field` of C as parameter `name` in [lo, hi]. Integral
// members (bool, int, ...) are integer parameters; bool reads v != 0.
template <class C, class T>
Param<C> param(T C::*field, std::string name, double lo, double hi, std::string help) {
  static_assert(std::is_arithmetic_v<T>, "solver parameters are numbers");
  Param<C> p;
  p.spec = ParamSpec{std::move(name), !std::is_floating_point_v<T>, static_cast<double>(C{}.*field), lo, hi,
                     std::move(help)};
  p.set = [field](C& c, double v) {
    if constexpr (std::is_same_v<T, bool>) c.*field = v != 0.0;
    else c.*field = static_cast<T>(v);
  };
  p.get = [field](const C& c) { return static_cast<double>(c.*field); };
  return p;
}

// Declares integral member `field` of C as a named choice among `names`
// (stored as the index of the name; the default is C{}'s index).
template <class C, class T>
Param<C> choice(T C::*field, std::string name, std::vector<std::string> names, std::string help) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>, "a choice is stored as an index");
  Param<C> p = param(field, std::move(name), 0, static_cast<double>(names.size()) - 1, std::move(help));
  p.spec.choices = std::move(names);
  return p;
}

template <class C>
std::vector<ParamSpec> param_specs(const ParamTable<C>& table) {
  std::vector<ParamSpec> out;
  for (const auto& p : table) out.push_back(p.spec);
  return out;
}

// The typed config for `values` (parse_solver_spec fills every declared
// parameter; one that is missing keeps its default).
template <class C>
C read_config(const ParamTable<C>& table, const ParamValues& values) {
  C c{};
  for (const auto& p : table)
    if (auto it = values.find(p.spec.name); it != values.end()) p.set(c, it->second);
  return c;
}

// A registry entry whose run function receives the typed config.
template <class C>
SolverInfo make_solver(std::string name, bool exact, std::string summary, ParamTable<C> table,
                       Result (*run)(const Problem&, const C&, const RunOptions&)) {
  SolverInfo info;
  info.name = std::move(name);
  info.exact = exact;
  info.summary = std::move(summary);
  info.params = param_specs(table);
  info.run = [table = std::move(table), run](const Problem& p, const ParamValues& v, const RunOptions& o) {
    return run(p, read_config(table, v), o);
  };
  return info;
}

}  // namespace crp::kit
