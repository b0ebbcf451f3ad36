#!/usr/bin/python3
"""Peer benchmark driver for the tirefit benchmark suite (numpy / scipy peers).

Subcommands (each prints JSON lines on stdout, one object per measurement):

  fit    --data=CSV --start=A,B,P [--repeat=N] [--tol=T] [--methods=LIST]
         Fit the load-scaled Magic Trick F = B*x*Fz/(1+|A*x|^P) with
         scipy.optimize.curve_fit (lm), least_squares(trf) and least_squares(lm),
         each with an analytic Jacobian and with 2-point finite differences.
  grid   --data=CSV --grid=A=lo:hi:step,B=lo:hi:step,P=lo:hi:step
         [--repeat=N] [--chunk=ELEMS] [--mode=percell|shared]
         Vectorised numpy chi-square grid search (Mathematica Do semantics).
  ingest --data=CSV [--repeat=N] [--readers=LIST] [--no-isolate]
         Time np.loadtxt, np.genfromtxt and pandas.read_csv (if installed).
  synth  --out=CSV --fz=lo:hi:step --x=lo:hi:step [--noise=SIGMA] [--seed=S]
         Write a Pac89-Ferrari dataset with header slip_ratio,fz,fx.

Ranges are lo:hi:step with inclusive end (values lo + k*step,
k = 0..floor((hi-lo)/step + 1e-9)), or lo:hi:nCOUNT for COUNT evenly spaced
values (numpy.linspace).  Bad input: one-line message on stderr, exit code 2.
"""
import argparse
import gc
import json
import math
import os
import resource
import subprocess
import sys
import time
import tracemalloc
import warnings

import numpy as np

FERRARI = (1.65, 0.0, 1688.0, 0.0, 229.0, 0.0, 0.0, 0.0, -10.0, 0.0, 0.0)
PROG = "peers.py"


class InputError(Exception):
    pass


class OneLineParser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write("%s: error: %s\n" % (self.prog, message))
        sys.exit(2)


def emit(obj):
    sys.stdout.write(json.dumps(obj) + "\n")
    sys.stdout.flush()


def maxrss_mb():
    # Linux: ru_maxrss in KiB.
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


# ------------------------------------------------------------------ parsing
def parse_float(s, what):
    try:
        v = float(s)
    except ValueError:
        raise InputError("%s: not a number: %r" % (what, s))
    if not math.isfinite(v):
        raise InputError("%s: not finite: %r" % (what, s))
    return v


def parse_range(spec, what):
    """lo:hi:step (inclusive, Do semantics) or lo:hi:nCOUNT -> 1-D array."""
    parts = spec.split(":")
    if len(parts) != 3:
        raise InputError("%s: expected lo:hi:step, got %r" % (what, spec))
    lo = parse_float(parts[0], what)
    hi = parse_float(parts[1], what)
    if parts[2][:1] in ("n", "N"):
        try:
            n = int(parts[2][1:])
        except ValueError:
            raise InputError("%s: bad count %r" % (what, parts[2]))
        if n < 1:
            raise InputError("%s: count must be >= 1" % what)
        if hi < lo:
            raise InputError("%s: hi < lo" % what)
        return np.linspace(lo, hi, n)
    step = parse_float(parts[2], what)
    if step <= 0:
        raise InputError("%s: step must be > 0" % what)
    if hi < lo:
        raise InputError("%s: hi < lo" % what)
    n = int(math.floor((hi - lo) / step + 1e-9)) + 1
    if n > 100_000_000:
        raise InputError("%s: too many values (%d)" % (what, n))
    return lo + np.arange(n) * step


def parse_start(spec):
    parts = spec.split(",")
    if len(parts) != 3:
        raise InputError("--start: expected A,B,P, got %r" % spec)
    return tuple(parse_float(p, "--start") for p in parts)


def parse_grid(spec):
    axes = {}
    for item in spec.split(","):
        if "=" not in item:
            raise InputError("--grid: expected NAME=lo:hi:step, got %r" % item)
        name, rng = item.split("=", 1)
        name = name.strip()
        if name not in ("A", "B", "P"):
            raise InputError("--grid: unknown parameter %r (use A, B, P)" % name)
        if name in axes:
            raise InputError("--grid: parameter %s given twice" % name)
        axes[name] = parse_range(rng, "--grid " + name)
    missing = [n for n in "ABP" if n not in axes]
    if missing:
        raise InputError("--grid: missing axis %s" % ",".join(missing))
    return axes["A"], axes["B"], axes["P"]


def read_header(path):
    try:
        with open(path, "r") as fh:
            line = fh.readline()
    except OSError as e:
        raise InputError("cannot read %s: %s" % (path, e.strerror))
    except UnicodeDecodeError:
        raise InputError("%s: not a text CSV file" % path)
    names = [h.strip() for h in line.strip().split(",")]
    try:
        return [names.index(n) for n in ("slip_ratio", "fz", "fx")]
    except ValueError:
        raise InputError("%s: header must contain slip_ratio,fz,fx (got %r)"
                         % (path, line.strip()[:80]))


def load_csv(path):
    cols = read_header(path)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            arr = np.loadtxt(path, delimiter=",", skiprows=1, usecols=cols,
                             ndmin=2, dtype=np.float64)
    except (ValueError, UserWarning, UnicodeDecodeError) as e:
        raise InputError("%s: malformed CSV: %s" % (path, str(e).splitlines()[0]))
    if arr.shape[0] < 3:
        raise InputError("%s: need at least 3 data rows, got %d" % (path, arr.shape[0]))
    if not np.all(np.isfinite(arr)):
        raise InputError("%s: non-finite values in data" % path)
    return (np.ascontiguousarray(arr[:, 0]), np.ascontiguousarray(arr[:, 1]),
            np.ascontiguousarray(arr[:, 2]))


# -------------------------------------------------------------------- model
def magic(x, fz, A, B, P):
    return B * x * fz / (1.0 + np.abs(A * x) ** P)


def magic_jac(x, fz, A, B, P):
    """(N,3) Jacobian of F w.r.t. (A, B, P)."""
    u = np.abs(A * x)
    up = u ** P
    den = 1.0 + up
    g = x * fz / den                            # dF/dB
    lnu = np.zeros_like(u)
    np.log(u, out=lnu, where=u > 0)             # u^P ln u -> 0 as u -> 0
    J = np.empty((x.size, 3))
    t = (B * g) * (up / den)
    J[:, 0] = -t * (P / A)                      # dF/dA
    J[:, 1] = g                                 # dF/dB
    J[:, 2] = -t * lnu                          # dF/dP
    return J


def pac89_fx(sigma, fz, b=FERRARI):
    """Pac89 longitudinal Fx [N]; computed in long double, rounded to float64."""
    L = np.longdouble
    b0, b1, b2, b3, b4, b5, b6, b7, b8, b9, b10 = [L(v) for v in b]
    s = np.asarray(sigma, dtype=L)
    fzk = np.asarray(fz, dtype=L) / L(1000)
    C = b0
    D = (b1 * fzk + b2) * fzk
    Bp = (b3 * fzk + b4) * np.exp(-b5 * fzk) / (C * (b1 * fzk + b2))
    E = (b6 * fzk + b7) * fzk + b8
    S = L(100) * s + b9 * fzk + b10
    phi = Bp * S
    return (D * np.sin(C * np.arctan(phi - E * (phi - np.arctan(phi))))).astype(np.float64)


# ---------------------------------------------------------------------- fit
def fit_once(method, jac, x, fz, y, start, tol):
    """One complete fit, including problem setup.  Returns (params, info)."""
    with np.errstate(all="ignore"):
        return _fit_once(method, jac, x, fz, y, start, tol)


def _fit_once(method, jac, x, fz, y, start, tol):
    from scipy.optimize import curve_fit, least_squares
    calls = [0]
    if method == "curve_fit":
        X = np.vstack([x, fz])

        def f(X, A, B, P):
            calls[0] += 1
            return magic(X[0], X[1], A, B, P)

        kw = dict(p0=start, full_output=True, xtol=tol, ftol=tol, gtol=tol, maxfev=10000)
        if jac == "analytic":
            kw["jac"] = lambda X, A, B, P: magic_jac(X[0], X[1], A, B, P)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            popt, _pcov, info, msg, ier = curve_fit(f, X, y, **kw)
        # curve_fit (lm): infodict nfev counts calls of f only.
        return popt, {"nfev": int(info["nfev"]), "calls": calls[0], "status": int(ier)}

    def resid(p):
        calls[0] += 1
        return magic(x, fz, p[0], p[1], p[2]) - y

    j = (lambda p: magic_jac(x, fz, p[0], p[1], p[2])) if jac == "analytic" else "2-point"
    lm = "lm" if method == "least_squares_lm" else "trf"
    r = least_squares(resid, start, jac=j, method=lm, xtol=tol, ftol=tol, gtol=tol,
                      max_nfev=10000)
    info = {"nfev": int(r.nfev), "calls": calls[0], "status": int(r.status)}
    if r.njev is not None:
        info["njev"] = int(r.njev)
    return r.x, info


def cmd_fit(args):
    start = parse_start(args.start)
    if args.repeat < 1:
        raise InputError("--repeat must be >= 1")
    if not (args.tol > 0):
        raise InputError("--tol must be > 0")
    x, fz, y = load_csv(args.data)
    all_methods = ["curve_fit", "least_squares_trf", "least_squares_lm"]
    methods = all_methods if args.methods == "all" else args.methods.split(",")
    for m in methods:
        if m not in all_methods:
            raise InputError("--methods: unknown method %r" % m)
    tol = args.tol
    if start[0] == 0 or not start[2] > 0:
        raise InputError("--start %s: need A != 0 and P > 0" % args.start)
    with np.errstate(all="ignore"):
        ok = (np.all(np.isfinite(magic(x, fz, *start)))
              and np.all(np.isfinite(magic_jac(x, fz, *start))))
    if not ok:
        raise InputError("--start %s: model or Jacobian not finite on the data "
                         "(need A != 0 and P > 0)" % args.start)
    import scipy
    for m in methods:
        for jac in ("analytic", "2-point"):
            # Warm-up (imports, caches), then one untimed run under tracemalloc
            # for memory (numpy allocations are traced).
            try:
                fit_once(m, jac, x, fz, y, start, tol)
            except (RuntimeError, ValueError, np.linalg.LinAlgError) as e:
                emit({"bench": "fit", "method": m, "jac": jac, "rows": int(y.size),
                      "start": list(start), "error": str(e).splitlines()[0]})
                continue
            gc.collect()
            rss0 = maxrss_mb()
            tracemalloc.start()
            fit_once(m, jac, x, fz, y, start, tol)
            _, peak = tracemalloc.get_traced_memory()
            tracemalloc.stop()
            rss_delta = maxrss_mb() - rss0
            best = math.inf
            for _ in range(args.repeat):
                gc.collect()
                t0 = time.perf_counter()
                p, info = fit_once(m, jac, x, fz, y, start, tol)
                dt = time.perf_counter() - t0
                best = min(best, dt)
            r = y - magic(x, fz, *p)
            rec = {"bench": "fit", "method": m, "jac": jac, "seconds": best,
                   "repeat": args.repeat, "A": float(p[0]), "B": float(p[1]),
                   "P": float(p[2]), "chi2": float(r @ r)}
            rec.update(info)
            rec.update({"rows": int(y.size), "tol": tol,
                        "peak_alloc_mb": peak / 1e6, "maxrss_delta_mb": rss_delta,
                        "start": list(start), "scipy": scipy.__version__,
                        "numpy": np.__version__})
            emit(rec)
    return 0


# --------------------------------------------------------------------- grid
def _pow_inplace(w, p, kernel):
    """w <- w ** p elementwise (w >= 0).  'power' is np.power (default);
    'explog' computes exp(p*log(w)) with numpy's SIMD exp/log loops.  Which is
    faster depends on the data (glibc pow has fast paths); on the Beckman data
    np.power was equal or faster in the full pipeline, so it is the default."""
    if kernel == "power":
        np.power(w, p, out=w)
    else:
        np.log(w, out=w)            # log(0) = -inf -> exp(-inf*p) = 0 for p > 0
        w *= p
        np.exp(w, out=w)


def grid_percell(x, fz, y, Av, Bv, Pv, chunk, kernel="power"):
    """Straightforward vectorised evaluation: for every cell compute
    F = B*x*Fz/(1+|A*x|^P) at every point and sum squared residuals (the same
    work as a generic grid; nothing is shared between cells except x*Fz).
    Cells are processed in blocks of shape (cells_in_block, points) with
    <= `chunk` elements; cell order is A-major, then B, then P (P fastest)."""
    nA, nB, nP = len(Av), len(Bv), len(Pv)
    ncell = nA * nB * nP
    n = y.size
    xf = x * fz
    chi2 = np.empty(ncell)
    if kernel == "explog" and np.any(Pv <= 0):
        kernel = "power"            # 0*log(0) would give NaN at x = 0
    if n >= chunk:
        # Large data: one cell at a time, fully vectorised over the points.
        buf = np.empty(n)
        for c in range(ncell):
            ia, rem = divmod(c, nB * nP)
            ib, ip = divmod(rem, nP)
            np.multiply(x, Av[ia], out=buf)
            np.abs(buf, out=buf)
            _pow_inplace(buf, Pv[ip], kernel)
            buf += 1.0
            np.divide(xf, buf, out=buf)
            buf *= Bv[ib]
            np.subtract(y, buf, out=buf)
            chi2[c] = buf @ buf
        return chi2, kernel
    bs = max(1, chunk // n)
    idx = np.arange(ncell)
    buf = np.empty((bs, n))
    for s in range(0, ncell, bs):
        e = min(ncell, s + bs)
        k = idx[s:e]
        ia, rem = np.divmod(k, nB * nP)
        ib, ip = np.divmod(rem, nP)
        a = Av[ia][:, None]
        b = Bv[ib][:, None]
        p = Pv[ip][:, None]
        w = buf[: e - s]
        np.multiply(a, x, out=w)
        np.abs(w, out=w)
        _pow_inplace(w, p, kernel)
        w += 1.0
        np.divide(xf, w, out=w)
        w *= b
        np.subtract(y, w, out=w)
        chi2[s:e] = np.einsum("ij,ij->i", w, w)
    return chi2, kernel


def grid_shared(x, fz, y, Av, Bv, Pv, chunk, kernel="power"):
    """Clever-user variant (NOT the same work as a generic grid): the
    denominator depends only on (A,P), so compute g = x*Fz/(1+|Ax|^P) once per
    (A,P) and evaluate all B from it by broadcasting."""
    nA, nB, nP = len(Av), len(Bv), len(Pv)
    chi2 = np.empty((nA, nB, nP))
    xf = x * fz
    n = y.size
    bs = max(1, chunk // n)
    for ia, a in enumerate(Av):
        ax = np.abs(a * x)
        for ip, p in enumerate(Pv):
            g = xf / (1.0 + ax ** p)
            for s in range(0, nB, bs):
                r = y - Bv[s:s + bs, None] * g
                chi2[ia, s:s + bs, ip] = np.einsum("ij,ij->i", r, r)
    return chi2.ravel(), "power"


def cmd_grid(args):
    Av, Bv, Pv = parse_grid(args.grid)
    if len(Av) * len(Bv) * len(Pv) > 500_000_000:
        raise InputError("--grid: too many cells (%d > 5e8)" % (len(Av) * len(Bv) * len(Pv)))
    if args.repeat < 1:
        raise InputError("--repeat must be >= 1")
    if args.chunk < 1:
        raise InputError("--chunk must be >= 1")
    x, fz, y = load_csv(args.data)
    fn = {"percell": grid_percell, "shared": grid_shared}[args.mode]
    ncell = len(Av) * len(Bv) * len(Pv)
    best = math.inf
    for _ in range(args.repeat):
        gc.collect()
        t0 = time.perf_counter()
        with np.errstate(all="ignore"):
            chi2, kernel = fn(x, fz, y, Av, Bv, Pv, args.chunk, args.kernel)
            c = int(np.nanargmin(chi2)) if not np.all(np.isnan(chi2)) else 0
        dt = time.perf_counter() - t0
        best = min(best, dt)
    ia, rem = divmod(c, len(Bv) * len(Pv))
    ib, ip = divmod(rem, len(Pv))
    emit({"bench": "grid", "mode": args.mode, "kernel": kernel, "cells": ncell, "points": int(y.size),
          "point_evals": ncell * int(y.size),
          "point_evals_per_s": ncell * y.size / best, "seconds": best,
          "repeat": args.repeat, "axes": {"A": len(Av), "B": len(Bv), "P": len(Pv)},
          "best": {"A": float(Av[ia]), "B": float(Bv[ib]), "P": float(Pv[ip]),
                   "chi2": float(chi2[c])},
          "maxrss_mb": maxrss_mb(), "numpy": np.__version__})
    return 0


# ------------------------------------------------------------------- ingest
def _read(reader, path, cols):
    if reader == "loadtxt":
        return np.loadtxt(path, delimiter=",", skiprows=1, usecols=cols, dtype=np.float64)
    if reader == "genfromtxt":
        return np.genfromtxt(path, delimiter=",", skip_header=1, usecols=cols,
                             dtype=np.float64)
    if reader == "pandas":
        import pandas as pd
        return pd.read_csv(path, usecols=["slip_ratio", "fz", "fx"],
                           dtype=np.float64)[["slip_ratio", "fz", "fx"]].to_numpy()
    raise InputError("unknown reader %r" % reader)


def ingest_one(reader, path, repeat):
    cols = read_header(path)
    size = os.path.getsize(path)
    rss0 = maxrss_mb()
    best = math.inf
    rows = 0
    for _ in range(repeat):
        gc.collect()
        t0 = time.perf_counter()
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                arr = _read(reader, path, cols)
        except (ValueError, UserWarning, UnicodeDecodeError) as e:
            raise InputError("%s: malformed CSV (%s): %s"
                             % (path, reader, str(e).splitlines()[0]))
        dt = time.perf_counter() - t0
        best = min(best, dt)
        rows = int(arr.shape[0]) if arr.ndim == 2 else 1
        if arr.ndim != 2 or arr.shape[1] != 3:
            raise InputError("%s: unexpected shape %r" % (path, arr.shape))
        del arr
    return {"bench": "ingest", "reader": reader, "seconds": best, "repeat": repeat,
            "rows": rows, "bytes": size, "mb_per_s": size / 1e6 / best,
            "peak_rss_mb": maxrss_mb(), "peak_rss_delta_mb": maxrss_mb() - rss0}


def cmd_ingest(args):
    if args.repeat < 1:
        raise InputError("--repeat must be >= 1")
    read_header(args.data)
    readers = args.readers.split(",")
    for r in readers:
        if r not in ("loadtxt", "genfromtxt", "pandas"):
            raise InputError("--readers: unknown reader %r" % r)
    for r in readers:
        if r == "pandas":
            try:
                import pandas  # noqa: F401
            except ImportError:
                emit({"bench": "ingest", "reader": "pandas", "skipped": "pandas not installed"})
                continue
        if args.no_isolate:
            emit(ingest_one(r, args.data, args.repeat))
            continue
        # Fresh interpreter per reader so peak RSS is that reader's alone.
        p = subprocess.run([sys.executable, os.path.abspath(__file__), "_ingest1",
                            "--reader=" + r, "--data=" + args.data,
                            "--repeat=%d" % args.repeat],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if p.returncode != 0:
            msg = (p.stderr.strip().splitlines() or ["reader failed"])[-1]
            sys.stderr.write(msg + "\n")
            return p.returncode if p.returncode == 2 else 1
        sys.stdout.write(p.stdout)
        sys.stdout.flush()
    return 0


def cmd_ingest1(args):
    emit(ingest_one(args.reader, args.data, args.repeat))
    return 0


# -------------------------------------------------------------------- synth
def cmd_synth(args):
    fzv = parse_range(args.fz, "--fz")
    xv = parse_range(args.x, "--x")
    if args.noise < 0 or not math.isfinite(args.noise):
        raise InputError("--noise must be >= 0")
    if fzv.size * xv.size > 200_000_000:
        raise InputError("too many rows (%d)" % (fzv.size * xv.size))
    FZ, X = np.meshgrid(fzv, xv, indexing="ij")        # Fz outer, slip inner
    x = X.ravel()
    fz = FZ.ravel()
    y = pac89_fx(x, fz)
    if args.noise > 0:
        y = y + np.random.default_rng(args.seed).normal(0.0, args.noise, y.size)
    out = np.column_stack([x, fz, y])
    try:
        with open(args.out, "w") as fh:
            fh.write("slip_ratio,fz,fx\n")
            np.savetxt(fh, out, delimiter=",", fmt="%.17g")
    except OSError as e:
        raise InputError("cannot write %s: %s" % (args.out, e.strerror))
    emit({"bench": "synth", "out": args.out, "rows": int(y.size), "fz_values": int(fzv.size),
          "x_values": int(xv.size), "noise": args.noise, "seed": args.seed,
          "bytes": os.path.getsize(args.out)})
    return 0


# --------------------------------------------------------------------- main
def build_parser():
    ap = OneLineParser(prog=PROG, description="numpy/scipy peer benchmarks for tirefit")
    sub = ap.add_subparsers(dest="cmd", metavar="{fit,grid,ingest,synth}",
                            parser_class=OneLineParser)
    sub.required = True

    p = sub.add_parser("fit", help="fit the load-scaled Magic Trick with scipy")
    p.add_argument("--data", required=True)
    p.add_argument("--start", required=True, help="A,B,P")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--tol", type=float, default=1e-12, help="xtol=ftol=gtol (default 1e-12)")
    p.add_argument("--methods", default="all",
                   help="comma list of curve_fit,least_squares_trf,least_squares_lm")
    p.set_defaults(func=cmd_fit)

    p = sub.add_parser("grid", help="vectorised numpy chi-square grid")
    p.add_argument("--data", required=True)
    p.add_argument("--grid", required=True, help="A=lo:hi:step,B=lo:hi:step,P=lo:hi:step")
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--chunk", type=int, default=1 << 18,
                   help="max elements per (cells x points) block (default 262144)")
    p.add_argument("--mode", choices=("percell", "shared"), default="percell",
                   help="percell: every cell evaluated in full (default); shared: "
                        "reuse the (A,P) denominator across B (less work)")
    p.add_argument("--kernel", choices=("power", "explog"), default="power",
                   help="how |Ax|^P is computed in percell mode (default power)")
    p.set_defaults(func=cmd_grid)

    p = sub.add_parser("ingest", help="time CSV readers")
    p.add_argument("--data", required=True)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--readers", default="loadtxt,genfromtxt,pandas")
    p.add_argument("--no-isolate", action="store_true",
                   help="run readers in this process (peak RSS then cumulative)")
    p.set_defaults(func=cmd_ingest)

    p = sub.add_parser("synth", help="write a Pac89-Ferrari CSV")
    p.add_argument("--out", required=True)
    p.add_argument("--fz", required=True, help="lo:hi:step or lo:hi:nCOUNT (N)")
    p.add_argument("--x", required=True, help="lo:hi:step or lo:hi:nCOUNT (slip ratio)")
    p.add_argument("--noise", type=float, default=0.0, help="Gaussian sigma in N")
    p.add_argument("--seed", type=int, default=1)
    p.set_defaults(func=cmd_synth)
    return ap


def ingest1_parser():
    # Internal: one reader in a fresh process (invoked by `ingest`).
    p = OneLineParser(prog=PROG + " ingest")
    p.add_argument("--data", required=True)
    p.add_argument("--reader", required=True)
    p.add_argument("--repeat", type=int, default=3)
    p.set_defaults(func=cmd_ingest1, cmd="ingest")
    return p


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["_ingest1"]:
        args = ingest1_parser().parse_args(argv[1:])
    else:
        args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except InputError as e:
        sys.stderr.write("%s %s: error: %s\n" % (PROG, args.cmd, e))
        return 2
    except MemoryError:
        sys.stderr.write("%s %s: error: out of memory\n" % (PROG, args.cmd))
        return 2
    except KeyboardInterrupt:
        return 130
    except Exception as e:  # unexpected: still one line, but exit 1
        sys.stderr.write("%s %s: internal error: %s: %s\n"
                         % (PROG, args.cmd, type(e).__name__, str(e).splitlines()[:1]))
        return 1


if __name__ == "__main__":
    sys.exit(main())
