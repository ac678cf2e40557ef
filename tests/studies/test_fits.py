"""studies.fits: known fits on synthetic data, with stated tolerances."""
import math
import unittest

from studies import fits


class Stats(unittest.TestCase):
    def test_known_values(self):
        n, m, sd, lo, hi = fits.stats([1.0, 2.0, 3.0, 4.0])
        self.assertEqual((n, m, lo, hi), (4, 2.5, 1.0, 4.0))
        self.assertAlmostEqual(sd, math.sqrt(5.0 / 3.0), delta=1e-15)  # Σ(x − 2.5)² = 5 over n − 1 = 3
        self.assertEqual(fits.stats([7.0])[2], 0.0)

    def test_mean_std_skips_nan(self):
        m, s, n = fits.mean_std([1.0, float("nan"), 3.0])
        self.assertEqual((m, n), (2.0, 2))
        self.assertAlmostEqual(s, math.sqrt(2.0), delta=1e-15)
        self.assertEqual(fits.mean_std([float("nan")])[2], 0)


class Line(unittest.TestCase):
    def test_exact_line_and_textbook_standard_errors(self):
        x = [0.0, 1.0, 2.0, 3.0, 4.0]
        y = [2.0 - 0.5 * v for v in x]
        a, b, sa, sb, rss = fits.linfit(x, y)
        self.assertAlmostEqual(a, 2.0, delta=1e-14)
        self.assertAlmostEqual(b, -0.5, delta=1e-14)
        self.assertAlmostEqual(rss, 0.0, delta=1e-28)
        # residuals orthogonal to 1 and x: same line; rss = 4, s² = 4/3, Sxx = 10, Σx² = 30
        y = [v + r for v, r in zip(y, [1.0, -1.0, 0.0, -1.0, 1.0])]
        a, b, sa, sb, rss = fits.linfit(x, y)
        self.assertAlmostEqual(b, -0.5, delta=1e-14)
        self.assertAlmostEqual(rss, 4.0, delta=1e-13)
        self.assertAlmostEqual(sb, math.sqrt(4.0 / 3.0 / 10.0), delta=1e-14)
        self.assertAlmostEqual(sa, math.sqrt(4.0 / 3.0 * 30.0 / 50.0), delta=1e-14)

    def test_fit_slope(self):
        t = [0.1 * k for k in range(20)]
        self.assertAlmostEqual(fits.fit_slope(t, [3.0 + 0.27 * v for v in t]), 0.27, delta=1e-12)
        self.assertTrue(math.isnan(fits.fit_slope([1.0, 1.0], [0.0, 1.0])))


class Bilinear(unittest.TestCase):
    def test_recovers_break_and_slopes(self):
        # σ ∝ ε̇^0.3 up to 3e4, flat beyond: the fit must break between 1e4 and 1e5 and find ζ = 0.3
        rates = [1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8]
        pts = [(r, 1e-3 * min(r, 3e4) ** 0.3) for r in rates]
        k, a1, b1, se_b1, a2, b2 = fits.bilinear_loglog(pts)
        self.assertEqual(k, 4)  # rising branch: the first four points (through 1e4)
        self.assertAlmostEqual(b1, 0.3, delta=1e-12)
        self.assertAlmostEqual(se_b1, 0.0, delta=1e-12)
        self.assertAlmostEqual(b2, 0.0, delta=1e-12)
        self.assertAlmostEqual(a1, math.log10(1e-3), delta=1e-12)


if __name__ == "__main__":
    unittest.main()
