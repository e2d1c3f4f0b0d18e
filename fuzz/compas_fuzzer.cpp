// Fuzz harness: a COMPAS mesh / RhinoVAULT session file as the ImportNetwork node reads it
// (nlohmann-json, then readCompasNetwork), for each choice of diagram.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "compas_json.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // RhinoVAULT sessions in tests/data are ~380 KB: they are seeds, so allow 1 MiB here
  const auto text = vaultgraph::fuzz::fuzzInput(data, size, std::size_t(1) << 20);
  if (!text) return 0;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception&) {
    return 0;  // the node reports a parse error with the file name
  }
  using vaultgraph::nodes::CompasDiagram;
  for (CompasDiagram which :
       {CompasDiagram::Automatic, CompasDiagram::Thrust, CompasDiagram::Form}) {
    std::string source;
    try {
      (void)vaultgraph::nodes::readCompasNetwork(doc, which, source);
    } catch (const std::exception&) {
      // a node turns any exception into an error naming the node: that is the contract
    }
  }
  return 0;
}
