// Envelope: the intrados and extrados of a vault to assess -- a parametric family (dome,
// barrel, cross vault, pavilion vault) or meshes -- with the self-weight of the masonry
// between them (and an optional fill) as Loads, and the plan domain for PointSet.
#include <cmath>
#include <stdexcept>

#include "../builtin_nodes.hpp"
#include "../loads/loads_value.hpp"
#include "../node_params.hpp"
#include "envelope_value.hpp"
#include "geometry/assessment/mesh_envelope.hpp"
#include "geometry/assessment/parametric_envelopes.hpp"
#include "vaultgraph/engine/hash.hpp"
#include "vaultgraph/engine/input_file.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;
using nlohmann::json;

namespace {

constexpr double kDegree = M_PI / 180;

/// The param a geometry error is about (its message names it), for the error's location.
std::string paramOf(const std::string& message, const std::string& kind) {
  if (kind == "meshes" || kind == "middle_mesh")  // "the intrados mesh ...", "the middle ..."
    for (const char* surface : {"intrados", "extrados", "middle"})
      if (message.find(std::string("the ") + surface) != std::string::npos)
        return std::string(surface) + "_file";
  for (const char* p : {"thickness", "rise", "radius", "length"})
    if (message.find(p) != std::string::npos) return p;
  if (message.find("span") != std::string::npos) return kind == "barrel" ? "span" : "span_x";
  return "kind";
}

/// The mesh in the file of param `name`, and its content hash into `description`.
g::MeshData meshParam(const ComputeContext& ctx, const std::string& name, json& description) {
  const std::string path = ctx.path(name);
  const std::string text = readInputFile(path);
  description[name] = {{"bytes", text.size()}, {"hash", hashBytes(text.data(), text.size())}};
  return g::read_mesh_text(text, path, path);
}

std::shared_ptr<const g::Envelope> build(const ComputeContext& ctx, const std::string& kind,
                                         json& d) {
  const g::Point2 centre(ctx.param("centre")[0].get<double>(),
                         ctx.param("centre")[1].get<double>());
  const double zs = ctx.number("springing");
  d = {{"kind", kind}, {"springing", zs}};
  if (kind == "meshes" || kind == "middle_mesh") {
    if (kind == "meshes") {  // read in this order: an error names the intrados first
      const g::MeshData intrados = meshParam(ctx, "intrados_file", d);
      return g::make_mesh_envelope(intrados, meshParam(ctx, "extrados_file", d), zs);
    }
    d["thickness"] = ctx.number("thickness");
    return g::make_middle_mesh_envelope(meshParam(ctx, "middle_file", d), ctx.number("thickness"),
                                        zs);
  }
  const double t = ctx.number("thickness"), rise = ctx.number("rise");
  d["centre"] = ctx.param("centre"), d["thickness"] = t;
  if (kind == "dome") {
    g::DomeParams p;
    p.centre = centre, p.radius = ctx.number("radius"), p.springing = zs, p.thickness = t;
    p.rise = rise > 0 ? rise : p.radius;  // 0: a hemisphere
    d["radius"] = p.radius, d["rise"] = p.rise;
    return g::make_dome_envelope(p);
  }
  if (kind == "barrel") {
    g::BarrelParams p;
    p.centre = centre, p.span = ctx.number("span"), p.length = ctx.number("length");
    p.axis_angle = ctx.number("axis_angle") * kDegree, p.springing = zs, p.thickness = t;
    p.rise = rise > 0 ? rise : p.span / 2;  // 0: semicircular
    d["span"] = p.span, d["length"] = p.length, d["axis_angle"] = ctx.number("axis_angle");
    d["rise"] = p.rise;
    return g::make_barrel_envelope(p);
  }
  g::CrossingParams p;
  p.centre = centre, p.span_x = ctx.number("span_x"), p.span_y = ctx.number("span_y");
  p.angle = ctx.number("angle") * kDegree, p.springing = zs, p.thickness = t;
  p.rise = rise > 0 ? rise : std::max(p.span_x, p.span_y) / 2;
  d["span_x"] = p.span_x, d["span_y"] = p.span_y, d["angle"] = ctx.number("angle");
  d["rise"] = p.rise;
  return kind == "cross_vault" ? g::make_cross_vault_envelope(p)
                               : g::make_pavilion_vault_envelope(p);
}

json loopJson(const std::vector<g::Point2>& loop) {
  json a = json::array();
  for (const g::Point2& p : loop)
    a.push_back({p.x(), p.y()});
  return a;
}

void compute(ComputeContext& ctx) {
  const std::string kind = ctx.string("kind");
  json description;
  std::shared_ptr<const g::Envelope> envelope;
  try {
    envelope = build(ctx, kind, description);
  } catch (const g::GeometryError& e) {
    throw ParamError(paramOf(e.what(), kind), e.what());
  }
  // Self-weight and fill per unit plan area (docs/assessment.md, Eq. A6): the masonry column
  // density * (hi - lo) between intrados and extrados, and the fill above the extrados up to
  // its level; zero outside the plan.
  const double density = ctx.number("density"), fill_density = ctx.number("fill_density");
  const double fill_level = ctx.number("fill_level");
  g::LoadCase c;
  c.plan_pressure.function = [envelope, density, fill_density, fill_level](const g::Point2& p) {
    if (!envelope->contains(p)) return 0.0;
    const g::EnvelopeBounds b = envelope->bounds(p, 1.0);
    return density * (b.hi - b.lo) + fill_density * std::max(0.0, fill_level - b.hi);
  };
  json loadKey = {{"envelope", description}, {"density", density}};
  if (fill_density > 0) loadKey["fill"] = {{"density", fill_density}, {"level", fill_level}};
  c.plan_pressure.function_name = "masonry of " + loadKey.dump();
  auto loads = std::make_shared<LoadsValue>();
  loads->model.cases.push_back(std::move(c));

  const std::vector<std::vector<g::Point2>> loops =
      envelope->springing_outline(ctx.number("outline_spacing"));
  json domain = {{"outer", loopJson(loops.at(0))}};
  if (loops.size() > 1) {
    domain["holes"] = json::array();
    for (std::size_t k = 1; k < loops.size(); ++k)
      domain["holes"].push_back(loopJson(loops[k]));
  }
  // the masonry's unit weight travels with the envelope: ThrustInEnvelope's default
  description["density"] = density;
  if (fill_density > 0) description["fill"] = {{"density", fill_density}, {"level", fill_level}};
  ctx.setOutput("envelope", std::make_shared<EnvelopeValue>(envelope, description));
  ctx.setOutput("loads", loads);
  ctx.setOutput("domain", makeValue<RecordValue>(std::move(domain)));
}

std::string checkPoint(const json& v) {
  return v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number() &&
                 std::isfinite(v[0].get<double>()) && std::isfinite(v[1].get<double>())
             ? ""
             : "must be [x, y] (m)";
}

}  // namespace

NodeType envelopeNode() {
  NodeType t;
  t.name = "Envelope";
  t.version = 1;
  t.summary = "Intrados and extrados of a vault to assess, its self-weight, its plan domain.";
  t.doc =
      "The masonry of an existing vault (docs/assessment.md), z up, in m. `kind` `dome`: a "
      "spherical dome, middle-surface `radius` R, `rise` f (0: a hemisphere, f = R; f < R a "
      "shallow cap), intrados and extrados the concentric spheres R ∓ t/2. `barrel`: an arch "
      "of `span` and `rise` (0: semicircular; rise > span/2 pointed, two arcs centred on the "
      "springing line; rise < span/2 segmental) along the plan direction `axis_angle` (degrees "
      "from +x) over `length`. `cross_vault` (groin) and `pavilion_vault` (cloister): two such "
      "barrels of one `rise` (0: half the larger span) over the `span_x` × `span_y` rectangle "
      "(rotated by `angle` degrees), the cross vault the higher of the two at every plan point "
      "(open face arches, groins along the diagonals), the pavilion vault the lower (springing "
      "from all four sides). All centred at `centre`, springing at `springing` (m), with the "
      "`thickness` t normal to the middle surface. `meshes`: an intrados and an extrados mesh "
      "(`intrados_file`, `extrados_file`: OBJ / OFF / PLY height fields over the plan); "
      "`middle_mesh`: a middle-surface mesh (`middle_file`) and `thickness`; both linear on "
      "the triangle above the plan point.\n\n"
      "Outputs: `envelope` (for the assessment nodes: heights, thickness scale s, "
      "normals); `loads`, the self-weight of the masonry column between intrados and extrados, "
      "`density` × (z_extrados − z_intrados) per m² of plan at every vertex (kN/m², lumped on "
      "the plan tributary areas like Loads' plan_pressure; it does not change with the "
      "network's heights), plus `fill_density` × max(0, `fill_level` − z_extrados) (fill above "
      "the extrados); `domain`, the middle surface's springing outline as PointSet's `domain` "
      "({outer, holes}, points at most `outline_spacing` apart; for meshes the boundary of the "
      "intrados or middle mesh).";
  t.inputs = {};
  t.outputs = {{"envelope", "Envelope", true, "intrados and extrados over the plan"},
               {"loads", "Loads", false, "self-weight of the masonry (+ fill), kN"},
               {"domain", "Record", false, "plan outline at the springing, PointSet's domain"}};
  ParamSpec kind = makeParam("kind", ParamKind::Enum, "dome",
                             "dome, barrel, cross_vault, pavilion_vault, meshes or middle_mesh");
  kind.choices = {"dome", "barrel", "cross_vault", "pavilion_vault", "meshes", "middle_mesh"};
  auto number = [](std::string name, double dflt, std::string doc, double min,
                   std::vector<std::string> kinds) {
    ParamSpec p = makeParam(std::move(name), ParamKind::Number, dflt, std::move(doc));
    p.min = min;
    if (!kinds.empty()) p.usedOnlyWith = usedWithMode("kind", kinds);
    return p;
  };
  auto path = [](std::string name, std::string doc, std::string kindName) {
    ParamSpec p = makeParam(std::move(name), ParamKind::Path, nullptr, std::move(doc));
    p.usedOnlyWith = usedWithMode("kind", {kindName});
    return p;
  };
  const std::vector<std::string> parametric = {"dome", "barrel", "cross_vault", "pavilion_vault"};
  const std::vector<std::string> crossing = {"cross_vault", "pavilion_vault"};
  ParamSpec centre = makeParam("centre", ParamKind::Json, json::array({0.0, 0.0}),
                               "plan centre [x, y] (m) of a parametric envelope");
  centre.check = checkPoint;
  centre.usedOnlyWith = usedWithMode("kind", parametric);
  ParamSpec springing = makeParam("springing", ParamKind::Number, 0.0, "z of the springing (m)");
  ParamSpec axis =
      number("axis_angle", 0, "barrel axis direction (degrees from +x)", -360, {"barrel"});
  ParamSpec angle = number("angle", 0, "rotation of the rectangle (degrees)", -360, crossing);
  t.params = {
      kind,
      centre,
      number("radius", 5, "dome: middle-surface radius R (m)", 0, {"dome"}),
      number("rise", 0, "rise f (m); 0: hemisphere / semicircular / half the larger span", 0,
             parametric),
      number("span", 10, "barrel: span (m)", 0, {"barrel"}),
      number("length", 10, "barrel: length along the axis (m)", 0, {"barrel"}),
      axis,
      number("span_x", 10, "cross / pavilion vault: span along x (m)", 0, crossing),
      number("span_y", 10, "cross / pavilion vault: span along y (m)", 0, crossing),
      angle,
      springing,
      number("thickness", 0.5, "thickness t normal to the middle surface (m)", 0,
             {"dome", "barrel", "cross_vault", "pavilion_vault", "middle_mesh"}),
      path("intrados_file", "intrados mesh (OBJ / OFF / PLY)", "meshes"),
      path("extrados_file", "extrados mesh (OBJ / OFF / PLY)", "meshes"),
      path("middle_file", "middle-surface mesh (OBJ / OFF / PLY)", "middle_mesh"),
      number("density", 20, "unit weight of the masonry (kN/m³)", 0, {}),
      number("fill_density", 0, "unit weight of the fill above the extrados (kN/m³)", 0, {}),
      number("fill_level", 0, "z of the top of the fill (m)", -1e300, {}),
      number("outline_spacing", 0.5, "largest distance between domain points (m)", 1e-6, {})};
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
