#!/usr/bin/env python3
"""Peers of mrcov's Lloyd iteration, on exactly the datasets bench_peers wrote.

For each dataset file (see bench/bench_peers.cc for its layout): checks that scikit-learn's
KMeans (sample_weight, algorithm="lloyd", init = the robot positions, n_init=1, max_iter=1)
and a plain numpy implementation give mrcov's centroids to 1e-9 relative, then times them and
prints mrcov's speed-up over each (peer time / mrcov time). Writes the figures as JSON.

Usage: peers.py DATA_DIR OUTPUT_JSON
A peer that is not installed is skipped with a message.
"""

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
    SKIPPED.append("scikit-learn is not installed (Debian: python3-sklearn): skipped")
    print("peers: " + SKIPPED[-1])

try:
    from threadpoolctl import threadpool_limits
except ImportError:
    threadpool_limits = None

RTOL = 1e-9


def load(path):
    with open(path, "rb") as f:
        s, n = np.frombuffer(f.read(16), dtype="<i8")
        body = np.frombuffer(bytearray(f.read()), dtype="<f8")  # writable, as sklearn needs
    parts = {}
    at = 0
    for name, size in [("x", s), ("y", s), ("w", s), ("rx", n), ("ry", n), ("gx", n),
                       ("gy", n), ("seconds", 1), ("seconds_f32", 1)]:
        parts[name] = body[at:at + size]
        at += size
    parts["seconds"] = float(parts["seconds"][0])
    parts["seconds_f32"] = float(parts["seconds_f32"][0])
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


def lloyd_sklearn(x, y, w, rx, ry):
    km = KMeans(n_clusters=rx.size, init=np.column_stack([rx, ry]), n_init=1, max_iter=1,
                algorithm="lloyd")
    km.fit(np.column_stack([x, y]), sample_weight=w)
    return km.cluster_centers_[:, 0], km.cluster_centers_[:, 1]


def best_seconds(f, budget):
    best = float("inf")
    spent = 0.0
    r = 0
    while r < 3 or (spent < budget and r < 200):
        start = time.perf_counter()
        f()
        t = time.perf_counter() - start
        best = min(best, t)
        spent += t
        r += 1
    return best


def agree(gx, gy, d):
    return (np.all(np.abs(gx - d["gx"]) <= RTOL * np.abs(d["gx"])) and
            np.all(np.abs(gy - d["gy"]) <= RTOL * np.abs(d["gy"])))


def main():
    data_dir, out_path = sys.argv[1], sys.argv[2]
    rows = []
    files = sorted(glob.glob(os.path.join(data_dir, "lloyd_S*_n*.bin")),
                   key=lambda p: load(p)[:2])
    peers = [("numpy", lloyd_numpy, {})]
    if KMeans is not None:
        peers.append(("sklearn", lloyd_sklearn, {}))
        if threadpool_limits is not None:
            peers.append(("sklearn-1thread", lloyd_sklearn, {"limit": 1}))
    print("%-16s %8s %4s %12s %12s %10s  %s" %
          ("peer", "S", "n", "peer ms", "mrcov ms", "speed-up", "centroids"))
    ok = True
    for path in files:
        s, n, d = load(path)
        args = (d["x"], d["y"], d["w"], d["rx"], d["ry"])
        for name, f, opts in peers:
            def run():
                if "limit" in opts:
                    with threadpool_limits(limits=opts["limit"]):
                        return f(*args)
                return f(*args)
            gx, gy = run()
            same = agree(gx, gy, d)
            ok = ok and same
            budget = 0.5 if s <= 100000 else 1.5
            seconds = best_seconds(run, budget) if same else float("nan")
            row = {"peer": name, "S": s, "n": n, "peer_seconds": seconds,
                   "mrcov_seconds": d["seconds"], "mrcov_f32_seconds": d["seconds_f32"],
                   "speedup": seconds / d["seconds"], "speedup_f32": seconds / d["seconds_f32"],
                   "centroids_agree": bool(same)}
            rows.append(row)
            print("%-16s %8d %4d %12.3f %12.3f %9.1fx  %s" %
                  (name, s, n, 1e3 * seconds, 1e3 * d["seconds"], row["speedup"],
                   "agree to 1e-9" if same else "DIFFER: not timed"))
    meta = {"numpy": np.__version__, "skipped": SKIPPED,
            "sklearn": sklearn.__version__ if KMeans is not None else None,
            "note": "speedup = peer seconds / mrcov seconds (float64 kernel, one thread); "
                    "sklearn uses its default OpenMP threads, sklearn-1thread one; "
                    "KMeans.fit includes its input checks and final label pass"}
    with open(out_path, "w") as f:
        json.dump({"context": meta, "rows": rows}, f, indent=1)
    if not ok:
        print("peers: some centroids differ from mrcov's beyond 1e-9 relative")
        sys.exit(1)


if __name__ == "__main__":
    main()
