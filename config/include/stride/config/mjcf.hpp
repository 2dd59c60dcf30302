#pragma once
// A model read from MuJoCo's MJCF, the planar subset (`problem.model: {mjcf: FILE}`): bodies
// nested in worldbody, slide and hinge joints in the x-z plane (a hinge about y), their ranges,
// capsule, sphere and box geoms with mass or density, an <inertial>, motor actuators, and the
// geoms that collide (contype or conaffinity not 0) as contact points. Anything else is refused
// naming the element, the attribute and the line: nothing is dropped silently.
//
// The mapping (docs/models.md): MuJoCo's x is stride's x, its z stride's y (up). A body with
// several joints becomes a link per joint, all but the last massless (a floating base's slides);
// a body without joints is welded to its parent's link. MuJoCo turns a hinge about +y from z
// towards x, stride counter-clockwise from x towards y: such a coordinate is stride's negative
// of MuJoCo's (its range [-hi, -lo]); a hinge about -y keeps its sign. A capsule's mass and
// inertia are a cylinder's and two hemispheres' (exact, where MuJoCo approximates); contact
// points carry the geom's radius (the capsule's two end spheres, the sphere; a box's four
// corners in the plane).

#include <string>
#include <vector>

#include "stride/problem/multibody.hpp"

namespace stride::config {

struct MjcfModel {
  problem::PlanarChain chain;
  std::vector<double> q_lower, q_upper;  // per coordinate: the joint ranges (±inf: unlimited)
  std::vector<double> u_max;             // per actuated joint: gear x ctrlrange
};

/// The model in `text` (`name` names it in messages, e.g. its file). ConfigError with key
/// problem.model.mjcf and the value "NAME:LINE: <element attribute=...>" for anything outside
/// the subset.
MjcfModel parse_mjcf(const std::string& text, const std::string& name);

/// parse_mjcf of the file at `path` (ConfigError when it cannot be read).
MjcfModel read_mjcf(const std::string& path);

}  // namespace stride::config
