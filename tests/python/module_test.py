"""The Python package against the mrcov program: same runs, same rows, same errors.

Run by CTest (tests/python/CMakeLists.txt) as
    python3 module_test.py MRCOV_BINARY SOURCE_DIR TMP_DIR
with the package's build folder on PYTHONPATH.
"""

import csv
import json
import math
import os
import signal
import subprocess
import sys
import unittest

import numpy as np

import mrcov

BINARY, SOURCE, TMP = sys.argv[1:4]
del sys.argv[1:4]
# Per run, not results: the wall times the CLI and the module measure separately.
TIMING = {"compute_seconds", "decision_seconds"}


def cli(*args, check=True):
    done = subprocess.run([BINARY, *args], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"mrcov {' '.join(args)}: exit {done.returncode}: {done.stderr}")
    return done


def temporary(name):
    os.makedirs(TMP, exist_ok=True)
    return os.path.join(TMP, name)


def same(a, b):
    return (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b)) or a == b


class RunTest(unittest.TestCase):
    def test_run_equals_the_cli_json_for_three_seeds_and_both_algorithms(self):
        scenario = mrcov.default_scenario()
        scenario["iterations"] = 150
        path = temporary("run_scenario.json")
        with open(path, "w") as f:
            json.dump(scenario, f)
        for algorithm in ["existing", "modified"]:
            for seed in [0, 1, 7]:
                out = temporary(f"run_{algorithm}_{seed}.json")
                cli("run", path, "--seed", str(seed), "--algorithm", algorithm, "--json", out)
                with open(out) as f:
                    expected = json.load(f)
                got = mrcov.run(scenario, seed=seed, algorithm=algorithm)
                self.assertEqual(set(got), set(expected))
                for key in set(expected) - TIMING:
                    self.assertEqual(got[key], expected[key], f"{algorithm} seed {seed}: {key}")
                # The statistics over robots are those of the per-robot lists (the sum to
                # rounding: newer Pythons compensate their float sums).
                over = got["over_robots"]["path_length"]
                self.assertAlmostEqual(over["sum"], sum(got["path_length"]), places=9)
                self.assertEqual(over["max"], max(got["path_length"]))
                self.assertEqual(over["median"], float(np.median(got["path_length"])))
                # A file path reads as the CLI reads it.
                by_path = mrcov.run(path, seed=seed, algorithm=algorithm)
                self.assertEqual({k: by_path[k] for k in set(by_path) - TIMING},
                                 {k: got[k] for k in set(got) - TIMING})

    def test_trace_arrays_equal_the_cli_trace(self):
        scenario = {"iterations": 60}
        path = temporary("trace_scenario.json")
        with open(path, "w") as f:
            json.dump(scenario, f)
        trace_csv = temporary("trace.csv")
        cli("run", path, "--seed", "3", "--trace", trace_csv)
        got = mrcov.run(scenario, seed=3, trace=True)["trace"]
        with open(trace_csv) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(got["positions"].shape, (61, 5, 2))
        self.assertEqual(got["obstacle_positions"].shape, (61, 1, 2))
        self.assertEqual(got["in_collision"].dtype, np.bool_)
        for k, row in enumerate(rows):
            self.assertEqual(int(row["k"]), got["iteration"][k])
            for i in range(5):
                self.assertEqual(float(row[f"x_{i + 1}"]), got["positions"][k, i, 0])
                self.assertEqual(float(row[f"y_{i + 1}"]), got["positions"][k, i, 1])
                self.assertEqual(float(row[f"goal_x_{i + 1}"]), got["goals"][k, i, 0])
                self.assertEqual(row[f"collision_{i + 1}"] == "1", got["in_collision"][k, i])
            self.assertEqual(float(row["obstacle_x_1"]), got["obstacle_positions"][k, 0, 0])
            self.assertEqual(float(row["observed_y_1"]), got["observed_obstacle_positions"][k, 0, 1])
            self.assertTrue(same(float(row["position_error"]), float(got["position_error"][k])))
            self.assertTrue(same(float(row["objective"]), float(got["objective"][k])))


class BadInputTest(unittest.TestCase):
    def test_a_bad_scenario_raises_value_error_with_the_cli_message(self):
        bad = {"robots": {"radius": -1}}
        path = temporary("bad_scenario.json")
        with open(path, "w") as f:
            json.dump(bad, f)
        done = cli("run", path, check=False)
        self.assertEqual(done.returncode, 2)
        cli_message = done.stderr.strip().removeprefix("mrcov: ")
        with self.assertRaises(ValueError) as raised:
            mrcov.validate(path)
        self.assertEqual(str(raised.exception), cli_message)
        with self.assertRaises(ValueError) as raised:
            mrcov.run(bad)
        self.assertIn("scenario: robots.radius: expected", str(raised.exception))
        self.assertEqual(str(raised.exception), cli_message.replace(path, "scenario", 1))

    def test_unknown_fields_algorithms_and_seeds_are_refused(self):
        with self.assertRaisesRegex(ValueError, r"^scenario: robots\.colour: "):
            mrcov.validate({"robots": {"colour": "red"}})
        with self.assertRaisesRegex(ValueError, "algorithm: expected"):
            mrcov.run({}, algorithm="fastest")
        with self.assertRaisesRegex(ValueError, "seed: expected"):
            mrcov.run({}, seed=-1)
        with self.assertRaisesRegex(ValueError, "finite"):
            mrcov.validate({"dt": float("nan")})
        with self.assertRaisesRegex(ValueError, r"^study: name: "):
            mrcov.sweep({"name": "a b"})

    def test_a_scenario_over_the_memory_limit_is_refused_before_it_runs(self):
        with self.assertRaisesRegex(ValueError, "samples.grid_cells"):
            mrcov.run({"samples": {"grid_cells": [20000, 20000]}})


class SweepTest(unittest.TestCase):
    STUDY = os.path.join(SOURCE, "studies", "aggressiveness.json")

    def cli_sweep(self, name):
        out = temporary(name)
        cli("sweep", self.STUDY, "--seeds", "6", "--out", out, "iterations=120")
        folder = os.path.join(out, "aggressiveness")
        with open(os.path.join(folder, "runs.csv")) as f:
            rows = list(csv.reader(f))
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
        return rows, summary

    def test_sweep_rows_and_summary_equal_the_cli_sweep(self):
        rows, summary = self.cli_sweep("sweep_cli")
        got = mrcov.sweep(self.STUDY, seeds=6, threads=2, overrides=["iterations=120"])
        header, body = rows[0], rows[1:]
        self.assertEqual(got["columns"], header)
        self.assertEqual(set(got["runs"]), set(header))
        runs = got["runs"]
        for c, name in enumerate(header):
            column = runs[name]
            self.assertEqual(len(column), len(body), name)
            for r, row in enumerate(body):
                cell, value = row[c], column[r]
                if name.startswith("obstacles[") or name == "algorithm":
                    self.assertEqual(json.loads(cell) if name != "algorithm" else cell, value)
                elif cell == "":
                    self.assertTrue(math.isnan(value), f"{name} row {r}")
                elif column.dtype.kind in "iu":
                    self.assertEqual(int(cell), int(value), f"{name} row {r}")
                else:
                    self.assertTrue(same(float(cell), float(value)), f"{name} row {r}: {cell}")
        # Every statistic; run_info says how the sweep ran and study.file where it was read.
        for key in set(summary) - {"run_info", "mrcov"}:
            self.assertEqual(got["summary"][key], summary[key], key)

    def test_a_study_given_as_a_dict_runs_as_its_file(self):
        with open(self.STUDY) as f:
            study = json.load(f)
        by_dict = mrcov.sweep(study, seeds=4, overrides="iterations=100")
        by_file = mrcov.sweep(self.STUDY, seeds=4, overrides="iterations=100")
        for name in by_file["columns"]:
            np.testing.assert_array_equal(by_dict["runs"][name], by_file["runs"][name])
        self.assertEqual(by_dict["summary"]["results"], by_file["summary"]["results"])

    def test_ctrl_c_stops_a_sweep_under_way_and_the_next_one_runs(self):
        seen = []

        def interrupt(done, total):
            seen.append((done, total))
            if len(seen) == 1:
                os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C does

        with self.assertRaises(KeyboardInterrupt):
            mrcov.sweep(self.STUDY, seeds=400, progress=interrupt)
        self.assertEqual(len(seen), 1)
        self.assertLess(seen[0][0], seen[0][1])
        after = mrcov.sweep(self.STUDY, seeds=2, overrides="iterations=50")
        self.assertEqual(len(after["runs"]["point"]), 3 * 2)  # 3 points, 1 algorithm

    def test_an_exception_from_progress_stops_the_sweep_and_reaches_the_caller(self):
        def fail(done, total):
            raise RuntimeError("stop here")

        with self.assertRaisesRegex(RuntimeError, "stop here"):
            mrcov.sweep(self.STUDY, seeds=400, progress=fail)

    def test_progress_ends_at_the_total(self):
        seen = []
        mrcov.sweep(self.STUDY, seeds=2, overrides="iterations=50",
                    progress=lambda done, total: seen.append((done, total)))
        self.assertEqual(seen[-1], (6, 6))


class ExampleTest(unittest.TestCase):
    def test_the_example_script_runs_and_writes_its_figure(self):
        figure = temporary("compare_methods.png")
        if os.path.exists(figure):
            os.remove(figure)
        script = os.path.join(SOURCE, "docs", "examples", "compare_methods.py")
        done = subprocess.run([sys.executable, script, "--seeds", "8", "--out", figure],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(figure, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertIn("all robots arrived", done.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
