// What the environment says about the launcher that started this process: how many processes
// it started and which cores it left this one. Compiled into every build: one built without MPI
// must refuse to run as N copies too.

#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#include "engine/cli/cluster.h"
#include "engine/io/files.h"
#include "engine/io/input_error.h"

namespace mrcov::cli {
namespace {

// Open MPI's, then PMI's (MPICH, Intel MPI, Slurm's srun), then MVAPICH's world size.
constexpr const char* kWorldSizeVariables[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE",
                                               "MV2_COMM_WORLD_SIZE"};

}  // namespace

int LaunchedProcesses() {
  int most = 0;
  for (const char* name : kWorldSizeVariables) {
    const char* value = std::getenv(name);
    int count = 0;
    if (value && io::ParseWhole(value, count)) most = std::max(most, count);
  }
  return most;
}

bool UnderLauncher() {
  // PMIx gives no size, only this process's rank.
  for (const char* name :
       {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MV2_COMM_WORLD_SIZE", "PMI_RANK", "PMIX_RANK"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

void RefuseSeparateCopies(int world_size) {
  const int launched = LaunchedProcesses();
  if (launched <= 1 || world_size > 1) return;
  throw io::InputError(
      "sweep: the launcher started " + std::to_string(launched) +
      " processes (OMPI_COMM_WORLD_SIZE, PMI_SIZE or MV2_COMM_WORLD_SIZE), but this one is alone "
      "in its MPI world: each copy would run the whole sweep into the same folder. " +
#ifdef MRCOV_WITH_MPI
      "This mrcov is built with Open MPI: start it with Open MPI's mpirun"
#else
      "This mrcov is built without MPI: configure with -DMRCOV_WITH_MPI=ON, or run it without "
      "mpirun"
#endif
  );
}

std::string BindingWarning(int requested) {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (sched_getaffinity(0, sizeof(mask), &mask) != 0) return "";
  const int allowed = CPU_COUNT(&mask);
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  if (allowed >= cores || (requested > 0 && requested <= allowed)) return "";
  return "bound to " + std::to_string(allowed) + " of the machine's " + std::to_string(cores) +
         " cores, so --threads " + (requested > 0 ? std::to_string(requested) : "(all cores)") +
         " runs " + std::to_string(allowed) +
         " thread(s): Open MPI binds each rank to one core when it starts two or fewer; start "
         "mpirun with --bind-to none";
}

}  // namespace mrcov::cli
