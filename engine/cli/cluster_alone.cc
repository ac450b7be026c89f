// The cluster of a build without MPI: this process alone, rank 0 of one.

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "engine/cli/cluster.h"

namespace mrcov::cli {

Cluster::Cluster() = default;
Cluster::~Cluster() = default;

std::vector<int> Cluster::Gather(int code) const { return {code}; }

engine::SweepOutcome Cluster::Coordinate(const engine::Study& study,
                                         const std::vector<engine::Model>& models,
                                         const engine::SweepOptions& options) const {
  return engine::RunSweep(study, models, options);
}

void Cluster::Work(const engine::Study&, const std::vector<engine::Model>&,
                   const engine::SweepOptions&) const {
  throw std::logic_error("Cluster::Work: a process alone has no coordinator to work for");
}

void Cluster::Abort(int code) const {
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace mrcov::cli
