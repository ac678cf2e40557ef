// Cavity-expansion experiment (§3.4): elastic rim traction against eq. (3.6), the
// brittle book set-up in a small variant, ensembles, scene validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "LatticeTestConfigs.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/Output.hpp"
#include <fstream>

using namespace brittle;
using namespace brittle::lattice;

namespace {
using brittle::lattice::testing::scene_file;
CavityConfig load(const std::string& name, const std::vector<std::string>& sets = {}) { return brittle::lattice::testing::load_cavity(name, sets); }
std::string config_error(const std::string& text) { return brittle::lattice::testing::cavity_config_error(text); }
}  // namespace

TEST_CASE("lattice: elastic cavity traction jump within 5 % of rho C_L adot (3.6)", "[lattice][cavity]") {
    // cavity_elastic.toml: ideal lattice, no breaking, a0 = 15 l_c, ȧ = 0.135 C_L.
    CavityConfig c = load("cavity_elastic.toml", {"cavity.delta_a_over_lc=0.65"});
    const ReducedConstants k = c.constants();
    const CavityResult r = run_cavity(c, 0);
    const double jump = k.front_traction_over_K0(c.rate_over_CL);  // ρ C_L ȧ / K0 = 1.8 ȧ/C_L = 0.243
    CHECK(jump == Approx(0.243).epsilon(1e-12));
    // The discrete rim needs ~0.2 time units (≈ 1.5 l_c of wave travel) to load its first
    // links; the jump is the mean traction over t ∈ [0.2, 0.6], where Kromm's rim traction
    // is ρ C_L ȧ (1 + τ/6 + …), τ = C_L t/a ≤ 0.3 (docs/equations/lattice.md L15).
    const double a = 15.5;  // mean perimeter radius of the a0 = 15 cavity
    double sum = 0, kromm = 0;
    int n = 0;
    for (const auto& p : r.traction) {
        if (p.time < 0.2 - 1e-9 || p.time > 0.6 + 1e-9) continue;
        const double tau = k.C_L * p.time / a;
        sum += p.sigma_r_over_K0;
        kromm += jump * (1.0 + tau / 6.0);
        ++n;
    }
    REQUIRE(n >= 30);
    const double mean = sum / n;
    INFO("mean rim traction " << mean << " K0, rho C_L adot = " << jump << " K0, Kromm early-time " << kromm / n);
    CHECK(mean == Approx(jump).epsilon(0.05));
    CHECK(mean == Approx(kromm / n).epsilon(0.05));
    // far regions are undisturbed at the first output and have the pristine moduli (A8)
    REQUIRE(!r.regions.empty());
    const RegionSample& far = r.regions[4];
    CHECK(far.region == 4);
    CHECK(far.nu == Approx(0.25).epsilon(0.01));
    CHECK(far.E_over_E0 == Approx(1.0).epsilon(0.03));
    CHECK(far.broken_fraction == 0.0);
}

TEST_CASE("lattice: brittle cavity, book set-up in a small variant", "[lattice][cavity]") {
    const CavityConfig c = quick_variant(load("cavity_book.toml"));
    const EnsembleResult er = run_cavity_ensemble(c, 2, 2);
    REQUIRE(er.runs.size() == 2);
    const auto& t = er.traction;
    REQUIRE(t.mean.size() > 10);
    const double peak = *std::max_element(t.mean.begin(), t.mean.end());
    double tail = 0;
    int n = 0;
    for (std::size_t k = t.mean.size() / 2; k < t.mean.size(); ++k, ++n) tail += t.mean[k];
    tail /= n;
    const double front = c.constants().front_traction_over_K0(c.rate_over_CL);
    INFO("peak " << peak << ", saturation " << tail << ", ratio " << tail / peak << ", (3.6) " << front);
    // peak: the wave-front value (3.6); a six-particle rim and two realizations: ±25 %
    CHECK(peak == Approx(front).epsilon(0.25));
    // damage relaxes the traction to a plateau well below the peak (book: 0.32–0.36 of it)
    CHECK(tail / peak > 0.2);
    CHECK(tail / peak < 0.65);
    // region A next to the cavity is comminuted (n/N → 1, Fig. 3.36); the last region is less damaged
    const auto& reg = er.regions_mean;
    const std::size_t last = reg.size() - static_cast<std::size_t>(c.region_count);
    CHECK(reg[last].broken_fraction > 0.5);
    CHECK(reg[last].broken_fraction > reg[last + 4].broken_fraction);
    CHECK(er.runs[0].final_energies.broken > 0.0);
}

TEST_CASE("lattice: ensembles are bit-identical for any thread count", "[lattice][cavity][determinism]") {
    CavityConfig c = quick_variant(load("cavity_book.toml"));
    c.lattice.nx = 25;
    c.lattice.ny = 29;
    c.min_region_width = 0.5;
    const EnsembleResult a = run_cavity_ensemble(c, 3, 1), b = run_cavity_ensemble(c, 3, 2);
    REQUIRE(a.traction.mean.size() == b.traction.mean.size());
    CHECK(a.traction.mean == b.traction.mean);
    CHECK(a.traction.std == b.traction.std);
    CHECK(a.runs[2].final_energies.broken == b.runs[2].final_energies.broken);
    // realizations differ from one another
    CHECK(a.runs[0].traction.back().sigma_r_over_K0 != a.runs[1].traction.back().sigma_r_over_K0);
    // one realization with 2 inner threads equals the serial run
    CavityConfig c2 = c;
    c2.threads = 2;
    const CavityResult r1 = run_cavity(c, 1), r2 = run_cavity(c2, 1);
    CHECK(r1.traction.back().sigma_r_over_K0 == r2.traction.back().sigma_r_over_K0);
    CHECK(r1.traction.back().sigma_r_over_K0 == a.runs[1].traction.back().sigma_r_over_K0);
    // and so do the region samples and the fronts (sums over the pairs in parts, in parallel)
    REQUIRE(r1.regions.size() == r2.regions.size());
    for (std::size_t k = 0; k < r1.regions.size(); ++k) {
        const RegionSample &s1 = r1.regions[k], &s2 = r2.regions[k];
        CHECK(s1.links == s2.links);
        CHECK(s1.broken_fraction == s2.broken_fraction);
        CHECK(s1.kinetic == s2.kinetic);
        CHECK(s1.potential == s2.potential);
        CHECK(s1.rupture == s2.rupture);
        CHECK(s1.sigma_r_over_K0 == s2.sigma_r_over_K0);
        CHECK(s1.sigma_theta_over_K0 == s2.sigma_theta_over_K0);
        CHECK(s1.C_rrrr_over_K0 == s2.C_rrrr_over_K0);
        CHECK(s1.C_rrtt_over_K0 == s2.C_rrtt_over_K0);
        CHECK(s1.vol_strain == s2.vol_strain);
    }
    REQUIRE(r1.fronts.size() == r2.fronts.size());
    for (std::size_t k = 0; k < r1.fronts.size(); ++k) {
        CHECK(r1.fronts[k].comminuted_front == r2.fronts[k].comminuted_front);
        CHECK(r1.fronts[k].damage_front == r2.fronts[k].damage_front);
    }
}

TEST_CASE("lattice: the lattice is enlarged from C_L and the requested expansion", "[lattice][cavity]") {
    CavityConfig c = load("cavity_elastic.toml", {"cavity.delta_a_over_lc=1.0"});
    const CavityConfig r = c.resolved();
    const ReducedConstants k = c.constants();
    const double t_end = 1.0 / (c.rate_over_CL * k.C_L);
    // the wave from the rim (a0 + λ̄/2) must not reach the edge before t_end
    CHECK(r.wave_arrival_time() >= t_end);
    // and the lattice is no larger than the wave path or the five regions need, plus the margin
    const double need = std::max(t_end, c.region_count * c.min_region_width / k.C_L);
    CHECK(r.wave_arrival_time() < need + 5.0 / k.C_L);
    // with the book's lattice and stop_at_wave, Δa beyond the wave arrival is refused
    const std::string e = config_error("[cavity]\nrate_over_CL = 0.00135\ndelta_a_over_lc = 1.0\n");
    CHECK_THAT(e, Catch::Contains("cavity.delta_a_over_lc") && Catch::Contains("enlarge"));
    // an absorbing layer lets it run
    CHECK(config_error("[cavity]\nrate_over_CL = 0.00135\ndelta_a_over_lc = 1.0\n[boundary]\nmode = \"absorbing\"\n").empty());
}

TEST_CASE("lattice: absorbing layer removes the energy that reaches it", "[lattice][cavity]") {
    CavityConfig c = load("cavity_book.toml", {"lattice.nx=41", "lattice.ny=47", "boundary.mode=\"absorbing\"",
                                               "boundary.absorbing_width_over_lc=6", "regions.min_width_over_lc=1",
                                               "cavity.delta_a_over_lc=3.5", "lattice.breaking=false"});
    const CavityResult r = run_cavity(c, 0);
    // run past the wave arrival (t ≈ 2.5) to t ≈ 3.5: the layer has taken energy and the guards held
    CHECK(r.end_time > 1.3 * c.wave_arrival_time());
    CHECK(r.final_energies.damped > 0.0);
    CHECK(r.final_energies.damped < r.final_energies.work_in);
}

TEST_CASE("lattice: bad scenes fail with one clear message", "[lattice][config]") {
    CHECK_THAT(config_error("[integrator]\ndt = -0.001\n"), Catch::Contains("integrator.dt"));
    CHECK_THAT(config_error("[lattice]\nalpha_l = 0.0\n"), Catch::Contains("lattice.alpha_l") && Catch::Contains("(0, 1]"));
    CHECK_THAT(config_error("[lattice]\nalpha_l = 1.5\n"), Catch::Contains("lattice.alpha_l"));
    CHECK_THAT(config_error("[lattice]\neps_cr = 0.0\n"), Catch::Contains("lattice.eps_cr"));
    CHECK_THAT(config_error("[lattice]\nbeta_l = -0.1\n"), Catch::Contains("lattice.beta_l"));
    CHECK_THAT(config_error("[lattice]\nnx = 12\nny = 14\n"), Catch::Contains("averaging regions"));
    CHECK_THAT(config_error("[lattice]\ncompression = \"lj\"\n"), Catch::Contains("lattice.compression"));
    CHECK_THAT(config_error("[cavity]\nrate_over_Cl = 0.1\n"), Catch::Contains("cavity.rate_over_Cl"));
    CHECK_THAT(config_error("[boundary]\nmode = \"enlarge\"\n"), Catch::Contains("delta_a_over_lc"));
    CHECK(config_error("").empty());
    // the shipped scenes load
    CHECK_NOTHROW(load("cavity_book.toml"));
    CHECK_NOTHROW(load("cavity_elastic.toml"));
}

TEST_CASE("lattice: snapshots (LAMMPS dump, dump local, VTU/PVD) and the damage picture are written", "[lattice][output]") {
    CavityConfig c = quick_variant(load("cavity_book.toml"));
    c.lattice.nx = 25;
    c.lattice.ny = 29;
    c.min_region_width = 0.5;
    c.snapshot_every = 400;
    const auto dir = std::filesystem::temp_directory_path() / "brittle_lattice_snapshot_test";
    std::filesystem::remove_all(dir);
    SnapshotWriter w(dir);
    RunControl h;
    h.on_snapshot = [&](std::uint64_t, const Frame& f) { w.write(f); };
    bool pictured = false;
    h.on_finish = [&](std::uint64_t, const Frame& f) { pictured = true; write_damage_picture(dir, f.engine, f.rim_radius, "test"); };
    const CavityResult r = run_cavity(c, 0, h);
    w.finish();
    CHECK(pictured);
    std::ifstream dump(dir / "dump" / "particles.000000400.lammpstrj");
    std::string line;
    std::getline(dump, line);
    CHECK(line == "ITEM: TIMESTEP");
    std::getline(dump, line);
    CHECK(line == "400");
    std::ifstream local(dir / "dump" / "links.000000400.local");
    std::string text((std::istreambuf_iterator<char>(local)), std::istreambuf_iterator<char>());
    CHECK_THAT(text, Catch::Contains("ITEM: ENTRIES index batom1 batom2 state rest_length"));
    std::ifstream pvd(dir / "lattice.pvd");
    std::string p((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
    CHECK_THAT(p, Catch::Contains("vtu/frame.000000400.vtu"));
    CHECK(std::filesystem::exists(dir / "vtu" / "frame.000000000.vtu"));
    CHECK(std::filesystem::exists(dir / "damage.dat"));
    CHECK(r.steps > 400);
    std::filesystem::remove_all(dir);
}
