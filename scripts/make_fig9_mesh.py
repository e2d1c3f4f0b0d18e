#!/usr/bin/env python3
"""Writes graphs/data/fig9_shell.obj: a sea-shell-like ramp for paper Fig. 9, a triangle mesh
that overlaps itself in xy. Parameter domain (theta, s) in [0, 2.5 pi] x [0, 1]; the sheet
winds 1.25 times around the origin with radius rho = (1 + s) (1 + 0.1 theta / (2 pi)) and
height z = 0.12 theta, so the last quarter turn lies over the first one in xy (radii
[1.1, 2.2] over [1, 2]). Every parameter cell is split by the same diagonal, which is not
the regular one on half of them: RegularTriangulate's flip algorithm has work to do.
No two vertices coincide in xy (the radius grows from one turn to the next).
Usage: scripts/make_fig9_mesh.py [OUT]   (default graphs/data/fig9_shell.obj)
"""
import math
import os
import sys

NT, NS = 29, 5  # 30 x 6 = 180 vertices (paper: 180)
TURN = 2.5 * math.pi


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "graphs", "data",
                                                             "fig9_shell.obj")
    lines = ["# paper Fig. 9 set-up: a ramp overlapping itself in xy (scripts/make_fig9_mesh.py)"]
    for k in range(NT + 1):
        th = TURN * k / NT
        for j in range(NS + 1):
            rho = (1 + j / NS) * (1 + 0.1 * th / (2 * math.pi))
            lines.append("v %.12f %.12f %.12f" % (rho * math.cos(th), rho * math.sin(th),
                                                  0.12 * th))
    vid = lambda k, j: k * (NS + 1) + j + 1  # OBJ indices are 1-based
    for k in range(NT):
        for j in range(NS):  # counter-clockwise in xy
            lines.append("f %d %d %d" % (vid(k, j), vid(k, j + 1), vid(k + 1, j + 1)))
            lines.append("f %d %d %d" % (vid(k, j), vid(k + 1, j + 1), vid(k + 1, j)))
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
