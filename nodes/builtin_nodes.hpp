// Internal: one factory per built-in node type, each defined in its own file in nodes/.
// builtin_nodes.cpp registers them all.
#pragma once

#include "vaultgraph/engine/node_type.hpp"

namespace vaultgraph::nodes {

NodeType numberNode();  // number.cpp
NodeType mathNode();    // math.cpp

}  // namespace vaultgraph::nodes
