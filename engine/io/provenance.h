#pragma once
// Where a result came from: mrcov's version and commit, and the machine.

#include <string>

namespace mrcov::io {

std::string MrcovVersion();
std::string GitCommit();  // the commit the binary was built from ("-dirty": with changes)
std::string HostName();
std::string CpuModel();  // from /proc/cpuinfo, "unknown" elsewhere
// The widest vector instructions the kernels were built for: "avx512", "avx2" or "scalar". Sums
// differ in their last bits between the three (partition_simd.h), owners never.
std::string InstructionSet();
// The most memory this process has held resident so far, in bytes (getrusage).
long long PeakResidentBytes();

}  // namespace mrcov::io
