#!/usr/bin/env python3
"""Prints the table, the roofline and the peers of one bench/run result folder.

Usage: summarise.py RESULTS_DIR [--markdown FILE]
Reads the Google Benchmark JSON files bench_*.json, peers.json and machine.json that bench/run
wrote there. Standard library only.
"""

import json
import os
import sys

# Flops of one evaluation, for the compute-bound kernels (roofline against the FMA peak).
# A sample-robot pair: dx, dy (2 subtractions), dx*dx, dy*dy (2 multiplications), their sum
# (1 addition) = 5 flops; the compare, minimum and select that follow are not counted.
PAIR_FLOPS = 5
# A candidate-threat pair of the Velocity Obstacle (kernels/velocity_obstacle.cc): relative
# velocity 2, w.w 3, p.w 3, t_min 1 (division), closest point 4, distance 4 (square root
# counted as 1), gap 1, p.p 3, radius^2 1 = 22 flops.
VO_PAIR_FLOPS = 22
# Bytes per sample of the density (two coordinates read, one density written).
DENSITY_BYTES = 24


def load(folder, name):
    path = os.path.join(folder, name)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


# The counter each program is ranked by.
RANK = ["pairs/s", "samples/s", "decisions/s", "steps/s", "runs/s", "flops/s", "bytes/s"]


def runs(doc):
    """One entry per benchmark: of its repetitions, the fastest (the least disturbed)."""
    best = {}
    order = []
    for b in (doc or {}).get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue
        name = b.get("run_name", b["name"])
        rank = next((b[c] for c in RANK if c in b), 0.0)
        if name not in best:
            order.append(name)
            best[name] = (rank, dict(b, name=name))
        elif rank > best[name][0]:
            best[name] = (rank, dict(b, name=name))
    return [best[name][1] for name in order]


def si(value, unit):
    for scale, prefix in [(1e12, "T"), (1e9, "G"), (1e6, "M"), (1e3, "k")]:
        if abs(value) >= scale:
            return "%.3g %s%s" % (value / scale, prefix, unit)
    return "%.3g %s" % (value, unit)


def split(name):
    """'AssignAndAccumulate/f64/scalar/S:1000/n:5' -> ('AssignAndAccumulate/f64', True, 'S:1000/n:5')."""
    parts = name.split("/")
    kernel = [p for p in parts if ":" not in p and p != "real_time"]
    size = "/".join(p for p in parts if ":" in p)
    scalar = "scalar" in kernel
    kernel = "/".join(p for p in kernel if p != "scalar")
    return kernel, scalar, size


def peer_figures(r):
    """(seconds per iteration, its speed-up, KMeans.fit seconds, its speed-up, iterations used)
    of a peers.json row. Rows from before the per-iteration fields: numpy's one call is its
    iteration; scikit-learn's only figure is its 1-iteration fit."""
    if "iteration_seconds" in r:
        fit = r.get("fit_seconds")
        return (r["iteration_seconds"], r.get("iteration_speedup"), fit,
                r.get("fit_speedup") if fit is not None else None, r.get("iterations_used"))
    if r["peer"] == "numpy":
        return r["peer_seconds"], r["speedup"], None, None, 1
    return None, None, r["peer_seconds"], r["speedup"], None


def ms(seconds):
    if seconds is None:
        return ""
    if seconds != seconds:
        return "not timed"
    return "%.4f" % (1e3 * seconds)


def times(speedup, emphasis=""):
    if speedup is None:
        return ""
    if speedup != speedup:
        return "not timed"
    return "%s%.1fx%s" % (emphasis, speedup, emphasis)


def main():
    folder = sys.argv[1]
    markdown = sys.argv[sys.argv.index("--markdown") + 1] if "--markdown" in sys.argv else None
    machine = load(folder, "machine.json") or {}
    roof = {b["name"]: b for b in runs(load(folder, "bench_roofline.json"))}
    fma64 = roof.get("FmaPeak/f64", {}).get("flops/s")
    fma32 = roof.get("FmaPeak/f32", {}).get("flops/s")
    bw1 = roof.get("Triad/threads:1/real_time", {}).get("bytes/s")
    bw2 = roof.get("Triad/threads:2/real_time", {}).get("bytes/s")

    programs = [
        ("bench_density.json", "samples/s", lambda k, v: ("bandwidth", v * DENSITY_BYTES / bw1) if bw1 else None),
        # The grid walk's and the indexed route's pairs/s are brute-force equivalents (S n per
        # second, most pairs never evaluated): no bound.
        ("bench_partition.json", "pairs/s", lambda k, v: ("FMA peak", v * PAIR_FLOPS / (fma32 if "f32" in k else fma64)) if fma64 and k.startswith(("AssignAndAccumulate", "Objective")) else None),
        ("bench_velocity_obstacle.json", "decisions/s", None),
        ("bench_step.json", "steps/s", None),
        ("bench_run.json", "runs/s", None),
        ("bench_scale.json", "steps/s", None),
        ("bench_sweep.json", "runs/s", None),
    ]
    lines = []
    md = []
    header = "%-26s %-24s %13s %13s %8s %9s" % ("kernel", "size", "throughput", "scalar ref", "speed-up", "of bound")
    lines.append(header)
    lines.append("-" * len(header))
    md.append("| kernel | size | throughput | scalar reference | speed-up | fraction of bound |")
    md.append("| --- | --- | ---: | ---: | ---: | ---: |")
    fractions = []
    for program, counter, bound in programs:
        rows = {}
        order = []
        for b in runs(load(folder, program)):
            kernel, scalar, size = split(b["name"])
            key = (kernel, size)
            if key not in rows:
                rows[key] = {}
                order.append(key)
            rows[key]["scalar" if scalar else "fast"] = b
        for key in order:
            fast = rows[key].get("fast")
            ref = rows[key].get("scalar")
            if fast is None or counter not in fast:
                continue
            value = fast.get(counter, 0.0)
            unit = counter.replace("/s", "/s")
            ref_value = ref.get(counter) if ref else None
            speedup = "%.1fx" % (value / ref_value) if ref_value else ""
            frac = ""
            if program == "bench_velocity_obstacle.json" and fma64:
                f = fast.get("pairs/s", 0.0) * VO_PAIR_FLOPS / fma64
                frac = "%.0f%% FMA" % (100 * f)
            elif bound and bound(key[0], value):
                kind, f = bound(key[0], value)
                frac = "%.0f%% %s" % (100 * f, "FMA" if kind == "FMA peak" else "BW")
                fractions.append((key[0], key[1], kind, f))
            label = key[0] + (" (%s)" % fast["label"] if fast.get("label") else "")
            lines.append("%-26s %-24s %13s %13s %8s %9s" % (
                label, key[1], si(value, unit), si(ref_value, unit) if ref_value else "", speedup, frac))
            md.append("| %s | %s | %s | %s | %s | %s |" % (
                label, key[1].replace("/", ", "), si(value, unit), si(ref_value, unit) if ref_value else "",
                speedup, frac))
    print("\n".join(lines))

    print()
    print("Roofline bounds (one core unless stated):")
    rl = []
    if fma64:
        rl.append("FMA peak: %.1f GFLOP/s float64, %.1f GFLOP/s float32 (one core; a pair costs %d flops, "
                  "so the FMA-bound pair rate is %.1f G pairs/s float64, %.1f G pairs/s float32)" %
                  (fma64 / 1e9, fma32 / 1e9, PAIR_FLOPS, fma64 / PAIR_FLOPS / 1e9, fma32 / PAIR_FLOPS / 1e9))
    if bw1:
        rl.append("memory bandwidth (STREAM triad): %.1f GB/s one core, %.1f GB/s two cores" % (bw1 / 1e9, bw2 / 1e9))
    for r in rl:
        print("  " + r)
    key_rows = [f for f in fractions if f[1] in ("S:100000/n:5", "S:100000/n:50") and f[0].startswith("AssignAndAccumulate")]
    # Where the peak and the kernel were timed in turn, each alternation's own ratio: the
    # median of the alternations, instead of a peak measured minutes before the kernel.
    paired = (load(folder, "roofline_pairs.json") or {}).get("rows", [])
    by_kernel = {}
    for row in paired:
        kernel, _, size = split(row["kernel"])
        by_kernel.setdefault((kernel, size), []).append(row["fraction"])
    if by_kernel:
        print("  fused assignment + accumulation at S = 1e5, the FMA peak and the kernel timed in turn "
              "(median of %d alternations; target: at least 25%% of the FMA-bound pair rate):" %
              len({row["alternation"] for row in paired}))
        for (kernel, size), fs in by_kernel.items():
            fs = sorted(fs)
            line = "    %-24s %-14s %5.1f%% of the FMA peak (alternations %s)" % (
                kernel, size, 100 * fs[len(fs) // 2], ", ".join("%.1f%%" % (100 * x) for x in fs))
            print(line)
            rl.append(line.strip())
    elif key_rows:
        print("  fused assignment + accumulation at S = 1e5 (target: at least 25% of the FMA-bound pair rate):")
        for kernel, size, kind, f in key_rows:
            # The samples stream from L2/L3 (S = 1e5: 2.4 MB in float64): at few robots the
            # kernel also meets the bandwidth roof, x, y and w per sample.
            n = int(size.split("n:")[1])
            bytes_per_sample = 12 if "f32" in kernel else 24
            fma = fma32 if "f32" in kernel else fma64
            streamed = f * fma / PAIR_FLOPS / n * bytes_per_sample
            line = "    %-24s %-14s %5.1f%% of the %s" % (kernel, size, 100 * f, kind)
            if bw1:
                line += "; streams %.1f GB/s, %.0f%% of the one-core triad" % (streamed / 1e9, 100 * streamed / bw1)
            print(line)
            rl.append(line.strip())

    sweep = {b["name"]: b for b in runs(load(folder, "bench_sweep.json"))}
    one = sweep.get("Sweep/report/threads:1/real_time")
    two = sweep.get("Sweep/report/threads:2/real_time")
    paired = sorted(b["speedup"] for b in (load(folder, "bench_sweep.json") or {}).get("benchmarks", [])
                    if b.get("run_type") == "iteration" and "paired" in b["name"] and "speedup" in b)
    if one and two:
        rl.append("sweep of the report suite (5 studies x 200 seeds): %.1f runs/s on 1 thread, %.1f on 2 (best "
                  "repetitions); threads busy in runs %.1f%% and %.1f%%, a run's compute time "
                  "%.2f ms on 1 thread and %.2f ms on 2" % (
                      one["runs/s"], two["runs/s"], 100 * one.get("busy", 0),
                      100 * two.get("busy", 0), one.get("ms_per_run", 0),
                      two.get("ms_per_run", 0)))
        print("  " + rl[-1])
    if paired:
        rl.append("parallel speed-up at 2 threads, 1- and 2-thread sweeps timed back to back: "
                  "%.2fx (median of %d repetitions, range %.2f-%.2f; target: at least 1.9x)" % (
                      paired[len(paired) // 2], len(paired), paired[0], paired[-1]))
        print("  " + rl[-1])
    memory = load(folder, "memory.json")
    if memory and len(memory.get("rows", [])) == 2:
        small, large = memory["rows"]
        rl.append("sweep memory: peak resident %.1f MB at %d runs, %.1f MB at %d runs: ratio %.2f "
                  "(target: at most 2)" % (small["peak_resident_bytes"] / 1e6, small["runs"],
                                          large["peak_resident_bytes"] / 1e6, large["runs"],
                                          large["peak_resident_bytes"] / small["peak_resident_bytes"]))
        print("  " + rl[-1])
    if memory and len(memory.get("point_rows", [])) == 2:
        small, large = memory["point_rows"]
        rl.append("sweep memory in grid points: peak resident %.1f MB at %d points, %.1f MB at %d "
                  "points (target: at most 100 MB at 2000)" % (
                      small["peak_resident_bytes"] / 1e6, small["points"],
                      large["peak_resident_bytes"] / 1e6, large["points"]))
        print("  " + rl[-1])

    peers = load(folder, "peers.json")
    pl = []
    for message in (peers or {}).get("context", {}).get("skipped", []):
        print("\nPeers: " + message)
    if peers and peers.get("rows"):
        print()
        print("Peers: one weighted Lloyd iteration on the same data. Headline: time per iteration "
              "(numpy: one call; scikit-learn: (fit of N iterations - fit of 1) / (N - 1); "
              "mrcov: the engine's iteration, the route `auto` chooses, without H, its tiling "
              "done once beforehand), speed-up = peer / mrcov per iteration. Same algorithm: "
              "mrcov's vectorised brute force (every sample against every robot, with H).")
        print("Last column: KMeans.fit, 1 iteration, with input validation (speed-up = fit / "
              "mrcov per iteration). * = the long fit converged strictly, fewer iterations used.")
        print("  %-16s %8s %4s %6s %12s %12s %9s %11s %9s %12s %9s" % (
            "peer", "S", "n", "iters", "peer ms/it", "mrcov ms/it", "speed-up", "brute ms/it",
            "speed-up", "fit(1) ms", "speed-up"))
        for r in peers["rows"]:
            it, it_speedup, fit, fit_speedup, used = peer_figures(r)
            missing = "n/a" if it is None else None  # a peers.json from before the per-iteration fields
            used_text = "" if used is None else "%d%s" % (used, "*" if r.get("strict_convergence") else "")
            brute = r.get("mrcov_brute_force_seconds")
            brute_speedup = it / brute if (brute and it) else None
            line = "  %-16s %8d %4d %6s %12s %12.4f %9s %11s %9s %12s %9s" % (
                r["peer"], r["S"], r["n"], used_text, missing or ms(it), 1e3 * r["mrcov_seconds"],
                missing or times(it_speedup), ms(brute), times(brute_speedup), ms(fit),
                times(fit_speedup))
            print(line)
            pl.append("| %s | %d | %d | %s | %s | %.4f | %s | %s | %s | %s | %s |" % (
                r["peer"], r["S"], r["n"], used_text, missing or ms(it), 1e3 * r["mrcov_seconds"],
                missing or times(it_speedup, "**"), ms(brute), times(brute_speedup), ms(fit),
                times(fit_speedup)))
    elif peers is None:
        print("\nPeers: not run (see bench/run's output)")

    if markdown:
        with open(markdown, "w") as f:
            f.write("Machine: %s (%s), %s, build %s\n\n" % (
                machine.get("cpu_model", "?"), machine.get("flags", "?"), machine.get("compiler", "?"),
                machine.get("build_type", "?")))
            f.write("\n".join(md) + "\n\n")
            f.write("\n".join("- " + r for r in rl) + "\n")
            if pl:
                f.write("\n| peer | S | n | iterations timed | peer ms per iteration | mrcov ms per "
                        "iteration (engine route) | mrcov speed-up per iteration | mrcov brute "
                        "force ms per iteration (same algorithm) | its speed-up | KMeans.fit, 1 "
                        "iteration, with input validation (ms) | its speed-up |\n"
                        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n")
                f.write("\n".join(pl) + "\n")


if __name__ == "__main__":
    main()
