// The Section value (see section_value.hpp).
#include "section_value.hpp"

#include "vaultgraph/engine/hash.hpp"

namespace vaultgraph::nodes {

std::optional<Hash64> SectionValue::contentHash() const {
  Hasher h;
  h.add(kTypeName).add(svg);
  return h.digest();
}

}  // namespace vaultgraph::nodes
