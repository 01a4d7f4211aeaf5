// Reader and writer of crp-scene v1 (docs/scene.md): the workspace, static
// obstacles, exits on the boundary, objects, robot and gripper of the paper's
// Section 2 / 3.2 setting. Validation is strict: every violation is one
// InputError naming the rule and the JSON path; nothing is half-read.
#include "cgal_ops.hpp"
#include "plane.hpp"

#include <crp/input.hpp>
#include <crp/json_path.hpp>
#include <crp/geometry.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

namespace crp::geo {

using nlohmann::json;
using namespace pl;

double Robot::planning_radius() const {
  if (!footprint) return radius;
  return std::max(radius, 0.5 * std::hypot(footprint->x, footprint->y));
}

double polygon_area(const Polygon& p) {
  double s = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) s += pl::cross(p[i], p[(i + 1) % n]);
  return 0.5 * s;
}

Polygon rectangle(Point c, double length, double width, double angle_deg) {
  // The rectangle's frame: the columns of the rotation by its angle (along,
  // across). Corners are summed left to right, centre first, as Eigen
  // evaluates c + a + b coefficient-wise (the shipped scenes' bits depend on it).
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle_deg * std::numbers::pi / 180.0).toRotationMatrix();
  const Eigen::Vector2d u = R.col(0), v = R.col(1), o = vec(c);
  const double hl = length / 2, hw = width / 2;
  return {pt(o + (-hl) * u + (-hw) * v), pt(o + hl * u + (-hw) * v), pt(o + hl * u + hw * v),
          pt(o + (-hl) * u + hw * v)};
}

Polygon tetris_piece(std::string_view kind, Point c, double cell, double angle_deg) {
  static const std::vector<std::pair<std::string, std::vector<Point>>> outlines = {
      {"I", {{0, 0}, {4, 0}, {4, 1}, {0, 1}}},
      {"O", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}},
      {"T", {{0, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}},
      {"S", {{0, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {1, 2}, {1, 1}, {0, 1}}},
      {"Z", {{1, 0}, {3, 0}, {3, 1}, {2, 1}, {2, 2}, {0, 2}, {0, 1}, {1, 1}}},
      {"L", {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {0, 1}}},
      {"J", {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}}},
  };
  for (const auto& [name, pts] : outlines) {
    if (name != kind) continue;
    pl::Box b;
    for (auto p : pts) b.add(p);
    Point mid{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2};
    const Eigen::Rotation2Dd rot(angle_deg * std::numbers::pi / 180.0);
    Polygon out;
    for (auto p : pts) out.push_back(c + pl::pt(rot * pl::vec(cell * (p - mid))));
    return out;
  }
  throw InputError("unknown piece kind '" + std::string(kind) + "' (known: I, O, T, S, Z, L, J)");
}

std::vector<std::vector<double>> boundary_travel(const Polygon& w, const std::vector<Exit>& exits) {
  const std::size_t n = w.size();
  std::vector<double> start(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) start[i + 1] = start[i] + pl::dist(w[i], w[(i + 1) % n]);
  const double perimeter = start[n];
  std::vector<double> s;
  for (const auto& e : exits) s.push_back(start[e.edge] + pl::dist(w[e.edge], e.mid()));
  std::vector<std::vector<double>> d(exits.size(), std::vector<double>(exits.size(), 0.0));
  for (std::size_t i = 0; i < exits.size(); ++i)
    for (std::size_t j = 0; j < exits.size(); ++j) {
      double a = std::abs(s[i] - s[j]);
      d[i][j] = i == j ? 0.0 : std::min(a, perimeter - a);
    }
  return d;
}

namespace {

using json_path::at;
using json_path::dot;

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    json_path::fail(source_, path, what);
  }

  void object(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, std::string("must be a JSON object, got ") + v.type_name());
  }

  // Rejects keys outside `allowed` (strictness where required fields live).
  void only(const json& obj, const std::string& path, std::initializer_list<const char*> allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || it.key() == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(dot(path, it.key().c_str()), "unknown field (allowed here: " + list + ")");
      }
    }
  }

  const json& field(const json& obj, const std::string& path, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing required field '") + key + "'");
    return *it;
  }

  std::string name(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, std::string("must be a string, got ") + v.type_name());
    auto s = v.get<std::string>();
    if (s.empty()) fail(path, "must be a non-empty string");
    return s;
  }

  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, std::string("must be a number, got ") + v.type_name());
    double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "must be finite");
    return x;
  }
  double positive(const json& v, const std::string& path) const {
    double x = number(v, path);
    if (x <= 0) fail(path, "must be > 0, got " + v.dump());
    return x;
  }
  int integer(const json& v, const std::string& path, int lo, int hi) const {
    if (!v.is_number_integer()) fail(path, std::string("must be an integer, got ") + v.dump());
    long long x = v.get<long long>();
    if (x < lo || x > hi) fail(path, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump());
    return static_cast<int>(x);
  }

  Point point(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2) fail(path, "a point must be an array [x, y], got " + v.dump());
    return {number(v[0], at(path, 0)), number(v[1], at(path, 1))};
  }

  Polygon polygon(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, std::string("a polygon must be an array of [x, y] points, got ") + v.type_name());
    if (v.size() < 3) fail(path, "a polygon needs at least 3 vertices, got " + std::to_string(v.size()));
    Polygon p;
    for (std::size_t i = 0; i < v.size(); ++i) p.push_back(point(v[i], at(path, i)));
    return finish(std::move(p), path);
  }

  Polygon finish(Polygon p, const std::string& path) const {
    if (!cg::is_simple(to_pts(p))) fail(path, "polygon is not simple (self-intersecting or with a repeated vertex)");
    double a = polygon_area(p);
    if (std::abs(a) <= 0) fail(path, "polygon has zero area");
    if (a < 0) std::reverse(p.begin(), p.end());
    return p;
  }

 private:
  std::string_view source_;
};

json point_json(Point p) { return json::array({p.x, p.y}); }
json polygon_json(const Polygon& poly) {
  json a = json::array();
  for (auto p : poly) a.push_back(point_json(p));
  return a;
}

}  // namespace

namespace {

// Stages of parse_scene, in the order the document is checked (the first
// violation found is the one reported).

void read_header(const Reader& rd, const json& doc, Scene& s) {
  rd.object(doc, "");
  rd.only(doc, "", {"format", "version", "name", "workspace", "obstacles", "exits", "exit_travel", "start",
                    "robot", "gripper", "objects", "planner", "timing", "meta"});
  const json& fmt = rd.field(doc, "", "format");
  if (!fmt.is_string() || fmt.get<std::string>() != "crp-scene") rd.fail("format", "expected \"crp-scene\", got " + fmt.dump());
  const json& ver = rd.field(doc, "", "version");
  if (!ver.is_number_integer() || ver.get<long long>() != 1)
    rd.fail("version", "unsupported version " + ver.dump() + " (this reader knows version 1)");
  if (auto it = doc.find("name"); it != doc.end()) {
    if (!it->is_string()) rd.fail("name", std::string("must be a string, got ") + it->type_name());
    s.name = it->get<std::string>();
  }
  if (auto it = doc.find("meta"); it != doc.end()) {
    rd.object(*it, "meta");
    s.meta = *it;
  }
}

// Robot and gripper come first: exits are checked against the robot's size.
void read_robot_and_gripper(const Reader& rd, const json& doc, Scene& s) {
  const json& robot = rd.field(doc, "", "robot");
  rd.object(robot, "robot");
  rd.only(robot, "robot", {"radius", "footprint"});
  s.robot.radius = rd.positive(rd.field(robot, "robot", "radius"), "robot.radius");
  if (auto it = robot.find("footprint"); it != robot.end()) {
    rd.object(*it, "robot.footprint");
    rd.only(*it, "robot.footprint", {"length", "width"});
    s.robot.footprint = Point{rd.positive(rd.field(*it, "robot.footprint", "length"), "robot.footprint.length"),
                              rd.positive(rd.field(*it, "robot.footprint", "width"), "robot.footprint.width")};
  }
  const json& grip = rd.field(doc, "", "gripper");
  rd.object(grip, "gripper");
  rd.only(grip, "gripper", {"max_opening", "finger", "reach"});
  s.gripper.max_opening = rd.positive(rd.field(grip, "gripper", "max_opening"), "gripper.max_opening");
  s.gripper.reach = rd.positive(rd.field(grip, "gripper", "reach"), "gripper.reach");
  const json& finger = rd.field(grip, "gripper", "finger");
  rd.object(finger, "gripper.finger");
  rd.only(finger, "gripper.finger", {"width", "depth"});
  s.gripper.finger_width = rd.positive(rd.field(finger, "gripper.finger", "width"), "gripper.finger.width");
  s.gripper.finger_depth = rd.positive(rd.field(finger, "gripper.finger", "depth"), "gripper.finger.depth");
}

void read_planner(const Reader& rd, const json& doc, Scene& s) {
  auto it = doc.find("planner");
  if (it == doc.end()) return;
  rd.object(*it, "planner");
  rd.only(*it, "planner", {"disc_sides", "grasp_positions", "base_model", "base_angles", "antipodal_tolerance"});
  if (auto f = it->find("base_model"); f != it->end()) {
    if (!f->is_string() || (*f != "discrete" && *f != "continuous"))
      rd.fail("planner.base_model", "must be \"discrete\" or \"continuous\"");
    s.planner.continuous_base = *f == "continuous";
  }
  if (s.planner.continuous_base && it->contains("base_angles"))
    rd.fail("planner.base_angles", "not allowed with planner.base_model \"continuous\"");
  if (auto f = it->find("disc_sides"); f != it->end()) s.planner.disc_sides = rd.integer(*f, "planner.disc_sides", 4, 256);
  if (auto f = it->find("grasp_positions"); f != it->end())
    s.planner.grasp_positions = rd.integer(*f, "planner.grasp_positions", 1, 50);
  if (auto f = it->find("base_angles"); f != it->end()) {
    if (!f->is_array() || f->empty()) rd.fail("planner.base_angles", "must be a non-empty array of angles in degrees");
    s.planner.base_angles.clear();
    for (std::size_t i = 0; i < f->size(); ++i) {
      double a = rd.number((*f)[i], at("planner.base_angles", i));
      if (a < -180 || a > 180) rd.fail(at("planner.base_angles", i), "must be in [-180, 180] degrees");
      s.planner.base_angles.push_back(a);
    }
  }
  if (auto f = it->find("antipodal_tolerance"); f != it->end()) {
    double a = rd.number(*f, "planner.antipodal_tolerance");
    if (a < 0 || a > 45) rd.fail("planner.antipodal_tolerance", "must be in [0, 45] degrees");
    s.planner.antipodal_tolerance = a;
  }
}

void read_timing(const Reader& rd, const json& doc, Scene& s) {
  auto it = doc.find("timing");
  if (it == doc.end()) return;
  rd.object(*it, "timing");
  rd.only(*it, "timing", {"speed", "grasp_s", "release_s"});
  s.timing.given = true;
  s.timing.speed = rd.positive(rd.field(*it, "timing", "speed"), "timing.speed");
  s.timing.grasp_s = rd.number(rd.field(*it, "timing", "grasp_s"), "timing.grasp_s");
  s.timing.release_s = rd.number(rd.field(*it, "timing", "release_s"), "timing.release_s");
  if (s.timing.grasp_s < 0) rd.fail("timing.grasp_s", "must be >= 0");
  if (s.timing.release_s < 0) rd.fail("timing.release_s", "must be >= 0");
}

void read_obstacles(const Reader& rd, const json& doc, Scene& s, double eps) {
  auto it = doc.find("obstacles");
  if (it == doc.end()) return;
  if (!it->is_array()) rd.fail("obstacles", "must be an array");
  for (std::size_t i = 0; i < it->size(); ++i) {
    const std::string path = at("obstacles", i);
    const json& o = (*it)[i];
    rd.object(o, path);
    rd.only(o, path, {"name", "polygon"});
    std::string nm = "obstacle" + std::to_string(i);
    if (auto n = o.find("name"); n != o.end()) nm = rd.name(*n, dot(path, "name"));
    Polygon p = rd.polygon(rd.field(o, path, "polygon"), dot(path, "polygon"));
    if (!pl::polygon_inside(p, s.workspace, eps)) rd.fail(path, "obstacle is not inside the workspace");
    s.obstacles.push_back(std::move(p));
    s.obstacle_names.push_back(nm);
  }
}

// One exit: a segment on one workspace edge, wide enough, not overlapping
// the exits before it.
Exit read_exit(const Reader& rd, const json& e, const std::string& path, const Scene& s, double on_tol,
               std::set<std::string>& names) {
  const std::size_t nw = s.workspace.size();
  rd.object(e, path);
  rd.only(e, path, {"name", "from", "to"});
  Exit x;
  x.name = rd.name(rd.field(e, path, "name"), dot(path, "name"));
  if (!names.insert(x.name).second) rd.fail(dot(path, "name"), "duplicate exit name '" + x.name + "'");
  x.a = rd.point(rd.field(e, path, "from"), dot(path, "from"));
  x.b = rd.point(rd.field(e, path, "to"), dot(path, "to"));
  x.edge = -1;
  for (std::size_t k = 0; k < nw && x.edge < 0; ++k) {
    Point u = s.workspace[k], v = s.workspace[(k + 1) % nw];
    if (pl::dist_point_segment(x.a, u, v) <= on_tol && pl::dist_point_segment(x.b, u, v) <= on_tol)
      x.edge = static_cast<int>(k);
  }
  if (x.edge < 0) rd.fail(path, "exit is not a segment on one edge of the workspace boundary");
  // Orient along the edge direction.
  Point u = s.workspace[x.edge], v = s.workspace[(x.edge + 1) % nw];
  if (pl::dot(x.b - x.a, v - u) < 0) std::swap(x.a, x.b);
  // The planner grows walls by the polygon circumscribing the disc, so the
  // opening must exceed that polygon's width for the robot to pass.
  double width = pl::dist(x.a, x.b);
  double need = 2 * s.robot.planning_radius() / std::cos(std::numbers::pi / s.planner.disc_sides) * (1 + 1e-6);
  if (width < need)
    rd.fail(path, "exit width " + std::to_string(width) + " is too narrow for the robot (needs " +
                      std::to_string(need) + ": diameter 2 x " + std::to_string(s.robot.planning_radius()) +
                      " on a " + std::to_string(s.planner.disc_sides) + "-gon)");
  for (std::size_t j = 0; j < s.exits.size(); ++j) {
    const Exit& y = s.exits[j];
    if (y.edge != x.edge) continue;
    double a0 = pl::dot(x.a - u, v - u), a1 = pl::dot(x.b - u, v - u);
    double b0 = pl::dot(y.a - u, v - u), b1 = pl::dot(y.b - u, v - u);
    if (a0 < b1 && b0 < a1) rd.fail(path, "exit overlaps " + at("exits", j));
  }
  return x;
}

void read_exits_and_start(const Reader& rd, const json& doc, Scene& s, double on_tol) {
  const json& exits = rd.field(doc, "", "exits");
  if (!exits.is_array() || exits.empty()) rd.fail("exits", "must be a non-empty array");
  // The exit travel matrix has |E|^2 entries and its closure costs |E|^3: a
  // bound on |E| keeps the work near the file's size (docs/scene.md).
  constexpr std::size_t kMaxExits = 1024;
  if (exits.size() > kMaxExits)
    rd.fail("exits", std::to_string(exits.size()) + " exits; at most " + std::to_string(kMaxExits) + " are read");
  std::set<std::string> exit_names;
  for (std::size_t i = 0; i < exits.size(); ++i) {
    const std::string path = at("exits", i);
    s.exits.push_back(read_exit(rd, exits[i], path, s, on_tol, exit_names));
  }
  const std::string start = rd.name(rd.field(doc, "", "start"), "start");
  s.start = -1;
  for (std::size_t i = 0; i < s.exits.size(); ++i)
    if (s.exits[i].name == start) s.start = static_cast<int>(i);
  if (s.start < 0) rd.fail("start", "unknown exit '" + start + "'");
}

void read_exit_travel(const Reader& rd, const json& doc, Scene& s) {
  const std::size_t ne = s.exits.size();
  auto it = doc.find("exit_travel");
  if (it == doc.end()) {
    s.exit_travel = boundary_travel(s.workspace, s.exits);
    s.travel_derived = true;
    return;
  }
  if (!it->is_array() || it->size() != ne) rd.fail("exit_travel", "must be a " + std::to_string(ne) + " x " + std::to_string(ne) + " matrix");
  s.exit_travel.assign(ne, std::vector<double>(ne, 0.0));
  for (std::size_t i = 0; i < ne; ++i) {
    const json& row = (*it)[i];
    if (!row.is_array() || row.size() != ne) rd.fail(at("exit_travel", i), "row must have " + std::to_string(ne) + " entries");
    for (std::size_t j = 0; j < ne; ++j) {
      double x = rd.number(row[j], at(at("exit_travel", i), j));
      if (x < 0) rd.fail(at(at("exit_travel", i), j), "must be >= 0");
      if (i == j && x != 0) rd.fail(at(at("exit_travel", i), j), "diagonal must be 0");
      s.exit_travel[i][j] = x;
    }
  }
  s.travel_derived = false;
}

// The object's footprint from exactly one of polygon / rectangle / piece.
void read_shape(const Reader& rd, const json& o, const std::string& path, SceneObject& so) {
  if (auto it = o.find("polygon"); it != o.end()) {
    so.shape = rd.polygon(*it, dot(path, "polygon"));
    so.source = json{{"polygon", *it}};
  } else if (auto it = o.find("rectangle"); it != o.end()) {
    const std::string rp = dot(path, "rectangle");
    rd.object(*it, rp);
    rd.only(*it, rp, {"center", "size", "angle"});
    Point c = rd.point(rd.field(*it, rp, "center"), dot(rp, "center"));
    const json& size = rd.field(*it, rp, "size");
    if (!size.is_array() || size.size() != 2) rd.fail(dot(rp, "size"), "must be [length, width]");
    double l = rd.positive(size[0], at(dot(rp, "size"), 0)), w = rd.positive(size[1], at(dot(rp, "size"), 1));
    double ang = 0;
    if (auto a = it->find("angle"); a != it->end()) ang = rd.number(*a, dot(rp, "angle"));
    so.shape = rd.finish(rectangle(c, l, w, ang), rp);
    so.source = json{{"rectangle", *it}};
  } else {
    const json& pc = o["piece"];
    const std::string pp = dot(path, "piece");
    rd.object(pc, pp);
    rd.only(pc, pp, {"kind", "cell", "center", "angle"});
    std::string kind = rd.name(rd.field(pc, pp, "kind"), dot(pp, "kind"));
    double cell = rd.positive(rd.field(pc, pp, "cell"), dot(pp, "cell"));
    Point c = rd.point(rd.field(pc, pp, "center"), dot(pp, "center"));
    double ang = 0;
    if (auto a = pc.find("angle"); a != pc.end()) ang = rd.number(*a, dot(pp, "angle"));
    try {
      so.shape = rd.finish(tetris_piece(kind, c, cell, ang), pp);
    } catch (const InputError& e) {
      rd.fail(dot(pp, "kind"), e.what());
    }
    so.source = json{{"piece", pc}};
  }
}

void read_objects(const Reader& rd, const json& doc, Scene& s, double eps) {
  const json& objs = rd.field(doc, "", "objects");
  if (!objs.is_array()) rd.fail("objects", "must be an array");
  std::set<std::string> names;
  for (std::size_t i = 0; i < objs.size(); ++i) {
    const std::string path = at("objects", i);
    const json& o = objs[i];
    rd.object(o, path);
    rd.only(o, path, {"name", "polygon", "rectangle", "piece", "level"});
    SceneObject so;
    so.name = rd.name(rd.field(o, path, "name"), dot(path, "name"));
    if (!names.insert(so.name).second) rd.fail(dot(path, "name"), "duplicate object name '" + so.name + "'");
    int shapes = int(o.contains("polygon")) + int(o.contains("rectangle")) + int(o.contains("piece"));
    if (shapes != 1) rd.fail(path, "needs exactly one of 'polygon', 'rectangle', 'piece'");
    if (auto it = o.find("level"); it != o.end()) so.level = rd.integer(*it, dot(path, "level"), 0, 1000);
    read_shape(rd, o, path, so);
    if (!pl::polygon_inside(so.shape, s.workspace, eps)) rd.fail(path, "object '" + so.name + "' is not inside the workspace");
    for (std::size_t j = 0; j < s.obstacles.size(); ++j)
      if (pl::interiors_overlap(so.shape, s.obstacles[j], eps))
        rd.fail(path, "object '" + so.name + "' overlaps " + at("obstacles", j));
    for (std::size_t j = 0; j < s.objects.size(); ++j)
      if (s.objects[j].level == so.level && pl::interiors_overlap(so.shape, s.objects[j].shape, eps))
        rd.fail(path, "object '" + so.name + "' overlaps " + at("objects", j) + " ('" + s.objects[j].name +
                          "') on the same level " + std::to_string(so.level) + " (stacked objects need distinct levels)");
    s.objects.push_back(std::move(so));
  }
}

}  // namespace

Scene parse_scene(const json& doc, std::string_view source) {
  Reader rd(source);
  Scene s;
  read_header(rd, doc, s);
  read_robot_and_gripper(rd, doc, s);
  read_planner(rd, doc, s);
  read_timing(rd, doc, s);
  s.workspace = rd.polygon(rd.field(doc, "", "workspace"), "workspace");
  const pl::Box wb = pl::box_of(s.workspace);
  const double scale = std::hypot(wb.x1 - wb.x0, wb.y1 - wb.y0);
  const double eps = 1e-9 * scale;      // overlap tolerance
  const double on_tol = 1e-6 * scale;   // "exit lies on the boundary" tolerance
  read_obstacles(rd, doc, s, eps);
  read_exits_and_start(rd, doc, s, on_tol);
  read_exit_travel(rd, doc, s);
  read_objects(rd, doc, s, eps);
  return s;
}

Scene read_scene(const std::string& path) {
  const std::string text = input::read_file(path);  // regular files, size limit (docs/formats.md)
  json doc;
  try {
    doc = input::parse_json(text, path);  // nesting limit, before the document is built
  } catch (const json::exception& e) {    // parse_error, and out_of_range for e.g. 1e309
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  return parse_scene(doc, path);
}

json scene_to_json(const Scene& s) {
  json j;
  j["format"] = "crp-scene";
  j["version"] = 1;
  if (!s.name.empty()) j["name"] = s.name;
  j["workspace"] = polygon_json(s.workspace);
  if (!s.obstacles.empty()) {
    json obs = json::array();
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      obs.push_back(json{{"name", i < s.obstacle_names.size() ? s.obstacle_names[i] : "obstacle" + std::to_string(i)},
                         {"polygon", polygon_json(s.obstacles[i])}});
    j["obstacles"] = obs;
  }
  json ex = json::array();
  for (const auto& e : s.exits) ex.push_back(json{{"name", e.name}, {"from", point_json(e.a)}, {"to", point_json(e.b)}});
  j["exits"] = ex;
  if (!s.travel_derived) j["exit_travel"] = s.exit_travel;
  j["start"] = s.exits.at(s.start).name;
  json robot{{"radius", s.robot.radius}};
  if (s.robot.footprint) robot["footprint"] = json{{"length", s.robot.footprint->x}, {"width", s.robot.footprint->y}};
  j["robot"] = robot;
  j["gripper"] = json{{"max_opening", s.gripper.max_opening},
                      {"finger", {{"width", s.gripper.finger_width}, {"depth", s.gripper.finger_depth}}},
                      {"reach", s.gripper.reach}};
  json objs = json::array();
  for (const auto& o : s.objects) {
    json x{{"name", o.name}};
    if (o.source.is_object() && !o.source.empty())
      for (auto it = o.source.begin(); it != o.source.end(); ++it) x[it.key()] = it.value();
    else
      x["polygon"] = polygon_json(o.shape);
    if (o.level != 0) x["level"] = o.level;
    objs.push_back(x);
  }
  j["objects"] = objs;
  // The whole robot model is written (docs/scene.md, "Base models").
  j["planner"] = json{{"disc_sides", s.planner.disc_sides},
                      {"grasp_positions", s.planner.grasp_positions},
                      {"base_model", s.planner.continuous_base ? "continuous" : "discrete"},
                      {"antipodal_tolerance", s.planner.antipodal_tolerance}};
  if (!s.planner.continuous_base) j["planner"]["base_angles"] = s.planner.base_angles;
  if (s.timing.given)
    j["timing"] = json{{"speed", s.timing.speed}, {"grasp_s", s.timing.grasp_s}, {"release_s", s.timing.release_s}};
  if (!s.meta.empty()) j["meta"] = s.meta;
  return j;
}

}  // namespace crp::geo
