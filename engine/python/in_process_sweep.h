#pragma once
// A study's sweep inside the Python interpreter: the engine's RunSweep on a worker thread, the
// rows formatted as runs.csv formats them, and the summary as summary.json holds it. The
// calling thread gives up the GIL while it waits, takes it back every `poll` to let Python
// handle its signals (Ctrl-C) and report progress, and stops the sweep when either raises.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "engine/study.h"

namespace mrcov::python {

struct SweepRows {
  std::string header;             // runs.csv's header line, without its newline
  std::vector<std::string> rows;  // one runs.csv line per run, in job order, without newlines
  std::string summary_json;       // what summary.json holds
};

// Runs every job of `study` on `threads` threads (0: all cores). `progress`, when not None, is
// called with (finished, total) on the calling thread, GIL held. Throws pybind11's
// error_already_set (KeyboardInterrupt, or what `progress` raised) after the runs in flight end.
SweepRows SweepInProcess(const engine::Study& study, int threads, const pybind11::object& progress);

}  // namespace mrcov::python
