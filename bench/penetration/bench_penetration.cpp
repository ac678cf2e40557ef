// Timed harness: a 1,500-velocity depth curve for one target (concrete, Table 4.3/4.4,
// μ = 0.2, 100–1500 m/s) with each force model, median of repeated runs; ratios are
// taken within this run.  Output: CSV on stdout
//   model,velocities,median_ms,min_ms,force_evaluations,ratio_to_closed_bilinear
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "brittle/penetration/Penetration.hpp"

namespace bp = brittle::penetration;

namespace {
constexpr int kVelocities = 1500;   // striking velocities per curve
constexpr double kVmin = 100.0, kVmax = 1500.0, kMu = 0.2;

struct Timing {
    double median_ms, min_ms;
    std::size_t evals;
};

Timing time_it(const std::function<std::size_t()>& f, int reps) {
    std::vector<double> t;
    std::size_t evals = 0;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        evals = f();
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return {t[t.size() / 2], t.front(), evals};
}
}  // namespace

int main(int argc, char** argv) {
    const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 21;
    const bp::Target tg = bp::concrete_table_4_3();
    const bp::Projectile p = bp::concrete_projectile_table_4_4();
    const auto& ogive = dynamic_cast<const bp::OgiveNose&>(*p.nose);
    std::vector<double> vs(kVelocities);
    for (int i = 0; i < kVelocities; ++i) vs[i] = kVmin + (kVmax - kVmin) * i / (kVelocities - 1);
    auto bil = std::make_shared<bp::BilinearLaw>(bp::bilinear_law(tg));
    auto par = std::make_shared<bp::ParabolicLaw>(bp::parabolic_law(tg));
    // A 41-point table sampled from the parabola: the cost of a tabulated (continuum/lattice) law.
    std::vector<double> tx, ty;
    for (int i = 0; i <= 40; ++i) {
        tx.push_back(0.4 * i / 40.0);
        ty.push_back(par->traction_Pa(tx.back() * tg.C_L_m_s) / tg.K0_Pa);
    }
    auto tab = std::make_shared<bp::TabulatedLaw>(tx, ty, tg.K0_Pa, tg.C_L_m_s, "bench");
    const bp::OgiveBilinearForce fb(ogive, *bil, kMu);
    const bp::OgiveParabolicForce fp(ogive, *par, kMu);
    const bp::QuadratureForce qb(p.nose, bil, kMu, bp::QuadratureOptions{1e-10});
    const bp::QuadratureForce qt(p.nose, tab, kMu, bp::QuadratureOptions{1e-10});
    const bp::OgiveTableForce ct(ogive, tab, kMu);
    const bp::DepthOptions dopt{1e-10};
    double sink = 0.0;
    auto curve = [&](const bp::ForceModel& f) {
        const auto d = bp::depth_curve(f, p.mass_kg, vs, dopt);
        sink += d.back().depth_m;
        return d.back().force_evaluations;
    };
    struct Row {
        std::string name;
        std::function<std::size_t()> f;
        int reps;
    };
    std::vector<Row> rows{
        {"bilinear_closed_form_force+depth_quadrature", [&] { return curve(fb); }, reps},
        {"parabolic_closed_form_depth_4.36",
         [&] {
             for (double v : vs) sink += bp::parabolic_depth_m(fp, p.mass_kg, v);
             return std::size_t{0};
         },
         reps},
        {"parabolic_closed_form_force+depth_quadrature", [&] { return curve(fp); }, reps},
        {"bilinear_quadrature_force+depth_quadrature", [&] { return curve(qb); }, std::max(1, reps / 4)},
        {"table41_closed_form_force+depth_quadrature", [&] { return curve(ct); }, reps},
        {"table41_closed_form_force+depth_chebyshev",
         [&] {
             const auto d = bp::depth_curve_chebyshev(ct, p.mass_kg, vs);
             sink += d.back().depth_m;
             return d.back().force_evaluations;
         },
         reps},
        {"bilinear_closed_form_force+depth_chebyshev",
         [&] {
             const auto d = bp::depth_curve_chebyshev(fb, p.mass_kg, vs);
             sink += d.back().depth_m;
             return d.back().force_evaluations;
         },
         reps},
        {"table41_quadrature_force+depth_chebyshev",
         [&] {
             const auto d = bp::depth_curve_chebyshev(qt, p.mass_kg, vs);
             sink += d.back().depth_m;
             return d.back().force_evaluations;
         },
         reps},
        {"table41_quadrature_force+depth_quadrature", [&] { return curve(qt); }, std::max(1, reps / 4)},
    };
    std::printf("model,velocities,median_ms,min_ms,force_evaluations,ratio_to_closed_bilinear\n");
    double base = 0.0;
    for (const Row& r : rows) {
        const Timing t = time_it(r.f, r.reps);
        if (base == 0.0) base = t.median_ms;
        std::printf("%s,%d,%.4f,%.4f,%zu,%.3f\n", r.name.c_str(), kVelocities, t.median_ms, t.min_ms, t.evals, t.median_ms / base);
    }
    std::fprintf(stderr, "checksum %.17g\n", sink);
    return 0;
}
