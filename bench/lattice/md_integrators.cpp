// md_integrators: work-precision of every MD integrator on a 2D LJ crystal and on the
// elastic lattice (the Engine with links): energy error and trajectory error against wall time
// over δt, and whether the run stayed stable.  Writes the CSV named by --out with columns
// integrator,system,dt,energy_error,trajectory_error,wall_s,stable and, after it, a summary file
// (--limits) with the measured instability δt against the linear limit of each integrator.
//   md_integrators --out docs/results/integrators.csv --limits limits.csv [--quick]
// Systems: lj_crystal — 16 × 16 periodic triangular LJ crystal, r_c = 2.5 σ, T = 0.05 ε/k_B,
// t_end = 10 t0; elastic_lattice — 24 × 24 ideal lattice of k̄ = 50 links (no breaking, no
// contacts, Hookean/Born–Mayer law of §2.2), thermal velocities of rms 0.02, t_end = 10.
// energy_error = max_t |E(t) − E(0)| / K(0); trajectory_error = rms |r(t_end) − r_ref(t_end)|
// against McLachlan SB3A at δt_min/4; stable = finite and energy_error < 1.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/md/Integrators.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"

using namespace brittle;
using namespace brittle::lattice;

namespace {
struct Result {
    double energy_error = 0, wall = 0;
    bool stable = true;
    std::vector<double> x, y;
};

/// Builds the system (fresh each run: same initial state for every integrator and δt).
std::unique_ptr<Engine> make_system(const std::string& sys, double dt) {
    if (sys == "lj_crystal") {
        md::Crystal c = md::triangular_crystal(16, 16, 1.0, true, true);
        auto e = std::make_unique<Engine>(c.geometry, md::md_params(), dt);
        md::thermalize(*e, 0.05, 12345);
        md::attach_pair_term(*e, md::LennardJones{}, md::kLammpsLjCutoff, c.box, 0.3);
        return e;
    }
    LatticeParams p;
    p.nx = 24;
    p.ny = 24;
    p.alpha_l = 1.0;
    p.beta_l = 1.0;
    p.breaking = false;
    p.contacts = false;
    const Geometry g = make_ideal_lattice(p.nx, p.ny, p.k_mean);
    auto e = std::make_unique<Engine>(g, p, dt);
    for (std::size_t i = 0; i < e->size(); ++i) {
        RandomStream rs(777, 0, i);
        e->mutable_vx()[i] = rs.normal(0.0, 0.02);
        e->mutable_vy()[i] = rs.normal(0.0, 0.02);
    }
    return e;
}

Result run(const std::string& sys, const std::string& integ, double dt, double t_end) {
    auto e = make_system(sys, dt);
    e->set_integrator(md::make_integrator(integ));
    Guards g;
    g.allow_unstable = true;  // this study measures where it goes unstable
    g.check_energy = false;
    g.max_step_displacement = 1e300;
    g.check_every = 0;
    e->set_guards(g);
    e->compute_forces();
    const Energies en0 = e->energies();
    const double E0 = en0.total(), K0 = en0.kinetic;
    Result r;
    const long steps = std::lround(t_end / dt);
    const long every = std::max(1L, steps / 50);
    try {
        for (long s = 0; s < steps; ++s) {
            const auto t0 = std::chrono::steady_clock::now();
            e->step();
            r.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if ((s + 1) % every == 0 || s + 1 == steps) {
                const double err = std::abs(e->energies().total() - E0) / K0;
                r.energy_error = std::isfinite(err) ? std::max(r.energy_error, err) : INFINITY;
                if (!(r.energy_error < 1.0)) {
                    r.stable = false;
                    break;
                }
            }
        }
    } catch (const NumericalError&) {
        r.stable = false;
        r.energy_error = INFINITY;
    }
    r.x = e->x();
    r.y = e->y();
    return r;
}
}  // namespace

int main(int argc, char** argv) {
    std::string out = "integrators.csv", limits = "limits.csv";
    bool quick = false;
    for (int a = 1; a < argc; ++a) {
        if (!std::strcmp(argv[a], "--out") && a + 1 < argc) out = argv[++a];
        else if (!std::strcmp(argv[a], "--limits") && a + 1 < argc) limits = argv[++a];
        else if (!std::strcmp(argv[a], "--quick")) quick = true;
        else {
            fmt::print(stderr, "md_integrators: unknown argument {}\n", argv[a]);
            return 2;
        }
    }
    CsvWriter csv(out, {"integrator", "system", "dt", "energy_error", "trajectory_error", "wall_s", "stable"});
    CsvWriter lim(limits, {"integrator", "system", "omega_max_bound", "linear_limit_dt", "last_stable_dt", "first_unstable_dt"});
    struct Sys {
        std::string name;
        double dt_min, t_end;
    };
    const std::vector<Sys> systems = {{"lj_crystal", 0.0025, quick ? 2.0 : 10.0}, {"elastic_lattice", 0.005, quick ? 2.0 : 10.0}};
    const double ratio = std::pow(2.0, 0.25);  // four δt per octave: the instability located to 19 %
    for (const auto& S : systems) {
        const Result ref = run(S.name, "odeint_mclachlan_sb3a", S.dt_min / 4, S.t_end);
        auto probe = make_system(S.name, S.dt_min);
        const double omega = probe->max_frequency_bound();
        for (const auto& name : md::integrator_names()) {
            const double bound = md::make_integrator(name)->stability_bound();
            double last_stable = 0, first_unstable = 0;
            for (double dt = S.dt_min; dt < 2.5 * bound / omega * 4.0; dt *= ratio) {
                const double T = S.t_end;
                const Result r = run(S.name, name, dt, T);
                double tr = 0;
                if (r.stable) {
                    for (std::size_t i = 0; i < r.x.size(); ++i) tr += std::pow(r.x[i] - ref.x[i], 2) + std::pow(r.y[i] - ref.y[i], 2);
                    tr = std::sqrt(tr / static_cast<double>(r.x.size()));
                    last_stable = dt;
                } else {
                    tr = INFINITY;
                    if (first_unstable == 0) first_unstable = dt;
                }
                csv.row({name, S.name, dt, r.energy_error, tr, r.wall, std::string(r.stable ? "true" : "false")});
                fmt::print("{:>24s} {:>16s} dt {:.5f}: energy {:.3e} trajectory {:.3e} wall {:.4f} s {}\n", name, S.name, dt,
                           r.energy_error, tr, r.wall, r.stable ? "stable" : "UNSTABLE");
                if (!r.stable && dt > 1.5 * first_unstable) break;  // two unstable points are enough
            }
            lim.row({name, S.name, omega, bound / omega, last_stable, first_unstable});
        }
    }
    csv.commit();
    lim.commit();
    return 0;
}
