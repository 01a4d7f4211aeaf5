// Importer for the test-case text format published by the paper's first
// author (wt160/Optimal-robot-picking, test-envs/testcases; the format is
// in docs/scene.md, "Commands"): robot radius, K object polygons, the
// workspace polygon, optional obstacles. The files hold no exits, so exits
// are options (default: one at the midpoint of the top side).
#include "plane.hpp"

#include <crp/geometry.hpp>
#include <crp/input.hpp>  // short quotes of bad tokens

#include <cmath>
#include <sstream>

namespace crp::geo {

using namespace pl;
using nlohmann::json;

namespace {

struct Tokens {
  std::vector<std::pair<std::string, int>> t;  // token, line
  std::size_t i = 0;
  std::string src;
  [[noreturn]] void fail(const std::string& what) const {
    int line = i < t.size() ? t[i].second : (t.empty() ? 1 : t.back().second);
    throw InputError(src + ":" + std::to_string(line) + ": " + what);
  }
  bool done() const { return i >= t.size(); }
  double number(const char* what) {
    if (done()) fail(std::string("unexpected end of file, expected ") + what);
    const std::string& s = t[i].first;
    char* end = nullptr;
    double x = std::strtod(s.c_str(), &end);
    // strtod takes "nan", "inf" and gives inf for 1e309: only finite numbers pass.
    if (end != s.c_str() + s.size() || !std::isfinite(x))
      fail(std::string("expected ") + what + ", got '" + input::quote(s) + "'");
    ++i;
    return x;
  }
  int count(const char* what, int lo, int hi) {
    std::size_t at = i;
    double x = number(what);
    if (x != std::floor(x) || x < lo || x > hi) {
      i = at;
      fail(std::string(what) + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<int>(x);
  }
  json polygon() {
    int v = count("a vertex count", 3, 1000);
    json p = json::array();
    for (int k = 0; k < v; ++k) {
      double x = number("an x coordinate");
      double y = number("a y coordinate");
      p.push_back({x, y});
    }
    return p;
  }
};

// The exits named by the --exit specs, on the workspace's bounding box.
json import_exits(const json& ws, const ImportOptions& opt, double radius) {
  Box b;
  for (const auto& p : ws) b.add({p[0].get<double>(), p[1].get<double>()});
  const double width = opt.exit_width > 0 ? opt.exit_width : 4 * radius;
  json exits = json::array();
  std::vector<std::string> specs = opt.exits.empty() ? std::vector<std::string>{"top"} : opt.exits;
  for (std::size_t e = 0; e < specs.size(); ++e) {
    const std::string& s = specs[e];
    Point a, c;
    const double mx = (b.x0 + b.x1) / 2, my = (b.y0 + b.y1) / 2, h = width / 2;
    std::string name = s;
    if (s == "top") a = {mx - h, b.y1}, c = {mx + h, b.y1};
    else if (s == "bottom") a = {mx - h, b.y0}, c = {mx + h, b.y0};
    else if (s == "left") a = {b.x0, my - h}, c = {b.x0, my + h};
    else if (s == "right") a = {b.x1, my - h}, c = {b.x1, my + h};
    else {
      double v[4];
      std::istringstream in(s);
      char comma;
      if (!(in >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3]) || !in.eof())
        throw UsageError("--exit '" + s + "' must be top, bottom, left, right or x1,y1,x2,y2");
      a = {v[0], v[1]}, c = {v[2], v[3]};
      name = "exit" + std::to_string(e + 1);
    }
    exits.push_back({{"name", name}, {"from", {a.x, a.y}}, {"to", {c.x, c.y}}});
  }
  return exits;
}

// Overlapping footprints are taken as stacked in file order (later on top).
// Bounding boxes filter the pairs before the exact overlap test.
json import_objects(const std::vector<json>& polys) {
  json objs = json::array();
  std::vector<Polygon> shapes;
  std::vector<Box> boxes;
  std::vector<int> levels;
  for (std::size_t k = 0; k < polys.size(); ++k) {
    Polygon p;
    Box b;
    for (const auto& q : polys[k]) {
      p.push_back({q[0].get<double>(), q[1].get<double>()});
      b.add(p.back());
    }
    if (polygon_area(p) < 0) std::reverse(p.begin(), p.end());
    int level = 0;
    for (std::size_t q = 0; q < shapes.size(); ++q) {
      if (!boxes[q].overlaps(b, 1e-9)) continue;  // apart boxes: the interiors cannot overlap
      if (interiors_overlap(shapes[q], p, 1e-9)) level = std::max(level, levels[q] + 1);
    }
    shapes.push_back(p);
    boxes.push_back(b);
    levels.push_back(level);
    json o = {{"name", "o" + std::to_string(k + 1)}, {"polygon", polys[k]}};
    if (level) o["level"] = level;
    objs.push_back(o);
  }
  return objs;
}

}  // namespace

Scene import_authors(const std::string& text, const ImportOptions& opt, std::string_view source) {
  Tokens tk;
  tk.src = source.empty() ? "input" : std::string(source);
  {
    std::istringstream in(text);
    std::string line;
    int ln = 0;
    while (std::getline(in, line)) {
      ++ln;
      std::istringstream ls(line);
      std::string w;
      while (ls >> w) tk.t.emplace_back(w, ln);
    }
  }
  double radius = tk.number("the robot radius");
  if (radius <= 0) tk.fail("the robot radius must be > 0");
  int K = tk.count("the object count", 0, 100000);
  std::vector<json> polys;
  for (int k = 0; k < K; ++k) polys.push_back(tk.polygon());
  json ws = tk.polygon();
  json obstacles = json::array();
  if (!tk.done()) {
    int M = tk.count("the obstacle count", 0, 100000);
    for (int m = 0; m < M; ++m)
      obstacles.push_back({{"name", "obstacle" + std::to_string(m + 1)}, {"polygon", tk.polygon()}});
  }
  if (!tk.done()) tk.fail("unexpected trailing data '" + input::quote(tk.t[tk.i].first) + "'");

  const json exits = import_exits(ws, opt, radius);
  json j = {{"format", "crp-scene"},
            {"version", 1},
            {"name", std::string(source)},
            {"workspace", ws},
            {"exits", exits},
            {"start", exits[0]["name"]},
            {"robot", {{"radius", radius}}},
            {"gripper",
             {{"max_opening", opt.gripper.max_opening},
              {"finger", {{"width", opt.gripper.finger_width}, {"depth", opt.gripper.finger_depth}}},
              {"reach", opt.gripper.reach}}},
            {"objects", import_objects(polys)},
            {"meta", {{"imported_from", std::string(source)}, {"importer", "authors-testcase v1"}}}};
  if (!obstacles.empty()) j["obstacles"] = obstacles;
  return parse_scene(j, tk.src + " (imported)");
}

}  // namespace crp::geo
