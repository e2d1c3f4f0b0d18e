// Descriptor look-ups and the compute context handed to node compute functions.
#include "vaultgraph/engine/node_type.hpp"

#include <stdexcept>

#include "vaultgraph/engine/graph_spec.hpp"

namespace vaultgraph {

std::string_view paramKindName(ParamKind kind) {
  switch (kind) {
    case ParamKind::Number:
      return "number";
    case ParamKind::Integer:
      return "integer";
    case ParamKind::Bool:
      return "bool";
    case ParamKind::String:
      return "string";
    case ParamKind::Enum:
      return "enum";
    case ParamKind::NumberList:
      return "number list";
    case ParamKind::Json:
      return "json";
    case ParamKind::Path:
      return "path";
  }
  return "?";
}

std::string unusedParamMessage(const ParamSpec& spec, const nlohmann::json& params) {
  if (!spec.usedOnlyWith || spec.usedOnlyWith->when(params)) return "";
  return "is used only with " + spec.usedOnlyWith->modes + "; here it would be ignored";
}

namespace {
template <class Spec>
const Spec* findByName(const std::vector<Spec>& specs, std::string_view name) {
  for (const Spec& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}
}  // namespace

const PortSpec* NodeType::findInput(std::string_view n) const {
  return findByName(inputs, n);
}
const PortSpec* NodeType::findOutput(std::string_view n) const {
  return findByName(outputs, n);
}
const MetricSpec* NodeType::findMetric(std::string_view port, std::string_view n) const {
  for (const MetricSpec& m : metrics)
    if (m.port == port && m.name == n) return &m;
  return nullptr;
}
const ParamSpec* NodeType::findParam(std::string_view n) const {
  return findByName(params, n);
}

ComputeContext::ComputeContext(const NodeType& type, const std::string& nodeId,
                               const nlohmann::json& params, std::vector<ValuePtr> inputs,
                               const ProgressHandler* progress, const std::atomic<bool>* cancel,
                               const std::string& baseDir,
                               const std::vector<std::string>* moreInputNames)
    : type_(type),
      nodeId_(nodeId),
      params_(params),
      inputs_(std::move(inputs)),
      outputs_(type.outputs.size()),
      progress_(progress),
      cancel_(cancel),
      baseDir_(baseDir),
      moreInputNames_(moreInputNames) {}

std::vector<std::pair<std::string, ValuePtr>> ComputeContext::moreInputs() const {
  std::vector<std::pair<std::string, ValuePtr>> out;
  if (!moreInputNames_) return out;
  for (std::size_t k = 0; k < moreInputNames_->size(); ++k)
    out.emplace_back((*moreInputNames_)[k], inputs_[type_.inputs.size() + k]);
  return out;
}

namespace {
std::size_t indexOf(const std::vector<PortSpec>& ports, std::string_view name, const NodeType& type,
                    const char* what) {
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == name) return i;
  throw std::logic_error("node type '" + type.name + "' has no " + what + " '" + std::string(name) +
                         "'");
}
}  // namespace

bool ComputeContext::hasInput(std::string_view name) const {
  return inputs_[indexOf(type_.inputs, name, type_, "input")] != nullptr;
}

ValuePtr ComputeContext::inputValue(std::string_view name) const {
  return inputs_[indexOf(type_.inputs, name, type_, "input")];
}

void ComputeContext::throwBadInput(std::string_view name, const Value* v,
                                   std::string_view expected) const {
  if (!v) throw std::runtime_error("input '" + std::string(name) + "' is not connected");
  throw std::runtime_error("input '" + std::string(name) + "' is a " + std::string(v->typeName()) +
                           ", expected a " + std::string(expected));
}

bool ComputeContext::hasParam(std::string_view name) const {
  auto it = params_.find(name);
  return it != params_.end() && !it->is_null();
}

const nlohmann::json& ComputeContext::param(std::string_view name) const {
  auto it = params_.find(name);
  if (it == params_.end() || it->is_null())
    throw std::runtime_error("param '" + std::string(name) + "' is not set");
  return *it;
}

double ComputeContext::number(std::string_view name) const {
  return param(name).get<double>();
}
std::int64_t ComputeContext::integer(std::string_view name) const {
  return param(name).get<std::int64_t>();
}
bool ComputeContext::flag(std::string_view name) const {
  return param(name).get<bool>();
}
std::string ComputeContext::string(std::string_view name) const {
  return param(name).get<std::string>();
}

std::string ComputeContext::path(std::string_view name) const {
  return resolveGraphPath(baseDir_, string(name));
}

void ComputeContext::setOutput(std::string_view name, ValuePtr value) {
  std::size_t i = indexOf(type_.outputs, name, type_, "output");
  if (!value) throw std::logic_error("output '" + std::string(name) + "' set to null");
  if (value->typeName() != type_.outputs[i].type)
    throw std::logic_error("output '" + std::string(name) + "' declared " + type_.outputs[i].type +
                           " but set to a " + std::string(value->typeName()));
  outputs_[i] = std::move(value);
}

void ComputeContext::progress(double fraction, const std::string& message) const {
  if (progress_ && *progress_) (*progress_)(nodeId_, fraction, message);
}

bool ComputeContext::cancelled() const {
  return cancel_ && cancel_->load(std::memory_order_relaxed);
}

void ComputeContext::throwIfCancelled() const {
  if (cancelled()) throw Cancelled();
}

}  // namespace vaultgraph
