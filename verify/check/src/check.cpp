// The independent plan checker behind `crp check` (shared spec
// crp-abstract.md, "The problem"; paper Section 2, Eq. (2)'s step cost
// travel*(e, a) + c). It replays a crp-plan against a crp-abstract instance
// from the file semantics alone: its own JSON reading (nlohmann directly),
// its own validation, its own shortest-path closure of exit_travel and its own
// feasibility fixpoint. It deliberately shares no code with crp_sequencing, so
// a bug in the solvers or their reader cannot hide itself here.
//
// Outcomes (docs/formats.md#checker): unreadable or malformed input ->
// readable=false (exit 3); a well-formed plan whose claims do not hold ->
// valid=false (exit 1); otherwise valid=true with the replayed cost.
#include <crp/check.hpp>
#include <crp/input.hpp>  // crp_common's input guards: regular files, size, nesting, short quotes

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace crp::check {
namespace {

using nlohmann::json;
using input::quote;
using input::quote_value;

// At most this many exits (docs/formats.md, "Input limits"): the closure of
// exit_travel costs |E|^3, so a bound on |E| keeps the work near the size
// of the file.
constexpr std::size_t kMaxExits = 1024;

// Thrown for malformed input (-> readable=false) and for a failed claim
// (-> valid=false). Local to this file on purpose: nothing shared.
struct Malformed {
  std::string why;
};
struct Invalid {
  std::string why;
};

std::string fmt_num(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// Costs agree when |a - b| <= 1e-9 * max(|a|, |b|) + 1e-9.
bool close(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b)) + 1e-9;
}

std::string idx(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

// ------------------------------------------------------------ instance ---

struct COption {
  int enter = 0, leave = 0;
  double cost = 0.0;
  std::vector<int> req;
};
struct CInstance {
  std::string name;
  std::vector<std::string> exits;
  std::map<std::string, int> exit_of;
  int start = 0;
  std::vector<std::vector<double>> travel;  // closed under shortest paths
  std::vector<std::string> objects;
  std::map<std::string, int> object_of;
  std::vector<std::vector<COption>> options;
};

[[noreturn]] void bad_instance(const std::string& path, const std::string& why) {
  throw Malformed{"instance: " + (path.empty() ? std::string("(document)") : path) + ": " + why};
}

const json& need(const json& o, const std::string& path, const char* key) {
  auto it = o.find(key);
  if (it == o.end()) bad_instance(path, std::string("missing required field '") + key + "'");
  return *it;
}

std::string nonempty_string(const json& v, const std::string& path) {
  if (!v.is_string()) bad_instance(path, std::string("expected a non-empty string, got ") + v.type_name());
  std::string s = v.get<std::string>();
  if (s.empty()) bad_instance(path, "expected a non-empty string, got \"\"");
  return s;
}

double cost_value(const json& v, const std::string& path) {
  if (!v.is_number()) bad_instance(path, std::string("expected a number, got ") + v.type_name());
  double x = v.get<double>();
  if (!std::isfinite(x) || x < 0) bad_instance(path, "expected a finite number >= 0, got " + quote_value(v));
  return x;
}

int exit_ref(const CInstance& ci, const json& x, const std::string& path) {
  std::string nm = nonempty_string(x, path);
  auto it = ci.exit_of.find(nm);
  if (it == ci.exit_of.end()) bad_instance(path, "unknown exit '" + quote(nm) + "'");
  return it->second;
}

// format, version, name, the exit names and the start exit.
void read_header_and_exits(const json& d, CInstance& ci) {
  if (!d.is_object()) bad_instance("", std::string("expected a JSON object, got ") + d.type_name());
  const json& f = need(d, "", "format");
  if (f != json("crp-abstract")) bad_instance("format", "expected \"crp-abstract\", got " + quote_value(f));
  const json& v = need(d, "", "version");
  if (!v.is_number_integer() || v.get<long long>() != 1)
    bad_instance("version", "expected 1, got " + quote_value(v));
  if (auto it = d.find("name"); it != d.end() && !it->is_null()) {
    if (!it->is_string()) bad_instance("name", std::string("expected a string, got ") + it->type_name());
    ci.name = it->get<std::string>();
  }
  const json& ex = need(d, "", "exits");
  if (!ex.is_array() || ex.empty()) bad_instance("exits", "expected a non-empty array of exit names");
  if (ex.size() > kMaxExits)
    bad_instance("exits", std::to_string(ex.size()) + " exits; at most " + std::to_string(kMaxExits) + " are read");
  for (std::size_t i = 0; i < ex.size(); ++i) {
    std::string nm = nonempty_string(ex[i], idx("exits", i));
    if (!ci.exit_of.emplace(nm, static_cast<int>(i)).second)
      bad_instance(idx("exits", i), "duplicate exit name '" + quote(nm) + "'");
    ci.exits.push_back(nm);
  }
  ci.start = exit_ref(ci, need(d, "", "start"), "start");
}

// exit_travel (required with more than one exit), then its own
// shortest-path closure (Floyd-Warshall).
void read_travel(const json& d, CInstance& ci) {
  const std::size_t ne = ci.exits.size();
  ci.travel.assign(ne, std::vector<double>(ne, 0.0));
  if (auto it = d.find("exit_travel"); it != d.end()) {
    const json& m = *it;
    if (!m.is_array() || m.size() != ne)
      bad_instance("exit_travel", "expected a " + std::to_string(ne) + "x" + std::to_string(ne) + " matrix");
    for (std::size_t i = 0; i < ne; ++i) {
      if (!m[i].is_array() || m[i].size() != ne)
        bad_instance(idx("exit_travel", i), "expected a row of " + std::to_string(ne) + " numbers");
      for (std::size_t j = 0; j < ne; ++j) {
        double x = cost_value(m[i][j], idx(idx("exit_travel", i), j));
        if (i == j && x != 0.0) bad_instance(idx(idx("exit_travel", i), j), "diagonal entry must be 0");
        ci.travel[i][j] = x;
      }
    }
  } else if (ne > 1) {
    bad_instance("exit_travel", "missing (required with more than one exit)");
  }
  for (std::size_t k = 0; k < ne; ++k)
    for (std::size_t i = 0; i < ne; ++i)
      for (std::size_t j = 0; j < ne; ++j)
        ci.travel[i][j] = std::min(ci.travel[i][j], ci.travel[i][k] + ci.travel[k][j]);
}

// Option q of object k: its exits, cost and required objects (by name).
COption read_option(const CInstance& ci, const json& o, const std::string& q, std::size_t k) {
  if (!o.is_object()) bad_instance(q, "expected a JSON object");
  COption co;
  co.enter = exit_ref(ci, need(o, q, "enter"), q + ".enter");
  co.leave = exit_ref(ci, need(o, q, "leave"), q + ".leave");
  co.cost = cost_value(need(o, q, "cost"), q + ".cost");
  if (auto r = o.find("requires"); r != o.end()) {
    if (!r->is_array()) bad_instance(q + ".requires", "expected an array of object names");
    for (std::size_t j = 0; j < r->size(); ++j) {
      std::string rp = idx(q + ".requires", j);
      std::string rn = nonempty_string((*r)[j], rp);
      auto f = ci.object_of.find(rn);
      if (f == ci.object_of.end()) bad_instance(rp, "unknown object '" + quote(rn) + "'");
      if (f->second == static_cast<int>(k)) bad_instance(rp, "an object cannot require itself");
      co.req.push_back(f->second);
    }
  }
  return co;
}

// Every object's name first (options may require any of them), then the options.
void read_objects(const json& d, CInstance& ci) {
  const json& objs = need(d, "", "objects");
  if (!objs.is_array()) bad_instance("objects", "expected an array");
  for (std::size_t k = 0; k < objs.size(); ++k) {
    std::string p = idx("objects", k);
    if (!objs[k].is_object()) bad_instance(p, "expected a JSON object");
    std::string nm = nonempty_string(need(objs[k], p, "name"), p + ".name");
    if (!ci.object_of.emplace(nm, static_cast<int>(k)).second)
      bad_instance(p + ".name", "duplicate object name '" + quote(nm) + "'");
    ci.objects.push_back(nm);
  }
  ci.options.resize(objs.size());
  for (std::size_t k = 0; k < objs.size(); ++k) {
    std::string p = idx("objects", k) + ".options";
    const json& opts = need(objs[k], idx("objects", k), "options");
    if (!opts.is_array() || opts.empty()) bad_instance(p, "expected a non-empty array of options");
    for (std::size_t i = 0; i < opts.size(); ++i) ci.options[k].push_back(read_option(ci, opts[i], idx(p, i), k));
  }
}

CInstance read_instance_doc(const json& d) {
  CInstance ci;
  read_header_and_exits(d, ci);
  read_travel(d, ci);
  read_objects(d, ci);
  return ci;
}

// Availability only grows as objects go, so a plan exists iff repeatedly
// removing any removable object eventually removes them all. Worklist form,
// linear in the number of requirements: each option counts its required
// objects still present, and an object goes when one of its options reaches
// zero.
bool feasible(const CInstance& ci) {
  const std::size_t n = ci.objects.size();
  std::vector<std::vector<std::pair<int, int>>> needed_by(n);  // object r -> (object k, option i) requiring r
  std::vector<std::vector<std::size_t>> missing(n);
  std::vector<int> ready;
  std::vector<char> gone(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    missing[k].resize(ci.options[k].size());
    for (std::size_t i = 0; i < ci.options[k].size(); ++i) {
      missing[k][i] = ci.options[k][i].req.size();
      for (int r : ci.options[k][i].req) needed_by[r].emplace_back(static_cast<int>(k), static_cast<int>(i));
      if (missing[k][i] == 0 && !gone[k]) gone[k] = 1, ready.push_back(static_cast<int>(k));
    }
  }
  std::size_t count = 0;
  while (!ready.empty()) {
    const int r = ready.back();
    ready.pop_back();
    ++count;
    for (auto [k, i] : needed_by[r])
      if (--missing[k][i] == 0 && !gone[k]) gone[k] = 1, ready.push_back(k);
  }
  return count == n;
}

// ---------------------------------------------------------------- plan ---

[[noreturn]] void bad_plan(const std::string& path, const std::string& why) {
  throw Malformed{"plan: " + (path.empty() ? std::string("(document)") : path) + ": " + why};
}

const json* optional_number(const json& p, const char* key) {
  auto it = p.find(key);
  if (it == p.end() || it->is_null()) return nullptr;
  if (!it->is_number()) bad_plan(key, std::string("expected a number, got ") + it->type_name());
  return &*it;
}

// format, version and status of the plan.
std::string read_status(const json& p) {
  if (!p.is_object()) bad_plan("", std::string("expected a JSON object, got ") + p.type_name());
  auto f = p.find("format");
  if (f == p.end()) bad_plan("", "missing required field 'format'");
  if (*f != json("crp-plan")) bad_plan("format", "expected \"crp-plan\", got " + quote_value(*f));
  auto v = p.find("version");
  if (v == p.end()) bad_plan("", "missing required field 'version'");
  if (!v->is_number_integer() || v->get<long long>() != 1) bad_plan("version", "expected 1, got " + quote_value(*v));
  auto st = p.find("status");
  if (st == p.end()) bad_plan("", "missing required field 'status'");
  if (!st->is_string()) bad_plan("status", std::string("expected a string, got ") + st->type_name());
  const std::string status = st->get<std::string>();
  if (status != "optimal" && status != "feasible" && status != "infeasible" && status != "unknown")
    bad_plan("status", "expected optimal, feasible, infeasible or unknown, got \"" + quote(status) + "\"");
  return status;
}

// The replay state: when each object went (-1: not yet), the robot's exit,
// the replayed cost so far.
struct State {
  std::vector<int> removed_at;
  int exit = 0;
  double total = 0.0;
};

// Step i: its fields (malformed -> Malformed), then its claims against the
// state (object not yet removed, option in range, its exits, its required
// objects gone, its cost = travel + option cost).
void replay_step(const CInstance& ci, const json& s, std::size_t i, State& state) {
  const std::string sp_i = idx("steps", i);
  if (!s.is_object()) bad_plan(sp_i, std::string("expected a JSON object, got ") + s.type_name());
  auto get = [&](const char* key) -> const json& {
    auto it = s.find(key);
    if (it == s.end()) bad_plan(sp_i, std::string("missing required field '") + key + "'");
    return *it;
  };
  const json& jo = get("object");
  const json& jopt = get("option");
  const json& jen = get("enter");
  const json& jle = get("leave");
  const json& jc = get("cost");
  if (!jo.is_string()) bad_plan(sp_i + ".object", "expected a string");
  if (!jopt.is_number_integer()) bad_plan(sp_i + ".option", "expected an integer option index");
  if (!jen.is_string()) bad_plan(sp_i + ".enter", "expected a string");
  if (!jle.is_string()) bad_plan(sp_i + ".leave", "expected a string");
  if (!jc.is_number() || !std::isfinite(jc.get<double>())) bad_plan(sp_i + ".cost", "expected a finite number");

  const std::string on = jo.get<std::string>();
  const std::string on_q = quote(on);
  auto ok = ci.object_of.find(on);
  if (ok == ci.object_of.end()) throw Invalid{sp_i + ": unknown object '" + on_q + "'"};
  const int k = ok->second;
  if (state.removed_at[k] >= 0)
    throw Invalid{sp_i + ": object '" + on_q + "' was already removed at steps[" + std::to_string(state.removed_at[k]) + "]"};
  const long long oi = jopt.get<long long>();
  const auto& opts = ci.options[k];
  if (oi < 0 || oi >= static_cast<long long>(opts.size()))
    throw Invalid{sp_i + ": option " + std::to_string(oi) + " out of range (object '" + on_q + "' has " +
                  std::to_string(opts.size()) + " options)"};
  const COption& o = opts[oi];
  if (jen.get<std::string>() != ci.exits[o.enter])
    throw Invalid{sp_i + ": enter '" + quote(jen.get<std::string>()) + "' but option " + std::to_string(oi) +
                  " of '" + on_q + "' enters at '" + ci.exits[o.enter] + "'"};
  if (jle.get<std::string>() != ci.exits[o.leave])
    throw Invalid{sp_i + ": leave '" + quote(jle.get<std::string>()) + "' but option " + std::to_string(oi) +
                  " of '" + on_q + "' leaves at '" + ci.exits[o.leave] + "'"};
  for (int r : o.req)
    if (state.removed_at[r] < 0)
      throw Invalid{sp_i + ": option " + std::to_string(oi) + " of '" + on_q + "' requires '" + quote(ci.objects[r]) +
                    "', which is not yet removed"};
  const double c = ci.travel[state.exit][o.enter] + o.cost;
  const double claimed = jc.get<double>();
  if (!close(c, claimed))
    throw Invalid{sp_i + ": cost " + fmt_num(claimed) + " but travel " + fmt_num(ci.travel[state.exit][o.enter]) +
                  " + option cost " + fmt_num(o.cost) + " = " + fmt_num(c)};
  state.total += c;
  state.removed_at[k] = static_cast<int>(i);
  state.exit = o.leave;
}

double replay(const CInstance& ci, const json& p, std::string& status_out) {
  const std::string status = read_status(p);
  status_out = status;
  if (auto in = p.find("instance"); in != p.end() && !in->is_null()) {
    if (!in->is_string()) bad_plan("instance", std::string("expected a string, got ") + in->type_name());
    std::string nm = in->get<std::string>();
    if (!nm.empty() && !ci.name.empty() && nm != ci.name)
      throw Invalid{"the plan is for instance '" + quote(nm) + "' but the instance file is named '" + quote(ci.name) + "'"};
  }
  const json* cost = optional_number(p, "cost");
  const json* lb = optional_number(p, "lower_bound");
  if (cost && !std::isfinite(cost->get<double>())) bad_plan("cost", "expected a finite number");
  if (lb && !std::isfinite(lb->get<double>())) bad_plan("lower_bound", "expected a finite number");

  auto sp = p.find("steps");
  const bool has_steps = sp != p.end() && !sp->is_null();
  const bool wants_steps = status == "optimal" || status == "feasible";
  if (has_steps && !sp->is_array()) bad_plan("steps", std::string("expected an array, got ") + sp->type_name());
  if (wants_steps && !has_steps) throw Invalid{"status '" + status + "' but the plan has no 'steps'"};
  if (!wants_steps && has_steps) throw Invalid{"status '" + status + "' but the plan has 'steps'"};
  if (!wants_steps) {
    if (cost) throw Invalid{"status '" + status + "' but the plan claims a cost"};
    if (status == "infeasible" && feasible(ci))
      throw Invalid{"status 'infeasible' but the instance has a plan (every object can be removed in turn)"};
    return 0.0;
  }
  if (!cost) throw Invalid{"the plan has steps but no 'cost'"};

  State state{std::vector<int>(ci.objects.size(), -1), ci.start, 0.0};
  for (std::size_t i = 0; i < sp->size(); ++i) replay_step(ci, (*sp)[i], i, state);
  const double total = state.total;
  for (std::size_t k = 0; k < ci.objects.size(); ++k)
    if (state.removed_at[k] < 0) throw Invalid{"object '" + quote(ci.objects[k]) + "' is never removed"};
  const double claimed_total = cost->get<double>();
  if (!close(total, claimed_total))
    throw Invalid{"total cost " + fmt_num(claimed_total) + " but the steps sum to " + fmt_num(total)};
  if (lb && lb->get<double>() > total && !close(lb->get<double>(), total))
    throw Invalid{"lower_bound " + fmt_num(lb->get<double>()) + " exceeds the plan's cost " + fmt_num(total)};
  return total;
}

// The JSON text of one file, through crp_common's nesting guard (checked
// while parsing, before the document is built). A syntax error, a number
// that overflows a double (1e309; JSON has no NaN) or too deep a document is
// malformed input, quoted by a short prefix only.
json parse_json(const std::string& text, const char* which) {
  try {
    return input::parse_json(text, "");
  } catch (const InputError& e) {  // nesting deeper than input::kMaxJsonDepth
    throw Malformed{std::string(which) + ": " + e.what()};
  } catch (const json::exception& e) {  // parse errors and number overflow (e.g. 1e309)
    throw Malformed{std::string(which) + ": not valid JSON: " + input::short_what(e.what())};
  }
}

}  // namespace

Verdict check_plan_text(const std::string& instance_json, const std::string& plan_json) {
  Verdict v;
  try {
    CInstance ci = read_instance_doc(parse_json(instance_json, "instance"));
    json plan = parse_json(plan_json, "plan");
    v.cost = replay(ci, plan, v.status);
    v.valid = true;
  } catch (const Malformed& m) {
    v.readable = false;
    v.message = m.why;
  } catch (const Invalid& e) {
    v.message = e.why;
  } catch (const json::exception& e) {  // defensive: a JSON access we did not foresee
    v.readable = false;
    v.message = std::string("malformed input: ") + input::short_what(e.what());
  }
  return v;
}

Verdict check_plan_files(const std::string& instance_path, const std::string& plan_path) {
  std::string a, b;
  Verdict v;
  v.readable = false;
  try {  // regular files only, at most input::kMaxFileBytes (docs/formats.md, "Input limits")
    a = input::read_file(instance_path);
    b = input::read_file(plan_path);
  } catch (const InputError& e) {
    v.message = e.what();
    return v;
  }
  v = check_plan_text(a, b);
  if (!v.readable) {
    // Name the file whose content is malformed.
    if (v.message.rfind("instance: ", 0) == 0) v.message = instance_path + ": " + v.message.substr(10);
    else if (v.message.rfind("plan: ", 0) == 0) v.message = plan_path + ": " + v.message.substr(6);
  }
  return v;
}

}  // namespace crp::check
