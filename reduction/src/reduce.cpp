// The reduction MPSAT -> crp-abstract (paper Section 4.2 variable gadget,
// 4.3 clause gadget, 4.4 / Fig. 6 assembly; numbers from Lemma 1 and
// Theorem 1; two exits from Corollary 1) and its two certificates: the plan
// of Lemma 1's proof for a satisfying assignment, and the assignment read
// back from any plan ("which literal objects went before the cap", proof of
// Theorem 1). docs/reduction.md gives the object table and the inequalities.
// reduce() runs the paper's stages in order: normalisation, the layout
// (layout.hpp: embedding and object indices), the variable gadgets (4.2),
// the clause gadgets (4.3), the assembly (4.4: exits, cap, grays), then the
// claims (Lemma 1's bound, the threshold T, the UNSAT gap, the warnings).
#include <crp/reduction.hpp>

#include "layout.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace crp::reduction {
namespace {

using nlohmann::json;
using detail::Layout;
using detail::var_of_lit;
using detail::layout_of;

// Pure-literal elimination until a fixpoint, then drop unused variables.
// Fills r.encoded, r.var_of, r.clause_of, r.forced, r.used.
void normalise(Reduced& r, bool eliminate) {
  const mpsat::Formula& f = r.input;
  const int N = f.num_vars;
  r.forced.assign(N + 1, 0);
  r.used.assign(N + 1, false);
  for (const auto& c : f.clauses)
    for (int l : c) r.used[var_of_lit(l)] = true;
  std::vector<bool> alive(f.clauses.size(), true);
  if (eliminate) {
    bool changed = true;
    while (changed) {
      changed = false;
      std::vector<int> pos(N + 1, 0), neg(N + 1, 0);
      for (std::size_t j = 0; j < f.clauses.size(); ++j)
        if (alive[j])
          for (int l : f.clauses[j]) (l > 0 ? pos : neg)[var_of_lit(l)]++;
      for (int v = 1; v <= N; ++v) {
        if (r.forced[v] != 0 || (pos[v] > 0) == (neg[v] > 0)) continue;
        const int lit = pos[v] > 0 ? v : -v;
        r.forced[v] = pos[v] > 0 ? 1 : -1;
        for (std::size_t j = 0; j < f.clauses.size(); ++j)
          if (alive[j] && std::find(f.clauses[j].begin(), f.clauses[j].end(), lit) != f.clauses[j].end())
            alive[j] = false;
        changed = true;
      }
    }
  }
  std::vector<bool> keep(N + 1, !eliminate);
  if (eliminate)
    for (std::size_t j = 0; j < f.clauses.size(); ++j)
      if (alive[j])
        for (int l : f.clauses[j]) keep[var_of_lit(l)] = true;
  std::vector<int> order = f.order;
  if (order.empty())
    for (int v = 1; v <= N; ++v) order.push_back(v);
  std::vector<int> enc(N + 1, 0);
  r.var_of.assign(1, 0);
  for (int v : order)
    if (keep[v]) {
      r.var_of.push_back(v);
      enc[v] = static_cast<int>(r.var_of.size()) - 1;
    }
  r.encoded = mpsat::Formula{};
  r.encoded.num_vars = static_cast<int>(r.var_of.size()) - 1;
  for (int i = 1; i <= r.encoded.num_vars; ++i) r.encoded.order.push_back(i);
  r.clause_of.clear();
  for (std::size_t j = 0; j < f.clauses.size(); ++j) {
    if (!alive[j]) continue;
    std::vector<int> c;
    for (int l : f.clauses[j]) c.push_back(l > 0 ? enc[l] : -enc[-l]);
    r.encoded.clauses.push_back(c);
    r.clause_of.push_back(static_cast<int>(j));
  }
}

Option opt(int enter, int leave, double cost, std::vector<int> req) {
  Option o;
  o.enter = enter;
  o.leave = leave;
  o.cost = cost;
  o.requires_ = std::move(req);
  return o;
}

double largest_power_of_two_at_most(double x) {
  int e = 0;
  std::frexp(x, &e);  // x = m * 2^e, m in [0.5, 1)
  return std::ldexp(1.0, e - 1);
}

bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

std::string role_name(Role r) {
  switch (r) {
    case Role::green: return "green";
    case Role::orange: return "orange";
    case Role::purple: return "purple";
    case Role::lime: return "lime";
    case Role::yellow: return "yellow";
    case Role::clause: return "clause";
    case Role::cap: return "cap";
    case Role::gray_left: return "gray-left";
    case Role::gray_right: return "gray-right";
  }
  return "?";
}

bool satisfies(const mpsat::Formula& f, const std::vector<bool>& a) {
  for (const auto& c : f.clauses) {
    bool ok = false;
    for (int l : c) {
      const int v = var_of_lit(l);
      if (v < static_cast<int>(a.size()) && a[v] == (l > 0)) ok = true;
    }
    if (!ok) return false;
  }
  return true;
}

namespace {

// The numbers every gadget reads (Section 4.2-4.4, Lemma 1): the weights,
// W = w1 + w2 (the travel between M and a side exit), the exit indices
// (with two exits, L = R = S) and whether the extra options are listed.
struct Numbers {
  double w1, w2, eps, W;
  int M, L, R;
  bool extras;
};

// Refuses what no construction can use (the checks reduce() documents).
void check_params(const mpsat::Formula& f, const Params& p) {
  mpsat::validate(f);
  if (p.exits != 2 && p.exits != 3)
    throw UsageError("reduce: --exits must be 3 (Theorem 1) or 2 (Corollary 1), got " + std::to_string(p.exits));
  for (auto [name, x] : {std::pair{"w1", p.w1}, {"w2", p.w2}, {"eps", p.eps}})
    if (!std::isfinite(x)) throw UsageError(std::string("reduce: --") + name + " must be a finite number");
}

// The defaults of Params (w1 = 1, w2 = 4 (n + 2) w1, eps the largest power
// of two <= w1 / (4 K')) for n variable gadgets and `objects` objects.
Params with_defaults(Params p, int n, int objects) {
  if (p.w1 <= 0) p.w1 = 1.0;
  if (p.w2 <= 0) p.w2 = 4.0 * (n + 2) * p.w1;
  if (p.eps <= 0) p.eps = largest_power_of_two_at_most(p.w1 / (4.0 * objects));
  return p;
}

Numbers numbers_of(const Params& p) {
  return {p.w1, p.w2, p.eps, p.w1 + p.w2, 0, 1, p.exits == 3 ? 2 : 1, p.extras};
}

std::string input_clause_name(const Reduced& r, int j) { return "c" + std::to_string(r.clause_of[j] + 1); }
std::string input_var_name(const Reduced& r, int i) { return std::to_string(r.var_of[i]); }

// Section 4.4, Fig. 6: the exits M, L, R (or M, S with Corollary 1's two
// exits) and their travel, W between M and a side, 2 W across.
void place_exits(Instance& inst, const Params& p, double W) {
  inst.name = "crp-reduction";
  if (p.exits == 3) {
    inst.exits = {"M", "L", "R"};
    inst.exit_travel = {{0, W, W}, {W, 0, 2 * W}, {W, 2 * W, 0}};
  } else {
    inst.exits = {"M", "S"};
    inst.exit_travel = {{0, W}, {W, 0}};
  }
  inst.start = 0;
}

// Section 4.2: the variable gadget of encoded variable i. G_i (true) and
// O_i (false) are each freed at the outer end for 2 w1, or at the lowest
// part for 2 eps once the lowest lime (G_i) / yellow (O_i) is gone; P_i
// waits for either of them.
void variable_gadget(Reduced& r, const Layout& lay, const Numbers& z, int i) {
  Instance& inst = r.instance;
  const int v = r.var_of[i];
  for (bool pos : {true, false}) {
    const int k = pos ? r.green[i] : r.orange[i];
    const int side = pos ? z.L : z.R;
    Object& o = inst.objects[k];
    o.name = (pos ? "G" : "O") + input_var_name(r, i);
    r.pieces[k] = {pos ? Role::green : Role::orange, v, -1};
    o.options.push_back(opt(z.M, z.M, 2 * z.w1, {}));  // 0: outer end, free
    const int low = lay.lowest(i, pos);
    // 1: lowest part, once the lowest lime/yellow is gone. With none (paper
    // reading, pure or unused variable) it is free from the start.
    o.options.push_back(opt(z.M, z.M, 2 * z.eps, low >= 0 ? std::vector<int>{low} : std::vector<int>{}));
    if (z.extras) {  // outer end from the side exit, once the cap is gone
      o.options.push_back(opt(z.M, side, z.W + 2 * z.eps, {r.cap}));
      o.options.push_back(opt(side, z.M, z.W + 2 * z.eps, {r.cap}));
      o.options.push_back(opt(side, side, 2 * z.w2 + 2 * z.eps, {r.cap}));
    }
  }
  Object& pu = inst.objects[r.purple[i]];
  pu.name = "P" + input_var_name(r, i);
  r.pieces[r.purple[i]] = {Role::purple, v, -1};
  pu.options.push_back(opt(z.M, z.M, 2 * z.eps, {r.green[i]}));
  pu.options.push_back(opt(z.M, z.M, 2 * z.eps, {r.orange[i]}));
}

// Section 4.3: the clause gadget of encoded clause j. Each lime (positive
// clause, side L) or yellow (negative, side R) connection is freed at its
// inner end once its literal object is gone, or at its outer end once the
// clause object is gone; the clause object's thin handle is exposed by any
// one of its connections. The side-exit options need the cap gone.
void clause_gadget(Reduced& r, const Layout& lay, const Numbers& z, int j) {
  Instance& inst = r.instance;
  const bool pos = lay.positive[j];
  const int side = pos ? z.L : z.R;
  const int cl = lay.clause_obj[j];
  for (int l : r.encoded.clauses[j]) {
    const int i = var_of_lit(l);
    const int k = lay.conn.at({i, j});
    const int lit_obj = pos ? r.green[i] : r.orange[i];
    Object& o = inst.objects[k];
    o.name = std::string(pos ? "lime" : "yellow") + " x" + input_var_name(r, i) + "->" + input_clause_name(r, j);
    r.pieces[k] = {pos ? Role::lime : Role::yellow, r.var_of[i], r.clause_of[j]};
    o.options.push_back(opt(z.M, z.M, 2 * z.eps, {lit_obj}));          // 0: inner end
    o.options.push_back(opt(z.M, z.M, 2 * z.W, {cl}));                 // 1: outer end from M
    o.options.push_back(opt(side, side, 2 * z.eps, {cl, r.cap}));      // 2: outer end from the side
    if (z.extras) {
      o.options.push_back(opt(side, z.M, z.W + 2 * z.eps, {lit_obj, r.cap}));
      o.options.push_back(opt(z.M, side, z.W + 2 * z.eps, {cl, r.cap}));
    }
  }
  Object& b = inst.objects[cl];
  b.name = "clause " + input_clause_name(r, j);
  r.pieces[cl] = {Role::clause, 0, r.clause_of[j]};
  for (int l : lay.conns_of_clause[j]) {  // thin handle exposed by any one of its connections
    b.options.push_back(opt(z.M, z.M, 2 * z.W, {l}));
    b.options.push_back(opt(side, side, 2 * z.eps, {l, r.cap}));
    if (z.extras) {
      b.options.push_back(opt(z.M, side, z.W + 2 * z.eps, {l, r.cap}));
      b.options.push_back(opt(side, z.M, z.W + 2 * z.eps, {l, r.cap}));
    }
  }
}

// Section 4.4, Fig. 6: the black cap around everything (its inner handle
// needs every purple gone; from the side exits it costs 2 W) and the two
// grays below, which wait for the lowest-placed clause of their side (or,
// with GrayRule::all, for every clause of that side).
void cap_and_grays(Reduced& r, const Layout& lay, const Numbers& z) {
  Instance& inst = r.instance;
  Object& c = inst.objects[r.cap];
  c.name = "cap";
  r.pieces[r.cap] = {Role::cap, 0, -1};
  std::vector<int> ps;
  for (int i = 1; i <= r.n; ++i) ps.push_back(r.purple[i]);
  c.options.push_back(opt(z.M, z.M, 2 * z.eps, ps));  // 0: inner handle
  if (r.params.exits == 3) {
    for (int a : {z.L, z.R})
      for (int b : {z.L, z.R}) c.options.push_back(opt(a, b, 2 * z.W, {}));
  } else {
    c.options.push_back(opt(z.L, z.L, 2 * z.W, {}));
  }
  for (bool pos : {true, false}) {
    const int k = pos ? lay.gray_left : lay.gray_right;
    Object& g = inst.objects[k];
    g.name = pos ? "gray-left" : "gray-right";
    r.pieces[k] = {pos ? Role::gray_left : Role::gray_right, 0, -1};
    std::vector<int> req;
    if (r.params.gray == GrayRule::all) {
      for (int j = 0; j < r.m; ++j)
        if (lay.positive[j] == pos) req.push_back(lay.clause_obj[j]);
    } else if (const int j = lay.lowest_clause(pos); j >= 0) {
      req.push_back(lay.clause_obj[j]);
    }
    g.options.push_back(opt(z.M, z.M, 2 * z.eps, req));
  }
}

// Each object's "extra": its role, and the input variable / clause it stands for.
void tag_roles(Reduced& r) {
  for (std::size_t k = 0; k < r.instance.objects.size(); ++k) {
    json& e = r.instance.objects[k].extra;
    e["role"] = role_name(r.pieces[k].role);
    if (r.pieces[k].var) e["var"] = r.pieces[k].var;
    if (r.pieces[k].clause >= 0) e["clause"] = "c" + std::to_string(r.pieces[k].clause + 1);
  }
}

// The claims (docs/reduction.md): Lemma 1's bound, the eps budget 2 eps K,
// the threshold T = bound + budget, the UNSAT gap, and the inequalities of
// the proof that the chosen numbers violate (as warnings).
void claims(Reduced& r, const Numbers& z) {
  const int n = r.n;
  const double w1 = z.w1, w2 = z.w2, eps = z.eps, W = z.W;
  r.bound = r.params.exits == 3 ? (2.0 * n + 4) * w1 + 4 * w2 : (2.0 * n + 2) * w1 + 2 * w2;
  r.eps_removals = static_cast<int>(r.instance.objects.size()) - n;
  const double budget = 2 * eps * r.eps_removals;
  r.threshold = r.bound + budget;
  // Cheapest ways an UNSAT plan can pay for the missing clause (docs):
  // one more literal object (2 w1), the outer cap (2 W - 2 n w1 above the
  // bound), or one more trip between M and a side exit (W).
  const double gap_outer = 2 * W - 2.0 * n * w1;
  r.unsat_gap = std::min({2 * w1, gap_outer, W}) - budget;
  if (!(w2 > (n - 1) * w1))
    r.warnings.push_back("w2 <= (n-1) w1: the outer-cap tour 6(w1+w2) undercuts the Lemma 1 bound");
  if (!(gap_outer >= 2 * w1))
    r.warnings.push_back("w2 < n w1: the outer-cap tour lies within 2 w1 of the bound");
  if (!(r.unsat_gap > 0))
    r.warnings.push_back("the eps budget 2 eps K = " + std::to_string(budget) +
                         " is not below the UNSAT gap; the threshold does not separate");
  if (!(eps > 0) || !(w1 > 0) || !(w2 > 0) || !finite_nonneg(eps))
    throw UsageError("reduce: w1, w2 and eps must be positive");
}

// The instance's meta block: how it was built, the numbers and the claims.
void write_meta(Reduced& r, const mpsat::Formula& f) {
  const Params& P = r.params;
  json& meta = r.instance.meta;
  meta["generator"] = "crp reduce (paper Section 4, Theorem 1 / Corollary 1)";
  meta["construction"] = P.construction == Construction::normalised ? "normalised" : "paper";
  meta["gray_rule"] = P.gray == GrayRule::lowest ? "lowest" : "all";
  meta["extras"] = P.extras;
  meta["exits"] = P.exits;
  meta["vars"] = r.n;
  meta["clauses"] = r.m;
  meta["input_vars"] = f.num_vars;
  meta["input_clauses"] = f.clauses.size();
  meta["formula"] = mpsat::to_dimacs(f);
  json elim = json::array();
  for (int v = 1; v <= f.num_vars; ++v) {
    if (r.forced[v] != 0) elim.push_back({{"var", v}, {"value", r.forced[v] > 0}, {"why", "pure"}});
    else if (!r.used[v]) elim.push_back({{"var", v}, {"value", false}, {"why", "unused"}});
  }
  meta["eliminated"] = elim;
  meta["w1"] = P.w1;
  meta["w2"] = P.w2;
  meta["eps"] = P.eps;
  meta["bound"] = r.bound;
  meta["eps_removals"] = r.eps_removals;
  meta["threshold"] = r.threshold;
  meta["unsat_gap"] = r.unsat_gap;
  meta["claim"] = "formula satisfiable <=> optimum <= threshold; unsatisfiable => optimum >= threshold + unsat_gap";
  meta["decode"] = "x_v = true iff G_v is removed before the cap";
  if (!r.warnings.empty()) meta["warnings"] = r.warnings;
}

}  // namespace

Layout detail::layout_of(const mpsat::Formula& F) {
  Layout lay;
  const int n = lay.n = F.num_vars;
  const int m = lay.m = static_cast<int>(F.clauses.size());
  // Embedding (leg orders decide the lowest lime/yellow of each variable).
  if (n > 0) lay.emb = mpsat::embed(F);
  else {
    lay.emb.pos_legs.assign(1, {});
    lay.emb.neg_legs.assign(1, {});
  }
  lay.positive.resize(m);
  for (int j = 0; j < m; ++j) lay.positive[j] = F.clauses[j].front() > 0;
  int next = 0;
  lay.green.assign(n + 1, -1);
  lay.orange.assign(n + 1, -1);
  lay.purple.assign(n + 1, -1);
  for (int i = 1; i <= n; ++i) {
    lay.green[i] = next++;
    lay.orange[i] = next++;
    lay.purple[i] = next++;
  }
  lay.conns_of_clause.resize(m);
  for (int j = 0; j < m; ++j)
    for (int l : F.clauses[j]) {
      lay.conn[{var_of_lit(l), j}] = next;
      lay.conns_of_clause[j].push_back(next++);
    }
  lay.clause_obj.resize(m);
  for (int j = 0; j < m; ++j) lay.clause_obj[j] = next++;
  lay.cap = next++;
  lay.gray_left = next++;
  lay.gray_right = next++;
  lay.objects = next;
  return lay;
}

Reduced reduce(const mpsat::Formula& f, const Params& p_in) {
  check_params(f, p_in);
  Reduced r;
  r.input = f;
  normalise(r, p_in.construction == Construction::normalised);
  const Layout lay = layout_of(r.encoded);
  r.n = lay.n;
  r.m = lay.m;
  r.green = lay.green;
  r.orange = lay.orange;
  r.purple = lay.purple;
  r.cap = lay.cap;
  r.params = with_defaults(p_in, lay.n, lay.objects);
  const Numbers z = numbers_of(r.params);

  place_exits(r.instance, r.params, z.W);
  r.instance.objects.resize(lay.objects);
  r.pieces.resize(lay.objects);
  for (int i = 1; i <= r.n; ++i) variable_gadget(r, lay, z, i);
  for (int j = 0; j < r.m; ++j) clause_gadget(r, lay, z, j);
  cap_and_grays(r, lay, z);
  tag_roles(r);

  claims(r, z);
  write_meta(r, f);
  return r;
}

// ------------------------------------------------------------ forward ---

namespace {

struct Walker {
  const Reduced& r;
  std::vector<bool> removed;
  int at;
  std::vector<Step> steps;
  explicit Walker(const Reduced& red)
      : r(red), removed(red.instance.objects.size(), false), at(red.instance.start) {}
  bool ready(int k, int o) const {
    for (int q : r.instance.objects[k].options[o].requires_)
      if (!removed[q]) return false;
    return true;
  }
  void take(int k, int o) {
    const Option& op = r.instance.objects[k].options[o];
    if (removed[k] || !ready(k, o))
      throw std::logic_error("forward plan: option " + std::to_string(o) + " of " + r.instance.objects[k].name +
                             " is not available");
    Step s;
    s.object = k;
    s.option = o;
    s.enter = op.enter;
    s.leave = op.leave;
    s.cost = r.instance.exit_travel[at][op.enter] + op.cost;
    steps.push_back(s);
    removed[k] = true;
    at = op.leave;
  }
  // The first option of k entering and leaving at `exit` that is ready.
  bool take_at(int k, int exit) {
    const auto& opts = r.instance.objects[k].options;
    for (std::size_t o = 0; o < opts.size(); ++o)
      if (opts[o].enter == exit && opts[o].leave == exit && opts[o].cost < r.params.w1 && ready(k, int(o))) {
        take(k, int(o));
        return true;
      }
    return false;
  }
};

}  // namespace

std::vector<Step> forward_plan(const Reduced& r, const std::vector<bool>& a) {
  const int N = r.input.num_vars;
  if (static_cast<int>(a.size()) != N + 1)
    throw InputError("assignment has " + std::to_string(static_cast<int>(a.size()) - 1) + " values, the formula has " +
                     std::to_string(N) + " variables");
  for (std::size_t j = 0; j < r.input.clauses.size(); ++j) {
    bool ok = false;
    for (int l : r.input.clauses[j]) ok = ok || a[var_of_lit(l)] == (l > 0);
    if (!ok) throw InputError("assignment does not satisfy clause c" + std::to_string(j + 1));
  }
  Walker w(r);
  const int n = r.n;
  const int M = 0, L = 1, R = r.params.exits == 3 ? 2 : 1;
  std::vector<bool> val(n + 1);
  for (int i = 1; i <= n; ++i) val[i] = a[r.var_of[i]];
  // 1. one literal object per variable, 2 w1 each.
  for (int i = 1; i <= n; ++i) w.take(val[i] ? r.green[i] : r.orange[i], 0);
  // 2. purples, then the inner ends of the connections under removed literals.
  for (int i = 1; i <= n; ++i) w.take(r.purple[i], val[i] ? 0 : 1);
  const int K = static_cast<int>(r.instance.objects.size());
  for (int k = 0; k < K; ++k) {
    const Piece& pc = r.pieces[k];
    if ((pc.role == Role::lime || pc.role == Role::yellow) && !w.removed[k] && w.ready(k, 0)) w.take(k, 0);
  }
  // 3. the cap through its inner handle.
  w.take(r.cap, 0);
  // 4. each side: clauses first (a connection of each is gone), then leftovers.
  for (int side : (L == R ? std::vector<int>{L} : std::vector<int>{L, R})) {
    for (bool clauses_pass : {true, false})
      for (int k = 0; k < K; ++k) {
        const Piece& pc = r.pieces[k];
        if (w.removed[k]) continue;
        const bool want = clauses_pass ? pc.role == Role::clause
                                       : (pc.role == Role::lime || pc.role == Role::yellow);
        if (!want) continue;
        const bool on_side = [&] {
          if (L == R) return true;
          if (pc.role == Role::lime) return side == L;
          if (pc.role == Role::yellow) return side == R;
          // a clause: its side is the side of its connections
          const auto& o0 = r.instance.objects[k].options;
          return o0.size() > 1 && o0[1].enter == side;
        }();
        if (!on_side) continue;
        if (!w.take_at(k, side))
          throw std::logic_error("forward plan: " + r.instance.objects[k].name + " is stuck at " +
                                 r.instance.exits[side]);
      }
  }
  // 5. back in the middle: the other literal objects (lowest part), grays.
  for (int i = 1; i <= n; ++i) w.take(val[i] ? r.orange[i] : r.green[i], 1);
  for (int k = 0; k < K; ++k)
    if (!w.removed[k]) w.take(k, 0);
  (void)M;
  return w.steps;
}

// ------------------------------------------------------------ backward ---

Decoded decode_set(const Reduced& r, const std::vector<bool>& before) {
  Decoded d;
  const int N = r.input.num_vars;
  d.assignment.assign(N + 1, false);
  for (int v = 1; v <= N; ++v)
    if (r.forced[v] != 0) d.assignment[v] = r.forced[v] > 0;
  for (int i = 1; i <= r.n; ++i) {
    const bool g = before[r.green[i]], o = before[r.orange[i]];
    d.assignment[r.var_of[i]] = g;
    if (g == o) d.exactly_one = false;
  }
  return d;
}

Decoded decode(const Reduced& r, const std::vector<Step>& steps) {
  std::vector<bool> before(r.instance.objects.size(), false);
  bool cap = false;
  for (const Step& s : steps) {
    if (s.object == r.cap) {
      cap = true;
      break;
    }
    before[s.object] = true;
  }
  Decoded d = decode_set(r, before);
  d.cap_removed = cap;
  return d;
}

std::string plan_json_text(const Reduced& r, const std::vector<Step>& steps, const std::string& solver) {
  json p;
  p["format"] = "crp-plan";
  p["version"] = 1;
  p["instance"] = r.instance.name;
  p["solver"] = solver;
  p["params"] = json::object();
  p["seed"] = 0;
  p["status"] = "feasible";
  double total = 0.0;
  json st = json::array();
  for (const Step& s : steps) {
    total += s.cost;
    st.push_back({{"object", r.instance.objects[s.object].name},
                  {"option", s.option},
                  {"enter", r.instance.exits[s.enter]},
                  {"leave", r.instance.exits[s.leave]},
                  {"cost", s.cost}});
  }
  p["cost"] = total;
  p["time_s"] = 0.0;
  p["expanded"] = 0;
  p["steps"] = st;
  return p.dump(1);
}

}  // namespace crp::reduction
