// Cairo rendering of scenes and scene plans to PNG or SVG (docs/scene.md):
// workspace, obstacles, exits, objects numbered in removal order, grasps,
// base poses and the robot's paths, as in the paper's Figs. 2, 3 and 10.
#include "plane.hpp"

#include <crp/geometry.hpp>

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace crp::geo {

using nlohmann::json;
using namespace pl;

namespace {

struct View {
  double s = 1, ox = 0, oy = 0, H = 0;
  Point map(Point p) const { return {ox + s * p.x, H - (oy + s * p.y)}; }
};

void path_of(cairo_t* cr, const View& v, const std::vector<Point>& pts, bool close) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    Point q = v.map(pts[i]);
    if (i == 0) cairo_move_to(cr, q.x, q.y);
    else cairo_line_to(cr, q.x, q.y);
  }
  if (close) cairo_close_path(cr);
}

std::vector<Point> points(const json& a) {
  std::vector<Point> out;
  if (!a.is_array()) return out;
  for (const auto& p : a)
    if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
      out.push_back({p[0].get<double>(), p[1].get<double>()});
  return out;
}

Point centroid(const Polygon& p) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    double c = cross(p[i], p[(i + 1) % n]);
    a += c;
    cx += (p[i].x + p[(i + 1) % n].x) * c;
    cy += (p[i].y + p[(i + 1) % n].y) * c;
  }
  return {cx / (3 * a), cy / (3 * a)};
}

void label(cairo_t* cr, Point at, const std::string& text, double size) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_move_to(cr, at.x - ext.width / 2 - ext.x_bearing, at.y - ext.height / 2 - ext.y_bearing);
  cairo_show_text(cr, text.c_str());
}

void draw_room(cairo_t* cr, const View& v, const Scene& s) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  path_of(cr, v, s.workspace, true);
  cairo_set_source_rgb(cr, 0.96, 0.96, 0.94);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 3);
  cairo_stroke(cr);
  for (const auto& o : s.obstacles) {
    path_of(cr, v, o, true);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_fill(cr);
  }
}

// Objects, lowest level first; those removed before step `last` (when
// drawing a state) greyed out, the others labelled with their plan step.
void draw_objects(cairo_t* cr, const View& v, const Scene& s, const std::map<std::string, int>& order, int upto,
                  int last) {
  std::vector<int> idx(s.objects.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return s.objects[a].level < s.objects[b].level; });
  for (int k : idx) {
    const auto& o = s.objects[k];
    auto it = order.find(o.name);
    const bool gone = upto >= 0 && it != order.end() && it->second < last;
    path_of(cr, v, o.shape, true);
    if (gone) {
      cairo_set_source_rgba(cr, 0.6, 0.6, 0.6, 0.25);
      cairo_fill_preserve(cr);
      cairo_set_source_rgba(cr, 0.4, 0.4, 0.4, 0.6);
      double dash[] = {4.0};
      cairo_set_dash(cr, dash, 1, 0);
      cairo_set_line_width(cr, 1);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      continue;
    }
    const double shade = 0.15 * std::min(o.level, 3);
    cairo_set_source_rgba(cr, 0.35 - shade, 0.75 - shade, 0.35 - shade, 0.9);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    if (it != order.end()) {
      cairo_set_source_rgb(cr, 0, 0, 0);
      label(cr, v.map(centroid(o.shape)), std::to_string(it->second + 1), std::clamp(16 * v.s, 8.0, 16.0));
    }
  }
}

void draw_exits(cairo_t* cr, const View& v, const Scene& s) {
  for (const auto& e : s.exits) {
    Point a = v.map(e.a), b = v.map(e.b);
    cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
    cairo_set_line_width(cr, 7);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    cairo_stroke(cr);
    Point m = v.map(e.mid());
    Point c = v.map(centroid(s.workspace));
    Point d = m - c;
    double l = norm(d);
    cairo_set_source_rgb(cr, 0.7, 0, 0);
    label(cr, m + (14.0 / l) * d, e.name, 13);
  }
}

// One plan step: its fingers, both paths, and the base disc.
void draw_step(cairo_t* cr, const View& v, const Scene& s, const json& st) {
  const double px = std::max(1.0, v.s * 2);
  if (st.contains("grasp") && st["grasp"].contains("fingers"))
    for (const auto& f : st["grasp"]["fingers"]) {
      path_of(cr, v, points(f), true);
      cairo_set_source_rgba(cr, 0.2, 0.2, 0.6, 0.8);
      cairo_fill(cr);
    }
  if (st.contains("path_in")) {
    path_of(cr, v, points(st["path_in"]), false);
    cairo_set_source_rgba(cr, 0.1, 0.3, 0.9, 0.75);
    cairo_set_line_width(cr, std::max(1.5, px));
    cairo_stroke(cr);
  }
  if (st.contains("path_out")) {
    path_of(cr, v, points(st["path_out"]), false);
    cairo_set_source_rgba(cr, 0.95, 0.5, 0.0, 0.75);
    double dash[] = {6.0, 3.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, std::max(1.5, px));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  if (st.contains("base")) {
    auto b = points(json::array({st["base"]}));
    if (!b.empty()) {
      Point c = v.map(b[0]);
      cairo_arc(cr, c.x, c.y, s.robot.radius * v.s, 0, 2 * std::acos(-1.0));
      cairo_set_source_rgba(cr, 0.1, 0.3, 0.9, 0.25);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.1, 0.2, 0.6);
      cairo_set_line_width(cr, 1);
      cairo_stroke(cr);
    }
  }
}

void draw(cairo_t* cr, const View& v, const Scene& s, const json* plan, int upto) {
  draw_room(cr, v, s);
  // Removal order from the plan.
  std::map<std::string, int> order;
  const json* steps = nullptr;
  if (plan && plan->contains("steps") && (*plan)["steps"].is_array()) {
    steps = &(*plan)["steps"];
    for (std::size_t i = 0; i < steps->size(); ++i)
      if ((*steps)[i].contains("object") && (*steps)[i]["object"].is_string())
        order[(*steps)[i]["object"].get<std::string>()] = static_cast<int>(i);
  }
  const int nsteps = steps ? static_cast<int>(steps->size()) : 0;
  const int last = upto < 0 ? nsteps : std::min(upto, nsteps);
  draw_objects(cr, v, s, order, upto, last);
  draw_exits(cr, v, s);
  if (!steps) return;
  const int from = upto < 0 ? 0 : std::min(upto, nsteps - 1);
  const int to = upto < 0 ? nsteps : std::min(upto + 1, nsteps);
  for (int i = from; i < to && i >= 0; ++i) draw_step(cr, v, s, (*steps)[i]);
}

}  // namespace

void render(const Scene& s, const json* plan, const std::string& out, int upto, int pixels) {
  const bool svg = out.size() >= 4 && out.substr(out.size() - 4) == ".svg";
  const bool png = out.size() >= 4 && out.substr(out.size() - 4) == ".png";
  if (!svg && !png) throw UsageError("output '" + out + "' must end in .png or .svg");
  if (pixels < 100 || pixels > 8000) throw UsageError("image size must be in [100, 8000] pixels");
  Box b = box_of(s.workspace);
  const double margin = 30;
  const double w = b.x1 - b.x0, h = b.y1 - b.y0;
  View v;
  v.s = (pixels - 2 * margin) / std::max(w, h);
  const double W = std::ceil(w * v.s + 2 * margin), H = std::ceil(h * v.s + 2 * margin);
  v.ox = margin - b.x0 * v.s;
  v.oy = margin - b.y0 * v.s;
  v.H = H;
  const std::string tmp = out + ".tmp-render";
  cairo_surface_t* surf = svg ? cairo_svg_surface_create(tmp.c_str(), W, H)
                              : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(W), static_cast<int>(H));
  cairo_t* cr = cairo_create(surf);
  draw(cr, v, s, plan, upto);
  cairo_destroy(cr);
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (png) status = cairo_surface_write_to_png(surf, tmp.c_str());
  cairo_surface_finish(surf);
  if (svg) status = cairo_surface_status(surf);
  cairo_surface_destroy(surf);
  if (status != CAIRO_STATUS_SUCCESS || std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(out + ": cannot write image (" + cairo_status_to_string(status) + ")");
  }
}

}  // namespace crp::geo
