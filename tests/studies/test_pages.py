"""Page generation and run-cache helpers of the studies on small synthetic fixtures."""
import contextlib
import csv
import io
import json
import math
import os
import tempfile
import unittest

from studies import lattice_tension_cache, lattice_work_precision


def write_csv(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")


def captured(fn, argv):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        fn(argv)
    return out.getvalue()


class TensionCache(unittest.TestCase):
    def test_missing_pieces_are_contiguous_runs(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "strength.csv")
            write_csv(p, ["realization", "sigma_m_over_E0"], [[0, 1], [1, 1], [4, 1], [6, 1]])
            self.assertEqual(captured(lattice_tension_cache.missing_pieces, ["missing_pieces", p, "9"]).split(),
                             ["2:2", "5:1", "7:2"])
            self.assertEqual(captured(lattice_tension_cache.missing_pieces, ["missing_pieces", os.path.join(d, "none"), "2"]).split(), ["0:2"])

    def test_copy_strength_keeps_the_first_n(self):
        with tempfile.TemporaryDirectory() as d:
            src, dest = os.path.join(d, "s.csv"), os.path.join(d, "out.csv")
            write_csv(src, ["realization", "x"], [[k, 10 * k] for k in range(5)])
            lattice_tension_cache.copy_strength(["copy_strength", src, "3", dest])
            self.assertEqual(open(dest).read(), "realization,x\n0,0\n1,10\n2,20\n")


class WorkPrecision(unittest.TestCase):
    def test_energy_order_and_traction_error(self):
        # energy errors ∝ δt² and tractions off the reference by δt: observed order 2.00, rows for each δt,
        # and a run that stopped (exit 3) reported as such
        dts = ["0.001", "0.002", "0.004", "0.1"]
        with tempfile.TemporaryDirectory() as work, tempfile.TemporaryDirectory() as out:
            ref = [math.sin(0.1 * k) + 2.0 for k in range(50)]
            for dt in dts:
                d = os.path.join(work, f"dt_{dt}")
                os.makedirs(d)
                rc = 3 if dt == "0.1" else 0
                open(os.path.join(work, f"dt_{dt}.rc"), "w").write(f"{rc}\n")
                open(os.path.join(work, f"dt_{dt}.log"), "w").write("start\nNumericalError: lattice.velocity_verlet unstable\n")
                if rc:
                    continue
                h = float(dt)
                write_csv(os.path.join(d, "traction.csv"), ["time", "sigma_r_over_K0"],
                          [[k, v + (h - 0.001)] for k, v in enumerate(ref)])
                eerr = 3.0 * h * h
                json.dump({"runs": [{"energy": {"kinetic": 1.0, "potential": 0.0, "broken": 0.0, "damped": 0.0,
                                                "work_in": 1.0 / (1.0 + eerr)},
                                     "steps": int(1 / h), "particles": 100, "wall_time_s": 0.5}]},
                          open(os.path.join(d, "run.json"), "w"))
            lattice_work_precision.write_page(["write_page", work, out] + dts)
            page = open(os.path.join(out, "lattice_work_precision.md")).read()
            self.assertIn("Observed order of the energy error between δt = 0.001 and 0.004: 2.00", page)
            self.assertIn("| 0.1 | 3 | stopped: `NumericalError: lattice.velocity_verlet unstable` |", page)
            with open(os.path.join(out, "lattice_work_precision.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([r["dt"] for r in rows], dts)
            self.assertAlmostEqual(float(rows[0]["energy_error"]), 3e-6, delta=1e-12)
            self.assertEqual(float(rows[0]["traction_rel_rms_vs_dt_0.00025"]), 0.0)  # the reference itself
            # traction off by 0.003 everywhere: relative RMS 0.003 / rms(ref)
            rms_ref = math.sqrt(sum(v * v for v in ref) / len(ref))
            self.assertAlmostEqual(float(rows[2]["traction_rel_rms_vs_dt_0.00025"]), 0.003 / rms_ref, delta=1e-12)
            self.assertEqual(lattice_work_precision.OUTPUT_INTERVAL, 0.016)
            self.assertEqual(captured(lattice_work_precision.output_every, ["output_every", "0.001"]).strip(), "16")


if __name__ == "__main__":
    unittest.main()
