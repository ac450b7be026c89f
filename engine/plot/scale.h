#pragma once
// Linear scales from data to pixels, and "nice" tick values for axes.

#include <string>
#include <vector>

namespace mrcov::plot {

struct Interval {
  double min = 0.0;
  double max = 1.0;
};

// Maps the domain [domain.min, domain.max] linearly onto [range.min, range.max] (a range may
// run backwards, as a y axis does on screen). A zero-width domain maps to the range's middle.
struct LinearScale {
  Interval domain;
  Interval range;
  double operator()(double value) const;
  // Pixels per data unit (signed).
  double Slope() const;
};

// A step of 1, 2 or 5 times a power of ten giving about `target` intervals over `span`.
double NiceStep(double span, int target);

// The multiples of NiceStep(hi - lo, target) within [lo, hi] (with a tolerance of a
// millionth of the step at both ends). An empty or degenerate interval gives {lo}.
std::vector<double> NiceTicks(Interval interval, int target);

// The interval widened outwards to multiples of its nice step.
Interval NiceInterval(Interval interval, int target);

// The decimals needed to write multiples of a nice step (1, 2 or 5 times a power of ten)
// exactly: 0 for steps >= 1.
int DecimalsForStep(double step);

}  // namespace mrcov::plot
