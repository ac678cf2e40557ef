// md: the [md] scene table, one MdConfig for every MD run.
#include "brittle/lattice/md/Config.hpp"

#include <array>
#include <utility>

#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/md/Thermostat.hpp"

namespace brittle::lattice::md {
namespace {

/// The scene names of an enum's values, in the enum's order.
template <class E, std::size_t N> struct Choices {
    std::array<std::string_view, N> names;
    std::string_view name(E v) const { return names[static_cast<std::size_t>(v)]; }
    std::vector<std::string> list() const { return {names.begin(), names.end()}; }
    E value(std::string_view n) const {
        for (std::size_t k = 0; k < N; ++k)
            if (names[k] == n) return static_cast<E>(k);
        throw Error("md: no choice '" + std::string(n) + "'");  // Scene::string checked it against list()
    }
};
constexpr Choices<PotentialKind, 3> kPotentials{{"lennard_jones", "morse", "born_mayer"}};
constexpr Choices<UnitSystem, 2> kUnits{{"reduced", "tungsten"}};

/// A choice key: the scene's string checked against the names, mapped to the enum.
template <class E, std::size_t N> E choice(Scene& s, std::string_view key, E fallback, const Choices<E, N>& c) {
    return c.value(s.string(key, std::string(c.name(fallback)), c.list()));
}
IntegratorKind integrator_choice(Scene& s, std::string_view key, IntegratorKind fallback) {
    return integrator_kind(s.string(key, std::string(integrator_name(fallback)), integrator_names()));
}

}  // namespace

std::string_view potential_name(PotentialKind kind) { return kPotentials.name(kind); }
std::string_view units_name(UnitSystem units) { return kUnits.name(units); }

PairPotential MdConfig::pair_potential() const {
    switch (potential) {
        case PotentialKind::lennard_jones: return LennardJones{epsilon, r0};
        case PotentialKind::morse: return Morse{epsilon, r0, morse_alpha};
        case PotentialKind::born_mayer: return BornMayer{born_mayer_A, born_mayer_B};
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

MdConfig read_md_config(Scene& s, MdConfig c, const MdKeys& keys) {
    if (keys.potential) {
        c.potential = choice(s, "md.potential", c.potential, kPotentials);
        c.epsilon = s.number("md.epsilon", c.epsilon, Range::positive(), "eps");
        c.r0 = s.number("md.r0", c.r0, Range::positive(), "r0");
        c.morse_alpha = s.number("md.morse_alpha", c.morse_alpha, Range::positive(), "-");
        c.born_mayer_A = s.number("md.born_mayer_A", c.born_mayer_A, Range::positive(), "eps");
        c.born_mayer_B = s.number("md.born_mayer_B", c.born_mayer_B, Range::positive(), "1/r0");
    }
    c.cutoff = s.number("md.cutoff", c.cutoff, keys.cutoff, "r0");
    c.skin = s.number("md.skin", c.skin, Range::non_negative(), "r0");
    c.integrator = integrator_choice(s, "md.integrator", c.integrator);
    c.dt = s.number("integrator.dt", c.dt, keys.dt, "t0");
    c.run_anyway = s.boolean("md.run_anyway", c.run_anyway);
    c.thermostat = s.boolean("md.thermostat", c.thermostat);
    c.T0 = s.number("md.T0", c.T0, Range::positive(), "eps/kB");
    c.coupling_rate = s.number("md.coupling_rate", c.coupling_rate, Range::positive(), "1/t0");
    c.units = choice(s, "md.units", c.units, kUnits);
    return c;
}

void hash_md_config(ByteWriter& w, const MdConfig& c) {
    w.str(potential_name(c.potential));
    for (double v : {c.epsilon, c.r0, c.morse_alpha, c.born_mayer_A, c.born_mayer_B, c.cutoff, c.skin}) w.f64(v);
    w.str(integrator_name(c.integrator));
    w.f64(c.dt);
    w.u8(c.run_anyway);
    w.u8(c.thermostat);
    w.f64(c.T0);
    w.f64(c.coupling_rate);
    w.str(units_name(c.units));
}

nlohmann::json md_config_json(const MdConfig& c) {
    return {{"potential", potential_name(c.potential)}, {"cutoff", c.cutoff},         {"skin", c.skin},
            {"integrator", integrator_name(c.integrator)}, {"dt", c.dt},              {"run_anyway", c.run_anyway},
            {"thermostat", c.thermostat},               {"T0", c.T0},                 {"coupling_rate", c.coupling_rate},
            {"units", units_name(c.units)}};
}

}  // namespace brittle::lattice::md
