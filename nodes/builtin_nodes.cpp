// The list of built-in node types. Registration is explicit: no plugins, no static
// initialisers that a linker could drop.
#include "builtin_nodes.hpp"

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph {

std::string version() {
  return VAULTGRAPH_VERSION;
}

void registerBuiltinNodes(Registry& registry) {
  registry.add(nodes::numberNode());
  registry.add(nodes::integerNode());
  registry.add(nodes::toggleNode());
  registry.add(nodes::textNode());
  registry.add(nodes::choiceNode());
  registry.add(nodes::pointNode());
  registry.add(nodes::numberListNode());
  registry.add(nodes::recordNode());
  registry.add(nodes::mathNode());
  registry.add(nodes::expressionNode());
  registry.add(nodes::pointSetNode());
  registry.add(nodes::weightsNode());
  registry.add(nodes::regularTriangulateNode());
  registry.add(nodes::powerDualNode());
  registry.add(nodes::forceDensityNode());
  registry.add(nodes::loadsNode());
  registry.add(nodes::heightSolveNode());
  registry.add(nodes::cimcSmoothNode());
  registry.add(nodes::odtRemeshNode());
  registry.add(nodes::qpEditNode());
  registry.add(nodes::fitWeightsNode());
  registry.add(nodes::weightsFromReciprocalNode());
  registry.add(nodes::importNetworkNode());
  registry.add(nodes::envelopeNode());
  registry.add(nodes::thrustInEnvelopeNode());
}

const Registry& builtinRegistry() {
  static const Registry registry = [] {
    Registry r;
    registerBuiltinNodes(r);
    return r;
  }();
  return registry;
}

}  // namespace vaultgraph
