#pragma once
// `Recorder`: builds a `Tape` from model code run with `Var`.
//
//   ad::Recorder rec;
//   ad::RecordingScope scope(rec);          // rec is now the recorder of this thread
//   auto x = rec.add_inputs(3);             // differentiated inputs
//   auto p = rec.add_params(1);             // parameters: tape inputs, not differentiated
//   std::vector<ad::Var> y = my_model(x, p);  // any template on the scalar
//   ad::Tape tape = rec.finish(y);
//
// While recording, operations on constants are folded, algebraic identities applied (x + 0,
// x * 1, x * 0, -(-x), ...) and repeated subexpressions shared; `finish` drops every operation
// no output depends on. Each thread has its own active recorder, so tapes may be recorded in
// parallel; scopes nest (the derivative generators record inside a scope of their own).

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "stride/ad/tape.hpp"
#include "stride/ad/var.hpp"

namespace stride::ad {

class Recorder {
 public:
  Recorder() = default;
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  std::vector<Var> add_inputs(std::size_t n);
  std::vector<Var> add_params(std::size_t n);

  /// Appends a node (or returns an equal existing one). Arguments must be nodes of this recorder.
  std::uint32_t emit(Op op, std::uint32_t a = 0, std::uint32_t b = 0, std::uint32_t c = 0);
  /// The node holding a constant (shared per bit pattern).
  std::uint32_t constant_node(double value);
  std::uint32_t node_of(const Var& v) {
    return v.is_constant() ? constant_node(v.constant_value()) : v.node();
  }

  std::size_t num_nodes() const { return nodes_.size(); }
  const Node& node_at(std::uint32_t id) const { return nodes_[id]; }

  /// The tape with the given outputs; the recorder is left empty.
  Tape finish(std::span<const Var> outputs);

  /// The recorder of this thread (nullptr outside any RecordingScope).
  static Recorder* active();

 private:
  friend class RecordingScope;
  struct KeyHash {
    std::size_t operator()(const Node& n) const;
  };
  struct KeyEq {
    bool operator()(const Node& x, const Node& y) const {
      return x.op == y.op && x.a == y.a && x.b == y.b && x.c == y.c;
    }
  };

  std::vector<Node> nodes_;
  std::vector<double> constants_;
  std::size_t num_inputs_ = 0, num_params_ = 0;
  std::vector<std::uint32_t> input_nodes_, param_nodes_;
  std::unordered_map<Node, std::uint32_t, KeyHash, KeyEq> cse_;
  std::unordered_map<std::uint64_t, std::uint32_t> constant_index_;
};

/// Makes a recorder the active one of this thread for the scope's lifetime.
class RecordingScope {
 public:
  explicit RecordingScope(Recorder& recorder);
  ~RecordingScope();
  RecordingScope(const RecordingScope&) = delete;
  RecordingScope& operator=(const RecordingScope&) = delete;

 private:
  Recorder* previous_;
};

/// Records f(x, p) -> std::vector<Var> with n_x inputs and n_p parameters into a tape.
template <class F>
Tape record(std::size_t num_inputs, std::size_t num_params, F&& f) {
  Recorder rec;
  RecordingScope scope(rec);
  const std::vector<Var> x = rec.add_inputs(num_inputs);
  const std::vector<Var> p = rec.add_params(num_params);
  const std::vector<Var> y = f(x, p);
  return rec.finish(y);
}

}  // namespace stride::ad
