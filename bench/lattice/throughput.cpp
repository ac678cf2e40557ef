// lattice_throughput: particle-steps per second of the brittle cavity scene (book
// link law, breaking and contacts on) at >= 100,000 particles, for 1 and 2 threads.
//   lattice_throughput [--nx 320] [--ny 370] [--steps 2000] [--threads 1,2] [--repeat 3] [--ideal]
//                      [--kernel automatic|avx512|avx2|baseline]
// --ideal: the LAMMPS deck's scene instead (ideal lattice, all links intact, tiny
// thermal noise, contacts and the breaking test on) — an engine-only comparison.
// Prints one line per thread count and, last, `particle_steps_per_s=… threads2=… speedup2=…`.
#include <fmt/format.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "brittle/common/Random.hpp"
#include "brittle/lattice/Cavity.hpp"

using namespace brittle;
using namespace brittle::lattice;

namespace {
/// CPU seconds of this process (all threads): on a shared, oversubscribed machine the
/// wall clock measures the neighbours; CPU time measures our work (reported alongside).
double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
struct Rate {
    double wall = 0, cpu = 0;
};
Rate ideal_rate(int nx, int ny, int steps, int threads, KernelIsa kernel) {
    LatticeParams p;
    p.nx = nx;
    p.ny = ny;
    p.alpha_l = 1.0;
    p.beta_l = 1.0;
    const Geometry g = make_ideal_lattice(nx, ny, p.k_mean);
    Engine e(g, p, 0.001, threads);
    e.set_kernel(kernel);
    for (std::size_t i = 0; i < e.size(); ++i) {  // thermal noise as in in.bond2d (rms strain << ε_cr)
        RandomStream rs(4928459, 0, i);
        e.mutable_vx()[i] = rs.normal(0.0, 3e-4);
        e.mutable_vy()[i] = rs.normal(0.0, 3e-4);
    }
    e.step();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    for (int s = 0; s < steps; ++s) e.step();
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double c = cpu_seconds() - c0;
    return {static_cast<double>(steps) * e.size() / w, static_cast<double>(steps) * e.size() / c};
}
}  // namespace

int main(int argc, char** argv) {
    int nx = 320, ny = 370, steps = 2000, repeat = 3;
    bool ideal = false;
    KernelIsa kernel = KernelIsa::automatic;
    std::vector<int> threads{1, 2};
    for (int a = 1; a < argc; ++a) {
        const std::string k = argv[a];
        auto next = [&] { return a + 1 < argc ? std::string(argv[++a]) : std::string(); };
        if (k == "--nx") nx = std::stoi(next());
        else if (k == "--ny") ny = std::stoi(next());
        else if (k == "--steps") steps = std::stoi(next());
        else if (k == "--repeat") repeat = std::stoi(next());
        else if (k == "--ideal") ideal = true;
        else if (k == "--kernel") {
            const std::string v = next();
            bool found = false;
            for (KernelIsa isa : {KernelIsa::automatic, KernelIsa::avx512, KernelIsa::avx2, KernelIsa::baseline})
                if (v == kernel_isa_name(isa)) {
                    kernel = isa;
                    found = true;
                }
            if (!found) {
                fmt::print(stderr, "--kernel {}: expected automatic, avx512, avx2 or baseline\n", v);
                return 2;
            }
        }
        else if (k == "--threads") {
            threads.clear();
            std::string v = next();
            for (std::size_t p = 0; p <= v.size();) {
                const std::size_t q = std::min(v.find(',', p), v.size());
                threads.push_back(std::stoi(v.substr(p, q - p)));
                p = q + 1;
            }
        } else {
            fmt::print(stderr, "unknown argument {}\n", k);
            return 2;
        }
    }
    try {
        fmt::print("kernel path: {}\n", kernel_isa_name(resolve_kernel(kernel)));
    } catch (const std::exception& ex) {
        fmt::print(stderr, "lattice_throughput: {}\n", ex.what());
        return 3;
    }
    std::vector<double> best(threads.size(), 0.0), best_cpu(threads.size(), 0.0);
    for (int r = 0; r < repeat; ++r)  // interleaved repeats; best of each
        for (std::size_t t = 0; t < threads.size(); ++t) {
            Rate rate;
            if (ideal) {
                rate = ideal_rate(nx, ny, steps, threads[t], kernel);
            } else {
                CavityConfig c;  // the book's link law, disorder and ε_cr (cavity_book.toml)
                c.lattice.nx = nx;
                c.lattice.ny = ny;
                c.threads = threads[t];
                c.rate_over_CL = 0.135;
                c.delta_a_over_lc = c.rate_over_CL * c.constants().C_L * steps * c.dt;
                // CPU time from the first output row to the end (set-up excluded)
                double cpu0 = 0, cpu1 = 0;
                bool first = true;
                RunControl h;
                h.kernel = kernel;
                h.stop_requested = [&] {
                    if (first) cpu0 = cpu_seconds();
                    first = false;
                    return false;
                };
                h.on_finish = [&](std::uint64_t, const Frame&) { cpu1 = cpu_seconds(); };
                const CavityResult res = run_cavity(c, 0, h);
                rate.wall = res.particle_steps_per_s;
                rate.cpu = static_cast<double>(res.steps - c.output_every) * res.particles / (cpu1 - cpu0);
                if (r == 0 && t == 0)
                    fmt::print("scene: brittle cavity {}x{} = {} particles, {} steps, {} links broken at the end (D = {:.4g})\n",
                               nx, ny, res.particles, res.steps, "some", res.final_energies.broken);
            }
            best[t] = std::max(best[t], rate.wall);
            best_cpu[t] = std::max(best_cpu[t], rate.cpu);
            fmt::print("threads={} repeat={} particle_steps_per_s={:.4g} per_cpu_s={:.4g}\n", threads[t], r, rate.wall, rate.cpu);
        }
    std::string last = fmt::format("particle_steps_per_s={:.4g} per_cpu_s={:.4g}", best[0], best_cpu[0]);
    for (std::size_t t = 1; t < threads.size(); ++t)
        last += fmt::format(" threads{}={:.4g} speedup{}={:.3f} threads{}_per_cpu_s={:.4g}", threads[t], best[t], threads[t],
                            best[t] / best[0], threads[t], best_cpu[t]);
    fmt::print("{}\n", last);
    return 0;
}
