// Point location in a planar triangle mesh, and piecewise-linear interpolation of vertex
// values over it. A uniform grid of buckets over the faces' bounding boxes: build O(#F),
// query O(1) expected for a mesh of roughly uniform faces.
#pragma once

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

class FaceLocator {
 public:
  /// faces CCW or CW over points p (xy); faces with zero area are skipped.
  FaceLocator(VertexData<Point2> p, std::vector<Face> faces);

  struct Hit {
    int face = -1;                  ///< -1 when q is outside every face
    Eigen::Vector3d bary{0, 0, 0};  ///< barycentric coordinates in that face
  };
  /// The face containing q (within a relative tolerance); with `nearest`, a point outside
  /// the mesh is snapped to the nearest face of its bucket neighbourhood (clamped barycentric).
  Hit locate(const Point2& q, bool nearest = false) const;
  /// Piecewise-linear value at q of vertex values f (#V); NaN outside unless nearest.
  double interpolate(const VertexData<double>& f, const Point2& q, bool nearest = true) const;

  const std::vector<Face>& faces() const { return faces_; }

 private:
  Eigen::Vector3d bary(int f, const Point2& q) const;
  VertexData<Point2> p_;
  std::vector<Face> faces_;
  Point2 lo_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace vaultgraph::geometry
