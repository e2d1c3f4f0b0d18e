// QPEdit: weight editing with the connectivity kept (paper Sec. 5, Eq. 15): the closest
// weights to the desired ones with *1_e >= eps on every interior edge and the unsupported
// segments' plane constraints.
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "geometry/processing/qp_edit.hpp"
#include "processing_params.hpp"
#include "qp_editor_pool.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

std::string checkSegments(const json& v) {
  if (!v.is_array()) return "must be a list of {\"segment\": k, \"a\": a, \"b\": b}";
  for (const json& s : v)
    if (!s.is_object() || !s.contains("segment") || !s["segment"].is_number_integer() ||
        !s.contains("a") || !s["a"].is_number() || !s.contains("b") || !s["b"].is_number())
      return "every entry needs an integer segment and numbers a, b";
  return "";
}

std::string checkIndices(const json& v) {
  if (!v.is_array()) return "must be a list of vertex indices";
  for (const json& i : v)
    if (!i.is_number_integer() || i.get<long long>() < 0) return "indices must be integers >= 0";
  return "";
}

void compute(ComputeContext& ctx) {
  const auto& tri = ctx.input<TriangulationValue>("triangulation");
  const auto& w = ctx.input<WeightsValue>("weights");
  const g::Triangulation& t = tri.triangulation;
  const std::size_t n = t.points.size();
  if (w.weights.size() != n)
    throw std::runtime_error("weights has " + std::to_string(w.weights.size()) + " values for " +
                             std::to_string(n) + " vertices");
  g::QpEditOptions o;
  o.epsilon = ctx.number("epsilon");
  o.free_offsets = ctx.flag("free_offsets");
  if (ctx.hasParam("fixed")) {
    o.fixed.assign(n, false);
    for (const json& i : ctx.param("fixed")) {
      const auto v = i.get<std::size_t>();
      if (v >= n)
        throw std::runtime_error("fixed vertex " + std::to_string(v) + " does not exist (" +
                                 std::to_string(n) + " vertices)");
      o.fixed[v] = true;
    }
  }
  if (ctx.hasParam("segments"))
    for (const json& s : ctx.param("segments"))
      o.segments.push_back({s["segment"].get<int>(), s["a"].get<double>(), s["b"].get<double>()});
  // the diagram and the editor's set-up are kept for the next evaluation of this
  // triangulation (qp_editor_pool.hpp); the result does not depend on what was kept
  const QpEditorPool::Lease lease = QpEditorPool::instance().acquire(t, o);
  ctx.note("reused", lease.reused() ? "diagram and QP set-up" : "nothing");
  g::QpEditResult r = lease.editor().solve(w.weights);
  // the path the solver took (a warm start from the kept editor's previous answer, or cold);
  // the answer's bits do not depend on it, the path statistics below do
  json solver = qpStatsJson(r.qp, "m^2");
  solver["warm_start"] = r.qp.method == "schur-active-set" || r.qp.schur_steps > 0;
  solver["schur_steps"] = r.qp.schur_steps;
  json active = json::array();
  for (const g::Edge& e : r.active_edges)
    active.push_back({e[0], e[1]});
  auto out = std::make_shared<TriangulationValue>();
  out->triangulation = std::move(r.triangulation);
  ctx.setOutput("triangulation", out);
  ctx.setOutput(
      "report",
      std::make_shared<RecordValue>(json{
          {"feasible_as_asked", r.as_asked},
          {"max_change", r.max_change},
          {"min_star", r.min_star},
          {"active_edges", active},
          {"active_count", r.active_edges.size()},
          {"active_hidden", r.active_hidden},
          {"segment_offsets", r.h},
          // objective sum (w - w_hat)^2 (m^4)
          {"solver", solver},
          {"units", {{"max_change", "m^2"}, {"min_star", "kN/m"}, {"segment_offsets", "kN m"}}}}));
}

}  // namespace

NodeType qpEditNode() {
  NodeType t;
  t.name = "QPEdit";
  t.version = 1;
  t.summary = "Closest weights to the desired ones that keep the connectivity (Eq. 15).";
  t.doc =
      "Solves min Σ(w_i − ŵ_i)² + Σ(h_k − ĥ_k)² subject to ⋆1_e(w) ≥ `epsilon` on every "
      "interior edge of the input triangulation (⋆1 is affine in w for fixed connectivity, "
      "Eq. 5), the plane constraints of every unsupported segment k, (|p_i|² − w_i)/2 = "
      "a_k x_i + b_k y_i + h_k, with (a_k, b_k) the current dual vertex or the one given in "
      "`segments` (Fig. 10) and h_k a variable penalized towards its current value "
      "(`free_offsets`, else fixed), `fixed` vertices held at ŵ (sharp features, Fig. 11), and "
      "hidden vertices kept hidden. The output has the input's faces and the new weights.\n\n"
      "The report says whether the edit was feasible as asked (nothing corrected), the "
      "largest correction, the active edges (⋆1 = ε) and solver statistics. An infeasible "
      "problem is an error naming the kinds of rows of its Farkas certificate. Solver: on a "
      "re-evaluation with the same triangulation (a weight slider) the kept editor starts "
      "from the previous answer's active set (a Schur-complement active-set method on a kept "
      "factorization: triangular solves per step); otherwise, or when that fails, a "
      "primal-dual active-set method on the n × n normal matrix (one symbolic "
      "factorization); when it cycles or stalls, a sparse interior point and the active-set "
      "method from its answer (exact); when that fails, the Goldfarb–Idnani dual active-set "
      "method, which cannot cycle and finishes exactly (up to 3000 variables; above, the "
      "interior point's own answer, ADMM if that failed too). Every path ends with the same "
      "solve from the active set it found: the weights and the report's values are a fresh "
      "run's bits, except the solver's path statistics (method, iteration and factorization "
      "counts, `warm_start`, `schur_steps`).";
  t.inputs = {{"triangulation", "Triangulation", true, "the current triangulation (kept)"},
              {"weights", "Weights", true, "the desired weights ŵ"}};
  t.outputs = {{"triangulation", "Triangulation", true, "same faces, edited weights"},
               {"report", "Record", true, "feasibility, active constraints, solver stats"}};
  ParamSpec eps = makeParam("epsilon", ParamKind::Number, 0.0, "lower bound of ⋆1_e");
  eps.min = 0;
  ParamSpec fixed =
      makeParam("fixed", ParamKind::Json, nullptr, "vertex indices whose weight is held at ŵ");
  fixed.check = checkIndices;
  ParamSpec segs = makeParam("segments", ParamKind::Json, nullptr,
                             "[{\"segment\": k, \"a\": a, \"b\": b}]: new segment dual vertices");
  segs.check = checkSegments;
  t.params = {eps, fixed, segs,
              makeParam("free_offsets", ParamKind::Bool, true,
                        "segment offsets h_k are variables (penalized), else fixed")};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
