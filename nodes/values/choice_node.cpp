// Choice: one of a list of strings (a drop-down), to drive enum and string params.
#include <algorithm>
#include <set>

#include "../builtin_nodes.hpp"
#include "vaultgraph/engine/registry.hpp"

namespace vaultgraph::nodes {

namespace {
std::string checkChoices(const nlohmann::json& v) {
  if (!v.is_array() || v.empty()) return "must be a non-empty array of strings";
  std::set<std::string> seen;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) return "element " + std::to_string(i) + " must be a string";
    if (!seen.insert(v[i].get<std::string>()).second)
      return "lists '" + v[i].get<std::string>() + "' twice";
  }
  return "";
}

std::optional<ParamProblem> checkValueInChoices(const nlohmann::json& params) {
  auto value = params.find("value");
  auto choices = params.find("choices");
  if (value == params.end() || choices == params.end()) return std::nullopt;
  std::vector<std::string> names = choices->get<std::vector<std::string>>();
  const std::string v = value->get<std::string>();
  if (std::find(names.begin(), names.end(), v) != names.end()) return std::nullopt;
  std::string list;
  for (const std::string& n : names)
    list += (list.empty() ? "'" : ", '") + n + "'";
  return ParamProblem{"value",
                      "param 'value' = '" + v + "' is not one of " + list + didYouMean(v, names)};
}
}  // namespace

NodeType choiceNode() {
  NodeType t;
  t.name = "Choice";
  t.version = 1;
  t.summary = "One of a list of strings (a drop-down), to drive enum and string params.";
  t.doc =
      "Outputs the chosen `value` (the first of `choices` when not given) as a String. "
      "`value` must be one of `choices`.";
  t.outputs = {{"value", "String", true, "the chosen string"}};
  ParamSpec choices = makeParam("choices", ParamKind::Json, nullptr, "the strings to choose from");
  choices.required = true;
  choices.check = checkChoices;
  choices.notLinkable = "the list of choices is part of the control, not a value";
  t.params = {choices,
              makeParam("value", ParamKind::String, nullptr, "the choice (default: the first)")};
  t.checkParams = checkValueInChoices;
  t.metrics = {makeMetric<StringValue>("length", "value", "the number of characters of the choice",
                                       [](const StringValue& v) { return v.value.size(); })};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("value", makeValue<StringValue>(
                               ctx.hasParam("value") ? ctx.string("value")
                                                     : ctx.param("choices")[0].get<std::string>()));
  };
  return t;
}

}  // namespace vaultgraph::nodes
