#!/usr/bin/env python3
"""Writes a CSV of N x N jittered-grid points on [-1, 1]^2 (header "x,y"), for the
point-file benchmark: `make_points_csv.py 1000 points.csv` gives 10^6 points (~40 MB; not
committed). Deterministic: the same N gives the same bytes."""
import random
import sys


def main(n, path):
    rng = random.Random(3)
    h = 2.0 / (n - 1)
    with open(path, "w") as f:
        f.write("x,y\n")
        for j in range(n):
            for i in range(n):
                x, y = -1.0 + i * h, -1.0 + j * h
                if 0 < i < n - 1:
                    x += (rng.random() - 0.5) * 0.5 * h
                if 0 < j < n - 1:
                    y += (rng.random() - 0.5) * 0.5 * h
                f.write(f"{x!r},{y!r}\n")


if __name__ == "__main__":
    main(int(sys.argv[1]), sys.argv[2])
