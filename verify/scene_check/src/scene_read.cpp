// The checker's own crp-scene v1 reader (docs/scene.md, "Fields"): shapes
// rebuilt from rectangles and Tetris pieces, exits located on the boundary,
// walls = boundary minus openings, exit travel derived by the boundary walk
// between exit midpoints (or read) and closed under shortest paths. It reads
// only what a replay needs and shares no code with geometry/src/scene.cpp.
#include "scene_model.hpp"

#include <crp/error.hpp>
#include <crp/input.hpp>  // crp_common: short quotes of bad values

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace crp::scene_check {

using nlohmann::json;
using namespace gm;

double SScene::disc_radius() const {
  if (!footprint) return radius;
  return std::max(radius, 0.5 * std::hypot(footprint->x, footprint->y));
}

double SScene::local_tol() const {
  return 1e-5 * std::max({disc_radius(), max_opening, finger_width, finger_depth}) + 1e-12 * (scale + magnitude);
}

Poly rect_poly(P c, double length, double width, double angle_deg) {
  const double t = angle_deg * std::numbers::pi / 180.0;
  Poly out;
  for (P q : {P{-0.5, -0.5}, P{0.5, -0.5}, P{0.5, 0.5}, P{-0.5, 0.5}}) out.push_back(c + rotate({q.x * length, q.y * width}, t));
  return out;
}

Poly piece_poly(const std::string& kind, P c, double cell, double angle_deg, const std::string& where) {
  // Outlines in cell units, counter-clockwise, each from its cells:
  // I = 4 in a row; O = 2x2; T = 3 in a row plus the middle one above;
  // S = two below-left, two above-right; Z mirrored; L = 3 plus one above the
  // right end; J = 3 plus one above the left end.
  std::vector<P> o;
  if (kind == "I") o = {{0, 0}, {4, 0}, {4, 1}, {0, 1}};
  else if (kind == "O") o = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  else if (kind == "T") o = {{0, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}};
  else if (kind == "S") o = {{0, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {1, 2}, {1, 1}, {0, 1}};
  else if (kind == "Z") o = {{1, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 2}, {0, 2}, {0, 1}, {1, 1}};
  else if (kind == "L") o = {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {0, 1}};
  else if (kind == "J") o = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}};
  else throw InputError(where + ": unknown piece kind '" + input::quote(kind) + "' (known: I, O, T, S, Z, L, J)");
  double x1 = 0, y1 = 0;
  for (P q : o) x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const double t = angle_deg * std::numbers::pi / 180.0;
  Poly out;
  for (P q : o) out.push_back(c + rotate(cell * (q - P{x1 / 2, y1 / 2}), t));
  return out;
}

namespace {

// At most this many exits (docs/scene.md, "Validation"): the travel matrix
// has |E|^2 entries and its closure costs |E|^3.
constexpr std::size_t kMaxExits = 1024;

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw InputError("scene: " + (path.empty() ? std::string("(document)") : path) + ": " + what);
}
std::string idx(const std::string& b, std::size_t i) { return b + "[" + std::to_string(i) + "]"; }
std::string key(const std::string& b, const char* k) { return b.empty() ? k : b + "." + k; }

const json& need(const json& o, const std::string& path, const char* k) {
  if (!o.is_object()) bad(path, std::string("must be an object, got ") + o.type_name());
  auto it = o.find(k);
  if (it == o.end()) bad(path, std::string("missing field '") + k + "'");
  return *it;
}
double num(const json& v, const std::string& path) {
  if (!v.is_number()) bad(path, std::string("must be a number, got ") + v.type_name());
  double x = v.get<double>();
  if (!std::isfinite(x)) bad(path, "must be finite");
  return x;
}
double pos(const json& v, const std::string& path) {
  double x = num(v, path);
  if (x <= 0) bad(path, "must be > 0");
  return x;
}
std::string str(const json& v, const std::string& path) {
  if (!v.is_string()) bad(path, std::string("must be a string, got ") + v.type_name());
  return v.get<std::string>();
}
P point(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2) bad(path, "must be a point [x, y]");
  return {num(v[0], idx(path, 0)), num(v[1], idx(path, 1))};
}
Poly polygon(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() < 3) bad(path, "must be an array of at least 3 points");
  Poly p;
  for (std::size_t i = 0; i < v.size(); ++i) p.push_back(point(v[i], idx(path, i)));
  if (std::abs(signed_area(p)) <= 0) bad(path, "polygon has zero area");
  return ccw(std::move(p));
}
double opt_num(const json& o, const char* k, double def, const std::string& path) {
  auto it = o.find(k);
  return it == o.end() ? def : num(*it, key(path, k));
}

// Room: the workspace (its bounding-box diagonal sets the tolerances) and
// the static obstacles.
void read_room(const json& doc, SScene& s) {
  s.workspace = polygon(need(doc, "", "workspace"), "workspace");
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (P q : s.workspace) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  s.scale = std::hypot(x1 - x0, y1 - y0);
  s.magnitude = std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)});
  if (auto it = doc.find("obstacles"); it != doc.end()) {
    if (!it->is_array()) bad("obstacles", "must be an array");
    for (std::size_t i = 0; i < it->size(); ++i)
      s.obstacles.push_back(polygon(need((*it)[i], idx("obstacles", i), "polygon"), key(idx("obstacles", i), "polygon")));
  }
}

// planner.base_model and planner.base_angles (docs/scene.md, "Fields"):
// "discrete" (the default) with base_angles (default [0], each in [-180,
// 180] degrees), or "continuous", where base_angles must be absent.
void read_base_model(const json& planner, SScene& s) {
  if (auto f = planner.find("base_model"); f != planner.end()) {
    const std::string m = f->is_string() ? f->get<std::string>() : "";
    if (m != "discrete" && m != "continuous") bad("planner.base_model", "must be \"discrete\" or \"continuous\"");
    s.base_continuous = m == "continuous";
  }
  auto f = planner.find("base_angles");
  if (f == planner.end()) return;
  if (s.base_continuous) bad("planner.base_angles", "not allowed with planner.base_model \"continuous\"");
  if (!f->is_array() || f->empty()) bad("planner.base_angles", "must be a non-empty array of angles in degrees");
  s.base_angles.clear();
  for (std::size_t i = 0; i < f->size(); ++i) {
    const double a = num((*f)[i], idx("planner.base_angles", i));
    if (a < -180 || a > 180) bad(idx("planner.base_angles", i), "must be in [-180, 180] degrees");
    s.base_angles.push_back(a);
  }
}

// Robot (disc radius, optional rectangular footprint), gripper, planner
// tolerances and the optional timing block.
void read_robot(const json& doc, SScene& s) {
  const json& robot = need(doc, "", "robot");
  s.radius = pos(need(robot, "robot", "radius"), "robot.radius");
  if (auto it = robot.find("footprint"); it != robot.end())
    s.footprint = P{pos(need(*it, "robot.footprint", "length"), "robot.footprint.length"),
                    pos(need(*it, "robot.footprint", "width"), "robot.footprint.width")};
  const json& grip = need(doc, "", "gripper");
  s.max_opening = pos(need(grip, "gripper", "max_opening"), "gripper.max_opening");
  s.reach = pos(need(grip, "gripper", "reach"), "gripper.reach");
  const json& finger = need(grip, "gripper", "finger");
  s.finger_width = pos(need(finger, "gripper.finger", "width"), "gripper.finger.width");
  s.finger_depth = pos(need(finger, "gripper.finger", "depth"), "gripper.finger.depth");
  if (auto it = doc.find("planner"); it != doc.end()) {
    if (!it->is_object()) bad("planner", "must be an object");
    if (auto f = it->find("disc_sides"); f != it->end()) {
      if (!f->is_number_integer() || f->get<long long>() < 4 || f->get<long long>() > 256)
        bad("planner.disc_sides", "must be an integer in [4, 256]");
      s.disc_sides = static_cast<int>(f->get<long long>());
    }
    s.antipodal_tolerance_deg = opt_num(*it, "antipodal_tolerance", 5.0, "planner");
    read_base_model(*it, s);
  }
  if (auto it = doc.find("timing"); it != doc.end()) {
    s.timing = true;
    s.speed = pos(need(*it, "timing", "speed"), "timing.speed");
    s.grasp_s = num(need(*it, "timing", "grasp_s"), "timing.grasp_s");
    s.release_s = num(need(*it, "timing", "release_s"), "timing.release_s");
  }
}

// Exits: each a segment on one workspace edge, named uniquely; the start
// exit by name.
void read_exits(const json& doc, SScene& s) {
  const double on_tol = 1e-6 * s.scale;
  const json& ex = need(doc, "", "exits");
  if (!ex.is_array() || ex.empty()) bad("exits", "must be a non-empty array");
  if (ex.size() > kMaxExits)
    bad("exits", std::to_string(ex.size()) + " exits; at most " + std::to_string(kMaxExits) + " are read");
  const std::size_t nw = s.workspace.size();
  std::set<std::string> names;
  for (std::size_t i = 0; i < ex.size(); ++i) {
    const std::string p = idx("exits", i);
    SExit e;
    e.name = str(need(ex[i], p, "name"), key(p, "name"));
    e.a = point(need(ex[i], p, "from"), key(p, "from"));
    e.b = point(need(ex[i], p, "to"), key(p, "to"));
    for (std::size_t k = 0; k < nw && e.edge < 0; ++k) {
      P u = s.workspace[k], v = s.workspace[(k + 1) % nw];
      if (dist_point_segment(e.a, u, v) <= on_tol && dist_point_segment(e.b, u, v) <= on_tol) e.edge = static_cast<int>(k);
    }
    if (e.edge < 0) bad(p, "exit is not a segment on one workspace edge");
    if (!names.insert(e.name).second) bad(key(p, "name"), "duplicate exit name '" + input::quote(e.name) + "'");
    s.exits.push_back(e);
  }
  const std::string start = str(need(doc, "", "start"), "start");
  s.start = -1;
  for (std::size_t i = 0; i < s.exits.size(); ++i)
    if (s.exits[i].name == start) s.start = static_cast<int>(i);
  if (s.start < 0) bad("start", "unknown exit '" + input::quote(start) + "'");
}

// Walls: each workspace edge minus the openings on it (exits bucketed by
// edge first, so the work is linear in edges plus exits).
void build_walls(SScene& s) {
  const std::size_t nw = s.workspace.size();
  std::vector<std::vector<const SExit*>> on_edge(nw);
  for (const auto& e : s.exits) on_edge[static_cast<std::size_t>(e.edge)].push_back(&e);
  for (std::size_t k = 0; k < nw; ++k) {
    P u = s.workspace[k], v = s.workspace[(k + 1) % nw];
    const double L = dist(u, v);
    std::vector<std::pair<double, double>> gaps;
    for (const SExit* e : on_edge[k]) {
      double t0 = dot(e->a - u, v - u) / L, t1 = dot(e->b - u, v - u) / L;
      gaps.emplace_back(std::min(t0, t1), std::max(t0, t1));
    }
    std::sort(gaps.begin(), gaps.end());
    double from = 0;
    auto piece = [&](double t0, double t1) {
      if (t1 - t0 > 1e-12 * s.scale) s.walls.push_back({u + (t0 / L) * (v - u), u + (t1 / L) * (v - u)});
    };
    for (auto [g0, g1] : gaps) {
      piece(from, g0);
      from = std::max(from, g1);
    }
    piece(from, L);
  }
}

// The given exit_travel matrix: square, >= 0, zero diagonal.
void read_travel_matrix(const json& m, SScene& s) {
  const std::size_t ne = s.exits.size();
  if (!m.is_array() || m.size() != ne) bad("exit_travel", "must be a " + std::to_string(ne) + " x " + std::to_string(ne) + " matrix");
  for (std::size_t i = 0; i < ne; ++i) {
    const json& row = m[i];
    if (!row.is_array() || row.size() != ne) bad(idx("exit_travel", i), "must have " + std::to_string(ne) + " entries");
    for (std::size_t j = 0; j < ne; ++j) {
      double x = num(row[j], idx(idx("exit_travel", i), j));
      if (x < 0 || (i == j && x != 0)) bad(idx(idx("exit_travel", i), j), "must be >= 0 with a zero diagonal");
      s.travel[i][j] = x;
    }
  }
}

// Exit travel: given, or the shorter boundary walk between midpoints; then
// closed under shortest paths.
void read_travel(const json& doc, SScene& s) {
  const std::size_t ne = s.exits.size(), nw = s.workspace.size();
  s.travel.assign(ne, std::vector<double>(ne, 0.0));
  if (auto it = doc.find("exit_travel"); it != doc.end()) {
    s.travel_derived = false;
    read_travel_matrix(*it, s);
  } else {
    std::vector<double> at_vertex(nw + 1, 0.0);
    for (std::size_t k = 0; k < nw; ++k) at_vertex[k + 1] = at_vertex[k] + dist(s.workspace[k], s.workspace[(k + 1) % nw]);
    const double perimeter = at_vertex[nw];
    std::vector<double> arc;
    for (const auto& e : s.exits) arc.push_back(at_vertex[e.edge] + dist(s.workspace[e.edge], e.mid()));
    for (std::size_t i = 0; i < ne; ++i)
      for (std::size_t j = 0; j < ne; ++j) {
        double d = std::abs(arc[i] - arc[j]);
        s.travel[i][j] = i == j ? 0.0 : std::min(d, perimeter - d);
      }
  }
  for (std::size_t k = 0; k < ne; ++k)
    for (std::size_t i = 0; i < ne; ++i)
      for (std::size_t j = 0; j < ne; ++j) s.travel[i][j] = std::min(s.travel[i][j], s.travel[i][k] + s.travel[k][j]);
}

// One object's shape: a polygon, a rectangle or a Tetris piece.
Poly read_shape(const json& o, const std::string& p) {
  if (auto it = o.find("polygon"); it != o.end()) return polygon(*it, key(p, "polygon"));
  if (auto it = o.find("rectangle"); it != o.end()) {
    const std::string rp = key(p, "rectangle");
    const json& size = need(*it, rp, "size");
    if (!size.is_array() || size.size() != 2) bad(key(rp, "size"), "must be [length, width]");
    return ccw(rect_poly(point(need(*it, rp, "center"), key(rp, "center")), pos(size[0], idx(key(rp, "size"), 0)),
                         pos(size[1], idx(key(rp, "size"), 1)), opt_num(*it, "angle", 0.0, rp)));
  }
  if (auto it = o.find("piece"); it != o.end()) {
    const std::string pp = key(p, "piece");
    return ccw(piece_poly(str(need(*it, pp, "kind"), key(pp, "kind")), point(need(*it, pp, "center"), key(pp, "center")),
                          pos(need(*it, pp, "cell"), key(pp, "cell")), opt_num(*it, "angle", 0.0, pp), key(pp, "kind")));
  }
  bad(p, "needs one of 'polygon', 'rectangle', 'piece'");
}

// Objects: unique names, optional integer level, a shape.
void read_objects(const json& doc, SScene& s) {
  const json& objs = need(doc, "", "objects");
  if (!objs.is_array()) bad("objects", "must be an array");
  std::set<std::string> names;
  for (std::size_t i = 0; i < objs.size(); ++i) {
    const std::string p = idx("objects", i);
    const json& o = objs[i];
    SObject so;
    so.name = str(need(o, p, "name"), key(p, "name"));
    if (!names.insert(so.name).second) bad(key(p, "name"), "duplicate object name '" + input::quote(so.name) + "'");
    if (auto it = o.find("level"); it != o.end()) {
      if (!it->is_number_integer()) bad(key(p, "level"), "must be an integer");
      so.level = static_cast<int>(it->get<long long>());
    }
    so.shape = read_shape(o, p);
    s.objects.push_back(std::move(so));
  }
}

}  // namespace

SScene read_scene_json(const json& doc) {
  if (!doc.is_object()) bad("", "a crp-scene must be a JSON object");
  if (str(need(doc, "", "format"), "format") != "crp-scene") bad("format", "expected \"crp-scene\"");
  SScene s;
  if (auto it = doc.find("name"); it != doc.end() && it->is_string()) s.name = it->get<std::string>();
  read_room(doc, s);
  read_robot(doc, s);
  read_exits(doc, s);
  build_walls(s);
  read_travel(doc, s);
  read_objects(doc, s);
  return s;
}

}  // namespace crp::scene_check
