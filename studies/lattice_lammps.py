"""Lattice against LAMMPS study (scripts/results-lattice-lammps): docs/results/lattice_lammps.md.

Functions only; run as `python3 -m studies.lattice_lammps FUNCTION ARGS...` (see main).
"""
import csv
import json
import math
import os
import re
import subprocess
import sys


def write_page(argv):
    """Writes docs/results/lattice_lammps.md. argv: see scripts/results-lattice-lammps."""
    out, nl, nm, nb, np2 = argv[1], int(argv[2]), int(argv[3]), int(argv[4]), argv[5] == "1"
    def rcsv(p): return list(csv.DictReader(open(p)))
    def rlmp(p): return [[float(x) for x in l.split()] for l in open(p) if l.strip() and not l.startswith("#")]
    f = lambda x, n=4: f"{x:.{n}g}"

    def analyse(name, nx, ny, n, two):
        o = os.path.join(out, name)
        exf = os.path.join(o, "export_r0.json")
        ex = json.load(open(exf))
        # the sidecar's resolved scene names the scene file by its absolute path: keep it relative
        ex["scene"] = re.sub(r"from \S+", f"from docs/results/lattice_lammps/{name}/cavity_{name}.toml", ex["scene"], count=1)
        json.dump(ex, open(exf, "w"), indent=2)
        mean = rcsv(os.path.join(o, "brittle_mean.csv"))
        cont = rcsv(os.path.join(o, "brittle_nocontacts_mean.csv"))
        dt, every = ex["dt"], ex["output_every"]
        t = [float(m["time"]) for m in mean]
        sd = [float(m["sigma_r_over_K0_std"]) for m in mean]
        mu = [float(m["sigma_r_over_K0_mean"]) for m in mean]
        B = [rcsv(os.path.join(o, f"brittle_r{r}.csv")) for r in range(n)]
        L = [rlmp(os.path.join(o, f"lammps_r{r}_np1.txt")) for r in range(n)]
        L2 = rlmp(os.path.join(o, "lammps_r0_np2.txt")) if two else None
        # LAMMPS writes only full averaging windows; the ensemble's grid ends with its shortest run
        rows = min([len(x) for x in L] + [len(mean)])
        S = math.sqrt(sum(2 * s * s for s in sd[:rows]) / rows)  # rms difference of two independent realizations
        res = []
        for r in range(n):
            assert all(abs(L[r][k][0] * dt - float(B[r][k]["time"])) < 1e-9 for k in range(rows))
            d = [L[r][k][1] - float(B[r][k]["sigma_r_over_K0"]) for k in range(rows)]
            E = math.sqrt(sum(x * x for x in d) / rows)
            within = sum(abs(d[k]) <= 2 * math.sqrt(2) * sd[k] for k in range(rows))
            part = next((k for k in range(rows) if abs(d[k]) > 1e-3), rows)  # first row parted by > 1e-3 K0
            res.append({"realization": r, "rms_diff": E, "ratio": E / S, "rows_within_2sqrt2_std": within,
                        "max_abs_diff": max(abs(x) for x in d),
                        "agree_1e-3_until_time": t[part - 1] if part > 0 else 0.0,
                        "curve_mean_lammps": sum(L[r][k][1] for k in range(rows)) / rows,
                        "curve_mean_brittle": sum(float(B[r][k]["sigma_r_over_K0"]) for k in range(rows)) / rows})
        comp = [["time", "delta_a_over_lc", "brittle_mean", "brittle_std"] + [f"brittle_r{r}" for r in range(n)] +
                [f"lammps_r{r}_np1" for r in range(n)] + (["lammps_r0_np2"] if two else [])]
        for k in range(rows):
            comp.append([t[k], float(mean[k]["delta_a_over_lc"]), mu[k], sd[k]] + [float(B[r][k]["sigma_r_over_K0"]) for r in range(n)] +
                        [L[r][k][1] for r in range(n)] + ([L2[k][1]] if two else []))
        with open(os.path.join(o, "comparison.csv"), "w") as fh:
            csv.writer(fh, lineterminator="\n").writerows(comp)
        np12 = None
        if two:
            d12 = [L2[k][1] - L[0][k][1] for k in range(rows)]
            np12 = {"rms_diff": math.sqrt(sum(x * x for x in d12) / rows), "max_abs_diff": max(abs(x) for x in d12)}
            np12["ratio"] = np12["rms_diff"] / S
        # what the never-linked contacts (the deck's pair table; --no-pair-contacts leaves them out) do
        # to brittle's own traction: ensemble means with them on minus off
        dc = [mu[k] - float(cont[k]["sigma_r_over_K0_mean"]) for k in range(rows)]
        sem = [math.sqrt((sd[k] ** 2 + float(cont[k]["sigma_r_over_K0_std"]) ** 2) / nb) for k in range(rows)]
        contacts = {"rms_diff_of_means": math.sqrt(sum(x * x for x in dc) / rows), "max_abs_diff_of_means": max(abs(x) for x in dc),
                    "rows_beyond_2_sem": sum(abs(dc[k]) > 2 * sem[k] for k in range(rows))}
        tim = {}
        for l in open(os.path.join(o, "timings.txt")):
            w = l.split(); tim["_".join(w[:-1])] = float(w[-1])
        ok = all(x["ratio"] < 1.0 for x in res) and (np12 is None or np12["ratio"] < 1.0)
        summary = {"case": name, "scene": f"docs/results/lattice_lammps/{name}/cavity_{name}.toml", "brittle_realizations": nb,
                   "lammps_realizations": n, "rows_compared": rows, "S_rms_independent_difference": S, "realizations": res,
                   "np1_vs_np2": np12, "contacts_on_minus_off": contacts, "criterion": "rms_t(LAMMPS - brittle, same realization) < S",
                   "pass": ok, "wall_s": tim, "export": {k: ex[k] for k in ("atoms", "links", "contact_only", "bonds", "bond_types", "steps")}}
        json.dump(summary, open(os.path.join(o, "summary.json"), "w"), indent=2)
        cols = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"]
        gp = ["set terminal pngcairo size 1000,650 noenhanced\nset datafile separator ','\nset key top right\nset grid\n"
              "set xlabel 'delta a / l_c'\nset ylabel 'sigma_r^c / K0'\nset output 'traction.png'\n"
              f"set title 'Rim traction: brittle vs LAMMPS (lmp, exported deck), {nx} x {ny}, adot = 0.135 C_L'\n"
              "plot 'comparison.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder title 'brittle ensemble mean +- std', "
              "'' every ::1 using 2:3 with lines lw 1 lc 'gray' title 'brittle ensemble mean'"]
        for r in range(n):
            c = cols[r % len(cols)]
            gp.append(f", '' every ::1 using 2:{5 + r} with lines lw 2 lc '{c}' title 'brittle r{r}', "
                      f"'' every ::1 using 2:{5 + n + r} with points pt 6 ps 1.3 lc '{c}' title 'LAMMPS r{r} (1 rank)'")
        if two: gp.append(f", '' every ::1 using 2:{5 + 2 * n} with points pt 2 ps 1.3 lc 'black' title 'LAMMPS r0 (2 ranks)'")
        gp.append("\n")
        open(os.path.join(o, "plots.gp"), "w").write("".join(gp))
        subprocess.run(["gnuplot", "plots.gp"], cwd=o, check=True)
        md = [f"## Case {name}: {nx} × {ny} particles ({'PASS' if ok else 'FAIL'})\n\n",
              f"`lattice_lammps/{name}/cavity_{name}.toml`: {ex['atoms']} particles after the nucleation, {ex['steps']} steps "
              f"(realization 0), traction averaged over {every} steps, {rows} rows compared. Deck: {ex['bonds']} bonds "
              f"({ex['links']} links × 2 + {ex['contact_only']} contact_only) in {ex['bond_types']} bond types (exact classes: "
              f"prestrain 0, stiffness error 0), never-linked contacts as the pair table: {'yes' if ex['never_linked_contacts_exported'] else 'no'}. Brittle's scatter over {nb} realizations: **S = {f(S, 3)} K0**.\n\n",
              f"![traction {name}](lattice_lammps/{name}/traction.png)\n\n",
              "| realization | rms_t(LAMMPS − brittle) [K0] | E/S | max abs diff [K0] | rows within 2√2 s | agree to 1e-3 K0 until t = | mean σ LAMMPS | mean σ brittle |\n|---|---|---|---|---|---|---|---|\n"]
        for x in res:
            md.append(f"| {x['realization']} | {f(x['rms_diff'], 3)} | {f(x['ratio'], 3)} | {f(x['max_abs_diff'], 3)} | "
                      f"{x['rows_within_2sqrt2_std']}/{rows} | {f(x['agree_1e-3_until_time'], 3)} | {f(x['curve_mean_lammps'])} | {f(x['curve_mean_brittle'])} |\n")
        if np12:
            md.append(f"\n2 MPI ranks vs 1 rank (realization 0): rms difference {f(np12['rms_diff'], 3)} K0, max "
                      f"{f(np12['max_abs_diff'], 3)} K0 (E/S = {f(np12['ratio'], 3)}; the file holds 12 digits).\n")
        md.append(f"\nWall time: brittle {nb} realizations on 2 threads {f(tim['brittle_ensemble'], 3)} s; LAMMPS per realization on 1 rank " +
                  ", ".join(f"{f(v, 3)} s" for k, v in tim.items() if k.endswith("np1")) +
                  (f"; realization 0 on 2 ranks {f(tim['r0_np2'], 3)} s" if "r0_np2" in tim else "") + ".\n\n")
        md.append(f"Never-linked contacts (in the deck as the pair table; `--no-pair-contacts` leaves them out): brittle's ensemble with "
                  f"them on minus off, rms difference of the means "
                  f"{f(contacts['rms_diff_of_means'], 3)} K0, max {f(contacts['max_abs_diff_of_means'], 3)} K0, "
                  f"{contacts['rows_beyond_2_sem']}/{rows} rows beyond two standard errors.\n\n")
        return summary, "".join(md)

    cases = [("small", 15, 17, nl, np2), ("medium", 21, 25, nm, False)]
    done = [analyse(*c) for c in cases]
    ok = all(s["pass"] for s, _ in done)
    json.dump({"pass": ok, "cases": [s for s, _ in done]}, open(os.path.join(out, "summary.json"), "w"), indent=2)
    md = ["# The LAMMPS export, cross-checked\n\n",
          "Regenerated by `scripts/results-lattice-lammps` (finds the build through `BRITTLE_BUILD`; needs `lmp` and `mpirun` of "
          "Debian 12's `lammps` package, LAMMPS 29 Sep 2021). Data, plots and gnuplot scripts in `docs/results/lattice_lammps/`. "
          "The export itself: `docs/scenes/lattice_lammps.md`.\n\n",
          "The same cavity realizations run by brittle (`brittle-lattice run`) and by LAMMPS on the deck of "
          "`brittle-lattice export-lammps --realization r`: the book's lattice and law (α_l = 0.01, β_l = 0.6, Born–Mayer B = 5, "
          "ε_cr = 0.1 %, δt = 0.001, ȧ = 0.135 C_L), until the longitudinal wave reaches the lattice edge, never-linked contacts on "
          "(`lattice.contacts = true`, in the deck as the pair table).\n\n",
          f"**Result: {'PASS' if ok else 'FAIL'}** — " +
          "; ".join(f"{s['case']}: max E/S = {f(max(x['ratio'] for x in s['realizations']), 3)}" for s, _ in done) + ".\n\n",
          "## Tolerance\n\n",
          "Brittle's own ensemble gives the realization-to-realization scatter s(t) of σ_r^c. Two *independent* realizations "
          "differ at time t by √2 s(t) r.m.s., so over the compared rows S = sqrt(mean_t 2 s(t)²). If the deck did not "
          "reproduce brittle's realization, LAMMPS's run of realization r would be just another realization and "
          "E = rms_t(σ_LAMMPS − σ_brittle) ≈ S. The criterion is **E < S for every realization, on 1 and on 2 MPI ranks**. "
          "A faithful export does far better for as long as the two runs are deterministic twins; then fracture amplifies the "
          "1e-16 differences of summation order and the one-step difference in when a broken link leaves the force loop "
          "(docs/scenes/lattice_lammps.md), and the runs become two microscopic histories of the same disorder, whose "
          "difference is bounded by the scatter. The column 'agree to 1e-3 K0 until' says how long they stay twins.\n\n"]
    md += [m for _, m in done]
    md.append("LAMMPS is slow on these decks because Debian 12's `fix bond/break` breaks one bond type per fix: the exact deck has "
              "two fixes per link, each looping over all bonds every step and, on 2 ranks, reducing over MPI "
              "(docs/scenes/lattice_lammps.md; throughput side by side: bench/lattice_vs_lammps).\n")
    open(os.path.join(out, "..", "lattice_lammps.md"), "w").write("".join(md))
    print(json.dumps({"pass": ok, "cases": [{k: s[k] for k in ("case", "S_rms_independent_difference", "realizations", "np1_vs_np2")} for s, _ in done]}, indent=1))


COMMANDS = {"write_page": write_page}


def main(argv):
    """Runs COMMANDS[argv[1]] with argv[1:] (its argv[0] is the command name)."""
    if len(argv) < 2 or argv[1] not in COMMANDS:
        sys.exit(f"usage: python3 -m studies.lattice_lammps {{{'|'.join(COMMANDS)}}} ARGS...")
    return COMMANDS[argv[1]](argv[1:])


if __name__ == "__main__":
    main(sys.argv)
