// md_throughput: LJ atom-steps per second of the MD mode (PairTerm on the lattice Engine,
// velocity Verlet, guards on) on the crystal of the LAMMPS deck in.lj2d: 2D triangular LJ
// solid, spacing r0 = 1, r_c = 2.5 σ = 2.2272 r0, skin 0.3, periodic, T = 0.01, δt = 0.001.
//   md_throughput [--nx 250] [--ny 200] [--steps 300] [--repeat 3]
// nx, ny count hex unit cells as LAMMPS does (atoms = 2 nx ny: nx per row, 2 ny rows).
// Prints one line per repeat and, last, `atom_steps_per_s=<best wall> per_cpu_s=<best CPU>`.
#include <fmt/format.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>

#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"

using namespace brittle::lattice;

namespace {
double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
/// LAMMPS in.lj2d: `velocity all create 0.01` [ε/k_B], `timestep 0.001` [r0 sqrt(m/ε)], `neighbor 0.3`.
constexpr double kDeckTemperature = 0.01;
constexpr double kDeckTimeStep = 0.001;
constexpr double kDeckSkin = 0.3;
}  // namespace

int main(int argc, char** argv) {
    int nx = 250, ny = 200, steps = 300, repeat = 3;
    for (int a = 1; a + 1 < argc; a += 2) {
        const std::string k = argv[a];
        const int v = std::stoi(argv[a + 1]);
        if (k == "--nx") nx = v;
        else if (k == "--ny") ny = v;
        else if (k == "--steps") steps = v;
        else if (k == "--repeat") repeat = v;
        else {
            fmt::print(stderr, "md_throughput: unknown option {}\n", k);
            return 2;
        }
    }
    double best = 0, best_cpu = 0;
    for (int r = 0; r < repeat; ++r) {
        md::Crystal c = md::triangular_crystal(nx, 2 * ny, 1.0, true, true);
        Engine e(c.geometry, md::md_params(), kDeckTimeStep, 1);
        md::thermalize(e, kDeckTemperature, 4928459);
        auto t = md::attach_pair_term(e, md::LennardJones{}, md::kLammpsLjCutoff, c.box, kDeckSkin);
        e.step();
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpu_seconds();
        for (int s = 0; s < steps; ++s) e.step();
        const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cs = cpu_seconds() - c0;
        const double rate = static_cast<double>(steps) * static_cast<double>(e.size()) / w;
        const double rate_cpu = static_cast<double>(steps) * static_cast<double>(e.size()) / cs;
        fmt::print("repeat {}: {} atoms, {} steps, {:.3f} s wall, {:.4g} atom-steps/s, per CPU-s {:.4g}, pairs {}, rebuilds {}, T = {:.4g}\n",
                   r, e.size(), steps, w, rate, rate_cpu, t->list().pairs(), t->list().rebuilds(),
                   e.energies().kinetic / static_cast<double>(e.size()));
        best = std::max(best, rate);
        best_cpu = std::max(best_cpu, rate_cpu);
    }
    fmt::print("atom_steps_per_s={:.6g} per_cpu_s={:.6g}\n", best, best_cpu);
    return 0;
}
