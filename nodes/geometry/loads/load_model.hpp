// Vertical loads of a thrust network as a model with units (issue 13 §1): a sum of load cases,
// each a factor times terms, resolved on one mesh into per-vertex coefficients and evaluated
// for the network's heights z. Units: lengths m, forces kN, densities kN/m^3, pressures kN/m^2
// (docs/conventions.md). Loads F_i >= 0 point down (kN at vertex i).
//
//   self-weight       F_i = rho t_i A3_i(z)          A3_i = sum of the 3D areas of the faces
//                                                      around i / 3 (the surface as it stands)
//   surface pressure  F_i = q_i A3_i(z)              (snow on the slope, a screed of uniform
//                                                      thickness: per m^2 of surface)
//   plan pressure     F_i = q_i A_i^plan             A^plan = planar one-ring area / 3
//   fill              F_i = rho_f max(0, h - z_i) A_i^plan   (the weight of the fill above the
//                                                      intrados up to the level h, as compas_tna's
//                                                      envelopes have it)
//   point loads       P at (x, y): split over the vertices of the face containing (x, y) by
//                     barycentric weights (exact resultant and moment); or P at a vertex
//   per power cell    F_i = c A_i^power at free vertices: the paper's figures and CIMC's
//                     2F = A H (A_i measured in the force diagram, so the load scales with
//                     Phi: it is not a physical load)
//   per vertex        F_i = f_i (kN): a number at every free vertex, or a list / an
//                     expression at every vertex (the paper's per-vertex loads, e.g. Fig. 5)
//   compas tributary  self-weight with RhinoVAULT's tributary areas (polygon_network.hpp):
//                     not resolved here; HeightSolve solves it on the polygon network
//
// Terms whose coefficient is a field take a number, an expression in x, y, or one value per
// vertex. F(z) = C + S A3(z) + R max(0, h - z): a resolved model keeps the constant part C,
// the surface coefficients S (rho t + q) and the fill coefficients R (rho_f A^plan) and h.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// A scalar per vertex: a constant, an expression in x, y, or one value per vertex.
struct ScalarField {
  double constant = 0;
  std::string expression;      ///< used when not empty
  std::vector<double> values;  ///< used when not empty (one per vertex)
  /// used when set: a field of a geometry (an Envelope's masonry per plan area), evaluated at
  /// each vertex; `function_name` describes it (JSON, cache keys) and must change with it
  std::function<double(const Point2&)> function;
  std::string function_name;
  static ScalarField of(double c) {
    ScalarField f;
    f.constant = c;
    return f;
  }
  /// the values at the points (throws GeometryError naming `what` on a size mismatch or a
  /// non-finite expression value)
  VertexData<double> at(const VertexData<Point2>& points, const std::string& what) const;
  bool is_zero() const {
    return !function && expression.empty() && values.empty() && constant == 0;
  }
};

struct PointLoad {
  Point2 at = Point2::Zero();  ///< plan position (m), used when vertex < 0
  int vertex = -1;             ///< or a vertex index
  double force = 0;            ///< kN, downward
};

/// One load case: terms, all multiplied by `factor`.
struct LoadCase {
  double factor = 1;
  ScalarField thickness;         ///< self-weight t (m); zero: no self-weight
  double density = 0;            ///< self-weight rho (kN/m^3)
  ScalarField plan_pressure;     ///< kN/m^2 of plan
  ScalarField surface_pressure;  ///< kN/m^2 of surface
  double fill_density = 0;       ///< kN/m^3
  double fill_level = 0;         ///< m
  std::vector<PointLoad> point_loads;
  double per_power_cell_area = 0;  ///< c (kN per unit force-diagram area)
  ScalarField per_vertex;          ///< kN: a constant at every free vertex, else at every vertex
  /// self-weight with RhinoVAULT's tributary areas (solved by the polygon-network path, not
  /// by resolve_loads), the thickness the network's own when network_thickness
  bool compas_tributary = false;
  bool network_thickness = false;
};

/// A load model: the sum of its cases.
struct LoadModel {
  std::vector<LoadCase> cases;
  /// true when some term depends on the heights (self-weight, surface pressure, fill)
  bool depends_on_heights() const;
  /// true when some term needs the power diagram (per power-cell area)
  bool needs_power_cells() const;
  /// true when a case has self-weight with RhinoVAULT's (compas) tributary areas
  bool uses_compas_tributary() const;
};

/// The mesh a model is resolved on: plan points, triangles (CCW or not), vertices whose
/// load is ignored (hidden), and optionally the power-cell areas with the fixed vertices.
struct LoadMesh {
  const VertexData<Point2>* points = nullptr;
  const std::vector<Face>* faces = nullptr;
  const VertexData<bool>* excluded = nullptr;      ///< may be null
  const VertexData<double>* cell_areas = nullptr;  ///< may be null (no power diagram)
  const VertexData<bool>* fixed = nullptr;  ///< no power-cell or constant per-vertex load there
};

/// F(z) = C + S A3(z) + R max(0, h - z) (header).
struct ResolvedLoads {
  VertexData<double> constant, surface, fill, fill_level;
  bool depends_on_heights = false;
};

/// Resolves the model on a mesh. Throws GeometryError naming the case and term: a field of
/// the wrong size, a point load outside the plan or at no vertex, per-power-cell-area loads
/// without a power diagram, a negative coefficient (loads point down).
ResolvedLoads resolve_loads(const LoadModel& model, const LoadMesh& mesh);
/// F(z) (#V) of a resolved model; 0 on excluded vertices.
VertexData<double> evaluate_loads(const ResolvedLoads& loads, const LoadMesh& mesh,
                                  const VertexData<double>& z);

/// dF/dz (z) dz (#V): the derivative of evaluate_loads along dz (Newton's step of the
/// self-weight fixed point, load_fixed_point.hpp): S dA3(z)[dz] - R dz where h - z > 0 (the
/// fill's kink at z = h taken from below: 0 there).
VertexData<double> loads_derivative(const ResolvedLoads& loads, const LoadMesh& mesh,
                                    const VertexData<double>& z, const VertexData<double>& dz);
/// The same derivative at z as a linear map dz -> dF/dz (z) dz, its per-face coefficients
/// computed once (a Newton step applies it once per GMRES iteration). `loads` and `mesh`'s
/// arrays must outlive it.
std::function<VertexData<double>(const VertexData<double>&)> loads_jacobian(
    const ResolvedLoads& loads, const LoadMesh& mesh, const VertexData<double>& z);

/// Planar one-ring areas / 3 (#V) and the 3D ones for heights z.
VertexData<double> plan_tributary_areas(const VertexData<Point2>& points,
                                        const std::vector<Face>& faces);
VertexData<double> surface_tributary_areas(const VertexData<Point2>& points,
                                           const std::vector<Face>& faces,
                                           const VertexData<double>& z);
/// dA3(z)[dz] (#V), the derivative of surface_tributary_areas along dz: per face of normal
/// n = (p1 - p0) x (p2 - p0) and area a = |n| / 2, da/dz_k = n . (e_z x (p_{k+1} - p_{k-1}))
/// / (2 |n|) (n = sum_k p_k x p_{k+1}, so dn/dz_k = e_z x (p_{k+1} - p_{k-1})).
VertexData<double> surface_tributary_areas_derivative(const VertexData<Point2>& points,
                                                      const std::vector<Face>& faces,
                                                      const VertexData<double>& z,
                                                      const VertexData<double>& dz);

/// dA3(z) as a linear map in dz: the coefficients da_f/dz_k of every face at z (above),
/// computed once; apply(dz) = surface_tributary_areas_derivative(points, faces, z, dz), the
/// same arithmetic. `faces` must outlive it.
class SurfaceAreaJacobian {
 public:
  SurfaceAreaJacobian(const VertexData<Point2>& points, const std::vector<Face>& faces,
                      const VertexData<double>& z);
  VertexData<double> apply(const VertexData<double>& dz) const;

 private:
  const std::vector<Face>* faces_;
  std::size_t num_vertices_;
  std::vector<std::array<double, 3>> coefficients_;  ///< per face: da/dz_k, k = 0, 1, 2
  std::vector<char> degenerate_;                     ///< per face: zero area, no derivative
};

}  // namespace vaultgraph::geometry
