#include "Shared.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "Analytic.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/validation/Metrics.hpp"

#if BRITTLE_VALIDATION_HAVE_CONTINUUM
#include "brittle/continuum/Cavity.hpp"
#include "brittle/continuum/Parameters.hpp"
#endif
#if BRITTLE_VALIDATION_HAVE_LATTICE
#include "brittle/lattice/Cavity.hpp"
#endif

namespace brittle::validation::cases::shared {

namespace {
/// Lowest rate of the continuum curve [C_L]: the model's stated lower end (§4.1.6).
constexpr double kContinuumLowestRate = 0.04;
/// Highest rate of the continuum curve [C_L]: above the book's 0.135 so the penetration
/// nose (v_z cos θ up to v_s) stays inside the data for the book's velocities.
constexpr double kContinuumHighestRate = 0.2;

/// Makes y non-decreasing from left (TabulatedLaw requires it); returns how many points were lifted.
int monotone(std::vector<double>& y) {
    int lifted = 0;
    for (std::size_t i = 1; i < y.size(); ++i)
        if (y[i] < y[i - 1]) y[i] = y[i - 1], ++lifted;
    return lifted;
}
}  // namespace

Curve compute_continuum_curve(RunSize size);
SaturationPoint compute_lattice_saturation(double rate, RunSize size);

bool have_lattice() { return BRITTLE_VALIDATION_HAVE_LATTICE != 0; }
bool have_continuum() { return BRITTLE_VALIDATION_HAVE_CONTINUUM != 0; }

std::vector<double> continuum_curve_rates(RunSize size) {
    const int n = size == RunSize::quick ? 9 : 33;
    std::vector<double> r;
    for (int i = 0; i < n; ++i) r.push_back(kContinuumLowestRate + (kContinuumHighestRate - kContinuumLowestRate) * i / (n - 1));
    return r;
}

Curve continuum_resistance_curve(RunSize size, Memo& memo) {
    return memo.get<Curve>("continuum_resistance_curve/" + to_string(size), [&] { return compute_continuum_curve(size); });
}

Curve compute_continuum_curve(RunSize size) {
    Curve c;
#if !BRITTLE_VALIDATION_HAVE_CONTINUUM
    (void)size;
    c.why = "the continuum module is not built";
    return c;
#else
    namespace cm = brittle::continuum;
    cm::Parameters p;
    p.options.closure = cm::FrontClosure::fixed_ratio;
    const auto pts = cm::resistance_curve(p, continuum_curve_rates(size));
    c.source = "continuum model §4.1, book parameters, xC = (0.25/0.135) xa";
    c.x.push_back(0.0);
    c.y.push_back(analytic::static_traction(p.nu0, analytic::kLatticeSigmaMOverK0));
    for (const auto& pt : pts) {
        if (!pt.converged) {
            c.notes.push_back(fmt::format("continuum model at a_dot = {:.4f} C_L: not solved ({})", pt.adot_over_CL, pt.message));
            continue;
        }
        c.x.push_back(pt.adot_over_CL);
        c.y.push_back(std::abs(pt.sigma_r_over_K0));
    }
    if (c.x.size() < 3) {
        c.why = "the continuum model converged at fewer than two rates";
        return c;
    }
    if (const int lifted = monotone(c.y))
        c.notes.push_back(fmt::format("continuum curve: {} point(s) lifted to keep it non-decreasing", lifted));
    c.available = true;
    return c;
#endif
}

std::vector<double> lattice_rates(RunSize size) {
    std::vector<double> r(std::begin(analytic::kBookRates), std::end(analytic::kBookRates));
    if (size == RunSize::quick) r.resize(3);
    return r;
}

#if BRITTLE_VALIDATION_HAVE_LATTICE
namespace {
/// Realizations per rate (quick: the ctest size; full: the report).  The book shows one
/// realization per rate; several give the ± of Fig. 4.4.
constexpr int kQuickRealizations = 2;
constexpr int kFullRealizations = 4;
/// Realizations of the slow full-size runs (ȧ < kSlowRate): each costs up to 3e9
/// particle-steps (0.00135 C_L: 2.5e5 steps of the 101 x 117 lattice), so two.
constexpr int kFullSlowRealizations = 2;
/// The plateau is the last part of the history: Δa from this fraction of the final
/// Δa to the end (Fig. 3.37a: the traction relaxes to its plateau within the first
/// third of the expansion at the high rates).
constexpr double kPlateauStartFraction = 0.5;
/// Output interval [steps] of the traction history; the traction is the mean over the
/// interval, so a short one keeps the peak (the front passes the rim in ~10 steps).
constexpr int kOutputEvery = 10;
/// Below this rate [C_L] the wave reaches the edge of the book's lattice before the
/// cavity has grown by a grain; the full runs then use an absorbing layer and a fixed Δa.
constexpr double kSlowRate = 0.04;
/// Δa of the slow full-size runs [l_c] (a plateau needs a few grain sizes, Fig. 3.37b;
/// above kMinPlateauDeltaA with margin).
constexpr double kSlowDeltaA = 2.5;
}  // namespace

brittle::lattice::CavityConfig lattice_book_config(double rate, RunSize size) {
    namespace lt = brittle::lattice;
    lt::CavityConfig c;  // the book's set-up (§3.3, §3.4; scenes/cavity_book.toml)
    c.rate_over_CL = rate;
    c.output_every = kOutputEvery;
    if (size == RunSize::quick) return lt::quick_variant(c);
    if (rate < kSlowRate) {
        c.boundary = lt::BoundaryMode::absorbing;
        c.delta_a_over_lc = kSlowDeltaA;
    }
    return c;
}
#endif

SaturationPoint lattice_saturation(double rate, RunSize size, Memo& memo) {
    return memo.get<SaturationPoint>(fmt::format("lattice_saturation/{}/{}", to_string(size), rate),
                                     [&] { return compute_lattice_saturation(rate, size); });
}

SaturationPoint compute_lattice_saturation(double rate, RunSize size) {
#if !BRITTLE_VALIDATION_HAVE_LATTICE
    (void)rate, (void)size;
    throw Error("the lattice module is not built");
#else
    namespace lt = brittle::lattice;
    const auto t0 = std::chrono::steady_clock::now();
    const lt::CavityConfig cfg = lattice_book_config(rate, size);
    const int n = size == RunSize::quick ? kQuickRealizations : rate < kSlowRate ? kFullSlowRealizations : kFullRealizations;
    // Quick: one thread (ctest runs tests side by side); full: every core (the ensemble is
    // bit-identical for any thread count, Cavity.hpp).
    const int threads = size == RunSize::quick ? 1 : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const lt::EnsembleResult ens = lt::run_cavity_ensemble(cfg, n, threads);
    SaturationPoint s;
    s.rate_over_CL = rate;
    s.realizations = n;
    s.delta_a = ens.traction.delta_a_over_lc;
    s.traction_mean = ens.traction.mean;
    s.traction_std = ens.traction.std;
    if (s.delta_a.size() < 4) throw Error(fmt::format("lattice run at {} C_L gave only {} traction rows", rate, s.delta_a.size()));
    s.plateau_to = s.delta_a.back();
    s.plateau_from = kPlateauStartFraction * s.plateau_to;
    std::vector<double> plateaus, peaks;
    for (const auto& run : ens.runs) {
        std::vector<double> v;
        double peak = 0.0;
        for (const auto& p : run.traction) {
            peak = std::max(peak, p.sigma_r_over_K0);
            if (p.delta_a_over_lc >= s.plateau_from) v.push_back(p.sigma_r_over_K0);
        }
        if (v.empty()) throw Error(fmt::format("lattice run at {} C_L: no traction rows on the plateau", rate));
        plateaus.push_back(mean(v));
        peaks.push_back(peak);
    }
    {
        std::vector<double> first, second;
        const double mid = 0.5 * (s.plateau_from + s.plateau_to);
        for (std::size_t i = 0; i < s.delta_a.size(); ++i) {
            if (s.delta_a[i] < s.plateau_from) continue;
            (s.delta_a[i] < mid ? first : second).push_back(s.traction_mean[i]);
        }
        if (!first.empty() && !second.empty()) {
            const double m1 = mean(first), m2 = mean(second);
            s.plateau_drift = (m2 - m1) / (0.5 * (m1 + m2));
        }
    }
    s.mean_over_K0 = mean(plateaus);
    s.std_over_K0 = sample_sd(plateaus);
    s.peak_over_K0 = mean(peaks);
    // Damage at the end: region A (next to the cavity) and the outermost region.
    std::vector<double> fa, fo;
    for (const auto& run : ens.runs) {
        if (run.regions.empty()) continue;
        const double t_end = run.regions.back().time;
        int last_region = 0;
        for (const auto& g : run.regions)
            if (g.time == t_end) last_region = std::max(last_region, g.region);
        for (const auto& g : run.regions)
            if (g.time == t_end) {
                if (g.region == 0) fa.push_back(g.broken_fraction);
                if (g.region == last_region) fo.push_back(g.broken_fraction);
            }
    }
    if (!fa.empty()) s.broken_fraction_A = mean(fa);
    if (!fo.empty()) s.broken_fraction_outer = mean(fo);
    s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
#endif
}

Curve lattice_resistance_curve(RunSize size, Memo& memo) {
    Curve c;
    if (!have_lattice()) {
        c.why = "the lattice module is not built";
        return c;
    }
    try {
        c.source = "lattice saturation tractions (§3.4)";
        c.x.push_back(0.0);
        c.y.push_back(analytic::static_traction(analytic::kLatticeNu0, analytic::kLatticeSigmaMOverK0));
        auto rates = lattice_rates(size);
        std::sort(rates.begin(), rates.end());
        for (double r : rates) {
            const auto s = lattice_saturation(r, size, memo);
            c.x.push_back(r);
            c.y.push_back(s.mean_over_K0);
        }
        if (const int lifted = monotone(c.y))
            c.notes.push_back(fmt::format("lattice curve: {} point(s) lifted to keep it non-decreasing", lifted));
        c.available = true;
    } catch (const Error& e) {
        c.available = false;
        c.why = e.what();
    }
    return c;
}

}  // namespace brittle::validation::cases::shared
