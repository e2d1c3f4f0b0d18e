// PointSet: the 2D sites of the thrust network, their boundary loops and supports (paper
// Sec. 3.4: which boundary vertices are supported, and at which height).
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "geometry/input/expression.hpp"
#include "geometry/input/free_edges.hpp"
#include "geometry/io/mesh_io.hpp"
#include "node_params.hpp"
#include "plan_json.hpp"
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
    if (r.contains("sag")) {
      if (r.contains("from") || r.contains("where"))
        return "sag shapes a whole free loop ({\"loop\": K, \"sag\": s}); a range's points "
               "bow automatically";
      if (!r["sag"].is_number() || !(r["sag"].get<double>() >= 0))
        return "sag must be a number >= 0 (arc height / chord)";
    }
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

/// The rules of `supported` that free a whole loop ({"loop": K}, optionally with "sag"), set
/// on the plan before its points are made: the loop's straight edges become arcs.
void wholeLoopsUnsupported(g::Plan& plan, const json& v) {
  if (!v.is_object()) return;
  for (const json& rule : v["unsupported"]) {
    if (rule.contains("from") || rule.contains("where")) continue;
    const int k = rule["loop"];
    if (k < 0 || k >= int(plan.loops.size()))
      throw ParamError("supported", "supported: loop " + std::to_string(k) + " does not exist (" +
                                        std::to_string(plan.loops.size()) +
                                        " loops: 0 is the outer one)");
    plan.loops[k].supported = false;
    if (rule.contains("sag")) plan.loops[k].sag = rule["sag"];
  }
}

std::string checkSupportLines(const json& v) {
  if (!v.is_array()) return "must be a list of segments [[[x0, y0], [x1, y1]], ...]";
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!v[i].is_array() || v[i].size() != 2 || !checkPointList(v[i]).empty())
      return "element " + std::to_string(i) + " is not a segment [[x0, y0], [x1, y1]]";
  return "";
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
    const std::string domainParam = ctx.hasParam("domain_file") ? "domain_file" : "domain";
    g::Plan plan;
    try {
      plan = ctx.hasParam("domain_file") ? readPlanFile(ctx.path("domain_file"))
                                         : planFromJson(ctx.param("domain"));
    } catch (const std::exception& e) {
      throw ParamError(domainParam, e.what());
    }
    if (ctx.hasParam("supported")) wholeLoopsUnsupported(plan, ctx.param("supported"));
    if (ctx.hasParam("columns")) plan.columns = pointsFromJson(ctx.param("columns"), "columns");
    if (ctx.hasParam("support_lines"))
      for (const json& l : ctx.param("support_lines")) {
        const std::vector<g::Point2> ends = pointsFromJson(l, "support_lines");
        plan.support_lines.push_back({ends[0], ends[1]});
      }
    if (ctx.hasParam("walls"))
      for (const json& l : ctx.param("walls")) {
        const std::vector<g::Point2> ends = pointsFromJson(l, "walls");
        plan.walls.push_back({ends[0], ends[1]});
      }
    g::PlanPlacement where;
    try {
      ps = g::make_point_set(plan, lp, &where);
    } catch (const g::GeometryError& e) {
      const std::string m = e.what();
      throw ParamError(m.rfind("column", 0) == 0         ? "columns"
                       : m.rfind("support line", 0) == 0 ? "support_lines"
                       : m.rfind("wall", 0) == 0         ? "walls"
                                                         : domainParam,
                       m);
    }
    if (ctx.hasParam("supported")) applySupported(ps, ctx.param("supported"));
    // points of a loop range left unsupported: on an arc into the domain (Sec. 3.4), then
    // every unsupported vertex must be concave (an error names the loop and the corner or
    // edge as the domain wrote them)
    std::vector<bool> shaped;  // the plan's free loops: their sag is the user's
    for (const g::PlanLoop& L : plan.loops)
      shaped.push_back(!L.supported);
    g::bow_unsupported_edges(ps, 0.3, shaped);
    try {
      g::check_unsupported_concave(ps, &where);
    } catch (const g::GeometryError& e) {
      throw ParamError(ctx.hasParam("supported") ? "supported" : domainParam, e.what());
    }
  }
  if (layout == "explicit" || layout == "mesh")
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
      "`seed`, `jitter` in lattice spacings) and `random` (`n` points, `seed`) fill a `domain`, "
      "inline or from `domain_file`, with boundary points along every loop at "
      "`boundary_spacing` (0 = the lattice spacing) and `columns` and `support_lines` inside. "
      "`explicit` takes `points` inline or a CSV `file` (x, y columns; the convex hull is the "
      "boundary). `mesh` reads an OBJ/OFF/PLY `file`: its vertices, boundary loops and faces "
      "(RegularTriangulate then starts from those faces; boundary heights from the mesh's z).\n\n"
      "Domain: `{\"rectangle\": [xmin, ymin, xmax, ymax]}` or `{\"outer\": LOOP, \"holes\": "
      "[LOOP, ...]}`. A LOOP is a list of corners `[[x, y], ...]` or an object with one shape, "
      "`{\"polygon\": [[x, y], ...]}`, `{\"circle\": {\"centre\": [x, y], \"radius\": r}}`, "
      "`{\"arc\": {\"centre\": [x, y], \"radius\": r, \"degrees\": [from, to]}}` or "
      "`{\"arc\": {\"points\": [start, on the arc, end]}}` (an arc is closed by its chord), "
      "and optionally `\"spacing\"` (m, this loop's boundary point spacing), `\"support\": "
      "\"supported\" | \"unsupported\"` and, for an unsupported loop, `\"sag\"`. Points on a "
      "circle or arc lie on it exactly (each quarter or arc split into ceil(length / spacing) "
      "equal parts).\n\n"
      "Supports: by default every boundary vertex is supported. Unsupported boundary vertices "
      "must be concave (paper Sec. 3.4), so the straight edges of an unsupported loop become "
      "circular arcs bowing into the domain with a sag (arc height) of `sag` × the chord; by "
      "default 0.1, reduced where an unsupported corner would otherwise turn convex (the two "
      "arcs at a corner take at most 0.8 of its turn). The arc is the plan's, not the "
      "lattice's: its points are resampled on it at every `nx`, so refinement never breaks a "
      "valid design. `supported` is either a bool per point or `{\"unsupported\": [{\"loop\": "
      "K}, {\"loop\": K, \"sag\": s}, {\"loop\": K, \"from\": I, \"to\": J}, {\"loop\": K, "
      "\"where\": \"f(x,y)\"}]}` naming whole loops (0 = outer, then holes; the same as "
      "`\"support\": \"unsupported\"` in the domain, with `sag`), inclusive ranges of loop "
      "positions, or the loop vertices where an expression is positive, left unsupported. The "
      "points of a range or expression that lie on a domain edge whose points are all "
      "unsupported are moved onto an arc through the edge's corners (half-angle at most 0.3 "
      "rad, 0.4 of each unsupported end corner's turn, sag at most a quarter of the points' "
      "spacing). An unsupported vertex that is still convex is an error naming the loop, and "
      "the corner or the edge between two corners as the domain wrote them. `columns` `[[x, "
      "y], ...]` are sites inserted at those points, supported (their heights from "
      "`support_z`); lattice points closer than half the spacing are left out; a column outside "
      "the plan, in an opening, within half a loop's spacing of it or of another column is an "
      "error naming the column. `support_lines` `[[[x0, y0], [x1, y1]], ...]` are supported "
      "sites along each segment at the boundary spacing (ends included; sites within half a "
      "spacing of a loop are the loop's). `walls` `[[[x0, y0], [x1, y1]], ...]` are segments on "
      "the boundary: the straight loop edges that lie on one stay straight and are supported, "
      "corners included, also on an unsupported loop (a wall on no loop edge is an error). For "
      "explicit points and meshes an unsupported "
      "convex vertex is an error in PowerDual. `support_z` is a number, a list (one per point) "
      "or an expression in x and y.\n\n"
      "A param that the chosen `layout` does not read (say `points` with `grid`) is an error "
      "naming the layouts that read it. A layout makes at most 30,000,000 points (boundary "
      "points included): a `boundary_spacing` that would make more is an error.";
  t.outputs = {{"points", "PointSet", true, "sites, loops, supports"}};
  ParamSpec layout = makeParam("layout", ParamKind::Enum, "grid", "how the points are made");
  layout.choices = {"grid", "jittered_grid", "random", "explicit", "mesh"};
  ParamSpec domain =
      makeParam("domain", ParamKind::Json, json{{"rectangle", {-1, -1, 1, 1}}},
                "{\"rectangle\": [xmin, ymin, xmax, ymax]} or {\"outer\": LOOP, \"holes\": "
                "[LOOP, ...]}; LOOP: [[x, y], ...] or {polygon | circle | arc, spacing, support, "
                "sag}");
  domain.check = checkPlanDomain;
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
  ParamSpec columns = makeParam("columns", ParamKind::Json, nullptr,
                                "columns [[x, y], ...]: supported sites inside the plan");
  columns.check = checkPointList;
  ParamSpec supportLines =
      makeParam("support_lines", ParamKind::Json, nullptr,
                "support lines [[[x0, y0], [x1, y1]], ...]: supported sites along each segment");
  supportLines.check = checkSupportLines;
  ParamSpec walls = makeParam("walls", ParamKind::Json, nullptr,
                              "walls [[[x0, y0], [x1, y1]], ...]: loop edges on them supported");
  walls.check = checkSupportLines;
  const std::vector<std::string> generated = {"grid", "jittered_grid", "random"};
  for (ParamSpec* p : {&domain, &domainFile, &spacing, &columns, &supportLines, &walls})
    p->usedOnlyWith = usedWithMode("layout", generated);
  nx.usedOnlyWith = ny.usedOnlyWith = usedWithMode("layout", {"grid", "jittered_grid"});
  n.usedOnlyWith = usedWithMode("layout", {"random"});
  seed.usedOnlyWith = usedWithMode("layout", {"jittered_grid", "random"});
  jitter.usedOnlyWith = usedWithMode("layout", {"jittered_grid"});
  points.usedOnlyWith = usedWithMode("layout", {"explicit"});
  file.usedOnlyWith = usedWithMode("layout", {"explicit", "mesh"});
  t.params = {layout,  domain, domainFile, nx,        ny,       n,       seed,         jitter,
              spacing, points, file,       supported, supportZ, columns, supportLines, walls};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
