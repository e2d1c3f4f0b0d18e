// Node types are descriptors: a name, a version, docs, typed ports, typed params and a
// compute function. The engine validates graphs against them, renders the node reference
// from them, and calls `compute` through one checked entry point (Graph's evaluator), so a
// compute function never re-checks its inputs' presence or types.
//
// Hash contract: a node's cache key is xxhash(type name, version, canonical params, the bytes
// of the files its Path params name, content hashes of its inputs). `compute` may read
// nothing else: no clock, no unseeded randomness, no environment, and files only through
// Path params (ComputeContext::path), whose bytes the engine hashes when the graph is loaded,
// reloaded or the param is set. Bump `version` whenever the compute changes its results:
// keys do not survive a change of version.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vaultgraph/engine/value.hpp"

namespace vaultgraph {

struct PortSpec {
  std::string name;
  std::string type;  ///< a value type name, or "Any" (inputs only)
  bool required = true;
  std::string doc;
};

enum class ParamKind {
  Number,      ///< a finite double, optionally within [min, max]
  Integer,     ///< an integer, optionally within [min, max]
  Bool,        ///< true / false
  String,      ///< any string
  Enum,        ///< one of `choices`
  NumberList,  ///< an array of finite numbers
  Json,        ///< any JSON; `check` validates its structure
  Path,        ///< a file path, relative to the graph file's folder; the file must exist and
               ///< its bytes are part of the node's key (edits are seen on reload / set)
};

std::string_view paramKindName(ParamKind kind);

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::Number;
  /// Default value; null means "no default": the param is absent unless given (or, when
  /// `required`, must be given).
  nlohmann::json defaultValue;
  std::optional<double> min;  ///< inclusive bounds for Number / Integer
  std::optional<double> max;
  std::vector<std::string> choices;  ///< for Enum
  std::string doc;
  bool required = false;
  /// Extra validation: returns "" when fine, else a message. Called after the kind check.
  std::function<std::string(const nlohmann::json&)> check;
  /// For a param that only some modes of its node read (PointSet's `points` only with
  /// `layout` 'explicit'): `modes` names them for messages ("layout 'explicit'"), `when`
  /// tells from the node's complete params whether it is read. Giving the param when it is
  /// not read is a validation error naming `modes`; unset: the param is always read.
  struct Use {
    std::string modes;
    std::function<bool(const nlohmann::json& params)> when;
  };
  std::optional<Use> usedOnlyWith;
  /// Why this param cannot be driven by a link (`"inputs": {"PARAM": "node.port"}`), shown
  /// in the node reference; empty: it can (docs/graph-format.md, "Params driven by links").
  std::string notLinkable;
};

/// "" when `spec` is read with the node's complete `params`, else the error message
/// ("is used only with layout 'explicit'; here it would be ignored").
std::string unusedParamMessage(const ParamSpec& spec, const nlohmann::json& params);

class ComputeContext;

/// A scalar that a node type publishes about one of its outputs, for sweeps and hosts
/// (`--metric NAME=node.port:METRIC`). Listed in the node reference.
struct MetricSpec {
  std::string name;
  std::string port;  ///< the output it is read from
  std::string doc;
  std::function<double(const Value&)> extract;
  bool integer = false;  ///< a count: sweep tables write it as an integer (3, not 3.0)
};

/// A problem across params, found by NodeType::checkParams: the param it is located at.
struct ParamProblem {
  std::string param;
  std::string message;  ///< "param 'value' = 12 is outside [min, max] = [0, 10]"
};

struct NodeType {
  std::string name;
  int version = 1;
  std::string summary;  ///< one line
  std::string doc;      ///< long description (Markdown)
  std::vector<PortSpec> inputs;
  /// Optional inputs beyond `inputs`, named by the graph (Expression's variables): any name
  /// in a node's "inputs" that is neither an input nor a param is one of these, of type
  /// `moreInputs->type` (its `name` describes them in the reference, e.g. "VARIABLE").
  /// Compute reads them with ComputeContext::moreInputs.
  std::optional<PortSpec> moreInputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  /// Reads inputs and params from the context and sets every output (or throws).
  std::function<void(ComputeContext&)> compute;
  std::vector<MetricSpec> metrics;
  /// Checks across params (Number's `value` within its `min` / `max`), given the complete
  /// params (linked ones filled in at evaluation, absent at load): nullopt when fine. Called
  /// when loading, on every set, and before a compute whose params are linked.
  std::function<std::optional<ParamProblem>(const nlohmann::json& params)> checkParams;

  const MetricSpec* findMetric(std::string_view port, std::string_view name) const;

  const PortSpec* findInput(std::string_view n) const;
  const PortSpec* findOutput(std::string_view n) const;
  const ParamSpec* findParam(std::string_view n) const;
};

/// Progress reports from long computes: fraction in [0,1] and a short message.
using ProgressHandler =
    std::function<void(const std::string& node, double fraction, const std::string& message)>;

/// Thrown by a compute for a problem with one of its params (an Expression's formula naming
/// an unconnected variable): the evaluation error is located at that param.
struct ParamError : std::runtime_error {
  ParamError(std::string paramName, const std::string& message)
      : std::runtime_error(message), param(std::move(paramName)) {}
  std::string param;
};

/// Thrown by ComputeContext::throwIfCancelled when the host cancelled the evaluation.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("evaluation cancelled") {}
};

/// What a compute function sees: its inputs (already type-checked), its params (complete,
/// defaults filled in), progress reporting and cancellation. Lifetime: one compute call.
class ComputeContext {
 public:
  /// `inputs`: one per declared input, then one per name of `moreInputNames`.
  ComputeContext(const NodeType& type, const std::string& nodeId, const nlohmann::json& params,
                 std::vector<ValuePtr> inputs, const ProgressHandler* progress,
                 const std::atomic<bool>* cancel, const std::string& baseDir,
                 const std::vector<std::string>* moreInputNames = nullptr);

  const std::string& nodeId() const { return nodeId_; }
  const NodeType& type() const { return type_; }

  bool hasInput(std::string_view name) const;
  /// The input value, nullptr when an optional input is not connected.
  ValuePtr inputValue(std::string_view name) const;
  /// The input as its concrete type; throws when it is absent or of another type.
  template <class T>
  const T& input(std::string_view name) const {
    ValuePtr v = inputValue(name);
    const T* t = dynamic_cast<const T*>(v.get());
    if (!t) throwBadInput(name, v.get(), T::kTypeName);
    return *t;
  }
  /// Shared handle to the input as its concrete type (to keep it inside an output).
  template <class T>
  std::shared_ptr<const T> inputShared(std::string_view name) const {
    (void)input<T>(name);
    return std::static_pointer_cast<const T>(inputValue(name));
  }

  /// The inputs beyond the declared ones (NodeType::moreInputs), by name in name order.
  std::vector<std::pair<std::string, ValuePtr>> moreInputs() const;

  bool hasParam(std::string_view name) const;
  const nlohmann::json& param(std::string_view name) const;  ///< throws when absent
  double number(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  bool flag(std::string_view name) const;
  std::string string(std::string_view name) const;
  /// A Path param resolved against the graph file's folder.
  std::string path(std::string_view name) const;
  const nlohmann::json& params() const { return params_; }

  void setOutput(std::string_view name, ValuePtr value);
  const std::vector<ValuePtr>& outputs() const { return outputs_; }

  void progress(double fraction, const std::string& message = {}) const;
  bool cancelled() const;
  void throwIfCancelled() const;

  /// Records a fact about this compute for the node's statistics (`stats().nodes[id].notes`,
  /// `--stats`): e.g. which solver ran or what was reused. Notes are runtime facts, never
  /// part of a value, so outputs stay independent of them.
  void note(const std::string& key, nlohmann::json value) { notes_[key] = std::move(value); }
  const nlohmann::json& notes() const { return notes_; }

 private:
  [[noreturn]] void throwBadInput(std::string_view name, const Value* v,
                                  std::string_view expected) const;
  const NodeType& type_;
  const std::string& nodeId_;
  const nlohmann::json& params_;
  std::vector<ValuePtr> inputs_;
  std::vector<ValuePtr> outputs_;
  const ProgressHandler* progress_;
  const std::atomic<bool>* cancel_;
  const std::string& baseDir_;
  const std::vector<std::string>* moreInputNames_;
  nlohmann::json notes_ = nlohmann::json::object();
};

}  // namespace vaultgraph
