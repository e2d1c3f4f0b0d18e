// The `Envelope` value: the intrados and extrados of a vault over its plan
// (nodes/geometry/assessment/envelope.hpp), made by the Envelope node and read by the
// assessment nodes. Its description (family, dimensions, mesh contents' hashes) is its identity.
#pragma once

#include <memory>

#include "geometry/assessment/envelope.hpp"
#include "vaultgraph/engine/value.hpp"

namespace vaultgraph::nodes {

struct EnvelopeValue final : Value {
  EnvelopeValue(std::shared_ptr<const geometry::Envelope> e, nlohmann::json d)
      : envelope(std::move(e)), description(std::move(d)) {}
  std::shared_ptr<const geometry::Envelope> envelope;
  nlohmann::json description;  ///< {"kind", the dimensions, "springing", ...}
  static constexpr std::string_view kTypeName = "Envelope";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override { return sizeof(*this) + description.dump().size(); }
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return description; }
};

}  // namespace vaultgraph::nodes
