#!/usr/bin/python3
"""End to end, as users run it (issue 8): `tirefit fit --data=FILE` as one
process (start-up, reading, seeding, fitting, the report) against the
Python script a user would write instead, also one process: import numpy and
scipy, numpy.loadtxt, scipy.optimize.least_squares (lm, analytic Jacobian)
from Beckman's start. Wall time against wall time, best of --repeat, in the
same run; also each one's peak RSS and minor page faults.

  end_to_end.py --tirefit=BIN --data=FILE.csv [--repeat=3]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

SCRIPT = r"""
import sys
import numpy as np
from scipy.optimize import least_squares
x, fz, y = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, usecols=(0, 1, 2), unpack=True)
def residuals(p):
    A, B, P = p
    return B * x * fz / (1.0 + np.abs(A * x) ** P) - y
def jacobian(p):
    A, B, P = p
    u = np.abs(A * x)
    up = u ** P
    den = 1.0 + up
    g = x * fz / den
    lnu = np.log(np.where(u > 0, u, 1.0))
    t = B * g * up / den
    return np.column_stack([-t * P / A, g, -t * lnu])
r = least_squares(residuals, [9.625, 31.0, 2.375], jac=jacobian, method="lm")
print(*r.x, 2 * r.cost)
"""


def run(command):
    """Wall seconds, the process's peak RSS (MB) and minor faults."""
    with tempfile.TemporaryFile() as err:
        begin = time.perf_counter()
        child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.perf_counter() - begin
        child.returncode = os.waitstatus_to_exitcode(status)
        if child.returncode != 0:
            err.seek(0)
            sys.exit("%s: exit %d: %s" % (command[0], child.returncode, err.read().decode().strip()))
    return wall, usage.ru_maxrss / 1024.0, usage.ru_minflt


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tirefit", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    with open(args.data, "rb") as f:  # both read it from the page cache
        while f.read(1 << 24):
            pass
    header = open(args.data).readline().strip().split(",")
    if header[:3] != ["slip_ratio", "fz", "fx"]:
        sys.exit("%s: the columns must be slip_ratio,fz,fx" % args.data)
    script = os.path.join(os.path.dirname(os.path.abspath(args.data)), "fit_script.py")
    with open(script, "w") as f:
        f.write(SCRIPT)
    commands = {
        "tirefit fit": [args.tirefit, "fit", "--data=" + args.data, "--format=json"],
        "python script (loadtxt + least_squares lm)": [sys.executable, script, args.data],
    }
    best = {}
    for what, command in commands.items():
        runs = [run(command) for _ in range(args.repeat)]
        wall, rss, faults = min(runs)
        best[what] = wall
        print(json.dumps({"kind": "end-to-end", "what": what, "data": args.data,
                          "seconds": wall, "maxrss_mb": rss, "minor_faults": faults}))
    tirefit, python = best["tirefit fit"], best["python script (loadtxt + least_squares lm)"]
    print("end to end on %s: tirefit fit %.3f s, Python script %.3f s: %.2fx (target <= 0.25x)"
          % (os.path.basename(args.data), tirefit, python, tirefit / python), file=sys.stderr)


if __name__ == "__main__":
    main()
