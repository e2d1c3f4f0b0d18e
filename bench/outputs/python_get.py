#!/usr/bin/env python3
"""Python `Graph.get()` of a big network: graphs/dome.json at N x N points (default 317, about
10^5 vertices), evaluated once, then `get("vault")` timed REPS times (best and median).
usage: PYTHONPATH=build/python python_get.py [N] [REPS]"""
import os
import statistics
import sys
import time

import vaultgraph as vg

n = int(sys.argv[1]) if len(sys.argv) > 1 else 317
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 20
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
g = vg.load(os.path.join(root, "graphs", "dome.json"))
g.set("pts.nx", n)
g.set("pts.ny", n)
t0 = time.perf_counter()
net = g.get("vault")  # evaluates
first = time.perf_counter() - t0
times = []
for _ in range(reps):
    t0 = time.perf_counter()
    net = g.get("vault")
    times.append(time.perf_counter() - t0)
print(f"get('vault') at {len(net['vertices'])} vertices, {len(net['edges'])} edges: "
      f"best {min(times) * 1e3:.2f} ms, median {statistics.median(times) * 1e3:.2f} ms "
      f"over {reps} (first call, with evaluation: {first:.2f} s)")
