// Load models resolved on a mesh and evaluated for heights (see load_model.hpp).
#include "geometry/loads/load_model.hpp"

#include <memory>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/input/expression.hpp"
#include "geometry/loads/half_sqrt_thirds.hpp"

namespace vaultgraph::geometry {

VertexData<double> ScalarField::at(const VertexData<Point2>& points,
                                   const std::string& what) const {
  if (function) {
    VertexData<double> out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!std::isfinite(out[i] = function(points[i])))
        throw GeometryError(what + " (" + function_name + ") is not finite at vertex " +
                            std::to_string(i) + " " + format_point(points[i]));
    return out;
  }
  if (!values.empty()) {
    if (values.size() != points.size())
      throw GeometryError(what + " has " + std::to_string(values.size()) + " values for " +
                          std::to_string(points.size()) + " vertices");
    return values;
  }
  if (!expression.empty()) {
    try {
      return evaluate(Expression(expression), points);
    } catch (const GeometryError& e) {
      throw GeometryError(what + ": " + e.what());
    }
  }
  return VertexData<double>(points.size(), constant);
}

bool LoadModel::depends_on_heights() const {
  for (const LoadCase& c : cases)
    if ((!c.thickness.is_zero() && c.density != 0) || !c.surface_pressure.is_zero() ||
        c.fill_density != 0)
      return true;
  return false;
}

bool LoadModel::uses_compas_tributary() const {
  for (const LoadCase& c : cases)
    if (c.compas_tributary) return true;
  return false;
}

bool LoadModel::needs_power_cells() const {
  for (const LoadCase& c : cases)
    if (c.per_power_cell_area != 0) return true;
  return false;
}

VertexData<double> plan_tributary_areas(const VertexData<Point2>& p,
                                        const std::vector<Face>& faces) {
  VertexData<double> A(p.size(), 0.0);
  for (const Face& f : faces) {
    const Point2 a = p[f[1]] - p[f[0]], b = p[f[2]] - p[f[0]];
    const double area = 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
    for (int v : f)
      A[v] += area / 3.0;
  }
  return A;
}

VertexData<double> surface_tributary_areas(const VertexData<Point2>& p,
                                           const std::vector<Face>& faces,
                                           const VertexData<double>& z) {
  // Three passes: every face's |n|^2 (n = (b - a) x (c - a), the same expression as the
  // norm's), then 0.5 sqrt(|n|^2) / 3 over the contiguous array (half_sqrt_thirds: several
  // faces an instruction, each correctly rounded, so the same bits as 0.5 |n| / 3 face by
  // face), then the sums in face order. In one pass each face's sqrt and
  // division sat between the loads and stores of A at vertices the next faces share.
  std::vector<double> third(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Face& f = faces[i];
    const Point3 a(p[f[0]].x(), p[f[0]].y(), z[f[0]]);
    const Point3 b(p[f[1]].x(), p[f[1]].y(), z[f[1]]);
    const Point3 c(p[f[2]].x(), p[f[2]].y(), z[f[2]]);
    third[i] = (b - a).cross(c - a).squaredNorm();
  }
  half_sqrt_thirds(third.data(), third.size());
  VertexData<double> A(p.size(), 0.0);
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int v : faces[i])
      A[v] += third[i];
  return A;
}

VertexData<double> surface_tributary_areas_derivative(const VertexData<Point2>& p,
                                                      const std::vector<Face>& faces,
                                                      const VertexData<double>& z,
                                                      const VertexData<double>& dz) {
  return SurfaceAreaJacobian(p, faces, z).apply(dz);
}

SurfaceAreaJacobian::SurfaceAreaJacobian(const VertexData<Point2>& p,
                                         const std::vector<Face>& faces,
                                         const VertexData<double>& z)
    : faces_(&faces),
      num_vertices_(p.size()),
      coefficients_(faces.size()),
      degenerate_(faces.size(), 0) {
  const Point3 ez = Point3::UnitZ();
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Face& f = faces[i];
    Point3 q[3];
    for (int k = 0; k < 3; ++k)
      q[k] = Point3(p[f[k]].x(), p[f[k]].y(), z[f[k]]);
    const Point3 normal = (q[1] - q[0]).cross(q[2] - q[0]);
    const double twice_area = normal.norm();
    degenerate_[i] = twice_area == 0;
    if (degenerate_[i]) continue;
    for (int k = 0; k < 3; ++k)  // da/dz_k = n . (e_z x (p_{k+1} - p_{k-1})) / (2 |n|)
      coefficients_[i][k] =
          normal.dot(ez.cross(q[(k + 1) % 3] - q[(k + 2) % 3])) / (2 * twice_area);
  }
}

VertexData<double> SurfaceAreaJacobian::apply(const VertexData<double>& dz) const {
  VertexData<double> dA(num_vertices_, 0.0);
  for (std::size_t i = 0; i < faces_->size(); ++i) {
    if (degenerate_[i]) continue;
    const Face& f = (*faces_)[i];
    double da = 0;  // sum_k da/dz_k dz_k
    for (int k = 0; k < 3; ++k)
      da += coefficients_[i][k] * dz[f[k]];
    for (int v : f)
      dA[v] += da / 3.0;
  }
  return dA;
}

namespace {

std::string caseName(std::size_t k) {
  return "load case " + std::to_string(k);
}

void requireNonNegative(const VertexData<double>& f, const VertexData<Point2>& p,
                        const std::string& what) {
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!(f[i] >= 0) || !std::isfinite(f[i]))
      throw GeometryError(what + " at vertex " + std::to_string(i) + " " + format_point(p[i]) +
                          " is " + std::to_string(f[i]) +
                          ": it must be finite and >= 0 (loads point down)");
}

/// P at (x, y) split by barycentric weights over the face containing it (closest face when on
/// no face within round-off: throws).
void addPointLoad(VertexData<double>& C, const PointLoad& P, const LoadMesh& m,
                  const std::string& what) {
  const auto& p = *m.points;
  if (P.vertex >= 0) {
    if (std::size_t(P.vertex) >= p.size())
      throw GeometryError(what + ": vertex " + std::to_string(P.vertex) + " is not a vertex (0.." +
                          std::to_string(p.size() - 1) + ")");
    C[P.vertex] += P.force;
    return;
  }
  for (const Face& f : *m.faces) {
    const Point2 a = p[f[0]], b = p[f[1]], c = p[f[2]];
    const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (det == 0) continue;
    const Point2 q = P.at - a;
    const double l1 = (q.x() * (c - a).y() - q.y() * (c - a).x()) / det;
    const double l2 = ((b - a).x() * q.y() - (b - a).y() * q.x()) / det;
    const double l0 = 1 - l1 - l2, eps = -1e-12;
    if (l0 >= eps && l1 >= eps && l2 >= eps) {
      C[f[0]] += std::max(l0, 0.0) * P.force;
      C[f[1]] += std::max(l1, 0.0) * P.force;
      C[f[2]] += std::max(l2, 0.0) * P.force;
      return;
    }
  }
  throw GeometryError(what + ": " + format_point(P.at) + " is outside the plan (on no face)");
}

}  // namespace

ResolvedLoads resolve_loads(const LoadModel& model, const LoadMesh& m) {
  const auto& p = *m.points;
  const std::size_t n = p.size();
  ResolvedLoads out;
  out.constant.assign(n, 0.0);
  out.surface.assign(n, 0.0);
  out.fill.assign(n, 0.0);
  out.fill_level.assign(n, 0.0);
  out.depends_on_heights = model.depends_on_heights();
  const VertexData<double> plan = plan_tributary_areas(p, *m.faces);
  bool fillSeen = false;
  for (std::size_t k = 0; k < model.cases.size(); ++k) {
    const LoadCase& c = model.cases[k];
    const std::string name = caseName(k);
    if (!(c.factor >= 0) || !std::isfinite(c.factor))
      throw GeometryError(name + ": factor must be finite and >= 0 (loads point down)");
    if (!c.thickness.is_zero() && c.density != 0) {
      const VertexData<double> t = c.thickness.at(p, name + " thickness");
      requireNonNegative(t, p, name + " thickness");
      for (std::size_t i = 0; i < n; ++i)
        out.surface[i] += c.factor * c.density * t[i];
    }
    if (!c.surface_pressure.is_zero()) {
      const VertexData<double> q = c.surface_pressure.at(p, name + " surface_pressure");
      requireNonNegative(q, p, name + " surface_pressure");
      for (std::size_t i = 0; i < n; ++i)
        out.surface[i] += c.factor * q[i];
    }
    if (!c.plan_pressure.is_zero()) {
      const VertexData<double> q = c.plan_pressure.at(p, name + " plan_pressure");
      requireNonNegative(q, p, name + " plan_pressure");
      for (std::size_t i = 0; i < n; ++i)
        out.constant[i] += c.factor * q[i] * plan[i];
    }
    if (c.fill_density != 0) {
      if (fillSeen) throw GeometryError(name + ": only one load case may have a fill (one level)");
      fillSeen = true;
      for (std::size_t i = 0; i < n; ++i) {
        out.fill[i] = c.factor * c.fill_density * plan[i];
        out.fill_level[i] = c.fill_level;
      }
    }
    for (std::size_t j = 0; j < c.point_loads.size(); ++j) {
      const PointLoad& P = c.point_loads[j];
      PointLoad scaled = P;
      scaled.force *= c.factor;
      addPointLoad(out.constant, scaled, m, name + " point load " + std::to_string(j));
    }
    if (c.per_power_cell_area != 0) {
      if (!m.cell_areas)
        throw GeometryError(name +
                            ": per_power_cell_area loads need a power diagram; an imported "
                            "network takes self-weight, pressures, fill and point loads");
      for (std::size_t i = 0; i < n; ++i)
        if (!(m.fixed && (*m.fixed)[i]))
          out.constant[i] += c.factor * c.per_power_cell_area * (*m.cell_areas)[i];
    }
    if (c.compas_tributary)
      throw GeometryError(name +
                          ": self-weight with compas tributary areas is solved on the polygon "
                          "network, not resolved per vertex");
    if (!c.per_vertex.is_zero()) {
      // a number loads the free vertices (supports carry nothing); a list or an expression
      // gives every vertex its value
      const bool everywhere = !c.per_vertex.values.empty() || !c.per_vertex.expression.empty();
      const VertexData<double> f = c.per_vertex.at(p, name + " per_vertex");
      requireNonNegative(f, p, name + " per_vertex");
      for (std::size_t i = 0; i < n; ++i)
        if (everywhere || !(m.fixed && (*m.fixed)[i])) out.constant[i] += c.factor * f[i];
    }
  }
  if (m.excluded)
    for (std::size_t i = 0; i < n; ++i)
      if ((*m.excluded)[i]) out.constant[i] = out.surface[i] = out.fill[i] = 0;
  // round-off below zero (power-cell areas) is no upward load: at most 1e-9 max |C|
  double largest = 0;
  for (double f : out.constant)
    largest = std::max(largest, std::fabs(f));
  for (std::size_t i = 0; i < n; ++i)
    if (!(out.constant[i] >= -1e-9 * largest) || !std::isfinite(out.constant[i]))
      throw GeometryError("the load at vertex " + std::to_string(i) + " " + format_point(p[i]) +
                          " is " + std::to_string(out.constant[i]) +
                          ": loads must be finite and >= 0 (they point down)");
  return out;
}

VertexData<double> evaluate_loads(const ResolvedLoads& L, const LoadMesh& m,
                                  const VertexData<double>& z) {
  VertexData<double> F = L.constant;
  if (!L.depends_on_heights) return F;
  const VertexData<double> A3 = surface_tributary_areas(*m.points, *m.faces, z);
  for (std::size_t i = 0; i < F.size(); ++i)
    F[i] += L.surface[i] * A3[i] + L.fill[i] * std::max(0.0, L.fill_level[i] - z[i]);
  return F;
}

}  // namespace vaultgraph::geometry

namespace vaultgraph::geometry {

VertexData<double> loads_derivative(const ResolvedLoads& L, const LoadMesh& m,
                                    const VertexData<double>& z, const VertexData<double>& dz) {
  return loads_jacobian(L, m, z)(dz);
}

std::function<VertexData<double>(const VertexData<double>&)> loads_jacobian(
    const ResolvedLoads& L, const LoadMesh& m, const VertexData<double>& z) {
  if (!L.depends_on_heights)
    return
        [n = L.constant.size()](const VertexData<double>&) { return VertexData<double>(n, 0.0); };
  auto area = std::make_shared<const SurfaceAreaJacobian>(*m.points, *m.faces, z);
  return [&L, area, z](const VertexData<double>& dz) {
    const VertexData<double> dA3 = area->apply(dz);
    VertexData<double> dF(L.constant.size(), 0.0);
    for (std::size_t i = 0; i < dF.size(); ++i)
      dF[i] = L.surface[i] * dA3[i] - (L.fill_level[i] - z[i] > 0 ? L.fill[i] * dz[i] : 0.0);
    return dF;
  };
}

}  // namespace vaultgraph::geometry
