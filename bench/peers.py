#!/usr/bin/env python3
"""Peers of mrcov's Lloyd iteration, on exactly the datasets bench_peers wrote.

For each dataset file (see bench/bench_peers.cc for its layout) and each peer:

- numpy: lloyd_numpy below, one weighted Lloyd iteration per call. Checked against mrcov's
  centroids to 1e-9 relative, then timed: the best of repeated calls.
- scikit-learn: KMeans(init = the robot positions, n_init=1, algorithm="lloyd", tol=0) fitted
  with sample_weight on the same (S, 2) array. A fit of 1 iteration is checked against mrcov's
  centroids to 1e-9 relative. The cost of one iteration is
      (time of a fit of N iterations - time of a fit of 1 iteration) / (N - 1),  N = 41,
  which cancels what a fit does once (validating, copying and centring the input, the squared
  norms, the final label pass, the inertia). The two fits alternate, the long one first in even
  repetitions and second in odd ones, so that a change in the machine's speed falls on both;
  each is the best (fastest) of its repetitions. If the long fit stops early (labels unchanged
  between two iterations: "strict convergence", which tol=0 does not prevent) at n_iter_ = k,
  it also skips the final label pass the 1-iteration fit makes, so the long fit is re-run with
  max_iter = k - 1, which runs k - 1 iterations and that final pass, and the difference is
  divided by k - 2; the row records k and the count used.
  The 1-iteration fit's own time (KMeans.fit, 1 iteration, with input validation) is kept as a
  second figure. "sklearn" runs with its default OpenMP threads, "sklearn-1thread" with one,
  the threadpoolctl limit entered once around all its calls.

mrcov's figure is the one the dataset file records: bench_peers' best time of one float64
fused assignment + accumulation and centroids on the same data, one thread.
Speed-up = peer seconds / mrcov seconds. Writes the figures as JSON: per row the fields of
before (peer_seconds: one call, for scikit-learn the 1-iteration fit; speedup, speedup_f32)
and the per-iteration ones (iteration_seconds, iteration_speedup, iteration_speedup_f32,
iteration_seconds_median, fit_seconds, fit_speedup, iterations_requested, n_iter_long,
iterations_used, strict_convergence, repetitions, long_fit_seconds).

Usage: peers.py DATA_DIR OUTPUT_JSON
A peer that is not installed is skipped with a message.
"""

import contextlib
import glob
import json
import os
import sys
import time

try:
    import numpy as np
except ImportError:
    print("peers: numpy is not installed (Debian: python3-numpy); peers skipped")
    sys.exit(0)

SKIPPED = []
try:
    import sklearn
    from sklearn.cluster import KMeans
except ImportError:
    KMeans = None
    SKIPPED.append("scikit-learn is not installed (Debian: python3-sklearn, "
                   "scripts/setup --with-peers): skipped")
    print("peers: " + SKIPPED[-1])

try:
    from threadpoolctl import threadpool_limits
except ImportError:
    threadpool_limits = None

RTOL = 1e-9
ITERATIONS = 41  # N: the long fit's max_iter
MIN_REPETITIONS = 3


def load(path):
    with open(path, "rb") as f:
        s, n = np.frombuffer(f.read(16), dtype="<i8")
        body = np.frombuffer(bytearray(f.read()), dtype="<f8")  # writable, as sklearn needs
    parts = {}
    at = 0
    for name, size in [("x", s), ("y", s), ("w", s), ("rx", n), ("ry", n), ("gx", n),
                       ("gy", n), ("seconds", 1), ("seconds_f32", 1),
                       ("seconds_brute_force", 1)]:
        parts[name] = body[at:at + size]
        at += size
    parts["seconds"] = float(parts["seconds"][0])
    parts["seconds_f32"] = float(parts["seconds_f32"][0])
    parts["seconds_brute_force"] = float(parts["seconds_brute_force"][0])
    return int(s), int(n), parts


def lloyd_numpy(x, y, w, rx, ry, chunk=1 << 15):
    """One weighted Lloyd iteration in plain numpy, in chunks of samples."""
    n = rx.size
    mass = np.zeros(n)
    mx = np.zeros(n)
    my = np.zeros(n)
    for start in range(0, x.size, chunk):
        xs, ys, ws = x[start:start + chunk], y[start:start + chunk], w[start:start + chunk]
        d2 = (xs[:, None] - rx[None, :]) ** 2 + (ys[:, None] - ry[None, :]) ** 2
        owner = d2.argmin(axis=1)  # first minimum: ties to the lowest index
        mass += np.bincount(owner, ws, n)
        mx += np.bincount(owner, ws * xs, n)
        my += np.bincount(owner, ws * ys, n)
    safe = np.where(mass > 0, mass, 1.0)
    return np.where(mass > 0, mx / safe, rx), np.where(mass > 0, my / safe, ry)


def fit_sklearn(X, w, init, iterations):
    """KMeans.fit of `iterations` Lloyd iterations from `init` (fit copies init and X)."""
    km = KMeans(n_clusters=init.shape[0], init=init, n_init=1, max_iter=iterations, tol=0.0,
                algorithm="lloyd")
    km.fit(X, sample_weight=w)
    return km


def timed(f):
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def repeat(f, budget):
    """Times of repeated calls: at least MIN_REPETITIONS, then until `budget` seconds."""
    times = []
    while len(times) < MIN_REPETITIONS or (sum(times) < budget and len(times) < 200):
        times.append(timed(f))
    return times


def repeat_pairs(long_f, short_f, budget):
    """Times of the long and the short call, alternating which goes first."""
    longs, shorts = [], []
    while len(longs) < MIN_REPETITIONS or (sum(longs) + sum(shorts) < budget and len(longs) < 200):
        if len(longs) % 2 == 0:
            longs.append(timed(long_f))
            shorts.append(timed(short_f))
        else:
            shorts.append(timed(short_f))
            longs.append(timed(long_f))
    return longs, shorts


def agree(gx, gy, d):
    return bool(np.all(np.abs(gx - d["gx"]) <= RTOL * np.abs(d["gx"])) and
                np.all(np.abs(gy - d["gy"]) <= RTOL * np.abs(d["gy"])))


def thread_limit(opts):
    """The thread limit of a peer, entered once around all its calls (threadpool_limits itself
    takes about half a millisecond, which is not the peer's)."""
    if "limit" in opts:
        return threadpool_limits(limits=opts["limit"])
    return contextlib.nullcontext()


def numpy_row(d, budget):
    args = (d["x"], d["y"], d["w"], d["rx"], d["ry"])
    gx, gy = lloyd_numpy(*args)
    same = agree(gx, gy, d)
    nan = float("nan")
    times = repeat(lambda: lloyd_numpy(*args), budget) if same else []
    seconds = min(times) if times else nan
    return same, {"peer_seconds": seconds, "iteration_seconds": seconds,
                  "iteration_seconds_median": float(np.median(times)) if times else nan,
                  "fit_seconds": None, "iterations_requested": 1, "n_iter_long": None,
                  "iterations_used": 1, "strict_convergence": False,
                  "repetitions": len(times)}


def sklearn_row(d, budget, opts):
    with thread_limit(opts):
        return sklearn_row_limited(d, budget)


def sklearn_row_limited(d, budget):
    X = np.column_stack([d["x"], d["y"]])  # built once, outside every timing
    w = d["w"]
    init = np.column_stack([d["rx"], d["ry"]])
    short = lambda: fit_sklearn(X, w, init, 1)
    km = short()
    same = agree(km.cluster_centers_[:, 0], km.cluster_centers_[:, 1], d) and km.n_iter_ == 1
    nan = float("nan")
    row = {"peer_seconds": nan, "iteration_seconds": nan, "iteration_seconds_median": nan,
           "fit_seconds": nan, "iterations_requested": ITERATIONS, "n_iter_long": None,
           "iterations_used": None, "strict_convergence": False, "repetitions": 0}
    if not same:
        return same, row
    k = fit_sklearn(X, w, init, ITERATIONS).n_iter_
    used = ITERATIONS
    if k < ITERATIONS:
        # Strict convergence at iteration k: the fit of k - 1 iterations does not converge
        # (the same iterations, one fewer) and makes the final label pass the short fit makes.
        used = k - 1
        if used < 2 or fit_sklearn(X, w, init, used).n_iter_ != used:
            used = k  # cannot avoid the convergence: (long - short) / (k - 1), one label pass short
    longs, shorts = repeat_pairs(lambda: fit_sklearn(X, w, init, used), short, budget)
    per = (min(longs) - min(shorts)) / (used - 1)
    paired = [(a - b) / (used - 1) for a, b in zip(longs, shorts)]
    row.update({"peer_seconds": min(shorts), "fit_seconds": min(shorts),
                "iteration_seconds": per, "iteration_seconds_median": float(np.median(paired)),
                "long_fit_seconds": min(longs), "n_iter_long": int(k), "iterations_used": used,
                "strict_convergence": bool(k < ITERATIONS), "repetitions": len(longs)})
    return same, row


def main():
    data_dir, out_path = sys.argv[1], sys.argv[2]
    rows = []
    files = sorted(glob.glob(os.path.join(data_dir, "lloyd_S*_n*.bin")),
                   key=lambda p: load(p)[:2])
    peers = [("numpy", None)]
    if KMeans is not None:
        peers.append(("sklearn", {}))
        if threadpool_limits is not None:
            peers.append(("sklearn-1thread", {"limit": 1}))
    print("per iteration: numpy one call, scikit-learn (fit of N - fit of 1) / (N - 1); "
          "best of the repetitions; mrcov from bench_peers")
    print("%-16s %8s %4s %5s %12s %12s %9s %12s %9s  %s" %
          ("peer", "S", "n", "iters", "peer ms/it", "mrcov ms/it", "speed-up", "fit(1) ms",
           "speed-up", "centroids"))
    ok = True
    for path in files:
        s, n, d = load(path)
        budget = 1.0 if s <= 100000 else 3.0
        for name, opts in peers:
            if opts is None:
                same, row = numpy_row(d, budget)
            else:
                same, row = sklearn_row(d, budget, opts)
            ok = ok and same
            m, m32 = d["seconds"], d["seconds_f32"]
            row = dict({"peer": name, "S": s, "n": n}, **row)
            row.update({"mrcov_seconds": m, "mrcov_f32_seconds": m32,
                        "mrcov_brute_force_seconds": d["seconds_brute_force"],
                        "iteration_speedup_brute_force":
                            row["iteration_seconds"] / d["seconds_brute_force"],
                        "speedup": row["peer_seconds"] / m,
                        "speedup_f32": row["peer_seconds"] / m32,
                        "iteration_speedup": row["iteration_seconds"] / m,
                        "iteration_speedup_f32": row["iteration_seconds"] / m32,
                        "fit_speedup": (row["fit_seconds"] / m
                                        if row["fit_seconds"] is not None else None),
                        "centroids_agree": bool(same)})
            rows.append(row)
            its = "" if row["iterations_used"] is None else "%d" % row["iterations_used"]
            if row["strict_convergence"]:
                its += "*"
            fit = ("%12.3f %8.1fx" % (1e3 * row["fit_seconds"], row["fit_speedup"])
                   if row["fit_seconds"] is not None else "%12s %9s" % ("", ""))
            print("%-16s %8d %4d %5s %12.4f %12.4f %8.1fx %s  %s" %
                  (name, s, n, its, 1e3 * row["iteration_seconds"], 1e3 * m,
                   row["iteration_speedup"], fit,
                   "agree to 1e-9" if same else "DIFFER: not timed"))
            if row["strict_convergence"]:
                print("  * the %d-iteration fit converged strictly at n_iter_ = %d; timed with "
                      "max_iter = %d" % (ITERATIONS, row["n_iter_long"], row["iterations_used"]))
            sys.stdout.flush()
    meta = {
        "numpy": np.__version__, "skipped": SKIPPED,
        "sklearn": sklearn.__version__ if KMeans is not None else None,
        "iterations": ITERATIONS,
        "statistic": "best (fastest) of the repetitions; iteration_seconds_median: median of "
                     "the per-repetition estimates",
        "note": "iteration_seconds: one weighted Lloyd iteration; numpy: one call of "
                "lloyd_numpy; sklearn: (best time of KMeans.fit with max_iter=iterations_used - "
                "best time with max_iter=1) / (iterations_used - 1), the two fits alternating, "
                "init = the robots, n_init=1, algorithm=lloyd, tol=0; iterations_used < "
                "iterations when the long fit converged strictly at n_iter_long. "
                "fit_seconds (= peer_seconds for sklearn): KMeans.fit with max_iter=1, "
                "including its input validation, centring and final label pass. "
                "mrcov_seconds: bench_peers' best time of one float64 Lloyd iteration as the "
                "engine computes it (the partition route auto chooses, without H; its tiling "
                "done once per sample set beforehand) and centroids, one thread; "
                "mrcov_brute_force_seconds: the same by the vectorised brute force with H; "
                "mrcov_f32_seconds: the float32 brute force. Speed-ups = peer seconds / mrcov "
                "seconds. sklearn uses its default OpenMP threads, sklearn-1thread one"}
    with open(out_path, "w") as f:
        json.dump({"context": meta, "rows": rows}, f, indent=1)
    if not ok:
        print("peers: some centroids differ from mrcov's beyond 1e-9 relative")
        sys.exit(1)


if __name__ == "__main__":
    main()
