// HeightSolve: the heights of the thrust network from vertical equilibrium (paper Eq. 2 with
// the signs of docs/conventions.md): every free vertex satisfies sum_j r_ij (z_i - z_j) = F_i,
// supports stay at their z. One sparse SPD solve (a fixed point of such solves for self-weight).
#include <limits>
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/network_metrics.hpp"
#include "geometry/equilibrium/polygon_network.hpp"
#include "height_solver_pool.hpp"
#include "loads/loads_value.hpp"
#include "node_params.hpp"
#include "processing_params.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

/// The fixed load forms (checkFixedLoads) or self-weight.
std::string checkLoads(const json& v) {
  if (!v.is_object() || !v.contains("self_weight")) {
    const std::string e = checkFixedLoads(v);
    if (e.empty() || !v.is_object()) return e;
    return e +
           ", or {\"self_weight\": {\"thickness\": t, \"density\": rho}, \"tributary\": "
           "\"one_ring\" | \"compas\"}";
  }
  const json& s = v["self_weight"];
  if (!s.is_object()) return "self_weight must be {\"thickness\": t, \"density\": rho}";
  for (auto it = v.begin(); it != v.end(); ++it)
    if (it.key() != "self_weight" && it.key() != "tributary")
      return "unknown key '" + it.key() + "'";
  if (v.contains("tributary") && v["tributary"] != "one_ring" && v["tributary"] != "compas")
    return "tributary must be \"one_ring\" (3D one-ring area / 3) or \"compas\" (RhinoVAULT)";
  for (auto it = s.begin(); it != s.end(); ++it)
    if (it.key() != "thickness" && it.key() != "density")
      return "self_weight takes only thickness and density, found '" + it.key() + "'";
  if (!s.contains("density") || !s["density"].is_number() || s["density"].get<double>() <= 0)
    return "self_weight needs a positive number density";
  if (s.contains("thickness") && (!s["thickness"].is_number() || s["thickness"].get<double>() <= 0))
    return "self_weight needs a positive number thickness";
  return "";
}

/// The compas self-weight options from `loads` (thickness from the network when omitted).
g::PolygonSelfWeight compasSelfWeight(const ComputeContext& ctx, const json& loads) {
  const json& sw = loads["self_weight"];
  g::PolygonSelfWeight o;
  o.density = sw["density"];
  o.use_network_thickness = !sw.contains("thickness");
  if (!o.use_network_thickness) o.thickness = sw["thickness"];
  o.max_iterations = int(ctx.integer("max_iterations"));
  o.tolerance = ctx.number("tolerance");
  return o;
}

/// {"z": m, "vertex": i} | {"z": m, "at": [x, y]} (target_z).
std::string checkTargetZ(const json& v) {
  const char* help = "must be {\"z\": m, \"vertex\": i} or {\"z\": m, \"at\": [x, y]}";
  if (!v.is_object() || !v.contains("z") || !v["z"].is_number()) return help;
  for (auto it = v.begin(); it != v.end(); ++it)
    if (it.key() != "z" && it.key() != "vertex" && it.key() != "at")
      return "unknown key '" + it.key() + "'; " + help;
  if (v.contains("vertex") == v.contains("at")) return help;
  if (v.contains("vertex") &&
      !(v["vertex"].is_number_integer() && v["vertex"].get<long long>() >= 0 &&
        v["vertex"].get<long long>() <= kMaxIndexParam))
    return "vertex must be an index >= 0";
  if (v.contains("at") && !(v["at"].is_array() && v["at"].size() == 2 && v["at"][0].is_number() &&
                            v["at"][1].is_number()))
    return "at must be [x, y]";
  return "";
}

/// The target of `target_rise` / `target_z` (none when neither is given): a point (x, y)
/// names the nearest free vertex.
g::HeightTarget heightTarget(const ComputeContext& ctx, const g::VertexData<g::Point3>& p,
                             const g::VertexData<bool>& fixed) {
  g::HeightTarget t;
  const double rise = ctx.number("target_rise");
  const bool hasZ = ctx.hasParam("target_z");
  if (rise > 0 && hasZ) throw std::runtime_error("give target_rise or target_z, not both");
  if (rise > 0) {
    t.kind = g::HeightTarget::Kind::rise;
    t.value = rise;
  } else if (hasZ) {
    const json& z = ctx.param("target_z");
    t.kind = g::HeightTarget::Kind::vertex_height;
    t.value = z["z"].get<double>();
    if (z.contains("vertex")) {
      t.vertex = z["vertex"].get<int>();
    } else {
      const g::Point2 at(z["at"][0].get<double>(), z["at"][1].get<double>());
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double d = (p[i].head<2>() - at).squaredNorm();
        if (!fixed[i] && d < best) best = d, t.vertex = int(i);
      }
    }
  }
  return t;
}

/// The fixed-point options from `max_iterations`, `tolerance`.
g::LoadFixedPointOptions fixedPointOptions(const ComputeContext& ctx) {
  g::LoadFixedPointOptions o;
  o.max_iterations = int(ctx.integer("max_iterations"));
  o.tolerance = ctx.number("tolerance");
  return o;
}

/// F_i = c at free vertices, 0 at supports.
g::VertexData<double> uniformLoads(const g::VertexData<bool>& supported, double c) {
  g::VertexData<double> F(supported.size(), 0.0);
  for (std::size_t i = 0; i < F.size(); ++i)
    if (!supported[i]) F[i] = c;
  return F;
}

/// Fixed loads (param) on an imported network: a number or a list.
g::VertexData<double> importedFixedLoads(const json& loads, const g::PolygonNetwork& net) {
  g::VertexData<double> F;
  if (loads.is_number()) {
    F = uniformLoads(net.supported, loads.get<double>());
  } else if (loads.is_array()) {
    F = loads.get<std::vector<double>>();
    if (F.size() != net.vertices.size())
      throw std::runtime_error("loads has " + std::to_string(F.size()) + " values for " +
                               std::to_string(net.vertices.size()) + " vertices");
    requireDownwardLoads(F, {}, "loads");
  } else {
    throw std::runtime_error(
        "loads per power-cell area need a power diagram; an imported network takes a number, "
        "a list, {\"self_weight\": ..., \"tributary\": \"compas\"} or a Loads node "
        "(self-weight, pressures with one-ring areas, fill, point loads)");
  }
  return F;
}

/// Loads on an imported polygonal network: a number, a list, or compas self-weight.
g::ThrustNetwork solveImported(const ComputeContext& ctx, const ForceDensitiesValue& fd) {
  const g::PolygonNetwork& net = *fd.network;
  const json& loads = ctx.param("loads");
  if (loads.is_object() && loads.contains("self_weight")) {
    if (loads.value("tributary", "compas") != "compas")
      throw std::runtime_error(
          "an imported network takes self-weight with \"tributary\": \"compas\"");
    return g::solve_polygon_self_weight(net, fd.densities, compasSelfWeight(ctx, loads));
  }
  return g::solve_polygon_network(net, fd.densities, importedFixedLoads(loads, net));
}

/// The solver params (`solver`, `height_tolerance`) as options.
g::HeightSolverOptions solverOptions(const ComputeContext& ctx) {
  g::HeightSolverOptions o;
  const std::string method = ctx.string("solver");
  o.method = method == "direct"      ? g::SolveMethod::direct
             : method == "multigrid" ? g::SolveMethod::multigrid
                                     : g::SolveMethod::automatic;
  o.height_tolerance = ctx.number("height_tolerance");
  return o;
}

/// --stats notes: which solver ran and what the kept solver spared.
void noteSolver(ComputeContext& ctx, const HeightSolverPool::Lease& lease,
                const g::ThrustNetwork& net) {
  using R = HeightSolverPool::Reuse;
  const bool mg = lease.solver().method() == g::SolveMethod::multigrid;
  ctx.note("solver", mg ? "multigrid" : "direct");
  ctx.note("reused", lease.reuse() == R::factorization ? (mg ? "multigrid setup" : "factorization")
                     : lease.reuse() == R::pattern     ? (mg ? "pattern" : "symbolic analysis")
                                                       : "nothing");
  if (mg) ctx.note("cg_iterations", net.cg_iterations);
}

/// Self-weight on a triangulated network: one-ring 3D areas, or RhinoVAULT's (compas).
g::ThrustNetwork solveSelfWeight(ComputeContext& ctx, const ForceDensitiesValue& fd) {
  const g::PowerDiagram& d = fd.dual->diagram;
  const json& loads = ctx.param("loads");
  if (!loads["self_weight"].contains("thickness"))
    throw std::runtime_error("self_weight on a triangulation needs a thickness");
  const g::PolygonSelfWeight o = compasSelfWeight(ctx, loads);
  if (loads.value("tributary", "one_ring") == "compas") {
    g::ThrustNetwork net = g::solve_polygon_self_weight(
        g::polygon_network_from(d, fd.densities, o.thickness), fd.densities, o);
    net.faces = d.triangulation.faces;
    net.power_cell_areas = d.cell_areas;
    for (int h : d.triangulation.hidden)
      net.hidden[h] = true;
    return net;
  }
  g::SelfWeightOptions s;
  s.thickness = o.thickness;
  s.density = o.density;
  s.max_iterations = o.max_iterations;
  s.tolerance = o.tolerance;
  s.solver = solverOptions(ctx);
  const HeightSolverPool::Lease lease = HeightSolverPool::instance().acquire(
      d.topology, g::fixed_vertices(d), fd.densities, s.solver);
  g::ThrustNetwork net = g::solve_self_weight(d, fd.densities, s, lease.solver());
  noteSolver(ctx, lease, net);
  return net;
}

/// Per-vertex loads from the `loads` input (ODTRemesh's step (e)), which replaces the param.
const std::vector<double>& inputLoads(const ComputeContext& ctx, const ForceDensitiesValue& fd) {
  const std::vector<double>& F = ctx.input<NumberListValue>("loads").values;
  const std::size_t n =
      fd.dual ? fd.dual->diagram.triangulation.points.size() : fd.network->vertices.size();
  if (F.size() != n)
    throw std::runtime_error("input loads has " + std::to_string(F.size()) + " values for " +
                             std::to_string(n) + " vertices");
  requireDownwardLoads(F,
                       fd.dual ? fd.dual->diagram.triangulation.points : g::VertexData<g::Point2>{},
                       "input loads");
  return F;
}

/// A Loads model resolved on the network the densities belong to.
struct Resolved {
  g::VertexData<g::Point2> points;
  std::vector<g::Face> faces;
  g::VertexData<bool> excluded, fixed;
  g::ResolvedLoads loads;
  g::LoadMesh mesh() const {
    g::LoadMesh m;
    m.points = &points;
    m.faces = &faces;
    m.excluded = &excluded;
    return m;
  }
};

/// The `loads` input as a model, or null when it is a per-vertex list (ODTRemesh).
const LoadsValue* inputModel(const ComputeContext& ctx) {
  if (!ctx.hasInput("loads")) return nullptr;
  const ValuePtr v = ctx.inputValue("loads");
  if (auto m = dynamic_cast<const LoadsValue*>(v.get())) return m;
  if (dynamic_cast<const NumberListValue*>(v.get())) return nullptr;
  throw std::runtime_error(
      "input loads must be Loads (a Loads node) or a NumberList (one load "
      "per vertex), not " +
      std::string(v->typeName()));
}

/// Solves for a Loads model and/or a target rise (the general path).
g::ThrustNetwork solveModel(ComputeContext& ctx, const ForceDensitiesValue& fd,
                            const LoadsValue* model) {
  const json& loads = ctx.param("loads");
  auto res = std::make_shared<Resolved>();
  const g::PowerDiagram* d = fd.dual ? &fd.dual->diagram : nullptr;
  if (d) {
    res->points = d->triangulation.points;
    res->faces = d->topology.faces;
    res->excluded = d->topology.isolated;
    res->fixed = g::fixed_vertices(*d);
  } else {
    for (const g::Point3& v : fd.network->vertices)
      res->points.push_back(v.head<2>());
    res->faces = g::loaded_triangles(*fd.network);
    res->excluded.assign(res->points.size(), false);
    res->fixed = fd.network->supported;
  }
  g::HeightLoads F;
  bool constant = true;
  if (model) {
    g::LoadMesh m = res->mesh();
    if (d) m.cell_areas = &d->cell_areas;
    m.fixed = &res->fixed;
    try {
      res->loads = g::resolve_loads(model->model, m);
    } catch (const g::GeometryError& e) {
      throw std::runtime_error(std::string("input loads: ") + e.what());
    }
    constant = !res->loads.depends_on_heights;
    F = [res](const g::VertexData<double>& z) {
      return g::evaluate_loads(res->loads, res->mesh(), z);
    };
  } else if (ctx.hasInput("loads")) {
    const g::VertexData<double> fixed = inputLoads(ctx, fd);
    F = [fixed](const g::VertexData<double>&) { return fixed; };
  } else if (loads.is_object() && loads.contains("self_weight")) {
    if (!loads["self_weight"].contains("thickness") && d)
      throw std::runtime_error("self_weight on a triangulation needs a thickness");
    const g::PolygonSelfWeight o = compasSelfWeight(ctx, loads);
    if (!d || loads.value("tributary", "one_ring") == "compas") {
      const g::PolygonNetwork net =
          d ? g::polygon_network_from(*d, fd.densities, o.thickness) : *fd.network;
      g::ThrustNetwork out = g::solve_polygon_self_weight(
          net, fd.densities, o, heightTarget(ctx, net.vertices, net.supported));
      if (d) {
        out.faces = d->triangulation.faces;
        out.power_cell_areas = d->cell_areas;
        for (int h : d->triangulation.hidden)
          out.hidden[h] = true;
      }
      return out;
    }
    const double tr = o.thickness * o.density;
    F = [res, tr](const g::VertexData<double>& z) {
      g::VertexData<double> A = g::surface_tributary_areas(res->points, res->faces, z);
      for (std::size_t i = 0; i < A.size(); ++i)
        A[i] = res->excluded[i] ? 0.0 : tr * A[i];
      return A;
    };
    constant = false;
  } else {
    const g::VertexData<double> fixed =
        d ? fixedLoads(loads, *d, "loads") : importedFixedLoads(loads, *fd.network);
    F = [fixed](const g::VertexData<double>&) { return fixed; };
  }
  const g::LoadFixedPointOptions fp = fixedPointOptions(ctx);
  if (!d) {
    g::VertexData<g::Point3> p = fd.network->vertices;
    return g::solve_polygon_loaded(*fd.network, fd.densities, F, constant,
                                   heightTarget(ctx, p, res->fixed), fp);
  }
  g::VertexData<g::Point3> p(res->points.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = g::Point3(res->points[i].x(), res->points[i].y(), 0);
  const HeightSolverPool::Lease lease = HeightSolverPool::instance().acquire(
      d->topology, res->fixed, fd.densities, solverOptions(ctx));
  g::ThrustNetwork net = g::solve_loaded(*d, fd.densities, F, constant,
                                         heightTarget(ctx, p, res->fixed), fp, lease.solver());
  noteSolver(ctx, lease, net);
  return net;
}

bool hasTarget(const ComputeContext& ctx) {
  return ctx.number("target_rise") > 0 || ctx.hasParam("target_z");
}

void compute(ComputeContext& ctx) {
  auto densities = ctx.inputShared<ForceDensitiesValue>("densities");
  auto value = std::make_shared<NetworkValue>();
  value->densities = densities;
  const json& loads = ctx.param("loads");
  const LoadsValue* model = inputModel(ctx);
  const bool loadsInput = ctx.hasInput("loads");
  if (model || hasTarget(ctx)) {
    value->network = solveModel(ctx, *densities, model);
  } else if (!densities->dual) {
    value->network = loadsInput
                         ? g::solve_polygon_network(*densities->network, densities->densities,
                                                    inputLoads(ctx, *densities))
                         : solveImported(ctx, *densities);
  } else if (!loadsInput && loads.is_object() && loads.contains("self_weight")) {
    value->network = solveSelfWeight(ctx, *densities);
  } else {
    const g::PowerDiagram& d = densities->dual->diagram;
    const g::VertexData<double> F =
        loadsInput ? inputLoads(ctx, *densities) : fixedLoads(loads, d, "loads");
    // a kept solver on the same connectivity skips the symbolic analysis, and with the same
    // force densities the factorization too (height_solver_pool.hpp)
    const HeightSolverPool::Lease lease = HeightSolverPool::instance().acquire(
        d.topology, g::fixed_vertices(d), densities->densities, solverOptions(ctx));
    value->network = g::solve_heights(d, densities->densities, F, lease.solver());
    noteSolver(ctx, lease, value->network);
  }
  ctx.setOutput("network", value);
}

}  // namespace

NodeType heightSolveNode() {
  NodeType t;
  t.name = "HeightSolve";
  t.version = 1;
  t.summary = "Heights from vertical equilibrium: sum_j r_ij (z_i − z_j) = F_i at free vertices.";
  t.doc =
      "Solves the sparse SPD system of vertical equilibrium (paper Eq. 2; loads F_i ≥ 0 point "
      "down, so positive loads give a vault standing above its supports). Supports stay at "
      "their `support_z`. Units: m, kN, force densities kN/m (docs/conventions.md).\n\n"
      "Loads come best from a Loads node linked to the `loads` input (self-weight from a "
      "thickness and a density, recomputed on the 3D surface as the heights change; plan and "
      "surface pressures; fill; point loads; load cases with factors; or the paper's load per "
      "power-cell area). Height-dependent loads are solved as a fixed point z = solve(F(z)) "
      "with Anderson acceleration (`max_iterations`, `tolerance`); when none exists (the force "
      "diagram is too weak for the load) the error says by how much to scale the force "
      "densities.\n\n"
      "`target_rise` (m) or `target_z` ({\"z\": m, \"vertex\": i} or {\"z\": m, \"at\": [x, "
      "y]}) scale all force densities by the one factor λ that reaches that rise (max z − "
      "lowest support) or that height, exactly (to round-off), with height-dependent loads "
      "too (λ and z solved together: z = z_h + L⁻¹F(z)/λ); the network reports `lambda`, its "
      "force densities are λ·r and `scaled_weights` give the force diagram scaled by λ (Φ → "
      "λΦ). An unreachable target (below the supports' own rise, or no load) is an error.\n\n"
      "The older `loads` param (kept for existing graphs): a number (every free vertex), a list "
      "(one per vertex), "
      "`{\"per_power_cell_area\": c}` (F_i = c·A_i), `{\"pressure\": f, \"area\": \"primal\"}` "
      "(F_i = f(p_i)·one-ring area/3, f a number or expression in x, y), an expression in x, y "
      "(F_i = f(p_i)) or `{\"self_weight\": "
      "{\"thickness\": t, \"density\": ρ}}` (t·ρ·tributary 3D area, iterated to a fixed point "
      "with the symbolic factorization kept; `max_iterations`, `tolerance`). With "
      "`\"tributary\": \"compas\"` the tributary areas are RhinoVAULT's (for each vertex u, a "
      "quarter of |(p_v − p_u) × (c_f − p_u)| per edge (u, v) and loaded face f beside it).\n\n"
      "Force densities from ImportNetwork (any polygonal network) take a number, a list, or "
      "`{\"self_weight\": {\"density\": ρ}, \"tributary\": \"compas\"}` with the network's own "
      "thickness t (or a `thickness` for all); supports stay at their stored z.\n\n"
      "The network lists 3D vertices, faces, edges with r_e, axial forces r_e·|3D edge|, "
      "loads, support reactions (upward, `reactions`) and their 3D vectors (`reaction_vectors`: "
      "horizontal Σ_j r_sj (p_j − p_s), pointing into the vault, and vertical), the support "
      "loops (supports joined by edges: vertices, total thrust Σ|H_s|, resultant), the units "
      "and the residual (max, rms); the SVG draws the network in an axonometric view with the 3D "
      "reactions as arrows. A free "
      "vertex with no path to a "
      "support, tension that makes the system indefinite, or non-finite data (in the loads or in "
      "any result, e.g. axial forces that overflow) is an error. So is a negative load in any "
      "form — a number, a list, an expression, `per_power_cell_area`, `pressure` or the "
      "`loads` input: loads point down. `max_iterations` and `tolerance` apply to self-weight "
      "loads only; giving them with other loads is an error.\n\n"
      "Solver: sparse LDLT up to 40,000 free vertices, multigrid-preconditioned CG (all cores) "
      "above. The solver is kept for the next evaluation: on the same connectivity and "
      "supports only the numeric factorization runs again, and with the same force densities "
      "(new loads only) nothing but the solve; results are the same bytes as a fresh solve. "
      "`--stats` notes which solver ran and what was reused.";
  t.inputs = {
      {"densities", "ForceDensities", true, "force densities (carry diagram and triangulation)"},
      {"loads", "Any", false,
       "Loads (a Loads node: physical loads in kN) or a NumberList (per-vertex loads in kN, e.g. "
       "ODTRemesh's remapped loads); when connected it replaces the `loads` param"}};
  t.outputs = {{"network", "ThrustNetwork", true, "the 3D thrust network"}};
  ParamSpec loads = makeParam("loads", ParamKind::Json, json{{"per_power_cell_area", 1.0}},
                              "the vertical loads (see above)");
  loads.check = checkLoads;
  ParamSpec iterations = makeParam("max_iterations", ParamKind::Integer, 100,
                                   "self-weight: fixed-point iterations at most");
  iterations.min = 1;
  iterations.max = kMaxIterations;
  ParamSpec tolerance = makeParam("tolerance", ParamKind::Number, 1e-10,
                                  "self-weight: stop when max |ΔF| <= tolerance · max |F|");
  tolerance.min = 0;
  ParamSpec solver = makeParam("solver", ParamKind::Enum, "auto",
                               "auto (direct up to 40,000 free vertices, multigrid above), "
                               "direct (sparse LDLT) or multigrid (AMG-preconditioned CG)");
  solver.choices = {"auto", "direct", "multigrid"};
  ParamSpec heightTolerance =
      makeParam("height_tolerance", ParamKind::Number, 1e-9,
                "multigrid: stop at an estimated max height error of this times max |z| "
                "(0: iterate to a 1e-10 relative residual)");
  heightTolerance.min = 0;
  iterations.usedOnlyWith = tolerance.usedOnlyWith = ParamSpec::Use{
      "self-weight loads ({\"self_weight\": ...}, or a Loads input) or a target",
      [](const json& params) {
        auto it = params.find("loads");
        return it == params.end() || (it->is_object() && it->contains("self_weight")) ||
               params.value("target_rise", 0.0) > 0 ||
               (params.contains("target_z") && !params["target_z"].is_null());
      }};
  ParamSpec targetRise =
      makeParam("target_rise", ParamKind::Number, 0.0,
                "scale all force densities by the one λ that gives this rise (m; max z − lowest "
                "support); 0: no target");
  targetRise.min = 0;
  ParamSpec targetZ = makeParam("target_z", ParamKind::Json, nullptr,
                                "scale all force densities by the one λ that puts a vertex at a "
                                "height: {\"z\": m, \"vertex\": i} or {\"z\": m, \"at\": [x, y]} "
                                "(the free vertex nearest (x, y))");
  targetZ.check = checkTargetZ;
  t.params = {loads, iterations, tolerance, solver, heightTolerance, targetRise, targetZ};
  using N = NetworkValue;
  auto m = [](std::string name, std::string doc, auto f) {
    return makeMetric<N>(std::move(name), "network", std::move(doc),
                         [f](const N& v) { return f(g::network_metrics(v.network)); });
  };
  t.metrics = {
      m("max_height", "largest z", [](const g::NetworkMetrics& x) { return x.max_height; }),
      m("min_height", "smallest z", [](const g::NetworkMetrics& x) { return x.min_height; }),
      m("mean_height", "mean z over non-hidden vertices",
        [](const g::NetworkMetrics& x) { return x.mean_height; }),
      m("rise", "max z minus the lowest support",
        [](const g::NetworkMetrics& x) { return x.rise; }),
      m("span", "larger side of the xy bounding box",
        [](const g::NetworkMetrics& x) { return x.span; }),
      m("total_load", "sum of the loads F_i",
        [](const g::NetworkMetrics& x) { return x.total_load; }),
      m("total_reaction", "sum of the support reactions",
        [](const g::NetworkMetrics& x) { return x.total_reaction; }),
      m("horizontal_thrust", "sum over supports of |sum_j r_sj (p_j - p_s)|",
        [](const g::NetworkMetrics& x) { return x.horizontal_thrust; }),
      m("max_axial_force", "largest |r_e| * |3D edge|",
        [](const g::NetworkMetrics& x) { return x.max_axial_force; }),
      m("volume", "volume between the surface and z = 0 (faces' xy area times mean height)",
        [](const g::NetworkMetrics& x) { return x.volume; }),
      m("load_path", "sum over edges of |axial force| * |3D edge| (= sum |r_e| |e|^2)",
        [](const g::NetworkMetrics& x) { return x.load_path; }),
      m("hidden", "number of hidden vertices", [](const g::NetworkMetrics& x) { return x.hidden; }),
      makeMetric<N>("residual_max", "network", "max vertical equilibrium residual",
                    [](const N& v) { return v.network.residual_max; }),
      makeMetric<N>("residual_rms", "network", "rms vertical equilibrium residual",
                    [](const N& v) { return v.network.residual_rms; }),
      makeMetric<N>("iterations", "network", "self-weight fixed-point iterations",
                    [](const N& v) { return v.network.iterations; }),
      makeMetric<N>("lambda", "network",
                    "the factor on all force densities (target_rise / target_z; 1 otherwise)",
                    [](const N& v) { return v.network.lambda; }),
      m("max_horizontal_reaction", "largest |horizontal reaction| of a support (kN)",
        [](const g::NetworkMetrics& x) { return x.max_horizontal_reaction; }),
      m("max_loop_thrust", "largest total thrust sum |H_s| of a support loop (kN)",
        [](const g::NetworkMetrics& x) { return x.max_loop_thrust; }),
  };
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
