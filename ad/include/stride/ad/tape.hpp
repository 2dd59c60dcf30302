#pragma once
// `Tape`: a recorded function y = f(x; p), immutable, replayable at any (x, p).
//
// Layout. Nodes are in SSA order: nodes [0, n_x) are the differentiated inputs x, [n_x, n_x+n_p)
// the parameters p (inputs that are never differentiated, so one tape serves every parameter
// value), then the constants, then the operations, each reading only earlier nodes. Dead
// operations were dropped and constants folded by the recorder. Outputs are node indices.
//
// Besides the SSA graph, which the sparsity analysis and the derivative generators read, a tape
// holds a compiled `Program`: the same operations with their results assigned to reusable slots
// (a register allocation by last use), so a replay touches a working set of a few hundred doubles
// instead of one per node. Replays need a `Workspace`, created once and reused: evaluation then
// allocates nothing.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "stride/ad/op.hpp"

namespace stride::ad {

struct Node {
  Op op = Op::kConst;
  std::uint32_t a = 0, b = 0, c = 0;  // argument node indices (for kConst: index of the value)
};

/// One compiled instruction: slot[dst] = op(slot[a], slot[b], slot[c]).
struct Instruction {
  Op op;
  std::uint32_t dst, a, b, c;
};

struct Program {
  std::vector<Instruction> code;
  std::uint32_t num_slots = 0;     // fixed slots (inputs, params, constants) + reusable slots
  std::uint32_t num_fixed = 0;     // slots [0, num_fixed) hold inputs, params and constants
  std::vector<double> fixed_init;  // initial contents of the fixed slots (constants; 0 elsewhere)
  std::vector<std::uint32_t> output_slots;
};

/// Outcome of an evaluation. Non-finite outputs are reported, never hidden: `node` is the first
/// operation (in tape order) that produced a non-finite value on which a bad output depends.
struct EvalStatus {
  bool ok = true;
  std::int64_t output = -1;  // first non-finite output
  std::int64_t node = -1;    // first non-finite operation feeding it
  Op op = Op::kConst;        // that operation's code
  std::int64_t stage = -1;   // batch evaluation: the stage in which it happened
  std::string context;       // filled in by higher layers, e.g. the name of the constraint
  std::string message() const;
};

class Workspace {
 public:
  Workspace() = default;
  std::span<double> slots() { return slots_; }

 private:
  friend class Tape;
  std::vector<double> slots_;
};

class Tape {
 public:
  Tape() = default;
  Tape(std::vector<Node> nodes, std::vector<double> constants, std::size_t num_inputs,
       std::size_t num_params, std::vector<std::uint32_t> outputs);

  std::size_t num_inputs() const { return num_inputs_; }
  std::size_t num_params() const { return num_params_; }
  std::size_t num_outputs() const { return outputs_.size(); }
  std::size_t num_nodes() const { return nodes_.size(); }
  /// Index of the first operation node (after inputs, parameters and constants).
  std::size_t first_operation() const { return first_operation_; }
  std::size_t num_operations() const { return nodes_.size() - first_operation_; }
  /// Memory held by the tape (graph + compiled program), in bytes.
  std::size_t size_bytes() const;

  std::span<const Node> nodes() const { return nodes_; }
  std::span<const std::uint32_t> outputs() const { return outputs_; }
  /// Value of a constant node.
  double constant(std::uint32_t node) const { return constants_[nodes_[node].a]; }
  const Program& program() const { return program_; }

  Workspace make_workspace() const;
  /// y = f(x; p). Sizes must match num_inputs(), num_params(), num_outputs() (throws otherwise).
  EvalStatus evaluate(std::span<const double> x, std::span<const double> p, std::span<double> y,
                      Workspace& workspace) const;
  /// Convenience overload that allocates its own workspace.
  EvalStatus evaluate(std::span<const double> x, std::span<const double> p,
                      std::span<double> y) const;

  /// Values of every node (SSA, one double per node): slow, for diagnostics and tests.
  std::vector<double> node_values(std::span<const double> x, std::span<const double> p) const;
  /// Locates the first non-finite operation behind the first non-finite output.
  EvalStatus diagnose(std::span<const double> x, std::span<const double> p) const;

  /// A readable listing, one node per line.
  std::string to_string() const;

 private:
  void compile();

  std::vector<Node> nodes_;
  std::vector<double> constants_;
  std::size_t num_inputs_ = 0, num_params_ = 0, first_operation_ = 0;
  std::vector<std::uint32_t> outputs_;
  Program program_;
};

}  // namespace stride::ad
