// Slider metadata of Number / Integer (see slider.hpp).
#include "slider.hpp"

#include "../builtin_nodes.hpp"

namespace vaultgraph::nodes {

std::vector<ParamSpec> sliderParams(ParamKind kind) {
  ParamSpec min = makeParam("min", kind, nullptr, "slider minimum: `value` must be >= min");
  ParamSpec max = makeParam("max", kind, nullptr, "slider maximum: `value` must be <= max");
  ParamSpec step = makeParam("step", kind, nullptr, "slider step (> 0), for hosts and the viewer");
  step.check = [](const nlohmann::json& v) {
    return v.get<double>() > 0 ? std::string() : "must be > 0, found " + v.dump();
  };
  if (kind == ParamKind::Integer)  // Integers feed int params: no silent narrowing
    for (ParamSpec* p : {&min, &max, &step})
      p->min = -2147483648.0, p->max = 2147483647.0;
  return {min, max, step};
}

std::optional<ParamProblem> checkSlider(const nlohmann::json& params) {
  auto find = [&](const char* name) -> const nlohmann::json* {
    auto it = params.find(name);
    return it == params.end() || it->is_null() ? nullptr : &*it;
  };
  const nlohmann::json* value = find("value");
  const nlohmann::json* min = find("min");
  const nlohmann::json* max = find("max");
  if (min && max && min->get<double>() > max->get<double>())
    return ParamProblem{"max", "param 'max' = " + max->dump() + " is below min = " + min->dump()};
  if (value && ((min && value->get<double>() < min->get<double>()) ||
                (max && value->get<double>() > max->get<double>())))
    return ParamProblem{"value", "param 'value' = " + value->dump() + " is outside [min, max] = [" +
                                     (min ? min->dump() : "-inf") + ", " +
                                     (max ? max->dump() : "inf") + "]"};
  return std::nullopt;
}

}  // namespace vaultgraph::nodes
