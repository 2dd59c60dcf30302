#include "stride/ad/recorder.hpp"

#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

#include "op_eval.hpp"

namespace stride::ad {
namespace {

thread_local Recorder* g_active = nullptr;

bool is_const(const Var& v, double value) { return v.is_constant() && v.constant_value() == value; }

Recorder& require_recorder(Op op) {
  Recorder* r = Recorder::active();
  if (r == nullptr) {
    throw std::logic_error("stride::ad::record_op(" + std::string(op_name(op)) +
                           "): operation on a non-constant Var outside any RecordingScope");
  }
  return *r;
}

Var emit_var(Op op, const Var& a, const Var& b = Var(), const Var& c = Var()) {
  Recorder& r = require_recorder(op);
  const int n = arity(op);
  const std::uint32_t na = r.node_of(a);
  const std::uint32_t nb = n >= 2 ? r.node_of(b) : 0;
  const std::uint32_t nc = n >= 3 ? r.node_of(c) : 0;
  return Var::from_node(r.emit(op, na, nb, nc));
}

}  // namespace

Recorder* Recorder::active() { return g_active; }

RecordingScope::RecordingScope(Recorder& recorder) : previous_(g_active) { g_active = &recorder; }
RecordingScope::~RecordingScope() { g_active = previous_; }

std::size_t Recorder::KeyHash::operator()(const Node& n) const {
  std::uint64_t h = static_cast<std::uint64_t>(n.op);
  h = h * 0x9E3779B97F4A7C15ull ^ n.a;
  h = h * 0x9E3779B97F4A7C15ull ^ n.b;
  h = h * 0x9E3779B97F4A7C15ull ^ n.c;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

std::vector<Var> Recorder::add_inputs(std::size_t n) {
  std::vector<Var> vars;
  vars.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({Op::kInput, static_cast<std::uint32_t>(num_inputs_++), 0, 0});
    input_nodes_.push_back(id);
    vars.push_back(Var::from_node(id));
  }
  return vars;
}

std::vector<Var> Recorder::add_params(std::size_t n) {
  std::vector<Var> vars;
  vars.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({Op::kParam, static_cast<std::uint32_t>(num_params_++), 0, 0});
    param_nodes_.push_back(id);
    vars.push_back(Var::from_node(id));
  }
  return vars;
}

std::uint32_t Recorder::constant_node(double value) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  auto [it, inserted] = constant_index_.try_emplace(bits, 0);
  if (inserted) {
    it->second = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({Op::kConst, static_cast<std::uint32_t>(constants_.size()), 0, 0});
    constants_.push_back(value);
  }
  return it->second;
}

std::uint32_t Recorder::emit(Op op, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (is_commutative(op) && b < a) std::swap(a, b);
  const Node key{op, a, b, c};
  auto [it, inserted] = cse_.try_emplace(key, 0);
  if (inserted) {
    it->second = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(key);
  }
  return it->second;
}

Var record_op(Op op, const Var& a) {
  if (a.is_constant()) return Var(detail::apply_op(op, a.constant_value(), 0.0, 0.0));
  Recorder& r = require_recorder(op);
  const Node& arg = r.node_at(a.node());
  if (op == Op::kNeg && arg.op == Op::kNeg) return Var::from_node(arg.a);  // -(-x) = x
  if ((op == Op::kSquare || op == Op::kAbs) && arg.op == Op::kNeg) {       // (-x)^2, |-x|
    return Var::from_node(r.emit(op, arg.a));
  }
  return emit_var(op, a);
}

Var record_op(Op op, const Var& a, const Var& b) {
  if (a.is_constant() && b.is_constant()) {
    return Var(detail::apply_op(op, a.constant_value(), b.constant_value(), 0.0));
  }
  switch (op) {
    case Op::kAdd:
      if (is_const(a, 0.0)) return b;
      if (is_const(b, 0.0)) return a;
      break;
    case Op::kSub:
      if (is_const(b, 0.0)) return a;
      if (is_const(a, 0.0)) return record_op(Op::kNeg, b);
      if (!a.is_constant() && a.node() == b.node()) return Var(0.0);
      break;
    case Op::kMul:
      if (is_const(a, 0.0) || is_const(b, 0.0)) return Var(0.0);
      if (is_const(a, 1.0)) return b;
      if (is_const(b, 1.0)) return a;
      if (is_const(a, -1.0)) return record_op(Op::kNeg, b);
      if (is_const(b, -1.0)) return record_op(Op::kNeg, a);
      if (!a.is_constant() && !b.is_constant() && a.node() == b.node()) {
        return record_op(Op::kSquare, a);
      }
      break;
    case Op::kAzMul:
      if (is_const(a, 0.0) || is_const(b, 0.0)) return Var(0.0);
      // A finite non-zero constant factor cannot meet a zero: an ordinary product.
      if (a.is_constant() && std::isfinite(a.constant_value())) return record_op(Op::kMul, a, b);
      if (b.is_constant() && std::isfinite(b.constant_value())) return record_op(Op::kMul, a, b);
      if (!a.is_constant() && !b.is_constant() && a.node() == b.node()) {
        return record_op(Op::kSquare, a);
      }
      break;
    case Op::kDiv:
      if (is_const(b, 1.0)) return a;
      if (is_const(b, -1.0)) return record_op(Op::kNeg, a);
      if (is_const(a, 0.0)) return Var(0.0);
      break;
    case Op::kPow:
      if (b.is_constant()) return record_op(Op::kPowConst, a, b);
      break;
    case Op::kPowConst:
      if (is_const(b, 1.0)) return a;
      if (is_const(b, 0.0)) return Var(1.0);
      if (is_const(b, 2.0)) return record_op(Op::kSquare, a);
      if (is_const(b, -1.0)) return record_op(Op::kDiv, Var(1.0), a);
      break;
    case Op::kMin:
    case Op::kMax:
      if (!a.is_constant() && !b.is_constant() && a.node() == b.node()) return a;
      break;
    default:
      break;
  }
  return emit_var(op, a, b);
}

Var record_op(Op op, const Var& a, const Var& b, const Var& c) {
  if (op == Op::kIfPositive || op == Op::kIfNonNegative) {
    if (a.is_constant()) {
      const bool take =
          op == Op::kIfPositive ? a.constant_value() > 0.0 : a.constant_value() >= 0.0;
      return take ? b : c;
    }
    if (b.is_constant() && c.is_constant() && b.constant_value() == c.constant_value()) return b;
    if (!b.is_constant() && !c.is_constant() && b.node() == c.node()) return b;
  }
  return emit_var(op, a, b, c);
}

Tape Recorder::finish(std::span<const Var> outputs) {
  std::vector<std::uint32_t> out_nodes;
  out_nodes.reserve(outputs.size());
  for (const Var& v : outputs) out_nodes.push_back(node_of(v));

  // Liveness: an operation survives only if some output depends on it.
  const std::size_t n = nodes_.size();
  std::vector<char> live(n, 0);
  for (auto o : out_nodes) live[o] = 1;
  for (std::size_t k = n; k-- > 0;) {
    if (!live[k]) continue;
    const Node& nd = nodes_[k];
    const int ar = arity(nd.op);
    if (ar >= 1) live[nd.a] = 1;
    if (ar >= 2) live[nd.b] = 1;
    if (ar >= 3) live[nd.c] = 1;
  }

  // New order: inputs, params (all, in creation order), live constants, live operations.
  std::vector<std::uint32_t> remap(n, Var::kNoNode);
  std::vector<Node> out;
  std::vector<double> consts;
  out.reserve(n);
  for (auto id : input_nodes_) {
    remap[id] = static_cast<std::uint32_t>(out.size());
    out.push_back(nodes_[id]);
  }
  for (auto id : param_nodes_) {
    remap[id] = static_cast<std::uint32_t>(out.size());
    out.push_back(nodes_[id]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (live[k] && nodes_[k].op == Op::kConst) {
      remap[k] = static_cast<std::uint32_t>(out.size());
      out.push_back({Op::kConst, static_cast<std::uint32_t>(consts.size()), 0, 0});
      consts.push_back(constants_[nodes_[k].a]);
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Node& nd = nodes_[k];
    if (!live[k] || arity(nd.op) == 0) continue;
    Node m = nd;
    const int ar = arity(nd.op);
    m.a = remap[nd.a];
    m.b = ar >= 2 ? remap[nd.b] : 0;
    m.c = ar >= 3 ? remap[nd.c] : 0;
    remap[k] = static_cast<std::uint32_t>(out.size());
    out.push_back(m);
  }
  for (auto& o : out_nodes) o = remap[o];

  Tape tape(std::move(out), std::move(consts), num_inputs_, num_params_, std::move(out_nodes));
  nodes_.clear();
  constants_.clear();
  num_inputs_ = num_params_ = 0;
  input_nodes_.clear();
  param_nodes_.clear();
  cse_.clear();
  constant_index_.clear();
  return tape;
}

}  // namespace stride::ad
