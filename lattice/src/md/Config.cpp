// md: the [md] scene table, one MdConfig for every MD run.
#include "brittle/lattice/md/Config.hpp"

#include <utility>

#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/md/Thermostat.hpp"

namespace brittle::lattice::md {
namespace {
constexpr auto kPotentials = schema::choices<PotentialKind>(
    {{"lennard_jones", PotentialKind::lennard_jones}, {"morse", PotentialKind::morse}, {"born_mayer", PotentialKind::born_mayer}});
constexpr auto kUnits = schema::choices<UnitSystem>({{"reduced", UnitSystem::reduced}, {"tungsten", UnitSystem::tungsten}});
}  // namespace

std::string_view potential_name(PotentialKind kind) { return kPotentials.name(kind); }
std::string_view units_name(UnitSystem units) { return kUnits.name(units); }

PairPotential MdConfig::pair_potential() const {
    switch (potential) {
        case PotentialKind::lennard_jones: return LennardJones{epsilon, r0};
        case PotentialKind::morse: return Morse{epsilon, r0, morse_alpha};
        case PotentialKind::born_mayer: return BornMayer{born_mayer_A, born_mayer_B};
        case PotentialKind::count: break;
    }
    throw Error("md: unknown potential kind");
}

std::unique_ptr<Integrator> MdConfig::make_integrator() const {
    auto inner = md::make_integrator(integrator);
    if (!thermostat) return inner;
    return std::make_unique<NoseHoover>(std::move(inner), T0, coupling_rate);
}

Guards MdConfig::guards(Guards base) const {
    base.allow_unstable = run_anyway;
    if (thermostat) base.check_energy = false;  // E is not conserved under a thermostat
    return base;
}

const MdPreset* MdConfig::preset() const { return tungsten() ? &kTungsten : nullptr; }

void describe(schema::Visitor& v, MdConfig& c, const MdKeys& keys) {
    if (keys.potential) {
        v.choice("md.potential", c.potential, kPotentials, "pair potential (2.5), (2.6), (2.7)");
        v.number("md.epsilon", c.epsilon, Range::positive(), "eps", "well depth (LJ, Morse)");
        v.number("md.r0", c.r0, Range::positive(), "r0", "equilibrium distance (LJ, Morse)");
        v.number("md.morse_alpha", c.morse_alpha, Range::positive(), "-", "alpha_M of (2.6)");
        v.number("md.born_mayer_A", c.born_mayer_A, Range::positive(), "eps", "A_b of (2.7)");
        v.number("md.born_mayer_B", c.born_mayer_B, Range::positive(), "1/r0", "B_b of (2.7)");
    }
    v.number("md.cutoff", c.cutoff, keys.cutoff, "r0", "pair cutoff, energy shifted to 0 there");
    v.number("md.skin", c.skin, Range::non_negative(), "r0", "Verlet-list skin");
    v.choice("md.integrator", c.integrator, integrator_choices(), "time integrator");
    v.number("integrator.dt", c.dt, keys.dt, "t0", "time step");
    v.boolean("md.run_anyway", c.run_anyway, "run beyond the integrator's linear stability bound");
    v.boolean("md.thermostat", c.thermostat, "Nose-Hoover thermostat (2.18) around the integrator");
    v.number("md.T0", c.T0, Range::positive(), "eps/kB", "thermostat set point");
    v.number("md.coupling_rate", c.coupling_rate, Range::positive(), "1/t0", "coupling rate of (2.18b)");
    v.choice("md.units", c.units, kUnits, "SI conversion preset of the outputs");
}

void describe(schema::Visitor& v, MdConfig& c) { describe(v, c, MdKeys{}); }

MdConfig read_md_config(Scene& s, MdConfig c, const MdKeys& keys) {
    schema::SceneReader r(s);
    describe(r, c, keys);
    return c;
}

nlohmann::json md_config_json(const MdConfig& c) {
    return {{"potential", potential_name(c.potential)}, {"cutoff", c.cutoff},         {"skin", c.skin},
            {"integrator", integrator_name(c.integrator)}, {"dt", c.dt},              {"run_anyway", c.run_anyway},
            {"thermostat", c.thermostat},               {"T0", c.T0},                 {"coupling_rate", c.coupling_rate},
            {"units", units_name(c.units)}};
}

}  // namespace brittle::lattice::md
