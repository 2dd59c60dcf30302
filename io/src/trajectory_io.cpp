#include "stride/io/trajectory_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

#include "stride/problem/names.hpp"

namespace stride::io {
namespace {

using problem::ConfigError;
using problem::control_name;
using problem::rate_name;

/// Whether the model names a parent anywhere (a tree); a chain is drawn as it always was.
bool is_tree(const problem::PlanarChain& chain) {
  return std::any_of(chain.joints.begin(), chain.joints.end(),
                     [](const problem::Joint& j) { return !j.parent.empty(); });
}

/// The links whose tips the figure has (see stick_figure): a chain's last, a tree's every link
/// of some length.
std::vector<std::size_t> tip_links(const problem::PlanarChain& chain) {
  if (!is_tree(chain)) return {chain.dof() - 1};
  std::vector<std::size_t> links;
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    if (chain.links[i].length > 0) links.push_back(i);
  }
  return links;
}

/// Stick-figure points of one configuration: link origins, tips (tip_links), contacts.
std::vector<problem::Vec2<double>> skeleton(const problem::PlanarChain& chain,
                                            std::span<const double> q) {
  const auto pose = problem::chain_pose<double>(chain, q);
  std::vector<problem::Vec2<double>> pts;
  for (std::size_t i = 0; i < chain.dof(); ++i) pts.push_back(pose.origin[i]);
  for (const std::size_t i : tip_links(chain)) {
    pts.push_back(problem::point_position(pose, i, chain.links[i].length, 0.0));
  }
  for (const auto& c : chain.contacts)
    pts.push_back(problem::point_position(pose, c.link, c.x, c.y));
  return pts;
}

/// One line without its end: LF or CRLF.
bool read_line(std::istream& in, std::string& line) {
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) return cells;
    begin = comma + 1;
  }
}

/// `text` with what a terminal would not show written as escapes (\t, \r, \xNN).
std::string escaped(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> trajectory_columns(const problem::PlanarChain& chain) {
  std::vector<std::string> cols{"t"};
  for (const auto& j : chain.joints) cols.push_back(j.coordinate);
  for (const auto& j : chain.joints) cols.push_back(rate_name(j.coordinate));
  for (auto a : chain.actuated_joints()) cols.push_back(control_name(chain.joints[a].coordinate));
  for (std::size_t c = 0; c < chain.contacts.size(); ++c) {
    cols.push_back("ft" + problem::contact_suffix(chain, c));
    cols.push_back("fn" + problem::contact_suffix(chain, c));
  }
  return cols;
}

std::vector<double> trajectory_table(const problem::CollocationNlp& nlp,
                                     std::span<const double> x) {
  const auto& L = nlp.layout();
  if (x.size() != L.num_variables()) {
    throw std::invalid_argument("trajectory_table: " + std::to_string(x.size()) +
                                " values for an NLP of " + std::to_string(L.num_variables()));
  }
  const double h = nlp.config().step();
  const std::size_t w = L.actuated() + 2 * L.contacts();
  std::vector<double> table;
  table.reserve((L.intervals() + 1) * (1 + 2 * L.dof() + w));
  for (std::size_t k = 0; k <= L.intervals(); ++k) {
    table.push_back(static_cast<double>(k) * h);
    for (std::size_t i = 0; i < 2 * L.dof(); ++i) table.push_back(x[L.q(k, i)]);
    const std::size_t kc = std::min(k, L.intervals() - 1);
    for (std::size_t j = 0; j < w; ++j) table.push_back(x[L.u(kc, j)]);
  }
  return table;
}

void write_trajectory(const std::string& path, const problem::CollocationNlp& nlp,
                      std::span<const double> x) {
  const auto cols = trajectory_columns(nlp.config().model);
  const std::vector<double> table = trajectory_table(nlp, x);
  std::ofstream out(path);
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << "\n" << std::setprecision(17);
  for (std::size_t at = 0; at < table.size(); at += cols.size()) {
    for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << table[at + i];
    out << "\n";
  }
}

strategies::StartPoint read_trajectory(const std::string& path, const problem::PlanarChain& model,
                                       double horizon) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError("warm_start", path + " (a directory)", "a readable trajectory.csv");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("warm_start", path, "a readable trajectory.csv");
  return parse_trajectory(in, path, model, horizon);
}

namespace {

std::string shown(double v, int digits) {
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

/// The rows are taken as the grid points k = 0..N of a uniform grid over [0, T] (as stride
/// writes them): a t column that says otherwise would put each row at the wrong time, so it is
/// refused, naming the row (interpolating an uneven file is the tool's job that wrote it).
void check_time_column(const std::vector<std::vector<double>>& rows, const std::string& name,
                       double horizon) {
  const std::size_t N = rows.size() - 1;
  const double span = rows.back()[0];
  const auto where = [&](std::size_t k) { return name + ":" + std::to_string(k + 2); };
  if (!(span > 0)) {
    throw ConfigError("warm_start", where(N) + " t = " + shown(span, 6),
                      "a t column increasing from 0 (the grid points 0..N of [0, T])");
  }
  const double h = span / static_cast<double>(N);
  // Loose enough for times printed with 6 significant digits (other tools' default).
  const double tolerance = std::max(1e-3 * h, 1e-6 * span);
  for (std::size_t k = 0; k <= N; ++k) {
    const double t = rows[k][0];
    if (!(std::fabs(t - static_cast<double>(k) * h) <= tolerance)) {
      throw ConfigError("warm_start", where(k) + " t = " + shown(t, 9),
                        "evenly spaced times from 0, " + shown(static_cast<double>(k) * h, 9) +
                            " in this row (rows are the grid points of [0, T], step T/N)");
    }
  }
  if (horizon > 0 && std::fabs(span - horizon) > 1e-6 * horizon) {
    throw ConfigError("warm_start", name + " spans t = 0 to " + shown(span, 9),
                      "a trajectory over the problem's horizon, 0 to T = " + shown(horizon, 9));
  }
}

}  // namespace

strategies::StartPoint parse_trajectory(std::istream& in, const std::string& name,
                                        const problem::PlanarChain& model, double horizon) {
  const auto cols = trajectory_columns(model);
  std::string line;
  read_line(in, line);
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte order mark
  const std::vector<std::string> header = split(line);
  if (header != cols) {
    std::size_t i = 0;
    while (i < header.size() && i < cols.size() && header[i] == cols[i]) ++i;
    std::string expected;
    for (std::size_t k = 0; k < cols.size(); ++k) expected += (k ? "," : "") + cols[k];
    const std::string got = i < header.size() ? "'" + escaped(header[i]) + "'" : "missing";
    const std::string want = i < cols.size() ? "'" + cols[i] + "'" : "no column";
    throw ConfigError(
        "warm_start", name + ":1 header column " + std::to_string(i + 1) + " is " + got,
        want + " there: a trajectory of this model has the header '" + expected + "'");
  }
  std::vector<std::vector<double>> rows;
  for (std::size_t lineno = 2; read_line(in, line); ++lineno) {
    if (line.empty()) continue;
    if (rows.size() == kMaxTrajectoryRows) {
      throw ConfigError(
          "warm_start", name + " (more than " + std::to_string(kMaxTrajectoryRows) + " rows)",
          "a trajectory of at most " + std::to_string(kMaxTrajectoryRows - 1) + " intervals");
    }
    std::vector<double> row;
    for (const std::string& cell : split(line)) {
      // strtod, not stod: stod refuses a subnormal (ERANGE), which stride itself may write.
      char* end = nullptr;
      const double v = cell.empty() ? 0.0 : std::strtod(cell.c_str(), &end);
      if (cell.empty() || end != cell.c_str() + cell.size() ||
          std::isspace(static_cast<unsigned char>(cell[0]))) {
        throw ConfigError("warm_start",
                          name + ":" + std::to_string(lineno) + " '" + escaped(cell) + "'",
                          "numbers only");
      }
      row.push_back(v);
      if (!std::isfinite(row.back())) {
        throw ConfigError("warm_start", name + ":" + std::to_string(lineno) + " '" + cell + "'",
                          "finite numbers");
      }
    }
    if (row.size() != cols.size()) {
      throw ConfigError(
          "warm_start",
          name + ":" + std::to_string(lineno) + " has " + std::to_string(row.size()) + " values",
          std::to_string(cols.size()) + " values per row");
    }
    rows.push_back(std::move(row));
  }
  if (rows.size() < 3) {
    throw ConfigError("warm_start", name + " with " + std::to_string(rows.size()) + " rows",
                      "at least 3 rows (N >= 2 intervals)");
  }
  check_time_column(rows, name, horizon);
  const problem::Layout from(model.dof(), model.num_actuated(), model.contacts.size(),
                             rows.size() - 1);
  std::vector<double> xf(from.num_variables());
  const std::size_t w = from.actuated() + 2 * from.contacts();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t i = 0; i < 2 * from.dof(); ++i) xf[from.q(k, i)] = rows[k][1 + i];
    if (k + 1 < rows.size()) {
      for (std::size_t j = 0; j < w; ++j) xf[from.u(k, j)] = rows[k][1 + 2 * from.dof() + j];
    }
  }
  return {from, std::move(xf)};
}

StickFigure stick_figure(const problem::PlanarChain& chain) {
  const std::size_t n = chain.dof();
  const std::vector<std::size_t> tips = tip_links(chain);
  StickFigure f;
  f.body_points = n + tips.size();
  if (!is_tree(chain)) {  // the polyline through the origins to the last tip
    for (std::size_t i = 0; i < n; ++i) f.segments.push_back({i, i + 1});
    return f;
  }
  // A tree: each link from its parent's origin (a massless parent, a floating base's slide, is
  // a point, not a bone), along its length to its tip, and a link of no length to its contacts
  // (an MJCF foot, its geoms' ends).
  const std::vector<int> parent = chain.parent_links();
  const auto bone = [&](std::size_t i) {
    return chain.links[i].mass > 0 || chain.links[i].length > 0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const int p = parent[i];
    if (p != problem::PlanarChain::kBase && bone(static_cast<std::size_t>(p)) && bone(i)) {
      f.segments.push_back({static_cast<std::size_t>(p), i});
    }
  }
  for (std::size_t t = 0; t < tips.size(); ++t) f.segments.push_back({tips[t], n + t});
  for (std::size_t c = 0; c < chain.contacts.size(); ++c) {
    const std::size_t link = chain.contacts[c].link;
    if (chain.links[link].length == 0) f.segments.push_back({link, f.body_points + c});
  }
  return f;
}

void write_skeleton(const std::string& path, const problem::CollocationNlp& nlp,
                    std::span<const double> x) {
  const auto& L = nlp.layout();
  const auto& chain = nlp.config().model;
  std::ofstream out(path);
  out << std::setprecision(10) << "t";
  std::vector<double> q(L.dof());
  const std::size_t npts = skeleton(chain, nlp.initial_point().subspan(0, L.dof())).size();
  for (std::size_t p = 0; p < npts; ++p) out << ",x" << p << ",y" << p;
  out << "\n";
  for (std::size_t k = 0; k <= L.intervals(); ++k) {
    for (std::size_t i = 0; i < L.dof(); ++i) q[i] = x[L.q(k, i)];
    out << static_cast<double>(k) * nlp.config().step();
    for (const auto& p : skeleton(chain, q)) out << "," << p.x << "," << p.y;
    out << "\n";
  }
}

void write_animation(const std::string& path, const problem::CollocationNlp& nlp,
                     std::span<const double> x) {
  const auto& L = nlp.layout();
  std::vector<std::vector<double>> poses(L.intervals() + 1, std::vector<double>(L.dof()));
  for (std::size_t k = 0; k <= L.intervals(); ++k) {
    for (std::size_t i = 0; i < L.dof(); ++i) poses[k][i] = x[L.q(k, i)];
  }
  write_animation(path, nlp.config().model, nlp.config().slope, nlp.config().step(), poses,
                  "optimal gait");
}

void write_animation(const std::string& path, const problem::PlanarChain& chain, double slope,
                     double dt, const std::vector<std::vector<double>>& poses,
                     const std::string& title) {
  std::ostringstream frames;
  frames << std::setprecision(6) << "[";
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const std::vector<double>& q = poses[k];
    frames << (k ? "," : "") << "[";
    const auto pts = skeleton(chain, q);
    for (std::size_t p = 0; p < pts.size(); ++p)
      frames << (p ? "," : "") << pts[p].x << "," << pts[p].y;
    frames << "]";
  }
  frames << "]";
  const StickFigure figure = stick_figure(chain);
  std::ostringstream segments;
  segments << "[";
  for (std::size_t e = 0; e < figure.segments.size(); ++e) {
    segments << (e ? "," : "") << figure.segments[e][0] << "," << figure.segments[e][1];
  }
  segments << "]";
  std::ofstream out(path);
  out << R"(<!doctype html><html><head><meta charset="utf-8"><title>stride: gait</title>
<style>body{font-family:sans-serif;margin:1em}canvas{border:1px solid #ccc}</style></head><body>
<h3>stride: )"
      << title << R"( (animation)</h3><canvas id="c" width="900" height="380"></canvas>
<div><button id="p">pause</button> <span id="t"></span></div><script>
const F=)"
      << frames.str() << ";\nconst SLOPE=" << slope << ", DT=" << dt << ", SEG=" << segments.str()
      << ", BODY=" << figure.body_points << ";\n"
      << R"(const cv=document.getElementById('c'),g=cv.getContext('2d');
let xs=[],ys=[];F.forEach(f=>{for(let i=0;i<f.length;i+=2){xs.push(f[i]);ys.push(f[i+1]);}});
const rot=(x,y)=>[x*Math.cos(SLOPE)-y*Math.sin(SLOPE),x*Math.sin(SLOPE)+y*Math.cos(SLOPE)];
let X=[],Y=[];xs.forEach((x,i)=>{const r=rot(x,ys[i]);X.push(r[0]);Y.push(r[1]);});
const x0=Math.min(...X)-0.3,x1=Math.max(...X)+0.3,y0=Math.min(...Y,0)-0.2,y1=Math.max(...Y)+0.2;
const s=Math.min(cv.width/(x1-x0),cv.height/(y1-y0));
const P=(x,y)=>{const r=rot(x,y);return[(r[0]-x0)*s,cv.height-(r[1]-y0)*s];};
let k=0,run=true;document.getElementById('p').onclick=()=>{run=!run;};
function draw(){g.clearRect(0,0,cv.width,cv.height);g.strokeStyle='#8a6';g.lineWidth=3;g.beginPath();
let a=P(x0/Math.cos(SLOPE)-1,0),b=P(x1/Math.cos(SLOPE)+1,0);g.moveTo(...a);g.lineTo(...b);g.stroke();
const f=F[k];g.strokeStyle='#234';g.lineWidth=4;g.beginPath();
for(let e=0;e<SEG.length;e+=2){g.moveTo(...P(f[2*SEG[e]],f[2*SEG[e]+1]));
g.lineTo(...P(f[2*SEG[e+1]],f[2*SEG[e+1]+1]));}g.stroke();
g.fillStyle='#c33';for(let i=BODY;i<f.length/2;i++){const p=P(f[2*i],f[2*i+1]);g.beginPath();
g.arc(p[0],p[1],5,0,7);g.fill();}document.getElementById('t').textContent='t = '+(k*DT).toFixed(2)+' s';
if(run)k=(k+1)%F.length;}setInterval(draw,DT*1000);</script></body></html>
)";
}

}  // namespace stride::io
