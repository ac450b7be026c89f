#!/usr/bin/env python3
"""`mpirun -np R mrcov sweep` against the single-process `mrcov sweep`, in an MPI build.

  outputs     a study and a suite swept over 3 ranks (and a study over 2, bound to a core as
              Open MPI binds by default) write what the single-process sweep writes, byte for
              byte: runs.csv, summary.csv, summary.md, summary.json but its run_info, the tables
              on stdout, and timing.csv's rows without their times (what shard_cli_test
              compares of a merge)
  bad-input   a study file that is not there: exit 2 on every rank, the message said once
  world-size  a launcher's environment saying 3 processes around a process alone in its MPI
              world: refused, exit 2, nothing written

Usage: mpi_sweep_test.py CASE --mrcov BIN --mpirun MPIRUN --source DIR --tmp DIR
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

FAILURES = []


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print("FAIL: " + what, file=sys.stderr)


def run(command, env=None, cwd=None):
    full_env = dict(os.environ)
    full_env.update(env or {})
    p = subprocess.run(command, cwd=cwd, env=full_env, capture_output=True, text=True, timeout=240)
    return p.returncode, p.stdout, p.stderr


def read(path):
    with open(path, "rb") as f:
        return f.read()


def summary_without_run_info(folder):
    j = json.loads(read(os.path.join(folder, "summary.json")))
    j.pop("run_info", None)
    return j


def job_columns(folder):
    """timing.csv without its times: which job each row is."""
    text = read(os.path.join(folder, "timing.csv")).decode()
    return [",".join(line.split(",")[:3]) for line in text.splitlines()]


def compare_study(single, ranked, label):
    for name in ("runs.csv", "summary.csv", "summary.md"):
        check(read(os.path.join(single, name)) == read(os.path.join(ranked, name)),
              "%s: %s differs from the single-process sweep's" % (label, name))
    check(summary_without_run_info(single) == summary_without_run_info(ranked),
          "%s: summary.json (without run_info) differs" % label)
    check(job_columns(single) == job_columns(ranked), "%s: timing.csv's rows differ" % label)
    check(os.path.exists(os.path.join(ranked, "index.html")), "%s: no index.html" % label)


def study_folders(out):
    return sorted(e for e in os.listdir(out) if os.path.isdir(os.path.join(out, e)))


def outputs(a, tmp):
    sweeps = [
        ("study", [os.path.join(a.source, "studies", "aggressiveness.json"), "--seeds", "30"]),
        ("suite", [os.path.join(a.source, "studies", "report.json"), "--seeds", "3"]),
    ]
    for label, study in sweeps:
        single_out = os.path.join(tmp, label + "-single")
        code, single_stdout, err = run([a.mrcov, "sweep"] + study +
                                       ["--threads", "2", "--out", single_out])
        check(code == 0, "%s: single-process sweep exit %d: %s" % (label, code, err))
        launches = [("3 ranks", ["--bind-to", "none", "-np", "3"], "1")]
        if label == "study":
            launches.append(("2 ranks bound", ["-np", "2"], "2"))
        for name, launch, threads in launches:
            out = os.path.join(tmp, label + "-" + name.replace(" ", "-"))
            code, stdout, err = run([a.mpirun, "--oversubscribe"] + launch +
                                    [a.mrcov, "sweep"] + study +
                                    ["--threads", threads, "--out", out])
            what = "%s over %s" % (label, name)
            check(code == 0, "%s: exit %d: %s" % (what, code, err))
            if code != 0:
                continue
            check(stdout == single_stdout, "%s: the tables on stdout differ" % what)
            check(study_folders(out) == study_folders(single_out),
                  "%s: study folders %s, expected %s" % (what, study_folders(out),
                                                         study_folders(single_out)))
            for folder in study_folders(single_out):
                compare_study(os.path.join(single_out, folder), os.path.join(out, folder),
                              what + ": " + folder)
            if name.endswith("bound") and (os.cpu_count() or 1) > 1:
                check("--bind-to none" in err, "%s: no warning about the binding: %s" % (what, err))


def bad_input(a, tmp):
    out = os.path.join(tmp, "out")
    code, stdout, err = run([a.mpirun, "--oversubscribe", "--bind-to", "none", "-np", "3",
                             a.mrcov, "sweep", os.path.join(tmp, "nowhere.json"), "--out", out])
    check(code == 2, "missing study under mpirun: exit %d, expected 2: %s" % (code, err))
    check(err.count("nowhere.json") == 1, "the message not said once: %s" % err)
    check(not os.path.exists(out), "an output folder appeared")


def world_size(a, tmp):
    study = os.path.join(a.source, "studies", "aggressiveness.json")
    for variable in ("OMPI_COMM_WORLD_SIZE", "PMI_SIZE"):
        out = os.path.join(tmp, "out")
        code, stdout, err = run([a.mrcov, "sweep", study, "--seeds", "2", "--out", out],
                                env={variable: "3"})
        check(code == 2, "%s=3: exit %d, expected 2: %s" % (variable, code, err))
        check("the launcher started 3 processes" in err, "%s=3: no message: %s" % (variable, err))
        check(not os.path.exists(out), "%s=3: an output folder appeared" % variable)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("case", choices=["outputs", "bad-input", "world-size"])
    parser.add_argument("--mrcov", required=True)
    parser.add_argument("--mpirun", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--tmp", required=True)
    a = parser.parse_args()
    tmp = os.path.join(a.tmp, a.case)
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    {"outputs": outputs, "bad-input": bad_input, "world-size": world_size}[a.case](a, tmp)
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES), file=sys.stderr)
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
