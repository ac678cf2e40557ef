"""The run cache of scripts/results-lattice-tension: one folder per run's parameters, extended realization by realization.

Functions only; run as `python3 -m studies.lattice_tension_cache FUNCTION ARGS...` (see main).
"""
import csv
import json
import os
import shutil
import sys


def missing_pieces(argv):
    """Prints the contiguous pieces first:count of realizations 0..n-1 missing from strength.csv. argv: [prog, strength_csv, n]."""
    have = set()
    if os.path.exists(argv[1]):
        have = {int(r["realization"]) for r in csv.DictReader(open(argv[1]))}
    miss = [k for k in range(int(argv[2])) if k not in have]
    out = []
    for k in miss:  # contiguous pieces first:count
        if out and out[-1][0] + out[-1][1] == k:
            out[-1][1] += 1
        else:
            out.append([k, 1])
    print(" ".join(f"{a}:{c}" for a, c in out))


def merge_piece(argv):
    """Merges one piece's run folder into the cache folder. argv: [prog, cdir, tmp, first, n, threads, wall_s, keep_curves, git_rev]."""
    cdir, tmp, a, n, thr, wall, keep, rev = argv[1:9]
    a, n, keep = int(a), int(n), int(keep)
    path = os.path.join(cdir, "strength.csv")
    old = list(csv.DictReader(open(path))) if os.path.exists(path) else []
    new = list(csv.DictReader(open(os.path.join(tmp, "strength.csv"))))
    by = {int(r["realization"]): r for r in old}
    by.update({int(r["realization"]): r for r in new})
    cols = list(new[0].keys())
    with open(path + ".tmp", "w") as f:  # atomic: temp + rename
        f.write(",".join(cols) + "\n")
        for k in sorted(by):
            f.write(",".join(by[k][c] for c in cols) + "\n")
    os.replace(path + ".tmp", path)
    for k in range(a, a + n):
        if k >= keep:
            continue
        src = os.path.join(tmp, "curve.csv") if n == 1 else os.path.join(tmp, f"realization_{k:03d}", "curve.csv")
        shutil.copyfile(src, os.path.join(cdir, f"curve_r{k:03d}.csv.tmp"))
        os.replace(os.path.join(cdir, f"curve_r{k:03d}.csv.tmp"), os.path.join(cdir, f"curve_r{k:03d}.csv"))
    if a == 0 and os.path.exists(os.path.join(tmp, "damage.dat")):
        seg = []
        for line in open(os.path.join(tmp, "damage.dat")):
            if not line.strip():
                break
            seg.append(line)
        open(os.path.join(cdir, "damage_r000.dat.tmp"), "w").write("".join(seg))
        os.replace(os.path.join(cdir, "damage_r000.dat.tmp"), os.path.join(cdir, "damage_r000.dat"))
    particles = json.load(open(os.path.join(tmp, "run.json")))["runs"][0]["particles"]
    pp = os.path.join(cdir, "pieces.csv")
    if not os.path.exists(pp):
        open(pp, "w").write("first,n,threads,wall_s,particles,git\n")
    open(pp, "a").write(f"{a},{n},{thr},{float(wall):.2f},{particles},{rev}\n")


def cost_row(argv):
    """Prints the cost.csv row of a cached ensemble. argv: [prog, cdir, study, rate, n]."""
    cdir, study, rate, n = argv[1], argv[2], argv[3], int(argv[4])
    s = [r for r in csv.DictReader(open(os.path.join(cdir, "strength.csv"))) if int(r["realization"]) < n]
    p = list(csv.DictReader(open(os.path.join(cdir, "pieces.csv"))))
    thr = "/".join(sorted({x["threads"] for x in p}))
    steps = sum(float(r["steps"]) for r in s) / len(s)
    core = sum(float(r["wall_time_s"]) for r in s)
    print(f"{study},{rate},{s[0]['method']},{len(s)},{p[0]['particles']},{steps:.0f},{s[0]['dt']},"
          f"{sum(float(x['wall_s']) for x in p):.2f},{thr},{core:.1f},{len(p)}")


def copy_strength(argv):
    """Copies strength rows 0..n-1 of a cache folder. argv: [prog, strength_csv, n, dest]."""
    src, n, dest = argv[1], int(argv[2]), argv[3]
    lines = open(src).read().splitlines()
    keep = [lines[0]] + [l for l in lines[1:] if int(l.split(",")[0]) < n]
    open(dest + ".tmp", "w").write("\n".join(keep) + "\n")
    import os; os.replace(dest + ".tmp", dest)


def thermal_rows(argv):
    """Prints the thermal.csv rows of one thermal level. argv: [prog, cdir, kT, n, keep_curves]."""
    cdir, kt, n, keep = argv[1], argv[2], int(argv[3]), int(argv[4])
    parts = int(list(csv.DictReader(open(os.path.join(cdir, "pieces.csv"))))[0]["particles"])
    for x in csv.DictReader(open(os.path.join(cdir, "strength.csv"))):
        k = int(x["realization"])
        if k >= n:
            continue
        kp = kb = float("nan")
        if k < keep:  # energies from the kept curve: kinetic at the peak and at the first broken link
            c = list(csv.DictReader(open(os.path.join(cdir, f"curve_r{k:03d}.csv"))))
            pk = max(c, key=lambda r: float(r["sigma_y_over_E0"]))
            kp = float(pk["kinetic"]) / parts
            fb = next((r for r in c if float(r["damage_n_over_N"]) > 0), None)
            kb = float(fb["kinetic"]) / parts if fb else float("nan")
        print(f"{kt},{k},{x['sigma_m_over_E0']},{x['eps_at_peak']},{x['damage_at_peak']},{kp:.6g},{kb:.6g}")


COMMANDS = {"missing_pieces": missing_pieces, "merge_piece": merge_piece, "cost_row": cost_row, "copy_strength": copy_strength, "thermal_rows": thermal_rows}


def main(argv):
    """Runs COMMANDS[argv[1]] with argv[1:] (its argv[0] is the command name)."""
    if len(argv) < 2 or argv[1] not in COMMANDS:
        sys.exit(f"usage: python3 -m studies.lattice_tension_cache {{{'|'.join(COMMANDS)}}} ARGS...")
    return COMMANDS[argv[1]](argv[1:])


if __name__ == "__main__":
    main(sys.argv)
