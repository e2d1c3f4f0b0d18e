// The `Section` value: a section cut through an envelope and a thrust network as SVG
// (nodes/geometry/io/section_svg.hpp), written by `vaultgraph run --out` as NAME.svg; its JSON
// is the cut's description (end points, thickness scale, crossings, hinges drawn).
#pragma once

#include <string>

#include "vaultgraph/engine/value.hpp"

namespace vaultgraph::nodes {

struct SectionValue final : Value {
  SectionValue(std::string s, nlohmann::json d) : svg(std::move(s)), description(std::move(d)) {}
  std::string svg;
  nlohmann::json description;
  static constexpr std::string_view kTypeName = "Section";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override {
    return sizeof(*this) + svg.capacity() + description.dump().size();
  }
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return description; }
  std::vector<ValueExport> exports() const override {
    return {{"svg", [this](std::ostream& os) { os << svg; }}};
  }
};

}  // namespace vaultgraph::nodes
