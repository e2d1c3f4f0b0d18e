// Record: a JSON value with numbers filled in from named Number inputs, to drive structured
// json params ({"rectangle": [0, 0, "$span", "$span"]} -> PointSet's domain).
#include <map>

#include "../builtin_nodes.hpp"
#include "vaultgraph/engine/json_source.hpp"

namespace vaultgraph::nodes {

namespace {
/// `v` with every string "$NAME" replaced by the input NAME's number; an unknown name throws
/// ParamError naming it and where it is.
nlohmann::json fill(const nlohmann::json& v, const std::map<std::string, double>& numbers,
                    const std::string& at) {
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    if (s.size() < 2 || s[0] != '$') return v;
    auto it = numbers.find(s.substr(1));
    if (it == numbers.end())
      throw ParamError("template", "'" + s + "' at " + (at.empty() ? "/" : at) +
                                       " names no input (connect an input '" + s.substr(1) + "')");
    return it->second;
  }
  nlohmann::json out = v;
  if (v.is_array())
    for (std::size_t i = 0; i < v.size(); ++i)
      out[i] = fill(v[i], numbers, at + "/" + std::to_string(i));
  else if (v.is_object())
    for (auto it = v.begin(); it != v.end(); ++it)
      out[it.key()] = fill(it.value(), numbers, appendPointer(at, it.key()));
  return out;
}
}  // namespace

NodeType recordNode() {
  NodeType t;
  t.name = "Record";
  t.version = 1;
  t.summary = "A JSON value with \"$NAME\" strings replaced by named Number inputs.";
  t.doc =
      "Outputs `template` with every string `\"$NAME\"` replaced by the number of input NAME, "
      "e.g. `{\"rectangle\": [0, 0, \"$span\", \"$span\"]}` with input `span`: link it into a "
      "json param (PointSet's `domain`). A `\"$NAME\"` without an input is an error located at "
      "the template.";
  t.moreInputs = PortSpec{"NAME", "Number", false, "a number to fill in for \"$NAME\""};
  t.outputs = {{"record", "Record", true, "the filled-in JSON"}};
  ParamSpec templ = makeParam("template", ParamKind::Json, nullptr, "the JSON to fill in");
  templ.required = true;
  t.params = {templ};
  t.compute = [](ComputeContext& ctx) {
    std::map<std::string, double> numbers;
    for (const auto& [name, value] : ctx.moreInputs())
      numbers[name] = dynamic_cast<const NumberValue&>(*value).value;
    ctx.setOutput("record", makeValue<RecordValue>(fill(ctx.param("template"), numbers, "")));
  };
  return t;
}

}  // namespace vaultgraph::nodes
