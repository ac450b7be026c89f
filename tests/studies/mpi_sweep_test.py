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
  resume      a sweep over 3 ranks killed on rank 0 at 5 exact points (the journal's hook,
              MRCOV_KILL_AFTER_RUNS, two of them half-way through a record) and resumed over 3
              ranks each time ends with the single-process sweep's runs.csv, summary.csv and
              summary.json but its run_info; resumed once more it runs nothing; a journal left by
              a killed single-process sweep goes on over 3 ranks, one left over 3 ranks goes on in
              a single process, and a suite killed in its second study goes on over 3 ranks, all
              with the same results; after every kill no process of the sweep is left

Usage: mpi_sweep_test.py CASE --mrcov BIN --mpirun MPIRUN --source DIR --tmp DIR
"""

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys

FAILURES = []


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print("FAIL: " + what, file=sys.stderr)


def ending(pid):
    """Whether a process has ended or is ending: a zombie (mpirun, ending its ranks, may leave
    them to init to reap), or one with a SIGKILL pending."""
    with open("/proc/%d/stat" % pid) as f:
        if f.read().rsplit(")", 1)[1].split()[0] in ("Z", "X"):
            return True
    with open("/proc/%d/status" % pid) as f:
        pending = [int(line.split()[1], 16) for line in f
                   if line.startswith(("SigPnd:", "ShdPnd:"))]
    return any(mask & (1 << (signal.SIGKILL - 1)) for mask in pending)


def session_processes(session):
    """The live processes of a session but this one (mpirun puts each rank in a process group of
    its own, not a session)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit() and int(entry) != os.getpid():
            try:
                if os.getsid(int(entry)) == session and not ending(int(entry)):
                    found.append(int(entry))
            except (OSError, IndexError, ValueError):  # ended meanwhile
                pass
    return found


def run(command, env=None, cwd=None, timeout=240):
    """Runs `command` in a session of its own; past `timeout` seconds ends every process of the
    session (mpirun and its ranks) and fails rather than waiting on."""
    full_env = dict(os.environ)
    full_env.update(env or {})
    p = subprocess.Popen(command, cwd=cwd, env=full_env, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        stdout, stderr = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        for pid in session_processes(p.pid) + [p.pid]:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        stdout, stderr = p.communicate()
        check(False, "%s: still running after %d s, ended" % (" ".join(command), timeout))
        return None, stdout, stderr
    # mpirun ends with its ranks, even when one of them was killed.
    left = session_processes(p.pid)
    for pid in left:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
    check(not left, "%s: processes %s left running, ended" % (" ".join(command), left))
    return p.returncode, stdout, stderr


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


# 2 algorithms x 60 seeds of the reference scenario shortened to 40 iterations: 120 runs; the
# suite adds 40 runs of one algorithm at 30 iterations.
RESUME_STUDY = ('{"name": "res", "algorithms": ["existing", "modified"], '
                '"seeds": {"count": 60, "base": 11}, "overrides": {"iterations": 40}}')
SHORT_STUDY = ('{"name": "short", "algorithms": ["modified"], '
               '"seeds": {"count": 40, "base": 5}, "overrides": {"iterations": 30}}')
SUITE = '{"name": "pair", "studies": ["res.json", "short.json"]}'
RESUME_TIMEOUT = 60  # seconds for one sweep of these 120 or 160 runs: far more than it takes


def compare_resumed(whole, out, label):
    """What resume_test.cc compares: runs.csv, summary.csv, summary.json but its run_info."""
    for name in ("runs.csv", "summary.csv"):
        check(read(os.path.join(whole, name)) == read(os.path.join(out, name)),
              "%s: %s differs from the uninterrupted sweep's" % (label, name))
    check(summary_without_run_info(whole) == summary_without_run_info(out),
          "%s: summary.json (without run_info) differs" % label)


def resume(a, tmp):
    for name, text in (("res.json", RESUME_STUDY), ("short.json", SHORT_STUDY),
                       ("suite.json", SUITE)):
        with open(os.path.join(tmp, name), "w") as f:
            f.write(text)

    def sweep(study, out, hook=None, ranks=3, resumed=False):
        """`mrcov sweep`, over `ranks` ranks or (0) in a single process, the kill hook `hook` in
        every rank's environment: the journal is rank 0's alone, so only rank 0 meets it."""
        command = [a.mrcov, "sweep", os.path.join(tmp, study), "--out", os.path.join(tmp, out)]
        command += ["--threads", "1" if ranks else "2"] + (["--resume"] if resumed else [])
        env = {}
        if ranks:
            hooked = ["-x", "MRCOV_KILL_AFTER_RUNS=" + hook] if hook else []
            command = ([a.mpirun, "--oversubscribe", "--bind-to", "none", "-np", str(ranks)] +
                       hooked + command)
        elif hook:
            env["MRCOV_KILL_AFTER_RUNS"] = hook
        return run(command, env=env, timeout=RESUME_TIMEOUT)

    def killed(result, what, ranks=3):
        code, _, err = result
        if ranks:
            check(code not in (0, None) and
                  re.search(r"process rank 0 .*exited on signal 9", err) is not None,
                  "%s: exit %s, expected rank 0 killed by the hook: %s" % (what, code, err))
        else:
            check(code == -signal.SIGKILL, "%s: exit %s, expected SIGKILL: %s" % (what, code, err))

    def took(result, study, runs, what):
        code, _, err = result
        check(("%s: %d runs taken from" % (study, runs)) in err,
              "%s: expected %d runs of %s taken from the journal: %s" % (what, runs, study, err))

    def finished(result, what):
        code, _, err = result
        check(code == 0, "%s: exit %s: %s" % (what, code, err))
        return code == 0

    code, _, err = sweep("res.json", "whole", ranks=0)
    check(code == 0, "the uninterrupted sweep: exit %s: %s" % (code, err))
    code, _, err = sweep("suite.json", "whole-suite", ranks=0)
    check(code == 0, "the uninterrupted suite: exit %s: %s" % (code, err))
    if FAILURES:
        return
    whole = os.path.join(tmp, "whole", "res")

    # Over 3 ranks, killed 5 times (twice half-way through a record), resumed each time.
    journaled = 0  # whole records so far: what the next resume must take
    for kill, hook in enumerate(("9", "4.5", "13", "6", "2.5")):
        what = "3 ranks, kill %d after %s records" % (kill + 1, hook)
        result = sweep("res.json", "ranks", hook=hook, resumed=kill > 0)
        killed(result, what)
        if journaled > 0:
            took(result, "res", journaled, what)
        journaled += int(float(hook))
    result = sweep("res.json", "ranks", resumed=True)
    if finished(result, "3 ranks, the last resume"):
        took(result, "res", journaled, "3 ranks, the last resume")
        compare_resumed(whole, os.path.join(tmp, "ranks", "res"), "3 ranks resumed 5 times")
        check(study_folders(os.path.join(tmp, "ranks")) == ["res"],
              "3 ranks: folders %s left" % study_folders(os.path.join(tmp, "ranks")))
        # Complete: a resume runs nothing and changes nothing (the other ranks are let go).
        before = read(os.path.join(tmp, "ranks", "res", "summary.json"))
        result = sweep("res.json", "ranks", resumed=True)
        if finished(result, "3 ranks, a resume of the complete sweep"):
            check("nothing to resume" in result[2],
                  "3 ranks, a resume of the complete sweep: %s" % result[2])
            check(read(os.path.join(tmp, "ranks", "res", "summary.json")) == before,
                  "3 ranks, a resume of the complete sweep changed summary.json")

    # A single process's journal resumed over 3 ranks, and 3 ranks' by a single process.
    for label, first, then, hook in (("single then 3 ranks", 0, 3, "17"),
                                     ("3 ranks then single", 3, 0, "11.5")):
        out = label.replace(" ", "-")
        killed(sweep("res.json", out, hook=hook, ranks=first), label, ranks=first)
        result = sweep("res.json", out, ranks=then, resumed=True)
        if finished(result, label):
            took(result, "res", int(float(hook)), label)
            compare_resumed(whole, os.path.join(tmp, out, "res"), label)

    # A suite killed in its second study: the first is complete, the second goes on.
    result = sweep("suite.json", "suite", hook="127")
    killed(result, "suite over 3 ranks")
    result = sweep("suite.json", "suite", resumed=True)
    if finished(result, "suite over 3 ranks, resumed"):
        check("res: complete in" in result[2] and "nothing to resume" in result[2],
              "suite resumed: the first study not taken as complete: %s" % result[2])
        took(result, "short", 7, "suite resumed")
        for study in ("res", "short"):
            compare_resumed(os.path.join(tmp, "whole-suite", study),
                            os.path.join(tmp, "suite", study), "suite resumed: " + study)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("case", choices=["outputs", "bad-input", "world-size", "resume"])
    parser.add_argument("--mrcov", required=True)
    parser.add_argument("--mpirun", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--tmp", required=True)
    a = parser.parse_args()
    tmp = os.path.join(a.tmp, a.case)
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    {"outputs": outputs, "bad-input": bad_input, "world-size": world_size,
     "resume": resume}[a.case](a, tmp)
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES), file=sys.stderr)
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
