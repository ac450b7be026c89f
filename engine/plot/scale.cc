#include "engine/plot/scale.h"

#include <algorithm>
#include <cmath>

namespace mrcov::plot {

double LinearScale::operator()(double value) const {
  const double width = domain.max - domain.min;
  if (!(std::abs(width) > 0.0)) return 0.5 * (range.min + range.max);
  return range.min + (value - domain.min) / width * (range.max - range.min);
}

double LinearScale::Slope() const {
  const double width = domain.max - domain.min;
  if (!(std::abs(width) > 0.0)) return 0.0;
  return (range.max - range.min) / width;
}

double NiceStep(double span, int target) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, target);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / power;
  const double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
  return nice * power;
}

std::vector<double> NiceTicks(Interval interval, int target) {
  const double span = interval.max - interval.min;
  if (!(span > 0.0) || !std::isfinite(span)) return {interval.min};
  const double step = NiceStep(span, target);
  const double tolerance = 1e-6 * step;
  std::vector<double> ticks;
  const double first = std::ceil((interval.min - tolerance) / step);
  for (double m = first;; m += 1.0) {
    const double value = m * step;
    if (value > interval.max + tolerance) break;
    ticks.push_back(std::abs(value) < tolerance ? 0.0 : value);
  }
  return ticks;
}

Interval NiceInterval(Interval interval, int target) {
  const double span = interval.max - interval.min;
  if (!(span > 0.0) || !std::isfinite(span)) {
    return {interval.min - 0.5, interval.min + 0.5};
  }
  const double step = NiceStep(span, target);
  return {std::floor(interval.min / step + 1e-9) * step,
          std::ceil(interval.max / step - 1e-9) * step};
}

int DecimalsForStep(double step) {
  if (!(step > 0.0) || step >= 1.0) return 0;
  return std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 12);
}

}  // namespace mrcov::plot
