// Draws an MPSAT embedding in the style of the paper's Fig. 4 (Section 4.1)
// with Cairo: variables as boxes on a horizontal line in order, positive
// clauses above and negative clauses below, each clause a horizontal bar at
// its height (nesting depth) with one vertical leg per variable, legs placed
// left to right in the embedding's leg order. SVG, PNG or PDF.
#include "internal.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <functional>

namespace crp::mpsat {
namespace {

struct Layout {
  double width = 0, height = 0;
  double margin = 24, legsp = 14, colw = 70, boxw = 40, boxh = 28, levelh = 26, line_y = 0;
  int max_pos = 0, max_neg = 0;
};

Layout make_layout(const Formula& f, const Embedding& e) {
  Layout L;
  std::size_t k = 1;
  for (int v = 1; v <= f.num_vars; ++v) k = std::max({k, e.pos_legs[v].size(), e.neg_legs[v].size()});
  L.boxw = std::max(40.0, static_cast<double>(k) * L.legsp + 12);
  L.colw = std::max(70.0, L.boxw + 30);
  for (std::size_t c = 0; c < e.height.size(); ++c)
    (e.positive[c] ? L.max_pos : L.max_neg) = std::max(e.positive[c] ? L.max_pos : L.max_neg, e.height[c]);
  const double label = 16;
  L.width = 2 * L.margin + std::max(1, f.num_vars) * L.colw;
  L.line_y = L.margin + label + L.max_pos * L.levelh + L.boxh / 2;
  L.height = L.line_y + L.boxh / 2 + L.max_neg * L.levelh + label + L.margin;
  return L;
}

void draw(cairo_t* cr, const Formula& f, const Embedding& e, const Layout& L) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  auto center_x = [&](int v) { return L.margin + e.position[v] * L.colw + L.colw / 2; };
  auto text_centered = [&](const std::string& s, double x, double y) {
    cairo_text_extents_t te;
    cairo_text_extents(cr, s.c_str(), &te);
    cairo_move_to(cr, x - te.width / 2 - te.x_bearing, y);
    cairo_show_text(cr, s.c_str());
  };
  // The variable line.
  if (f.num_vars > 0) {
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, L.margin, L.line_y);
    cairo_line_to(cr, L.width - L.margin, L.line_y);
    cairo_stroke(cr);
  }
  // Clauses: bar at height, legs down (positive) or up (negative) to boxes.
  std::vector<double> lo_x(f.clauses.size(), 1e300), hi_x(f.clauses.size(), -1e300);
  auto leg_x = [&](int v, const std::vector<int>& legs, std::size_t i) {
    return center_x(v) + (static_cast<double>(i) - (static_cast<double>(legs.size()) - 1) / 2) * L.legsp;
  };
  auto bar_y = [&](std::size_t c) {
    return e.positive[c] ? L.line_y - L.boxh / 2 - e.height[c] * L.levelh
                         : L.line_y + L.boxh / 2 + e.height[c] * L.levelh;
  };
  for (int side = 0; side < 2; ++side) {
    const auto& legs_of = side ? e.pos_legs : e.neg_legs;
    for (int v = 1; v <= f.num_vars; ++v)
      for (std::size_t i = 0; i < legs_of[v].size(); ++i) {
        const std::size_t c = static_cast<std::size_t>(legs_of[v][i]);
        const double x = leg_x(v, legs_of[v], i);
        lo_x[c] = std::min(lo_x[c], x);
        hi_x[c] = std::max(hi_x[c], x);
        cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
        cairo_set_line_width(cr, 1.5);
        cairo_move_to(cr, x, bar_y(c));
        cairo_line_to(cr, x, side ? L.line_y - L.boxh / 2 : L.line_y + L.boxh / 2);
        cairo_stroke(cr);
      }
  }
  cairo_set_font_size(cr, 11);
  for (std::size_t c = 0; c < f.clauses.size(); ++c) {
    double a = lo_x[c], b = hi_x[c];
    if (b - a < 1) {  // unit clause: a short tick, narrower than a leg slot
      a -= L.legsp * 0.3;
      b += L.legsp * 0.3;
    }
    if (e.positive[c])
      cairo_set_source_rgb(cr, 0.12, 0.35, 0.85);  // blue, like the paper's positive clauses
    else
      cairo_set_source_rgb(cr, 0.0, 0.6, 0.65);    // cyan, like the negative clauses
    cairo_set_line_width(cr, 3);
    const double y = bar_y(c);
    cairo_move_to(cr, a, y);
    cairo_line_to(cr, b, y);
    cairo_stroke(cr);
    const std::string name = std::string("c").append(std::to_string(c + 1));
    text_centered(name, (a + b) / 2, e.positive[c] ? y - 5 : y + 14);
  }
  // Variable boxes on top of the line.
  cairo_set_font_size(cr, 13);
  for (int v = 1; v <= f.num_vars; ++v) {
    const double x = center_x(v) - L.boxw / 2, y = L.line_y - L.boxh / 2;
    cairo_rectangle(cr, x, y, L.boxw, L.boxh);
    cairo_set_source_rgb(cr, 0.97, 0.97, 0.92);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
    text_centered(std::string("x").append(std::to_string(v)), center_x(v), L.line_y + 5);
  }
}

void check(cairo_status_t st, const std::string& path) {
  if (st != CAIRO_STATUS_SUCCESS)
    throw InputError(path + ": cannot write drawing (" + cairo_status_to_string(st) + ")");
}

void vector_render(const Formula& f, const std::string& path,
                   const std::function<cairo_surface_t*(const char*, double, double)>& make) {
  const Embedding e = embed(f);
  const Layout L = make_layout(f, e);
  cairo_surface_t* s = make(path.c_str(), L.width, L.height);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    const cairo_status_t st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    check(st, path);
  }
  cairo_t* cr = cairo_create(s);
  draw(cr, f, e, L);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  const cairo_status_t st2 = cairo_surface_status(s);
  cairo_surface_destroy(s);
  check(st, path);
  check(st2, path);
}

bool ends_with(const std::string& s, const std::string& suf) {
  return s.size() >= suf.size() && std::equal(suf.rbegin(), suf.rend(), s.rbegin(),
                                              [](char a, char b) { return std::tolower(a) == b; });
}

}  // namespace

void render_svg(const Formula& f, const std::string& path) {
  vector_render(f, path, [](const char* p, double w, double h) { return cairo_svg_surface_create(p, w, h); });
}

void render_png(const Formula& f, const std::string& path) {
  const Embedding e = embed(f);
  const Layout L = make_layout(f, e);
  const double scale = 2;  // crisp on screens and on GitHub
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(L.width * scale),
                                                  static_cast<int>(L.height * scale));
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    const cairo_status_t st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    throw InputError(path + ": cannot draw a " + std::to_string(static_cast<long>(L.width * scale)) + " x " +
                     std::to_string(static_cast<long>(L.height * scale)) + " pixel PNG (" + cairo_status_to_string(st) +
                     "); use .svg or .pdf for large formulas");
  }
  cairo_t* cr = cairo_create(s);
  cairo_scale(cr, scale, scale);
  draw(cr, f, e, L);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  const cairo_status_t st2 = st == CAIRO_STATUS_SUCCESS ? cairo_surface_write_to_png(s, path.c_str()) : st;
  cairo_surface_destroy(s);
  check(st, path);
  check(st2, path);
}

void render(const Formula& f, const std::string& path) {
  if (ends_with(path, ".svg"))
    render_svg(f, path);
  else if (ends_with(path, ".png"))
    render_png(f, path);
  else if (ends_with(path, ".pdf"))
    vector_render(f, path, [](const char* p, double w, double h) { return cairo_pdf_surface_create(p, w, h); });
  else
    throw UsageError("mpsat render: output '" + path + "' must end in .svg, .png or .pdf");
}

}  // namespace crp::mpsat
