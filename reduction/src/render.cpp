// Drawing of the reduced instance after the paper's Fig. 6 (Section 4.4):
// variable gadgets stacked in the middle (x1 lowest, green G / orange O /
// purple P), lime connections to the blue positive clauses on the left,
// yellow ones to the cyan negative clauses on the right, the black cap, the
// two gray objects and the red exits. Schematic: w2 >> w1 makes a true
// scale unreadable, so the two horizontal stretches get fixed widths and the
// picture says so.
#include <crp/reduction.hpp>

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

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

void draw(cairo_t* cr, const Reduced& r, double width, double height) {
  const mpsat::Formula& F = r.encoded;
  const int n = r.n, m = r.m;
  mpsat::Embedding emb;
  if (n > 0) emb = mpsat::embed(F);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Schematic x: [-W, -w1] and [-w1, 0] get fixed widths (not to scale).
  const double xl = 90, xg = xl + 380, xm = xg + 200;  // x = -W, -w1, 0
  auto mirror = [&](double x) { return 2 * xm - x; };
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
  auto clause_x = [&](int j) {
    const int maxh = emb.positive[j] ? max_h_pos : max_h_neg;
    const double x = xl + 24 + (maxh - emb.height[j]) * 36.0 + column[j] * 16.0;
    return emb.positive[j] ? x : mirror(x);
  };

  // Rows from the bottom up.
  const double bottom = height - 95;
  double y = bottom - 40;  // grays below
  std::map<std::pair<int, int>, double> conn_y;  // (var, clause) -> y
  struct Band {
    double g_top, g_bot, p_top, p_bot;
  };
  std::vector<Band> bands(n + 1);
  for (int i = 1; i <= n; ++i) {
    const int k = static_cast<int>(std::max(emb.pos_legs[i].size(), emb.neg_legs[i].size()));
    for (int t = 0; t < k; ++t) {
      if (t < static_cast<int>(emb.pos_legs[i].size())) conn_y[{i, emb.pos_legs[i][t]}] = y;
      if (t < static_cast<int>(emb.neg_legs[i].size())) conn_y[{i, emb.neg_legs[i][t]}] = y;
      y -= 9;
    }
    bands[i].g_bot = y - 2;
    bands[i].g_top = y - 20;
    bands[i].p_bot = y - 22;
    bands[i].p_top = y - 32;
    y -= 42;
  }
  const double top = y;

  // Cap: a black frame around everything, open towards no exit.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 7);
  cairo_rectangle(cr, xl - 20, top - 18, mirror(xl - 20) - (xl - 20), bottom + 12 - (top - 18));
  cairo_stroke(cr);
  box(cr, xm - 14, top - 24, xm + 14, top - 10, kBlack);  // inner middle handle
  text(cr, xm, top - 30, "cap", 12, true);

  // Connections.
  for (int j = 0; j < m; ++j) {
    const bool pos = emb.positive[j];
    const double cx = clause_x(j);
    for (int l : F.clauses[j]) {
      const int i = std::abs(l);
      const double cy = conn_y[{i, j}];
      const double inner = pos ? xm - 6 : xm + 6;
      box(cr, cx, cy - 3, inner, cy + 3, pos ? kLime : kYellow);
    }
  }
  // Clause bars (with their names), drawn over the connections' outer ends.
  for (int j = 0; j < m; ++j) {
    double lo = 1e9, hi = -1e9;
    for (int l : F.clauses[j]) {
      lo = std::min(lo, conn_y[{std::abs(l), j}]);
      hi = std::max(hi, conn_y[{std::abs(l), j}]);
    }
    const double cx = clause_x(j);
    box(cr, cx - 7, lo - 8, cx + 7, hi + 8, emb.positive[j] ? kBlue : kCyan);
    text(cr, cx, lo - 12, "c" + std::to_string(r.clause_of[j] + 1), 11, true);
  }
  // Variable gadgets.
  for (int i = 1; i <= n; ++i) {
    const Band& b = bands[i];
    box(cr, xg, b.g_top, xm, b.g_bot, kGreen);
    box(cr, xm, b.g_top, mirror(xg), b.g_bot, kOrange);
    box(cr, xg, b.p_top, mirror(xg), b.p_bot, kPurple);
    const std::string v = std::to_string(r.var_of[i]);
    text(cr, (xg + xm) / 2, b.g_bot - 5, "G" + v, 11, true);
    text(cr, (xm + mirror(xg)) / 2, b.g_bot - 5, "O" + v, 11, true);
    text(cr, xg - 28, b.p_bot + 2, "x" + v, 12, true);
  }
  // Grays and exits.
  box(cr, xm - 150, bottom - 22, xm - 30, bottom - 8, kGray);
  box(cr, xm + 30, bottom - 22, xm + 150, bottom - 8, kGray);
  const double mid_y = (top + bottom) / 2;
  hexagon(cr, xm, bottom + 32, 15, "M");
  if (r.params.exits == 3) {
    hexagon(cr, xl - 55, mid_y, 15, "L");
    hexagon(cr, mirror(xl - 55), mid_y, 15, "R");
  } else {
    hexagon(cr, xl - 55, mid_y, 15, "S");
    hexagon(cr, mirror(xl - 55), mid_y, 15, "S");
  }

  // Dimension marks and notes.
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  const double dy = bottom + 60;
  for (auto [a, b2, label] : {std::tuple{xg, xm, std::string("w1")}, std::tuple{xl, xg, std::string("w2")}}) {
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
                      std::to_string(r.input.clauses.size()) + " clauses (" + std::to_string(n) + " / " +
                      std::to_string(m) + " encoded), " + std::to_string(r.params.exits) + " exits, " +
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
  (void)width;
}

}  // namespace

void render(const Reduced& r, const std::string& path) {
  int rows = 0;
  if (r.n > 0) {
    const auto emb = mpsat::embed(r.encoded);
    for (int i = 1; i <= r.n; ++i)
      rows += static_cast<int>(std::max(emb.pos_legs[i].size(), emb.neg_legs[i].size()));
  }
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
  draw(cr, r, width, height);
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
