// md: Nosé–Hoover thermostat (2.18)–(2.19) as an Integrator decorator.
#include "brittle/lattice/md/Thermostat.hpp"

#include <cmath>
#include <string>

#include "brittle/common/Error.hpp"
#include "brittle/lattice/Checkpoint.hpp"

namespace brittle::lattice::md {

double kinetic_temperature(const Engine& e) {
    double s = 0.0;
    std::size_t n = 0;
    const auto& im = e.inv_mass();
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (im[i] == 0.0 || e.removed(i)) continue;
        s += (e.vx()[i] * e.vx()[i] + e.vy()[i] * e.vy()[i]) / im[i];
        ++n;
    }
    return n ? s / (2.0 * static_cast<double>(n)) : 0.0;
}

NoseHoover::NoseHoover(std::unique_ptr<Integrator> inner, double T0, double rate)
    : inner_(std::move(inner)), T0_(T0), rate_(rate) {
    if (!inner_) throw Error("md: NoseHoover needs an inner integrator");
    if (!(T0 > 0.0) || !(rate > 0.0)) throw Error("md: NoseHoover needs T0 > 0 and a coupling rate > 0");
}

void NoseHoover::set_set_point(double T0) {
    if (!(T0 > 0.0)) throw Error("md: NoseHoover set point must be > 0, got " + std::to_string(T0));
    T0_ = T0;
}

void NoseHoover::half(Engine& e, double h) {
    const double q = std::exp(-0.5 * xi_ * h);
    if (q == 1.0) return;  // nothing to scale: the velocities are not written (the inner history stays current)
    const auto& im = e.inv_mass();
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (im[i] == 0.0) continue;
        e.mutable_vx()[i] *= q;
        e.mutable_vy()[i] *= q;
    }
}

void NoseHoover::step(Engine& e, Driver* driver) {
    const double h = e.dt(), w2 = rate_ * rate_;
    xi_ += 0.5 * h * w2 * (kinetic_temperature(e) / T0_ - 1.0);  // ξ_{n} → ξ_{n+1/2}
    xi_int_ += h * xi_;
    half(e, h);
    inner_->step(e, driver);
    half(e, h);
    e.refresh_max_speed();  // the guards' max |v| after the scaling
    xi_ += 0.5 * h * w2 * (kinetic_temperature(e) / T0_ - 1.0);  // ξ_{n+1/2} → ξ_{n+1}
}

void NoseHoover::save(const ParticleState& s, ByteWriter& w) const {
    for (double v : {xi_, xi_int_, T0_}) w.f64(v);
    w.str(inner_->name());
    inner_->save(s, w);
}

void NoseHoover::load(ByteReader& r) {
    xi_ = r.f64();
    xi_int_ = r.f64();
    T0_ = r.f64();
    const std::string inner = r.str();
    if (inner != inner_->name())
        throw CheckpointError("md: a Nosé–Hoover history around '" + inner + "', this run's thermostat wraps '" + inner_->name() + "'");
    inner_->load(r);
}

double NoseHoover::extended_energy(const Engine& e) const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < e.size(); ++i) n += e.inv_mass()[i] != 0.0 && !e.removed(i);
    return e.energies().total() + 2.0 * static_cast<double>(n) * T0_ * (xi_int_ + xi_ * xi_ / (2.0 * rate_ * rate_));
}

}  // namespace brittle::lattice::md
