#include "stride/ad/tape.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "interpreter.hpp"
#include "op_eval.hpp"

namespace stride::ad {
namespace {

void check_size(const char* what, std::size_t got, std::size_t want) {
  if (got != want) {
    throw std::invalid_argument("stride::ad::Tape::evaluate: " + std::string(what) + " has size " +
                                std::to_string(got) + ", the tape expects " + std::to_string(want));
  }
}

}  // namespace

std::string EvalStatus::message() const {
  if (ok) return "all outputs finite";
  std::ostringstream os;
  os << "non-finite output " << output;
  if (stage >= 0) os << " in stage " << stage;
  if (node >= 0) {
    os << ": first produced by node " << node << " (" << op_name(op) << ")";
  }
  if (!context.empty()) os << " [" << context << "]";
  return os.str();
}

Tape::Tape(std::vector<Node> nodes, std::vector<double> constants, std::size_t num_inputs,
           std::size_t num_params, std::vector<std::uint32_t> outputs)
    : nodes_(std::move(nodes)),
      constants_(std::move(constants)),
      num_inputs_(num_inputs),
      num_params_(num_params),
      outputs_(std::move(outputs)) {
  // Validate the layout the rest of ad/ relies on.
  std::size_t k = 0;
  for (; k < num_inputs_; ++k) {
    if (k >= nodes_.size() || nodes_[k].op != Op::kInput || nodes_[k].a != k) {
      throw std::invalid_argument("stride::ad::Tape: node " + std::to_string(k) +
                                  " must be input " + std::to_string(k));
    }
  }
  for (; k < num_inputs_ + num_params_; ++k) {
    if (k >= nodes_.size() || nodes_[k].op != Op::kParam || nodes_[k].a != k - num_inputs_) {
      throw std::invalid_argument("stride::ad::Tape: node " + std::to_string(k) +
                                  " must be parameter " + std::to_string(k - num_inputs_));
    }
  }
  while (k < nodes_.size() && nodes_[k].op == Op::kConst) {
    if (nodes_[k].a >= constants_.size()) {
      throw std::invalid_argument("stride::ad::Tape: constant node " + std::to_string(k) +
                                  " refers to a missing value");
    }
    ++k;
  }
  first_operation_ = k;
  for (; k < nodes_.size(); ++k) {
    const Node& nd = nodes_[k];
    const int ar = arity(nd.op);
    if (ar == 0 || (ar >= 1 && nd.a >= k) || (ar >= 2 && nd.b >= k) || (ar >= 3 && nd.c >= k)) {
      throw std::invalid_argument("stride::ad::Tape: node " + std::to_string(k) + " (" +
                                  std::string(op_name(nd.op)) +
                                  ") is misplaced or reads a later node");
    }
  }
  for (auto o : outputs_) {
    if (o >= nodes_.size()) throw std::invalid_argument("stride::ad::Tape: output out of range");
  }
  compile();
}

void Tape::compile() {
  const std::size_t n = nodes_.size();
  const auto fixed = static_cast<std::uint32_t>(first_operation_);
  constexpr std::uint32_t kNever = 0xFFFFFFFFu;
  constexpr std::uint32_t kForever = 0xFFFFFFFEu;
  std::vector<std::uint32_t> last_use(n, kNever);
  for (std::size_t k = first_operation_; k < n; ++k) {
    const Node& nd = nodes_[k];
    const int ar = arity(nd.op);
    const auto kk = static_cast<std::uint32_t>(k);
    last_use[nd.a] = kk;
    if (ar >= 2) last_use[nd.b] = kk;
    if (ar >= 3) last_use[nd.c] = kk;
  }
  for (auto o : outputs_) last_use[o] = kForever;

  program_ = Program{};
  program_.num_fixed = fixed;
  program_.fixed_init.assign(fixed, 0.0);
  for (std::size_t k = num_inputs_ + num_params_; k < first_operation_; ++k) {
    program_.fixed_init[k] = constants_[nodes_[k].a];
  }
  std::vector<std::uint32_t> slot(n, 0);
  for (std::uint32_t k = 0; k < fixed; ++k) slot[k] = k;
  std::vector<std::uint32_t> free_slots;
  std::uint32_t next = fixed;
  auto allocate = [&] {
    if (free_slots.empty()) return next++;
    const std::uint32_t s = free_slots.back();
    free_slots.pop_back();
    return s;
  };
  // sin(u) and cos(u) of one argument: computed together by one sincos instruction at the
  // first of the two; the second is then already in its slot.
  std::vector<std::uint32_t> partner(n, kNever);
  {
    std::unordered_map<std::uint32_t, std::uint32_t> sin_of, cos_of;
    for (std::size_t k = first_operation_; k < n; ++k) {
      if (nodes_[k].op == Op::kSin) sin_of.try_emplace(nodes_[k].a, static_cast<std::uint32_t>(k));
      if (nodes_[k].op == Op::kCos) cos_of.try_emplace(nodes_[k].a, static_cast<std::uint32_t>(k));
    }
    for (const auto& [arg, s] : sin_of) {
      const auto it = cos_of.find(arg);
      if (it == cos_of.end()) continue;
      partner[s] = it->second;
      partner[it->second] = s;
    }
  }
  std::vector<char> computed(n, 0);
  program_.code.reserve(n - first_operation_);
  for (std::size_t k = first_operation_; k < n; ++k) {
    const Node& nd = nodes_[k];
    const int ar = arity(nd.op);
    if (!computed[k]) {
      const std::uint32_t dst = allocate();
      slot[k] = dst;
      const std::uint32_t p = partner[k];
      if (p != kNever) {
        slot[p] = allocate();
        computed[p] = 1;
        const bool is_sin = nd.op == Op::kSin;
        program_.code.push_back(
            {Op::kSinCos, is_sin ? dst : slot[p], slot[nd.a], is_sin ? slot[p] : dst, 0});
      } else {
        program_.code.push_back(
            {nd.op, dst, slot[nd.a], ar >= 2 ? slot[nd.b] : 0, ar >= 3 ? slot[nd.c] : 0});
      }
    }
    // Release the arguments whose last reader this is (each distinct argument once).
    const auto kk = static_cast<std::uint32_t>(k);
    const std::uint32_t args[3] = {nd.a, ar >= 2 ? nd.b : nd.a, ar >= 3 ? nd.c : nd.a};
    for (int i = 0; i < ar; ++i) {
      const std::uint32_t arg = args[i];
      bool seen = false;
      for (int j = 0; j < i; ++j) seen = seen || args[j] == arg;
      if (!seen && arg >= fixed && last_use[arg] == kk) free_slots.push_back(slot[arg]);
    }
    if (last_use[k] == kNever) free_slots.push_back(slot[k]);  // dead result (hand-built tapes)
  }
  program_.num_slots = next;
  program_.output_slots.reserve(outputs_.size());
  for (auto o : outputs_) program_.output_slots.push_back(slot[o]);
}

std::size_t Tape::size_bytes() const {
  return sizeof(*this) + nodes_.capacity() * sizeof(Node) + constants_.capacity() * sizeof(double) +
         outputs_.capacity() * sizeof(std::uint32_t) +
         program_.code.capacity() * sizeof(Instruction) +
         program_.fixed_init.capacity() * sizeof(double) +
         program_.output_slots.capacity() * sizeof(std::uint32_t);
}

Workspace Tape::make_workspace() const {
  Workspace ws;
  ws.slots_.assign(program_.num_slots, 0.0);
  std::copy(program_.fixed_init.begin(), program_.fixed_init.end(), ws.slots_.begin());
  return ws;
}

EvalStatus Tape::evaluate(std::span<const double> x, std::span<const double> p, std::span<double> y,
                          Workspace& workspace) const {
  check_size("x", x.size(), num_inputs_);
  check_size("p", p.size(), num_params_);
  check_size("y", y.size(), outputs_.size());
  if (workspace.slots_.size() != program_.num_slots) workspace = make_workspace();
  double* w = workspace.slots_.data();
  std::copy(x.begin(), x.end(), w);
  std::copy(p.begin(), p.end(), w + num_inputs_);
  detail::run_program<1>(program_, w);
  bool finite = true;
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] = w[program_.output_slots[i]];
    finite = finite && std::isfinite(y[i]);
  }
  if (finite) return {};
  return diagnose(x, p);
}

EvalStatus Tape::evaluate(std::span<const double> x, std::span<const double> p,
                          std::span<double> y) const {
  Workspace ws = make_workspace();
  return evaluate(x, p, y, ws);
}

std::vector<double> Tape::node_values(std::span<const double> x, std::span<const double> p) const {
  check_size("x", x.size(), num_inputs_);
  check_size("p", p.size(), num_params_);
  std::vector<double> v(nodes_.size());
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const Node& nd = nodes_[k];
    switch (nd.op) {
      case Op::kInput:
        v[k] = x[nd.a];
        break;
      case Op::kParam:
        v[k] = p[nd.a];
        break;
      case Op::kConst:
        v[k] = constants_[nd.a];
        break;
      default: {
        const int ar = arity(nd.op);
        v[k] = detail::apply_op(nd.op, v[nd.a], ar >= 2 ? v[nd.b] : 0.0, ar >= 3 ? v[nd.c] : 0.0);
      }
    }
  }
  return v;
}

EvalStatus Tape::diagnose(std::span<const double> x, std::span<const double> p) const {
  const std::vector<double> v = node_values(x, p);
  EvalStatus status;
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    if (!std::isfinite(v[outputs_[i]])) {
      status.ok = false;
      status.output = static_cast<std::int64_t>(i);
      break;
    }
  }
  if (status.ok) return status;
  // The earliest non-finite node among the ancestors of the bad output.
  std::vector<char> ancestor(nodes_.size(), 0);
  ancestor[outputs_[status.output]] = 1;
  for (std::size_t k = nodes_.size(); k-- > 0;) {
    if (!ancestor[k]) continue;
    const Node& nd = nodes_[k];
    const int ar = arity(nd.op);
    if (ar >= 1) ancestor[nd.a] = 1;
    if (ar >= 2) ancestor[nd.b] = 1;
    if (ar >= 3) ancestor[nd.c] = 1;
  }
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    if (ancestor[k] && !std::isfinite(v[k])) {
      status.node = static_cast<std::int64_t>(k);
      status.op = nodes_[k].op;
      break;
    }
  }
  return status;
}

std::string Tape::to_string() const {
  std::ostringstream os;
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const Node& nd = nodes_[k];
    os << "v" << k << " = " << op_name(nd.op);
    switch (arity(nd.op)) {
      case 0:
        if (nd.op == Op::kConst)
          os << " " << constants_[nd.a];
        else
          os << " " << nd.a;
        break;
      case 1:
        os << " v" << nd.a;
        break;
      case 2:
        os << " v" << nd.a << " v" << nd.b;
        break;
      default:
        os << " v" << nd.a << " v" << nd.b << " v" << nd.c;
        break;
    }
    os << "\n";
  }
  os << "outputs:";
  for (auto o : outputs_) os << " v" << o;
  os << "\n";
  return os.str();
}

}  // namespace stride::ad
