// The processing nodes end to end through graphs: the paper's figure graphs run and meet the
// numbers docs/reproduction.md reports, outputs are checked from their JSON, and bad inputs
// are errors naming the node.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vaultgraph/vaultgraph.hpp>

using namespace vaultgraph;
using nlohmann::json;

namespace {

const std::string kGraphs = std::string(VAULTGRAPH_SOURCE_DIR) + "/graphs/";

json eval(Graph& g, const std::string& out) {
  return g.evaluate(out)->toJson();
}

// max |sum_j r_ij (z_i - z_j) - F_i| over free vertices, from the network JSON alone
double vertical_residual(const json& net) {
  const auto& V = net["vertices"];
  std::vector<double> s(V.size(), 0.0);
  for (std::size_t e = 0; e < net["edges"].size(); ++e) {
    const int i = net["edges"][e][0], j = net["edges"][e][1];
    const double r = net["force_densities"][e];
    const double dz = V[i][2].get<double>() - V[j][2].get<double>();
    s[i] += r * dz;
    s[j] -= r * dz;
  }
  double m = 0;
  for (std::size_t i = 0; i < V.size(); ++i)
    if (net["supported"][i] == false)
      m = std::max(m, std::abs(s[i] - net["loads"][i].get<double>()));
  return m;
}

}  // namespace

TEST_CASE("graphs: Fig. 5 CIMC cuts the spread of 2F_i/A_i >= 10x and stays in equilibrium",
          "[graphs]") {
  Graph g = load(kGraphs + "fig5_cimc.json");
  const json log = eval(g, "log");
  const auto& its = log["log"];
  CHECK(its.size() == 36);
  CHECK(its.front()["spread"].get<double>() >= 10 * its.back()["spread"].get<double>());
  const json vault = eval(g, "vault");
  CHECK(vertical_residual(vault) < 1e-9);
  CHECK(eval(g, "forces")["negative"] == 0);
}

TEST_CASE("graphs: Fig. 6 ODT lowers the mean force density (analytic >= 20%, estimated >= 15%)",
          "[graphs]") {
  for (const char* name : {"fig6_odt.json", "fig6c_odt_estimated.json"}) {
    const double drop = std::string(name) == "fig6_odt.json" ? 0.2 : 0.15;
    Graph g = load(kGraphs + name);
    const double before = eval(g, "forces_before")["mean"];
    const double after = eval(g, "forces")["mean"];
    INFO(name << ": mean force density " << before << " -> " << after);
    CHECK(after < (1 - drop) * before);
    CHECK(eval(g, "log")["converged"] == true);
    CHECK(vertical_residual(eval(g, "vault")) < 1e-9);
  }
}

TEST_CASE("graphs: Sec. 5 QPEdit keeps the connectivity with *1 >= epsilon", "[graphs]") {
  Graph g = load(kGraphs + "sec5_qp_edit.json");
  const json report = eval(g, "report");
  CHECK(report["feasible_as_asked"] == false);
  CHECK(report["active_count"].get<int>() > 0);
  CHECK(eval(g, "forces")["min"].get<double>() >= 0.001 - 1e-9);
  // asking for the current weights with epsilon 0 is feasible as asked (with 0.001 it is not:
  // some Delaunay edges of the jittered grid have *1 below 0.001)
  g.setParam("edit.bumps", json::array());
  g.setParam("qp.epsilon", 0.0);
  CHECK(eval(g, "report")["feasible_as_asked"] == true);
}

TEST_CASE(
    "graphs: QPEdit re-evaluated with new desired weights reuses its set-up, starts warm and "
    "gives a fresh run's bytes",
    "[graphs]") {
  releaseKeptSolvers();
  Graph g = load(kGraphs + "sec5_qp_edit.json");
  const auto reused = [&] { return g.stats().nodes.at("qp").notes.value("reused", "?"); };
  eval(g, "report");
  CHECK(reused() == "nothing");
  // a slider step: only the desired weights change, the triangulation does not
  const json bump = json::array({{{"point", {0.4, 0.55}}, {"dw", 0.008}, {"sigma", 0.03}}});
  g.setParam("edit.bumps", bump);
  const json report = eval(g, "report"), tri = eval(g, "qp.triangulation");
  CHECK(reused() == "diagram and QP set-up");
  Graph fresh = load(kGraphs + "sec5_qp_edit.json");
  fresh.setParam("edit.bumps", bump);
  releaseKeptSolvers();  // nothing kept: the fresh graph builds its own editor
  // the kept editor started from the previous answer's active set; the answer is the fresh
  // run's, bit for bit, and only the solver's path statistics differ
  const json fresh_report = eval(fresh, "report");
  CHECK(report["solver"]["method"] == "schur-active-set");
  CHECK(report["solver"]["warm_start"] == true);
  CHECK(fresh_report["solver"]["warm_start"] == false);
  const auto answer = [](json r) {
    for (const char* path :
         {"method", "active_set_iterations", "interior_point_iterations", "admm_iterations",
          "dual_steps", "factorizations", "warm_start", "schur_steps"})
      r["solver"].erase(path);
    return r.dump();
  };
  CHECK(answer(fresh_report) == answer(report));
  CHECK(eval(fresh, "qp.triangulation").dump() == tri.dump());
  CHECK(fresh.stats().nodes.at("qp").notes.value("reused", "?") == "nothing");
  // another epsilon is another QP: not reused
  g.setParam("qp.epsilon", 0.002);
  eval(g, "report");
  CHECK(reused() == "nothing");
}

TEST_CASE("graphs: FitWeights on a forward-made mesh has zero residual, reciprocal kernel is 2",
          "[graphs]") {
  Graph g = load(kGraphs + "fit_weights.json");
  const json fit = eval(g, "fit_report");
  CHECK(fit["residual_before"]["max"].get<double>() > 1e-4);
  CHECK(fit["residual_after"]["max"].get<double>() < 1e-10);
  const json rec = eval(g, "reciprocal_report");
  CHECK(rec["kernel_dimension"] == 2);
  CHECK(rec["residual_max"].get<double>() < 1e-9);
}

TEST_CASE("graphs: bad inputs of the processing nodes are errors naming the node", "[graphs]") {
  SECTION("FitWeights with neither mesh nor file") {
    json text = json::parse(R"({"vaultgraph": 1, "nodes": {
      "fit": {"type": "FitWeights"}}, "outputs": {"r": "fit.report"}})");
    Graph bad = loadString(text.dump(), "bad.json");
    CHECK_THROWS_WITH(bad.evaluate("r"), Catch::Contains("fit") && Catch::Contains("exactly one"));
  }
  SECTION("QPEdit with weights of another point set") {
    json text = json::parse(R"({"vaultgraph": 1, "nodes": {
      "pts": {"type": "PointSet", "params": {"nx": 5, "ny": 5}},
      "pts2": {"type": "PointSet", "params": {"nx": 6, "ny": 6}},
      "w": {"type": "Weights", "inputs": {"points": "pts.points"}},
      "w2": {"type": "Weights", "inputs": {"points": "pts2.points"}},
      "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
      "qp": {"type": "QPEdit", "inputs": {"triangulation": "rt.triangulation", "weights": "w2.weights"}}},
      "outputs": {"r": "qp.report"}})");
    Graph bad = loadString(text.dump(), "bad.json");
    CHECK_THROWS_WITH(bad.evaluate("r"), Catch::Contains("36 values for 25 vertices"));
  }
}

TEST_CASE("graphs: ODTRemesh's remapped loads feed HeightSolve's loads input (step e)",
          "[graphs]") {
  // a pressure p(x, y) before remeshing is A(p_i) p(p_i) after at free vertices (A the new
  // one-ring area / 3, as HeightSolve's pressure loads): exactly for a constant pressure, and
  // for a linear one wherever the piecewise-linear interpolation is exact (away from the
  // supports, which take their neighbours' mean pressure); supports carry none
  for (const char* pressure : {"1.0", "1 + 0.5*x - 0.25*y"}) {
    Graph g = load(kGraphs + "fig6_odt.json");
    const json p = std::string(pressure) == "1.0" ? json(1.0) : json(pressure);
    g.setParam("ld.plan_pressure", p);
    const json vault = eval(g, "vault");
    const json remapped = g.evaluate("odt.loads")->toJson();
    REQUIRE(remapped.size() == vault["loads"].size());
    CHECK(remapped == vault["loads"]);
    CHECK(vertical_residual(vault) < 1e-9);
    // the same pressure applied directly on the remeshed diagram
    json text = json::parse(std::ifstream(kGraphs + "fig6_odt.json"));
    text["nodes"]["hs"]["inputs"]["loads"] = "ld.loads";
    text["nodes"]["ld"]["params"]["plan_pressure"] = p;
    Graph direct = loadString(text.dump(), "direct.json");
    const json ref = eval(direct, "vault");
    int compared = 0;
    for (std::size_t i = 0; i < remapped.size(); ++i) {
      if (ref["supported"][i] == true) {
        CHECK(remapped[i].get<double>() == 0.0);
        continue;
      }
      const double x = ref["vertices"][i][0], y = ref["vertices"][i][1];
      if (std::string(pressure) != "1.0" && (std::abs(x) > 0.6 || std::abs(y) > 0.6)) continue;
      ++compared;
      CHECK(remapped[i].get<double>() == Approx(ref["loads"][i].get<double>()).margin(1e-12));
    }
    CHECK(compared > 50);
  }
}

TEST_CASE("graphs: Fig. 9 flips a mesh overlapping itself in xy into a locally regular one",
          "[graphs]") {
  Graph g = load(kGraphs + "fig9_overlapping_mesh.json");
  const json t = eval(g, "triangulation");
  CHECK(t["method"] == "given_mesh_flips");
  CHECK(t["flips"].get<int>() > 0);  // the input was not regular
  CHECK(t["hidden"].empty());
  CHECK(t["nonregular_edges"].empty());
  const auto& V = t["vertices"];
  auto area = [&](const json& P, int a, int b, int c) {
    const double ax = P[a][0], ay = P[a][1], bx = P[b][0], by = P[b][1], cx = P[c][0], cy = P[c][1];
    return 0.5 * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
  };
  // every face counter-clockwise; their total area is the input mesh's (flips keep the
  // covered region, counted with multiplicity)
  double total = 0, min_area = 1e300;
  for (const json& f : t["faces"]) {
    const double a = area(V, f[0], f[1], f[2]);
    min_area = std::min(min_area, a);
    total += a;
  }
  CHECK(min_area > 0);
  std::ifstream obj(kGraphs + "data/fig9_shell.obj");
  json P = json::array();
  double input_total = 0;
  int input_faces = 0;
  for (std::string line; std::getline(obj, line);) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "v") {
      double x, y, z;
      in >> x >> y >> z;
      P.push_back({x, y});  // the mesh reader keeps the doubles written
    } else if (tag == "f") {
      int a, b, c;
      in >> a >> b >> c;
      input_total += area(P, a - 1, b - 1, c - 1);
      ++input_faces;
    }
  }
  REQUIRE(P.size() == V.size());
  CHECK(int(t["faces"].size()) == input_faces);
  CHECK(total == Approx(input_total).epsilon(1e-12));
  // still overlapping: a point over the first quarter turn lies in faces of two sheets
  const double px = 1.6 * std::cos(M_PI / 4), py = 1.6 * std::sin(M_PI / 4);
  int covering = 0;
  for (const json& f : t["faces"]) {
    json Q = json::array({V[f[0].get<int>()], V[f[1].get<int>()], V[f[2].get<int>()], {px, py}});
    covering += area(Q, 0, 1, 3) > 0 && area(Q, 1, 2, 3) > 0 && area(Q, 2, 0, 3) > 0;
  }
  CHECK(covering == 2);
  // locally regular: *1 >= 0 on every interior edge, and the vault is in equilibrium
  const json forces = eval(g, "forces");
  CHECK(forces["negative"] == 0);
  CHECK(forces["min"].get<double>() >= 0);
  const json vault = eval(g, "vault");
  CHECK(vertical_residual(vault) < 1e-9);
  // the weight edit: flips from the same mesh change the connectivity under the bump only,
  // the result stays locally regular, and the vault rises there
  const json e = eval(g, "edited_triangulation");
  CHECK(e["nonregular_edges"].empty());
  CHECK(e["hidden"].empty());
  CHECK(e["faces"] != t["faces"]);
  for (const json& f : e["faces"]) {
    CHECK(area(V, f[0], f[1], f[2]) > 0);
    if (std::find(t["faces"].begin(), t["faces"].end(), f) == t["faces"].end())
      for (int v : f)  // a new face: near the bump at (-1.6, 0)
        CHECK(std::hypot(V[v][0].get<double>() + 1.6, V[v][1].get<double>()) < 1.0);
  }
  CHECK(eval(g, "edited_forces")["negative"] == 0);
  const json edited = eval(g, "edited_vault");
  CHECK(vertical_residual(edited) < 1e-9);
  double rise = 0;
  int top = -1;
  for (std::size_t i = 0; i < V.size(); ++i) {
    const double dz =
        edited["vertices"][i][2].get<double>() - vault["vertices"][i][2].get<double>();
    if (dz > rise) rise = dz, top = int(i);
  }
  REQUIRE(top >= 0);
  CHECK(rise > 1e-3);
  CHECK(std::hypot(V[top][0].get<double>() + 1.6, V[top][1].get<double>()) < 0.4);
}

TEST_CASE("graphs: Fig. 9 smoothing keeps the overlapping mesh (CIMC by flips from its faces)",
          "[graphs]") {
  Graph g = load(kGraphs + "fig9_overlapping_mesh.json");
  const json t = eval(g, "edited_triangulation"), s = eval(g, "smoothed_triangulation");
  const json log = eval(g, "smoothing_log");
  CHECK(s["method"] == "given_mesh_flips");
  CHECK(s["faces"].size() == t["faces"].size());  // the same mesh, re-connected by flips
  CHECK(s["hidden"].empty());
  CHECK(s["nonregular_edges"].empty());
  CHECK(log["iterations"] == 2);
  CHECK(log["spread"].get<double>() < 0.5 * log["initial_spread"].get<double>());
  const auto& V = s["vertices"];
  auto area = [&](const json& P, int a, int b, int c) {
    const double ax = P[a][0], ay = P[a][1], bx = P[b][0], by = P[b][1], cx = P[c][0], cy = P[c][1];
    return 0.5 * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
  };
  double min_area = 1e300;
  for (const json& f : s["faces"])
    min_area = std::min(min_area, area(V, f[0], f[1], f[2]));
  CHECK(min_area > 0);
  // still two sheets over the first quarter turn
  const double px = 1.6 * std::cos(M_PI / 4), py = 1.6 * std::sin(M_PI / 4);
  int covering = 0;
  for (const json& f : s["faces"]) {
    json Q = json::array({V[f[0].get<int>()], V[f[1].get<int>()], V[f[2].get<int>()], {px, py}});
    covering += area(Q, 0, 1, 3) > 0 && area(Q, 1, 2, 3) > 0 && area(Q, 2, 0, 3) > 0;
  }
  CHECK(covering == 2);
  const json forces = eval(g, "smoothed_forces");
  CHECK(forces["negative"] == 0);
  CHECK(forces["min"].get<double>() >= 0);
}

TEST_CASE("graphs: Fig. 10 moves the segment's dual vertex and lowers its boundary forces",
          "[graphs]") {
  Graph g = load(kGraphs + "fig10_segment_edit.json");
  const json seg = eval(g, "diagram")["segments"][0];
  CHECK(seg["a"].get<double>() == Approx(0.0).margin(1e-9));
  CHECK(seg["b"].get<double>() == Approx(2.2).epsilon(1e-12));
  const json vault = eval(g, "vault");
  CHECK(vertical_residual(vault) < 1e-9);
  // mean force density on the segment's boundary edges, before (graph without the edit)
  auto boundary_mean = [](const json& net, const json& vertices) {
    std::set<int> s(vertices.begin(), vertices.end());
    double sum = 0;
    int n = 0;
    for (std::size_t e = 0; e < net["edges"].size(); ++e)
      if (s.count(net["edges"][e][0]) && s.count(net["edges"][e][1])) {
        sum += net["force_densities"][e].get<double>();
        ++n;
      }
    return sum / n;
  };
  Graph before = load(kGraphs + "unsupported_segment.json");
  const double r0 = boundary_mean(eval(before, "vault"), seg["vertices"]);
  const double r1 = boundary_mean(vault, seg["vertices"]);
  INFO("segment boundary force density " << r0 << " -> " << r1);
  CHECK(r1 < 0.9 * r0);
  const json report = eval(g, "report");
  CHECK(report["feasible_as_asked"] == false);
  // exact: *1 >= eps on every interior edge (the solver's dual active set finishes it)
  const double eps = g.param("qp.epsilon");
  CHECK(report["min_star"].get<double>() >= eps - 1e-9);
  CHECK(report["solver"]["kkt_residual"].get<double>() < 1e-9);
  // the harder edits (dual vertex lower, down to b = 1) are feasible and solved too
  for (double b : {1.8, 1.4, 1.0}) {
    g.setParam("qp.segments", json::array({{{"segment", 0}, {"a", 0.0}, {"b", b}}}));
    const json r = eval(g, "report");
    INFO("b = " << b << ": " << r.dump());
    CHECK(r["min_star"].get<double>() >= eps - 1e-9);
    CHECK(eval(g, "diagram")["segments"][0]["b"].get<double>() == Approx(b).epsilon(1e-12));
    CHECK(vertical_residual(eval(g, "vault")) < 1e-9);
  }
}

TEST_CASE("graphs: Fig. 11 holds the feature weights fixed and keeps the connectivity",
          "[graphs]") {
  Graph g = load(kGraphs + "fig11_sharp_features.json");
  const json report = eval(g, "report");
  CHECK(report["feasible_as_asked"] == false);
  const json vault = eval(g, "vault");
  const json desired = eval(g, "desired");
  const json fixed = g.param("qp.fixed");
  REQUIRE(fixed.size() > 10);
  for (int v : fixed)
    CHECK(vault["weights"][v].get<double>() ==
          Approx(desired["weights"][v].get<double>()).margin(1e-12));
  CHECK(vault["faces"] == eval(g, "initial")["faces"]);
}

TEST_CASE("graphs: FitWeights fits a vault with an unsupported boundary segment", "[graphs]") {
  Graph g = load(kGraphs + "fit_weights_segment.json");
  const json r = eval(g, "report");
  INFO(r.dump());
  CHECK(r["segments"] == 1);
  CHECK(r["residual_before"]["max"].get<double>() > 1e-3);
  CHECK(r["residual_after"]["max"].get<double>() < 1e-8);
  CHECK(r["min_star"].get<double>() >= -1e-12);
  // the fitted weights close the segment (PowerDual would reject them otherwise)
  const json seg = eval(g, "diagram")["segments"][0];
  CHECK(seg["residual"].get<double>() < 1e-9);
  CHECK(seg["vertices"].size() > 10);
}

TEST_CASE("graphs: FitWeights reads this project's network JSON from a file", "[graphs]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "vaultgraph_fit_file_test";
  fs::create_directories(dir);
  Graph forward = load(kGraphs + "fit_weights.json");
  forward.setParam("fit.epsilon", 0.0);
  json graph = json::parse(R"({"vaultgraph": 1, "nodes": {
    "fit": {"type": "FitWeights", "params": {"file": "mesh.json"}}},
    "outputs": {"r": "fit.report"}})");
  {
    // the forward mesh: the network the fit_weights graph feeds to FitWeights
    Graph src = loadString(R"({"vaultgraph": 1, "nodes": {
      "pts": {"type": "PointSet", "params": {"layout": "jittered_grid", "domain": {"rectangle": [0, 0, 1, 1]}, "nx": 9, "ny": 9, "seed": 3}},
      "w": {"type": "Weights", "params": {"mode": "random", "range": [0.0, 0.002], "seed": 4}, "inputs": {"points": "pts.points"}},
      "rt": {"type": "RegularTriangulate", "inputs": {"points": "pts.points", "weights": "w.weights"}},
      "dual": {"type": "PowerDual", "inputs": {"triangulation": "rt.triangulation"}},
      "fd": {"type": "ForceDensity", "inputs": {"dual": "dual.diagram"}},
      "hs": {"type": "HeightSolve", "inputs": {"densities": "fd.densities"}}},
      "outputs": {"net": "hs.network"}})");
    std::ofstream(dir / "mesh.json") << src.evaluate("net")->toJson().dump();
    std::ofstream(dir / "graph.json") << graph.dump();
  }
  Graph g = load((dir / "graph.json").string());
  const json r = eval(g, "r");
  CHECK(r["residual_before"]["max"].get<double>() > 1e-4);
  CHECK(r["residual_after"]["max"].get<double>() < 1e-10);
  fs::remove_all(dir);
}

TEST_CASE(
    "graphs: CIMCSmooth or ODTRemesh before PowerDual keeps the unsupported segments "
    "valid, and HeightSolve stands (issue 13 §5)",
    "[graphs][segments]") {
  // the graphs with an unsupported concave edge and an unsupported oculus, a processing node
  // inserted between RegularTriangulate and PowerDual (ODTRemesh with its estimated Phi0)
  for (const char* name : {"unsupported_segment.json", "vault_with_hole.json"})
    for (const char* type : {"CIMCSmooth", "ODTRemesh"}) {
      INFO(name << " with " << type);
      std::ifstream file(kGraphs + name);
      json spec = json::parse(file);
      spec["nodes"]["proc"] = {{"type", type}, {"inputs", {{"triangulation", "rt.triangulation"}}}};
      spec["nodes"]["dual"]["inputs"]["triangulation"] = "proc.triangulation";
      Graph g = loadString(spec.dump(), name);
      const json d = eval(g, "diagram");
      REQUIRE(d["segments"].size() == 1);
      // the segment's dual vertex c = (a, b) is on the power bisector of every pair of its
      // vertices: |c - p_i|^2 - w_i is one value along the segment (Sec. 3.4), from the JSON
      const json& s = d["segments"][0];
      const double a = s["a"], b = s["b"];
      double lo = 1e300, hi = -1e300, scale = 0;
      for (const json& v : s["vertices"]) {
        const json& p = d["vertices"][v.get<int>()];
        const double dx = a - p[0].get<double>(), dy = b - p[1].get<double>();
        const double power = dx * dx + dy * dy - d["weights"][v.get<int>()].get<double>();
        lo = std::min(lo, power), hi = std::max(hi, power);
        scale = std::max(scale, dx * dx + dy * dy);
      }
      CHECK(hi - lo <= 1e-9 * scale);
      const json vault = eval(g, "vault");
      CHECK(vertical_residual(vault) < 1e-9);
      double zmax = 0;
      for (const json& p : vault["vertices"])
        zmax = std::max(zmax, p[2].get<double>());
      CHECK(zmax > 0);
    }
}
