#pragma once
// A planar serial chain described by data, and its kinematics and dynamics as templates on the
// scalar (the same code runs with double and with ad::Var).
//
// Frames. Each link has a frame: an origin (world, metres) and an angle (radians, from the world
// x axis, counter-clockwise). Link i is moved by joint i relative to its parent, link i-1 (the
// base frame for link 0). A joint sits at `offset` in the parent frame; a revolute joint turns
// the link by `angle_offset + q_i`; a prismatic joint slides it by `q_i` along `axis` (a unit
// vector in the parent frame), the link keeping the parent angle plus `angle_offset`. A link's
// centre of mass and contact points are given in its own frame.
//
// Dynamics: B(q) qdd + C(q, qd) qd + G(q) = Q by the recursive Newton-Euler algorithm, exact.
// The world frame of stride's problems is aligned with the slope (x along the track, y normal
// to the ground), so gravity is the vector (-g sin(slope), -g cos(slope)).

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
  bool operator==(const ContactPoint&) const = default;
};

struct PlanarChain {
  double base_x = 0, base_y = 0, base_angle = 0;  // world pose of the base frame
  std::vector<Joint> joints;                      // joint i moves links[i]
  std::vector<Link> links;
  std::vector<ContactPoint> contacts;

  std::size_t dof() const { return joints.size(); }
  std::size_t num_actuated() const;
  std::vector<std::size_t> actuated_joints() const;
  /// Throws std::invalid_argument naming the field for inconsistent data.
  void validate() const;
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
  std::vector<Vec2<T>> step;           // origin[i] - origin[i-1] (base for i = 0), formed directly
  std::vector<Vec2<T>> axis;           // prismatic joints: world axis (unused for revolute)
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
  T pa = T(chain.base_angle);
  T pc = T(std::cos(chain.base_angle)), ps = T(std::sin(chain.base_angle));
  Vec2<T> po{T(chain.base_x), T(chain.base_y)};
  bool parent_angle_constant = true;  // keeps cos/sin of constant angles out of the tape
  double pa_const = chain.base_angle;
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& j = chain.joints[i];
    // Relative steps are kept apart from absolute origins: differences of origins would make
    // every Jacobian depend structurally on the base translation (q1 - q1).
    Vec2<T> off = rotate(pc, ps, j.offset_x, j.offset_y);
    if (j.type == JointType::kRevolute) {
      pose.angle[i] = pa + (j.angle_offset + q[i]);
      pose.cos_a[i] = cos(pose.angle[i]);
      pose.sin_a[i] = sin(pose.angle[i]);
      parent_angle_constant = false;
    } else {
      pose.axis[i] = rotate(pc, ps, j.axis_x, j.axis_y);
      off.x = off.x + q[i] * pose.axis[i].x;
      off.y = off.y + q[i] * pose.axis[i].y;
      if (parent_angle_constant) {
        pa_const += j.angle_offset;
        pose.angle[i] = T(pa_const);
        pose.cos_a[i] = T(std::cos(pa_const));
        pose.sin_a[i] = T(std::sin(pa_const));
      } else {
        pose.angle[i] = pa + j.angle_offset;
        pose.cos_a[i] = cos(pose.angle[i]);
        pose.sin_a[i] = sin(pose.angle[i]);
      }
    }
    const Vec2<T> o{po.x + off.x, po.y + off.y};
    pose.step[i] = off;
    pose.origin[i] = o;
    pa = pose.angle[i];
    pc = pose.cos_a[i];
    ps = pose.sin_a[i];
    po = o;
  }
  return pose;
}

/// World position of a point given in the frame of `link`.
template <class T>
Vec2<T> point_position(const ChainPose<T>& pose, std::size_t link, double x, double y) {
  const Vec2<T> r = rotate(pose.cos_a[link], pose.sin_a[link], x, y);
  return {pose.origin[link].x + r.x, pose.origin[link].y + r.y};
}

/// p - origin[j] for j = 0..link, p the point (x, y) of `link`'s frame, summed from the
/// relative steps (no cancellation of the base translation).
template <class T>
std::vector<Vec2<T>> point_offsets(const ChainPose<T>& pose, std::size_t link, double x, double y) {
  std::vector<Vec2<T>> r(link + 1);
  r[link] = rotate(pose.cos_a[link], pose.sin_a[link], x, y);
  for (std::size_t j = link; j-- > 0;) {
    r[j] = {r[j + 1].x + pose.step[j + 1].x, r[j + 1].y + pose.step[j + 1].y};
  }
  return r;
}

/// Column j of the linear-velocity Jacobian of a point, from its offset r_j = p - origin[j].
template <class T>
Vec2<T> point_jacobian_column(const PlanarChain& chain, const ChainPose<T>& pose,
                              const Vec2<T>& offset, std::size_t j) {
  if (chain.joints[j].type == JointType::kPrismatic) return pose.axis[j];
  return {-offset.y, offset.x};  // z x (p - o_j)
}

/// Adds J^T f to Q: the generalised force of a world force f at a point with offsets r_j.
template <class T>
void add_point_force(const PlanarChain& chain, const ChainPose<T>& pose,
                     const std::vector<Vec2<T>>& offsets, const Vec2<T>& f, std::span<T> Q) {
  for (std::size_t j = 0; j < offsets.size(); ++j) {
    const Vec2<T> col = point_jacobian_column(chain, pose, offsets[j], j);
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
  T w_p = T(0.0), a_p = T(0.0);
  Vec2<T> acc_p{T(0.0), T(0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& j = chain.joints[i];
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
    w_p = w;
    a_p = al;
    acc_p = a;
  }
  // Backward: force F_i and moment M_i (about origin i) that the parent exerts on link i.
  std::vector<T> tau(n);
  Vec2<T> F_c{T(0.0), T(0.0)};
  T M_c = T(0.0);
  for (std::size_t k = n; k-- > 0;) {
    const Link& L = chain.links[k];
    Vec2<T> F{fnet[k].x + F_c.x, fnet[k].y + F_c.y};
    T M = L.inertia * alpha[k] + cross(com[k], fnet[k]) + M_c;
    if (k + 1 < n) M = M + cross(pose.step[k + 1], F_c);
    if (chain.joints[k].type == JointType::kRevolute) {
      tau[k] = M;
    } else {
      tau[k] = F.x * pose.axis[k].x + F.y * pose.axis[k].y;
    }
    F_c = F;
    M_c = M;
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
