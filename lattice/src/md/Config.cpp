// md: the [md] scene table.
#include "brittle/lattice/md/Config.hpp"

#include "brittle/lattice/md/Integrators.hpp"
#include "brittle/lattice/md/Thermostat.hpp"

namespace brittle::lattice::md {

PairPotential MdConfig::pair_potential() const {
    if (potential == "morse") return Morse{epsilon, r0, morse_alpha};
    if (potential == "born_mayer") return BornMayer{born_mayer_A, born_mayer_B};
    return LennardJones{epsilon, r0};
}

std::unique_ptr<Integrator> MdConfig::make_integrator() const {
    auto inner = md::make_integrator(integrator);
    if (!thermostat) return inner;
    return std::make_unique<NoseHoover>(std::move(inner), T0, coupling_rate);
}

Guards MdConfig::guards(Guards base) const {
    base.allow_unstable = run_anyway;
    if (thermostat) base.max_energy_error = 1e300;  // E is not conserved under a thermostat
    return base;
}

const MdPreset* MdConfig::preset() const { return units == "tungsten" ? &kTungsten : nullptr; }

MdConfig read_md_config(Scene& s) {
    MdConfig c;
    c.potential = s.string("md.potential", c.potential, {"lennard_jones", "morse", "born_mayer"});
    c.epsilon = s.number("md.epsilon", c.epsilon, Range::positive(), "eps");
    c.r0 = s.number("md.r0", c.r0, Range::positive(), "r0");
    c.morse_alpha = s.number("md.morse_alpha", c.morse_alpha, Range::positive(), "-");
    c.born_mayer_A = s.number("md.born_mayer_A", c.born_mayer_A, Range::positive(), "eps");
    c.born_mayer_B = s.number("md.born_mayer_B", c.born_mayer_B, Range::positive(), "1/r0");
    c.cutoff = s.number("md.cutoff", c.cutoff, Range::positive(), "r0");
    c.skin = s.number("md.skin", c.skin, Range::non_negative(), "r0");
    c.integrator = s.string("md.integrator", c.integrator, integrator_names());
    c.dt = s.number("md.dt", c.dt, Range::positive(), "t0");
    c.run_anyway = s.boolean("md.run_anyway", c.run_anyway);
    c.thermostat = s.boolean("md.thermostat", c.thermostat);
    c.T0 = s.number("md.T0", c.thermostat ? 0.01 : 0.0, c.thermostat ? Range::positive() : Range::non_negative(), "eps/kB");
    c.coupling_rate = s.number("md.coupling_rate", c.coupling_rate, Range::positive(), "1/t0");
    c.units = s.string("md.units", c.units, {"reduced", "tungsten"});
    return c;
}

}  // namespace brittle::lattice::md
