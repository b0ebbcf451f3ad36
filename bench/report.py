#!/usr/bin/python3
"""Prints tirefit's benchmarks beside their scipy/numpy peers, as ratios
against the targets of docs/performance.md. Input: the results directory
bench/run.sh writes (Google Benchmark JSON files and peers.jsonl)."""

import glob
import json
import os
import sys


def load_tirefit(directory):
    """The fastest repetition of each benchmark (name without the
    repetition suffix), with its counters."""
    runs = {}
    for path in glob.glob(os.path.join(directory, "*.json")):
        with open(path) as f:
            for b in json.load(f)["benchmarks"]:
                if b.get("run_type", "iteration") != "iteration":
                    continue
                name = b.get("run_name", b["name"])
                if name not in runs or b["real_time"] < runs[name]["real_time"]:
                    runs[name] = b
    return runs


def load_peers(directory):
    with open(os.path.join(directory, "peers.jsonl")) as f:
        return [json.loads(line) for line in f if line.strip()]


def load_process(directory):
    """The whole-process runs bench/run.sh timed with time(1) (its own
    lines, such as "Command exited with non-zero status 1", skipped)."""
    path = os.path.join(directory, "process.jsonl")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.startswith("{")]


def seconds(run):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[run["time_unit"]]
    return run["real_time"] * scale


def find(runs, prefix):
    for name, run in runs.items():
        if name.startswith(prefix):
            return run
    sys.exit("missing benchmark " + prefix)


def peer(records, **match):
    found = [r for r in records if all(r.get(k) == v for k, v in match.items()) and "error" not in r]
    if not found:
        sys.exit("missing peer %r" % match)
    return found


def cli_rows(directory, runs, peers, row):
    """`tirefit grid` and `tirefit fit` run once per process on the 1.26 M-row
    file (cli.jsonl): the fastest time each reports, against the warm
    benchmark of the same work and against the peers."""
    with open(os.path.join(directory, "cli.jsonl")) as f:
        cli = [json.loads(line) for line in f if line.strip()]

    def fastest(command):
        return min(r["seconds"] for r in cli if r["command"] == command)

    grid, warm_grid = fastest("grid"), find(runs, "RunGrid/seed_grid_1m_fast")
    rate = warm_grid["cells"] * warm_grid["rows"] / grid
    numpy = [r for r in peer(peers, bench="grid", points=1260000, mode="percell")
             if r["cells"] == warm_grid["cells"]][0]
    warm = grid / seconds(warm_grid)
    row("tirefit grid, 1.26 M rows, once per process", "%.4g s, %.3g evals/s" % (grid, rate),
        "numpy %.3g evals/s" % numpy["point_evals_per_s"],
        "%.2fx warm (%.4g s), %.1fx numpy" % (warm, seconds(warm_grid), rate / numpy["point_evals_per_s"]),
        "<= 1.3x warm, >= 1e9/s, >= 5x numpy",
        warm <= 1.3 and rate >= 1e9 and rate / numpy["point_evals_per_s"] >= 5)
    fit, warm_fit = fastest("fit"), find(runs, "RunSeededFit/large_1m_cli_defaults")
    best = min(peer(peers, bench="fit", rows=1260000), key=lambda r: r["seconds"])
    warm = fit / seconds(warm_fit)
    cholesky = seconds(find(runs, "RunFit/large_1m_analytic_cholesky"))
    row("tirefit fit, 1.26 M rows, once per process (seeded, QR)", "%.4g s" % fit,
        "%s/%s %.4g s" % (best["method"], best["jac"], best["seconds"]),
        "%.2fx warm (%.4g s; %.2fx the Cholesky fit), %.3fx fastest scipy" % (
            warm, seconds(warm_fit), fit / cholesky, fit / best["seconds"]),
        "<= 1.3x warm, <= 0.25x fastest scipy", warm <= 1.3 and fit / best["seconds"] <= 0.25)


def magic_formula_rows(runs, peers, row):
    """The Magic Formula 5.2 Fy0 fit: the same numpy Fy0 (held to MFeval's
    values), data and start, against the fastest of scipy's methods."""
    check = [r for r in peers if r.get("check") == "summary"]
    if not check:
        sys.exit("missing the numpy Fy0's check against MFeval")
    row("numpy Fy0 peer against MFeval 4.0 (%d files)" % check[0]["files"], "-", "worst %.1e of peak" % check[0]["worst_rel_err"],
        "-", "<= 1e-9 of peak", check[0]["ok"])
    scipy = peer(peers, bench="fit_fy0")
    best = min(scipy, key=lambda r: r["seconds"])
    for bench, label, target_ratio in (("FitWithDefaultSeeding/fy0_mf52_100k_analytic", "MF 5.2 Fy0 fit, 100k rows, default seeding", 0.2),
                                       ("FitFromStart/fy0_mf52_100k_analytic", "MF 5.2 Fy0 fit, 100k rows, --seeding=none", None),
                                       ("FitFromStart/fy0_mf52_100k_autodiff", "MF 5.2 Fy0 fit, 100k rows, auto-diff", None)):
        t = find(runs, bench)
        ratio = seconds(t) / best["seconds"]
        chi2_rel = abs(t["chi2"] - best["cost"]) / best["cost"]
        rel = max(abs(t[name] - value) / max(abs(value), 1e-300) for name, value in best["coefficients"].items())
        target = "<= %gx fastest scipy" % target_ratio if target_ratio else "(information)"
        row(label, "%.4g s, %d it" % (seconds(t), t["iterations"]),
            "%s/%s %.4g s" % (best["method"], best["jac"], best["seconds"]),
            "%.3fx (chi2 agrees to %.1e, coefficients to %.1e)" % (ratio, chi2_rel, rel), target,
            chi2_rel <= 1e-9 and (target_ratio is None or ratio <= target_ratio))


def main():
    directory = sys.argv[1]
    runs, peers = load_tirefit(directory), load_peers(directory)
    rows = []

    def row(what, tirefit, peer_text, ratio, target, met):
        rows.append((what, tirefit, peer_text, ratio, target, "met" if met else "MISSED"))

    # Grid throughput (point evaluations = cells x rows).
    for name, points, mode_note in (("seed_grid_336", 336, ""), ("seed_grid_1m", 1260000, ""),
                                    ("grid128_336", 336, "")):
        t = find(runs, "RunGrid/%s_fast" % name)
        cells = int(t["cells"])
        numpy = [r for r in peer(peers, bench="grid", points=points, mode="percell") if r["cells"] == cells][0]
        rate = t["point_evals_per_s"]
        ratio = rate / numpy["point_evals_per_s"]
        row("grid %s (%d cells)" % (name, cells), "%.3g evals/s" % rate,
            "numpy %.3g evals/s" % numpy["point_evals_per_s"], "%.1fx" % ratio,
            ">= 1e9/s and >= 5x numpy", rate >= 1e9 and ratio >= 5)
    shared = [r for r in peer(peers, bench="grid", points=336, mode="shared")][0]
    t = find(runs, "RunGrid/grid128_336_fast")
    row("grid grid128_336 vs numpy sharing A,P", "%.3g evals/s" % t["point_evals_per_s"],
        "numpy %.3g evals/s" % shared["point_evals_per_s"],
        "%.1fx" % (t["point_evals_per_s"] / shared["point_evals_per_s"]), "(information)", True)
    fine = find(runs, "RunGrid/fine_grid_336_fast")
    row("grid step 1/1024 (%.3g cells)" % fine["cells"], "%.3g evals/s, %.3f s" % (
        fine["point_evals_per_s"], seconds(fine)), "-", "-", ">= 1e9/s", fine["point_evals_per_s"] >= 1e9)
    plain = find(runs, "RunGrid/seed_grid_1m_plain")
    row("grid seed_grid_1m, plain search", "%.3g evals/s" % plain["point_evals_per_s"], "-", "-",
        "(reference path)", True)

    # Fits.
    def fit_row(label, bench, rows_count, target_ratio, against, reference=False):
        t = find(runs, "RunFit/%s" % bench)
        scipy = peer(peers, bench="fit", rows=rows_count)
        if against == "curve_fit":
            scipy = [r for r in scipy if r["method"] == "curve_fit"]
        best = min(scipy, key=lambda r: r["seconds"])
        ratio = seconds(t) / best["seconds"]
        rel = max(abs(t[k] - best[k]) / abs(best[k]) for k in ("A", "B", "P"))
        target = "(reference path)" if reference else "<= %gx %s" % (target_ratio, against)
        row(label, "%.4g s, %d it, %.0f B/pt" % (seconds(t), t["iterations"], t["peak_bytes_per_point"]),
            "%s/%s %.4g s" % (best["method"], best["jac"], best["seconds"]),
            "%.3fx (params agree to %.1e)" % (ratio, rel), target,
            rel <= 1e-6 and (reference or ratio <= target_ratio))
        return t

    fit_row("fit 336 rows (analytic)", "small_336_analytic", 336, 1.0, "curve_fit")
    fit_row("fit 336 rows (auto-diff)", "small_336_autodiff", 336, 1.0, "curve_fit", True)
    large = fit_row("fit 1.26 M rows (analytic, cholesky)", "large_1m_analytic_cholesky", 1260000,
                    0.25, "fastest scipy")
    fit_row("fit 1.26 M rows (analytic, QR)", "large_1m_analytic_qr", 1260000, 0.25, "fastest scipy")
    fit_row("fit 1.26 M rows (auto-diff, cholesky)", "large_1m_autodiff_cholesky", 1260000, 0.25,
            "fastest scipy", True)
    row("fit 1.26 M rows: peak memory", "%.0f B/point" % large["peak_bytes_per_point"], "-", "-",
        "<= 200 B/point", large["peak_bytes_per_point"] <= 200)

    cli_rows(directory, runs, peers, row)
    magic_formula_rows(runs, peers, row)

    # Ingestion.
    t = find(runs, "ReadCsvFile/beckman_1m")
    mb_s = t["bytes_per_second"] / 1e6
    loadtxt = peer(peers, bench="ingest", reader="loadtxt")[0]
    row("ingest 1.26 M-row CSV (%.1f MB)" % t["file_mb"], "%.0f MB/s" % mb_s,
        "loadtxt %.0f MB/s" % loadtxt["mb_per_s"], "%.1fx" % (mb_s / loadtxt["mb_per_s"]),
        ">= 200 MB/s and >= 10x loadtxt", mb_s >= 200 and mb_s / loadtxt["mb_per_s"] >= 10)

    pandas = [r for r in peers if r.get("bench") == "ingest" and r.get("reader") == "pandas"
              and "mb_per_s" in r]
    if pandas:
        row("ingest, against pandas.read_csv", "%.0f MB/s" % mb_s,
            "pandas %.0f MB/s" % pandas[0]["mb_per_s"], "%.1fx" % (mb_s / pandas[0]["mb_per_s"]),
            "(information)", True)
    ttc = find(runs, "ReadTtcColumns/rig_1m")
    row("ingest 1 M-row TTC (%.0f MB), %d of 21 channels kept" % (ttc["file_mb"], ttc["columns_kept"]),
        "%.0f MB/s, %.0f k faults, %.0f MB" % (ttc["bytes_per_second"] / 1e6, ttc["minor_faults"] / 1e3,
                                              ttc["peak_rss_mb_added"]), "-", "-",
        "(information)", True)
    process = load_process(directory)
    if process:
        best = min(process, key=lambda r: r["seconds"])
        row("tirefit fit on the 1 M-row TTC file, whole process", "%.2f s, %.0f MB, %.0f k faults" % (
            best["seconds"], best["max_rss_kb"] / 1e3, best["minor_faults"] / 1e3), "-", "-",
            "load < 1 s", best["seconds"] < 1.0)
    ceiling = find(runs, "FastFloatOnly/beckman_1m")
    row("ingest: fast_float alone, one thread", "%.0f MB/s, %.1f ns/number" % (
        ceiling["bytes_per_second"] / 1e6, ceiling["ns_per_number"] * 1e9), "-", "-",
        "(ceiling, information)", True)

    widths = [max(len(str(r[i])) for r in rows + [("benchmark", "tirefit", "peer", "ratio", "target", "")])
              for i in range(6)]
    header = ("benchmark", "tirefit", "peer", "ratio", "target", "")
    for r in [header] + rows:
        print("  ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip())
    print("\ntargets met: %d of %d" % (sum(r[5] == "met" for r in rows), len(rows)))


if __name__ == "__main__":
    main()
