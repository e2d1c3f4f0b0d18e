// The node type registry, descriptor checks, and "did you mean" suggestions.
#include "vaultgraph/engine/registry.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

#include "vaultgraph/engine/graph_spec.hpp"

namespace vaultgraph {

namespace {

void checkDescriptor(const NodeType& t) {
  auto fail = [&](const std::string& m) {
    throw std::logic_error("node type '" + t.name + "': " + m);
  };
  if (t.name.empty()) throw std::logic_error("node type without a name");
  if (!t.compute) fail("no compute function");
  std::set<std::string> seen;
  for (const auto* ports : {&t.inputs, &t.outputs}) {
    seen.clear();
    for (const PortSpec& p : *ports) {
      if (p.name.empty() || p.name.find('.') != std::string::npos)
        fail("invalid port name '" + p.name + "'");
      if (!seen.insert(p.name).second) fail("duplicate port '" + p.name + "'");
      if (p.type.empty()) fail("port '" + p.name + "' has no type");
    }
  }
  if (t.moreInputs && (t.moreInputs->name.empty() || t.moreInputs->type.empty()))
    fail("moreInputs without a name or a type");
  for (const PortSpec& p : t.outputs)
    if (p.type == kAnyType) fail("output '" + p.name + "' cannot be of type Any");
  for (const MetricSpec& m : t.metrics)
    if (!t.findOutput(m.port) || !m.extract)
      fail("metric '" + m.name + "' names no output or has no extractor");
  seen.clear();
  for (const ParamSpec& p : t.params) {
    if (!seen.insert(p.name).second) fail("duplicate param '" + p.name + "'");
    if (p.kind == ParamKind::Enum && p.choices.empty())
      fail("enum param '" + p.name + "' has no choices");
    if (!p.defaultValue.is_null()) {
      std::string error;
      canonicalParam(p, p.defaultValue, error);
      if (!error.empty()) fail("default of param '" + p.name + "': " + error);
    }
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

void Registry::add(NodeType type) {
  checkDescriptor(type);
  std::string name = type.name;
  if (!types_.emplace(name, std::move(type)).second)
    throw std::logic_error("node type '" + name + "' registered twice");
}

const NodeType* Registry::find(std::string_view name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<const NodeType*> Registry::types() const {
  std::vector<const NodeType*> out;
  for (const auto& [name, t] : types_)
    out.push_back(&t);
  return out;
}

std::vector<std::string> nearestNames(std::string_view name,
                                      const std::vector<std::string>& candidates,
                                      std::size_t maxResults) {
  std::string key = lower(name);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& c : candidates) {
    std::string lc = lower(c);
    std::size_t d = editDistance(key, lc);
    bool prefix = !key.empty() && (lc.rfind(key, 0) == 0 || key.rfind(lc, 0) == 0);
    std::size_t limit = std::max<std::size_t>(2, std::max(key.size(), lc.size()) / 3);
    if (d <= limit || prefix) scored.emplace_back(prefix ? std::min<std::size_t>(d, 1) : d, c);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (const auto& [d, c] : scored) {
    if (out.size() == maxResults) break;
    out.push_back(c);
  }
  return out;
}

std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates) {
  std::vector<std::string> near = nearestNames(name, candidates);
  if (near.empty()) return "";
  std::string s = " (did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (i) s += i + 1 == near.size() ? " or " : ", ";
    s += "'" + near[i] + "'";
  }
  return s + "?)";
}

}  // namespace vaultgraph
