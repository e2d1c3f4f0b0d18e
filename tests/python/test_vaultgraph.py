"""The Python module end to end: load, set, get (numpy arrays), stats, metrics, exports,
errors with diagnostics, and sweeps with one shared cache."""
import json
import os
import unittest

import numpy as np
import vaultgraph as vg

ROOT = os.environ["VAULTGRAPH_SOURCE_DIR"]
DOME = os.path.join(ROOT, "graphs", "dome.json")


class ModuleTest(unittest.TestCase):
    def test_network_arrays_satisfy_equilibrium(self):
        g = vg.load(DOME)
        net = g.get("vault")
        V, E, r, F = net["vertices"], net["edges"], net["force_densities"], net["loads"]
        self.assertIsInstance(V, np.ndarray)
        self.assertEqual(V.shape[1], 3)
        self.assertEqual(E.dtype, np.int32)  # read in place, not converted
        self.assertEqual(net["supported"].dtype, np.bool_)
        self.assertEqual(len(E), len(r))
        # vertical equilibrium recomputed with numpy: sum_j r_ij (z_i - z_j) = F_i (free i)
        lhs = np.zeros(len(V))
        np.add.at(lhs, E[:, 0], r * (V[E[:, 0], 2] - V[E[:, 1], 2]))
        np.add.at(lhs, E[:, 1], r * (V[E[:, 1], 2] - V[E[:, 0], 2]))
        free = ~net["supported"]
        self.assertLess(np.abs(lhs[free] - F[free]).max(), 1e-10)

    def test_network_arrays_are_read_only_views_that_keep_the_value(self):
        g = vg.load(DOME)
        net = g.get("vault")
        doc = json.loads(g.export("vault", "json"))  # the streamed NAME.json
        self.assertEqual(set(net), set(doc))
        for key in ("vertices", "faces", "edges", "force_densities", "loads", "weights",
                    "supported", "hidden", "reactions", "power_cell_areas", "axial_forces"):
            self.assertTrue(np.array_equal(net[key], np.array(doc[key]).reshape(net[key].shape)),
                            key)
        self.assertEqual(net["residual"], doc["residual"])
        V = net["vertices"]
        self.assertFalse(V.flags.writeable)
        self.assertFalse(V.flags.owndata)  # a view into the network, not a copy
        with self.assertRaises(ValueError):
            V[0, 0] = 1.0
        z = V[:, 2].copy()
        g.set("ld.density", 25.0)
        del g, net  # the arrays keep their network alive
        self.assertTrue(np.array_equal(V[:, 2], z))
        tri = vg.load(DOME).get("triangulation")
        self.assertEqual(tri["vertices"].shape[1], 2)
        self.assertEqual(tri["method"], "cgal_regular")

    def test_set_recomputes_only_downstream(self):
        g = vg.load(DOME)
        g.set("ld.thickness", 0.0)  # a plan pressure: heights linear in the load
        g.set("ld.plan_pressure", 1.0)
        rise1 = g.metric("vault", "rise")
        g.set("ld.plan_pressure", 2.0)
        self.assertAlmostEqual(g.metric("vault", "rise"), 2 * rise1, places=12)
        stats = g.stats()["nodes"]
        self.assertEqual(stats["pts"]["evaluations"], 1)
        self.assertEqual(stats["hs"]["evaluations"], 2)
        self.assertEqual(g.param("ld.plan_pressure"), 2.0)
        g.set("ld.plan_pressure", None)  # back to the default
        self.assertEqual(g.param("ld.plan_pressure"), 0.0)
        self.assertEqual(sorted(g.outputs), ["forces", "triangulation", "vault"])

    def test_value_nodes_set_through_links(self):
        g = vg.load(os.path.join(ROOT, "graphs", "span_vault.json"))
        self.assertAlmostEqual(g.get("rise"), 0.4, places=15)
        g.set("span.value", 3.0)
        self.assertAlmostEqual(g.get("rise"), 0.6, places=15)
        self.assertAlmostEqual(g.get("thickness"), 0.075, places=15)
        self.assertEqual(g.get("cells"), 25.0)
        with self.assertRaises(Exception) as linked:
            g.set("pts.nx", 5)
        self.assertIn("driven by the link 'cells.value'", str(linked.exception))
        t = vg.loads(json.dumps({"vaultgraph": 1, "nodes": {
            "on": {"type": "Toggle"}, "pick": {"type": "Choice", "params": {"choices": ["a", "b"]}},
            "p": {"type": "Point"}},
            "outputs": {"on": "on.value", "pick": "pick.value", "p": "p.point"}}))
        t.set("on.value", True)
        t.set("pick.value", "b")
        t.set("p.x", 2.0)
        self.assertEqual(t.get("on"), True)
        self.assertEqual(t.get("pick"), "b")
        self.assertEqual(list(t.get("p")), [2.0, 0.0])

    def test_numpy_values_can_be_set(self):
        g = vg.loads(json.dumps({"vaultgraph": 1, "nodes": {
            "a": {"type": "Number", "params": {"value": 1}},
            "b": {"type": "Math", "params": {"op": "mul", "b": 3}, "inputs": {"a": "a.value"}}},
            "outputs": {"b": "b.value"}}))
        g.set("a.value", np.float64(2.5))
        self.assertEqual(g.get("b"), 7.5)
        self.assertEqual(g.get("a.value"), 2.5)

    def test_exports(self):
        g = vg.load(DOME)
        svg = g.export("vault", "svg")
        self.assertTrue(svg.startswith(b"<svg") or b"<svg" in svg[:200])
        self.assertIn(b"element edge", g.export("vault", "ply"))
        with self.assertRaises(vg.GraphError):
            g.export("vault", "stl")

    def test_errors_carry_diagnostics(self):
        with self.assertRaises(vg.GraphError) as c:
            vg.loads('{"vaultgraph": 1, "nodes": {"a": {"type": "Numbr"}}, "outputs": {}}', "mine.json")
        d = c.exception.diagnostics[0]
        self.assertEqual(d["node"], "a")
        self.assertEqual(d["file"], "mine.json")
        self.assertIn("did you mean 'Number'", d["message"])
        g = vg.load(DOME)
        with self.assertRaises(vg.GraphError):
            g.set("hs.lods", 1)
        g.set("pts.layout", "explicit")  # without points: PointSet fails when evaluated
        with self.assertRaises(vg.EvaluationError) as c:
            g.get("vault")
        self.assertEqual(c.exception.diagnostics[0]["node"], "pts")
        self.assertIsInstance(c.exception, vg.Error)

    def test_metric_errors_name_the_metric_and_counts_are_ints(self):
        g = vg.load(DOME)
        with self.assertRaises(vg.GraphError) as c:
            g.metric("vault", "rse")
        message = c.exception.diagnostics[0]["message"]
        self.assertIn("metric 'rse'", message)
        self.assertIn("did you mean 'rise'", message)
        self.assertNotIn("metric 'metric'", message)
        hidden = g.metric("vault", "hidden")
        self.assertIsInstance(hidden, int)
        self.assertEqual(hidden, 0)
        self.assertIsInstance(g.metric("vault", "rise"), float)

    def test_describe_lists_params_and_outputs(self):
        g = vg.load(DOME)
        g.set("pts.nx", 9)
        d = g.describe()
        by = {p["address"]: p for p in d["params"]}
        self.assertEqual(by["pts.nx"]["value"], 9)  # the value set, not the file's 17
        self.assertEqual(by["pts.nx"]["kind"], "integer")
        self.assertEqual(by["pts.nx"]["type"], "PointSet")
        self.assertFalse(by["pts.nx"]["value_node"])
        self.assertIn("stress_potential", by["w.mode"]["choices"])
        self.assertEqual(by["w.phi"]["value"], "(x^2 + y^2)/2")
        self.assertEqual([o["name"] for o in d["outputs"]], sorted(g.outputs))
        self.assertEqual({o["name"]: o["port"] for o in d["outputs"]}["vault"], "hs.network")

    def test_sweep_shares_one_cache(self):
        rows = vg.sweep(DOME, vary={"ld.thickness": [0], "ld.plan_pressure": [0.5, 1, 2],
                                    "pts.seed": "1:2:2"},
                        metrics={"rise": "hs.network:rise"}, jobs=2)
        self.assertEqual([r["index"] for r in rows], list(range(6)))
        self.assertTrue(all(r["status"] == "ok" for r in rows))
        by = {(r["params"]["ld.plan_pressure"], r["params"]["pts.seed"]): r["metrics"]["rise"]
              for r in rows}
        self.assertAlmostEqual(by[(2, 1)], 4 * by[(0.5, 1)], places=10)  # heights scale with loads
        with self.assertRaises(vg.GraphError):
            vg.sweep(DOME, vary={"ld.plan_pressure": "1:2"}, metrics={"rise": "hs.network:rise"})

    def test_configure_process_memory(self):
        report = vg.configure_process_memory()
        self.assertEqual(set(report), {"malloc_tuned", "huge_page_bytes", "note"})
        self.assertTrue(report["malloc_tuned"])  # glibc
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            mode = f.read()
        thp = "[madvise]" in mode or "[always]" in mode
        if thp:
            self.assertGreater(report["huge_page_bytes"], 0)
        self.assertEqual(vg.configure_process_memory(), report)  # idempotent
        self.assertGreater(len(vg.load(DOME).get("vault")["vertices"]), 0)  # still works


if __name__ == "__main__":
    unittest.main()
