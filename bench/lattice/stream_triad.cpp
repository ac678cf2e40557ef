// stream_triad: the memory bandwidth one core reaches, a[i] = b[i] + s c[i] over arrays far
// larger than the caches (the STREAM triad, McCalpin), for the roofline of the lattice kernel.
//   stream_triad [--mib 256] [--repeat 10]
// Prints, last: `triad_bytes_per_s=…` counting 24 B per element (two reads, one write; a
// write-allocate read would add 8 B more, and is not counted, as in STREAM).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::size_t mib = 256;
    int repeat = 10;
    for (int a = 1; a < argc; ++a) {
        const std::string k = argv[a];
        if (k == "--mib" && a + 1 < argc) mib = static_cast<std::size_t>(std::stoul(argv[++a]));
        else if (k == "--repeat" && a + 1 < argc) repeat = std::stoi(argv[++a]);
        else {
            fmt::print(stderr, "stream_triad: unknown argument {} (expected --mib N, --repeat N)\n", k);
            return 2;
        }
    }
    const std::size_t n = mib * 1024 * 1024 / (3 * sizeof(double));
    std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
    const double s = 3.0;
    double best = 0.0;
    for (int r = 0; r < repeat; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        double* __restrict pa = a.data();
        const double* __restrict pb = b.data();
        const double* __restrict pc = c.data();
        for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
        const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        best = std::max(best, 3.0 * sizeof(double) * static_cast<double>(n) / w);
    }
    // use the result, so that the loop is not removed
    if (a[n / 2] != 1.0 + s * 2.0) return 1;
    fmt::print("arrays: 3 x {} doubles ({} MiB in all), best of {}\n", n, mib, repeat);
    fmt::print("triad_bytes_per_s={:.4g}\n", best);
    return 0;
}
