#!/usr/bin/env python3
"""Where an Ipopt solve's time goes, from its log: the MUMPS calls (1 analysis, 2 numerical
factorization, 3 solve) counted and their wall time summed, and the factorizations the inertia
test rejected (Ipopt then raises the Hessian perturbation delta_w and factorizes again).

Run bench_safety in a directory whose ipopt.opt holds
    output_file ipopt.out
    file_print_level 7
(and print_timing_statistics yes for Ipopt's own breakdown), then: mumps_calls.py ipopt.out
"""
import re
import sys

count = {"1": 0, "2": 0, "3": 0}
wall = {"1": 0.0, "2": 0.0, "3": 0.0}
wrong_inertia = 0
started = 0.0
with open(sys.argv[1]) as log:
    for line in log:
        call = re.match(r"(Calling|Done with) MUMPS-(\d) .*wall\s+([\d.]+)", line)
        if call:
            if call.group(1) == "Calling":
                started = float(call.group(3))
            else:
                count[call.group(2)] += 1
                wall[call.group(2)] += float(call.group(3)) - started
        wrong_inertia += "Factorization failed with retval = 2" in line
names = {"1": "analyses", "2": "factorizations", "3": "solves"}
print(", ".join(f"{count[k]} {names[k]} {wall[k]:.2f} s" for k in "123") +
      f"; {wrong_inertia} factorizations of wrong inertia")
