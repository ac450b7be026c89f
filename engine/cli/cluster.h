#pragma once
// The processes of an MPI job running one `mrcov sweep` (mpirun -np R mrcov sweep ...), or this
// process alone. Rank 0 coordinates: it hands out chunks of job numbers, a rank asking for more
// whenever it has run its chunk, runs chunks itself on a thread of its own, and delivers every
// result in job order to the same on_result as a single-process sweep, which writes the outputs.
// A result travels as its runs.csv and timing.csv rows, read back the way `mrcov merge` reads a
// shard's (io/runs_csv.h), so what rank 0 writes is what the rank that ran it would have.
//
// Built with MRCOV_WITH_MPI, cluster_mpi.cc implements it with MPI; otherwise cluster_alone.cc,
// a world of one process. MPI is initialised only when a launcher started this process: a sweep
// without mpirun runs as it always has, without MPI's second of start-up.

#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/study.h"
#include "engine/sweep.h"

namespace mrcov::cli {

class Cluster {
 public:
  Cluster();  // joins the MPI job when a launcher started this process
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  int Rank() const { return rank_; }
  int Size() const { return size_; }
  // Collective: every rank's `code`, by rank.
  std::vector<int> Gather(int code) const;
  // Rank 0: runs options.jobs over every rank, this one included, and delivers like
  // engine::RunSweep (options.on_result in job order, on the calling thread). With options.stop
  // set no chunk is handed out any more; the jobs not run are the outcome's missing ones. The
  // jobs options.earlier has (an earlier study of a suite ran them) it takes from there rather
  // than handing them out: the other ranks do not have them.
  engine::SweepOutcome Coordinate(const engine::Study& study,
                                  const std::vector<engine::Model>& models,
                                  const engine::SweepOptions& options) const;
  // Every other rank: runs the chunks rank 0 hands out for `study` until it has none left;
  // options.on_result sees each run made here (in each chunk's job order).
  void Work(const engine::Study& study, const std::vector<engine::Model>& models,
            const engine::SweepOptions& options) const;
  // Ends every rank of the job with exit code `code`.
  [[noreturn]] void Abort(int code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool joined_ = false;
  mutable size_t studies_ = 0;  // Coordinate and Work calls so far: the study's place in a suite
};

// The processes a launcher says it started (OMPI_COMM_WORLD_SIZE, PMI_SIZE,
// MV2_COMM_WORLD_SIZE): the largest, 0 when none is set.
int LaunchedProcesses();
// Whether a launcher (Open MPI's, PMI or PMIx) started this process.
bool UnderLauncher();
// Throws InputError when a launcher started several processes but this one is alone in its
// world: a binary of another MPI, or one built without MPI, run as N copies that would each run
// the whole sweep into the same folder.
void RefuseSeparateCopies(int world_size);
// A warning when this process may use fewer cores than the sweep's threads ask (`requested`: 0
// for all cores), because the launcher bound it to some; empty otherwise.
std::string BindingWarning(int requested);

}  // namespace mrcov::cli
