#!/usr/bin/python3
"""A tire programme of small fits: `tirefit batch` on a manifest of N files of
336 rows, against the Python loop a user would write instead (numpy.loadtxt
and scipy.optimize.curve_fit per file, from Beckman's start), wall time
against wall time, in the same run (issue 8).

  batch_loop.py --tirefit=BIN --dir=DIR [--files=1000] [--repeat=3]

Writes DIR/fNNNN.csv (Beckman's Ferrari grid, each with its own seeded noise
of 50 N) and the manifests, then prints one JSON line per measurement and a
summary line with the ratios. tirefit is timed as a user runs it: one
process (start-up, reading, fitting, the summary) per batch."""

import argparse
import json
import os
import subprocess
import sys
import time
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peers import load_csv, magic  # noqa: E402

START = (9.625, 31.0, 2.375)


def make_files(tirefit, directory, count):
    os.makedirs(directory, exist_ok=True)
    base = os.path.join(directory, "beckman.csv")
    subprocess.run([tirefit, "synth", "--out=" + base], check=True, stderr=subprocess.DEVNULL)
    header = open(base).readline()
    data = np.loadtxt(base, delimiter=",", skiprows=1)
    fx = header.strip().split(",").index("fx")
    paths = []
    for i in range(count):
        rng = np.random.default_rng(i + 1)
        noisy = data.copy()
        noisy[:, fx] += rng.normal(0.0, 50.0, size=noisy.shape[0])
        path = os.path.join(directory, "f%04d.csv" % i)
        with open(path, "w") as f:
            f.write(header)
            np.savetxt(f, noisy, delimiter=",", fmt="%.17g")
        paths.append(path)
    return paths


def write_manifest(path, files, seeding, json_dir=None):
    """The manifest of one fit per file; with json_dir, each row also writes
    its JSON report there (as a programme's rows do)."""
    with open(path, "w") as f:
        f.write("id,data,model,start,seeding%s\n" % (",json" if json_dir else ""))
        for i, data in enumerate(files):
            f.write('f%04d,%s,magic-trick,"A=%r,B=%r,P=%r",%s' % ((i, data) + START + (seeding,)))
            f.write(",%s\n" % os.path.join(json_dir, "f%04d.json" % i) if json_dir else "\n")


def time_batch(tirefit, manifest, summary, threads):
    command = [tirefit, "batch", "--manifest=" + manifest, "--summary=" + summary, "--noprogress"]
    if threads:
        command.append("--threads=%d" % threads)
    # The batch flushes its file system once at the end (syncfs): what the
    # benchmark wrote before it is flushed first, untimed.
    os.sync()
    begin = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - begin


def python_loop(files):
    from scipy.optimize import curve_fit

    def f(X, A, B, P):
        return magic(X[0], X[1], A, B, P)

    begin = time.perf_counter()
    results = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for path in files:
            x, fz, y = load_csv(path)
            popt, _ = curve_fit(f, np.vstack([x, fz]), y, p0=START)
            results.append(popt)
    return time.perf_counter() - begin, results


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tirefit", required=True)
    ap.add_argument("--dir", required=True)
    ap.add_argument("--files", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    files = make_files(args.tirefit, args.dir, args.files)
    best = {}
    for seeding in ("none", "default"):
        manifest = os.path.join(args.dir, "manifest-%s.csv" % seeding)
        write_manifest(manifest, files, seeding)
        summary = os.path.join(args.dir, "summary-%s.csv" % seeding)
        for threads in (1, 0):
            key = "batch seeding=%s threads=%s" % (seeding, threads or "all")
            best[key] = min(time_batch(args.tirefit, manifest, summary, threads)
                            for _ in range(args.repeat))
            print(json.dumps({"kind": "batch", "what": key, "files": len(files),
                              "seconds": best[key]}))
    # A programme's rows write their reports: one json a row (information;
    # the Python loop writes nothing).
    json_dir = os.path.join(args.dir, "reports")
    os.makedirs(json_dir, exist_ok=True)
    manifest = os.path.join(args.dir, "manifest-json.csv")
    write_manifest(manifest, files, "none", json_dir)
    key = "batch seeding=none threads=all, a json a row"
    best[key] = min(time_batch(args.tirefit, manifest, os.path.join(args.dir, "summary-json.csv"), 0)
                    for _ in range(args.repeat))
    print(json.dumps({"kind": "batch", "what": key, "files": len(files), "seconds": best[key]}))
    loops = [python_loop(files) for _ in range(args.repeat)]
    best["python loop"] = min(t for t, _ in loops)
    print(json.dumps({"kind": "batch", "what": "python loop (loadtxt + curve_fit)",
                      "files": len(files), "seconds": best["python loop"]}))
    # Every row fitted (a failed row would be a cheap one).
    fitted = {}
    with open(os.path.join(args.dir, "summary-none.csv")) as f:
        next(f)
        for line in f:
            fitted[line.split(",")[0]] = line.split(",")[1]
    assert all(status == "ok" for status in fitted.values()), "a batch row failed"
    python = best["python loop"]
    for key in sorted(k for k in best if k.startswith("batch")):
        print("%-36s %8.3f s  %6.1fx faster than the Python loop (%.3f s), %d files"
              % (key, best[key], python / best[key], python, len(files)), file=sys.stderr)


if __name__ == "__main__":
    main()
