#pragma once
// A planar kinematic tree described by data, and its kinematics and dynamics as templates on the
// scalar (the same code runs with double and with ad::Var).
//
// Frames. Each link has a frame: an origin (world, metres) and an angle (radians, from the world
// x axis, counter-clockwise). Link i is moved by joint i relative to its parent: the link its
// joint names (`parent`), by default link i-1 (the base frame for link 0), so a serial chain
// needs no names and a tree (a torso with two legs) names the branch points. Parents come before
// their children in the list. A body free in the plane hangs from the base by two prismatic
// joints (x, y) and a revolute one (its pitch): the floating planar base. A joint sits at
// `offset` in the parent frame; a revolute joint turns
// the link by `angle_offset + q_i`; a prismatic joint slides it by `q_i` along `axis` (a unit
// vector in the parent frame), the link keeping the parent angle plus `angle_offset`. A link's
// centre of mass and contact points are given in its own frame.
//
// Dynamics: B(q) qdd + C(q, qd) qd + G(q) = Q by the recursive Newton-Euler algorithm on the
// tree, exact.
// The world frame of stride's problems is aligned with the slope (x along the track, y normal
// to the ground), so gravity is the vector (-g sin(slope), -g cos(slope)).

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace stride::problem {

enum class JointType { kPrismatic, kRevolute };

struct Joint {
  std::string coordinate;  // name of q_i, e.g. "q1"
  JointType type = JointType::kRevolute;
  double offset_x = 0, offset_y = 0;  // joint position in the parent frame (m)
  double angle_offset = 0;            // added to the link angle (rad)
  double axis_x = 1, axis_y = 0;      // prismatic: unit axis in the parent frame
  bool actuated = true;
  /// The link this joint's link hangs from, by name, or "base" (the base frame); empty: the
  /// previous link (the base frame for joint 0). It must come before this joint's link.
  std::string parent = {};
  bool operator==(const Joint&) const = default;
};

struct Link {
  std::string name;
  double mass = 1;              // kg
  double length = 1;            // m (informative: drawing, defaults of tips)
  double com_x = 0, com_y = 0;  // centre of mass in the link frame (m)
  double inertia = 0;           // about the centre of mass (kg m^2)
  bool operator==(const Link&) const = default;
};

struct ContactPoint {
  std::string name;
  std::size_t link = 0;
  double x = 0, y = 0;  // in the link frame (m)
  /// The point is a sphere's centre (a foot's, a capsule's end): its gap is its height less
  /// this (m).
  double radius = 0;
  bool operator==(const ContactPoint&) const = default;
};

struct PlanarChain {
  double base_x = 0, base_y = 0, base_angle = 0;  // world pose of the base frame
  std::vector<Joint> joints;                      // joint i moves links[i]
  std::vector<Link> links;
  std::vector<ContactPoint> contacts;

  /// The parent of a link that hangs from the base frame (parent_links).
  static constexpr int kBase = -1;

  std::size_t dof() const { return joints.size(); }
  /// Each link's parent link, kBase for the base frame, from the joints' `parent` names (for a
  /// chain without names: i - 1). Assumes a valid chain (validate).
  std::vector<int> parent_links() const;
  std::size_t num_actuated() const;
  std::vector<std::size_t> actuated_joints() const;
  /// Throws std::invalid_argument naming the field for inconsistent data.
  void validate() const;
  /// Throws ConfigError naming the first joint that moves no mass at q (B(q) singular there):
  /// a chain of massless links needs a massed one beyond them.
  void check_inertia(std::span<const double> q) const;
  bool operator==(const PlanarChain&) const = default;
};

/// The PRR robot of docs/problem.md: carriage on a track at height `track_height`,
/// thigh and shank, a contact point at the foot.
PlanarChain prr_chain(double track_height = std::sqrt(2.0) / 2, double carriage_mass = 5,
                      double link_mass = 3, double link_length = 0.5);
/// A second chain for tests: an actuated cart with a double pendulum hanging from it
/// (unactuated revolute joints), contact point at the tip.
PlanarChain cart_double_pendulum();

// ---------------------------------------------------------------------------------------------

template <class T>
struct Vec2 {
  T x, y;
};

template <class T>
Vec2<T> rotate(const T& c, const T& s, double x, double y) {
  return {c * x - s * y, s * x + c * y};
}

template <class T>
T cross(const Vec2<T>& a, const Vec2<T>& b) {
  return a.x * b.y - a.y * b.x;
}

/// Kinematics of every link frame at q.
template <class T>
struct ChainPose {
  std::vector<T> angle, cos_a, sin_a;  // per link
  std::vector<Vec2<T>> origin;         // per link
  std::vector<Vec2<T>> step;           // origin[i] - its parent's origin, formed directly
  std::vector<Vec2<T>> axis;           // prismatic joints: world axis (unused for revolute)
  std::vector<int> parent;             // PlanarChain::parent_links()
};

template <class T>
ChainPose<T> chain_pose(const PlanarChain& chain, std::span<const T> q) {
  using std::cos;
  using std::sin;
  const std::size_t n = chain.dof();
  ChainPose<T> pose;
  pose.angle.resize(n);
  pose.cos_a.resize(n);
  pose.sin_a.resize(n);
  pose.origin.resize(n);
  pose.step.resize(n);
  pose.axis.resize(n);
  pose.parent = chain.parent_links();
  // A link whose angle no revolute joint moves has a constant angle: its cos/sin stay out of
  // the tape.
  std::vector<char> angle_constant(n);
  std::vector<double> constant_angle(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& j = chain.joints[i];
    const int p = pose.parent[i];
    const bool from_base = p == PlanarChain::kBase;
    const T pa = from_base ? T(chain.base_angle) : pose.angle[p];
    const T pc = from_base ? T(std::cos(chain.base_angle)) : pose.cos_a[p];
    const T ps = from_base ? T(std::sin(chain.base_angle)) : pose.sin_a[p];
    const Vec2<T> po = from_base ? Vec2<T>{T(chain.base_x), T(chain.base_y)} : pose.origin[p];
    const bool parent_angle_constant = from_base || angle_constant[p];
    const double pa_const = from_base ? chain.base_angle : constant_angle[p];
    // Relative steps are kept apart from absolute origins: differences of origins would make
    // every Jacobian depend structurally on the base translation (q1 - q1).
    Vec2<T> off = rotate(pc, ps, j.offset_x, j.offset_y);
    if (j.type == JointType::kRevolute) {
      pose.angle[i] = pa + (j.angle_offset + q[i]);
      pose.cos_a[i] = cos(pose.angle[i]);
      pose.sin_a[i] = sin(pose.angle[i]);
    } else {
      pose.axis[i] = rotate(pc, ps, j.axis_x, j.axis_y);
      off.x = off.x + q[i] * pose.axis[i].x;
      off.y = off.y + q[i] * pose.axis[i].y;
      if (parent_angle_constant) {
        angle_constant[i] = true;
        constant_angle[i] = pa_const + j.angle_offset;
        pose.angle[i] = T(constant_angle[i]);
        pose.cos_a[i] = T(std::cos(constant_angle[i]));
        pose.sin_a[i] = T(std::sin(constant_angle[i]));
      } else {
        pose.angle[i] = pa + j.angle_offset;
        pose.cos_a[i] = cos(pose.angle[i]);
        pose.sin_a[i] = sin(pose.angle[i]);
      }
    }
    pose.step[i] = off;
    pose.origin[i] = {po.x + off.x, po.y + off.y};
  }
  return pose;
}

/// World position of a point given in the frame of `link`.
template <class T>
Vec2<T> point_position(const ChainPose<T>& pose, std::size_t link, double x, double y) {
  const Vec2<T> r = rotate(pose.cos_a[link], pose.sin_a[link], x, y);
  return {pose.origin[link].x + r.x, pose.origin[link].y + r.y};
}

/// A point's offsets from the joints that move it: its link's joint and its ancestors', in
/// ascending order, each with r = p - origin[joint], summed from the relative steps (no
/// cancellation of the base translation).
template <class T>
struct PointOffsets {
  std::vector<std::size_t> joints;
  std::vector<Vec2<T>> r;
};

/// The offsets of the point (x, y) of `link`'s frame.
template <class T>
PointOffsets<T> point_offsets(const ChainPose<T>& pose, std::size_t link, double x, double y) {
  PointOffsets<T> o;
  o.joints.push_back(link);
  o.r.push_back(rotate(pose.cos_a[link], pose.sin_a[link], x, y));
  for (int child = static_cast<int>(link), p = pose.parent[link]; p != PlanarChain::kBase;
       child = p, p = pose.parent[p]) {
    const Vec2<T>& r = o.r.back();
    o.r.push_back({r.x + pose.step[child].x, r.y + pose.step[child].y});
    o.joints.push_back(static_cast<std::size_t>(p));
  }
  std::reverse(o.joints.begin(), o.joints.end());
  std::reverse(o.r.begin(), o.r.end());
  return o;
}

/// Column j of the linear-velocity Jacobian of a point, from its offset r_j = p - origin[j].
template <class T>
Vec2<T> point_jacobian_column(const PlanarChain& chain, const ChainPose<T>& pose,
                              const Vec2<T>& offset, std::size_t j) {
  if (chain.joints[j].type == JointType::kPrismatic) return pose.axis[j];
  return {-offset.y, offset.x};  // z x (p - o_j)
}

/// Adds J^T f to Q: the generalised force of a world force f at a point with `offsets`.
template <class T>
void add_point_force(const PlanarChain& chain, const ChainPose<T>& pose,
                     const PointOffsets<T>& offsets, const Vec2<T>& f, std::span<T> Q) {
  for (std::size_t k = 0; k < offsets.joints.size(); ++k) {
    const std::size_t j = offsets.joints[k];
    const Vec2<T> col = point_jacobian_column(chain, pose, offsets.r[k], j);
    Q[j] = Q[j] + (col.x * f.x + col.y * f.y);
  }
}

/// Recursive Newton-Euler: tau = B(q) qdd + C(q, qd) qd - sum_i m_i J_ci^T gravity.
/// `gravity` is the gravitational acceleration vector in the world frame (m/s^2).
template <class T>
std::vector<T> inverse_dynamics(const PlanarChain& chain, std::span<const T> q,
                                std::span<const T> qd, std::span<const T> qdd,
                                const Vec2<T>& gravity) {
  const std::size_t n = chain.dof();
  const ChainPose<T> pose = chain_pose(chain, q);
  // Forward: angular velocity / acceleration, origin acceleration, centre-of-mass acceleration.
  std::vector<T> omega(n), alpha(n);
  std::vector<Vec2<T>> acc(n), com(n), fnet(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& j = chain.joints[i];
    const int p = pose.parent[i];
    const T w_p = p == PlanarChain::kBase ? T(0.0) : omega[p];
    const T a_p = p == PlanarChain::kBase ? T(0.0) : alpha[p];
    const Vec2<T> acc_p = p == PlanarChain::kBase ? Vec2<T>{T(0.0), T(0.0)} : acc[p];
    const Vec2<T>& d = pose.step[i];
    // a_i = a_p + alpha_p x d + omega_p x (omega_p x d) (+ prismatic terms)
    Vec2<T> a{acc_p.x - a_p * d.y - w_p * w_p * d.x, acc_p.y + a_p * d.x - w_p * w_p * d.y};
    T w = w_p, al = a_p;
    if (j.type == JointType::kRevolute) {
      w = w_p + qd[i];
      al = a_p + qdd[i];
    } else {
      const Vec2<T>& u = pose.axis[i];
      // + qdd u + 2 omega_p x (qd u)
      a.x = a.x + qdd[i] * u.x - 2.0 * w_p * qd[i] * u.y;
      a.y = a.y + qdd[i] * u.y + 2.0 * w_p * qd[i] * u.x;
    }
    omega[i] = w;
    alpha[i] = al;
    acc[i] = a;
    const Link& L = chain.links[i];
    com[i] = rotate(pose.cos_a[i], pose.sin_a[i], L.com_x, L.com_y);
    const Vec2<T>& r = com[i];
    const Vec2<T> ac{a.x - al * r.y - w * w * r.x, a.y + al * r.x - w * w * r.y};
    fnet[i] = {L.mass * (ac.x - gravity.x), L.mass * (ac.y - gravity.y)};
  }
  // Backward: force F_k and moment M_k (about origin k) that the parent exerts on link k, its
  // children's added in turn (a chain's one child in the order a chain's recursion adds it).
  std::vector<std::vector<std::size_t>> children(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (pose.parent[i] != PlanarChain::kBase) children[pose.parent[i]].push_back(i);
  }
  std::vector<T> tau(n), M(n);
  std::vector<Vec2<T>> F(n);
  for (std::size_t k = n; k-- > 0;) {
    const Link& L = chain.links[k];
    const std::vector<std::size_t>& kids = children[k];
    const Vec2<T> F_c = kids.empty() ? Vec2<T>{T(0.0), T(0.0)} : F[kids[0]];
    const T M_c = kids.empty() ? T(0.0) : M[kids[0]];
    Vec2<T> Fk{fnet[k].x + F_c.x, fnet[k].y + F_c.y};
    T Mk = L.inertia * alpha[k] + cross(com[k], fnet[k]) + M_c;
    if (!kids.empty()) Mk = Mk + cross(pose.step[kids[0]], F_c);
    for (std::size_t c = 1; c < kids.size(); ++c) {
      Fk = {Fk.x + F[kids[c]].x, Fk.y + F[kids[c]].y};
      Mk = Mk + M[kids[c]];
      Mk = Mk + cross(pose.step[kids[c]], F[kids[c]]);
    }
    if (chain.joints[k].type == JointType::kRevolute) {
      tau[k] = Mk;
    } else {
      tau[k] = Fk.x * pose.axis[k].x + Fk.y * pose.axis[k].y;
    }
    F[k] = Fk;
    M[k] = Mk;
  }
  return tau;
}

/// B(q), column by column from inverse dynamics (qd = 0, no gravity): for tests and tools.
template <class T>
std::vector<T> mass_matrix(const PlanarChain& chain, std::span<const T> q) {
  const std::size_t n = chain.dof();
  std::vector<T> B(n * n), zero(n, T(0.0)), e(n, T(0.0));
  for (std::size_t j = 0; j < n; ++j) {
    e[j] = T(1.0);
    const auto col = inverse_dynamics<T>(chain, q, zero, e, {T(0.0), T(0.0)});
    for (std::size_t i = 0; i < n; ++i) B[i * n + j] = col[i];
    e[j] = T(0.0);
  }
  return B;
}

/// Kinetic and potential energy (for tests: conservation, power balance).
template <class T>
T kinetic_energy(const PlanarChain& chain, std::span<const T> q, std::span<const T> qd) {
  const auto B = mass_matrix<T>(chain, q);
  const std::size_t n = chain.dof();
  T ke = T(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) ke = ke + 0.5 * qd[i] * B[i * n + j] * qd[j];
  }
  return ke;
}

template <class T>
T potential_energy(const PlanarChain& chain, std::span<const T> q, const Vec2<T>& gravity) {
  const ChainPose<T> pose = chain_pose(chain, q);
  T pe = T(0.0);
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const Link& L = chain.links[i];
    const Vec2<T> c = point_position(pose, i, L.com_x, L.com_y);
    pe = pe - L.mass * (gravity.x * c.x + gravity.y * c.y);
  }
  return pe;
}

}  // namespace stride::problem
