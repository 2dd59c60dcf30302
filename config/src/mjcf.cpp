// MJCF's planar subset read into a PlanarChain (mjcf.hpp): the elements and attributes it takes,
// each checked, the rest refused with its line.

#include "stride/config/mjcf.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "stride/problem/config.hpp"
#include "stride/problem/config_error.hpp"

namespace stride::config {
namespace {

using problem::ConfigError;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

constexpr double kPi = std::numbers::pi;
constexpr double kDefaultDensity = 1000;  // MuJoCo's, kg/m^3

struct Point {
  double x = 0, y = 0;  // stride's plane: MuJoCo's x and z
};

/// A body's mass in a link's frame: its sum, first moment and second moment about the origin.
struct MassSum {
  double m = 0, mx = 0, my = 0, i0 = 0;
  void add(double mass, Point c, double inertia_about_c) {
    m += mass;
    mx += mass * c.x;
    my += mass * c.y;
    i0 += inertia_about_c + mass * (c.x * c.x + c.y * c.y);
  }
};

std::string join(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  MjcfModel read(const XMLElement* root) {
    if (!root || std::strcmp(root->Name(), "mujoco") != 0) {
      throw ConfigError("problem.model.mjcf", file_, "an MJCF file (a <mujoco> element)");
    }
    attributes(root, {"model"});
    const XMLElement* world = nullptr;
    const XMLElement* actuators = nullptr;
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string name = e->Name();
      if (name == "compiler") {
        compiler(e);
      } else if (name == "default") {
        defaults(e);
      } else if (name == "worldbody" && !world) {
        world = e;
      } else if (name == "actuator" && !actuators) {
        actuators = e;
      } else {
        refuse(e, "<" + name + ">", "compiler, default, worldbody and actuator, each once");
      }
    }
    if (!world) throw ConfigError("problem.model.mjcf", file_, "a <worldbody>");
    worldbody(world);
    if (actuators) motors(actuators);
    if (out_.chain.joints.empty()) {
      throw ConfigError("problem.model.mjcf", file_, "a body with a joint in <worldbody>");
    }
    finish_masses();
    return out_;
  }

 private:
  [[noreturn]] void refuse(const XMLElement* e, const std::string& what,
                           const std::string& allowed) const {
    throw ConfigError("problem.model.mjcf",
                      file_ + ":" + std::to_string(e->GetLineNum()) + ": " + what, allowed);
  }

  /// Refuses any attribute of `e` not in `allowed`.
  void attributes(const XMLElement* e, std::initializer_list<const char*> allowed) const {
    for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      bool known = false;
      for (const char* n : allowed) known = known || std::strcmp(a->Name(), n) == 0;
      if (!known) {
        refuse(e, "<" + std::string(e->Name()) + " " + a->Name() + "=\"" + a->Value() + "\">",
               "the planar subset's attributes of <" + std::string(e->Name()) +
                   ">: " + (allowed.size() ? join(allowed) : std::string("none")));
      }
    }
  }

  /// The attribute, or its <default>'s, or null.
  const char* value(const XMLElement* e, const char* name) const {
    if (const char* v = e->Attribute(name)) return v;
    const auto d = defaults_.find(e->Name());
    if (d == defaults_.end()) return nullptr;
    const auto v = d->second.find(name);
    return v == d->second.end() ? nullptr : v->second.c_str();
  }

  std::vector<double> numbers(const XMLElement* e, const char* name, std::size_t count,
                              std::vector<double> fallback = {}) const {
    const char* text = value(e, name);
    if (!text) return fallback;
    std::istringstream in(text);
    std::vector<double> v;
    for (double x = 0; in >> x;) v.push_back(x);
    if (!in.eof() || (count && v.size() != count) || v.empty()) {
      refuse(e, "<" + std::string(e->Name()) + " " + name + "=\"" + text + "\">",
             count ? std::to_string(count) + " numbers" : std::string("numbers"));
    }
    for (double x : v) {
      if (!std::isfinite(x)) {
        refuse(e, "<" + std::string(e->Name()) + " " + name + "=\"" + text + "\">",
               "finite numbers");
      }
    }
    return v;
  }

  /// A position in the x-z plane (its y must be 0).
  Point planar(const XMLElement* e, const char* name) const {
    const std::vector<double> v = numbers(e, name, 3, {0, 0, 0});
    if (v[1] != 0) {
      refuse(e, "<" + std::string(e->Name()) + " " + name + "=\"" + value(e, name) + "\">",
             "a point in the x-z plane (y = 0)");
    }
    return {v[0], v[2]};
  }

  std::string word(const XMLElement* e, const char* name, const std::string& fallback,
                   std::initializer_list<const char*> allowed) const {
    const char* v = value(e, name);
    if (!v) return fallback;
    for (const char* a : allowed) {
      if (std::strcmp(v, a) == 0) return v;
    }
    refuse(e, "<" + std::string(e->Name()) + " " + name + "=\"" + v + "\">", join(allowed));
  }

  void compiler(const XMLElement* e) {
    attributes(e, {"angle", "inertiafromgeom", "coordinate"});
    degrees_ = word(e, "angle", "degree", {"degree", "radian"}) == "degree";
    inertia_from_geom_ = word(e, "inertiafromgeom", "auto", {"true", "false", "auto"});
    (void)word(e, "coordinate", "local", {"local"});
  }

  void defaults(const XMLElement* e) {
    attributes(e, {});
    for (const XMLElement* d = e->FirstChildElement(); d; d = d->NextSiblingElement()) {
      const std::string name = d->Name();
      if (name == "joint") {
        attributes(d, {"type", "axis", "pos", "range", "limited"});
      } else if (name == "geom") {
        attributes(d, {"type", "size", "density", "contype", "conaffinity", "rgba"});
      } else if (name == "motor") {
        attributes(d, {"gear", "ctrlrange", "ctrllimited"});
      } else {
        refuse(d, "<default><" + name + ">", "defaults of joint, geom and motor");
      }
      for (const XMLAttribute* a = d->FirstAttribute(); a; a = a->Next()) {
        defaults_[name][a->Name()] = a->Value();
      }
    }
  }

  void worldbody(const XMLElement* w) {
    attributes(w, {});
    for (const XMLElement* e = w->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string name = e->Name();
      if (name == "body") {
        body(e, problem::PlanarChain::kBase, {0, 0});
      } else if (name == "geom" &&
                 std::string(value(e, "type") ? value(e, "type") : "") == "plane") {
        attributes(e, {"name", "type", "size", "pos", "rgba", "contype", "conaffinity"});
        if (planar(e, "pos").y != 0) refuse(e, "<geom type=\"plane\" pos=...>", "a floor at z = 0");
      } else {
        refuse(e, "<worldbody><" + name + ">", "bodies, and a plane (the ground)");
      }
    }
  }

  /// A body whose frame origin is at `origin` in link `link`'s frame (kBase: the base frame).
  void body(const XMLElement* b, int link, Point origin) {
    attributes(b, {"name", "pos"});
    const Point pos = planar(b, "pos");
    const Point at{origin.x + pos.x, origin.y + pos.y};
    const std::string name =
        b->Attribute("name") ? b->Attribute("name") : "body" + std::to_string(bodies_++);
    std::vector<const XMLElement*> joints;
    for (const XMLElement* e = b->FirstChildElement("joint"); e;
         e = e->NextSiblingElement("joint")) {
      joints.push_back(e);
    }
    Point shift{0, 0};  // the body frame's origin in its link's frame, negated
    if (joints.empty()) {
      if (link == problem::PlanarChain::kBase) {
        refuse(b, "<body name=\"" + name + "\"> without a joint in <worldbody>",
               "bodies that move: a part fixed to the world is outside the subset");
      }
      shift = at;  // welded: its points are its parent link's
    } else {
      link = add_joints(name, joints, link, at, shift);
    }
    const Point to_link = joints.empty() ? at : shift;
    MassSum own, from_inertial;
    bool has_inertial = false;
    for (const XMLElement* e = b->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string child = e->Name();
      if (child == "joint") continue;
      if (child == "geom") {
        geom(e, link, to_link, own);
      } else if (child == "inertial") {
        has_inertial = true;
        inertial(e, to_link, from_inertial);
      } else if (child != "body") {
        refuse(e, "<body><" + child + ">", "joint, geom, inertial and body");
      }
    }
    const bool use_inertial = has_inertial && inertia_from_geom_ != "true";
    add_body_mass(b, name, link, use_inertial ? from_inertial : own, has_inertial);
    for (const XMLElement* e = b->FirstChildElement("body"); e; e = e->NextSiblingElement("body")) {
      body(e, link, to_link);
    }
  }

  /// The links of a body's joints: all massless but the last, which carries the body. Returns
  /// the last one's index; `shift` becomes the body frame's origin in its frame.
  int add_joints(const std::string& body_name, const std::vector<const XMLElement*>& joints,
                 int parent, Point at, Point& shift) {
    Point previous;  // the previous joint's position in the body's frame
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const XMLElement* e = joints[k];
      attributes(e, {"name", "type", "axis", "pos", "range", "limited"});
      problem::Joint j;
      const std::string type = word(e, "type", "hinge", {"hinge", "slide"});
      const std::vector<double> axis = numbers(e, "axis", 3, {0, 0, 1});
      const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
      const Point pos = type == "hinge" ? planar(e, "pos") : Point{0, 0};
      double sign = 1;
      if (type == "hinge") {
        if (!(norm > 0) || std::fabs(axis[0]) > 1e-12 * norm || std::fabs(axis[2]) > 1e-12 * norm) {
          refuse(e,
                 "<joint type=\"hinge\" axis=\"" +
                     std::string(value(e, "axis") ? value(e, "axis") : "0 0 1") + "\">",
                 "a hinge about the plane's normal, axis 0 1 0 or 0 -1 0 (a 3-D joint axis is "
                 "outside the planar subset)");
        }
        j.type = problem::JointType::kRevolute;
        sign = axis[1] > 0 ? -1 : 1;  // about +y: clockwise in stride's x-y plane
      } else {
        if (!(norm > 0) || std::fabs(axis[1]) > 1e-12 * norm) {
          refuse(e, "<joint type=\"slide\" axis=...>", "a slide in the x-z plane (axis y = 0)");
        }
        j.type = problem::JointType::kPrismatic;
        j.axis_x = axis[0] / norm;
        j.axis_y = axis[2] / norm;
      }
      j.coordinate = e->Attribute("name") ? e->Attribute("name")
                                          : "q" + std::to_string(out_.chain.joints.size() + 1);
      // Link k's origin is at the joint, pos in the body's frame: joint 0 sits there in the
      // parent's frame, each next one relative to the one before.
      j.offset_x = k == 0 ? at.x + pos.x : pos.x - previous.x;
      j.offset_y = k == 0 ? at.y + pos.y : pos.y - previous.y;
      previous = pos;
      j.actuated = false;  // a motor makes it actuated
      j.parent = parent == problem::PlanarChain::kBase ? "base" : out_.chain.links[parent].name;
      range(e, type == "hinge", sign);
      const bool last = k + 1 == joints.size();
      problem::Link l;
      l.name = last ? body_name : body_name + "/" + j.coordinate;
      l.mass = 0;
      l.length = 0;
      out_.chain.joints.push_back(j);
      out_.chain.links.push_back(l);
      masses_.emplace_back();
      parent = static_cast<int>(out_.chain.links.size()) - 1;
    }
    shift = {-previous.x, -previous.y};
    return parent;
  }

  void range(const XMLElement* e, bool hinge, double sign) {
    const std::vector<double> r = numbers(e, "range", 2, {});
    const std::string limited = word(e, "limited", "auto", {"true", "false", "auto"});
    double lo = -problem::ProblemConfig::kInf, hi = problem::ProblemConfig::kInf;
    if (limited == "true" && r.empty()) refuse(e, "<joint limited=\"true\">", "a range with it");
    if (!r.empty() && limited != "false") {
      const double unit = hinge && degrees_ ? kPi / 180 : 1;
      if (!(r[0] < r[1])) refuse(e, "<joint range=...>", "lo < hi");
      lo = sign > 0 ? r[0] * unit : -r[1] * unit;
      hi = sign > 0 ? r[1] * unit : -r[0] * unit;
    }
    out_.q_lower.push_back(lo);
    out_.q_upper.push_back(hi);
  }

  void geom(const XMLElement* e, int link, Point to_link, MassSum& own) {
    attributes(e, {"name", "type", "size", "fromto", "pos", "mass", "density", "contype",
                   "conaffinity", "rgba"});
    const std::string type = word(e, "type", "sphere", {"capsule", "sphere", "box"});
    const std::string name =
        e->Attribute("name") ? e->Attribute("name") : "geom" + std::to_string(geoms_++);
    const std::vector<double> size = numbers(e, "size", 0, {});
    const auto need = [&](std::size_t n) {
      if (size.size() < n || size[0] <= 0) refuse(e, "<geom size=...>", "a positive size");
    };
    const auto in_link = [&](Point p) { return Point{p.x + to_link.x, p.y + to_link.y}; };
    double volume = 0, inertia_per_mass = 0;
    Point centre;
    std::vector<std::pair<Point, double>> contacts;  // points in the link frame, radii
    if (type == "capsule") {
      need(1);
      const double r = size[0];
      Point a, b;
      if (value(e, "fromto")) {
        const std::vector<double> f = numbers(e, "fromto", 6);
        if (f[1] != 0 || f[4] != 0) refuse(e, "<geom fromto=...>", "ends in the x-z plane");
        a = in_link({f[0], f[2]});
        b = in_link({f[3], f[5]});
      } else {
        need(2);
        const Point p = in_link(planar(e, "pos"));
        a = {p.x, p.y - size[1]};
        b = {p.x, p.y + size[1]};
      }
      const double L = std::hypot(b.x - a.x, b.y - a.y);
      const double cylinder = kPi * r * r * L, hemisphere = 2.0 / 3.0 * kPi * r * r * r;
      volume = cylinder + 2 * hemisphere;
      // Per unit of mass: the cylinder's (3 r^2 + L^2) / 12 and two hemispheres', each about
      // its own centre (83/320 r^2) moved out to L/2 + 3r/8.
      const double d = L / 2 + 3 * r / 8;
      inertia_per_mass =
          (cylinder * (3 * r * r + L * L) / 12 + 2 * hemisphere * (83.0 / 320.0 * r * r + d * d)) /
          volume;
      centre = {(a.x + b.x) / 2, (a.y + b.y) / 2};
      contacts = {{a, r}, {b, r}};
    } else if (type == "sphere") {
      need(1);
      const double r = size[0];
      centre = in_link(planar(e, "pos"));
      volume = 4.0 / 3.0 * kPi * r * r * r;
      inertia_per_mass = 0.4 * r * r;
      contacts = {{centre, r}};
    } else {
      need(3);
      centre = in_link(planar(e, "pos"));
      volume = 8 * size[0] * size[1] * size[2];
      inertia_per_mass = (size[0] * size[0] + size[2] * size[2]) / 3;
      for (const double sx : {-size[0], size[0]}) {
        for (const double sz : {-size[2], size[2]}) {
          contacts.push_back({{centre.x + sx, centre.y + sz}, 0.0});
        }
      }
    }
    const std::vector<double> given_mass = numbers(e, "mass", 1, {});
    const std::vector<double> density = numbers(e, "density", 1, {kDefaultDensity});
    const double mass = given_mass.empty() ? density[0] * volume : given_mass[0];
    if (!(mass >= 0)) refuse(e, "<geom mass=...>", "a mass >= 0");
    own.add(mass, centre, mass * inertia_per_mass);
    const bool collides =
        numbers(e, "contype", 1, {1})[0] != 0 || numbers(e, "conaffinity", 1, {1})[0] != 0;
    if (!collides) return;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      problem::ContactPoint c;
      c.name = contacts.size() == 1 ? name : name + "_" + std::to_string(k);
      c.link = static_cast<std::size_t>(link);
      c.x = contacts[k].first.x;
      c.y = contacts[k].first.y;
      c.radius = contacts[k].second;
      out_.chain.contacts.push_back(c);
    }
  }

  void inertial(const XMLElement* e, Point to_link, MassSum& sum) {
    attributes(e, {"pos", "mass", "diaginertia"});
    const Point p = planar(e, "pos");
    const std::vector<double> m = numbers(e, "mass", 1);
    const std::vector<double> d = numbers(e, "diaginertia", 3);
    if (m.empty() || d.empty() || !(m[0] >= 0) || !(d[1] >= 0)) {
      refuse(e, "<inertial>", "mass and diaginertia, each >= 0");
    }
    sum = {};
    sum.add(m[0], {p.x + to_link.x, p.y + to_link.y}, d[1]);  // about y, the plane's normal
  }

  /// The body's mass into its link's: its <inertial>'s (`mass`, with has_inertial) or its
  /// geoms' as the compiler says.
  void add_body_mass(const XMLElement* b, const std::string& name, int link, const MassSum& mass,
                     bool has_inertial) {
    if (inertia_from_geom_ == "false" && !has_inertial) {
      refuse(b, "<body name=\"" + name + "\"> without <inertial>",
             "an <inertial> where inertiafromgeom is false");
    }
    const MassSum& own = mass;
    if (!(own.m > 0)) {
      refuse(b, "<body name=\"" + name + "\"> of no mass",
             "a body with mass (geoms with a size, or an <inertial>)");
    }
    MassSum& s = masses_.at(static_cast<std::size_t>(link));
    s.m += own.m;
    s.mx += own.mx;
    s.my += own.my;
    s.i0 += own.i0;
  }

  void motors(const XMLElement* a) {
    attributes(a, {});
    std::vector<double> u_max(out_.chain.joints.size(), 0);
    for (const XMLElement* e = a->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (std::strcmp(e->Name(), "motor") != 0) {
        refuse(e, "<actuator><" + std::string(e->Name()) + ">", "motors");
      }
      attributes(e, {"name", "joint", "gear", "ctrlrange", "ctrllimited"});
      const char* joint = e->Attribute("joint");
      std::size_t j = 0;
      while (joint && j < out_.chain.joints.size() && out_.chain.joints[j].coordinate != joint) ++j;
      if (!joint || j == out_.chain.joints.size()) {
        refuse(e, "<motor joint=\"" + std::string(joint ? joint : "") + "\">", "a joint's name");
      }
      if (out_.chain.joints[j].actuated) refuse(e, "<motor joint=...>", "one motor per joint");
      const double gear = numbers(e, "gear", 0, {1})[0];
      const std::vector<double> r = numbers(e, "ctrlrange", 2, {});
      const std::string limited = word(e, "ctrllimited", "auto", {"true", "false", "auto"});
      if (r.empty() || limited == "false" || !(r[0] == -r[1]) || !(r[1] > 0)) {
        refuse(e, "<motor ctrlrange=...>",
               "a symmetric control range -c c, c > 0 (stride bounds |u| <= u_max)");
      }
      out_.chain.joints[j].actuated = true;
      u_max[j] = std::fabs(gear) * r[1];
    }
    for (std::size_t j = 0; j < u_max.size(); ++j) {
      if (out_.chain.joints[j].actuated) out_.u_max.push_back(u_max[j]);
    }
  }

  void finish_masses() {
    for (std::size_t i = 0; i < masses_.size(); ++i) {
      const MassSum& s = masses_[i];
      problem::Link& l = out_.chain.links[i];
      l.mass = s.m;
      if (s.m > 0) {
        l.com_x = s.mx / s.m;
        l.com_y = s.my / s.m;
        l.inertia = std::max(0.0, s.i0 - s.m * (l.com_x * l.com_x + l.com_y * l.com_y));
      }
    }
  }

  std::string file_;
  std::map<std::string, std::map<std::string, std::string>> defaults_;
  bool degrees_ = true;  // MuJoCo's default
  std::string inertia_from_geom_ = "auto";
  MjcfModel out_;
  std::vector<MassSum> masses_;  // per link

  int bodies_ = 0, geoms_ = 0;
};

}  // namespace

MjcfModel parse_mjcf(const std::string& text, const std::string& name) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw ConfigError("problem.model.mjcf",
                      name + ":" + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorStr(),
                      "well-formed XML");
  }
  return Reader(name).read(doc.RootElement());
}

MjcfModel read_mjcf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("problem.model.mjcf", path, "a readable MJCF file");
  std::stringstream s;
  s << in.rdbuf();
  return parse_mjcf(s.str(), path);
}

}  // namespace stride::config
