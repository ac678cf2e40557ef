"""Statistics and fits of the study pages (standard library only): sample statistics, the
straight line with standard errors, the slope of fronts against time, and the bilinear
log-log fit of strength against rate (Fig. 3.26)."""
import math


def stats(vals):
    """(n, mean, sample sd (n − 1; 0 for one value), min, max) of a non-empty sequence."""
    n = len(vals)
    m = sum(vals) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in vals) / (n - 1)) if n > 1 else 0.0
    return n, m, sd, min(vals), max(vals)


def mean_std(v):
    """(mean, sample sd, count) over the values that are not NaN; (nan, nan, 0) when none is."""
    v = [x for x in v if not math.isnan(x)]
    if not v:
        return float("nan"), float("nan"), 0
    m = sum(v) / len(v)
    s = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
    return m, s, len(v)


def linfit(x, y):
    """Least-squares line y = a + b x about the means: (a, b, se(a), se(b), rss); standard
    errors from rss/(n − 2), 0 for two points.  Raises ZeroDivisionError when all x are equal."""
    n = len(x)
    mx, my = sum(x) / n, sum(y) / n
    sxx = sum((a - mx) ** 2 for a in x)
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    b = sxy / sxx
    a = my - b * mx
    rss = sum((yy - a - b * xx) ** 2 for xx, yy in zip(x, y))
    se_b = math.sqrt(rss / (n - 2) / sxx) if n > 2 else 0.0
    se_a = math.sqrt(rss / (n - 2) * sum(v * v for v in x) / (n * sxx)) if n > 2 else 0.0
    return a, b, se_a, se_b, rss


def fit_slope(ts, ys):
    """Least-squares slope of ys against ts (about the means); NaN when all ts are equal."""
    n = len(ts)
    mt = sum(ts) / n
    my = sum(ys) / n
    sxx = sum((t - mt) ** 2 for t in ts)
    sxy = sum((t - mt) * (y - my) for t, y in zip(ts, ys))
    return sxy / sxx if sxx > 0 else float("nan")


def bilinear_loglog(pts):
    """Two straight lines in log10-log10 through points (x, y) sorted by x: the first over
    points [0, k), the second (the plateau) over [k, n), k from 3 to n − 2 minimising the sum
    of both residuals.  Returns (k, a1, b1, se(b1), a2, b2): log10 y = a + b log10 x."""
    lx = [math.log10(a) for a, _ in pts]
    ly = [math.log10(b) for _, b in pts]
    best = None
    for k in range(3, len(pts) - 1):
        a1, b1, sa1, sb1, r1 = linfit(lx[:k], ly[:k])
        r2 = 0.0
        if len(pts) - k >= 2:
            a2, b2, _, _, r2 = linfit(lx[k:], ly[k:])
        else:
            a2, b2 = ly[k], 0.0
        if best is None or r1 + r2 < best[0]:
            best = (r1 + r2, k, a1, b1, sb1, a2, b2)
    return best[1:]
