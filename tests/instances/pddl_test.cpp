// Tests of the PDDL export (sequencing/src/pddl.cpp; docs/formats.md
// #pddl-export). The generated domain and problem are read back with a tiny
// s-expression reader written here, and simulated in PDDL (STRIPS + action
// costs) semantics: the optimal plan from `dp` replays to the goal at the
// scaled optimum (within rounding), plans that break a requirement are
// refused, and an exhaustive uniform-cost search over the PDDL state space of
// small instances finds exactly the scaled optimum, so the encoding neither
// allows a cheaper plan nor forbids an optimal one.
#include <crp/solver.hpp>

#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

using namespace crp;

namespace {

// ---------------------------------------------------------- s-expressions ---

struct Sx {
  bool list = false;
  std::string atom;
  std::vector<Sx> items;
};

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '(' || c == ')') {
      out.emplace_back(1, c);
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '(' &&
             text[j] != ')' && text[j] != ';')
        ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

Sx parse_sx(const std::vector<std::string>& t, std::size_t& pos) {
  REQUIRE(pos < t.size());
  Sx s;
  if (t[pos] == "(") {
    s.list = true;
    ++pos;
    while (pos < t.size() && t[pos] != ")") s.items.push_back(parse_sx(t, pos));
    REQUIRE(pos < t.size());  // balanced
    ++pos;
  } else {
    REQUIRE(t[pos] != ")");
    s.atom = t[pos++];
  }
  return s;
}

Sx parse_document(const std::string& text) {
  auto t = tokenize(text);
  std::size_t pos = 0;
  Sx s = parse_sx(t, pos);
  REQUIRE(pos == t.size());  // exactly one top-level form
  return s;
}

std::string ground(const Sx& atom, const std::map<std::string, std::string>& bind) {
  REQUIRE(atom.list);
  std::string out;
  for (const auto& x : atom.items) {
    REQUIRE_FALSE(x.list);
    auto it = bind.find(x.atom);
    if (!out.empty()) out += ' ';
    out += it == bind.end() ? x.atom : it->second;
  }
  return out;
}

// --------------------------------------------------------- PDDL semantics ---

struct Action {
  std::vector<std::string> params;
  std::vector<Sx> pre, add, del;
  Sx cost;  // a number or a function term
};

struct Task {
  std::map<std::string, Action> actions;
  std::vector<std::string> exits;  // constants of type exit
  std::set<std::string> init;
  std::map<std::string, long long> fn;  // ground function values
  std::vector<std::string> goal;
};

const Sx* section(const Sx& form, const std::string& key) {
  for (std::size_t i = 0; i + 1 < form.items.size(); ++i)
    if (!form.items[i].list && form.items[i].atom == key) return &form.items[i + 1];
  return nullptr;
}

std::vector<Sx> conjuncts(const Sx& s) {
  REQUIRE(s.list);
  if (!s.items.empty() && !s.items[0].list && s.items[0].atom == "and")
    return std::vector<Sx>(s.items.begin() + 1, s.items.end());
  return {s};
}

Task read_task(const PddlText& t) {
  Task task;
  Sx dom = parse_document(t.domain);
  REQUIRE(dom.items.size() >= 2);
  CHECK(dom.items[0].atom == "define");
  for (const auto& form : dom.items) {
    if (!form.list || form.items.empty() || form.items[0].list) continue;
    const std::string& head = form.items[0].atom;
    if (head == ":requirements") {
      std::set<std::string> req;
      for (std::size_t i = 1; i < form.items.size(); ++i) req.insert(form.items[i].atom);
      CHECK(req.count(":action-costs") == 1);
      CHECK(req.count(":strips") == 1);
    } else if (head == ":constants") {
      std::vector<std::string> pending;
      for (std::size_t i = 1; i < form.items.size(); ++i) {
        if (form.items[i].atom == "-") {
          if (form.items[i + 1].atom == "exit") task.exits = pending;
          pending.clear();
          ++i;
        } else {
          pending.push_back(form.items[i].atom);
        }
      }
    } else if (head == ":action") {
      Action a;
      const Sx* ps = section(form, ":parameters");
      REQUIRE(ps);
      for (std::size_t i = 0; i < ps->items.size(); ++i) {
        if (ps->items[i].atom == "-") {
          ++i;
          continue;
        }
        a.params.push_back(ps->items[i].atom);
      }
      const Sx* pre = section(form, ":precondition");
      REQUIRE(pre);
      for (const auto& c : conjuncts(*pre)) {
        REQUIRE(c.list);
        CHECK(c.items[0].atom != "not");  // positive STRIPS preconditions only
        a.pre.push_back(c);
      }
      const Sx* eff = section(form, ":effect");
      REQUIRE(eff);
      int increases = 0;
      for (const auto& c : conjuncts(*eff)) {
        if (c.items[0].atom == "not") a.del.push_back(c.items[1]);
        else if (c.items[0].atom == "increase") {
          REQUIRE(c.items[1].list);
          CHECK(c.items[1].items[0].atom == "total-cost");
          a.cost = c.items[2];
          ++increases;
        } else a.add.push_back(c);
      }
      CHECK(increases == 1);
      task.actions[form.items[1].atom] = a;
    }
  }
  Sx prob = parse_document(t.problem);
  const Sx* init = nullptr;
  const Sx* goal = nullptr;
  for (const auto& form : prob.items)
    if (form.list && !form.items.empty() && !form.items[0].list) {
      if (form.items[0].atom == ":init") init = &form;
      if (form.items[0].atom == ":goal") goal = &form;
      if (form.items[0].atom == ":metric") {
        CHECK(form.items[1].atom == "minimize");
        CHECK(form.items[2].items[0].atom == "total-cost");
      }
    }
  REQUIRE(init);
  REQUIRE(goal);
  for (std::size_t i = 1; i < init->items.size(); ++i) {
    const Sx& f = init->items[i];
    if (f.items[0].atom == "=") {
      const std::string& v = f.items[2].atom;
      REQUIRE(v.find_first_not_of("0123456789") == std::string::npos);  // integer costs
      task.fn[ground(f.items[1], {})] = std::stoll(v);
    } else {
      task.init.insert(ground(f, {}));
    }
  }
  for (const auto& g : conjuncts(goal->items[1])) task.goal.push_back(ground(g, {}));
  CHECK(task.fn.at("total-cost") == 0);
  return task;
}

// Applies a ground action; returns its cost, or -1 if a precondition fails.
long long apply(const Task& task, std::set<std::string>& state, const std::string& name,
                const std::vector<std::string>& args) {
  const Action& a = task.actions.at(name);
  REQUIRE(a.params.size() == args.size());
  std::map<std::string, std::string> bind;
  for (std::size_t i = 0; i < args.size(); ++i) bind[a.params[i]] = args[i];
  for (const auto& p : a.pre)
    if (!state.count(ground(p, bind))) return -1;
  for (const auto& d : a.del) state.erase(ground(d, bind));
  for (const auto& d : a.add) state.insert(ground(d, bind));
  if (!a.cost.list) {
    REQUIRE(a.cost.atom.find_first_not_of("0123456789") == std::string::npos);
    return std::stoll(a.cost.atom);
  }
  return task.fn.at(ground(a.cost, bind));
}

bool goal_holds(const Task& task, const std::set<std::string>& state) {
  for (const auto& g : task.goal)
    if (!state.count(g)) return false;
  return true;
}

std::string exit_const(int e) { return std::string(1, 'e').append(std::to_string(e)); }

// Replays an abstract plan as PDDL actions; -1 if some action is inapplicable.
long long replay(const Task& task, const Instance& inst, const std::vector<Step>& steps, bool& reached_goal) {
  std::set<std::string> state = task.init;
  long long total = 0;
  int at = inst.start;
  for (const auto& s : steps) {
    if (s.enter != at) {
      long long c = apply(task, state, "move", {exit_const(at), exit_const(s.enter)});
      if (c < 0) return -1;
      total += c;
    }
    std::string act = std::string("remove-k").append(std::to_string(s.object)).append("-o").append(std::to_string(s.option));
    long long c = apply(task, state, act, {});
    if (c < 0) return -1;
    total += c;
    at = s.leave;
  }
  reached_goal = goal_holds(task, state);
  return total;
}

// Uniform-cost search over the PDDL state space (small tasks only).
long long pddl_optimum(const Task& task) {
  using Node = std::pair<long long, std::set<std::string>>;
  auto cmp = [](const Node& a, const Node& b) { return a.first > b.first; };
  std::priority_queue<Node, std::vector<Node>, decltype(cmp)> open(cmp);
  std::set<std::set<std::string>> closed;
  open.push({0, task.init});
  while (!open.empty()) {
    Node cur = open.top();
    open.pop();
    if (!closed.insert(cur.second).second) continue;
    if (goal_holds(task, cur.second)) return cur.first;
    for (const auto& [name, a] : task.actions) {
      std::vector<std::vector<std::string>> groundings;
      if (a.params.empty()) groundings.push_back({});
      else
        for (const auto& x : task.exits)
          for (const auto& y : task.exits) groundings.push_back({x, y});
      for (const auto& args : groundings) {
        std::set<std::string> next = cur.second;
        long long c = apply(task, next, name, args);
        if (c >= 0 && !closed.count(next)) open.push({cur.first + c, next});
      }
    }
  }
  return -1;
}

Result run_dp(const Instance& inst) {
  AbstractProblem p(inst);
  SolverChoice choice = parse_solver_spec("dp");
  RunOptions opt;
  return solve(p, choice, opt);
}

Instance fig_example() {
  return parse_instance_text(R"J({"format": "crp-abstract", "version": 1, "name": "fig example!",
    "exits": ["M", "L", "R"], "start": "M", "exit_travel": [[0, 5, 5], [5, 0, 10], [5, 10, 0]],
    "objects": [
      {"name": "a", "options": [{"enter": "M", "leave": "M", "cost": 2.0, "requires": []}]},
      {"name": "b (big)", "options": [{"enter": "M", "leave": "M", "cost": 9.0, "requires": []},
                                      {"enter": "L", "leave": "M", "cost": 1.5, "requires": ["a"]}]}]})J");
}

}  // namespace

TEST_CASE("PDDL export of the spec example: scale 10, exact optimum, requirements enforced") {
  Instance inst = fig_example();
  PddlText t = to_pddl(inst);
  CHECK(t.scale == 10.0);  // 1.5 needs one decimal
  Task task = read_task(t);
  CHECK(task.exits == std::vector<std::string>{"e0", "e1", "e2"});
  CHECK(task.actions.size() == 4);  // move + a:0 + b:0 + b:1
  Result r = run_dp(inst);
  REQUIRE(r.status == Status::optimal);
  CHECK(r.cost == 8.5);
  bool goal = false;
  CHECK(replay(task, inst, r.steps, goal) == 85);
  CHECK(goal);
  CHECK(pddl_optimum(task) == 85);
  // b by option 1 before a breaks its requirement: inapplicable in PDDL too.
  std::vector<Step> bad = {Step{1, 1, 1, 0, 6.5}, Step{0, 0, 0, 0, 2.0}};
  CHECK(replay(task, inst, bad, goal) == -1);
  // Removing a twice is refused (the object is no longer present).
  std::vector<Step> twice = {Step{0, 0, 0, 0, 2.0}, Step{0, 0, 0, 0, 2.0}};
  CHECK(replay(task, inst, twice, goal) == -1);
  // An incomplete plan does not reach the goal.
  std::vector<Step> part = {Step{0, 0, 0, 0, 2.0}};
  CHECK(replay(task, inst, part, goal) == 20);
  CHECK_FALSE(goal);
  // Names never leak into PDDL identifiers, only into comments.
  CHECK(t.domain.find("(define (domain crp-fig-example)") != std::string::npos);
  CHECK(t.domain.find(";   k1 = object \"b (big)\"") != std::string::npos);
}

TEST_CASE("PDDL export: an explicit scale is used, a bad one is refused") {
  Instance inst = fig_example();
  PddlText t = to_pddl(inst, 4.0);
  CHECK(t.scale == 4.0);
  Task task = read_task(t);
  CHECK(pddl_optimum(task) == 34);  // 4 * 8.5
  CHECK_THROWS_AS(to_pddl(inst, -1.0), UsageError);
  CHECK_THROWS_AS(to_pddl(inst, std::nan("")), UsageError);
  CHECK_THROWS_AS(to_pddl(inst, 1e12), UsageError);  // totals would pass 2^31 - 1
}

TEST_CASE("PDDL export: non-decimal costs get scale 1e6 and stay within rounding") {
  Instance inst = fig_example();
  inst.objects[0].options[0].cost = 1.0 / 3.0;
  inst.exit_travel[0][1] = inst.exit_travel[1][0] = 2.0 / 7.0;
  PddlText t = to_pddl(inst);
  CHECK(t.scale == 1e6);
  Task task = read_task(t);
  Result r = run_dp(inst);
  REQUIRE(r.status == Status::optimal);
  bool goal = false;
  long long replayed = replay(task, inst, r.steps, goal);
  CHECK(goal);
  const double tol = static_cast<double>(r.steps.size()) * 1.0 + 1e-6;  // <= 0.5 per rounded value
  CHECK(std::fabs(static_cast<double>(replayed) - r.cost * t.scale) <= tol);
  CHECK(std::fabs(static_cast<double>(pddl_optimum(task)) - r.cost * t.scale) <= tol + 3.0);
}

TEST_CASE("PDDL export matches dp on seeded random instances (simulation and exhaustive PDDL search)") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    RandomSpec spec;
    spec.objects = 2 + static_cast<int>(seed % 4);  // 2..5: the PDDL search stays small
    spec.exits = 1 + static_cast<int>(seed % 3);
    spec.seed = seed;
    Instance inst = random_instance(spec);
    PddlText t = to_pddl(inst);
    INFO("seed " << seed << " scale " << t.scale);
    CHECK(t.scale >= 1.0);  // the generator rounds costs to 0.01, so a power of ten <= 100 is exact
    CHECK(t.scale <= 100.0);
    Task task = read_task(t);
    Result r = run_dp(inst);
    REQUIRE(r.status == Status::optimal);
    const long long scaled = std::llround(r.cost * t.scale);
    bool goal = false;
    CHECK(replay(task, inst, r.steps, goal) == scaled);
    CHECK(goal);
    CHECK(pddl_optimum(task) == scaled);
  }
}
