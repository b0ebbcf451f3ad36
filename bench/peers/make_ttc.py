#!/usr/bin/python3
"""Writes a TTC / Calspan ASCII run file of N rows (default 1 000 000) and 21
channels for the ingestion benchmark: a title, the channel and unit lines, then
tab-separated rows at 4 decimals (172 MB for 1 M rows). Seeded: the same bytes
every run.

  make_ttc.py --out=rig-1m.dat [--rows=N]
"""

import argparse

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--rows", type=int, default=1_000_000)
    args = ap.parse_args()
    n = args.rows
    rng = np.random.default_rng(1)
    t = np.arange(n) * 0.01
    cols = {
        "ET": t, "V": np.full(n, 40.0), "N": rng.normal(500, 5, n), "SA": 12 * np.sin(t / 3),
        "IA": np.full(n, 2.0), "RL": rng.normal(22, 0.1, n), "RE": rng.normal(23, 0.1, n),
        "P": rng.normal(83, 0.3, n), "FX": rng.normal(0, 30, n), "FY": -1500 * np.sin(t / 3),
        "FZ": rng.normal(-1100, 20, n), "MX": rng.normal(0, 5, n), "MZ": rng.normal(0, 5, n),
        "NFX": rng.normal(0, .1, n), "NFY": rng.normal(0, .1, n), "RST": rng.normal(40, 1, n),
        "TSTI": rng.normal(50, 1, n), "TSTC": rng.normal(50, 1, n), "TSTO": rng.normal(50, 1, n),
        "AMBTMP": np.full(n, 25.0), "SR": np.zeros(n)}
    units = "s kph rpm deg deg cm cm kPa N N N N-m N-m none none degC degC degC degC degC none".split()
    with open(args.out, "w") as f:
        f.write("Run 1 synthetic\n" + "\t".join(cols) + "\n" + "\t".join(units) + "\n")
        np.savetxt(f, np.column_stack(list(cols.values())), fmt="%.4f", delimiter="\t")


if __name__ == "__main__":
    main()
