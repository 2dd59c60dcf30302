#include "stride/problem/config_keys.hpp"

#include <numbers>

namespace stride::problem {
namespace {

using K = ValueKind;

// The upper limits are far beyond any robot's: larger finite values overflow the
// transcription's arithmetic (Ipopt then stops on Invalid_Number_Detected).
std::vector<Key<ProblemConfig>> make_problem_keys() {
  using C = ProblemConfig;
  constexpr double kHalfPi = std::numbers::pi / 2;
  const auto per_dof = [](std::string name, std::string meaning, Range range, auto field) {
    return key<C>({.name = std::move(name),
                   .kind = K::kNumbers,
                   .meaning = std::move(meaning),
                   .range = std::move(range),
                   .sizing = Sizing::kPerCoordinate},
                  field);
  };
  const auto weight = [](std::string name, std::string meaning, auto field) {
    return key<C>({.name = "weights." + name, .meaning = std::move(meaning), .range = at_least(0)},
                  field);
  };
  return {
      key<C>(
          {.name = "N",
           .kind = K::kInteger,
           .meaning = "collocation intervals",
           .range = closed(2, C::kMaxIntervals)},
          [](auto& c) -> auto& { return c.N; }),
      key<C>(
          {.name = "T", .meaning = "horizon", .range = left_open(0, 1e6, "s")},
          [](auto& c) -> auto& { return c.T; }),
      key<C>(
          {.name = "slope",
           .meaning = "ground slope; the world frame is aligned with it",
           .range = open(-kHalfPi, kHalfPi, "rad")},
          [](auto& c) -> auto& { return c.slope; }),
      key<C>(
          {.name = "gravity", .meaning = "gravity", .range = closed(0, 1e6, "m/s^2")},
          [](auto& c) -> auto& { return c.gravity; }),
      key<C>(
          {.name = "distance",
           .meaning = "how far travel_joint moves from start to end",
           .range = finite("m or rad")},
          [](auto& c) -> auto& { return c.distance; }),
      key<C>(
          {.name = "travel_joint",
           .kind = K::kInteger,
           .meaning = "index of the coordinate that travels `distance` (0-based)",
           .range = at_least(0)},
          [](auto& c) -> auto& { return c.travel_joint; }),
      key<C>(
          {.name = "contact.f0",
           .meaning = "normal force at zero gap",
           .range = left_open(0, 1e12, "N")},
          [](auto& c) -> auto& { return c.contact.f0; }),
      key<C>(
          {.name = "contact.kappa",
           .meaning = "contact stiffness as penetration grows",
           .range = left_open(0, 1e12, "N/m")},
          [](auto& c) -> auto& { return c.contact.kappa; }),
      key<C>(
          {.name = "contact.mu", .meaning = "friction coefficient", .range = at_least(0)},
          [](auto& c) -> auto& { return c.contact.mu; }),
      key<C>(
          {.name = "contact.vhat",
           .meaning = "sliding speed at which friction reaches 76 % of mu fn",
           .range = closed(1e-12, 1e6, "m/s")},
          [](auto& c) -> auto& { return c.contact.vhat; }),
      weight(
          "control", "objective weight of |u/u_max|^2",
          [](auto& c) -> auto& { return c.weights.control; }),
      weight(
          "acceleration", "objective weight of the accelerations",
          [](auto& c) -> auto& { return c.weights.acceleration; }),
      weight(
          "sliding", "objective weight of the power lost to sliding",
          [](auto& c) -> auto& { return c.weights.sliding; }),
      weight(
          "control_rate", "objective weight of the control rate",
          [](auto& c) -> auto& { return c.weights.control_rate; }),
      weight(
          "force_rate", "objective weight of the contact-force rate",
          [](auto& c) -> auto& { return c.weights.force_rate; }),
      per_dof(
          "q_initial", "configuration at t = 0", finite(),
          [](auto& c) -> auto& { return c.q_initial; }),
      per_dof(
          "qd_initial", "velocities at t = 0", finite(),
          [](auto& c) -> auto& { return c.qd_initial; }),
      key<C>(
          {.name = "q_final",
           .kind = K::kNumbers,
           .meaning = "configuration at t = T",
           .range = finite(),
           .sizing = Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "q_initial, travel_joint moved by distance"},
          [](auto& c) -> auto& { return c.q_final; }),
      per_dof(
          "qd_final", "velocities at t = T", finite(), [](auto& c) -> auto& { return c.qd_final; }),
      key<C>(
          {.name = "q_final_tolerance",
           .kind = K::kNumbers,
           .meaning = "half-widths of a box around q_final in place of its equality (.inf: free)",
           .range = closed(0, C::kInf),
           .sizing = Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "exact"},
          [](auto& c) -> auto& { return c.q_final_tolerance; }),
      key<C>(
          {.name = "qd_final_tolerance",
           .kind = K::kNumbers,
           .meaning = "half-widths of a box around qd_final in place of its equality (.inf: free)",
           .range = closed(0, C::kInf),
           .sizing = Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "exact"},
          [](auto& c) -> auto& { return c.qd_final_tolerance; }),
      key<C>(
          {.name = "q_final_weight",
           .kind = K::kNumbers,
           .meaning = "weights of a cost added to J: sum_i w_i (q_i(T) - q_final_i)^2 (a soft "
                      "final configuration; combine with q_final_tolerance .inf to free it)",
           .range = closed(0, 1e12),
           .sizing = Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "none"},
          [](auto& c) -> auto& { return c.q_final_weight; }),
      key<C>(
          {.name = "qd_final_weight",
           .kind = K::kNumbers,
           .meaning = "weights of a cost added to J: sum_i w_i (qd_i(T) - qd_final_i)^2",
           .range = closed(0, 1e12),
           .sizing = Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "none"},
          [](auto& c) -> auto& { return c.qd_final_weight; }),
      key<C>(
          {.name = "generalized_force",
           .kind = K::kNumbers,
           .meaning = "a constant generalized force on each coordinate (N or N m), added to the "
                      "dynamics beside the controls and contact forces",
           .range = closed(-1e12, 1e12),
           .sizing = Sizing::kPerCoordinate,
           .optional = true,
           .default_note = "none"},
          [](auto& c) -> auto& { return c.generalized_force; }),
      per_dof(
          "q_lower", "lower bounds of q (-.inf: none)", extended(),
          [](auto& c) -> auto& { return c.q_lower; }),
      per_dof(
          "q_upper", "upper bounds of q (.inf: none)", extended(),
          [](auto& c) -> auto& { return c.q_upper; }),
      per_dof(
          "qd_max", "|qd_i| <= qd_max_i", above(0), [](auto& c) -> auto& { return c.qd_max; }),
      key<C>(
          {.name = "u_max",
           .kind = K::kNumbers,
           .meaning = "|u_j| <= u_max_j",
           .range = closed(1e-9, 1e12),
           .sizing = Sizing::kPerActuated},
          [](auto& c) -> auto& { return c.u_max; }),
      key<C>(
          {.name = "fn_min",
           .meaning = "lower bound of the normal-force variables",
           .range = at_least(0, "N")},
          [](auto& c) -> auto& { return c.fn_min; }),
      key<C>(
          {.name = "periodic",
           .kind = K::kFlag,
           .meaning = "a gait cycle in place of travel-and-stop: q(T) = q(0) but travel_joint "
                      "moved by distance, qd(T) = qd(0); the initial state free but "
                      "travel_joint",
           .optional = true,
           .hide_absent = true,
           .default_note = "false"},
          [](const C& c) -> KeyValue { return c.periodic ? KeyValue{true} : KeyValue{}; },
          [](C& c, const KeyValue& v) {
            c.periodic = std::holds_alternative<bool>(v) && std::get<bool>(v);
          }),
      key<C>(
          {.name = "u_fixed",
           .kind = K::kNumbers,
           .meaning = "the controls of the first intervals, fixed: interval 0's u, then "
                      "interval 1's, ... (each within u_max)",
           .range = finite()},
          [](auto& c) -> auto& { return c.u_fixed; }),
  };
}

KeyValue pair(double x, double y) { return std::vector<double>{x, y}; }
void unpair(const KeyValue& v, double& x, double& y) {
  const auto& p = std::get<std::vector<double>>(v);
  x = p[0];
  y = p[1];
}

KeySpec pair_spec(std::string name, std::string meaning, const char* unit) {
  return {.name = std::move(name),
          .kind = K::kNumbers,
          .meaning = std::move(meaning),
          .range = finite(unit),
          .sizing = Sizing::kPair};
}

std::vector<Key<PlanarChain>> make_chain_keys() {
  using C = PlanarChain;
  return {
      key<C>(
          {.name = "base.x", .meaning = "world x of the chain's base frame", .range = finite("m")},
          [](auto& c) -> auto& { return c.base_x; }),
      key<C>(
          {.name = "base.y", .meaning = "world y of the base frame", .range = finite("m")},
          [](auto& c) -> auto& { return c.base_y; }),
      key<C>(
          {.name = "base.angle", .meaning = "angle of the base frame", .range = finite("rad")},
          [](auto& c) -> auto& { return c.base_angle; }),
  };
}

std::vector<Key<Joint>> make_joint_keys() {
  using J = Joint;
  return {
      key<J>(
          {.name = "coordinate",
           .kind = K::kText,
           .meaning = "name of the joint's coordinate (a CSV column)",
           .default_note = "q1, q2, ..."},
          [](auto& j) -> auto& { return j.coordinate; }),
      key<J>(
          {.name = "type",
           .kind = K::kWord,
           .meaning = "joint i moves link i",
           .words = {"revolute", "prismatic"}},
          [](const J& j) -> KeyValue {
            return std::string(j.type == JointType::kPrismatic ? "prismatic" : "revolute");
          },
          [](J& j, const KeyValue& v) {
            j.type = std::get<std::string>(v) == "prismatic" ? JointType::kPrismatic
                                                             : JointType::kRevolute;
          }),
      key<J>(
          pair_spec("offset", "joint position in the parent frame", "m"),
          [](const J& j) { return pair(j.offset_x, j.offset_y); },
          [](J& j, const KeyValue& v) { unpair(v, j.offset_x, j.offset_y); }),
      key<J>(
          {.name = "angle_offset", .meaning = "added to the link angle", .range = finite("rad")},
          [](auto& j) -> auto& { return j.angle_offset; }),
      key<J>(
          pair_spec("axis", "prismatic: unit axis in the parent frame", ""),
          [](const J& j) { return pair(j.axis_x, j.axis_y); },
          [](J& j, const KeyValue& v) { unpair(v, j.axis_x, j.axis_y); }),
      key<J>(
          {.name = "actuated", .kind = K::kFlag, .meaning = "whether a control drives it"},
          [](auto& j) -> auto& { return j.actuated; }),
      key<J>(
          {.name = "parent",
           .kind = K::kText,
           .meaning = "the link this joint's link hangs from, by name, or base (the base frame); "
                      "it must come before this joint's link: a tree (joint i moves link i)",
           .optional = true,
           .hide_absent = true,
           .default_note = "the previous link (the base frame for joint 0)"},
          [](const J& j) -> KeyValue {
            if (j.parent.empty()) return std::monostate{};
            return j.parent;
          },
          [](J& j, const KeyValue& v) {
            const auto* name = std::get_if<std::string>(&v);
            j.parent = name ? *name : std::string();
          }),
  };
}

std::vector<Key<Link>> make_link_keys() {
  using L = Link;
  // Bounded far beyond any robot: larger finite values overflow the dynamics' products.
  return {
      key<L>(
          {.name = "name",
           .kind = K::kText,
           .meaning = "the link's name",
           .default_note = "link1, link2, ..."},
          [](auto& l) -> auto& { return l.name; }),
      key<L>(
          {.name = "mass",
           .meaning = "mass; 0: a virtual link (a floating base's slides), so long as every "
                      "joint still moves some mass",
           .range = closed(0, 1e9, "kg")},
          [](auto& l) -> auto& { return l.mass; }),
      key<L>(
          {.name = "length", .meaning = "length (drawing only)", .range = closed(0, 1e6, "m")},
          [](auto& l) -> auto& { return l.length; }),
      key<L>(
          pair_spec("com", "centre of mass in the link frame", "m"),
          [](const L& l) { return pair(l.com_x, l.com_y); },
          [](L& l, const KeyValue& v) { unpair(v, l.com_x, l.com_y); }),
      key<L>(
          {.name = "inertia",
           .meaning = "about the centre of mass",
           .range = closed(0, 1e12, "kg m^2")},
          [](auto& l) -> auto& { return l.inertia; }),
  };
}

std::vector<Key<ContactPoint>> make_contact_point_keys() {
  using P = ContactPoint;
  return {
      key<P>(
          {.name = "name",
           .kind = K::kText,
           .meaning = "the contact point's name",
           .default_note = "contact0, contact1, ..."},
          [](auto& p) -> auto& { return p.name; }),
      key<P>(
          {.name = "link",
           .kind = K::kInteger,
           .meaning = "index of the link that carries it (0-based)",
           .range = at_least(0)},
          [](auto& p) -> auto& { return p.link; }),
      key<P>(
          pair_spec("point", "position in the link frame", "m"),
          [](const P& p) { return pair(p.x, p.y); },
          [](P& p, const KeyValue& v) { unpair(v, p.x, p.y); }),
      key<P>(
          {.name = "radius",
           .meaning = "the point is a sphere's centre: its gap to the ground is its height less "
                      "this (a capsule's end, a round foot)",
           .range = closed(0, 1e6, "m"),
           .optional = true,
           .hide_absent = true,
           .default_note = "0 (a point)"},
          [](const P& p) -> KeyValue {
            if (p.radius == 0) return std::monostate{};
            return p.radius;
          },
          [](P& p, const KeyValue& v) {
            const auto* r = std::get_if<double>(&v);
            p.radius = r ? *r : 0.0;
          }),
  };
}

}  // namespace

const std::vector<Key<ProblemConfig>>& problem_keys() {
  static const std::vector<Key<ProblemConfig>> keys = make_problem_keys();
  return keys;
}
const std::vector<Key<PlanarChain>>& chain_keys() {
  static const std::vector<Key<PlanarChain>> keys = make_chain_keys();
  return keys;
}
const std::vector<Key<Joint>>& joint_keys() {
  static const std::vector<Key<Joint>> keys = make_joint_keys();
  return keys;
}
const std::vector<Key<Link>>& link_keys() {
  static const std::vector<Key<Link>> keys = make_link_keys();
  return keys;
}
const std::vector<Key<ContactPoint>>& contact_point_keys() {
  static const std::vector<Key<ContactPoint>> keys = make_contact_point_keys();
  return keys;
}

Joint default_joint(std::size_t i) {
  Joint j;
  j.coordinate = "q" + std::to_string(i + 1);
  return j;
}
Link default_link(std::size_t i) {
  Link l;
  l.name = "link" + std::to_string(i + 1);
  return l;
}
ContactPoint default_contact_point(std::size_t i) {
  ContactPoint p;
  p.name = "contact" + std::to_string(i);
  return p;
}

}  // namespace stride::problem
