// The paper's NP-hardness gadgets (Tang & Yu, Section 4.2 variable gadget /
// Fig. 5(a), 4.3 clause gadget / Fig. 5(b), 4.4 assembly / Fig. 6) built as
// real planar polygons, to scale, as a crp-scene v1 for crp's own motion and
// grasp model (docs/scene.md). Data only: this file knows no solver and no
// geometry library; verify/ composes it with the scene oracle.
//
// The idea (docs/reduction.md, "The construction in geometry"): the paper's
// robot is "powerful enough to grasp ... large objects by suitable handles"
// and lifts objects at handles that are eps-close to an exit. crp's robot
// stands at a base pose `reach` away from a grasp, along the grasp axis. So
// every gadget piece lies in a sealed block that the robot never enters; it
// drives in a hall under the block (from M), or, once the cap is gone, in
// the same hall from L and R, and reaches up by `reach` to a handle. A
// handle is a thin tab (narrower than the gripper opening) in a small void;
// every other part is thicker than the opening, so only tabs are grasped. A
// tab is "exposed" when nothing fills the finger space around it: the piece
// that must go first owns a C-shaped cell around the tab. Long distances of
// the reading (w1, w1 + w2) are where the tabs sit along the hall.
#include <crp/reduction.hpp>

#include "layout.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace crp::reduction {
namespace {

using nlohmann::json;

struct Pt {
  double x = 0, y = 0;
};
struct Rect {
  double x0, y0, x1, y1;
};

// Outline of a union of axis-parallel rectangles, counter-clockwise, with
// collinear vertices merged. Throws std::logic_error unless the union is one
// simply connected piece with no corner-only contacts (a bug in the layout).
std::vector<Pt> outline(const std::vector<Rect>& rs, const std::string& who) {
  std::vector<double> xs, ys;
  for (const Rect& r : rs) {
    xs.push_back(r.x0), xs.push_back(r.x1), ys.push_back(r.y0), ys.push_back(r.y1);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  const int X = static_cast<int>(xs.size()) - 1, Y = static_cast<int>(ys.size()) - 1;
  std::vector<char> fill(static_cast<std::size_t>(std::max(X, 0)) * std::max(Y, 0), 0);
  auto at = [&](int i, int j) -> char { return i < 0 || j < 0 || i >= X || j >= Y ? 0 : fill[i * Y + j]; };
  for (int i = 0; i < X; ++i)
    for (int j = 0; j < Y; ++j) {
      const double cx = (xs[i] + xs[i + 1]) / 2, cy = (ys[j] + ys[j + 1]) / 2;
      for (const Rect& r : rs)
        if (cx > r.x0 && cx < r.x1 && cy > r.y0 && cy < r.y1) {
          fill[i * Y + j] = 1;
          break;
        }
    }
  // Directed boundary edges with the filled side on the left.
  std::map<std::pair<int, int>, std::pair<int, int>> next;
  std::size_t edges = 0;
  auto add = [&](int a, int b, int c, int d) {
    if (!next.emplace(std::pair{a, b}, std::pair{c, d}).second)
      throw std::logic_error("scene layout: " + who + " touches itself at a corner");
    ++edges;
  };
  for (int i = 0; i < X; ++i)
    for (int j = 0; j < Y; ++j) {
      if (!at(i, j)) continue;
      if (!at(i, j - 1)) add(i, j, i + 1, j);
      if (!at(i + 1, j)) add(i + 1, j, i + 1, j + 1);
      if (!at(i, j + 1)) add(i + 1, j + 1, i, j + 1);
      if (!at(i - 1, j)) add(i, j + 1, i, j);
    }
  if (next.empty()) throw std::logic_error("scene layout: " + who + " is empty");
  std::vector<std::pair<int, int>> loop;
  auto cur = next.begin()->first;
  do {
    loop.push_back(cur);
    cur = next.at(cur);
  } while (cur != loop.front() && loop.size() <= edges);
  if (loop.size() != edges) throw std::logic_error("scene layout: " + who + " is not one simply connected piece");
  std::vector<Pt> out;
  const std::size_t n = loop.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto p = loop[(k + n - 1) % n], q = loop[k], r = loop[(k + 1) % n];
    const bool straight = (p.first == q.first && q.first == r.first) || (p.second == q.second && q.second == r.second);
    if (!straight) out.push_back({xs[q.first], ys[q.second]});
  }
  return out;
}

// Moves every edge of a counter-clockwise rectilinear polygon inwards by d.
std::vector<Pt> inset(const std::vector<Pt>& P, double d) {
  std::vector<Pt> out;
  const std::size_t n = P.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Pt a = P[(k + n - 1) % n], v = P[k], b = P[(k + 1) % n];
    auto unit = [](Pt u, Pt w) {
      const double L = std::hypot(w.x - u.x, w.y - u.y);
      return Pt{(w.x - u.x) / L, (w.y - u.y) / L};
    };
    const Pt d1 = unit(a, v), d2 = unit(v, b);
    out.push_back({v.x + d * (-d1.y - d2.y), v.y + d * (d1.x + d2.x)});
  }
  return out;
}

json poly_json(const std::vector<Pt>& P) {
  json a = json::array();
  for (const Pt& p : P) a.push_back({p.x, p.y});
  return a;
}


// ---------------------------------------------------------------- layout ---
// Units are those of the default robot (radius 30); SceneParams scales them.
// A cell is QC wide and QR tall; every piece is a union of cells (inset by
// GAP/2 so that neighbours never touch), thin tabs and C-shaped cells.
constexpr double QC = 110;    // column width: a C cell's far wall (QC - 62) stays thicker than the opening
constexpr double QR = 120;    // row height
constexpr double GAP = 2;     // clearance between neighbouring pieces
constexpr double TAB_L = 60;  // tab length (along the tab)
constexpr double TAB_T = 20;  // tab thickness before the inset (18 after): < max opening 40
constexpr double NOTCH = 12;  // half height of the notch around a tab (tab half 10 + 2)
constexpr double XC = 28;     // half width of the cap's spine: 54 wide, too narrow for the robot once empty
constexpr double CAPT = 52;   // height of the cap's strip under the block: too low for the robot once empty
constexpr double DOOR = 120;  // width of the cap's doors
constexpr double WALL = 40;   // static wall between the hall and the block
constexpr double LCOL = 240;  // width of the L / R columns outside the cap
constexpr double BASE_MARGIN = 10;
// The robot model the layout is built for and the scene states (units of
// the default robot; SceneParams scales them): docs/reduction.md, "The robot
// model". Every length below that depends on the robot derives from these.
constexpr double ROBOT_R = 30;      // disc radius
constexpr int DISC_SIDES = 16;      // the planner's polygon circumscribing the disc
constexpr double OPENING = 40;      // gripper max_opening: a tab (18) fits, a body (>= 46) does not
constexpr double FINGER_W = 26, FINGER_D = 14;
constexpr double REACH_CLEAR = 40;  // beyond reach + grown radius: no base on any tab's circle gets closer
constexpr int CHICANES = 2;          // per side
constexpr double CHICANE_GAP = 160;  // passage over / under a chicane wall
constexpr double HALL_MIN = 1600;    // lowest hall

struct Shape {
  std::vector<Rect> rects;
};

class Layout {
 public:
  Layout(const Reduced& r, int exits, double w1, const SceneParams& p)
      : r_(r), E_(exits), w1_(w1), continuous_(p.continuous_base), mutation_(p.mutation) {}
  json build(double scale, SceneBuild& out);

 private:
  const Reduced& r_;
  int E_;
  double w1_;
  double W_ = 0;
  double rho_ = 0;      // the planner's grown robot radius (DISC_SIDES-gon)
  bool continuous_ = true;  // base model written into the scene (docs/scene.md, "Base models")
  std::string mutation_;    // SceneParams::mutation (lemma mutation tests)
  // Distance beyond a nominal position at which a tab is rooted so that every
  // base pose on its reach circle stays at or beyond the nominal position
  // (the reading's distances are then lower bounds for every base pose).
  double shift_ = 0;
  double far_u() const { return w1_ + shift_; }
  double Hh_ = 0, Y0_ = 0, R_ = 0, F_ = 0, yo_ = 0, Ytop_ = 0, ud_ = 0, xW_ = 0, yL_ = 0;
  double local_trip_ = 0;  // three exits: the largest local round trip from M (widen_side_columns)
  int rows_ = 1;
  std::vector<Shape> shapes_;
  std::vector<Rect> obstacles_;
  std::vector<std::vector<Pt>> poly_obstacles_;  // non-rectangular ones (the folded wall)
  struct Tab {
    int object;
    double x0, x1, yc;   // tab footprint along x (before the inset), centre line
    bool from_top;       // base pose above instead of below
    bool outer = false;  // the cap's outer handle
    bool sideways = false;  // grasp axis horizontal: base pose `reach` to the left (folded outer handle)
    double y0 = 0, y1 = 0;  // sideways: the tab's extent in y
  };
  // Two exits (Corollary 1): the right half turned 180 degrees about the
  // block's top centre, purples and cap bent round the middle.
  double yp_ = 0, xW2_ = 0, xR2_ = 0, Xw0_ = 0, Xcb_ = 0;
  void fold(int n, const std::vector<int>& prow_of);
  void fold_walls();
  // Two exits: an upper bound on a local half trip from M (from M's column
  // round the bend into the hall's middle zone).
  double fold_local_half_trip() const { return 1.2 * Ytop_ + Hh_ + 70.0 * r_.n + 2000; }
  void widen_side_columns();
  // A tab of a local move: near the middle, not a w1 handle, not the cap's outer one.
  bool local_tab(const Tab& t) const {
    const double u = std::fabs((t.x0 + t.x1) / 2);
    return !t.outer && u < W_ / 2 && std::fabs(u - far_u()) >= 2 * QC;
  }
  std::vector<Tab> tabs_;

  // The reduced instance's pieces, indexed (index_pieces) and the rows of the
  // variable bands (dimensions, variable_gadgets).
  mpsat::Embedding emb_;
  std::vector<int> enc_of_clause_;
  std::map<std::pair<int, int>, int> conn_;  // (encoded var, encoded clause) -> object
  std::vector<int> clause_obj_;
  int gray_[2] = {-1, -1};
  std::vector<int> base_, Kb_, prow_of_;
  void index_pieces();
  void dimensions();
  void cap_piece();
  void variable_gadgets();
  void connection(int i, int s, int G, int cheap, int j, int c);
  void clause_gadgets();
  void walls();
  void scene_frame(double S, json& scene) const;
  double trip_bound(int exit, const Tab& t) const;
  void threshold(double S, SceneBuild& out) const;
  json meta(double S, const SceneBuild& out, const json& ometa) const;

  // Bottom of a row; row -1 is the cap's strip (CAPT high), rows 0.. are QR high.
  double yrow(int row) const { return row < 0 ? Y0_ : Y0_ + CAPT + QR * row; }
  double yc(int row) const { return yrow(row) + QR / 2; }
  // x of distance u from the centre on side s (-1 left, +1 right).
  static double X(int s, double u) { return s * u; }
  Rect R(int s, double u0, double u1, double y0, double y1) const {
    const double a = X(s, u0), b = X(s, u1);
    return {std::min(a, b), y0, std::max(a, b), y1};
  }
  // Cell of N-zone column j (u from XC + QC j) or CL-zone column j (u from W + QC j).
  double nu(int j) const { return XC + QC * j; }
  double cu(int j) const { return W_ + shift_ + QC * j; }
  void add(int k, Rect rc) { shapes_[k].rects.push_back(rc); }
  void row_cells(int k, int s, int row, double u0, double u1) { add(k, R(s, u0, u1, yrow(row), yrow(row) + QR)); }
  // Tab of object k in `row`, rooted at distance u_root, pointing outward
  // (dir +1: towards larger u) or inward (dir -1).
  void tab(int k, int s, int row, double u_root, int dir, bool from_top = false) {
    const double c = yc(row);
    const double ua = u_root, ub = u_root + dir * TAB_L;
    add(k, R(s, std::min(ua, ub), std::max(ua, ub), c - TAB_T / 2, c + TAB_T / 2));
    const Rect t = R(s, std::min(ua, ub), std::max(ua, ub), 0, 0);
    tabs_.push_back({k, t.x0, t.x1, c, from_top});
  }
  // C-shaped cell of object k around a tab rooted at u_root pointing dir.
  void cshape(int k, int s, int row, double u_root, int dir) {
    const double y0 = yrow(row), y1 = y0 + QR, c = yc(row);
    const double ua = u_root, ub = u_root + dir * QC, un = u_root + dir * (TAB_L + GAP);
    const double lo = std::min(ua, ub), hi = std::max(ua, ub);
    add(k, R(s, lo, hi, y0, c - NOTCH));
    add(k, R(s, lo, hi, c + NOTCH, y1));
    add(k, R(s, std::min(un, ub), std::max(un, ub), c - NOTCH, c + NOTCH));
  }
};

void Layout::fold(int n, const std::vector<int>& prow_of) {
  const Reduced& r = r_;
  yp_ = Ytop_;
  auto rot = [&](Rect q) { return Rect{-q.x1, 2 * yp_ - q.y1, -q.x0, 2 * yp_ - q.y0}; };
  auto mirror_rect = [&](const Rect& q) { return q.x0 >= 0 ? rot(q) : q; };
  // Purple bends: P_n innermost (nearest the fold's middle).
  std::vector<double> bx(n + 1, 0);
  for (int i = 1; i <= n; ++i) bx[i] = 10 + (n - i) * 70.0;
  Xcb_ = n > 0 ? bx[1] + 60 + 10 : 10;
  Xw0_ = Xcb_ + CAPT + 1;
  // Everything that lies on one side: the right side turns over.
  for (int k = 0; k < static_cast<int>(shapes_.size()); ++k) {
    if (k == r.cap) continue;
    const Role ro = r.pieces[k].role;
    std::vector<Rect> out;
    for (const Rect& q : shapes_[k].rects) {
      if (ro == Role::purple && q.x0 < 0 && q.x1 > 0) continue;  // the crossing strip: rebuilt below
      if (q.x0 < 0 && q.x1 > 0) throw std::logic_error("scene fold: a piece crosses the middle");
      out.push_back(mirror_rect(q));
    }
    shapes_[k].rects = out;
  }
  for (int i = 1; i <= n; ++i) {
    const int P = r.purple[i];
    const double y0 = yrow(prow_of[i]), y1 = y0 + QR;
    shapes_[P].rects.push_back({-nu(3), y0, bx[i] + 60, y1});
    shapes_[P].rects.push_back({-nu(3), 2 * yp_ - y1, bx[i] + 60, 2 * yp_ - y0});
    shapes_[P].rects.push_back({bx[i], y0, bx[i] + 60, 2 * yp_ - y0});
  }
  // The cap: strips under both blocks, bent round the purples, doors at the
  // far left of both halls, the inner handle at row 0, the spine across the
  // purples' bends at the fold's middle, and the outer handle on it.
  std::vector<Rect> cap;
  const double xl = -(ud_ + DOOR);
  cap.push_back({xl, Y0_, Xcb_ + CAPT, Y0_ + CAPT});
  cap.push_back({xl, 2 * yp_ - Y0_ - CAPT, Xcb_ + CAPT, 2 * yp_ - Y0_});
  cap.push_back({Xcb_, Y0_, Xcb_ + CAPT, 2 * yp_ - Y0_});
  cap.push_back({xl, 0, -ud_, Y0_ + CAPT});
  cap.push_back({xl, 2 * yp_ - Y0_ - CAPT, -ud_, 2 * yp_});
  cap.push_back({-XC, Y0_ + CAPT, XC, yrow(1)});  // riser of the inner handle
  cap.push_back({-XC - TAB_L, yc(0) - TAB_T / 2, -XC, yc(0) + TAB_T / 2});  // the inner handle
  // The spine runs left along the outer hall far enough that the outer
  // handle's whole reach circle lies in the outer hall (S's side): no base
  // pose on it stands in M's column.
  const double xs0 = -(R_ + rho_ + 400);
  cap.push_back({xs0, yp_ - 27, Xcb_ + CAPT, yp_ + 27});  // spine
  shapes_[r.cap].rects = cap;
  // tabs: keep the inner one (row 0, left); turn the right side's; replace the outer one.
  std::vector<Tab> tabs;
  for (Tab t : tabs_) {
    if (t.outer) continue;
    if (t.x0 >= 0) {
      const Rect q = rot({t.x0, t.yc, t.x1, t.yc});
      t.x0 = q.x0, t.x1 = q.x1, t.yc = q.y0;
      t.from_top = !t.from_top;
    }
    tabs.push_back(t);
  }
  {
    const double tx0 = xs0, tx1 = tx0 + TAB_T, ty0 = yp_ + 27, ty1 = ty0 + TAB_L;
    shapes_[r.cap].rects.push_back({tx0, ty0, tx1, ty1});
    Tab t{r.cap, tx0, tx1, (ty0 + ty1) / 2, false, true, true, ty0, ty1};
    tabs.push_back(t);
  }
  tabs_ = tabs;
  fold_walls();
}

// Two exits: the obstacles folded; the wall over the hall bends round with
// the cap, and the wide side columns.
void Layout::fold_walls() {
  auto rot = [&](Rect q) { return Rect{-q.x1, 2 * yp_ - q.y1, -q.x0, 2 * yp_ - q.y0}; };
  auto mirror_rect = [&](const Rect& q) { return q.x0 >= 0 ? rot(q) : q; };
  // Obstacles: the wall over the hall bends round with the cap; the rest turns over.
  std::vector<Rect> obs;
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    const Rect& q = obstacles_[k];
    if (k == 0) continue;  // the straight wall over the hall
    if (q.x0 < 0 && q.x1 > 0 && k + 1 < obstacles_.size()) throw std::logic_error("scene fold: an obstacle crosses the middle");
    obs.push_back(mirror_rect(q));
  }
  // The outer hall's part at the fold's middle is walled off from S's side,
  // under and over the spine, right of the outer handle's reach circle: once
  // the purples are gone, the emptied blocks open onto it there, and no base
  // pose in them may be reached from S while the cap stands (docs/reduction.md,
  // lemma "cap-access").
  const double xa = -(rho_ + 300), xb = xa + 40;
  obs.push_back({xa, F_ - 1, xb, yp_ - 28});
  obs.push_back({xa, yp_ + 28, xb, 2 * yp_ - F_ + 1});
  obstacles_ = obs;
  poly_obstacles_.push_back(outline({{-ud_ + 1, Hh_, Xw0_ + WALL, Y0_ - 1},
                                     {-ud_ + 1, 2 * yp_ - Y0_ + 1, Xw0_ + WALL, 2 * yp_ - Hh_},
                                     {Xw0_, Hh_, Xw0_ + WALL, 2 * yp_ - Hh_}},
                                    "the bent wall"));
  // Wide side columns, so that legs from S and M are straight or nearly.
  // (Not wider: making every round trip from S dearer than every local trip
  // from M, as widen_side_columns does with three exits, made Fig. 4 need
  // 102 224 expansions instead of 36 550: the connections' outer ends at S
  // then stop being free removals instead; docs/reduction.md.)
  xW2_ = -(ud_ + DOOR + yp_ / 2);
  xR2_ = Xw0_ + WALL + yp_ / 2;
}

// The reduced instance's pieces, from the abstract reduction's own layout
// (layout.hpp: the embedding and every piece's object index), and the
// encoded clause of each input clause.
void Layout::index_pieces() {
  const Reduced& r = r_;
  const detail::Layout lay = detail::layout_of(r.encoded);
  emb_ = lay.emb;
  conn_ = lay.conn;
  clause_obj_ = lay.clause_obj;
  gray_[0] = lay.gray_left;
  gray_[1] = lay.gray_right;
  enc_of_clause_.assign(r.input.clauses.size(), -1);
  for (int j = 0; j < r.m; ++j) enc_of_clause_[r.clause_of[j]] = j;
}

// Rows and the vertical and horizontal sizes (hall, reach, block, doors).
void Layout::dimensions() {
  const int n = r_.n, m = r_.m;
  // Rows: -1 cap row, 0 grays and clause extensions, then one band per
  // variable (x1 lowest, as in Fig. 6): cheap row, two rows per connection
  // (legs in the embedding's order, bottom-up), G/O row, P row.
  base_.assign(n + 2, 1);
  Kb_.assign(n + 1, 0);
  int row = 1;
  for (int i = 1; i <= n; ++i) {
    base_[i] = row;
    Kb_[i] = static_cast<int>(std::max(emb_.pos_legs[i].size(), emb_.neg_legs[i].size()));
    row += 3 + 2 * Kb_[i];
  }
  rows_ = row;  // rows 0 .. rows_-1
  // Vertical sizes: every tab centre yc(row) must put its base pose
  // (yc - reach) inside the hall [rho, Hh - rho] with a margin.
  // (At least HALL_MIN: the chicanes need the height to make their detour.)
  Hh_ = std::max(HALL_MIN, QR * (rows_ - 1) + 2 * (rho_ + BASE_MARGIN) + 40);
  Y0_ = Hh_ + WALL;
  R_ = yc(0) - (rho_ + BASE_MARGIN + 20);
  shift_ = mutation_ == "no-reach-shift" ? 0.0 : R_ + rho_ + REACH_CLEAR;
  const double y_max = yc(rows_ - 1);
  F_ = y_max + R_ + 2 * rho_ + 60;       // filler top: no block tab reaches above it
  yo_ = F_ + 80;                          // the cap's outer tab
  Ytop_ = yo_ + R_ + rho_ + 200;
  yL_ = Hh_ / 2;

  // Horizontal sizes.
  int maxh = 1;
  for (int j = 0; j < m; ++j) maxh = std::max(maxh, emb_.height[j]);
  // Inner face of a door: beyond every clause tab's reach circle, so that no
  // base pose in a side column reaches a tab while the cap stands.
  ud_ = cu(3 * maxh + 2) + 200 + (mutation_ == "no-door-shift" ? 0.0 : shift_);
  xW_ = -(ud_ + DOOR + LCOL);            // workspace's left edge
}

// §4.4 the cap (level 0): doors, cap row, spine, inner and outer tabs.
void Layout::cap_piece() {
  const int cap = r_.cap;
  add(cap, {-(ud_ + DOOR), yrow(-1), ud_ + DOOR, yrow(-1) + CAPT});
  for (int s : {-1, 1}) add(cap, R(s, ud_, ud_ + DOOR, 0, yrow(-1) + CAPT));
  add(cap, {-XC, yrow(-1), XC, yo_ + QR / 2});
  tab(cap, -1, 0, XC, +1);  // inner handle, under the P's
  {
    const double c = yo_;
    add(cap, {-XC - TAB_L, c - TAB_T / 2, -XC, c + TAB_T / 2});
    tabs_.push_back({cap, -XC - TAB_L, -XC, c, true, true});
  }
}

// §4.2 variable gadgets (Fig. 5(a)) and the connections' inner ends.
void Layout::variable_gadgets() {
  const Reduced& r = r_;
  const int n = r.n;
  prow_of_.assign(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    const int P = r.purple[i];
    const int prow = base_[i] + 2 + 2 * Kb_[i], grow = prow - 1, cheap = base_[i];
    prow_of_[i] = prow;
    add(P, {-nu(3), yrow(prow), nu(3), yrow(prow) + QR});
    for (int s : {-1, 1}) {
      const int G = s < 0 ? r.green[i] : r.orange[i];
      const auto& legs = s < 0 ? emb_.pos_legs[i] : emb_.neg_legs[i];
      const int k = static_cast<int>(legs.size());
      // P's handle on this side, exposed by G (or O).
      tab(P, s, prow, nu(3), +1);
      cshape(G, s, prow, nu(3), +1);
      // G: cheap row cols 0..2, connection rows cols 0..2, its own row out to w1.
      row_cells(G, s, cheap, nu(0), nu(3));
      for (int rr = cheap + 1; rr < grow; ++rr) {
        const bool tab_row = (rr - cheap - 1) % 2 == 0 && (rr - cheap - 1) / 2 < k;
        row_cells(G, s, rr, nu(0), tab_row ? nu(2) : nu(3));  // column 2 of a tab row: the C cell below
      }
      row_cells(G, s, grow, nu(0), far_u());
      tab(G, s, grow, far_u(), +1);  // the outer end: every base pose at least w1 from M
      for (int j = 0; j < k; ++j) connection(i, s, G, cheap, j, legs[j]);
    }
  }
}

// Connection j of variable i's side s (leg to encoded clause c): its body,
// its inner end under G, and its outer end with the clause's handle (Fig. 5(b)).
void Layout::connection(int i, int s, int G, int cheap, int j, int c) {
  const int l = conn_.at({i, c});
  const int lo = cheap + 1 + 2 * j;
  // Connection body: two rows from N column 3 to its clause's bar.
  const int bar = 3 * emb_.height[c];
  add(l, R(s, nu(3), cu(bar - 1), yrow(lo), yrow(lo) + 2 * QR));
  tab(l, s, lo, nu(3), -1);          // inner end, under G
  cshape(G, s, lo, nu(3), -1);
  if (j == 0) {                      // the lowest connection covers G's lowest part
    tab(G, s, cheap, nu(3), +1);
    cshape(l, s, cheap, nu(3), +1);
  }
  // Outer end and the clause's handle for this connection (Fig. 5(b)).
  const int B = clause_obj_[c];
  tab(l, s, lo, cu(bar - 1), +1);
  cshape(B, s, lo, cu(bar - 1), +1);
  tab(B, s, lo + 1, cu(bar), -1);
  cshape(l, s, lo + 1, cu(bar), -1);
}

// §4.3 clause bars, and the extension of each side's lowest-placed clause
// down to its gray object (§4.4 (i)).
void Layout::clause_gadgets() {
  const int n = r_.n;
  for (int s : {-1, 1}) {
    int lowest = -1, lowest_row = 1 << 30;
    std::map<int, std::pair<int, int>> span;  // clause -> rows
    for (int i = 1; i <= n; ++i) {
      const auto& legs = s < 0 ? emb_.pos_legs[i] : emb_.neg_legs[i];
      for (std::size_t j = 0; j < legs.size(); ++j) {
        const int lo = base_[i] + 1 + 2 * static_cast<int>(j);
        auto [it, fresh] = span.emplace(legs[j], std::pair{lo, lo + 1});
        if (!fresh) {
          it->second.first = std::min(it->second.first, lo);
          it->second.second = std::max(it->second.second, lo + 1);
        }
        if (lo < lowest_row) lowest_row = lo, lowest = legs[j];
      }
    }
    for (auto [c, rr] : span) {
      const int bar = 3 * emb_.height[c];
      const int from = c == lowest ? 0 : rr.first;
      add(clause_obj_[c], R(s, cu(bar), cu(bar + 1), yrow(from), yrow(rr.second) + QR));
    }
    const int g = gray_[s < 0 ? 0 : 1];
    row_cells(g, s, 0, nu(1), nu(4));
    tab(g, s, 0, nu(4), +1);
    if (lowest >= 0) {
      const int B = clause_obj_[lowest];
      cshape(B, s, 0, nu(4), +1);
      add(B, R(s, nu(5), cu(3 * emb_.height[lowest] + 1), yrow(0), yrow(0) + QR));
    }
  }
}

// Three exits: L's and R's columns are widened so that every round trip from
// a side exit is longer than every local round trip from M. A connection's
// two cheap ends (inner from M, outer from its side) are both 2 eps in the
// reading; here they differ by small terms, and with the side's the cheaper,
// the inner end at M is never a free removal (docs/solvers.md) and astar
// must branch on every connection. With the side's the dearer, the inner end
// at M is free; the threshold pays for the extra width (docs/reduction.md).
void Layout::widen_side_columns() {
  double local = 0;
  for (const Tab& t : tabs_)
    if (local_tab(t)) local = std::max(local, trip_bound(0, t));
  local_trip_ = local;
  xW_ -= local / 2 + 100;
}

// §4.4 static obstacles (Fig. 6): wall over the hall, block walls, filler, chicanes.
void Layout::walls() {
  const double w2 = W_ - w1_;
  const double block_top = yrow(rows_);
  obstacles_.push_back({-ud_ + 1, Hh_, ud_ - 1, Y0_ - 1});
  for (int s : {-1, 1}) {
    obstacles_.push_back(R(s, ud_, ud_ + DOOR, yrow(0) + 1, F_));
    if (mutation_ != "no-filler") obstacles_.push_back(R(s, XC + 1, ud_ - 1, block_top + 1, F_));
    // Chicanes in the hall between the w1 handles and the clauses: the
    // route inside the workspace from a side exit to the middle becomes
    // longer than the way round outside plus any local trip, as in the
    // reading, where only travel outside joins the exits' neighbourhoods
    // (docs/reduction.md). Two walls each, over and under.
    // Folded (two exits), the ways round outside grow by the stack's height
    // twice over, so more chicanes are needed; and the way inside must also
    // exceed the way outside by a local half trip (up to `local` from M's
    // column round the bend into the hall's middle zone), or every local
    // piece gets a jump M -> S through the hall that undercuts its own
    // round trip from M and astar's free-removal rule never fires on it
    // (docs/reduction.md, "Two exits").
    const double per = 2 * (Hh_ - CHICANE_GAP) - 1000;
    const double local = fold_local_half_trip();
    // Three exits: the widened side columns lengthen the way round outside
    // by local_trip_ / 2; the chicanes make up for it twice over.
    const int nch = E_ == 3 ? CHICANES + static_cast<int>(std::ceil(local_trip_ / per))
                            : static_cast<int>(std::ceil((4 * Ytop_ + 1.5 * local) / per)) + 1;
    for (int c = 1; c <= (mutation_ == "no-chicanes" ? 0 : nch); ++c) {
      const double u = w1_ + w2 * c / (nch + 1.0);
      obstacles_.push_back(R(s, u, u + 100, 1, Hh_ - CHICANE_GAP));
      obstacles_.push_back(R(s, u + 400, u + 500, CHICANE_GAP, Hh_ - 1));
    }
  }
}

// Polygon P scaled by S.
std::vector<Pt> scaled(std::vector<Pt> P, double S) {
  for (Pt& p : P) p.x *= S, p.y *= S;
  return P;
}

// The scene's workspace, walls, exits (§4.4: M, L, R; two exits: M, S), robot and gripper.
void Layout::scene_frame(double S, json& scene) const {
  auto sp = [&](std::vector<Pt> P) { return scaled(std::move(P), S); };
  const double xE = E_ == 3 ? -xW_ : xR2_;
  const double xW = E_ == 3 ? xW_ : xW2_;
  const double ytop = E_ == 3 ? Ytop_ : 2 * yp_;
  scene["workspace"] = poly_json(sp({{xW, 0}, {xE, 0}, {xE, ytop}, {xW, ytop}}));
  json obs = json::array();
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    const Rect& o = obstacles_[k];
    obs.push_back({{"name", "wall" + std::to_string(k)}, {"polygon", poly_json(sp({{o.x0, o.y0}, {o.x1, o.y0}, {o.x1, o.y1}, {o.x0, o.y1}}))}});
  }
  for (std::size_t k = 0; k < poly_obstacles_.size(); ++k)
    obs.push_back({{"name", "wall-bent" + std::to_string(k)}, {"polygon", poly_json(sp(poly_obstacles_[k]))}});
  scene["obstacles"] = obs;
  json ex = json::array();
  if (E_ == 3) {
    // M opens under the whole middle zone for the same reason.
    const double mid_half = nu(6) + TAB_L;
    ex.push_back({{"name", "M"}, {"from", {-mid_half * S, 0.0}}, {"to", {mid_half * S, 0.0}}});
    // The side exits open over the hall's whole height (less a margin), so
    // that every leg from them into the hall is one straight segment.
    const double side_half = Hh_ / 2 - 10;
    ex.push_back({{"name", "L"}, {"from", {xW_ * S, (yL_ + side_half) * S}}, {"to", {xW_ * S, (yL_ - side_half) * S}}});
    ex.push_back({{"name", "R"}, {"from", {xE * S, (yL_ - side_half) * S}}, {"to", {xE * S, (yL_ + side_half) * S}}});
  } else {
    // M on the right edge, S on the left, both at the fold's middle height.
    const double h = yp_ / 2;
    ex.push_back({{"name", "M"}, {"from", {xE * S, (yp_ - h) * S}}, {"to", {xE * S, (yp_ + h) * S}}});
    ex.push_back({{"name", "S"}, {"from", {xW * S, (yp_ + h) * S}}, {"to", {xW * S, (yp_ - h) * S}}});
  }
  scene["exits"] = ex;
  scene["start"] = "M";
  scene["robot"] = {{"radius", ROBOT_R * S}};
  scene["gripper"] = {{"max_opening", OPENING * S}, {"finger", {{"width", FINGER_W * S}, {"depth", FINGER_D * S}}}, {"reach", R_ * S}};
  // The whole robot model, stated (docs/scene.md, "Base models").
  scene["planner"] = {{"disc_sides", DISC_SIDES}, {"grasp_positions", 3},
                      {"base_model", continuous_ ? "continuous" : "discrete"}, {"antipodal_tolerance", 5}};
  if (!continuous_) scene["planner"]["base_angles"] = {0};
}

// Upper bound on a round trip from `exit` to tab t's farthest base pose.
double Layout::trip_bound(int exit, const Tab& t) const {
  const double r1 = rho_ + 0.5;
  if (E_ == 2) {
    // Folded: exit -> a corner point K in the exit's convex column -> the
    // base pose in a convex hall (docs/reduction.md).
    const double ex_x = exit == 0 ? xR2_ - r1 : xW2_ + r1;
    if (t.sideways) {
      const double bx = (t.x0 + t.x1) / 2 - R_;
      return 2 * (r1 + std::hypot(bx - ex_x, std::max(std::fabs(t.y0 - yp_), std::fabs(t.y1 - yp_))));
    }
    const double by = t.from_top ? t.yc + R_ : t.yc - R_;
    const bool top = by > yp_;
    const double Ky = top ? 2 * yp_ - Hh_ / 2 : Hh_ / 2;
    const double Kx = exit == 0 ? Xw0_ + WALL + r1 : -(ud_ + DOOR + r1);
    const double dx = std::max(std::fabs(t.x0 + 14 - Kx), std::fabs(t.x1 - 14 - Kx));
    return 2 * (r1 + std::hypot(Kx - ex_x, Ky - yp_) + std::hypot(dx, by - Ky));
  }
  const double xE = -xW_;
  const double by = t.from_top ? t.yc + R_ : t.yc - R_;
  // Straight segments inside the convex hall (docs/reduction.md): from the
  // exit midpoint r1 into the room, then straight to the base pose.
  double ex_x = 0, ex_y = r1;
  if (exit == 1) ex_x = xW_ + r1, ex_y = yL_;
  if (exit == 2) ex_x = xE - r1, ex_y = yL_;
  // base poses of one tab span its grasp positions; take the farthest.
  const double dx = std::max(std::fabs(t.x0 + 14 - ex_x), std::fabs(t.x1 - 14 - ex_x));
  return 2 * (r1 + std::hypot(dx, by - ex_y));
}

// The threshold (upper bound on Lemma 1's plan, any model), the bound and
// the UNSAT gap, scaled into `out`.
void Layout::threshold(double S, SceneBuild& out) const {
  const Reduced& r = r_;
  const int n = r.n;
  const int K = static_cast<int>(r.instance.objects.size());
  const double w2 = W_ - w1_;
  std::vector<std::vector<const Tab*>> tabs_of(K);
  for (const Tab& t : tabs_) tabs_of[t.object].push_back(&t);
  const int Mx = 0, Lx = 1, Rx = E_ == 3 ? 2 : 1;
  auto side_exit = [&](int k) {
    const Piece& p = r.pieces[k];
    if (p.role == Role::lime || p.role == Role::gray_left) return Lx;
    if (p.role == Role::yellow || p.role == Role::gray_right) return Rx;
    if (p.role == Role::clause) {
      // the clause's side: the side of its first connection
      for (const auto& [key, obj] : conn_)
        if (key.second == enc_of_clause_[p.clause]) return r.pieces[obj].role == Role::lime ? Lx : Rx;
    }
    return Mx;
  };
  auto max_ub = [&](int k, int exit, auto pred) {
    double best = 0;
    for (const Tab* t : tabs_of[k])
      if (pred(*t)) best = std::max(best, trip_bound(exit, *t));
    return best;
  };
  auto far_tab = [&](const Tab& t) { return std::fabs((t.x0 + t.x1) / 2) >= W_ / 2; };
  auto w1_tab = [&](const Tab& t) { return std::fabs(std::fabs((t.x0 + t.x1) / 2) - far_u()) < 2 * QC; };
  auto local_tab = [&](const Tab& t) { return this->local_tab(t); };
  double T = 0;
  for (int i = 1; i <= n; ++i) {
    const int g = r.green[i], o = r.orange[i];
    const double gfar = max_ub(g, Mx, w1_tab), ofar = max_ub(o, Mx, w1_tab);
    const double gl = max_ub(g, Mx, local_tab), ol = max_ub(o, Mx, local_tab);
    T += std::max(gfar + ol, ofar + gl);
    T += max_ub(r.purple[i], Mx, local_tab);
  }
  for (int k = 0; k < K; ++k) {
    const Role ro = r.pieces[k].role;
    if (ro == Role::lime || ro == Role::yellow)
      T += std::max(max_ub(k, Mx, local_tab), max_ub(k, side_exit(k), far_tab));
    else if (ro == Role::clause) T += max_ub(k, side_exit(k), far_tab);
    else if (ro == Role::gray_left || ro == Role::gray_right) T += max_ub(k, Mx, local_tab);
  }
  T += max_ub(r.cap, Mx, local_tab);
  // Exit travel of the tour (derived: the walk along the boundary).
  const double WL = E_ == 3 ? -xW_ + yL_ : 2 * yp_ + (xR2_ - xW2_);
  T += E_ == 3 ? 4 * WL : 2 * WL;

  const double B = E_ == 3 ? (2.0 * n + 4) * w1_ + 4 * w2 : (2.0 * n + 2) * w1_ + 2 * w2;
  const double gap_abs = std::min({2 * w1_, 2 * W_ - 2.0 * n * w1_, W_});
  out.w1 = w1_ * S;
  out.w2 = w2 * S;
  out.bound = B * S;
  out.threshold = T * S;
  out.small_bound = (T - B) * S;
  out.unsat_gap = (B + gap_abs - T) * S;
  out.reach = R_ * S;
}

// The scene's meta: the claim, the measures of `out`, dimensions, objects' extras, handles.
json Layout::meta(double S, const SceneBuild& out, const json& ometa) const {
  const Reduced& r = r_;
  json meta;
  meta["generator"] = "crp reduce --scene (paper Section 4, Fig. 5-6, built to scale)";
  meta["formula"] = r.instance.meta.value("formula", "");
  meta["construction"] = r.instance.meta.value("construction", "normalised");
  meta["gray_rule"] = r.instance.meta.value("gray_rule", "lowest");
  meta["exits"] = E_;
  meta["vars"] = r.n;
  meta["clauses"] = r.m;
  meta["input_vars"] = r.input.num_vars;
  meta["input_clauses"] = r.input.clauses.size();
  meta["eliminated"] = r.instance.meta.value("eliminated", json::array());
  meta["scale"] = S;
  meta["w1"] = out.w1;
  meta["w2"] = out.w2;
  meta["bound"] = out.bound;
  meta["threshold"] = out.threshold;
  meta["small_terms"] = out.small_bound;
  meta["unsat_gap"] = out.unsat_gap;
  meta["claim"] = "formula satisfiable <=> optimum <= threshold; unsatisfiable => optimum >= threshold + unsat_gap";
  meta["decode"] = "x_v = true iff G_v is removed before the cap";
  meta["dimensions"] = {{"robot_radius", ROBOT_R * S},
                        {"reach", R_ * S},
                        {"max_opening", OPENING * S},
                        {"finger_width", FINGER_W * S},
                        {"finger_depth", FINGER_D * S},
                        {"reach_shift", shift_ * S},
                        {"column", QC * S},
                        {"row", QR * S},
                        // thinnest part that is not a tab: the arms of a C cell
                        {"piece_thickness_min", std::min({(QR - 2 * NOTCH) / 2 - GAP, CAPT - GAP, 2 * XC - GAP, QC - TAB_L - 2 * GAP}) * S},
                        {"tab", {TAB_L * S, (TAB_T - GAP) * S}},
                        {"gap", GAP * S},
                        {"hall_height", Hh_ * S},
                        {"door_width", DOOR * S},
                        {"side_column_width", (E_ == 3 ? -xW_ - ud_ - DOOR : LCOL) * S},
                        {"exit_width_middle", 2 * (nu(6) + TAB_L) * S},
                        {"exit_width_side", (Hh_ - 20) * S},
                        {"rows", rows_},
                        {"levels", "cap 0 (the purples lie on it), every other piece 1"}};
  meta["objects"] = ometa;
  json handles = json::array();
  for (const Tab& t : tabs_)
    handles.push_back({{"object", r.instance.objects[t.object].name},
                       {"x", {t.x0 * S, t.x1 * S}},
                       {"y", t.sideways ? json{t.y0 * S, t.y1 * S} : json{t.yc * S, t.yc * S}},
                       {"base", t.sideways ? "left" : t.from_top ? "above" : "below"}});
  meta["handles"] = handles;
  return meta;
}

json Layout::build(double scale, SceneBuild& out) {
  const Reduced& r = r_;
  const int K = static_cast<int>(r.instance.objects.size());
  shapes_.assign(K, {});
  // w2 keeps the abstract instance's ratio w2 / w1 (default 4 (n + 2)).
  W_ = w1_ + w1_ * r.params.w2 / r.params.w1;
  rho_ = ROBOT_R / std::cos(std::acos(-1.0) / DISC_SIDES);
  index_pieces();
  dimensions();
  cap_piece();
  variable_gadgets();
  clause_gadgets();
  if (E_ == 3) widen_side_columns();
  walls();
  if (E_ == 2) fold(r.n, prow_of_);

  // ---- the scene ----
  const double S = scale;
  json scene;
  scene["format"] = "crp-scene";
  scene["version"] = 1;
  scene["name"] = "crp-reduction-gadgets";
  scene_frame(S, scene);
  json objs = json::array(), ometa = json::object();
  for (int k = 0; k < K; ++k) {
    const std::string& name = r.instance.objects[k].name;
    const auto P = inset(outline(shapes_[k].rects, name), GAP / 2);
    json o{{"name", name}, {"polygon", poly_json(scaled(P, S))}};
    if (k != r.cap) o["level"] = 1;
    objs.push_back(o);
    ometa[name] = r.instance.objects[k].extra;
  }
  scene["objects"] = objs;
  threshold(S, out);
  scene["meta"] = meta(S, out, ometa);
  return scene;
}

}  // namespace

SceneBuild build_scene(const Reduced& r, const SceneParams& p) {
  const int exits = p.exits == 0 ? r.params.exits : p.exits;
  if (exits != 3 && exits != 2) throw UsageError("reduce --scene: --exits must be 3 or 2, got " + std::to_string(exits));
  if (!(std::isfinite(p.robot_radius) && p.robot_radius > 0))
    throw UsageError("reduce --scene: --robot-radius must be a positive number");
  if (!std::isfinite(p.w1) || p.w1 < 0) throw UsageError("reduce --scene: --scene-w1 must be a positive number");
  const double scale = p.robot_radius / ROBOT_R;
  // The small terms do not depend on w1; measure them once, then choose w1
  // so that they stay below w1 (the UNSAT gap is 2 w1 minus them).
  double w1 = p.w1 / scale;
  const double w1_min = 4 * (XC + 8 * QC);  // the middle zone must fit well inside w1
  if (w1 > 0 && w1 < w1_min)
    throw UsageError("reduce --scene: w1 = " + std::to_string(p.w1) + " is below the layout's minimum " +
                     std::to_string(w1_min * scale));
  SceneBuild out;
  if (w1 <= 0) {
    // Round up with a 10 % margin; the small terms move a little with w1
    // (they include the geometry around the w1 handles), so re-measure.
    w1 = 1e6;
    for (int it = 0; it < 4; ++it) {
      Layout probe(r, exits, w1, p);
      SceneBuild tmp;
      probe.build(1.0, tmp);
      const double want = std::max(w1_min, std::ceil(1.1 * tmp.small_bound / 1000.0) * 1000.0);
      if (want == w1) break;
      w1 = want;
    }
  }
  Layout lay(r, exits, w1, p);
  out.scene = lay.build(scale, out);
  if (p.w1 <= 0 && !(out.small_bound < out.w1))
    throw std::logic_error("reduce --scene: the chosen w1 does not exceed the small terms");
  if (!(out.unsat_gap > 0))
    throw UsageError("reduce --scene: w1 = " + std::to_string(out.w1) + " is too small: the small terms (" +
                     std::to_string(out.small_bound) + ") reach the UNSAT gap");
  return out;
}

nlohmann::json reduce_scene(const Reduced& r, const SceneParams& p) { return build_scene(r, p).scene; }

// ------------------------------------------------------------ windows ---
namespace {

bool inside_poly(const std::vector<Pt>& P, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = P.size() - 1; i < P.size(); j = i++)
    if ((P[i].y > y) != (P[j].y > y) && x < (P[j].x - P[i].x) * (y - P[i].y) / (P[j].y - P[i].y) + P[i].x) in = !in;
  return in;
}

// The parts of a rectilinear polygon inside [x0, x1] x [y0, y1], each as
// the rectangles of its cells (one entry per connected part).
std::vector<std::vector<Rect>> clip_parts(const std::vector<Pt>& P, double x0, double y0, double x1, double y1) {
  std::vector<double> xs{x0, x1}, ys{y0, y1};
  for (const Pt& p : P) {
    if (p.x > x0 && p.x < x1) xs.push_back(p.x);
    if (p.y > y0 && p.y < y1) ys.push_back(p.y);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  const int X = static_cast<int>(xs.size()) - 1, Y = static_cast<int>(ys.size()) - 1;
  std::vector<int> comp(static_cast<std::size_t>(X) * Y, -2);
  for (int i = 0; i < X; ++i)
    for (int j = 0; j < Y; ++j)
      if (inside_poly(P, (xs[i] + xs[i + 1]) / 2, (ys[j] + ys[j + 1]) / 2)) comp[i * Y + j] = -1;
  std::vector<std::vector<Rect>> parts;
  for (int i = 0; i < X; ++i)
    for (int j = 0; j < Y; ++j) {
      if (comp[i * Y + j] != -1) continue;
      const int id = static_cast<int>(parts.size());
      parts.emplace_back();
      std::vector<std::pair<int, int>> stack{{i, j}};
      comp[i * Y + j] = id;
      while (!stack.empty()) {
        auto [a, b] = stack.back();
        stack.pop_back();
        parts[id].push_back({xs[a], ys[b], xs[a + 1], ys[b + 1]});
        const int da[4] = {1, -1, 0, 0}, db[4] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
          const int u = a + da[d], v = b + db[d];
          if (u < 0 || v < 0 || u >= X || v >= Y || comp[u * Y + v] != -1) continue;
          comp[u * Y + v] = id;
          stack.push_back({u, v});
        }
      }
    }
  return parts;
}

std::vector<Pt> pts_of(const json& poly) {
  std::vector<Pt> P;
  for (const auto& v : poly) P.push_back({v[0].get<double>(), v[1].get<double>()});
  return P;
}

}  // namespace

nlohmann::json scene_window(const nlohmann::json& scene, double x0, double y0, double x1, double y1) {
  if (!(x1 > x0 && y1 > y0)) throw UsageError("scene window: need x0 < x1 and y0 < y1");
  json out = scene;
  out["workspace"] = poly_json({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  auto clip_list = [&](const json& list, bool objects) {
    json res = json::array();
    for (const auto& o : list) {
      const auto parts = clip_parts(pts_of(o["polygon"]), x0, y0, x1, y1);
      for (std::size_t k = 0; k < parts.size(); ++k) {
        json c = o;
        c["polygon"] = poly_json(outline(parts[k], o.value("name", std::string("piece"))));
        if (k > 0) c["name"] = o.value("name", std::string("piece")) + " (part " + std::to_string(k + 1) + ")";
        if (objects || k > 0 || o.contains("name")) res.push_back(c);
      }
    }
    return res;
  };
  out["objects"] = clip_list(scene["objects"], true);
  out["obstacles"] = clip_list(scene.value("obstacles", json::array()), false);
  // Exits on the window's edges (clipped to it); the start must survive.
  json ex = json::array();
  for (const auto& e : scene["exits"]) {
    Pt a{e["from"][0].get<double>(), e["from"][1].get<double>()}, b{e["to"][0].get<double>(), e["to"][1].get<double>()};
    const bool horiz = a.y == b.y, on = horiz ? (a.y == y0 || a.y == y1) : (a.x == x0 || a.x == x1);
    if (!on) continue;
    auto cl = [](double v, double lo, double hi) { return std::max(lo, std::min(hi, v)); };
    Pt ca = horiz ? Pt{cl(a.x, x0, x1), a.y} : Pt{a.x, cl(a.y, y0, y1)};
    Pt cb = horiz ? Pt{cl(b.x, x0, x1), b.y} : Pt{b.x, cl(b.y, y0, y1)};
    if (std::hypot(cb.x - ca.x, cb.y - ca.y) < 100) continue;
    json c = e;
    c["from"] = {ca.x, ca.y};
    c["to"] = {cb.x, cb.y};
    ex.push_back(c);
  }
  if (ex.empty()) throw UsageError("scene window: no exit lies on the window's edges");
  out["exits"] = ex;
  out["start"] = ex[0]["name"];
  out.erase("exit_travel");
  out["meta"]["window"] = {x0, y0, x1, y1};
  out["meta"]["note"] = "a window of the gadget scene, for pictures; costs in it are not the scene's";
  return out;
}

}  // namespace crp::reduction
