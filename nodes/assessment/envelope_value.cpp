// The Envelope value (see envelope_value.hpp).
#include "envelope_value.hpp"

#include "vaultgraph/engine/hash.hpp"

namespace vaultgraph::nodes {

std::optional<Hash64> EnvelopeValue::contentHash() const {
  Hasher h;
  h.add(kTypeName).add(description.dump());
  return h.digest();
}

}  // namespace vaultgraph::nodes
