#pragma once
// Counts heap allocations, for the tests that check a hot path allocates nothing (STYLE.md: no
// allocation after set-up). Linking tests/support/allocation_counter.cc replaces the global
// allocation functions of the whole program with counting versions: operator new and delete,
// and the C allocator underneath them, through which Eigen allocates. Hence each such test is
// a program of its own.

namespace mrcov::test_support {

// Zeroes the count and counts every allocation from now on.
void StartCountingAllocations();
// Stops counting; returns the allocations made since StartCountingAllocations.
long StopCountingAllocations();

// Zeroes the peak and measures, from now on, the largest number of heap bytes (as
// malloc_usable_size counts them) held at once beyond those held now.
void StartMeasuringPeakBytes();
// That peak, since StartMeasuringPeakBytes.
long PeakBytes();

}  // namespace mrcov::test_support
