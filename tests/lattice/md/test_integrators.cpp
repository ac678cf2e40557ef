// md: integrators behind the lattice Integrator interface — measured order,
// stability limit (and the engine's refusal beyond it), energy behaviour on an LJ crystal.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "brittle/common/Error.hpp"
#include "brittle/lattice/md/Integrators.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"

using namespace brittle::lattice;
using namespace brittle::lattice::md;

namespace {
/// Test-only force term: every particle on a spring k to its initial place (x'' = −ω² x, ω² = k/m).
class Springs final : public ForceTerm {
public:
    Springs(const Engine& e, double k) : k_(k), x0_(e.x()), y0_(e.y()) {}
    const char* name() const override { return "test.springs"; }
    void add_forces(const Engine& e, std::span<double> fx, std::span<double> fy) override {
        for (std::size_t i = 0; i < e.size(); ++i) {
            fx[i] -= k_ * (e.x()[i] - x0_[i]);
            fy[i] -= k_ * (e.y()[i] - y0_[i]);
        }
    }
    double energy(const Engine& e) const override {
        double v = 0;
        for (std::size_t i = 0; i < e.size(); ++i) v += 0.5 * k_ * (std::pow(e.x()[i] - x0_[i], 2) + std::pow(e.y()[i] - y0_[i], 2));
        return v;
    }
    void visit_pairs(const Engine&, const std::function<void(const PairView&)>&) const override {}
    void add_frequency_rows(const Engine& e, std::vector<double>& row) const override {
        for (std::size_t i = 0; i < e.size(); ++i) row[i] += 0.5 * k_;  // ω² ≤ 2 row/m = k/m: exact
    }

private:
    double k_;
    std::vector<double> x0_, y0_;
};

struct Oscillator {
    std::unique_ptr<Engine> e;
    explicit Oscillator(double dt, const std::string& integ, double k = 1.0) {
        Geometry g;
        g.x = {0.0, 5.0};
        g.y = {0.0, 0.0};
        e = std::make_unique<Engine>(g, md_params(), dt);
        e->add_force_term(std::make_shared<Springs>(*e, k));
        e->set_integrator(make_integrator(integ));
        e->mutable_x()[0] = 0.01;  // x(t) = 0.01 cos ωt
        e->mutable_vy()[1] = 0.01;  // y(t) = 0.01 sin(ωt)/ω
        e->compute_forces();
    }
};
}  // namespace

TEST_CASE("md integrators: measured order under dt halving on the harmonic oscillator", "[md]") {
    // x'' = −x, exact x = 0.01 cos t; error at T = 4 for δt = 0.1, 0.05, 0.025.  Expected
    // slope = declared order within 0.35 (the asymptotic range is reached at these δt).
    for (const auto& name : integrator_names()) {
        double err[3];
        for (int k = 0; k < 3; ++k) {
            const double dt = 0.1 / (1 << k);
            Oscillator o(dt, name);
            const int steps = static_cast<int>(std::lround(4.0 / dt));
            for (int s = 0; s < steps; ++s) o.e->step();
            const double t = o.e->time();
            err[k] = std::hypot(o.e->x()[0] - 0.01 * std::cos(t), o.e->y()[1] - 0.01 * std::sin(t));
        }
        const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
        INFO(name << ": errors " << err[0] << " " << err[1] << " " << err[2] << ", slopes " << p1 << " " << p2);
        const int declared = make_integrator(name)->order();
        CHECK(std::abs(p2 - declared) < 0.35);
    }
}

TEST_CASE("md integrators: declared stability bound separates bounded from growing solutions", "[md]") {
    // ω = 1: at ω δt = 0.9 × bound the amplitude stays O(1) over 400 steps (Gear grows weakly:
    // |λ| − 1 ≤ 3e-3 there, ×3.3 at most); at 1.1 × bound it grows by more than 100×.
    for (const auto& name : integrator_names()) {
        const double bound = make_integrator(name)->stability_bound();
        for (double f : {0.9, 1.1}) {
            Oscillator o(f * bound, name);
            Guards g;
            g.allow_unstable = true;
            g.check_energy = false;
            g.max_step_displacement = 1e300;
            o.e->set_guards(g);
            double amp = 0;
            for (int s = 0; s < 400; ++s) {
                o.e->step();
                amp = std::max(amp, std::abs(std::as_const(*o.e).x()[0]));  // a read: no write between the steps
                if (!(amp < 1e6)) break;
            }
            INFO(name << " at " << f << " x bound: max |x| = " << amp);
            if (f < 1.0) CHECK(amp < 0.01 * 4.0);
            else CHECK(amp > 0.01 * 100.0);
        }
    }
}

TEST_CASE("md integrators: the engine refuses dt beyond the linear limit and names a dt that works", "[md]") {
    for (const auto& name : integrator_names()) {
        const double bound = make_integrator(name)->stability_bound();
        Oscillator o(1.05 * bound, name);
        std::string msg;
        try {
            o.e->step();
        } catch (const brittle::NumericalError& err) {
            msg = err.what();
        }
        INFO(name << ": " << msg);
        CHECK(msg.find("stability limit") != std::string::npos);
        CHECK(msg.find("would work") != std::string::npos);
        // the proposed δt runs
        const double ok = o.e->suggested_dt();
        CHECK(ok < bound);
        Oscillator p(ok, name);
        CHECK_NOTHROW([&] { for (int s = 0; s < 200; ++s) p.e->step(); }());
    }
}

TEST_CASE("md integrators: LJ crystal energy stays bounded for the symplectic ones, position-Verlet = velocity-Verlet", "[md]") {
    // 12 × 12 periodic LJ crystal at T = 0.05, δt = 0.005, 1000 steps: symplectic methods keep
    // |ΔE| / K below 2 %, Gear's error is reported but not bounded by symplecticity
    double e_vv = 0, e_pv = 0;
    for (const auto& name : integrator_names()) {
        Crystal c = triangular_crystal(12, 12, 1.0, true, true);
        Engine e(c.geometry, md_params(), 0.005);
        thermalize(e, 0.05, 5);
        attach_pair_term(e, LennardJones{}, kLammpsLjCutoff, c.box);
        e.set_integrator(make_integrator(name));
        const double E0 = e.energies().total(), K0 = e.energies().kinetic;
        double dev = 0;
        for (int s = 0; s < 1000; ++s) {
            e.step();
            dev = std::max(dev, std::abs(e.energies().total() - E0));
        }
        INFO(name << ": max |dE| = " << dev << ", K0 = " << K0);
        if (name != "gear5") CHECK(dev < 0.02 * K0);
        if (name == "velocity_verlet") e_vv = e.x()[17];
        if (name == "position_verlet") e_pv = e.x()[17];
    }
    CHECK(e_pv == Approx(e_vv).epsilon(1e-9));  // the same method in exact arithmetic
}
