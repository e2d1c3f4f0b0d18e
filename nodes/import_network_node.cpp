// ImportNetwork: a thrust network someone already has — a RhinoVAULT session or COMPAS mesh
// JSON (its thrust or form diagram with per-edge force densities q), or an OBJ/PLY/OFF mesh —
// as a network and as force densities ready for HeightSolve's one input.
#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "compas_json.hpp"
#include "geometry/io/mesh_io.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "node_params.hpp"
#include "values.hpp"
#include "vaultgraph/engine/input_file.hpp"
#include "vaultgraph/engine/json_data.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

/// A triangle mesh as a polygonal network: every mesh edge carries q, the boundary is
/// supported at the mesh's z.
g::PolygonNetwork networkFromMesh(const g::MeshData& mesh, double q, double thickness) {
  g::PolygonNetwork net;
  net.vertices = mesh.vertices;
  for (const g::Face& f : mesh.faces)
    net.faces.push_back({f[0], f[1], f[2]});
  net.face_loaded.assign(net.faces.size(), true);
  g::MeshTopology topo = g::build_topology(int(mesh.vertices.size()), mesh.faces);
  net.edges = topo.edges;
  net.q.assign(net.edges.size(), q);
  net.supported = topo.on_boundary;
  net.thickness.assign(net.vertices.size(), thickness);
  net.point_loads.assign(net.vertices.size(), g::Point3::Zero());
  return net;
}

void compute(ComputeContext& ctx) {
  const std::string path = ctx.path("file");
  auto network = std::make_shared<g::PolygonNetwork>();
  std::string source;
  if (endsWith(path, ".json")) {
    const json doc = parseJsonData(readInputFile(path), path);
    const std::string d = ctx.string("diagram");
    *network = readCompasNetwork(doc,
                                 d == "thrust" ? CompasDiagram::Thrust
                                 : d == "form" ? CompasDiagram::Form
                                               : CompasDiagram::Automatic,
                                 source);
  } else {
    *network = networkFromMesh(readMeshFile(path), ctx.number("q"), ctx.number("thickness"));
    source = "mesh";
  }
  if (ctx.string("supports") == "boundary") {  // every boundary vertex of the loaded faces
    std::map<g::Edge, int> count;
    for (std::size_t f = 0; f < network->faces.size(); ++f) {
      if (!network->face_loaded[f]) continue;
      const std::vector<int>& face = network->faces[f];
      for (std::size_t k = 0; k < face.size(); ++k) {
        const int u = face[k], v = face[(k + 1) % face.size()];
        ++count[g::Edge{std::min(u, v), std::max(u, v)}];
      }
    }
    for (const auto& [e, c] : count)
      if (c == 1) network->supported[e[0]] = network->supported[e[1]] = true;
  }
  auto densities = std::make_shared<ForceDensitiesValue>();
  densities->network = network;
  densities->densities = network->q;
  densities->summary = g::summarize(network->q, int(ctx.integer("bins")));
  auto value = std::make_shared<NetworkValue>();
  value->densities = densities;
  value->network = g::polygon_network_state(*network, network->q, ctx.number("density"));
  ctx.setOutput("densities", densities);
  ctx.setOutput("network", value);
}

}  // namespace

NodeType importNetworkNode() {
  NodeType t;
  t.name = "ImportNetwork";
  t.version = 1;
  t.summary = "A RhinoVAULT session, COMPAS mesh JSON or OBJ/PLY/OFF mesh as a thrust network.";
  t.doc =
      "Reads `file`: a RhinoVAULT session (`.json`: the scene's `ThrustDiagram`, else its "
      "`FormDiagram`; `diagram` chooses), a COMPAS mesh JSON, or an OBJ/PLY/OFF mesh (every "
      "edge with force density `q`, boundary supported at the mesh's z, thickness "
      "`thickness`). From COMPAS data: vertices x, y, z, `is_support`, thickness `t`, point "
      "loads px/py/pz; faces (loaded unless `_is_loaded` is false); edges whose `_is_edge` is "
      "true with their `q`.\n\n"
      "`network` is the network as stored, with self-weight loads ρ·t·A − pz (compas "
      "tributary areas, `density` ρ) and the residual of the stored heights; `densities` is "
      "ready for HeightSolve (use `{\"self_weight\": {\"density\": ρ}, \"tributary\": "
      "\"compas\"}` to re-solve the heights the way RhinoVAULT does).";
  t.outputs = {{"network", "ThrustNetwork", true, "the network as stored"},
               {"densities", "ForceDensities", true, "its force densities q (with the network)"}};
  ParamSpec file = makeParam("file", ParamKind::Path, nullptr, "session / mesh file");
  file.required = true;
  ParamSpec diagram = makeParam("diagram", ParamKind::Enum, "auto", "which diagram of a session");
  diagram.choices = {"auto", "thrust", "form"};
  ParamSpec q = makeParam("q", ParamKind::Number, 1.0, "force density of every edge (meshes)");
  ParamSpec thickness = makeParam("thickness", ParamKind::Number, 1.0, "thickness t (meshes)");
  thickness.min = 0;
  ParamSpec density =
      makeParam("density", ParamKind::Number, 1.0, "ρ for the stored state's self-weight");
  density.min = 0;
  ParamSpec bins = makeParam("bins", ParamKind::Integer, 20, "histogram bins of the q summary");
  bins.min = 1;
  bins.max = 1000;
  ParamSpec supports =
      makeParam("supports", ParamKind::Enum, "as_stored",
                "as_stored, or boundary: also support every boundary vertex of the "
                "loaded faces at its stored z");
  supports.choices = {"as_stored", "boundary"};
  // which params a file kind reads (an invalid `file` is its own error: then all count as read)
  auto readWith = [](bool json) {
    return [json](const nlohmann::json& params) {
      auto it = params.find("file");
      if (it == params.end() || !it->is_string()) return true;
      return endsWith(it->get<std::string>(), ".json") == json;
    };
  };
  diagram.usedOnlyWith = ParamSpec::Use{"a session or COMPAS `file` (.json)", readWith(true)};
  q.usedOnlyWith = thickness.usedOnlyWith =
      ParamSpec::Use{"a mesh `file` (OBJ / PLY / OFF)", readWith(false)};
  t.params = {file, diagram, q, thickness, density, bins, supports};
  using N = NetworkValue;
  t.metrics = {makeMetric<N>("residual_max", "network", "max residual of the stored heights",
                             [](const N& v) { return v.network.residual_max; }),
               makeMetric<N>("vertices", "network", "number of vertices",
                             [](const N& v) { return v.network.vertices.size(); })};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
