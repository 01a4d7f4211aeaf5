// Shared hand-built scenes for the geometry tests (paper Section 2 setting:
// a square room, exits on its boundary, a disc robot with a 2-finger gripper).
#pragma once
#include <crp/geometry.hpp>

#include <nlohmann/json.hpp>

#include <vector>

namespace crp::geo::test {

// A 1000 x 1000 room with exit "S" (bottom, x in [400, 600]) and, if
// two_exits, exit "N" (top, x in [400, 600]); robot radius 30, authors' gripper.
inline nlohmann::json room(bool two_exits = false) {
  nlohmann::json j = {
      {"format", "crp-scene"},
      {"version", 1},
      {"name", "room"},
      {"workspace", {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}},
      {"exits", {{{"name", "S"}, {"from", {400, 0}}, {"to", {600, 0}}}}},
      {"start", "S"},
      {"robot", {{"radius", 30}}},
      {"gripper", {{"max_opening", 40}, {"finger", {{"width", 26}, {"depth", 14}}}, {"reach", 48}}},
      {"objects", nlohmann::json::array()},
  };
  if (two_exits) j["exits"].push_back({{"name", "N"}, {"from", {400, 1000}}, {"to", {600, 1000}}});
  return j;
}

inline nlohmann::json rect(const std::string& name, double cx, double cy, double l, double w, double angle) {
  return {{"name", name}, {"rectangle", {{"center", {cx, cy}}, {"size", {l, w}}, {"angle", angle}}}};
}

// An axis-parallel box as a polygon field (obstacles, objects).
inline nlohmann::json box(double x0, double y0, double x1, double y1) {
  return {{"polygon", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
}

// Does the problem offer some removal of object k with R removed?
inline bool offers(const crp::Problem& p, const crp::ObjectSet& R, int k) {
  std::vector<crp::Move> mv;
  p.available(R, mv);
  for (const auto& m : mv)
    if (m.object == k) return true;
  return false;
}

}  // namespace crp::geo::test
