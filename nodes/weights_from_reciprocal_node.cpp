// WeightsFromReciprocal: power weights from target force densities on a triangulation's
// edges (paper Sec. 3.4 first procedure, Prop. 1): closure-condition tagging, one weight and
// one weighted circumcenter fixed, sparse least squares; SVD rank and kernel dimension.
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/fitting/weights_from_reciprocal.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

void compute(ComputeContext& ctx) {
  const auto& tri = ctx.input<TriangulationValue>("triangulation");
  const g::Triangulation& t = tri.triangulation;
  const bool port = ctx.inputValue("network") != nullptr;
  if (port == ctx.hasParam("densities"))
    throw std::runtime_error("give exactly one of the input 'network' and the param 'densities'");
  g::EdgeData<double> r;
  if (port) {
    const g::ThrustNetwork& n = ctx.input<NetworkValue>("network").network;
    if (g::canonical_faces(n.faces) != t.faces)
      throw std::runtime_error(
          "the network's faces differ from the triangulation's (was it made from another one?)");
    r = n.force_densities;
  } else {
    r = ctx.param("densities").get<std::vector<double>>();
  }
  g::ReciprocalOptions o;
  o.fixed_vertex = int(ctx.integer("fixed_vertex"));
  o.fixed_face = int(ctx.integer("fixed_face"));
  if (ctx.hasParam("circumcenter")) {
    const auto c = ctx.param("circumcenter").get<std::vector<double>>();
    o.circumcenter = g::Point2(c[0], c[1]);
  }
  o.svd_max_unknowns = int(ctx.integer("svd_max_unknowns"));
  const g::ReciprocalResult res = g::weights_from_reciprocal(t, r, o);
  auto points = std::make_shared<PointSetValue>();
  points->points = g::point_set_of(t);
  auto w = std::make_shared<WeightsValue>();
  w->points = points;
  w->weights = res.weights;
  ctx.setOutput("weights", w);
  ctx.setOutput(
      "report",
      std::make_shared<RecordValue>(json{
          {"interior_edges", res.interior_edges},
          {"interior_vertices", res.interior_vertices},
          {"boundary_vertices", res.boundary_vertices},
          {"equations", res.equations},
          {"unknowns", res.unknowns},
          {"untagged_vertices", res.untagged_vertices},
          {"rank", res.rank},
          {"kernel_dimension", res.kernel_dimension},
          {"smallest_nonzero_singular_value", res.smallest_nonzero_singular_value},
          {"residual_max", res.residual_max},
          // rows star1_e(w) - r_e (kN/m) over weights (m^2)
          {"units", {{"smallest_nonzero_singular_value", "kN/m^3"}, {"residual_max", "kN/m"}}}}));
}

}  // namespace

NodeType weightsFromReciprocalNode() {
  NodeType t;
  t.name = "WeightsFromReciprocal";
  t.version = 1;
  t.summary = "Power weights from target force densities: ⋆1_e(w) = r_e (Sec. 3.4, Prop. 1).";
  t.doc =
      "Selects N_e − N_b − 2N_i independent edge equations ⋆1_e(w) = r_e (Eq. 5) by tagging "
      "two non-parallel edges per interior vertex (the closure condition of its dual cell), "
      "fixes weight `fixed_vertex` to 0 and the weighted circumcenter of face `fixed_face` at "
      "`circumcenter` (default: its circumcenter at w = 0), and solves by sparse QR. The "
      "report gives the numerical rank and kernel dimension of the reduced system from an "
      "SVD (the paper conjectures 2; skipped above `svd_max_unknowns`), and the largest "
      "|⋆1_e(w) − r_e| over all interior edges. Target force densities: a `network` on the "
      "same faces (its r_e), or `densities`, one per edge in the edge order of the network "
      "JSON.";
  t.inputs = {{"triangulation", "Triangulation", true, "the connectivity (weights unused)"},
              {"network", "ThrustNetwork", false, "target force densities r_e"}};
  t.outputs = {{"weights", "Weights", true, "the recovered weights"},
               {"report", "Record", true, "equations, rank, kernel dimension, residual"}};
  ParamSpec fv = makeParam("fixed_vertex", ParamKind::Integer, -1,
                           "weight fixed to 0 (-1: the first vertex in a face)");
  fv.min = -1;
  fv.max = kMaxIndexParam;
  ParamSpec ff =
      makeParam("fixed_face", ParamKind::Integer, -1, "face whose circumcenter is fixed");
  ff.min = -1;
  ff.max = kMaxIndexParam;
  ParamSpec cc = makeParam("circumcenter", ParamKind::NumberList, nullptr, "[x, y] of that face");
  cc.check = [](const json& v) -> std::string { return v.size() == 2 ? "" : "must be [x, y]"; };
  ParamSpec svd = makeParam("svd_max_unknowns", ParamKind::Integer, 2500,
                            "skip the SVD above this many unknowns");
  svd.min = 0;
  svd.max = kMaxIndexParam;
  t.params = {makeParam("densities", ParamKind::NumberList, nullptr, "r_e per edge"), fv, ff, cc,
              svd};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
