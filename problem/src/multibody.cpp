#include "stride/problem/multibody.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "stride/problem/config_error.hpp"
#include "stride/problem/config_keys.hpp"

namespace stride::problem {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& allowed) {
  std::ostringstream v;
  v << value;
  throw ConfigError("problem.model." + field, v.str(), allowed);
}

/// Each joint's parent names "base" or a link listed before its own; no link is named "base"
/// (the word names the base frame).
void check_parents(const PlanarChain& chain) {
  for (std::size_t i = 0; i < chain.links.size(); ++i) {
    if (chain.links[i].name == "base") {
      throw ConfigError("problem.model.links[" + std::to_string(i) + "].name", "base",
                        "a name other than base (a joint's parent: base is the base frame)");
    }
  }
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    const std::string& name = chain.joints[i].parent;
    if (name.empty() || name == "base") continue;
    std::size_t matches = 0;
    for (std::size_t l = 0; l < i; ++l) matches += chain.links[l].name == name;
    if (matches > 1) {
      throw ConfigError("problem.model.joints[" + std::to_string(i) + "].parent", name,
                        "the name of one link: " + std::to_string(matches) +
                            " links before this joint's are named so");
    }
    if (matches == 1) continue;
    std::string names = "base";
    for (std::size_t l = 0; l < i; ++l) names += ", " + chain.links[l].name;
    throw ConfigError("problem.model.joints[" + std::to_string(i) + "].parent", name,
                      "base or the name of a link before this joint's (" + names +
                          "): parents come before their children");
  }
}

}  // namespace

std::size_t PlanarChain::num_actuated() const { return actuated_joints().size(); }

std::vector<std::size_t> PlanarChain::actuated_joints() const {
  std::vector<std::size_t> a;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].actuated) a.push_back(i);
  }
  return a;
}

void PlanarChain::validate() const {
  check_ranges(chain_keys(), *this, "problem.model.");
  const auto element = [](const char* list, std::size_t i) {
    return "problem.model." + std::string(list) + "[" + std::to_string(i) + "].";
  };
  for (std::size_t i = 0; i < joints.size(); ++i) {
    check_ranges(joint_keys(), joints[i], element("joints", i));
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    check_ranges(link_keys(), links[i], element("links", i));
  }
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    check_ranges(contact_point_keys(), contacts[i], element("contacts", i));
  }
  if (joints.empty()) {
    throw ConfigError("problem.model.joints", "[]", "at least one joint");
  }
  if (links.size() != joints.size()) {
    throw ConfigError("problem.model.links", std::to_string(links.size()) + " links",
                      std::to_string(joints.size()) + " links, one per joint");
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Joint& j = joints[i];
    if (j.type == JointType::kPrismatic) {
      const double norm = std::hypot(j.axis_x, j.axis_y);
      if (!(std::fabs(norm - 1.0) < 1e-9)) {
        bad("joints[" + std::to_string(i) + "].axis", norm, "must be a unit vector");
      }
    }
    if (j.coordinate.empty()) {
      throw ConfigError("problem.model.joints[" + std::to_string(i) + "].coordinate", "\"\"",
                        "a non-empty name");
    }
    // The coordinates name the CSV columns (a warm start is read back by them).
    for (std::size_t e = 0; e < i; ++e) {
      if (joints[e].coordinate == j.coordinate) {
        throw ConfigError("problem.model.joints[" + std::to_string(i) + "].coordinate",
                          "\"" + j.coordinate + "\"",
                          "a name no other joint has (joints[" + std::to_string(e) + "] has it)");
      }
    }
  }
  check_parents(*this);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (contacts[c].link >= links.size()) {
      bad("contacts[" + std::to_string(c) + "].link", static_cast<double>(contacts[c].link),
          "must name one of the " + std::to_string(links.size()) + " links (0-based)");
    }
  }
}

std::vector<int> PlanarChain::parent_links() const {
  std::vector<int> parent(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string& name = joints[i].parent;
    parent[i] = static_cast<int>(i) - 1;  // empty: the previous link (the base for link 0)
    if (name == "base") parent[i] = kBase;
    for (std::size_t l = 0; l < i && !name.empty() && name != "base"; ++l) {
      if (links[l].name == name) parent[i] = static_cast<int>(l);
    }
  }
  return parent;
}

void PlanarChain::check_inertia(std::span<const double> q) const {
  // Cholesky of B(q): a pivot that vanishes against B's scale is a coordinate that moves no
  // mass beyond what the coordinates before it already move.
  const std::size_t n = dof();
  std::vector<double> B = mass_matrix<double>(*this, q);
  double scale = 0;
  for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, std::fabs(B[i * n + i]));
  for (std::size_t k = 0; k < n; ++k) {
    double pivot = B[k * n + k];
    for (std::size_t j = 0; j < k; ++j) pivot -= B[k * n + j] * B[k * n + j];
    if (!(pivot > 1e-12 * scale)) {
      throw ConfigError("problem.model.joints[" + std::to_string(k) + "]",
                        joints[k].coordinate + " moves no mass",
                        "every joint moving some mass or inertia at q_initial (a massless link "
                        "needs a massed one beyond it)");
    }
    const double d = std::sqrt(pivot);
    B[k * n + k] = d;
    for (std::size_t i = k + 1; i < n; ++i) {
      double v = B[i * n + k];
      for (std::size_t j = 0; j < k; ++j) v -= B[i * n + j] * B[k * n + j];
      B[i * n + k] = v / d;
    }
  }
}

PlanarChain prr_chain(double track_height, double carriage_mass, double link_mass,
                      double link_length) {
  PlanarChain c;
  Joint slide{"q1", JointType::kPrismatic, 0.0, track_height, 0.0, 1.0, 0.0, false};
  Joint hip{"q2", JointType::kRevolute, 0.0, 0.0, -std::numbers::pi / 2, 1.0, 0.0, true};
  Joint knee{"q3", JointType::kRevolute, link_length, 0.0, 0.0, 1.0, 0.0, true};
  c.joints = {slide, hip, knee};
  const double inertia = link_mass * link_length * link_length / 12;
  c.links = {{"carriage", carriage_mass, 0.0, 0.0, 0.0, 0.0},
             {"thigh", link_mass, link_length, link_length / 2, 0.0, inertia},
             {"shank", link_mass, link_length, link_length / 2, 0.0, inertia}};
  c.contacts = {{"foot", 2, link_length, 0.0}};
  return c;
}

PlanarChain cart_double_pendulum() {
  PlanarChain c;
  c.base_y = 1.2;
  Joint cart{"x", JointType::kPrismatic, 0.0, 0.0, 0.0, 1.0, 0.0, true};
  Joint j1{"theta1", JointType::kRevolute, 0.0, 0.0, -std::numbers::pi / 2, 1.0, 0.0, false};
  Joint j2{"theta2", JointType::kRevolute, 0.6, 0.0, 0.0, 1.0, 0.0, false};
  c.joints = {cart, j1, j2};
  c.links = {{"cart", 2.0, 0.3, 0.0, 0.0, 0.02},
             {"pole1", 1.0, 0.6, 0.3, 0.0, 1.0 * 0.36 / 12},
             {"pole2", 0.7, 0.4, 0.2, 0.03, 0.012}};
  c.contacts = {{"tip", 2, 0.4, 0.0}};
  return c;
}

}  // namespace stride::problem
