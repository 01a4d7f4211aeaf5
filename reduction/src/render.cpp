// Drawing of the reduced instance after the paper's Fig. 6 (Section 4.4):
// variable gadgets stacked in the middle (x1 lowest, green G / orange O /
// purple P), lime connections to the blue positive clauses on the left,
// yellow ones to the cyan negative clauses on the right, the black cap, the
// two gray objects and the red exits. Schematic: w2 >> w1 makes a true
// scale unreadable, so the two horizontal stretches get fixed widths and the
// picture says so. draw() first lays the schematic out (Schematic: columns,
// rows, bands), then paints it piece by piece in the paper's colours.
#include <crp/reduction.hpp>

#include "layout.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace crp::reduction {
namespace {

struct Rgb {
  double r, g, b;
};
const Rgb kGreen{0.10, 0.62, 0.20}, kOrange{0.98, 0.55, 0.10}, kPurple{0.55, 0.25, 0.70}, kLime{0.70, 0.90, 0.20},
    kYellow{0.98, 0.88, 0.15}, kBlue{0.15, 0.35, 0.85}, kCyan{0.10, 0.80, 0.85}, kBlack{0, 0, 0},
    kGray{0.55, 0.55, 0.55}, kRed{0.85, 0.10, 0.10};

void set(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

void box(cairo_t* cr, double x0, double y0, double x1, double y1, Rgb fill) {
  cairo_rectangle(cr, std::min(x0, x1), std::min(y0, y1), std::fabs(x1 - x0), std::fabs(y1 - y0));
  set(cr, fill);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool centre = false) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  cairo_move_to(cr, centre ? x - ext.width / 2 - ext.x_bearing : x, y);
  cairo_show_text(cr, s.c_str());
}

void hexagon(cairo_t* cr, double x, double y, double rad, const std::string& label) {
  for (int k = 0; k < 6; ++k) {
    const double a = M_PI / 3 * k;
    if (k == 0) cairo_move_to(cr, x + rad * std::cos(a), y + rad * std::sin(a));
    else cairo_line_to(cr, x + rad * std::cos(a), y + rad * std::sin(a));
  }
  cairo_close_path(cr);
  set(cr, kRed);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_font_size(cr, 11);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, label.c_str(), &ext);
  cairo_move_to(cr, x - ext.width / 2 - ext.x_bearing, y + ext.height / 2);
  cairo_show_text(cr, label.c_str());
}

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

// Where everything goes (schematic Fig. 6): x positions of the side exits'
// stretch, the gadgets' left end and the middle, rows from the bottom up
// (one row per leg of a variable, then its G/O band and its P band).
struct Band {
  double g_top, g_bot, p_top, p_bot;
};
struct Schematic {
  // Schematic x: [-W, -w1] and [-w1, 0] get fixed widths (not to scale).
  double xl = 90, xg = xl + 380, xm = xg + 200;  // x = -W, -w1, 0
  double bottom = 0, top = 0;
  std::vector<double> clause_x;                  // per encoded clause
  std::map<std::pair<int, int>, double> conn_y;  // (var, clause) -> y
  std::vector<Band> bands;                       // per encoded var (index 0 unused)
  double mirror(double x) const { return 2 * xm - x; }
  double y_of(int var, int clause) const {  // 0 for a connection without a row
    auto it = conn_y.find({var, clause});
    return it == conn_y.end() ? 0.0 : it->second;
  }
};

std::vector<double> clause_columns(const mpsat::Embedding& emb, int m, const Schematic& sc) {
  int max_h_pos = 0, max_h_neg = 0;
  for (int j = 0; j < m; ++j) {
    int& mh = emb.positive[j] ? max_h_pos : max_h_neg;
    mh = std::max(mh, emb.height[j]);
  }
  // Clauses of equal height on one side alternate between two columns, so
  // that neighbours sharing a variable (Fig. 4's c4 and c5) stay apart.
  std::vector<int> column(m, 0);
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < j; ++k)
      if (emb.positive[k] == emb.positive[j] && emb.height[k] == emb.height[j]) column[j] = 1 - column[k];
  std::vector<double> out(m);
  for (int j = 0; j < m; ++j) {
    const int maxh = emb.positive[j] ? max_h_pos : max_h_neg;
    const double x = sc.xl + 24 + (maxh - emb.height[j]) * 36.0 + column[j] * 16.0;
    out[j] = emb.positive[j] ? x : sc.mirror(x);
  }
  return out;
}

Schematic schematic(const mpsat::Embedding& emb, int n, int m, double height) {
  Schematic sc;
  sc.clause_x = clause_columns(emb, m, sc);
  sc.bottom = height - 95;
  double y = sc.bottom - 40;  // grays below
  sc.bands.resize(n + 1);
  for (int i = 1; i <= n; ++i) {
    const int k = static_cast<int>(std::max(emb.pos_legs[i].size(), emb.neg_legs[i].size()));
    for (int t = 0; t < k; ++t) {
      if (t < static_cast<int>(emb.pos_legs[i].size())) sc.conn_y[{i, emb.pos_legs[i][t]}] = y;
      if (t < static_cast<int>(emb.neg_legs[i].size())) sc.conn_y[{i, emb.neg_legs[i][t]}] = y;
      y -= 9;
    }
    sc.bands[i].g_bot = y - 2;
    sc.bands[i].g_top = y - 20;
    sc.bands[i].p_bot = y - 22;
    sc.bands[i].p_top = y - 32;
    y -= 42;
  }
  sc.top = y;
  return sc;
}

// Cap: a black frame around everything, open towards no exit.
void paint_cap(cairo_t* cr, const Schematic& sc) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 7);
  const double x0 = sc.xl - 20;
  cairo_rectangle(cr, x0, sc.top - 18, sc.mirror(x0) - x0, sc.bottom + 12 - (sc.top - 18));
  cairo_stroke(cr);
  box(cr, sc.xm - 14, sc.top - 24, sc.xm + 14, sc.top - 10, kBlack);  // inner middle handle
  text(cr, sc.xm, sc.top - 30, "cap", 12, true);
}

// The limes and yellows, then the clause bars (with their names) over the
// connections' outer ends.
void paint_clauses(cairo_t* cr, const Reduced& r, const mpsat::Embedding& emb, const Schematic& sc) {
  const mpsat::Formula& F = r.encoded;
  for (int j = 0; j < r.m; ++j) {
    const bool pos = emb.positive[j];
    for (int l : F.clauses[j]) {
      const double cy = sc.y_of(std::abs(l), j);
      const double inner = pos ? sc.xm - 6 : sc.xm + 6;
      box(cr, sc.clause_x[j], cy - 3, inner, cy + 3, pos ? kLime : kYellow);
    }
  }
  for (int j = 0; j < r.m; ++j) {
    double lo = 1e9, hi = -1e9;
    for (int l : F.clauses[j]) {
      lo = std::min(lo, sc.y_of(std::abs(l), j));
      hi = std::max(hi, sc.y_of(std::abs(l), j));
    }
    const double cx = sc.clause_x[j];
    box(cr, cx - 7, lo - 8, cx + 7, hi + 8, emb.positive[j] ? kBlue : kCyan);
    text(cr, cx, lo - 12, "c" + std::to_string(r.clause_of[j] + 1), 11, true);
  }
}

void paint_variables(cairo_t* cr, const Reduced& r, const Schematic& sc) {
  const double xg = sc.xg, xm = sc.xm;
  for (int i = 1; i <= r.n; ++i) {
    const Band& b = sc.bands[i];
    box(cr, xg, b.g_top, xm, b.g_bot, kGreen);
    box(cr, xm, b.g_top, sc.mirror(xg), b.g_bot, kOrange);
    box(cr, xg, b.p_top, sc.mirror(xg), b.p_bot, kPurple);
    const std::string v = std::to_string(r.var_of[i]);
    text(cr, (xg + xm) / 2, b.g_bot - 5, "G" + v, 11, true);
    text(cr, (xm + sc.mirror(xg)) / 2, b.g_bot - 5, "O" + v, 11, true);
    text(cr, xg - 28, b.p_bot + 2, "x" + v, 12, true);
  }
}

void paint_grays_and_exits(cairo_t* cr, const Reduced& r, const Schematic& sc) {
  const double xm = sc.xm, bottom = sc.bottom;
  box(cr, xm - 150, bottom - 22, xm - 30, bottom - 8, kGray);
  box(cr, xm + 30, bottom - 22, xm + 150, bottom - 8, kGray);
  const double mid_y = (sc.top + bottom) / 2;
  hexagon(cr, xm, bottom + 32, 15, "M");
  const bool three = r.params.exits == 3;
  hexagon(cr, sc.xl - 55, mid_y, 15, three ? "L" : "S");
  hexagon(cr, sc.mirror(sc.xl - 55), mid_y, 15, three ? "R" : "S");
}

// Dimension marks, the title with the numbers, and the scale warning.
void paint_notes(cairo_t* cr, const Reduced& r, const Schematic& sc, double height) {
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  const double dy = sc.bottom + 60;
  for (auto [a, b2, label] : {std::tuple{sc.xg, sc.xm, std::string("w1")}, std::tuple{sc.xl, sc.xg, std::string("w2")}}) {
    cairo_move_to(cr, a, dy);
    cairo_line_to(cr, b2, dy);
    cairo_move_to(cr, a, dy - 4);
    cairo_line_to(cr, a, dy + 4);
    cairo_move_to(cr, b2, dy - 4);
    cairo_line_to(cr, b2, dy + 4);
    cairo_stroke(cr);
    text(cr, (a + b2) / 2, dy - 4, label, 11, true);
  }
  std::string title = "crp reduce: " + std::to_string(r.input.num_vars) + " variables, " +
                      std::to_string(r.input.clauses.size()) + " clauses (" + std::to_string(r.n) + " / " +
                      std::to_string(r.m) + " encoded), " + std::to_string(r.params.exits) + " exits, " +
                      std::to_string(r.instance.objects.size()) + " objects";
  text(cr, 20, 24, title, 14);
  text(cr, 20, 44,
       "w1 = " + fmt(r.params.w1) + ", w2 = " + fmt(r.params.w2) + ", eps = " + fmt(r.params.eps) +
           ", bound = " + fmt(r.bound) + ", threshold T = " + fmt(r.threshold),
       12);
  text(cr, 20, height - 12,
       "Schematic, NOT to scale: the stretch w2 (clauses to gadgets) is drawn shorter than w1 x " + fmt(r.params.w2 / r.params.w1) +
           "; vertical spans are eps-thin in the instance.",
       11);
}

// emb: the embedding reduce() built the gadgets on (detail::Layout).
void draw(cairo_t* cr, const Reduced& r, const mpsat::Embedding& emb, double height) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const Schematic sc = schematic(emb, r.n, r.m, height);
  paint_cap(cr, sc);
  paint_clauses(cr, r, emb, sc);
  paint_variables(cr, r, sc);
  paint_grays_and_exits(cr, r, sc);
  paint_notes(cr, r, sc, height);
}

}  // namespace

void render(const Reduced& r, const std::string& path) {
  int rows = 0;
  const detail::Layout lay = detail::layout_of(r.encoded);
  for (int i = 1; i <= r.n; ++i)
    rows += static_cast<int>(std::max(lay.emb.pos_legs[i].size(), lay.emb.neg_legs[i].size()));
  const double width = 2 * (90 + 380 + 200);
  const double height = 200 + 9.0 * rows + 42.0 * r.n + 60;
  const bool png = path.size() >= 4 && path.substr(path.size() - 4) == ".png";
  const bool svg = path.size() >= 4 && path.substr(path.size() - 4) == ".svg";
  if (!png && !svg) throw InputError(path + ": the picture must end in .svg or .png");
  cairo_surface_t* surf = png ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(width), int(height))
                              : cairo_svg_surface_create(path.c_str(), width, height);
  if (cairo_surface_status(surf) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surf);
    throw InputError(path + ": cannot create the picture");
  }
  cairo_t* cr = cairo_create(surf);
  draw(cr, r, lay.emb, height);
  cairo_destroy(cr);
  cairo_surface_flush(surf);
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (png) st = cairo_surface_write_to_png(surf, path.c_str());
  cairo_surface_finish(surf);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surf);
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(path + ": cannot write the picture (" + cairo_status_to_string(st) + ")");
}

}  // namespace crp::reduction
