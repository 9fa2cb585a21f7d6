"""Exact binomial (Clopper-Pearson) intervals and the coverage verdicts of
scripts/gap_coverage.sh (docs/gap.md, "What make test checks").

The bounds of k successes in n at level 1 - alpha solve
  P(X >= k; n, lo) = alpha / 2  and  P(X <= k; n, hi) = alpha / 2
(C. J. Clopper, E. S. Pearson, 1934, "The use of confidence or fiducial
limits illustrated in the case of the binomial", Biometrika 26, 404-413).
Python's standard library has no beta quantile, so each bound is found by
bisection on the binomial distribution function, summed exactly term by
term (in logarithms, so that no term overflows for large n).

Run as `python3 scripts/clopper_pearson.py --check` to test the functions
against known values (exit 1 on a mismatch).
"""
import math
import sys

BAND = (0.90, 0.98)   # the self-tests' target coverage


def binom_cdf(k, n, p):
    """P(X <= k) for X ~ Binomial(n, p), an exact sum of the terms."""
    if k < 0:
        return 0.0
    if k >= n:
        return 1.0
    if p <= 0.0:
        return 1.0
    if p >= 1.0:
        return 0.0
    lp, lq = math.log(p), math.log1p(-p)
    lc = math.lgamma(n + 1)
    return min(1.0, sum(math.exp(lc - math.lgamma(i + 1) - math.lgamma(n - i + 1) +
                                 i * lp + (n - i) * lq) for i in range(k + 1)))


def _bisect(f, target):
    """The p in [0, 1] where the decreasing function f(p) crosses target."""
    a, b = 0.0, 1.0
    for _ in range(60):   # 2^-60: far below the printed digits
        m = 0.5 * (a + b)
        if f(m) > target:
            a = m
        else:
            b = m
    return 0.5 * (a + b)


def interval(k, n, alpha=0.05):
    """The Clopper-Pearson 1 - alpha interval of k successes in n."""
    if not 0 <= k <= n or n < 1:
        raise ValueError(f"{k} of {n}: need 0 <= k <= n, n >= 1")
    # P(X >= k; p) = 1 - cdf(k - 1) grows with p; cdf(k; p) falls with p
    lo = 0.0 if k == 0 else _bisect(lambda p: binom_cdf(k - 1, n, p), 1 - alpha / 2)
    hi = 1.0 if k == n else _bisect(lambda p: binom_cdf(k, n, p), alpha / 2)
    return lo, hi


def _misses_band(k, n, band):
    lo, hi = interval(k, n)
    return hi < band[0] or lo > band[1]


def needed(k, n, band=BAND):
    """For a point k/n outside the band: about how many scored twins at the
    same rate would make the interval miss the band (None: never, or the
    point inside).  Doubling, then bisection on the count (the rate rounded
    to whole twins, so the answer is good to a twin or two)."""
    p = k / n
    if band[0] <= p <= band[1]:
        return None
    def misses(m):
        return _misses_band(round(p * m), m, band)
    if misses(n):
        return n
    a, b = n, 2 * n
    while not misses(b):
        a, b = b, 2 * b
        if b > 1 << 20:
            return None
    while b - a > 1:
        m = (a + b) // 2
        a, b = (a, m) if misses(m) else (m, b)
    return b


def verdict(k, n, band=BAND):
    """'inside' (the point in the band), 'cannot place' (the point outside,
    the interval reaching the band) or 'outside' (the interval missing it)."""
    if band[0] <= k / n <= band[1]:
        return "inside"
    return "outside" if _misses_band(k, n, band) else "cannot place"


def _check():
    # bounds in per cent to one decimal (the docs' figures; R's binom.test
    # gives the same: 17/21 [0.5809, 0.9455], 37/37 [0.9051, 1])
    known = [((17, 21), (58.1, 94.6)), ((0, 60), (0.0, 6.0)), ((37, 37), (90.5, 100.0)),
             ((39, 42), (80.5, 98.5)), ((2, 120), (0.2, 5.9)), ((59, 65), (81.0, 96.5)),
             ((0, 120), (0.0, 3.0)), ((34, 36), (81.3, 99.3)), ((1, 2), (1.3, 98.7))]
    verdicts = [((17, 21), "cannot place"), ((59, 65), "inside"), ((37, 37), "cannot place"),
                ((40, 60), "outside"), ((60, 60), "cannot place"), ((200, 200), "outside"),
                ((54, 60), "inside")]
    bad = 0
    for (k, n), want in known:
        got = tuple(round(100 * b, 1) for b in interval(k, n))
        if got != want:
            print(f"clopper_pearson: {k} of {n}: [{got[0]}, {got[1]}], expected {list(want)}")
            bad += 1
    for (k, n), want in verdicts:
        if verdict(k, n) != want:
            print(f"clopper_pearson: {k} of {n}: '{verdict(k, n)}', expected '{want}'")
            bad += 1
    # all covered: the lower bound (alpha/2)^(1/n) passes 98 % from n = 183
    if needed(37, 37) != 183:
        print(f"clopper_pearson: 37 of 37 decided from {needed(37, 37)} twins, expected 183")
        bad += 1
    # closed forms: P(X <= 0) = (1 - p)^n; the bounds of n of n and 0 of n,
    # (alpha/2)^(1/n) and 1 - (alpha/2)^(1/n)
    if abs(binom_cdf(0, 50, 0.1) - 0.9 ** 50) > 1e-15:
        print("clopper_pearson: binom_cdf(0, 50, 0.1) is not 0.9^50")
        bad += 1
    for n in (1, 7, 60, 400):
        if (abs(interval(n, n)[0] - 0.025 ** (1 / n)) > 1e-12 or
                abs(interval(0, n)[1] - (1 - 0.025 ** (1 / n))) > 1e-12):
            print(f"clopper_pearson: the bounds of {n} of {n} or 0 of {n} are not (1 -) "
                  "0.025^(1/n)")
            bad += 1
    total = len(known) + len(verdicts) + 6
    print(f"clopper_pearson: {total - bad} of {total} checks passed")
    return bad


if __name__ == "__main__":
    if sys.argv[1:] == ["--check"]:
        sys.exit(1 if _check() else 0)
    print(__doc__)
    sys.exit(2)
