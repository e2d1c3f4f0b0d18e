// FitWeights: power weights that reproduce a given self-supporting mesh (paper Sec. 3.4,
// second procedure): least vertical disequilibrium subject to *1 >= 0 on the mesh's edges.
#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "geometry/fitting/fit_weights.hpp"
#include "geometry/io/mesh_io.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "node_params.hpp"
#include "processing_params.hpp"
#include "values.hpp"
#include "vaultgraph/engine/input_file.hpp"
#include "vaultgraph/engine/json_data.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

g::FitMesh fromNetwork(const g::ThrustNetwork& n) {
  g::FitMesh m;
  m.vertices = n.vertices;
  m.faces = n.faces;
  m.supported = n.supported;
  m.loads = n.loads;
  return m;
}

// The network JSON of this project (ThrustNetwork's toJson: vertices, faces, supported, loads).
g::FitMesh fromNetworkJson(const json& j, const std::string& path) {
  for (const char* k : {"vertices", "faces", "supported", "loads"})
    if (!j.contains(k)) throw std::runtime_error(path + ": network JSON has no '" + k + "'");
  g::FitMesh m;
  for (const json& v : j["vertices"])
    m.vertices.emplace_back(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>());
  for (const json& f : j["faces"])
    m.faces.push_back({f.at(0), f.at(1), f.at(2)});
  for (const json& s : j["supported"])
    m.supported.push_back(s.get<bool>());
  m.loads = j["loads"].get<std::vector<double>>();
  return m;
}

void compute(ComputeContext& ctx) {
  const bool port = ctx.inputValue("mesh") != nullptr;
  if (port == ctx.hasParam("file"))
    throw std::runtime_error("give exactly one of the input 'mesh' and the param 'file'");
  g::FitMesh m;
  if (port) {
    m = fromNetwork(ctx.input<NetworkValue>("mesh").network);
  } else {
    const std::string path = ctx.path("file");
    std::string ext = path.substr(std::min(path.size(), path.find_last_of('.')));
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".json") {
      m = fromNetworkJson(parseJsonData(readInputFile(path), path), path);
    } else {
      // OBJ / PLY / OFF: boundary supported at its z, every free vertex loaded by `loads`
      const g::MeshData md = readMeshFile(path);
      m.vertices = md.vertices;
      m.faces = md.faces;
      const g::MeshTopology topo = g::build_topology(int(md.vertices.size()), md.faces);
      m.supported = topo.on_boundary;
      m.loads.assign(md.vertices.size(), 0.0);
      for (std::size_t i = 0; i < m.loads.size(); ++i)
        if (!m.supported[i]) m.loads[i] = ctx.number("loads");
    }
  }
  g::FitWeightsOptions o;
  o.epsilon = ctx.number("epsilon");
  g::FitWeightsResult r = g::fit_weights(m, o);
  auto out = std::make_shared<TriangulationValue>();
  out->triangulation = std::move(r.triangulation);
  ctx.setOutput("triangulation", out);
  ctx.setOutput(
      "report",
      std::make_shared<RecordValue>(json{
          {"residual_before", {{"max", r.residual_before_max}, {"rms", r.residual_before_rms}}},
          {"residual_after", {{"max", r.residual_after_max}, {"rms", r.residual_after_rms}}},
          {"min_star", r.min_star},
          {"active_edges", r.active_edges},
          {"fixed_vertices", r.fixed},
          {"segments", r.segments},
          {"proximal_iterations", r.proximal_iterations},
          // objective sum of squared residuals (kN^2) over weights (m^2)
          {"solver", qpStatsJson(r.qp, "kN^2/m^2")},
          {"units", {{"residual_before", "kN"}, {"residual_after", "kN"}, {"min_star", "kN/m"}}}}));
}

}  // namespace

NodeType fitWeightsNode() {
  NodeType t;
  t.name = "FitWeights";
  t.version = 1;
  t.summary = "Power weights reproducing a given self-supporting mesh (Sec. 3.4).";
  t.doc =
      "Finds weights w minimizing Σ_i (Σ_j ⋆1_ij(w)(z_i − z_j) − F_i)² over the free "
      "vertices subject to ⋆1_e(w) ≥ `epsilon` on every interior edge of the mesh (the "
      "mesh's connectivity is kept; ⋆1 is affine in w, Eq. 5). The gauge w → w + 2a·p + k is "
      "fixed by three weights set to 0. The report gives the vertical residual at w = 0 "
      "(before) and at the fit (after).\n\n"
      "Input: a `mesh` (a ThrustNetwork, e.g. HeightSolve's) or a `file`: this project's "
      "network JSON (vertices, faces, supported, loads), or OBJ / PLY / OFF, whose boundary "
      "is supported and whose free vertices carry `loads`. Unsupported boundary segments "
      "(concave chains between supported vertices, or a whole hole) are fitted with their "
      "segment tuple (a_k, b_k, h_k) as unknowns and the plane constraints that close their "
      "cells (Sec. 3.4); their edges carry force. An unsupported convex boundary vertex "
      "(outside angle ≥ π, e.g. on a straight edge), a mesh with no supports, a non-manifold "
      "mesh and mismatched sizes are errors.";
  t.inputs = {{"mesh", "ThrustNetwork", false, "a 3D network with supports and loads"}};
  t.outputs = {{"triangulation", "Triangulation", true, "the mesh's faces with fitted weights"},
               {"report", "Record", true, "vertical residual before / after"}};
  ParamSpec eps = makeParam("epsilon", ParamKind::Number, 0.0, "lower bound of ⋆1_e");
  eps.min = 0;
  ParamSpec loads =
      makeParam("loads", ParamKind::Number, 1.0, "load per free vertex (OBJ / PLY / OFF files)");
  loads.min = 0;
  t.params = {makeParam("file", ParamKind::Path, nullptr,
                        "network JSON, OBJ, PLY or OFF (instead of the input)"),
              loads, eps};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
