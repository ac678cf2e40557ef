// md integrators: the force evaluations each declares per step (counted), and the history a
// multistep integrator carries through a checkpoint (save/load): a run restored from its
// saved state and history continues bit for bit, with and without the Nosé–Hoover thermostat.
#include <catch2/catch.hpp>

#include <cstring>
#include <memory>
#include <string>

#include "brittle/common/Error.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/md/Checkpoint.hpp"
#include "brittle/lattice/md/Integrators.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"
#include "brittle/lattice/md/Thermostat.hpp"

using namespace brittle::lattice;
using namespace brittle::lattice::md;

namespace {

/// Test-only force term that adds nothing and counts the engine's force evaluations.
class Counter final : public ForceTerm {
public:
    const char* name() const override { return "test.counter"; }
    void add_forces(const Engine&, std::span<double>, std::span<double>) override { ++calls; }
    double energy(const Engine&) const override { return 0.0; }
    void visit_pairs(const Engine&, const std::function<void(const PairView&)>&) const override {}
    void add_frequency_rows(const Engine&, std::vector<double>&) const override {}
    long calls = 0;
};

/// A periodic 12 × 12 LJ crystal at T = 0.3 (the Verlet list is rebuilt now and then).
struct LjRun {
    std::unique_ptr<Engine> e;
    std::shared_ptr<PairTerm> pair;
    explicit LjRun(std::unique_ptr<Integrator> integ) {
        auto cr = triangular_crystal(12, 12, 1.0, true, true);
        e = std::make_unique<Engine>(cr.geometry, md_params(), 0.005);
        thermalize(*e, 0.3, 7);
        pair = attach_pair_term(*e, LennardJones{}, kLammpsLjCutoff, cr.box);
        e->set_integrator(std::move(integ));
        Guards g;
        g.check_energy = false;  // the thermostat does not conserve E
        e->set_guards(g);
    }
};

/// The integrator of that name, in a Nosé–Hoover decorator when `thermostat` (T0 = 0.4, above the start).
std::unique_ptr<Integrator> integrator(const std::string& name, bool thermostat) {
    auto inner = make_integrator(name);
    if (!thermostat) return inner;
    return std::make_unique<NoseHoover>(std::move(inner), 0.4, 2.0);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("md integrators: force_evaluations_per_step is the number of force evaluations one step makes", "[md]") {
    // counted over 20 steps after the first (Gear5 spends 6 more at a start; under the thermostat,
    // which changes the velocities between its steps, it restarts every step: 7 per step there)
    for (const auto& name : integrator_names())
        for (bool thermostat : {false, true}) {
            INFO(name << (thermostat ? " in Nose-Hoover" : ""));
            LjRun c(integrator(name, thermostat));
            auto counter = std::make_shared<Counter>();
            c.e->add_force_term(counter);
            c.e->compute_forces();
            c.e->step();
            const long before = counter->calls;
            for (int s = 0; s < 20; ++s) c.e->step();
            const long restarts = (thermostat && name == "gear5") ? 20L * Gear5::kRestartEvaluations : 0L;
            CHECK(counter->calls - before == 20L * c.e->integrator().force_evaluations_per_step() + restarts);
        }
    CHECK(make_integrator("odeint_mclachlan_sb3a")->force_evaluations_per_step() == 6);
}

TEST_CASE("md integrators: a run restored from a saved state, pair list and integrator history continues bit for bit", "[md]") {
    // one engine runs 2 × 150 steps; a second one, built fresh, takes the first one's state, list
    // and integrator history after 150 and runs the rest: the same positions and velocities, bit
    // for bit.  Without the history a multistep integrator restarts and the bits differ (the
    // comparison can fail).
    constexpr int kHalf = 150;
    for (const auto& name : integrator_names())
        for (bool thermostat : {false, true}) {
            INFO(name << (thermostat ? " in Nose-Hoover" : ""));
            LjRun a(integrator(name, thermostat));
            for (int s = 0; s < kHalf; ++s) a.e->step();
            const Engine::State mid = a.e->export_state();
            const std::string list = encode_pair_list(*a.pair), history = encode_integrator(*a.e);
            const int rebuilds_mid = a.pair->list().rebuilds();
            for (int s = 0; s < kHalf; ++s) a.e->step();
            REQUIRE(a.pair->list().rebuilds() > rebuilds_mid);  // the restored list is rebuilt on the way
            auto resumed = [&](bool with_history) {
                LjRun b(integrator(name, thermostat));
                b.e->import_state(mid);
                restore_pair_list(*b.pair, list, "test");
                if (with_history) restore_integrator(b.e->integrator(), history, "test");
                for (int s = 0; s < kHalf; ++s) b.e->step();
                return b;
            };
            const LjRun b = resumed(true);
            CHECK(same_bits(b.e->x(), a.e->x()));
            CHECK(same_bits(b.e->vy(), a.e->vy()));
            if (thermostat) CHECK(dynamic_cast<const NoseHoover&>(b.e->integrator()).xi() == dynamic_cast<const NoseHoover&>(a.e->integrator()).xi());
            const bool multistep = name == "position_verlet" || name == "leapfrog" || name == "beeman" || name == "gear5";
            if (multistep || thermostat) {  // the history matters: without it the run differs
                const LjRun f = resumed(false);
                CHECK_FALSE(same_bits(f.e->vx(), a.e->vx()));
            }
        }
}

TEST_CASE("md integrators: a history section of another integrator, or a truncated one, is refused", "[md]") {
    LjRun a(make_integrator("beeman"));
    for (int s = 0; s < 5; ++s) a.e->step();
    const std::string history = encode_integrator(*a.e);
    auto gear = make_integrator("gear5");
    CHECK_THROWS_WITH(restore_integrator(*gear, history, "test"), Catch::Contains("'beeman'") && Catch::Contains("'gear5'"));
    auto beeman = make_integrator("beeman");
    CHECK_THROWS_AS(restore_integrator(*beeman, history.substr(0, history.size() / 2), "test"), CheckpointError);
    CHECK_THROWS_WITH(make_integrator("rk4"), Catch::Contains("velocity_verlet") && Catch::Contains("odeint_mclachlan_sb3a"));
}

TEST_CASE("md integrators: the state's version moves on with every write of x or v, and a write restarts a history", "[md]") {
    LjRun c(make_integrator("gear5"));
    Engine& e = *c.e;
    const Engine& ce = e;
    auto counter = std::make_shared<Counter>();
    e.add_force_term(counter);
    const auto v0 = ce.state().version, p0 = ce.state().positions_version;
    e.compute_forces();
    (void)ce.x();
    (void)ce.vx();
    (void)e.energies();
    CHECK(ce.state().version == v0);  // reads and force evaluations are no writes
    (void)e.x();  // a read through a mutable engine is no write either
    (void)e.vy();
    CHECK(ce.state().version == v0);
    CHECK(ce.state().positions_version == p0);
    e.mutable_vx();
    CHECK(ce.state().version == v0 + 1);
    CHECK(ce.state().positions_version == p0);  // a velocity write leaves the positions' version
    e.mutable_y();
    CHECK(ce.state().positions_version == p0 + 1);
    e.step();  // the first step (re)starts Gear's history: 1 + kRestartEvaluations evaluations
    long before = counter->calls;
    e.step();
    CHECK(counter->calls - before == 1);  // nothing written between the steps: the history goes on
    e.mutable_vx()[3] += 0.0;  // a write that leaves the same bits still counts
    before = counter->calls;
    e.step();
    CHECK(counter->calls - before == 1 + Gear5::kRestartEvaluations);
    const std::vector<double> none(e.size(), 0.0);
    e.move_by(none, none);
    before = counter->calls;
    e.step();
    CHECK(counter->calls - before == 1 + Gear5::kRestartEvaluations);
    const Engine::State s = e.export_state();
    e.import_state(s);
    before = counter->calls;
    e.step();
    CHECK(counter->calls - before == 1 + Gear5::kRestartEvaluations);
}

TEST_CASE("md integrators: move_by moves the particles by the displacement, without touching the velocities", "[md]") {
    LjRun c(make_integrator("velocity_verlet"));
    Engine& e = *c.e;
    const Engine& ce = e;
    const std::vector<double> x0 = ce.x(), y0 = ce.y(), vx0 = ce.vx();
    std::vector<double> dx(e.size()), dy(e.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
        dx[i] = 1e-3 * static_cast<double>(i % 7);
        dy[i] = -2e-3 * static_cast<double>(i % 5);
    }
    e.move_by(dx, dy, 0.5);
    for (std::size_t i = 0; i < e.size(); i += 13) {
        CHECK(ce.x()[i] == x0[i] + 0.5 * dx[i]);  // x + h dx, rounded once per operation
        CHECK(ce.y()[i] == y0[i] + 0.5 * dy[i]);
    }
    CHECK(same_bits(ce.vx(), vx0));
    CHECK_THROWS_AS(e.move_by(std::vector<double>(3, 0.0), dy), brittle::Error);
}
