#!/usr/bin/env python3
"""graphs/vault_family.json: three instances of the sub-graph graphs/lib/masonry_vault.json,
checked against what their inputs say, by computations of this script's own:
- rise: the highest vertex stands exactly `rise` above the supports (z = 0), to 1e-9;
- span: the plan's vertices span exactly [0, span] in x and y;
- thickness: the loads sum to density * thickness * (the 3D area of the network's faces),
  the self-weight of a shell of that thickness (Loads' A3_i are thirds of face areas), 1e-9;
- links: after `--set s.value=8` the linked instance has span 8, rise 8/5, thickness 8/40,
  while the two given instances are unchanged (same bytes).
Usage: vault_family_test.py VAULTGRAPH GRAPHS_DIR"""
import json
import math
import subprocess
import sys


def run(cli, graph, *sets):
    args = [cli, "run", graph]
    for s in sets:
        args += ["--set", s]
    out = subprocess.run(args, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} exited {out.returncode}: {out.stderr}")
    return json.loads(out.stdout)


def area3(p, f):
    a = [p[f[1]][k] - p[f[0]][k] for k in range(3)]
    b = [p[f[2]][k] - p[f[0]][k] for k in range(3)]
    c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    return 0.5 * math.sqrt(sum(x * x for x in c))


def check(name, vault, span, rise, thickness, density=20.0):
    p, faces, loads = vault["vertices"], vault["faces"], vault["loads"]
    problems = []
    top = max(v[2] for v in p)
    if abs(top - rise) > 1e-9 * rise:
        problems.append(f"rise {top!r}, expected {rise!r}")
    for k, axis in ((0, "x"), (1, "y")):
        lo, hi = min(v[k] for v in p), max(v[k] for v in p)
        if lo != 0.0 or abs(hi - span) > 1e-12 * span:
            problems.append(f"plan {axis} in [{lo!r}, {hi!r}], expected [0, {span!r}]")
    weight = density * thickness * sum(area3(p, f) for f in faces)
    if abs(sum(loads) - weight) > 1e-9 * weight:
        problems.append(f"total load {sum(loads)!r} kN, self-weight {weight!r} kN")
    if vault.get("units", {}).get("load") != "kN":
        problems.append(f"units {vault.get('units')!r}")
    for msg in problems:
        print(f"FAIL {name}: {msg}")
    if not problems:
        print(f"ok {name}: span {span}, rise {top}, {len(p)} vertices, {sum(loads):.6g} kN")
    return not problems


def main(cli, graphs):
    graph = f"{graphs}/vault_family.json"
    ok = True
    r = run(cli, graph)
    ok &= check("small", r["small"], 3.0, 0.6, 0.08)
    ok &= check("large", r["large"], 6.0, 1.5, 0.2)
    ok &= check("linked", r["linked"], 5.0, 1.0, 0.125)
    r8 = run(cli, graph, "s.value=8")
    ok &= check("linked, s = 8", r8["linked"], 8.0, 8.0 / 5, 8.0 / 40)
    for name in ("small", "large"):
        if r8[name] != r[name]:
            print(f"FAIL {name} changed when only s.value did")
            ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
