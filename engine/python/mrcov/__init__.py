"""mrcov in Python: the same engine as the mrcov program, in process.

    import mrcov
    scenario = mrcov.default_scenario()          # a complete scenario, as a dict
    scenario["avoidance"]["safety_margin"] = 3
    mrcov.validate(scenario)                     # ValueError naming the field if it is bad
    summary = mrcov.run(scenario, seed=7, trace=True)
    result = mrcov.sweep("studies/aggressiveness.json", seeds=200)
    # pandas.DataFrame(result["runs"]) is runs.csv; result["summary"] is summary.json

A scenario or a study is a dict (the JSON of a scenario or study file) or the path of a file.
Results equal the CLI's for the same scenario, algorithm and seed: `run` returns what
`mrcov run --json` writes, `sweep` the rows of the runs.csv and the summary.json that
`mrcov sweep` writes (docs/python.md).
"""

import csv
import json
import math
import os

import numpy as np

from . import _core

__all__ = ["default_scenario", "validate", "run", "sweep", "max_threads"]

# Cores the engine uses when threads=0.
max_threads = _core.max_threads


def _plain(value):
    # numpy scalars and arrays, which json cannot write, as the Python values they hold.
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"mrcov: a value of type {type(value).__name__} is not JSON: {value!r}")


def _source(value, kind):
    """(text or path, is_file, name for messages) of a scenario or study given as dict or path."""
    if isinstance(value, (str, os.PathLike)):
        path = os.fspath(value)
        return path, True, path
    if isinstance(value, dict):
        try:
            text = json.dumps(value, allow_nan=False, default=_plain)
        except ValueError:
            raise ValueError(
                f"{kind}: expected finite numbers, found NaN or infinity (JSON has neither)"
            ) from None
        return text, False, kind
    raise TypeError(f"mrcov: expected a {kind} as a dict or a file path, found {type(value).__name__}")


def _limit(memory_limit):
    if memory_limit is None:
        return None
    if isinstance(memory_limit, bool) or not isinstance(memory_limit, int) or memory_limit < 1:
        raise ValueError(f"memory_limit: expected a byte count >= 1 or None, found {memory_limit!r}")
    return memory_limit


def default_scenario():
    """The reference scenario with every field, as a dict (`mrcov scenario --print-default`)."""
    return json.loads(_core.default_scenario())


def validate(scenario, memory_limit=None):
    """Checks a scenario (dict or file path); raises ValueError naming the field otherwise.

    Also refuses a scenario whose run would take more than memory_limit bytes (default 4 GiB),
    as the CLI's --memory-limit does.
    """
    text, is_file, source = _source(scenario, "scenario")
    _core.validate(text, is_file, source, _limit(memory_limit))


def run(scenario=None, seed=0, algorithm="modified", trace=False, memory_limit=None):
    """One run: the dict `mrcov run --json` writes (per-robot lists, totals, the scenario).

    scenario: a dict or a file path; None is the reference scenario. algorithm: "modified" (the
    scenario as written) or "existing" (no avoidance, no patrol). With trace=True the dict also
    has "trace", numpy arrays over the iterations k = 0..K: "iteration" (K+1), "positions" and
    "goals" (K+1 x robots x 2), "in_collision" (K+1 x robots), "obstacle_positions" and
    "observed_obstacle_positions" (K+1 x obstacles x 2), "obstacle_active" (K+1 x obstacles),
    "position_error" and "objective" (K+1); with unicycle robots, "heading" (K+1 x robots).
    """
    if scenario is None:
        scenario = {}
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**64:
        raise ValueError(f"seed: expected an integer in [0, 2^64), found {seed!r}")
    text, is_file, source = _source(scenario, "scenario")
    summary_text, arrays = _core.run(text, is_file, source, int(seed), str(algorithm), bool(trace),
                                     _limit(memory_limit))
    summary = json.loads(summary_text)
    if arrays is not None:
        summary["trace"] = arrays
    return summary


def _axis_column(cells):
    # Axis values are JSON in runs.csv; a column of numbers becomes a numeric array.
    values = [json.loads(cell) for cell in cells]
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return np.array(values, dtype=np.int64)
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return np.array(values, dtype=np.float64)
    column = np.empty(len(values), dtype=object)
    column[:] = values
    return column


def _number_column(name, cells):
    # Integers stay integers; a column with an empty cell (a robot the point does not have, a
    # metric its task does not count) or a real number becomes float64, empty cells NaN.
    if name == "run_seed":
        return np.array([int(c) for c in cells], dtype=np.uint64)
    try:
        return np.array([int(c) for c in cells], dtype=np.int64)
    except ValueError:
        return np.array([float(c) if c else math.nan for c in cells], dtype=np.float64)


def _columns(header, rows):
    names = next(csv.reader([header]))
    table = list(csv.reader(rows)) if rows else []
    cells = list(zip(*table)) if table else [() for _ in names]
    first_axis, algorithm = 1, names.index("algorithm")
    columns = {}
    for c, name in enumerate(names):
        if first_axis <= c < algorithm:
            columns[name] = _axis_column(cells[c])
        elif name == "algorithm":
            columns[name] = np.array(cells[c], dtype=object)
        else:
            columns[name] = _number_column(name, cells[c])
    return columns


def sweep(study, seeds=None, threads=0, overrides=(), progress=None, memory_limit=None):
    """Runs a study in process, as `mrcov sweep` does, without writing files.

    study: a dict (a study file's JSON; a "scenario" given by file name is found from the
    working folder) or a study file's path. seeds: the seed count (default the study's).
    threads: 0 for every core. overrides: "PATH=VALUE" or "PATH=V1,V2" strings, as on the
    command line. progress: called as progress(finished, total) every 50 ms, and once before.

    Returns {"runs": {column: numpy array}, "columns": [names], "summary": dict}: the columns of
    runs.csv (pandas.DataFrame(result["runs"]) is the table) and what summary.json holds. The
    GIL is released while the runs go on; Ctrl-C (or an exception from progress) stops the
    sweep: the runs in flight end, then KeyboardInterrupt (or that exception) is raised.
    """
    if seeds is not None and (isinstance(seeds, bool) or not isinstance(seeds, (int, np.integer))
                              or not 1 <= seeds <= 2**31 - 1):
        raise ValueError(f"seeds: expected an integer >= 1 or None, found {seeds!r}")
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or not 0 <= threads <= 1024:
        raise ValueError(f"threads: expected an integer in [0, 1024], found {threads!r}")
    if isinstance(overrides, str):
        overrides = [overrides]
    text, is_file, source = _source(study, "study")
    header, rows, summary_text = _core.sweep(text, is_file, source,
                                             None if seeds is None else int(seeds), int(threads),
                                             [str(o) for o in overrides], _limit(memory_limit),
                                             progress)
    return {"runs": _columns(header, rows), "columns": next(csv.reader([header])),
            "summary": json.loads(summary_text)}
