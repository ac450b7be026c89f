#include "engine/hypothesis.h"

#include <cmath>

#include "engine/statistics.h"

namespace mrcov::engine {

double StudentTUpperTail(double t, double dof) {
  const double half = 0.5 * RegularizedIncompleteBeta(dof / 2, 0.5, dof / (dof + t * t));
  return t >= 0 ? half : 1.0 - half;
}

double WelchGreaterPValue(const SampleSummary& a, const SampleSummary& b) {
  const double va = a.n > 0 ? a.sd * a.sd / static_cast<double>(a.n) : 0.0;
  const double vb = b.n > 0 ? b.sd * b.sd / static_cast<double>(b.n) : 0.0;
  const double se = std::sqrt(va + vb);
  const double difference = a.mean - b.mean;
  if (se == 0.0) return difference > 0 ? 0.0 : 1.0;
  const double dof = (va + vb) * (va + vb) /
                     ((a.n > 1 ? va * va / static_cast<double>(a.n - 1) : 0.0) +
                      (b.n > 1 ? vb * vb / static_cast<double>(b.n - 1) : 0.0));
  return StudentTUpperTail(difference / se, std::isfinite(dof) && dof > 0 ? dof : 1.0);
}

double BinomialBelowPValue(int64_t successes, int64_t trials, double bound) {
  if (successes >= trials) return 1.0;
  // P(X <= k | p) = 1 - I_p(k + 1, n - k).
  return 1.0 - RegularizedIncompleteBeta(static_cast<double>(successes) + 1,
                                         static_cast<double>(trials - successes), bound);
}

double BonferroniZ(double family_alpha, int64_t tests) {
  return NormalQuantile(1.0 - family_alpha / (2.0 * static_cast<double>(tests > 0 ? tests : 1)));
}

}  // namespace mrcov::engine
