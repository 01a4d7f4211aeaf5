// The per-formula checks of `crp verify reduction` and the shrinker (paper
// Section 4.4: Lemma 1's bound, Theorem 1's "SAT <=> OPT <= T", Corollary 1
// with two exits; docs/reduction.md lists the claims). Ground truth for
// satisfiability is CryptoMiniSat; optima come from the exact solver suite
// and, on small instances, from plan_space(); every certificate plan is
// replayed by crp::check, which shares no code with the solvers.
#include <crp/check.hpp>
#include <crp/sat.hpp>
#include <crp/verify.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

namespace crp::verify {
namespace {

using nlohmann::json;
using reduction::Reduced;

std::string num(double x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

double plan_sum(const std::vector<Step>& s) {
  double t = 0;
  for (const Step& x : s) t += x.cost;
  return t;
}

std::string assignment_text(const std::vector<bool>& a) {
  std::string s;
  for (std::size_t v = 1; v < a.size(); ++v) s += (s.empty() ? "" : " ") + std::string(a[v] ? "" : "-") + std::to_string(v);
  return s;
}

// Deterministic Fisher-Yates (mt19937_64's sequence is fixed by the standard).
template <class T>
void shuffle_det(std::vector<T>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng() % i]);
}

// Solves a copy of `inst` with objects and options shuffled, and maps the
// plan back to the original indices (a tie-breaking variation).
Result solve_shuffled(const Instance& inst, const SolverChoice& ch, const RunOptions& ro, std::mt19937_64& rng) {
  const int N = static_cast<int>(inst.objects.size());
  std::vector<int> perm(N);  // perm[new] = old
  for (int k = 0; k < N; ++k) perm[k] = k;
  shuffle_det(perm, rng);
  std::vector<int> inv(N);
  for (int k = 0; k < N; ++k) inv[perm[k]] = k;
  Instance s = inst;
  std::vector<std::vector<int>> optperm(N);  // optperm[old object][new option] = old option
  for (int k = 0; k < N; ++k) {
    const Object& o = inst.objects[perm[k]];
    std::vector<int> op(o.options.size());
    for (std::size_t i = 0; i < op.size(); ++i) op[i] = static_cast<int>(i);
    shuffle_det(op, rng);
    Object no = o;
    no.options.clear();
    for (int oi : op) {
      Option x = o.options[oi];
      for (int& q : x.requires_) q = inv[q];
      no.options.push_back(x);
    }
    s.objects[k] = no;
    optperm[perm[k]] = op;
  }
  AbstractProblem prob(s);
  Result r = solve(prob, ch, ro);
  for (Step& st : r.steps) {
    const int old = perm[st.object];
    st.option = optperm[old][st.option];
    st.object = old;
  }
  return r;
}

}  // namespace

std::string outcome_name(Outcome o) {
  switch (o) {
    case Outcome::pass: return "pass";
    case Outcome::fail: return "fail";
    case Outcome::unknown: return "unknown";
  }
  return "?";
}

namespace {

// Why a check stopped before the end: a failed claim (with the plan that
// shows it, if any) or an unknown outcome (the exact solver gave up).
struct Stop {
  Outcome outcome = Outcome::fail;
  std::string claim, message;
  std::optional<std::vector<Step>> plan;
};
using Verdict = std::optional<Stop>;

Verdict failed(const std::string& claim, const std::string& msg, const std::vector<Step>* plan = nullptr) {
  Stop s{Outcome::fail, claim, msg, std::nullopt};
  if (plan) s.plan = *plan;
  return s;
}

// Everything the claims of one formula read, and the plans found so far
// (each later decoded by the backward certificate).
struct Claims {
  const mpsat::Formula& f;
  const Options& opt;
  const Reduced& r;
  FormulaCheck& c;
  double T = 0, tol = 0;           // the threshold and the comparison tolerance
  std::string text;                // the reduced instance as crp-abstract text
  Instance back;                   // ... and read back
  std::unique_ptr<AbstractProblem> prob;
  SolverChoice ch;
  RunOptions ro;
  std::vector<std::pair<std::string, std::vector<Step>>> plans;  // (who, plan)
  std::vector<Step> witness;       // a plan <= T whose cap state decodes wrongly
  std::string bad_decode;          // ... and why
};

// 1. The reduced instance is a valid crp-abstract file with its meta keys.
Verdict check_valid(Claims& k) {
  try {
    k.back = parse_instance_text(k.text, "reduced instance");
  } catch (const InputError& e) {
    return failed("valid", e.what());
  }
  for (const char* key : {"vars", "clauses", "w1", "w2", "eps", "bound", "threshold", "unsat_gap"})
    if (!k.back.meta.contains(key) || !k.back.meta[key].is_number())
      return failed("valid", std::string("meta.") + key + " is missing or not a number");
  return std::nullopt;
}

// 2. Ground truth (CryptoMiniSat) and the exact optimum of --solver, whose
// plan must cost what it reports.
Verdict exact_optimum(Claims& k) {
  FormulaCheck& c = k.c;
  const sat::Answer ans = sat::solve(k.f.num_vars, k.f.clauses);
  c.sat = ans.satisfiable;
  k.ch = parse_solver_spec(k.opt.solver);
  if (!k.ch.info->exact) throw UsageError("verify reduction: solver '" + k.opt.solver + "' is not exact");
  k.ro.seed = k.opt.seed;
  k.ro.limits = k.opt.limits;
  k.prob = std::make_unique<AbstractProblem>(k.back);
  Result res = solve(*k.prob, k.ch, k.ro);
  c.expanded += res.expanded;
  if (res.status == Status::infeasible) return failed("valid", "the exact solver says the instance is infeasible");
  if (res.status != Status::optimal)
    return Stop{Outcome::unknown, "",
                k.opt.solver + " stopped (" +
                    (res.stop_reason.empty() ? std::string(status_name(res.status)) : res.stop_reason) + ") at " +
                    std::to_string(res.expanded) + " expansions",
                std::nullopt};
  c.opt = res.cost;
  k.plans.push_back({k.opt.solver, res.steps});
  if (std::fabs(plan_cost(*k.prob, res.steps) - res.cost) > k.tol)
    return failed("solvers", k.opt.solver + " reports cost " + num(res.cost) + " for a plan that costs " +
                                 num(plan_cost(*k.prob, res.steps)), &res.steps);
  return std::nullopt;
}

// The exhaustive plan space on small instances: the optimum again, and
// every cap state on a plan <= T decoded (a wrong one is kept for step 5).
Verdict plan_space_optimum(Claims& k) {
  FormulaCheck& c = k.c;
  if (c.objects > k.opt.allplans_max_objects) return std::nullopt;
  c.allplans = true;
  const PlanSpace ps = plan_space(
      k.back, k.r.cap, k.T,
      [&](std::uint32_t before, double cost) {
        std::vector<bool> set(c.objects);
        for (int q = 0; q < c.objects; ++q) set[q] = before >> q & 1u;
        const auto d = reduction::decode_set(k.r, set);
        ++c.plans_decoded;
        if (reduction::satisfies(k.f, d.assignment)) return true;
        k.bad_decode = "a plan of cost " + num(cost) + " <= T = " + num(k.T) + " decodes to [" +
                       assignment_text(d.assignment) + "], which does not satisfy the formula";
        return false;
      },
      &k.witness);
  if (std::fabs(ps.opt - c.opt) > k.tol)
    return failed("solvers", k.opt.solver + " optimum " + num(c.opt) + " but the exhaustive plan space gives " +
                                 num(ps.opt), &k.plans.front().second);
  return std::nullopt;
}

// The optimum from dp (--dp-max) and from --solver on shuffled copies.
Verdict other_optima(Claims& k) {
  FormulaCheck& c = k.c;
  const std::vector<Step>& first = k.plans.front().second;
  if (k.opt.dp_max_objects > 0 && c.objects <= k.opt.dp_max_objects && k.opt.solver != "dp") {
    const Result d = solve(*k.prob, parse_solver_spec("dp"), k.ro);
    c.expanded += d.expanded;
    if (d.status == Status::optimal) {
      if (std::fabs(d.cost - c.opt) > k.tol)
        return failed("solvers", k.opt.solver + " optimum " + num(c.opt) + " but dp gives " + num(d.cost), &first);
      k.plans.push_back({"dp", d.steps});
    }
  }
  std::mt19937_64 rng(k.opt.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(c.objects));
  for (int p = 0; p < k.opt.permutations; ++p) {
    const Result s = solve_shuffled(k.back, k.ch, k.ro, rng);
    c.expanded += s.expanded;
    if (s.status != Status::optimal) continue;
    if (std::fabs(s.cost - c.opt) > k.tol)
      return failed("solvers", k.opt.solver + " optimum " + num(c.opt) + " but on a shuffled copy " + num(s.cost),
                    &s.steps);
    k.plans.push_back({k.opt.solver + "-shuffled", s.steps});
  }
  return std::nullopt;
}

// 3. Theorem 1 (SAT <=> OPT <= T), the UNSAT gap, and Lemma 1's bound.
Verdict theorem1(const Claims& k) {
  const FormulaCheck& c = k.c;
  const std::vector<Step>& first = k.plans.front().second;
  const bool within = c.opt <= k.T + k.tol;
  if (within != c.sat)
    return failed("threshold",
                  std::string("CryptoMiniSat says ") + (c.sat ? "SAT" : "UNSAT") + " but OPT = " + num(c.opt) +
                      (within ? " <= " : " > ") + "T = " + num(k.T),
                  &first);
  if (!c.sat && c.opt < k.T + k.r.unsat_gap - k.tol)
    return failed("gap", "UNSAT and OPT = " + num(c.opt) + " < T + unsat_gap = " + num(k.T + k.r.unsat_gap), &first);
  if (c.sat && k.r.m > 0 && c.opt < k.r.bound - k.tol)
    return failed("lemma1", "SAT and OPT = " + num(c.opt) + " < the Lemma 1 bound " + num(k.r.bound), &first);
  return std::nullopt;
}

// 4. Forward certificates (Lemma 1's plan per model, up to --models),
// replayed by the independent checker, each within T.
Verdict forward_certificates(Claims& k) {
  if (!k.c.sat) return std::nullopt;
  auto models = sat::all_models(k.f.num_vars, k.f.clauses, static_cast<std::size_t>(std::max(1, k.opt.forward_max_models)));
  for (const auto& a : models) {
    const auto steps = reduction::forward_plan(k.r, a);
    const std::string ptxt = reduction::plan_json_text(k.r, steps, "reduction-forward");
    const check::Verdict v = check::check_plan_text(k.text, ptxt);
    ++k.c.models_checked;
    if (!v.valid)
      return failed("forward", "the forward plan of [" + assignment_text(a) + "] is rejected: " + v.message, &steps);
    if (v.cost > k.T + k.tol)
      return failed("forward", "the forward plan of [" + assignment_text(a) + "] costs " + num(v.cost) + " > T = " + num(k.T),
                    &steps);
    k.plans.push_back({"forward", steps});
  }
  return std::nullopt;
}

// 5. Backward certificates (proof of Theorem 1): every plan found with
// cost <= T decodes to a model, and so does every cap state of the plan space.
Verdict backward_certificates(Claims& k) {
  for (const auto& [who, steps] : k.plans) {
    if (plan_sum(steps) > k.T + k.tol) continue;
    const auto d = reduction::decode(k.r, steps);
    ++k.c.plans_decoded;
    if (!reduction::satisfies(k.f, d.assignment))
      return failed("backward", "a plan of " + who + " costing " + num(plan_sum(steps)) + " <= T decodes to [" +
                                    assignment_text(d.assignment) + "], which does not satisfy the formula",
                    &steps);
  }
  if (!k.bad_decode.empty()) return failed("backward", k.bad_decode, &k.witness);
  return std::nullopt;
}

}  // namespace

FormulaCheck check_formula(const mpsat::Formula& f, const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  FormulaCheck c;
  c.vars = f.num_vars;
  c.clauses = static_cast<int>(f.clauses.size());
  const Reduced r = reduction::reduce(f, opt.params);
  c.objects = static_cast<int>(r.instance.objects.size());
  c.gadget_vars = r.n;
  c.gadget_clauses = r.m;
  c.bound = r.bound;
  c.threshold = r.threshold;
  c.unsat_gap = r.unsat_gap;
  Claims k{f, opt, r, c};
  k.T = r.threshold;
  k.tol = 1e-9 * std::max(1.0, std::fabs(k.T));
  k.text = instance_to_json(r.instance).dump();
  c.instance_json = k.text;

  Verdict v = check_valid(k);
  if (!v) v = exact_optimum(k);
  if (!v) v = plan_space_optimum(k);
  if (!v) v = other_optima(k);
  if (!v) v = theorem1(k);
  if (!v) v = forward_certificates(k);
  if (!v) v = backward_certificates(k);
  if (v) {
    c.outcome = v->outcome;
    c.claim = v->claim;
    c.message = v->message;
    if (v->plan) c.bad_plan_json = reduction::plan_json_text(r, *v->plan, "verify-witness");
  }
  c.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

// ------------------------------------------------------------- shrink ---

namespace {

mpsat::Formula without_clauses(const mpsat::Formula& f, std::size_t from, std::size_t count) {
  mpsat::Formula g = f;
  g.comments.clear();
  g.clauses.erase(g.clauses.begin() + from, g.clauses.begin() + std::min(f.clauses.size(), from + count));
  return g;
}

// Removes variable v: its literals go (clauses left empty go too) or, with
// drop_clauses, every clause that mentions it goes. Variables are renumbered.
mpsat::Formula without_var(const mpsat::Formula& f, int v, bool drop_clauses) {
  mpsat::Formula g;
  g.num_vars = f.num_vars - 1;
  auto rn = [&](int x) { return x > v ? x - 1 : x; };
  for (const auto& c : f.clauses) {
    std::vector<int> nc;
    bool mentions = false;
    for (int l : c) {
      const int x = std::abs(l);
      if (x == v) {
        mentions = true;
        continue;
      }
      nc.push_back(l > 0 ? rn(x) : -rn(x));
    }
    if ((mentions && drop_clauses) || nc.empty()) continue;
    g.clauses.push_back(nc);
  }
  std::vector<int> order = f.order;
  if (order.empty())
    for (int x = 1; x <= f.num_vars; ++x) order.push_back(x);
  for (int x : order)
    if (x != v) g.order.push_back(rn(x));
  return g;
}

bool valid_formula(const mpsat::Formula& f) {
  try {
    mpsat::validate(f);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

mpsat::Formula shrink_formula(const mpsat::Formula& f, const std::function<bool(const mpsat::Formula&)>& still_fails,
                              int max_tests, int* tests) {
  mpsat::Formula cur = f;
  cur.comments.clear();
  int used = 0;
  auto try_candidate = [&](const mpsat::Formula& g) {
    if (used >= max_tests || !valid_formula(g)) return false;
    ++used;
    if (!still_fails(g)) return false;
    cur = g;
    return true;
  };
  bool changed = true;
  while (changed && used < max_tests) {
    changed = false;
    // Clauses, by halving chunks (ddmin).
    for (std::size_t chunk = std::max<std::size_t>(1, cur.clauses.size() / 2); chunk >= 1; chunk /= 2) {
      bool again = true;
      while (again) {
        again = false;
        for (std::size_t from = 0; from < cur.clauses.size(); from += chunk)
          if (try_candidate(without_clauses(cur, from, chunk))) {
            again = changed = true;
            break;
          }
      }
      if (chunk == 1) break;
    }
    // Variables, with or without their clauses.
    for (int v = cur.num_vars; v >= 1; --v)
      for (bool drop : {true, false})
        if (v <= cur.num_vars && try_candidate(without_var(cur, v, drop))) changed = true;
    // Single literals.
    for (std::size_t j = 0; j < cur.clauses.size(); ++j)
      for (std::size_t l = 0; j < cur.clauses.size() && l < cur.clauses[j].size(); ++l) {
        if (cur.clauses[j].size() < 2) break;
        mpsat::Formula g = cur;
        g.clauses[j].erase(g.clauses[j].begin() + l);
        if (try_candidate(g)) changed = true;
      }
  }
  if (tests) *tests = used;
  return cur;
}

Shrunk shrink(const mpsat::Formula& f, const Options& opt, const std::string& claim, int max_tests) {
  Shrunk s;
  s.formula = f;
  s.formula.comments.clear();
  s.check = check_formula(s.formula, opt);
  s.formula = shrink_formula(
      f,
      [&](const mpsat::Formula& g) {
        FormulaCheck c = check_formula(g, opt);
        if (c.outcome != Outcome::fail || c.claim != claim) return false;
        s.check = std::move(c);
        return true;
      },
      max_tests, &s.tests);
  return s;
}

}  // namespace crp::verify
