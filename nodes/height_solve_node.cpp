// HeightSolve: the heights of the thrust network from vertical equilibrium (paper Eq. 2 with
// the signs of docs/conventions.md): every free vertex satisfies sum_j r_ij (z_i - z_j) = F_i,
// supports stay at their z. One sparse SPD solve (a fixed point of such solves for self-weight).
#include <limits>
#include <stdexcept>
#include <string>

#include "builtin_nodes.hpp"
#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/network_metrics.hpp"
#include "geometry/equilibrium/polygon_network.hpp"
#include "geometry/equilibrium/unreachable_target.hpp"
#include "height_solver_pool.hpp"
#include "iteration_progress.hpp"
#include "loads/loads_params.hpp"
#include "loads/loads_value.hpp"
#include "node_params.hpp"
#include "processing_params.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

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
  if (rise > 0 && hasZ) throw ParamError("target_z", "give target_rise or target_z, not both");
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

/// Defaults of `max_iterations` and `tolerance` (the params are null unless given).
constexpr int kDefaultIterations = 100;
constexpr double kDefaultTolerance = 1e-10;

int maxIterations(const ComputeContext& ctx) {
  return ctx.hasParam("max_iterations") ? int(ctx.integer("max_iterations")) : kDefaultIterations;
}
double fixedPointTolerance(const ComputeContext& ctx) {
  return ctx.hasParam("tolerance") ? ctx.number("tolerance") : kDefaultTolerance;
}

/// The fixed-point options from `max_iterations`, `tolerance`.
g::LoadFixedPointOptions fixedPointOptions(const ComputeContext& ctx) {
  g::LoadFixedPointOptions o;
  o.max_iterations = maxIterations(ctx);
  o.tolerance = fixedPointTolerance(ctx);
  return o;
}

/// Loads that do not depend on the heights take one solve (a target too: its λ is in closed
/// form), so `max_iterations` and `tolerance` cannot matter: giving one is an error at it.
void requireNoIterationParams(const ComputeContext& ctx, const std::string& loads) {
  for (const char* name : {"max_iterations", "tolerance"})
    if (ctx.hasParam(name))
      throw ParamError(name, std::string(name) +
                                 " is used only with loads that depend on the heights "
                                 "(self-weight, surface pressure, fill); " +
                                 loads +
                                 " do not (one solve, no iteration), so it would be ignored: "
                                 "remove it");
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
  ctx.note("iterations", net.iterations);
  ctx.note("solves", net.solves);
}

/// Per-vertex loads from a NumberList `loads` input (ODTRemesh's step (e)).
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

bool hasTarget(const ComputeContext& ctx) {
  return ctx.number("target_rise") > 0 || ctx.hasParam("target_z");
}

/// Fixed loads F without a target: one solve (kept solver on a power diagram).
g::ThrustNetwork solveFixed(ComputeContext& ctx, const ForceDensitiesValue& fd,
                            const g::VertexData<double>& F) {
  if (!fd.dual) return g::solve_polygon_network(*fd.network, fd.densities, F);
  const g::PowerDiagram& d = fd.dual->diagram;
  // a kept solver on the same connectivity skips the symbolic analysis, and with the same
  // force densities the factorization too (height_solver_pool.hpp)
  const HeightSolverPool::Lease lease = HeightSolverPool::instance().acquire(
      d.topology, g::fixed_vertices(d), fd.densities, solverOptions(ctx));
  g::ThrustNetwork net = g::solve_heights(d, fd.densities, F, lease.solver());
  noteSolver(ctx, lease, net);
  return net;
}

/// Self-weight with RhinoVAULT's tributary areas (Loads `tributary` compas): a case of its
/// own, solved on the polygon network (the power dual's triangulation as one, or the imported
/// network).
g::ThrustNetwork solveCompas(const ComputeContext& ctx, const ForceDensitiesValue& fd,
                             const g::LoadModel& model) {
  if (model.cases.size() != 1)
    throw std::runtime_error(
        "input loads: self-weight with tributary \"compas\" must be the only load case (it is "
        "solved with RhinoVAULT's areas; other loads cannot be added to it)");
  const g::LoadCase& c = model.cases.front();
  const g::PowerDiagram* d = fd.dual ? &fd.dual->diagram : nullptr;
  if (d && c.network_thickness)
    throw std::runtime_error(
        "input loads: thickness \"network\" needs an imported network; on a triangulation "
        "give the thickness as a number");
  g::PolygonSelfWeight o;
  o.density = c.factor * c.density;
  o.use_network_thickness = c.network_thickness;
  o.thickness = c.thickness.constant;
  o.max_iterations = maxIterations(ctx);
  o.tolerance = fixedPointTolerance(ctx);
  const g::PolygonNetwork net =
      d ? g::polygon_network_from(*d, fd.densities, o.thickness) : *fd.network;
  g::ThrustNetwork out =
      hasTarget(ctx) ? g::solve_polygon_self_weight(net, fd.densities, o,
                                                    heightTarget(ctx, net.vertices, net.supported))
                     : g::solve_polygon_self_weight(net, fd.densities, o);
  if (d) {
    out.faces = d->triangulation.faces;
    out.power_cell_areas = d->cell_areas;
    for (int h : d->triangulation.hidden)
      out.hidden[h] = true;
  }
  return out;
}

/// Solves for a load model or per-vertex loads (`list`), with or without a target rise.
/// Fixed loads without a target take one solve (solveFixed).
g::ThrustNetwork solveModel(ComputeContext& ctx, const ForceDensitiesValue& fd,
                            const g::LoadModel* model) {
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
      res->loads = g::resolve_loads(*model, m);
    } catch (const g::GeometryError& e) {
      throw std::runtime_error(std::string("input loads: ") + e.what());
    }
    constant = !res->loads.depends_on_heights;
    if (constant) requireNoIterationParams(ctx, "the input loads (Loads node)");
    if (constant && !hasTarget(ctx))
      return solveFixed(ctx, fd, g::evaluate_loads(res->loads, res->mesh(), {}));
    F = [res](const g::VertexData<double>& z) {
      return g::evaluate_loads(res->loads, res->mesh(), z);
    };
  } else {
    requireNoIterationParams(ctx, "per-vertex input loads (a NumberList)");
    const g::VertexData<double> fixed = inputLoads(ctx, fd);
    if (!hasTarget(ctx)) return solveFixed(ctx, fd, fixed);
    F = [fixed](const g::VertexData<double>&) { return fixed; };
  }
  g::LoadFixedPointOptions fp = fixedPointOptions(ctx);
  // loads that depend on the heights (self-weight, fill): F(z) is called once per
  // fixed-point solve, which is where progress is reported and a cancel stops the solve
  IterationProgress progress(ctx, fp.max_iterations);
  int solves = 0;
  if (!constant)
    F = [F = std::move(F), &progress, &solves](const g::VertexData<double>& z) {
      progress(solves++, "load fixed point");
      return F(z);
    };
  if (model && !constant)
    fp.loads_jacobian = [res](const g::VertexData<double>& z) {
      // the map refers to res's arrays: it keeps res alive
      return [res, J = g::loads_jacobian(res->loads, res->mesh(), z)](
                 const g::VertexData<double>& dz) { return J(dz); };
    };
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

/// The loads when no `loads` input is linked: the Loads node's default self-weight.
const g::LoadModel& defaultLoads() {
  static const g::LoadModel m{{defaultLoadCase()}};
  return m;
}

void compute(ComputeContext& ctx) {
  auto densities = ctx.inputShared<ForceDensitiesValue>("densities");
  auto value = std::make_shared<NetworkValue>();
  value->densities = densities;
  const LoadsValue* input = inputModel(ctx);
  const g::LoadModel* model = input                   ? &input->model
                              : ctx.hasInput("loads") ? nullptr
                                                      : &defaultLoads();
  try {
    value->network = model && model->uses_compas_tributary() ? solveCompas(ctx, *densities, *model)
                                                             : solveModel(ctx, *densities, model);
  } catch (const g::UnreachableTarget& e) {
    // located at the target the graph gives
    throw ParamError(ctx.hasParam("target_z") ? "target_z" : "target_rise", e.what());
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
      "Loads come from a Loads node linked to the `loads` input (self-weight from a thickness "
      "and a density, recomputed on the 3D surface as the heights change; plan and surface "
      "pressures; fill; point loads; load cases with factors; RhinoVAULT's tributary "
      "self-weight; or the paper's loads per power-cell area or per vertex), or from a "
      "NumberList (one load per vertex in kN, e.g. ODTRemesh's remapped loads). Without a "
      "`loads` input the load is the Loads node's default: the self-weight of 0.1 m of "
      "masonry at 20 kN/m³ (2 kN/m² of surface). Height-dependent loads are solved as a fixed "
      "point z = solve(F(z)) with Anderson acceleration, switching to Newton's method (GMRES "
      "on the loads' exact derivative) where Anderson contracts slowly, near the weakest force "
      "diagram that carries the load (`max_iterations`, `tolerance`; giving "
      "either with loads that do not depend on the heights, which take one solve, is an "
      "error at that param); when none exists (the force diagram is too weak for the load) the "
      "error says by how much to "
      "scale the force densities.\n\n"
      "`target_rise` (m) or `target_z` ({\"z\": m, \"vertex\": i} or {\"z\": m, \"at\": [x, "
      "y]}) scale all force densities by the one factor λ that reaches that rise (max z − "
      "lowest support) or that height, exactly (to round-off), with height-dependent loads "
      "too (λ and z solved together: z = z_h + L⁻¹F(z)/λ); the network reports `lambda`, its "
      "force densities are λ·r and `scaled_weights` give the force diagram scaled by λ (Φ → "
      "λΦ). An unreachable target (below the supports' own rise or a vertex's unloaded height, at "
      "a support, or no load) is an error located at `target_rise` / `target_z`.\n\n"
      "The `loads` param of earlier versions (a JSON mini-language of load forms) was removed: "
      "a graph that still gives it is an error that names the Loads node to write instead.\n\n"
      "Force densities from ImportNetwork (any polygonal network) take every load form that "
      "needs only the mesh (all but per power-cell area); supports stay at their stored z.\n\n"
      "The network lists 3D vertices, faces, edges with r_e, axial forces r_e·|3D edge|, "
      "loads, support reactions (upward, `reactions`) and their 3D vectors (`reaction_vectors`: "
      "horizontal Σ_j r_sj (p_j − p_s), pointing into the vault, and vertical), the support "
      "loops (supports joined by edges: vertices, total thrust Σ|H_s|, resultant), the units "
      "and the residual (max, rms); the SVG draws the network in an axonometric view with the 3D "
      "reactions as arrows. A free "
      "vertex with no path to a "
      "support, tension that makes the system indefinite, or non-finite data (in the loads or in "
      "any result, e.g. axial forces that overflow) is an error. So is a negative load in any "
      "form: loads point down.\n\n"
      "Solver: sparse LDLT up to 250,000 free vertices, multigrid-preconditioned CG (all cores) "
      "above. The solver is kept for the next evaluation: on the same connectivity and "
      "supports only the numeric factorization runs again, and with the same force densities "
      "(new loads only) nothing but the solve; results are the same bytes as a fresh solve. "
      "`--stats` notes which solver ran and what was reused.";
  t.inputs = {
      {"densities", "ForceDensities", true, "force densities (carry diagram and triangulation)"},
      {"loads", "Any", false,
       "Loads (a Loads node: loads in kN) or a NumberList (per-vertex loads in kN, e.g. "
       "ODTRemesh's remapped loads); default: self-weight of 0.1 m at 20 kN/m³"}};
  t.outputs = {{"network", "ThrustNetwork", true, "the 3D thrust network"}};
  ParamSpec loads = makeParam("loads", ParamKind::Json, nullptr,
                              "removed: link a Loads node to the `loads` input (giving it is an "
                              "error that names the Loads node to write)");
  loads.check = removedLoadsParam("the self-weight of 0.1 m at 20 kN/m^3");
  ParamSpec iterations = makeParam(
      "max_iterations", ParamKind::Integer, nullptr,
      "loads that depend on the heights: fixed-point iterations at most (default 100; an error "
      "with loads that do not)");
  iterations.min = 1;
  iterations.max = kMaxIterations;
  ParamSpec tolerance = makeParam(
      "tolerance", ParamKind::Number, nullptr,
      "loads that depend on the heights: stop when max |ΔF| <= tolerance · max |F| (default "
      "1e-10; an error with loads that do not)");
  tolerance.min = 0;
  ParamSpec solver = makeParam("solver", ParamKind::Enum, "auto",
                               "auto (direct up to 250,000 free vertices, multigrid above), "
                               "direct (sparse LDLT) or multigrid (AMG-preconditioned CG)");
  solver.choices = {"auto", "direct", "multigrid"};
  ParamSpec heightTolerance =
      makeParam("height_tolerance", ParamKind::Number, 1e-9,
                "multigrid: stop at an estimated max height error of this times max |z| "
                "(0: iterate to a 1e-10 relative residual)");
  heightTolerance.min = 0;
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
                         [f](const N& v) { return f(v.metrics()); });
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
