"""studies.throughput: the bond table, the parsers, the roofline and the table by CPU."""
import math
import unittest

from studies import throughput as t


class BondTable(unittest.TestCase):
    def test_force_is_minus_the_derivative_of_the_energy(self):
        lines = t.bond_table_lines()
        rows = [list(map(float, l.split()[1:])) for l in lines[5:]]
        self.assertEqual(len(rows), 3001)
        # r = 1 (the rest length) is a grid point, with zero energy and force
        r1 = [row for row in rows if abs(row[0] - 1.0) < 1e-12]
        self.assertEqual(len(r1), 1)
        self.assertEqual(r1[0][1:], [0.0, 0.0])
        for i in (100, 800, 1500, 2500):  # central differences, both branches
            (ra, ea, _), (rb, eb, _) = rows[i - 1][:3], rows[i + 1][:3]
            self.assertAlmostEqual(-(eb - ea) / (rb - ra), rows[i][2], delta=1e-3 * max(1.0, abs(rows[i][2])))
        # compression is stiffer than tension (Born-Mayer wall): |F(1 - d)| > |F(1 + d)|
        f = {round(r, 6): F for r, _, F in rows}
        self.assertGreater(f[0.9], -f[1.1])


class Parsers(unittest.TestCase):
    def test_fields(self):
        d = t.parse_fields("particle_steps_per_s=8.6e+07 per_cpu_s=5.77e+07 threads2=1.2e8 note=abc")
        self.assertEqual(d, {"particle_steps_per_s": 8.6e7, "per_cpu_s": 5.77e7, "threads2": 1.2e8})

    def test_lammps_loop_time(self):
        text = ("Loop time of 2.5 on 1 procs for 400 steps with 100000 atoms\n\n"
                "Performance: 13824.000 tau/day\n98.0% CPU use with 1 MPI tasks x no OpenMP threads\n")
        wall, cpu = t.parse_lammps(text)
        self.assertAlmostEqual(wall, 400 * 100000 / 2.5)
        self.assertAlmostEqual(cpu, wall / 0.98)
        self.assertIsNone(t.parse_lammps("ERROR: Unknown command\n"))


class Roofline(unittest.TestCase):
    def test_bytes_and_bandwidth(self):
        # the count of studies/throughput.py's table: 64 + 48 + 88 + 56 (no link compressed)
        self.assertEqual(t.BYTES_PER_PARTICLE_STEP, 256)
        self.assertEqual(t.BYTES_PER_PARTICLE_STEP + t.COMPRESSED_BLOCK_EXTRA_BYTES, 304)
        self.assertAlmostEqual(t.roofline(25.6e9), 1e8)
        self.assertEqual(t.best([None, 3.0, float("nan"), 2.0]), 3.0)
        self.assertIsNone(t.best([None]))

    def test_row_and_merge(self):
        caches = {"l1d_kib": 48, "l2_kib": 1024, "l3_mib": 32}
        a = t.cpu_row("CPU A", "avx512", caches, 25.6e9, "native", "avx512", 5e7, 2e7, "2026-12-24")
        self.assertEqual(a["ratio"], "2.50")
        self.assertEqual(a["roofline"], "1e+08")
        self.assertEqual(a["roofline_fraction"], "0.50")
        self.assertEqual(a["triad_gb_s"], "25.6")
        b = t.cpu_row("CPU B", "avx2", caches, None, "portable", "avx2", 3e7, None, "2026-12-20")
        self.assertEqual(b["ratio"], "")
        self.assertEqual(b["roofline_fraction"], "")
        a2 = dict(a, ours_per_cpu_s="6e+07")
        rows = t.merge_rows([a, b], [a2])
        self.assertEqual([r["cpu"] for r in rows], ["CPU A", "CPU B"])
        self.assertEqual(rows[0]["ours_per_cpu_s"], "6e+07")
        table = t.markdown_table(rows, ["cpu", "ratio"], ["CPU", "ratio"])
        self.assertEqual(table[0], "| CPU | ratio |")
        self.assertEqual(table[2], "| CPU A | 2.50 |")
        self.assertTrue(math.isfinite(float(rows[0]["roofline"])))


if __name__ == "__main__":
    unittest.main()
