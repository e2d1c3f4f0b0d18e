"""`vaultgraph run --out DIR --format json,glb`: the .glb parsed back here, independently of
the writer (glTF 2.0 section 4.4 GLB layout), against the doubles of the JSON output, for a
dome placed 1e4 m from the origin: positions must round-trip to 1e-6 m.

usage: glb_roundtrip_test.py VAULTGRAPH GRAPH"""
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest

VAULTGRAPH, GRAPH = sys.argv[1:3]
del sys.argv[1:3]


def read_glb(data):
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and version == 2 and length == len(data), (magic, version, length)
    offset, chunks = 12, {}
    while offset < len(data):
        size, kind = struct.unpack_from("<I4s", data, offset)
        chunks[kind] = data[offset + 8:offset + 8 + size]
        offset += 8 + size
    return json.loads(chunks[b"JSON"]), chunks[b"BIN\x00"]


def accessor(doc, binary, index):
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC3": 3}[a["type"]]
    code = {5126: "f", 5125: "I"}[a["componentType"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    values = struct.unpack_from(f"<{a['count'] * width}{code}", binary, start)
    return [values[i:i + width] for i in range(0, len(values), width)]


class GlbTest(unittest.TestCase):
    def test_far_from_origin_positions_round_trip(self):
        with open(GRAPH) as f:
            graph = json.load(f)
        graph["nodes"]["pts"]["params"]["domain"] = {"rectangle": [9999, 9999, 10001, 10001]}
        graph["nodes"]["w"]["params"]["phi"] = "((x - 10000)^2 + (y - 10000)^2)/2"
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "far.json")
            with open(path, "w") as f:
                json.dump(graph, f)
            subprocess.run([VAULTGRAPH, "run", path, "--out", tmp, "--format", "json,glb"], check=True)
            with open(os.path.join(tmp, "vault.json")) as f:
                vault = json.load(f)
            with open(os.path.join(tmp, "vault.glb"), "rb") as f:
                doc, binary = read_glb(f.read())
        self.assertEqual(doc["asset"]["version"], "2.0")
        root = doc["nodes"][doc["scenes"][doc["scene"]]["nodes"][0]]
        h = 0.5 ** 0.5
        for got, want in zip(root["rotation"], [-h, 0, 0, h]):  # z-up -> y-up
            self.assertAlmostEqual(got, want, places=15)
        node = doc["nodes"][root["children"][0]]
        offset = node["translation"]
        self.assertGreater(min(offset[:2]), 9999)
        surface, lines = doc["meshes"][node["mesh"]]["primitives"]
        self.assertEqual((surface["mode"], lines["mode"]), (4, 1))
        positions = accessor(doc, binary, surface["attributes"]["POSITION"])
        self.assertEqual(len(positions), len(vault["vertices"]))
        worst = max(abs(p[k] + offset[k] - v[k]) for p, v in zip(positions, vault["vertices"]) for k in range(3))
        self.assertLess(worst, 1e-6)
        triangles = accessor(doc, binary, surface["indices"])
        self.assertEqual([t[0] for t in triangles], [i for f in vault["faces"] for i in f])
        edges = accessor(doc, binary, lines["indices"])
        self.assertEqual([e[0] for e in edges], [i for e in vault["edges"] for i in e])
        a = doc["accessors"][surface["attributes"]["POSITION"]]
        for k in range(3):
            self.assertEqual(a["min"][k], min(p[k] for p in positions))
            self.assertEqual(a["max"][k], max(p[k] for p in positions))

    def test_graph_file_may_ask_for_glb(self):
        with open(GRAPH) as f:
            graph = json.load(f)
        graph["outputs"] = {"vault": {"port": "hs.network", "formats": ["glb"]}}
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "g.json")
            with open(path, "w") as f:
                json.dump(graph, f)
            r = subprocess.run([VAULTGRAPH, "run", path, "--out", tmp], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(sorted(os.listdir(tmp)), ["g.json", "vault.glb"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
