"""The lattice throughput page (scripts/bench-lattice-throughput): LAMMPS's bond table of our
link law, parsing of the benchmarks' output, the bandwidth roofline, the table by CPU and
the page.  Functions only; tested by tests/studies/test_throughput.py."""
import math

# Bytes one particle-step of the stencil path streams from memory, counted from the arrays
# each pass reads and writes (8 B doubles; a written array costs its write and, where it is
# not read first, a write-allocate read):
#   pass 1 (links):   x, y 16; per direction r0, k 3 x 16 = 48 (a block of links none of
#                     which is compressed reads no more; a block with one also reads 1/r0 and
#                     the law's per-link factor, 3 x 16 = 48 more); the forces on the lower
#                     ends go to two rows per thread that stay in its cache, not to memory  ->  64
#   pass 2 (sum):     the side-list and contact starts 16; f 16 written + 16 allocated  ->  48
#   kick + drift:     x, y, vx, vy, fx, fy, 1/m read 56, x, y, vx, vy written 32      ->  88
#   closing kick:     vx, vy, fx, fy, 1/m read 40, vx, vy written 16                   ->  56
# = 256 B with no link compressed, the least a step streams (304 B with every block
# compressed).  Not counted: the contact candidates (their list and the partners'
# positions), the contact list's rebuild and the observers; so the roofline is an upper bound.
PASS_BYTES = {"links": 64, "sum": 48, "kick_drift": 88, "closing_kick": 56}
COMPRESSED_BLOCK_EXTRA_BYTES = 48
BYTES_PER_PARTICLE_STEP = sum(PASS_BYTES.values())


def bond_table_lines(k=50.0, B=5.0, r0=1.0, n=3001, lo=0.5, hi=2.0):
    """The book's link law as a LAMMPS bond table (Hookean tension k, Born–Mayer wall B in
    compression, eq. 2.16): E and F = −dE/dr on n points of [lo, hi]."""
    lines = ["# bond table: brittle lattice link law (Hookean tension k = %g; Born-Mayer compression B = %g, eq. 2.16)"
             % (k, B), "", "SPRING", f"N {n}", ""]
    for i in range(n):
        r = lo + (hi - lo) * i / (n - 1)
        if r >= r0:
            e, f = 0.5 * k * (r - r0) ** 2, -k * (r - r0)
        else:
            x = B * (1 - r / r0)
            f = k * r0 / B * math.expm1(x)
            e = k * r0 / B * (r0 / B * math.expm1(x) - (r0 - r))
        lines.append(f"{i + 1} {r:.10g} {e:.10g} {f:.10g}")
    return lines


def parse_fields(line):
    """`a=1 b=2.5 …` as a dict of floats (fields that are not numbers are skipped)."""
    out = {}
    for tok in line.split():
        if "=" not in tok:
            continue
        key, value = tok.split("=", 1)
        try:
            out[key] = float(value)
        except ValueError:
            pass
    return out


def parse_lammps(text):
    """Atom-steps per second of a LAMMPS run from its screen output: (wall rate, rate per
    CPU-second), from the `Loop time of S on P procs for N steps with A atoms` line and the
    `% CPU use` line.  None when the run printed no loop time."""
    secs = steps = atoms = None
    cpu = 100.0
    for line in text.splitlines():
        w = line.split()
        if line.startswith("Loop time of") and len(w) >= 12:
            secs, steps, atoms = float(w[3]), float(w[8]), float(w[11])
        if "CPU use" in line and w and w[0].endswith("%"):
            cpu = float(w[0].rstrip("%"))
    if secs is None or secs <= 0:
        return None
    rate = steps * atoms / secs
    return rate, rate / (cpu / 100.0)


def roofline(bandwidth_bytes_per_s, bytes_per_particle_step=BYTES_PER_PARTICLE_STEP):
    """Particle-steps per second that the memory bandwidth allows at that traffic."""
    return bandwidth_bytes_per_s / bytes_per_particle_step


def best(values):
    """The largest of the values that are numbers (None when there are none)."""
    v = [x for x in values if x is not None and not math.isnan(x)]
    return max(v) if v else None


CPU_COLUMNS = ["cpu", "isa", "l1d_kib", "l2_kib", "l3_mib", "triad_gb_s", "build", "path",
               "ours_per_cpu_s", "lammps_per_cpu_s", "ratio", "roofline", "roofline_fraction", "date"]


def cpu_row(cpu, isa, caches, triad, build, path, ours, lammps, date):
    """One row of the table by CPU (values as text)."""
    roof = roofline(triad) if triad else None
    fmt = lambda x, spec: "" if x is None else format(x, spec)
    return {"cpu": cpu, "isa": isa, "l1d_kib": fmt(caches.get("l1d_kib"), ".0f"),
            "l2_kib": fmt(caches.get("l2_kib"), ".0f"), "l3_mib": fmt(caches.get("l3_mib"), ".0f"),
            "triad_gb_s": fmt(triad / 1e9 if triad else None, ".1f"), "build": build, "path": path,
            "ours_per_cpu_s": fmt(ours, ".3g"), "lammps_per_cpu_s": fmt(lammps, ".3g"),
            "ratio": fmt(ours / lammps if ours and lammps else None, ".2f"),
            "roofline": fmt(roof, ".3g"), "roofline_fraction": fmt(ours / roof if ours and roof else None, ".2f"),
            "date": date}


def merge_rows(old, new):
    """The table by CPU with `new` rows replacing the old rows of the same CPU, ISA, build and
    path (other machines' rows stay), sorted by CPU, build and path."""
    key = lambda r: (r["cpu"], r["isa"], r["build"], r["path"])
    fresh = {key(r) for r in new}
    rows = [r for r in old if key(r) not in fresh] + list(new)
    return sorted(rows, key=key)


def markdown_table(rows, columns, headers):
    """A markdown table of the rows' columns."""
    out = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    out += ["| " + " | ".join(str(r.get(c, "")) for c in columns) + " |" for r in rows]
    return out
