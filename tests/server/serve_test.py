"""`vaultgraph serve` without a browser: static files and path traversal, the Origin check,
the session protocol over the WebSocket (binary geometry checked against `vaultgraph run`),
z-only updates of the vertices and replies in parts (both the same bytes as a whole reply),
float32 arrays (run's doubles rounded to the nearest float),
bad and oversized messages, a client that disconnects mid-evaluation, two clients seeing each
other's changes, a Path param refused (the server reads only the files the graph names), cancel (of the running evaluation and of those queued behind it), live
reload of the graph file (and a broken save), the loopback bind by default (the kernel's
listen table) and the --host warning, --open (the opener's
argument recorded by a fake $BROWSER / xdg-open; none or a failing one is a warning).

usage: serve_test.py VAULTGRAPH WEB_ROOT GRAPH"""
import json
import math
import os
import re
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from websocket_client import Closed, WebSocket  # noqa: E402

VAULTGRAPH, WEB_ROOT, GRAPH = sys.argv[1:4]
del sys.argv[1:4]


def start_server(graph, *extra):
    proc = subprocess.Popen([VAULTGRAPH, "serve", graph, "--port", "0", "--web-root", WEB_ROOT, *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    m = re.match(r"vaultgraph serve: http://([\d.]+):(\d+)/", line)
    if not m:
        proc.kill()
        raise RuntimeError(f"no URL printed: {line!r} {proc.stderr.read()}")
    return proc, "127.0.0.1", int(m.group(2))


def http_get(port, target, extra_headers=""):
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(f"GET {target} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n{extra_headers}\r\n".encode())
        data = b""
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    return int(head.split(b" ")[1]), body


def decode_arrays(message):
    """The binary reply format of docs/session-protocol.md, decoded independently."""
    (length,) = struct.unpack_from("<I", message, 0)
    header = json.loads(message[4:4 + length])
    kinds = {"float64": "d", "float32": "f", "int32": "i", "uint8": "B"}
    arrays = {}
    for a in header["arrays"]:
        if a.get("unchanged"):  # the client said it has this one ("known"): not sent
            assert "offset" not in a and "bytes" not in a
            continue
        assert a["offset"] % 8 == 0 and a["offset"] >= 4 + length
        kind = kinds[a["element"]]
        if "sparse_rows" in a:  # K row indices (int32, padded to 8), then those rows; the rest 0
            k, rows = a["sparse_rows"], a["shape"][0]
            width = math.prod(a["shape"][1:])
            index = struct.unpack_from(f"<{k}i", message, a["offset"])
            start = a["offset"] + (4 * k + 7) // 8 * 8
            assert a["bytes"] == start - a["offset"] + k * width * struct.calcsize(kind)
            sent = struct.unpack_from(f"<{k * width}{kind}", message, start)
            full = [0] * (rows * width)
            for j, row in enumerate(index):
                full[row * width:(row + 1) * width] = sent[j * width:(j + 1) * width]
            arrays[a["name"]] = tuple(full)
            continue
        count = a["bytes"] // struct.calcsize(kind)
        arrays[a["name"]] = struct.unpack_from(f"<{count}{kind}", message, a["offset"])
    return header, arrays


class Client:
    """A WebSocket client that keeps the pushes apart from the replies."""

    def __init__(self, port, **kw):
        self.ws = WebSocket("127.0.0.1", port, **kw)
        self.pushes = []
        self.next_id = 1
        self.hello = self.wait_push("hello")

    def _next(self):
        opcode, data = self.ws.recv()
        return (json.loads(data), None) if opcode == 1 else decode_arrays(data)

    def request(self, message, raw=None):
        rid = self.next_id
        self.next_id += 1
        self.ws.send(raw if raw is not None else json.dumps({**message, "id": rid}))
        while True:
            reply, arrays = self._next()
            if "push" in reply:
                self.pushes.append(reply)
                continue
            if raw is not None or reply.get("id") == rid:
                return reply, arrays

    def wait_push(self, kind, timeout=20):
        deadline = time.time() + timeout
        while time.time() < deadline:
            for i, p in enumerate(self.pushes):
                if p["push"] == kind:
                    return self.pushes.pop(i)
            reply, _ = self._next()
            if "push" in reply:
                self.pushes.append(reply)
        raise AssertionError(f"no '{kind}' push within {timeout} s; got {self.pushes}")


class ServeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp()
        cls.graph = os.path.join(cls.dir, "dome.json")
        shutil.copy(GRAPH, cls.graph)
        cls.proc, cls.host, cls.port = start_server(cls.graph)

    @classmethod
    def tearDownClass(cls):
        cls.proc.terminate()
        cls.proc.wait(10)
        shutil.rmtree(cls.dir)

    def run_json(self, *sets):
        args = [VAULTGRAPH, "run", self.graph]
        for s in sets:
            args += ["--set", s]
        return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)

    def test_static_files_and_no_path_traversal(self):
        status, body = http_get(self.port, "/")
        self.assertEqual(status, 200)
        self.assertIn(b"vaultgraph studio", body)
        status, _ = http_get(self.port, "/vendor/three.module.js")
        self.assertEqual(status, 200)
        # a file that exists one level above the web root must stay unreachable
        outside = os.path.join(os.path.dirname(os.path.abspath(WEB_ROOT)), "CMakeCache.txt")
        self.assertTrue(os.path.exists(outside))
        for target in ["/../CMakeCache.txt", "/%2e%2e/CMakeCache.txt", "/vendor/../../CMakeCache.txt",
                       "/..%2fCMakeCache.txt", "/" + os.path.abspath(outside), "//etc/passwd",
                       "/..\\CMakeCache.txt", "/index.html%00.js", "/nonexistent.js"]:
            status, body = http_get(self.port, target)
            self.assertEqual(status, 404, target)
            self.assertNotIn(b"CMAKE", body, target)

    def test_foreign_origin_cannot_open_the_websocket(self):
        with self.assertRaises(Closed) as caught:
            WebSocket("127.0.0.1", self.port, origin="http://example.com")
        self.assertIn("403", str(caught.exception))
        WebSocket("127.0.0.1", self.port, origin=f"http://127.0.0.1:{self.port}").close()

    def test_geometry_arrives_as_binary_arrays_equal_to_run(self):
        c = Client(self.port)
        graph = c.hello["graph"]
        self.assertEqual(graph["outputs"]["vault"], "hs.network")
        self.assertIn("HeightSolve", graph["types"])
        reply, arrays = c.request({"op": "get", "output": "vault", "binary": True})
        self.assertTrue(reply["ok"], reply)
        self.assertEqual(reply["type"], "ThrustNetwork")
        expected = self.run_json()["vault"]
        vertices = [arrays["vertices"][i:i + 3] for i in range(0, len(arrays["vertices"]), 3)]
        self.assertEqual(len(vertices), len(expected["vertices"]))
        for got, want in zip(vertices, expected["vertices"]):
            self.assertEqual(list(got), want)  # the same doubles, bit for bit
        self.assertEqual(list(arrays["edges"]), [i for e in expected["edges"] for i in e])
        # the rise metric against max z minus the lowest support, from run's JSON
        supports = [v[2] for v, s in zip(expected["vertices"], expected["supported"]) if s]
        rise = max(v[2] for v in expected["vertices"]) - min(supports)
        self.assertAlmostEqual(reply["metrics"]["rise"], rise, places=12)
        # "arrays": a list sends only those arrays, the same bytes; false only type and metrics
        full = arrays
        reply, arrays = c.request({"op": "get", "output": "vault", "binary": True,
                                   "arrays": ["edges", "vertices"]})
        self.assertTrue(reply["ok"], reply)
        self.assertEqual(sorted(arrays), ["edges", "vertices"])
        self.assertEqual(arrays["vertices"], full["vertices"])
        self.assertEqual(arrays["edges"], full["edges"])
        reply, arrays = c.request({"op": "get", "output": "vault", "binary": True, "arrays": False})
        self.assertTrue(reply["ok"], reply)
        self.assertIsNone(arrays)
        self.assertNotIn("value", reply)
        self.assertAlmostEqual(reply["metrics"]["rise"], rise, places=12)
        reply, _ = c.request({"op": "get", "output": "vault", "binary": True, "arrays": ["vertexes"]})
        self.assertFalse(reply["ok"])
        self.assertIn("no array 'vertexes' in this value (it has vertices, ", reply["error"][0]["message"])
        reply, _ = c.request({"op": "get", "output": "vault", "binary": True, "arrays": "all"})
        self.assertFalse(reply["ok"])
        self.assertIn('"arrays" must be', reply["error"][0]["message"])
        # a power diagram: its arrays (the force diagram) equal its JSON form's members
        reply, arrays = c.request({"op": "get", "output": "dual.diagram", "binary": True})
        self.assertTrue(reply["ok"], reply)
        self.assertEqual(reply["type"], "PowerDiagram")
        self.assertNotIn("power_cells", reply["value"])  # as two arrays, not JSON text
        diagram, _ = c.request({"op": "get", "output": "dual.diagram"})
        diagram = diagram["value"]
        self.assertEqual(list(arrays["dual_edges"]), [c for e in diagram["dual_edges"] for p in e for c in p])
        self.assertEqual(list(arrays["edges"]), [i for e in diagram["edges"] for i in e])
        offsets, points = arrays["power_cell_offsets"], arrays["power_cell_points"]
        self.assertEqual(len(offsets), len(diagram["power_cells"]) + 1)
        for i, cell in enumerate(diagram["power_cells"]):
            self.assertEqual(list(points[2 * offsets[i]:2 * offsets[i + 1]]), [c for p in cell for c in p])
        self.assertEqual(reply["value"]["segments"], diagram["segments"])
        # a value without arrays gets the ordinary JSON reply
        reply, arrays = c.request({"op": "get", "output": "forces", "binary": True})
        self.assertTrue(reply["ok"])
        self.assertIsNone(arrays)
        self.assertEqual(reply["value"]["count"], self.run_json()["forces"]["count"])
        c.ws.close()

    def test_known_arrays_are_not_sent_again(self):
        c = Client(self.port)
        get = {"op": "get", "output": "vault", "binary": True}
        reply, first = c.request(get)
        digests = {a["name"]: a["digest"] for a in reply["arrays"]}
        self.assertEqual(len(set(digests.values())), len(digests))  # different arrays, different digests
        # the same value again, every digest known: nothing but the header
        reply, arrays = c.request({**get, "known": digests})
        self.assertTrue(reply["ok"], reply)
        self.assertEqual(arrays, {})
        self.assertTrue(all(a["unchanged"] for a in reply["arrays"]))
        self.assertEqual({a["name"]: a["digest"] for a in reply["arrays"]}, digests)
        # a digest that differs from the array's: the array is sent
        reply, arrays = c.request({**get, "arrays": ["faces"], "known": {"faces": "0" * 16}})
        self.assertEqual(arrays["faces"], first["faces"])
        # a HeightSolve-side change: only the arrays that differ from run's before the change
        # come again, equal to run --set's; the ones left out are run --set's too
        try:
            reply, _ = c.request({"op": "set", "param": "ld.density", "value": 30})
            self.assertTrue(reply["ok"], reply)
            reply, arrays = c.request({**get, "known": digests})
            self.assertTrue(reply["ok"], reply)
            before, after = self.run_json()["vault"], self.run_json("ld.density=30")["vault"]
            flat = lambda rows: [x for r in rows for x in r] if rows and isinstance(rows[0], list) else list(rows)
            for a in reply["arrays"]:
                name = a["name"]
                if a.get("unchanged"):
                    self.assertEqual(flat(after[name]), flat(before[name]), f"{name} was left out but changed")
                else:
                    self.assertNotEqual(flat(after[name]), flat(before[name]), f"{name} was sent but did not change")
                    self.assertEqual([float(x) for x in arrays[name]], [float(x) for x in flat(after[name])], name)
            self.assertIn("vertices", arrays)
            self.assertNotIn("faces", arrays)
            self.assertNotIn("edges", arrays)
        finally:
            c.request({"op": "set", "param": "ld.density", "value": 20.0})
        reply, _ = c.request({**get, "known": {"faces": 7}})
        self.assertFalse(reply["ok"])
        self.assertIn('"known" must be an object of array names to digests', reply["error"][0]["message"])
        # "timing": the server's times, only when asked (replies are otherwise the same bytes)
        reply, _ = c.request({**get, "arrays": False, "timing": True})
        self.assertGreaterEqual(reply["timing"]["evaluate_ms"], 0)
        self.assertGreaterEqual(reply["timing"]["queued_ms"], 0)
        reply, _ = c.request({**get, "arrays": False})
        self.assertNotIn("timing", reply)
        c.ws.close()

    def test_sparse_rows_reproduce_the_full_arrays(self):
        c = Client(self.port)
        get = {"op": "get", "output": "vault", "binary": True}
        full_reply, full = c.request(get)
        reply, sparse = c.request({**get, "sparse": True})
        self.assertTrue(reply["ok"], reply)
        by_name = {a["name"]: a for a in reply["arrays"]}
        # run's reactions: non-zero at the supports only, so those rows alone are sent
        vault = self.run_json()["vault"]
        nonzero = [i for i, r in enumerate(vault["reaction_vectors"]) if any(x != 0 for x in r)]
        self.assertGreater(len(nonzero), 0)
        self.assertLess(2 * len(nonzero), len(vault["vertices"]))
        self.assertEqual(by_name["reaction_vectors"].get("sparse_rows"), len(nonzero))
        self.assertNotIn("sparse_rows", by_name["vertices"])  # no zero rows: sent whole
        self.assertLess(reply["message_bytes"], full_reply["message_bytes"] - 20 * len(vault["vertices"]))
        # bit for bit the full arrays (digests too), and run's reactions
        self.assertEqual(set(sparse), set(full))
        for name, a in by_name.items():
            kind = {"float64": "d", "int32": "i", "uint8": "B"}[a["element"]]
            self.assertEqual(struct.pack(f"<{len(full[name])}{kind}", *full[name]),
                             struct.pack(f"<{len(sparse[name])}{kind}", *sparse[name]), name)
        self.assertEqual([a["digest"] for a in reply["arrays"]], [a["digest"] for a in full_reply["arrays"]])
        self.assertEqual(list(sparse["reaction_vectors"]), [x for r in vault["reaction_vectors"] for x in r])
        reply, _ = c.request({**get, "sparse": 1})
        self.assertFalse(reply["ok"])
        self.assertIn('"sparse" must be true or false', reply["error"][0]["message"])
        c.ws.close()

    def test_z_only_update_and_parts_reproduce_the_full_message(self):
        c = Client(self.port)
        get = {"op": "get", "output": "vault", "binary": True}
        reply, first = c.request(get)
        by_name = {a["name"]: a for a in reply["arrays"]}
        self.assertEqual(set(a["name"] for a in reply["arrays"] if "xy_digest" in a),
                         {"vertices", "reaction_vectors"})  # the [n, 3] doubles
        digests = {n: a["digest"] for n, a in by_name.items()}
        xy = {n: a["xy_digest"] for n, a in by_name.items() if "xy_digest" in a}
        try:
            # a HeightSolve param: the vertices' x, y stay, so only their z is sent
            reply, _ = c.request({"op": "set", "param": "hs.target_rise", "value": 0.7})
            self.assertTrue(reply["ok"], reply)
            reply, z_only = c.request({**get, "known": digests, "known_xy": xy})
            self.assertTrue(reply["ok"], reply)
            vertices = next(a for a in reply["arrays"] if a["name"] == "vertices")
            n = vertices["shape"][0]
            self.assertTrue(vertices.get("z_only"), vertices)
            self.assertEqual(vertices["bytes"], 8 * n)
            self.assertEqual(vertices["xy_digest"], xy["vertices"])
            # x, y from the first reply and z as sent: bit for bit the full array of a fresh get
            _, full = c.request(get)
            rebuilt = [first["vertices"][3 * i + k] if k < 2 else z_only["vertices"][i]
                       for i in range(n) for k in range(3)]
            self.assertEqual(struct.pack(f"<{3 * n}d", *rebuilt), struct.pack(f"<{3 * n}d", *full["vertices"]))
            # and run --set's
            after = self.run_json("hs.target_rise=0.7")["vault"]
            self.assertEqual(rebuilt, [x for v in after["vertices"] for x in v])
            self.assertNotEqual(rebuilt, list(first["vertices"]))
            # a wrong xy digest: the whole array
            reply, arrays = c.request({**get, "arrays": ["vertices"], "known_xy": {"vertices": "0" * 16}})
            self.assertNotIn("z_only", reply["arrays"][0])
            self.assertEqual(arrays["vertices"], full["vertices"])
        finally:
            c.request({"op": "set", "param": "hs.target_rise", "value": 0.0})
        # "part_bytes": the same message, cut into binary messages of at most that many bytes
        def binary_message():
            while True:
                opcode, data = c.ws.recv()
                if opcode == 2:
                    return data
                self.assertIn("push", json.loads(data))  # the set's "changed" push
        c.ws.send(json.dumps({**get, "id": "whole"}))
        whole = binary_message()
        (length,) = struct.unpack_from("<I", whole, 0)
        self.assertEqual(json.loads(whole[4:4 + length])["message_bytes"], len(whole))
        c.ws.send(json.dumps({**get, "id": "whole", "part_bytes": 4096}))
        parts = []
        while sum(map(len, parts)) < len(whole):
            parts.append(binary_message())
        self.assertEqual(b"".join(parts), whole)
        self.assertEqual(len(parts[0]), max(4096, 4 + length))  # the first holds the header
        self.assertTrue(all(len(p) == 4096 for p in parts[1:-1]))
        self.assertGreater(len(parts), 2)
        # bad "part_bytes" and "known_xy": error replies
        reply, _ = c.request({**get, "part_bytes": 100})
        self.assertFalse(reply["ok"])
        self.assertIn('"part_bytes" must be an integer >= 1024', reply["error"][0]["message"])
        reply, _ = c.request({**get, "known_xy": ["vertices"]})
        self.assertFalse(reply["ok"])
        self.assertIn('"known_xy" must be an object of array names to digests', reply["error"][0]["message"])
        c.ws.close()

    def test_of_z_only_and_sparse_rows_the_smaller_goes(self):
        # a load change keeps the reactions' horizontal parts (r_e and the plan fix them):
        # both forms are possible for the reaction vectors, and their supports' rows are smaller
        c = Client(self.port)
        get = {"op": "get", "output": "vault", "binary": True, "sparse": True}
        reply, _ = c.request(get)
        known = {a["name"]: a["digest"] for a in reply["arrays"]}
        xy = {a["name"]: a["xy_digest"] for a in reply["arrays"] if "xy_digest" in a}
        try:
            self.assertTrue(c.request({"op": "set", "param": "ld.density", "value": 30})[0]["ok"])
            reply, arrays = c.request({**get, "known": known, "known_xy": xy})
            by_name = {a["name"]: a for a in reply["arrays"]}
            self.assertEqual(by_name["reaction_vectors"]["xy_digest"], xy["reaction_vectors"])  # z_only was possible
            self.assertNotIn("z_only", by_name["reaction_vectors"])
            k = by_name["reaction_vectors"]["sparse_rows"]
            self.assertLess(by_name["reaction_vectors"]["bytes"], 8 * by_name["reaction_vectors"]["shape"][0])
            self.assertEqual(list(arrays["reaction_vectors"]),
                             [x for r in self.run_json("ld.density=30")["vault"]["reaction_vectors"] for x in r])
            self.assertGreater(k, 0)
            self.assertTrue(by_name["vertices"]["z_only"])  # no zero rows: z alone is smaller
        finally:
            c.request({"op": "set", "param": "ld.density", "value": 20.0})
        c.ws.close()

    def test_float32_arrays_are_the_nearest_floats_of_the_doubles(self):
        c = Client(self.port)
        get = {"op": "get", "output": "vault", "binary": True, "sparse": True}
        narrowed = ["force_densities", "axial_forces", "reaction_vectors", "vertices"]
        to_float = lambda xs: list(struct.unpack(f"<{len(xs)}f", struct.pack(f"<{len(xs)}f", *xs)))
        full_reply, full = c.request(get)
        reply, arrays = c.request({**get, "float32": narrowed})
        self.assertTrue(reply["ok"], reply)
        by_name, full_by_name = ({a["name"]: a for a in r["arrays"]} for r in (reply, full_reply))
        vault = self.run_json()["vault"]
        flat = lambda rows: [x for r in rows for x in r] if rows and isinstance(rows[0], list) else list(rows)
        for name, a in by_name.items():
            if name in narrowed:  # run's doubles rounded to the nearest float, half the bytes
                self.assertEqual(a["element"], "float32", name)
                self.assertEqual(list(arrays[name]), to_float(flat(vault[name])), name)
                k, width = a.get("sparse_rows"), math.prod(a["shape"][1:])
                self.assertEqual(a["bytes"], 4 * len(arrays[name]) if k is None else (4 * k + 7) // 8 * 8 + 4 * k * width, name)
            else:  # the others as they were
                self.assertEqual(a["element"], full_by_name[name]["element"], name)
                self.assertEqual(arrays[name], full[name], name)
            # the digests are those of the value's own arrays (the doubles)
            self.assertEqual(a["digest"], full_by_name[name]["digest"], name)
        self.assertEqual(by_name["reaction_vectors"].get("sparse_rows"), full_by_name["reaction_vectors"].get("sparse_rows"))
        saved = sum(full_by_name[name]["bytes"] for name in narrowed) / 2
        self.assertLess(reply["message_bytes"], full_reply["message_bytes"] - 0.95 * saved)
        # a HeightSolve move with x, y known: the z column alone, as floats
        xy = {"vertices": full_by_name["vertices"]["xy_digest"]}
        try:
            reply, _ = c.request({"op": "set", "param": "hs.target_rise", "value": 0.7})
            self.assertTrue(reply["ok"], reply)
            reply, arrays = c.request({**get, "known_xy": xy, "float32": ["vertices"], "arrays": ["vertices"]})
            vertices = reply["arrays"][0]
            self.assertEqual((vertices["element"], vertices.get("z_only"), vertices["bytes"]),
                             ("float32", True, 4 * len(vault["vertices"])))
            after = self.run_json("hs.target_rise=0.7")["vault"]
            self.assertEqual(list(arrays["vertices"]), to_float([v[2] for v in after["vertices"]]))
        finally:
            c.request({"op": "set", "param": "hs.target_rise", "value": 0.0})
        for bad, message in [(["faces"], "\"float32\" names 'faces', an array of int32, not float64"),
                             (["loads"], "\"float32\" names 'loads', which is not sent"),
                             ("all", '"float32" must be a list of array names'),
                             ([1], '"float32" must be a list of array names')]:
            reply, _ = c.request({**get, "arrays": ["vertices", "faces"], "float32": bad})
            self.assertFalse(reply["ok"], bad)
            self.assertIn(message, reply["error"][0]["message"], bad)
        c.ws.close()

    def test_bad_and_oversized_messages_get_error_replies(self):
        c = Client(self.port)
        reply, _ = c.request(None, raw="this is not json")
        self.assertFalse(reply["ok"])
        self.assertTrue(reply["error"][0]["text"].startswith("<request>:1:1: error: JSON syntax"))
        reply, _ = c.request(None, raw=b"\x00\x01binary")
        self.assertFalse(reply["ok"])
        self.assertIn("text messages", reply["error"][0]["message"])
        reply, _ = c.request(None, raw=json.dumps({"op": "get", "output": "x" * (2 << 20)}))
        self.assertFalse(reply["ok"])
        self.assertIn("over the limit", reply["error"][0]["message"])
        reply, _ = c.request({"op": "frobnicate"})
        self.assertFalse(reply["ok"])
        self.assertIn("unknown op", reply["error"][0]["message"])
        reply, _ = c.request({"op": "get", "output": "nope", "binary": True})
        self.assertFalse(reply["ok"])
        # the connection is still served
        reply, _ = c.request({"op": "outputs"})
        self.assertEqual(reply["value"], ["forces", "triangulation", "vault"])
        # beyond the hard limit the connection closes (1009), the server goes on
        with self.assertRaises((Closed, OSError)):  # a close frame, or the socket reset
            c.request(None, raw="x" * (17 << 20))
        reply, _ = Client(self.port).request({"op": "outputs"})
        self.assertTrue(reply["ok"])

    def test_a_path_param_cannot_be_pointed_at_another_file(self):
        c, other = Client(self.port), Client(self.port)
        for value in ["/etc/passwd", "../../CMakeCache.txt"]:
            reply, _ = c.request({"op": "set", "param": "pts.file", "value": value})
            self.assertFalse(reply["ok"], reply)
            error = reply["error"][0]
            self.assertEqual((error["node"], error["pointer"]), ("pts", "/nodes/pts/params/file"))
            self.assertIn("the studio reads only the graph file and the files it names", error["text"])
        self.assertIsNone(c.request({"op": "param", "param": "pts.file"})[0]["value"])
        # nothing changed: the other client hears of no change, the vault is run's
        reply, arrays = other.request({"op": "get", "output": "vault", "binary": True})
        self.assertEqual([p for p in other.pushes if p["push"] == "changed"], [])
        self.assertEqual(len(arrays["vertices"]) // 3, len(self.run_json()["vault"]["vertices"]))
        # other params, strings included, are set as before
        self.assertTrue(c.request({"op": "set", "param": "w.phi", "value": "(x^2 + y^2)/2"})[0]["ok"])

    def test_disconnect_mid_evaluation_and_two_clients(self):
        a, b = Client(self.port), Client(self.port)
        try:
            reply, _ = a.request({"op": "set", "param": "pts.nx", "value": 160})
            self.assertTrue(reply["ok"])
            pushed = b.wait_push("changed")
            self.assertEqual((pushed["param"], pushed["value"]), ("pts.nx", 160))
            a.ws.send(json.dumps({"op": "get", "output": "vault", "binary": True, "id": 99}))
            a.ws.close()  # gone before the evaluation ends
            reply, arrays = b.request({"op": "get", "output": "vault", "binary": True})
            self.assertTrue(reply["ok"])
            expected = self.run_json("pts.nx=160")["vault"]["vertices"]
            self.assertEqual(len(arrays["vertices"]) // 3, len(expected))
        finally:
            reply, _ = b.request({"op": "set", "param": "pts.nx", "value": 17})
            self.assertTrue(reply["ok"])

    def test_cancel_stops_the_running_and_the_queued_evaluations(self):
        c = Client(self.port)
        try:
            reply, _ = c.request({"op": "set", "param": "pts.nx", "value": 200})
            self.assertTrue(reply["ok"])
            reply, _ = c.request({"op": "set", "param": "pts.ny", "value": 200})
            self.assertTrue(reply["ok"])
            c.ws.send(json.dumps({"op": "get", "output": "vault", "binary": True, "id": 101}))
            c.ws.send(json.dumps({"op": "get", "output": "forces", "id": 102}))  # queued behind it
            progress = c.wait_push("progress", timeout=60)  # the self-weight fixed point runs
            self.assertEqual(progress["node"], "hs")
            self.assertTrue(progress["message"].startswith("iteration 0 of at most 100"), progress)
            replies = {}
            c.ws.send(json.dumps({"op": "cancel", "id": 103}))
            while len(replies) < 3:
                reply, _ = c._next()
                if "push" not in reply:
                    replies[reply["id"]] = reply
            self.assertTrue(replies[103]["ok"])
            self.assertFalse(replies[101]["ok"])
            self.assertEqual(replies[101]["error"][0]["node"], "hs")
            self.assertIn("evaluation cancelled", replies[101]["error"][0]["message"])
            # the request queued before the cancel is not evaluated (it would run again)
            self.assertFalse(replies[102]["ok"])
            self.assertIn("cancelled before it was evaluated", replies[102]["error"][0]["message"])
            # after it the server evaluates again
            reply, _ = c.request({"op": "get", "output": "forces"})
            self.assertTrue(reply["ok"], reply)
        finally:
            for p in ("pts.nx", "pts.ny"):
                reply, _ = c.request({"op": "set", "param": p, "value": 17})
                self.assertTrue(reply["ok"])

    def test_zz_live_reload_and_broken_save(self):
        c = Client(self.port)
        with open(self.graph) as f:
            text = f.read()
        with open(self.graph, "w") as f:
            f.write(text.replace('"nx": 17, "ny": 17', '"nx": 9, "ny": 9'))
        push = c.wait_push("reload")
        self.assertTrue(push["ok"], push)
        pts = next(n for n in push["graph"]["nodes"] if n["id"] == "pts")
        self.assertEqual(pts["params"]["nx"], 9)
        reply, arrays = c.request({"op": "get", "output": "vault", "binary": True})
        self.assertEqual(len(arrays["vertices"]) // 3, len(self.run_json()["vault"]["vertices"]))
        last_good = len(arrays["vertices"])
        time.sleep(0.05)
        with open(self.graph, "w") as f:
            f.write(text.replace('"nx": 17,', '"nx": "many",'))
        push = c.wait_push("reload")
        self.assertFalse(push["ok"])
        error = push["error"][0]
        self.assertEqual(error["line"], 6)  # where "nx": "many" stands
        self.assertEqual(error.get("node"), "pts")
        self.assertIn("dome.json:6:", error["text"])
        # the last good graph is still served
        reply, arrays = c.request({"op": "get", "output": "vault", "binary": True})
        self.assertTrue(reply["ok"])
        self.assertEqual(len(arrays["vertices"]), last_good)
        with open(self.graph, "w") as f:
            f.write(text)
        self.assertTrue(c.wait_push("reload")["ok"])


    def test_zzz_a_reload_keeps_the_caches(self):
        """A save that changes only the Loads node's density runs only the cone below it."""
        c = Client(self.port)
        self.assertTrue(c.request({"op": "get", "output": "vault"})[0]["ok"])
        before = c.request({"op": "stats"})[0]["value"]["nodes"]
        with open(self.graph) as f:
            text = f.read()
        time.sleep(0.05)
        with open(self.graph, "w") as f:
            f.write(text.replace('"density": 20.0', '"density": 25.0'))
        try:
            self.assertTrue(c.wait_push("reload")["ok"])
            reply, _ = c.request({"op": "get", "output": "vault"})
            after = c.request({"op": "stats"})[0]["value"]["nodes"]
            heavier = self.run_json()["vault"]
        finally:
            with open(self.graph, "w") as f:
                f.write(text)
        self.assertEqual(reply["value"]["vertices"], heavier["vertices"])
        for node in ["pts", "w", "rt", "dual", "fd"]:
            self.assertEqual(after[node]["evaluations"], before[node]["evaluations"], f"{node} ran again")
        for node in ["ld", "hs"]:
            self.assertGreater(after[node]["evaluations"], before[node]["evaluations"], f"{node} did not run")
        self.assertTrue(c.wait_push("reload")["ok"])
    def test_zzzz_an_editor_saving_by_rename_reloads(self):
        """Editors that write a new file and rename it over the old one (vim, most IDEs)."""
        c = Client(self.port)
        with open(self.graph) as f:
            text = f.read()
        time.sleep(0.05)
        for content in [text.replace('"nx": 17, "ny": 17', '"nx": 9, "ny": 9'), text]:
            temporary = self.graph + ".swp"
            with open(temporary, "w") as f:
                f.write(content)
            os.replace(temporary, self.graph)
            push = c.wait_push("reload")
            self.assertTrue(push["ok"], push)
            pts = next(n for n in push["graph"]["nodes"] if n["id"] == "pts")
            self.assertEqual(pts["params"]["nx"], json.loads(content)["nodes"]["pts"]["params"]["nx"])


def listening_addresses(port):
    """The local addresses the kernel lists as listening on TCP `port` (/proc/net/tcp{,6})."""
    found = []
    for table in ["/proc/net/tcp", "/proc/net/tcp6"]:
        if not os.path.exists(table):
            continue
        with open(table) as f:
            for line in f.readlines()[1:]:
                local, state = line.split()[1], line.split()[3]
                address, hex_port = local.split(":")
                if int(hex_port, 16) == port and state == "0A":  # TCP_LISTEN
                    found.append(address)
    return found


class HostTest(unittest.TestCase):
    def test_default_binds_the_loopback_address_only(self):
        proc, _, port = start_server(GRAPH)
        try:
            self.assertEqual(listening_addresses(port), ["0100007F"])  # 127.0.0.1, little-endian hex
        finally:
            proc.terminate()
            proc.wait(10)
        self.assertNotIn("warning", proc.stderr.read())

    def test_binding_all_interfaces_warns(self):
        proc, _, port = start_server(GRAPH, "--host", "0.0.0.0")
        try:
            self.assertEqual(listening_addresses(port), ["00000000"])  # every interface
            status, _ = http_get(port, "/")
            self.assertEqual(status, 200)
        finally:
            proc.terminate()
            proc.wait(10)
        self.assertIn("warning: serving on 0.0.0.0", proc.stderr.read())

    def test_missing_graph_is_a_located_error(self):
        r = subprocess.run([VAULTGRAPH, "serve", "/nonexistent/g.json", "--port", "0", "--web-root", WEB_ROOT],
                           capture_output=True, text=True, timeout=20)
        self.assertEqual(r.returncode, 1)
        self.assertIn("/nonexistent/g.json", r.stderr)
        self.assertEqual(r.stdout, "")


class OpenTest(unittest.TestCase):
    """--open starts $BROWSER, else xdg-open, with the URL as its one argument; a missing or
    failing opener is a warning and the server goes on."""

    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.bin = os.path.join(self.dir, "bin")
        os.mkdir(self.bin)

    def tearDown(self):
        shutil.rmtree(self.dir)

    def fake_opener(self, name, exit_code=0):
        """A program `name` in self.bin that writes its arguments (one a line) to name.args."""
        path = os.path.join(self.bin, name)
        with open(path, "w") as f:
            f.write(f"#!/bin/sh\nprintf '%s\\n' \"$@\" > '{path}.tmp'\nmv '{path}.tmp' '{path}.args'\nexit {exit_code}\n")
        os.chmod(path, 0o755)
        return path

    def recorded(self):
        """{opener: its arguments} of the fake openers that ran."""
        return {name[:-5]: open(os.path.join(self.bin, name)).read().splitlines()
                for name in os.listdir(self.bin) if name.endswith(".args")}

    def serve_with_open(self, env, opener_runs=True):
        """Serves GRAPH with --open; returns the printed URL, the arguments each fake opener got
        and the server's stderr, once the server answered a request after the opener."""
        proc = subprocess.Popen([VAULTGRAPH, "serve", GRAPH, "--port", "0", "--web-root", WEB_ROOT, "--open"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        try:
            line = proc.stdout.readline()
            m = re.match(r"vaultgraph serve: (http://127\.0\.0\.1:(\d+)/)\n", line)
            self.assertTrue(m, line)
            deadline = time.time() + 10
            while opener_runs and not self.recorded() and time.time() < deadline:
                time.sleep(0.05)
            time.sleep(0.3)  # a failing opener's warning comes once it exited
            status, body = http_get(int(m.group(2)), "/")  # the server goes on
            self.assertEqual(status, 200)
            self.assertIn(b"vaultgraph studio", body)
        finally:
            proc.terminate()
            proc.wait(10)
        return m.group(1), self.recorded(), proc.stderr.read()

    def env(self, **extra):
        env = {k: v for k, v in os.environ.items() if k != "BROWSER"}
        env["PATH"] = self.bin + ":/usr/bin:/bin"
        env.update(extra)
        return env

    def test_open_runs_xdg_open_with_the_url(self):
        self.fake_opener("xdg-open")
        url, recorded, stderr = self.serve_with_open(self.env())
        self.assertEqual(recorded, {"xdg-open": [url]})
        self.assertNotIn("warning", stderr)

    def test_open_prefers_browser_over_xdg_open(self):
        self.fake_opener("xdg-open")
        browser = self.fake_opener("my-browser")
        url, recorded, stderr = self.serve_with_open(self.env(BROWSER=f"{browser}:firefox"))
        self.assertEqual(recorded, {"my-browser": [url]})
        self.assertNotIn("warning", stderr)

    def test_open_without_an_opener_warns_and_serves(self):
        env = self.env()
        env["PATH"] = self.bin  # empty: no xdg-open anywhere
        url, recorded, stderr = self.serve_with_open(env, opener_runs=False)
        self.assertEqual(recorded, {})
        self.assertIn(f"warning: could not open {url}: cannot start 'xdg-open'", stderr)

    def test_a_failing_opener_is_a_warning(self):
        self.fake_opener("xdg-open", exit_code=3)
        url, recorded, stderr = self.serve_with_open(self.env())
        self.assertEqual(recorded, {"xdg-open": [url]})
        self.assertIn(f"warning: 'xdg-open' could not open {url} (exit 3)", stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
