// The replay checker's own reading of a crp-scene v1 file (docs/scene.md):
// only what replaying a plan needs (room, exits, travel, objects, robot,
// gripper, planner tolerances), rebuilt from the file text independently of
// geometry/src/scene.cpp (paper Sections 2 and 3.2).
#pragma once

#include "scene_geom.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace crp::scene_check {

struct SExit {
  std::string name;
  gm::P a, b;
  int edge = -1;  // workspace edge holding the opening
  gm::P mid() const { return 0.5 * (a + b); }
};

struct SObject {
  std::string name;
  gm::Poly shape;  // counter-clockwise
  int level = 0;
};

struct SWall {
  gm::P a, b;  // a piece of the boundary that is not an exit opening
};

struct SScene {
  std::string name;
  gm::Poly workspace;                 // counter-clockwise
  std::vector<gm::Poly> obstacles;    // counter-clockwise
  std::vector<SExit> exits;
  int start = 0;
  std::vector<std::vector<double>> travel;  // shortest-path closure of the given or derived matrix
  bool travel_derived = true;
  std::vector<SObject> objects;
  double radius = 0;                  // robot.radius
  std::optional<gm::P> footprint;     // {length, width}
  double max_opening = 0, finger_width = 0, finger_depth = 0, reach = 0;
  bool timing = false;                // optional execution-time model (docs/scene.md "timing")
  double speed = 1, grasp_s = 0, release_s = 0;
  int disc_sides = 16;
  double antipodal_tolerance_deg = 5.0;
  // The robot base model (docs/scene.md, "Fields"; paper Section 3.2): "discrete"
  // puts the base at gripper.reach along +-(grasp axis) turned by one of
  // base_angles (degrees); "continuous" anywhere on the circle of radius reach.
  bool base_continuous = false;
  std::vector<double> base_angles{0.0};  // discrete only
  std::vector<SWall> walls;           // boundary minus exits
  double scale = 1;                   // workspace bounding-box diagonal
  double magnitude = 0;               // largest |coordinate| of the workspace
  // The disc radius the pipeline plans for: the disc, or the one circumscribing the footprint.
  double disc_radius() const;
  // How far a point of the plan may be from where it must be (a contact from
  // the outline, a finger from its contact, a path's end from its exit or
  // base, a point from the room): 1e-5 of the robot's and the gripper's
  // sizes, plus 1e-12 of the coordinates' size for rounding. Not 1e-6 of the
  // room: the gadget scenes' rooms are 1e8 and more wide, which let a grasp
  // stand units off its object (docs/replay-checker.md, "What is checked").
  double local_tol() const;
};

// Rectangle by centre, size (length along the angle) and angle in degrees.
gm::Poly rect_poly(gm::P c, double length, double width, double angle_deg);
// Tetris-like piece of unit cells (docs/scene.md), centred on its bounding box.
gm::Poly piece_poly(const std::string& kind, gm::P c, double cell, double angle_deg, const std::string& where);

// Throws crp::InputError naming the JSON path on anything it cannot read.
SScene read_scene_json(const nlohmann::json& doc);

}  // namespace crp::scene_check
