#!/usr/bin/python3
"""Independent reference optimum for Beckman's Magic Trick fit (Physics of Racing 29).

Generates Beckman's 336-point Pacejka '89 "Ferrari" dataset itself (numpy only,
nothing from tirefit), checks the archaeological chi-square at the grid seed
(9.625, 31, 2.375), then computes the least-squares optimum of the load-scaled
Magic Trick

    F(x, Fz; A, B, P) = B * x * Fz / (1 + |A x|^P)

as precisely as float64 allows (scipy LM with analytic Jacobian, then a
Gauss-Newton polish with extended-precision residuals), cross-checked with
scipy TRF and curve_fit.  As a second reference it fits the Pac89 model itself
(b0, b2, b4, b8 free, the rest at the Ferrari values) and checks it recovers
the Ferrari coefficients.

Output: a JSON object on stdout (floats printed with repr, i.e. 17 significant
digits when needed); diagnostics go to stderr.

Usage:
    /usr/bin/python3 bench/peers/reference_optimum.py [--data=CSV] [--pretty]
"""
import argparse
import json
import sys
import warnings

import numpy as np
from scipy.optimize import curve_fit, least_squares

FERRARI = (1.65, 0.0, 1688.0, 0.0, 229.0, 0.0, 0.0, 0.0, -10.0, 0.0, 0.0)
SEED = (9.625, 31.0, 2.375)
BECKMAN_CHI2 = 2.89942e7


class InputError(Exception):
    pass


class OneLineParser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write("%s: error: %s\n" % (self.prog, message))
        sys.exit(2)


# ---------------------------------------------------------------- Pacejka '89
def pac89_fx(sigma, fz, b=FERRARI, dtype=np.float64):
    """Pac89 longitudinal force [N]; sigma dimensionless slip, fz in N."""
    b0, b1, b2, b3, b4, b5, b6, b7, b8, b9, b10 = [dtype(v) for v in b]
    sigma = np.asarray(sigma, dtype=dtype)
    fzk = np.asarray(fz, dtype=dtype) / dtype(1000)
    C = b0
    D = (b1 * fzk + b2) * fzk
    B = (b3 * fzk + b4) * np.exp(-b5 * fzk) / (C * (b1 * fzk + b2))
    E = (b6 * fzk + b7) * fzk + b8
    S = dtype(100) * sigma + b9 * fzk + b10
    phi = B * S
    return D * np.sin(C * np.arctan(phi - E * (phi - np.arctan(phi))))


def pac89_fit_model(sigma, fz, b0, b2, b4, b8):
    b = list(FERRARI)
    b[0], b[2], b[4], b[8] = b0, b2, b4, b8
    return pac89_fx(sigma, fz, b)


def pac89_fit_jac(sigma, fz, b0, b2, b4, b8):
    """d Fx / d(b0, b2, b4, b8) with b1=b3=b5=b6=b7=b9=b10 at Ferrari (zero)."""
    b1, b3, b5, b6, b7, b9, b10 = (FERRARI[i] for i in (1, 3, 5, 6, 7, 9, 10))
    fzk = fz / 1000.0
    C = b0
    G = b1 * fzk + b2
    D = G * fzk
    ex = np.exp(-b5 * fzk)
    Bp = (b3 * fzk + b4) * ex / (C * G)
    E = (b6 * fzk + b7) * fzk + b8
    S = 100.0 * sigma + b9 * fzk + b10
    phi = Bp * S
    atphi = np.arctan(phi)
    psi = phi - E * (phi - atphi)
    atpsi = np.arctan(psi)
    cs = np.cos(C * atpsi)
    sn = np.sin(C * atpsi)
    dpsi_dphi = 1.0 - E * phi * phi / (1.0 + phi * phi)
    k = D * cs * C / (1.0 + psi * psi)          # dFx/dpsi
    d_b0 = D * cs * atpsi + k * dpsi_dphi * (-phi / C)
    d_b2 = fzk * sn + k * dpsi_dphi * S * (-Bp / G)
    d_b4 = k * dpsi_dphi * S * ex / (C * G)
    d_b8 = k * (-(phi - atphi))
    return np.column_stack([d_b0, d_b2, d_b4, d_b8])


# ------------------------------------------------------------- Magic Trick
def magic(x, fz, A, B, P):
    return B * x * fz / (1.0 + np.abs(A * x) ** P)


def magic_jac(x, fz, A, B, P):
    """Columns dF/dA, dF/dB, dF/dP (float64 or longdouble, follows x)."""
    u = np.abs(A * x)
    up = u ** P
    den = 1.0 + up
    g = x * fz / den                       # dF/dB
    with np.errstate(divide="ignore", invalid="ignore"):
        lnu = np.where(u > 0, np.log(np.where(u > 0, u, 1)), 0)
    dA = -B * g * P * up / (A * den)       # d|Ax|^P/dA = P |Ax|^P / A
    dP = -B * g * up * lnu / den
    return np.column_stack([dA, g, dP])


def beckman_data():
    k = np.arange(21)
    sigma = -0.2 + k * 0.02                 # sigma_k = -0.2 + k*0.02 (float64)
    fz = 1.0 + 500.0 * np.arange(16)        # Do[{f,1,8000,500}] -> 1..7501
    FZ, SG = np.meshgrid(fz, sigma, indexing="ij")   # Fz outer, slip inner
    x = SG.ravel()
    f = FZ.ravel()
    # Evaluate in extended precision and round once: y is (nearly) the
    # correctly rounded double of the exact Pac89 value at the double inputs.
    y = pac89_fx(x, f, dtype=np.longdouble).astype(np.float64)
    return x, f, y


def load_csv(path):
    try:
        with open(path, "r") as fh:
            header = fh.readline().strip().split(",")
    except OSError as e:
        raise InputError("cannot read %s: %s" % (path, e.strerror))
    names = [h.strip() for h in header]
    try:
        cols = [names.index(n) for n in ("slip_ratio", "fz", "fx")]
    except ValueError:
        raise InputError("%s: header must contain slip_ratio,fz,fx (got %r)"
                         % (path, ",".join(names)))
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            arr = np.loadtxt(path, delimiter=",", skiprows=1, usecols=cols,
                             ndmin=2, dtype=np.float64)
    except (ValueError, UserWarning) as e:
        raise InputError("%s: malformed CSV: %s" % (path, str(e).splitlines()[0]))
    if arr.shape[0] < 3:
        raise InputError("%s: need at least 3 data rows, got %d" % (path, arr.shape[0]))
    if not np.all(np.isfinite(arr)):
        raise InputError("%s: non-finite values in data" % path)
    return arr[:, 0].copy(), arr[:, 1].copy(), arr[:, 2].copy()


def chi2_of(x, fz, y, p, dtype=np.float64):
    xx, ff, yy = (np.asarray(v, dtype=dtype) for v in (x, fz, y))
    A, B, P = (dtype(v) for v in p)
    r = yy - B * xx * ff / (dtype(1) + np.abs(A * xx) ** P)
    return r, float(np.sum(r * r))


def polish(x, fz, y, p, dtype=np.longdouble, max_steps=200):
    """Gauss-Newton refinement to a stationary point of chi2.

    Residual and Jacobian are evaluated in `dtype` (long double by default);
    each step solves the float64 linear least-squares problem J d = r
    (iterative refinement).  For a non-zero-residual problem GN converges
    linearly (here ~0.26 per step), so we iterate until the step is below
    1e-18 relative or stops shrinking.  Selection is by step size, not by
    chi2, because chi2 is flat to rounding over the last ~8 digits of p."""
    p = np.array(p, dtype=dtype)
    xl, fl, yl = (np.asarray(v, dtype=dtype) for v in (x, fz, y))
    prev = np.inf
    nsteps = 0
    for nsteps in range(1, max_steps + 1):
        r = yl - magic(xl, fl, p[0], p[1], p[2])
        J = magic_jac(xl, fl, p[0], p[1], p[2]).astype(np.float64)
        step = np.linalg.lstsq(J, r.astype(np.float64), rcond=None)[0]
        size = float(np.max(np.abs(step) / np.abs(p.astype(np.float64))))
        p = p + step.astype(dtype)
        if size < 1e-18 or (size >= prev and nsteps > 20):
            break
        prev = min(prev, size)
    r = yl - magic(xl, fl, p[0], p[1], p[2])
    J = magic_jac(xl, fl, p[0], p[1], p[2])
    grad = -2 * (J.T @ r)
    return p.astype(np.float64), float(np.sum(r * r)), grad.astype(np.float64), nsteps


def main(argv=None):
    ap = OneLineParser(prog="reference_optimum.py",
                       description="Reference least-squares optimum (independent peer).")
    ap.add_argument("--data", help="CSV with header slip_ratio,fz,fx (default: "
                    "generate Beckman's 336 Pac89-Ferrari points)")
    ap.add_argument("--pretty", action="store_true", help="indent the JSON output")
    args = ap.parse_args(argv)

    if args.data:
        x, fz, y = load_csv(args.data)
        source = args.data
    else:
        x, fz, y = beckman_data()
        source = "generated: Beckman 21 slips x 16 loads, Pac89 Ferrari"

    # Sanity checks of the generator (Pac89 check values).
    fzt = 4000.0
    fzk = fzt / 1000.0
    Bchk = FERRARI[4] / (FERRARI[0] * FERRARI[2])
    if abs(Bchk - 0.0822203) > 5e-8:
        raise SystemExit("internal: Pac89 B check failed: %r" % Bchk)
    if abs(FERRARI[2] * fzk - 1.688 * fzt) > 1e-9:
        raise SystemExit("internal: Pac89 D check failed")

    # Jacobian self-test against central differences.
    def fd_check(fun, jac, p):
        J = jac(*p)
        Jn = np.empty_like(J)
        for i in range(len(p)):
            h = 1e-6 * max(1.0, abs(p[i]))
            pp, pm = list(p), list(p)
            pp[i] += h
            pm[i] -= h
            Jn[:, i] = (fun(*pp) - fun(*pm)) / (2 * h)
        return float(np.max(np.abs(J - Jn)) / np.max(np.abs(Jn)))
    jerr_magic = fd_check(lambda A, B, P: magic(x, fz, A, B, P),
                          lambda A, B, P: magic_jac(x, fz, A, B, P), SEED)
    jerr_pac = fd_check(lambda *b: pac89_fit_model(x, fz, *b),
                        lambda *b: pac89_fit_jac(x, fz, *b), (1.5, 1600.0, 200.0, -8.0))
    if jerr_magic > 1e-6 or jerr_pac > 1e-6:
        raise SystemExit("internal: analytic Jacobian mismatch (%g, %g)" % (jerr_magic, jerr_pac))

    _, chi2_seed = chi2_of(x, fz, y, SEED)
    _, chi2_seed_ld = chi2_of(x, fz, y, SEED, dtype=np.longdouble)
    print("chi2 at Beckman seed (9.625, 31, 2.375) = %.9g  (Beckman: 2.89942e7, rel.diff %.2e)"
          % (chi2_seed, chi2_seed / BECKMAN_CHI2 - 1.0), file=sys.stderr)

    resid = lambda p: magic(x, fz, *p) - y
    rjac = lambda p: magic_jac(x, fz, *p)
    tol = dict(xtol=1e-15, ftol=1e-15, gtol=1e-15)
    methods = {}

    r = least_squares(resid, SEED, jac=rjac, method="lm", **tol)
    methods["least_squares_lm_analytic"] = (r.x, r.nfev, r.status)
    r = least_squares(resid, SEED, jac=rjac, method="trf", max_nfev=10000, **tol)
    methods["least_squares_trf_analytic"] = (r.x, r.nfev, r.status)
    r = least_squares(resid, SEED, jac="2-point", method="lm", **tol)
    methods["least_squares_lm_2point"] = (r.x, r.nfev, r.status)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        popt, _, info, _, ier = curve_fit(
            lambda X, A, B, P: magic(X[0], X[1], A, B, P), np.vstack([x, fz]), y,
            p0=SEED, jac=lambda X, A, B, P: magic_jac(X[0], X[1], A, B, P),
            full_output=True, maxfev=10000, **tol)
    methods["curve_fit_lm_analytic"] = (popt, info["nfev"], ier)

    p_lm = methods["least_squares_lm_analytic"][0]
    p64, _, grad64, n64 = polish(x, fz, y, p_lm, dtype=np.float64)
    methods["gauss_newton_polish_float64"] = (p64, n64, 0)
    p_best, chi2_best, grad, nld = polish(x, fz, y, p_lm)
    methods["gauss_newton_polish_longdouble"] = (p_best, nld, 0)

    out_methods = {}
    for name, (p, nfev, status) in methods.items():
        _, c = chi2_of(x, fz, y, p, dtype=np.longdouble)
        out_methods[name] = {"A": float(p[0]), "B": float(p[1]), "P": float(p[2]),
                             "chi2": c, "nfev": int(nfev), "status": int(status),
                             "max_rel_diff_vs_reference": float(np.max(
                                 np.abs(np.asarray(p, float) - p_best) / np.abs(p_best)))}
    P = np.array([[m["A"], m["B"], m["P"]] for m in out_methods.values()])
    reldiff = float(np.max(np.abs(P - p_best) / np.abs(p_best)))
    scipy_names = [n for n in out_methods if not n.startswith("gauss_newton")]
    Ps = np.array([[out_methods[n][k] for k in "ABP"] for n in scipy_names])
    reldiff_scipy = float(np.max(np.abs(Ps - p_best) / np.abs(p_best)))
    reldiff_gn = float(np.max(np.abs(p64 - p_best) / np.abs(p_best)))
    chis = np.array([m["chi2"] for m in out_methods.values()])
    chi_reldiff = float(np.max(np.abs(chis - chi2_best)) / chi2_best)

    r64, chi2_best64 = chi2_of(x, fz, y, p_best)
    J = magic_jac(x, fz, *p_best)
    cond = float(np.linalg.cond(J))
    dof = len(y) - 3
    cov = np.linalg.inv(J.T @ J) * chi2_best / dof
    stderr_p = np.sqrt(np.diag(cov))

    # Second reference: Pac89 fit recovering the Ferrari coefficients.
    pstart = (1.5, 1600.0, 200.0, -8.0)
    rp = least_squares(lambda b: pac89_fit_model(x, fz, *b) - y, pstart,
                       jac=lambda b: pac89_fit_jac(x, fz, *b), method="lm", **tol)
    truth = np.array([FERRARI[0], FERRARI[2], FERRARI[4], FERRARI[8]])
    pac = {"start": list(pstart),
           "b0": float(rp.x[0]), "b2": float(rp.x[1]), "b4": float(rp.x[2]),
           "b8": float(rp.x[3]),
           "chi2": float(np.sum((pac89_fit_model(x, fz, *rp.x) - y) ** 2)),
           "nfev": int(rp.nfev),
           "max_rel_error_vs_ferrari": float(np.max(np.abs(rp.x - truth) / np.abs(truth))),
           "recovered": bool(np.allclose(rp.x, truth, rtol=1e-9, atol=0))}

    result = {
        "source": source,
        "rows": int(len(y)),
        "A": float(p_best[0]), "B": float(p_best[1]), "P": float(p_best[2]),
        "chi2": chi2_best,
        "chi2_float64_eval": chi2_best64,
        "rms": float(np.sqrt(chi2_best / len(y))),
        "max_abs_error": float(np.max(np.abs(r64))),
        "gradient_at_optimum": [float(g) for g in grad],
        "gradient_at_float64_polish": [float(g) for g in grad64],
        "jacobian_condition_number": cond,
        "param_stderr": {"A": float(stderr_p[0]), "B": float(stderr_p[1]),
                         "P": float(stderr_p[2])},
        "seed": {"A": SEED[0], "B": SEED[1], "P": SEED[2], "chi2": chi2_seed,
                 "chi2_longdouble_eval": float(chi2_seed_ld),
                 "beckman_chi2": BECKMAN_CHI2,
                 "rel_diff_vs_beckman": chi2_seed / BECKMAN_CHI2 - 1.0},
        "methods": out_methods,
        "agreement": {"max_rel_param_diff_all": reldiff,
                      "max_rel_param_diff_scipy_vs_reference": reldiff_scipy,
                      "rel_param_diff_gn_float64_vs_longdouble": reldiff_gn,
                      "max_rel_chi2_diff": chi_reldiff,
                      "note": "reference = Gauss-Newton polish with long-double "
                              "residuals; scipy methods stop on float64 cost/step "
                              "tests, which limits them to ~sqrt(eps) in the parameters"},
        "jacobian_fd_check": {"magic": jerr_magic, "pac89": jerr_pac},
        "pac89_fit": pac,
    }
    # json.dumps uses repr() for floats: shortest string that round-trips (<=17 digits).
    print(json.dumps(result, indent=2 if args.pretty else None))
    print("optimum A=%.17g B=%.17g P=%.17g chi2=%.17g; methods agree to %.2e (rel)"
          % (p_best[0], p_best[1], p_best[2], chi2_best, reldiff), file=sys.stderr)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except InputError as e:
        sys.stderr.write("reference_optimum.py: error: %s\n" % e)
        sys.exit(2)
