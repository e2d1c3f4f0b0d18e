// Params driven by links: the type rules and the evaluation-time check (see param_link.hpp).
#include "vaultgraph/engine/param_link.hpp"

#include <algorithm>
#include <array>

#include "vaultgraph/engine/graph_spec.hpp"

namespace vaultgraph {

namespace {
constexpr std::array<std::string_view, 7> kJsonLikeTypes = {
    NumberValue::kTypeName, IntegerValue::kTypeName,    BoolValue::kTypeName,
    StringValue::kTypeName, NumberListValue::kTypeName, PointValue::kTypeName,
    RecordValue::kTypeName};

bool isOneOf(std::string_view type, std::initializer_list<std::string_view> names) {
  return std::find(names.begin(), names.end(), type) != names.end();
}
}  // namespace

std::string paramLinkBlocker(const NodeType& type, const ParamSpec& param) {
  if (!param.notLinkable.empty()) return param.notLinkable;
  if (type.findInput(param.name))
    return "\"inputs\": {\"" + param.name + "\": ...} links the input of that name";
  return "";
}

bool linkCanDrive(ParamKind kind, std::string_view outputType) {
  switch (kind) {
    case ParamKind::Number:
    case ParamKind::Integer:
      return isOneOf(outputType, {NumberValue::kTypeName, IntegerValue::kTypeName});
    case ParamKind::Bool:
      return outputType == BoolValue::kTypeName;
    case ParamKind::String:
    case ParamKind::Enum:
    case ParamKind::Path:
      return outputType == StringValue::kTypeName;
    case ParamKind::NumberList:
      return outputType == NumberListValue::kTypeName;
    case ParamKind::Json:
      return std::find(kJsonLikeTypes.begin(), kJsonLikeTypes.end(), outputType) !=
             kJsonLikeTypes.end();
  }
  return false;
}

std::string linkDriverTypes(ParamKind kind) {
  std::string out;
  std::vector<std::string_view> drivers;
  for (std::string_view t : kJsonLikeTypes)
    if (linkCanDrive(kind, t)) drivers.push_back(t);
  for (std::size_t i = 0; i < drivers.size(); ++i) {
    if (i) out += i + 1 == drivers.size() ? " or " : ", ";
    out += (drivers[i].front() == 'I' ? "an " : "a ") + std::string(drivers[i]);
  }
  return out;
}

std::string linkedParamSetMessage(const std::string& param, const std::string& link) {
  return "param '" + param + "' is driven by the link '" + link +
         "'; set a param upstream of it instead";
}

nlohmann::json checkLinkedParam(const ParamSpec& param, const Value& linked,
                                const std::string& link, const std::string& baseDir,
                                std::string& error) {
  nlohmann::json value = canonicalParam(param, linked.toJson(), error);
  if (error.empty() && param.kind == ParamKind::Path)
    error = pathProblem(baseDir, value.get<std::string>());
  if (error.empty()) return value;
  error = "param '" + param.name + "' (linked from '" + link + "') " + error;
  if ((param.min || param.max) && error.find("out of range") == std::string::npos)
    error += " (range " + paramRangeText(param) + ")";
  return {};
}

}  // namespace vaultgraph
