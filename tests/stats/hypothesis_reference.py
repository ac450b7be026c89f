#!/usr/bin/python3
"""Reference p-values for tests/stats/hypothesis_test.cc, from scipy (and mpmath for the exact
tails, which scipy cannot give below a double's range).

Run with the system python, which has scipy 1.10.1 and mpmath 1.3.0:

    /usr/bin/python3 tests/stats/hypothesis_reference.py > tests/stats/hypothesis_reference.txt

Every line is `test<TAB>label<TAB>arguments...<TAB>log10_p`, log10 p written with 17 significant
digits; a histogram argument is `value:count,value:count,...` in ascending order of value (`-`
when empty). Approximate tests (t, normal) are scipy's own value; exact tests (binomial,
hypergeometric, the rank tests' exact distributions conditional on the ties) are summed at 40
digits with mpmath or in exact integers, and checked against scipy wherever scipy's double holds
the value: its exact distributions where there is no tie, scipy.stats.permutation_test (and an
enumeration of every sign assignment or split) for the tied samples of up to 16 values.
"""

import math
import sys
from collections import Counter

import mpmath
import numpy as np
import scipy
from scipy import stats

mpmath.mp.dps = 40


def safe_log10(p):
    return math.log10(p) if p > 0 else -math.inf


def log10_of(p):
    return float(mpmath.log10(p)) if p > 0 else -math.inf


def fmt(x):
    return repr(float(x)) if math.isfinite(x) else str(x)


def histogram(values):
    counts = sorted(Counter(int(v) for v in values).items())
    return counts


def histogram_text(counts):
    return ",".join(f"{v}:{c}" for v, c in counts) if counts else "-"


def expand(counts):
    return np.repeat(np.array([v for v, _ in counts], dtype=np.int64),
                     np.array([c for _, c in counts], dtype=np.int64))


def check_against_scipy(label, log10_exact, p_scipy, tolerance=1e-9):
    """The mpmath/integer value must agree with scipy's wherever scipy's is a normal double."""
    if p_scipy > 1e-300:
        exact = 10.0 ** log10_exact
        assert abs(exact - p_scipy) <= tolerance * max(exact, p_scipy), (label, exact, p_scipy)


# --- Exact tails at 40 digits -------------------------------------------------------------

def mp_tail_sum(log_first, ratio, count):
    """log of sum_{i < count} t_i with t_0 = exp(log_first), t_{i+1} = t_i * ratio(i), stopping
    once the terms no longer matter at 40 digits."""
    total = mpmath.mpf(1)
    term = mpmath.mpf(1)
    for i in range(count - 1):
        term *= ratio(i)
        total += term
        if term < total * mpmath.mpf(10) ** -45:
            break
    return log_first + mpmath.log(total)


def mp_log_choose(n, k):
    return mpmath.loggamma(n + 1) - mpmath.loggamma(k + 1) - mpmath.loggamma(n - k + 1)


def binomial_upper_log10(k, n, p):
    """log10 P(X >= k), X ~ Binomial(n, p), at 40 digits."""
    if k <= 0:
        return 0.0
    if k > n:
        return -math.inf
    p = mpmath.mpf(p)
    q = 1 - p
    # Sum the upper tail directly when it does not contain the mode, else 1 - the lower tail.
    if k >= (n + 1) * p - 1:
        first = mp_log_choose(n, k) + k * mpmath.log(p) + (n - k) * mpmath.log(q)
        log_tail = mp_tail_sum(first, lambda i: (n - k - i) / mpmath.mpf(k + i + 1) * p / q,
                               n - k + 1)
        return float(log_tail / mpmath.log(10))
    j = k - 1
    first = mp_log_choose(n, j) + j * mpmath.log(p) + (n - j) * mpmath.log(q)
    log_lower = mp_tail_sum(first, lambda i: (j - i) / mpmath.mpf(n - j + i + 1) * q / p, j + 1)
    return log10_of(1 - mpmath.exp(log_lower))


def hypergeometric_upper_log10(k, population, successes, draws):
    low = max(0, draws - (population - successes))
    high = min(draws, successes)
    if k <= low:
        return 0.0
    if k > high:
        return -math.inf
    failures = population - successes
    total = mp_log_choose(population, draws)

    def log_pmf(x):
        return mp_log_choose(successes, x) + mp_log_choose(failures, draws - x) - total

    def up(x):
        return mpmath.mpf((successes - x) * (draws - x)) / ((x + 1) * (failures - draws + x + 1))

    def down(x):
        return mpmath.mpf(x * (failures - draws + x)) / ((successes - x + 1) * (draws - x + 1))

    if k == high or up(k) <= 1:
        log_tail = mp_tail_sum(log_pmf(k), lambda i: up(k + i), high - k + 1)
        return float(log_tail / mpmath.log(10))
    log_lower = mp_tail_sum(log_pmf(k - 1), lambda i: down(k - 1 - i), k - low)
    return log10_of(1 - mpmath.exp(log_lower))


def normal_upper_log10(z):
    return log10_of(mpmath.erfc(z / mpmath.sqrt(2)) / 2)


# scipy 1.10.1 cubes the tie counts in int64 (find_repeats, np.unique), which overflows once a
# group of tied values exceeds 2^63^(1/3) ~ 2.1e6: the normal approximations are therefore
# recomputed here from their formula in exact integers and 40 digits, and checked against
# scipy only where scipy does not overflow.
SCIPY_TIE_LIMIT = 2000000


def wilcoxon_normal_log10(counts):
    """scipy's normal approximation (zeros dropped, tie-corrected, no continuity correction)."""
    magnitudes = Counter()
    positive = Counter()
    for v, c in counts:
        if v != 0:
            magnitudes[abs(v)] += c
            if v > 0:
                positive[v] += c
    n = sum(magnitudes.values())
    twice_w_plus = 0  # twice the positive rank sum, an integer
    below = 0
    tie_term = 0
    for m in sorted(magnitudes):
        t = magnitudes[m]
        twice_w_plus += positive[m] * (2 * below + t + 1)
        tie_term += t ** 3 - t
        below += t
    mean = mpmath.mpf(n * (n + 1)) / 4
    variance = mpmath.mpf(2 * n * (n + 1) * (2 * n + 1) - tie_term) / 48
    return normal_upper_log10((mpmath.mpf(twice_w_plus) / 2 - mean) / mpmath.sqrt(variance))


def mann_whitney_normal_log10(a_counts, b_counts):
    """scipy's asymptotic U test: tie-corrected variance, continuity correction 1/2."""
    a = dict(a_counts)
    b = dict(b_counts)
    na, nb = sum(a.values()), sum(b.values())
    n = na + nb
    twice_u = 0
    b_below = 0
    tie_term = 0
    for v in sorted(set(a) | set(b)):
        ca, cb = a.get(v, 0), b.get(v, 0)
        twice_u += ca * (2 * b_below + cb)
        b_below += cb
        tie_term += (ca + cb) ** 3 - (ca + cb)
    variance = mpmath.mpf(na * nb) / 12 * (n + 1 - mpmath.mpf(tie_term) / (n * (n - 1)))
    if variance == 0:
        return 0.0
    z = (mpmath.mpf(twice_u) / 2 - mpmath.mpf(na * nb) / 2 - mpmath.mpf(1) / 2) / mpmath.sqrt(variance)
    return normal_upper_log10(z)


def check_log10(label, log10_reference, p_scipy, tolerance=1e-9):
    if p_scipy > 1e-300:
        check_against_scipy(label, log10_reference, p_scipy, tolerance)


def wilcoxon_exact_log10(d):
    """P(W+ >= observed) under the exact null of n distinct non-zero |d|, in integers."""
    n = len(d)
    ranks = {v: r + 1 for r, v in enumerate(sorted(abs(x) for x in d))}
    w_plus = sum(ranks[abs(x)] for x in d if x > 0)
    counts = [1] + [0] * (n * (n + 1) // 2)
    for rank in range(1, n + 1):
        for s in range(len(counts) - 1, rank - 1, -1):
            counts[s] += counts[s - rank]
    return log10_of(mpmath.mpf(sum(counts[w_plus:])) / mpmath.mpf(2) ** n)


def doubled_mid_ranks(values):
    """Twice the mid-ranks of `values` (integers), from scipy's rankdata."""
    return [int(round(2 * r)) for r in stats.rankdata(values, method="average")]


def wilcoxon_conditional_log10(d):
    """P(W+ >= observed) given the tied |d| (zeros dropped): every sign flip of the non-zero
    differences equally likely. Exact integers: a dict from doubled rank sum to the number of
    sign assignments."""
    d = [x for x in d if x != 0]
    ranks = doubled_mid_ranks([abs(x) for x in d])
    observed = sum(r for r, x in zip(ranks, d) if x > 0)
    counts = {0: 1}
    for r in ranks:
        grown = Counter(counts)
        for s, c in counts.items():
            grown[s + r] += c
        counts = grown
    at_least = sum(c for s, c in counts.items() if s >= observed)
    return log10_of(mpmath.mpf(at_least) / mpmath.mpf(2) ** len(d))


def wilcoxon_enumerated_log10(d):
    """The same by enumerating all 2^n sign assignments (n <= 16)."""
    import itertools
    d = [x for x in d if x != 0]
    ranks = doubled_mid_ranks([abs(x) for x in d])
    observed = sum(r for r, x in zip(ranks, d) if x > 0)
    hits = sum(1 for signs in itertools.product((0, 1), repeat=len(d))
               if sum(r for r, s in zip(ranks, signs) if s) >= observed)
    return log10_of(mpmath.mpf(hits) / mpmath.mpf(2) ** len(d))


def mann_whitney_conditional_log10(a, b):
    """P(rank sum of a >= observed) over the C(N, n_a) equally likely splits of the pooled
    values, ties kept: a dict over (values chosen, doubled rank sum), in exact integers."""
    pooled = list(a) + list(b)
    ranks = doubled_mid_ranks(pooled)
    observed = sum(ranks[:len(a)])
    counts = {(0, 0): 1}
    for r in ranks:
        grown = Counter(counts)
        for (j, s), c in counts.items():
            if j < len(a):
                grown[(j + 1, s + r)] += c
        counts = grown
    at_least = sum(c for (j, s), c in counts.items() if j == len(a) and s >= observed)
    return log10_of(mpmath.mpf(at_least) / math.comb(len(pooled), len(a)))


def mann_whitney_enumerated_log10(a, b):
    import itertools
    pooled = list(a) + list(b)
    ranks = doubled_mid_ranks(pooled)
    observed = sum(ranks[:len(a)])
    hits = sum(1 for chosen in itertools.combinations(ranks, len(a)) if sum(chosen) >= observed)
    return log10_of(mpmath.mpf(hits) / math.comb(len(pooled), len(a)))


# The sample sizes up to which mrcov uses the exact conditional distributions.
WILCOXON_EXACT_LIMIT = 300  # non-zero differences
MANN_WHITNEY_EXACT_LIMIT = 100  # pooled values


# --- Cases ---------------------------------------------------------------------------------

lines = []


def emit(test, label, args, log10_p):
    lines.append("\t".join([test, label] + [str(a) for a in args] + [fmt(log10_p)]))


def sign_case(test, label, positive, negative):
    log10_p = binomial_upper_log10(positive, positive + negative, 0.5)
    if positive + negative > 0:
        check_against_scipy(label, log10_p, stats.binom.sf(positive - 1, positive + negative, 0.5))
        if positive + negative < 100000:
            result = stats.binomtest(positive, positive + negative, 0.5, alternative="greater")
            check_against_scipy(label, log10_p, result.pvalue)
    emit(test, label, [positive, negative], log10_p)


def binomial_below_case(label, successes, trials, bound):
    # P(X <= k | p) = P(n - X >= n - k), n - X ~ Binomial(n, 1 - p), 1 - p exact at 40 digits.
    log10_p = 0.0
    if successes < trials:
        log10_p = binomial_upper_log10(trials - successes, trials, 1 - mpmath.mpf(bound))
        if trials <= 100000:
            result = stats.binomtest(successes, trials, bound, alternative="less")
            check_against_scipy(label, log10_p, result.pvalue)
    check_against_scipy(label, log10_p, stats.binom.cdf(successes, trials, bound))
    emit("binomial_below", label, [successes, trials, fmt(bound)], log10_p)


def fisher_case(label, a_yes, a_n, b_yes, b_n):
    log10_p = hypergeometric_upper_log10(a_yes, a_n + b_n, a_yes + b_yes, a_n)
    if a_n + b_n < 100000:
        _, p = stats.fisher_exact([[a_yes, a_n - a_yes], [b_yes, b_n - b_yes]],
                                  alternative="greater")
        check_against_scipy(label, log10_p, p)
    # scipy's hypergeom.sf for populations of 1e7 is itself off by ~2e-9 relative.
    check_against_scipy(label, log10_p,
                        stats.hypergeom.sf(a_yes - 1, a_n + b_n, a_yes + b_yes, a_n),
                        1e-9 if a_n + b_n < 1000000 else 1e-7)
    emit("fisher", label, [a_yes, a_n, b_yes, b_n], log10_p)


def welch_case(label, a, b):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    p = stats.ttest_ind(a, b, equal_var=False, alternative="greater").pvalue
    summary = [len(a), fmt(a.mean()), fmt(a.std(ddof=1)), len(b), fmt(b.mean()), fmt(b.std(ddof=1))]
    emit("welch", label, summary, safe_log10(p))


def welch_stats_case(label, na, mean_a, sd_a, nb, mean_b, sd_b):
    p = stats.ttest_ind_from_stats(mean_a, sd_a, na, mean_b, sd_b, nb, equal_var=False,
                                   alternative="greater").pvalue
    emit("welch", label, [na, fmt(mean_a), fmt(sd_a), nb, fmt(mean_b), fmt(sd_b)], safe_log10(p))


def paired_case(label, a, b):
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    p = stats.ttest_rel(a, b, alternative="greater").pvalue
    emit("paired_t", label, [len(d), fmt(d.mean()), fmt(d.std(ddof=1))], safe_log10(p))


def paired_stats_case(label, n, mean, sd):
    t = mean / (sd / math.sqrt(n))
    emit("paired_t", label, [n, fmt(mean), fmt(sd)], safe_log10(stats.t.sf(t, n - 1)))


def student_case(label, t, dof):
    emit("student_t", label, [fmt(t), fmt(dof)], safe_log10(stats.t.sf(t, dof)))


def wilcoxon_case(label, counts, expect_branch):
    d = expand(counts)
    nonzero = [int(x) for x in d if x != 0]
    magnitudes = Counter(abs(x) for x in nonzero)
    ties = any(c > 1 for c in magnitudes.values())
    zeros = len(d) - len(nonzero)
    # mrcov: exact conditional distribution (zeros dropped, ties kept) up to the limit; scipy
    # 1.10.1 goes exact only without zeros and ties (it applies the untied distribution even
    # with ties), so where there are ties or zeros the value is checked against an enumeration
    # of all sign assignments (small n) or scipy.stats.permutation_test instead.
    exact = len(nonzero) <= WILCOXON_EXACT_LIMIT
    assert expect_branch == ("exact" if exact else "approx"), label
    if exact:
        log10_p = wilcoxon_conditional_log10(nonzero)
        if not ties and zeros == 0:
            p = stats.wilcoxon(d, zero_method="wilcox", correction=False, alternative="greater",
                               method="exact").pvalue
            check_against_scipy(label, log10_p, p, 1e-12)
        if len(nonzero) <= 16:
            enumerated = wilcoxon_enumerated_log10(nonzero)
            assert abs(enumerated - log10_p) <= 1e-12 * max(1.0, abs(log10_p)), label
        if 2 <= len(nonzero) <= 16:  # permutation_test wants two values
            x = np.array(nonzero, dtype=float)
            result = stats.permutation_test(
                (x,), lambda v: np.sum(stats.rankdata(np.abs(x)) * (v > 0)),
                permutation_type="samples", alternative="greater", n_resamples=np.inf,
                vectorized=False)
            check_against_scipy(label, log10_p, result.pvalue, 1e-12)
    else:
        log10_p = wilcoxon_normal_log10(counts)
        if max(magnitudes.values()) < SCIPY_TIE_LIMIT:
            p = stats.wilcoxon(d, zero_method="wilcox", correction=False, alternative="greater",
                               method="approx").pvalue
            check_log10(label, log10_p, p)
    emit("wilcoxon", label, [expect_branch, histogram_text(counts)], log10_p)


def mann_whitney_case(label, a_counts, b_counts, expect_branch):
    a = expand(a_counts)
    b = expand(b_counts)
    ties = Counter()
    for v, c in a_counts + b_counts:
        ties[v] += c
    # mrcov: exact conditional distribution up to the limit (scipy 1.10.1's method="auto" is
    # exact only without ties and with both samples below 8); scipy's asymptotic value beyond.
    exact = len(a) + len(b) <= MANN_WHITNEY_EXACT_LIMIT
    assert expect_branch == ("exact" if exact else "approx"), label
    if exact:
        log10_p = mann_whitney_conditional_log10(a, b)
        if len(ties) == len(a) + len(b):  # no tie: scipy's exact distribution
            p = stats.mannwhitneyu(a, b, alternative="greater", method="exact").pvalue
            check_against_scipy(label, log10_p, p, 1e-12)
        if len(a) + len(b) <= 16:
            enumerated = mann_whitney_enumerated_log10(a, b)
            assert abs(enumerated - log10_p) <= 1e-12 * max(1.0, abs(log10_p)), label
        if len(a) + len(b) <= 16 and min(len(a), len(b)) >= 2:
            result = stats.permutation_test(
                (a.astype(float), b.astype(float)),
                lambda x, y: stats.mannwhitneyu(x, y, method="asymptotic").statistic,
                permutation_type="independent", alternative="greater", n_resamples=np.inf,
                vectorized=False)
            check_against_scipy(label, log10_p, result.pvalue, 1e-12)
    else:
        log10_p = mann_whitney_normal_log10(a_counts, b_counts)
        if max(ties.values()) < SCIPY_TIE_LIMIT:
            p = stats.mannwhitneyu(a, b, alternative="greater", method="asymptotic",
                                   use_continuity=True).pvalue
            check_log10(label, log10_p, p)
    emit("mann_whitney", label,
         [expect_branch, histogram_text(a_counts), histogram_text(b_counts)], log10_p)


def main():
    rng = np.random.default_rng(20261216)

    # Sign test and McNemar: n = 1, n = 2, both directions, huge counts, tails far below 1e-300.
    for positive, negative in [(1, 0), (0, 1), (1, 1), (2, 0), (0, 2), (7, 3), (3, 7), (15, 5),
                               (60, 40), (10000, 0), (9000, 1000), (30000, 29000),
                               (5003000, 4997000), (5000000, 5000000), (4990000, 5010000),
                               (9000000, 1000000)]:
        sign_case("sign", f"s{positive}_{negative}", positive, negative)
    for a_only, b_only in [(12, 3), (0, 5), (5, 0), (10000, 0), (40, 41), (1, 0)]:
        sign_case("mcnemar", f"m{a_only}_{b_only}", a_only, b_only)

    # Binomial below a bound.
    for successes, trials, bound in [(0, 1, 0.5), (0, 1, 0.01), (1, 2, 0.5), (9, 10, 0.5),
                                     (0, 10, 0.05), (3, 100, 0.05), (10, 100, 0.05),
                                     (0, 10000, 0.05), (0, 100000, 0.05), (100, 100000, 0.05),
                                     (4900, 100000, 0.05), (49000, 1000000, 0.05),
                                     (499000, 10000000, 0.05), (0, 60, 0.05), (2, 300, 0.01),
                                     (12, 20, 0.9)]:
        binomial_below_case(f"b{successes}_{trials}_{bound}", successes, trials, bound)

    # Fisher's exact test.
    for a_yes, a_n, b_yes, b_n in [(1, 1, 0, 1), (0, 1, 1, 1), (1, 2, 0, 2), (3, 5, 2, 5),
                                   (5, 10, 1, 10), (10, 10, 0, 10), (7, 20, 7, 20),
                                   (0, 10, 10, 10), (10, 10, 10, 10), (0, 10, 0, 10),
                                   (500, 1000, 400, 1000), (1000, 1000, 0, 1000),
                                   (3000, 3000, 0, 3000), (30, 1000, 10, 2000),
                                   (5005000, 10000000, 4995000, 10000000),
                                   (1200, 10000000, 1000, 10000000)]:
        fisher_case(f"f{a_yes}_{a_n}_{b_yes}_{b_n}", a_yes, a_n, b_yes, b_n)

    # Welch: from data (the summaries written are the data's), and from summaries.
    welch_case("n2_n2", [1.0, 2.0], [0.0, 0.5])
    welch_case("n2_n3", [3.0, 4.5], [1.0, 2.0, 2.5])
    welch_case("n10_n12", rng.normal(1.0, 1.0, 10), rng.normal(0.0, 2.0, 12))
    welch_case("reverse", rng.normal(0.0, 1.0, 30), rng.normal(0.5, 1.0, 40))
    welch_case("one_constant", [2.0, 2.0, 2.0], [1.0, 1.5, 0.2, 0.9])
    welch_case("ints", rng.integers(0, 5, 200), rng.integers(0, 4, 300))
    welch_stats_case("small_p", 100, 1.0, 1.0, 100, 0.0, 1.0)
    welch_stats_case("p_1e-15", 1000, 0.36, 1.0, 1000, 0.0, 1.0)
    # Up to ~1e5 degrees of freedom: RegularizedIncompleteBeta's lgamma differences lose
    # ~dof * 1e-15 relative (hypothesis_test.cc checks 2e7 separately, to 1e-7).
    welch_stats_case("large_n", 50000, 1.008, 1.0, 50000, 1.0, 1.0)
    welch_stats_case("large_unequal", 50000, 3.001, 0.5, 20000, 3.0, 0.01)
    welch_stats_case("bound", 1000, 1.0, 1.0, 1000, 0.0, 1.0)

    # Paired t.
    paired_case("n2", [1.0, 3.0], [0.0, 1.0])
    paired_case("n3", [1.0, 2.0, 4.0], [1.5, 1.0, 2.0])
    paired_case("n25", rng.normal(0.3, 1.0, 25), rng.normal(0.0, 1.0, 25))
    paired_case("negative", rng.normal(0.0, 1.0, 15), rng.normal(0.4, 1.0, 15))
    paired_stats_case("large_n", 100000, 0.005, 1.0)
    paired_stats_case("p_1e-12", 50, 1.4, 1.0)

    # Student t upper tail.
    for t, dof in [(0.0, 7.0), (2.0, 5.0), (-1.0, 3.0), (10.0, 2.5), (1.5, 1.0), (-30.0, 4.0),
                   (3.0, 1e6), (40.0, 3.0), (0.2, 120.5)]:
        student_case(f"t{t}_{dof}", t, dof)

    # Wilcoxon, exact branch: n <= 50, distinct |d|, no zero.
    wilcoxon_case("n1", [(3, 1)], "exact")
    wilcoxon_case("n1_negative", [(-3, 1)], "exact")
    wilcoxon_case("n2", [(-2, 1), (1, 1)], "exact")
    wilcoxon_case("n2_positive", [(1, 1), (2, 1)], "exact")
    wilcoxon_case("n10", histogram([5, -1, 3, 8, -2, 7, 9, 4, -6, 10]), "exact")
    wilcoxon_case("n20", histogram(rng.permutation(np.arange(1, 21)) *
                                   rng.choice([-1, 1, 1], 20)), "exact")
    wilcoxon_case("n50_all_positive", histogram(range(1, 51)), "exact")
    wilcoxon_case("n50_mixed", histogram(np.arange(1, 51) * np.where(np.arange(50) % 3, 1, -1)),
                  "exact")
    wilcoxon_case("n60", histogram(np.arange(1, 61) * np.where(np.arange(60) % 4, 1, -1)),
                  "exact")
    # Exact conditional on the ties (scipy: the normal approximation, or the untied exact
    # distribution applied to a tied sample): zeros, ties, both.
    wilcoxon_case("zeros_small", histogram([0, 0, 1, 2, -3, 4, 5, 6, -7, 8]), "exact")
    wilcoxon_case("ties_small", histogram([1, 1, -1, 2, 2, 3, -4, 4, 5, 6]), "exact")
    wilcoxon_case("ties_n2", [(-1, 1), (1, 1)], "exact")
    wilcoxon_case("ties_same_sign", [(2, 3)], "exact")
    wilcoxon_case("five_equal", [(16, 5)], "exact")  # 2^-5
    wilcoxon_case("ties_zeros_16", histogram([0, 0, 0, 1, 1, -1, 2, 2, 2, -2, 3, 3, 5, -5, 5, 7,
                                              8, 8, -9]), "exact")
    wilcoxon_case("ints_zeros", histogram(rng.integers(-4, 5, 200)), "exact")
    wilcoxon_case("collisions_300", [(-3, 9), (-2, 30), (-1, 100), (0, 9700), (1, 120), (2, 31),
                                     (3, 8), (4, 2)], "exact")
    # Approximate branch: more than 300 non-zero differences, huge counts.
    wilcoxon_case("collisions_301", [(-3, 9), (-2, 30), (-1, 100), (0, 9700), (1, 121), (2, 31),
                                     (3, 8), (4, 2)], "approx")
    wilcoxon_case("n301", histogram(np.arange(1, 302) * np.where(np.arange(301) % 3, 1, -1)),
                  "approx")
    wilcoxon_case("huge", [(-3, 1000000), (-1, 2000000), (0, 500000), (1, 2001000),
                           (3, 1000000), (5, 300)], "approx")
    wilcoxon_case("huge_balanced", [(-2, 2500000), (-1, 2500000), (1, 2500100),
                                    (2, 2500000)], "approx")
    wilcoxon_case("large_scipy_checked", [(-2, 1500000), (-1, 1000000), (0, 7), (1, 1001000),
                                          (2, 1500000)], "approx")

    # Mann-Whitney: exact conditional on the ties up to 100 pooled values (scipy's exact
    # distribution where there is no tie), asymptotic with continuity correction beyond.
    mann_whitney_case("n1_n1", [(2, 1)], [(1, 1)], "exact")
    mann_whitney_case("n1_n1_tie", [(1, 1)], [(1, 1)], "exact")
    mann_whitney_case("n2_n2", [(3, 1), (5, 1)], [(1, 1), (4, 1)], "exact")
    mann_whitney_case("all_tied", [(4, 5)], [(4, 7)], "exact")
    mann_whitney_case("distinct", histogram([5, 8, 11, 13, 20, 21]), histogram([1, 2, 6, 7, 9]),
                      "exact")
    mann_whitney_case("five_vs_five", [(16, 5)], [(0, 5)], "exact")  # 1 / 252
    mann_whitney_case("three_vs_three", [(16, 3)], [(0, 3)], "exact")  # 1 / 20
    mann_whitney_case("ties_16", histogram([0, 1, 1, 2, 2, 2, 3, 5]),
                      histogram([0, 0, 1, 1, 2, 3, 3, 4]), "exact")
    mann_whitney_case("ties", histogram(rng.integers(0, 4, 40)), histogram(rng.integers(0, 3, 35)),
                      "exact")
    mann_whitney_case("reverse", histogram(rng.integers(0, 3, 30)), histogram(rng.integers(1, 5, 30)),
                      "exact")
    mann_whitney_case("p_1e-12", histogram(range(8, 38)), histogram(range(0, 30)), "exact")
    mann_whitney_case("ties_100", histogram(rng.integers(0, 6, 50) + 1),
                      histogram(rng.integers(0, 6, 50)), "exact")
    mann_whitney_case("ties_101", histogram(rng.integers(0, 6, 51) + 1),
                      histogram(rng.integers(0, 6, 50)), "approx")
    mann_whitney_case("huge", [(0, 3000000), (1, 1500000), (2, 500000)],
                      [(0, 3010000), (1, 1495000), (2, 495000)], "approx")
    mann_whitney_case("huge_shift", [(0, 1000000), (1, 2000000), (3, 1000000)],
                      [(0, 2000000), (1, 2000000), (2, 1000)], "approx")
    mann_whitney_case("large_scipy_checked", [(0, 1500000), (1, 1000000), (2, 500000)],
                      [(0, 1500000), (1, 998000), (2, 500000)], "approx")
    mann_whitney_case("bound", histogram(range(100, 200)), histogram(range(0, 100)), "approx")

    print(f"# Generated by tests/stats/hypothesis_reference.py with scipy {scipy.__version__} and "
          f"mpmath {mpmath.__version__}; rerun: /usr/bin/python3 "
          "tests/stats/hypothesis_reference.py > tests/stats/hypothesis_reference.txt")
    print("# test\tlabel\targuments...\tlog10_p")
    print("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
