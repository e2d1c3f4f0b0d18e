// PointSet: the 2D sites of the thrust network, their boundary loops and supports (paper
// Sec. 3.4: which boundary vertices are supported, and at which height).
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/io/mesh_io.hpp"
#include "node_params.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

std::string checkSupported(const json& v) {
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!v[i].is_boolean()) return "element " + std::to_string(i) + " is not true/false";
    return "";
  }
  if (!v.is_object() || !v.contains("unsupported") || !v["unsupported"].is_array() || v.size() != 1)
    return "must be a list of bools (one per point) or {\"unsupported\": [{\"loop\": K}, "
           "{\"loop\": K, \"from\": I, \"to\": J}, {\"loop\": K, \"where\": \"f(x,y)\"}, ...]}";
  for (const json& r : v["unsupported"]) {
    if (!r.is_object() || !r.contains("loop") || !r["loop"].is_number_integer())
      return "each unsupported rule needs an integer \"loop\"";
    if (r.contains("from") != r.contains("to")) return "a range needs both \"from\" and \"to\"";
    for (const char* k : {"from", "to"})
      if (r.contains(k) && !r[k].is_number_integer()) return std::string(k) + " must be an integer";
    if (r.contains("where"))
      if (std::string e = checkExpression(r["where"]); !e.empty()) return "where " + e;
  }
  return "";
}

/// Applies the `supported` param: a bool per point, or rules naming loop positions.
void applySupported(g::PointSet& ps, const json& v) {
  if (v.is_array()) {
    if (v.size() != ps.points.size())
      throw std::runtime_error("supported has " + std::to_string(v.size()) + " flags for " +
                               std::to_string(ps.points.size()) + " points");
    for (std::size_t i = 0; i < v.size(); ++i)
      ps.supported[i] = v[i].get<bool>();
    return;
  }
  for (const json& rule : v["unsupported"]) {
    const int k = rule["loop"];
    if (k < 0 || k >= int(ps.loops.size()))
      throw std::runtime_error("supported: loop " + std::to_string(k) + " does not exist (" +
                               std::to_string(ps.loops.size()) + " loops: 0 is the outer one)");
    const std::vector<int>& loop = ps.loops[k];
    const int n = int(loop.size());
    if (rule.contains("where")) {  // positions where f(x, y) > 0 (within from..to if given)
      g::Expression f(rule["where"].get<std::string>());
      std::vector<bool> inRange(n, !rule.contains("from"));
      if (rule.contains("from"))
        for (int p = rule["from"].get<int>() % n;; p = (p + 1) % n) {
          inRange[p] = true;
          if (p == rule["to"].get<int>() % n) break;
        }
      for (int p = 0; p < n; ++p)
        if (inRange[p] && f(ps.points[loop[p]]) > 0) ps.supported[loop[p]] = false;
      continue;
    }
    if (!rule.contains("from")) {
      for (int i : loop)
        ps.supported[i] = false;
      continue;
    }
    const int from = rule["from"], to = rule["to"];
    if (from < 0 || from >= n || to < 0 || to >= n)
      throw std::runtime_error("supported: positions " + std::to_string(from) + ".." +
                               std::to_string(to) + " outside loop " + std::to_string(k) + " (0.." +
                               std::to_string(n - 1) + ")");
    for (int p = from;; p = (p + 1) % n) {  // inclusive, wrapping around the loop
      ps.supported[loop[p]] = false;
      if (p == to) break;
    }
  }
}

void compute(ComputeContext& ctx) {
  const std::string layout = ctx.string("layout");
  auto value = std::make_shared<PointSetValue>();
  g::PointSet& ps = value->points;
  if (layout == "explicit") {
    if (ctx.hasParam("points") == ctx.hasParam("file"))
      throw std::runtime_error("layout 'explicit' needs exactly one of params 'points' and 'file'");
    ps = g::make_point_set(ctx.hasParam("points") ? pointsFromJson(ctx.param("points"), "points")
                                                  : readPointsCsv(ctx.path("file")));
  } else if (layout == "mesh") {
    if (!ctx.hasParam("file"))
      throw std::runtime_error("layout 'mesh' needs param 'file' (OBJ/OFF/PLY)");
    g::MeshData mesh = readMeshFile(ctx.path("file"));
    ps = g::point_set_from_mesh(mesh);
    value->initialFaces = mesh.faces;
  } else {
    g::LayoutParams lp;
    lp.layout = layout == "grid"            ? g::Layout::grid
                : layout == "jittered_grid" ? g::Layout::jittered_grid
                                            : g::Layout::random;
    lp.nx = int(ctx.integer("nx"));
    lp.ny = int(ctx.integer("ny"));
    lp.n = int(ctx.integer("n"));
    lp.seed = std::uint64_t(ctx.integer("seed"));
    lp.jitter = ctx.number("jitter");
    lp.boundary_spacing = ctx.number("boundary_spacing");
    g::Domain domain = ctx.hasParam("domain_file") ? readDomainFile(ctx.path("domain_file"))
                                                   : domainFromJson(ctx.param("domain"));
    ps = g::make_point_set(domain, lp);
  }
  if (ctx.hasParam("supported")) applySupported(ps, ctx.param("supported"));
  if (!(layout == "mesh" && !ctx.hasParam("support_z")))
    ps.support_z = perVertexField(ctx.hasParam("support_z") ? ctx.param("support_z") : json(0.0),
                                  ps.points, "support_z");
  // the points themselves (duplicates included) were checked by make_point_set
  g::validate_point_set(ps, /*check_duplicates=*/false);
  ctx.setOutput("points", value);
}

}  // namespace

NodeType pointSetNode() {
  NodeType t;
  t.name = "PointSet";
  t.version = 1;
  t.summary =
      "2D sites with boundary loops and supports: a layout in a domain, explicit points, or a "
      "mesh.";
  t.doc =
      "Layouts `grid` and `jittered_grid` (`nx` × `ny` lattice over the domain's bounding box, "
      "`seed`, `jitter` in lattice spacings) and `random` (`n` points, `seed`) fill a `domain` "
      "(a rectangle, or an outer loop with hole loops, inline or from `domain_file`), with "
      "boundary points along every domain edge at `boundary_spacing` (0 = the lattice spacing). "
      "`explicit` takes `points` inline or a CSV `file` (x, y columns; the convex hull is the "
      "boundary). `mesh` reads an OBJ/OFF/PLY `file`: its vertices, boundary loops and faces "
      "(RegularTriangulate then starts from those faces; boundary heights from the mesh's z).\n\n"
      "Supports: by default every boundary vertex is supported. `supported` is either a bool "
      "per point or `{\"unsupported\": [{\"loop\": K}, {\"loop\": K, \"from\": I, \"to\": J}]}` "
      "naming whole loops (0 = outer, then holes), inclusive ranges of loop positions, or the "
      "loop vertices where an expression `\"where\": \"f(x,y)\"` is positive, left unsupported. "
      "Unsupported boundary vertices must be concave (paper Sec. 3.4): an "
      "unsupported convex vertex is an error in PowerDual. `support_z` is a number, a list "
      "(one per point) or an expression in x and y.\n\n"
      "A param that the chosen `layout` does not read (say `points` with `grid`) is an error "
      "naming the layouts that read it. A layout makes at most 30,000,000 points (boundary "
      "points included): a `boundary_spacing` that would make more is an error.";
  t.outputs = {{"points", "PointSet", true, "sites, loops, supports"}};
  ParamSpec layout = makeParam("layout", ParamKind::Enum, "grid", "how the points are made");
  layout.choices = {"grid", "jittered_grid", "random", "explicit", "mesh"};
  ParamSpec domain =
      makeParam("domain", ParamKind::Json, json{{"rectangle", {-1, -1, 1, 1}}},
                "{\"rectangle\": [xmin, ymin, xmax, ymax]} or {\"outer\": [[x, y], ...], "
                "\"holes\": [[[x, y], ...], ...]}");
  domain.check = checkDomain;
  ParamSpec nx = makeParam("nx", ParamKind::Integer, 11, "lattice columns (grid, jittered_grid)");
  nx.min = 2;
  nx.max = 5000;
  ParamSpec ny = makeParam("ny", ParamKind::Integer, 11, "lattice rows (grid, jittered_grid)");
  ny.min = 2;
  ny.max = 5000;
  ParamSpec n = makeParam("n", ParamKind::Integer, 100, "interior points (random)");
  n.min = 0;
  n.max = 10000000;
  ParamSpec seed = makeParam("seed", ParamKind::Integer, 1, "random seed (jittered_grid, random)");
  seed.min = 0;
  ParamSpec jitter = makeParam("jitter", ParamKind::Number, 0.3,
                               "maximal displacement in lattice spacings (jittered_grid)");
  jitter.min = 0;
  jitter.max = 0.49;
  ParamSpec spacing = makeParam("boundary_spacing", ParamKind::Number, 0.0,
                                "distance between boundary points; 0 = the lattice spacing");
  spacing.min = 0;
  ParamSpec points = makeParam("points", ParamKind::Json, nullptr, "explicit points [[x, y], ...]");
  points.check = checkPointList;
  ParamSpec file = makeParam("file", ParamKind::Path, nullptr,
                             "CSV of points (explicit) or OBJ/OFF/PLY mesh (mesh)");
  ParamSpec domainFile =
      makeParam("domain_file", ParamKind::Path, nullptr,
                "domain as JSON {outer, holes} or CSV (outer loop); overrides domain");
  ParamSpec supported = makeParam("supported", ParamKind::Json, nullptr,
                                  "which boundary vertices are supported (default: all)");
  supported.check = checkSupported;
  ParamSpec supportZ = makeParam("support_z", ParamKind::Json, nullptr,
                                 "support heights: number, list or expression in x, y (default 0; "
                                 "for meshes the mesh's z)");
  supportZ.check = checkNumberListOrExpression;
  const std::vector<std::string> generated = {"grid", "jittered_grid", "random"};
  for (ParamSpec* p : {&domain, &domainFile, &spacing})
    p->usedOnlyWith = usedWithMode("layout", generated);
  nx.usedOnlyWith = ny.usedOnlyWith = usedWithMode("layout", {"grid", "jittered_grid"});
  n.usedOnlyWith = usedWithMode("layout", {"random"});
  seed.usedOnlyWith = usedWithMode("layout", {"jittered_grid", "random"});
  jitter.usedOnlyWith = usedWithMode("layout", {"jittered_grid"});
  points.usedOnlyWith = usedWithMode("layout", {"explicit"});
  file.usedOnlyWith = usedWithMode("layout", {"explicit", "mesh"});
  t.params = {layout, domain,  domainFile, nx,   ny,        n,       seed,
              jitter, spacing, points,     file, supported, supportZ};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
