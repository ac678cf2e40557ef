#pragma once
// The rupture updater of a lattice Engine (private to brittle::lattice): applies the breaks
// the force loops recorded, in link order, books the energy each link held when it broke,
// and keeps the log of broken links.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "LinkForce.hpp"

namespace brittle::lattice {

class LinkRupture {
public:
    /// Breaks every link that `links`' last force loop found at or past its rupture length
    /// and is still intact, booking law.rupture_energy at the current positions of `s`.
    template <class Law>
    void apply(const Law& law, LinkForce& links, const ParticleState& s) {
        std::size_t total = 0;
        for (auto& v : links.new_breaks()) total += v.size();
        if (total == 0) return;
        std::vector<std::int32_t> all;
        all.reserve(total);
        for (auto& v : links.new_breaks()) {
            all.insert(all.end(), v.begin(), v.end());
            v.clear();
        }
        std::sort(all.begin(), all.end());
        for (std::int32_t l : all) {
            if (links.link_state()[l] != LinkState::intact) continue;
            const std::int32_t a = links.link_i()[l], b = links.link_j()[l];
            const double dx = links.image_dx(s.x[b] - s.x[a]), dy = s.y[b] - s.y[a];
            energy_ += law.rupture_energy(std::sqrt(dx * dx + dy * dy), links.link_r0()[l], links.link_k()[l]);
            links.mark_broken(l);
            log_.push_back(l);
        }
    }

    /// Links broken so far, in the order of breaking (sorted within a step).
    const std::vector<std::int32_t>& log() const { return log_; }
    /// Σ V of the links at the step they broke [reduced energy].
    double energy() const { return energy_; }
    /// Replaces log and energy by those saved with a checkpoint.
    void restore(std::vector<std::int32_t> log, double energy) {
        log_ = std::move(log);
        energy_ = energy;
    }
    /// Its part of a checkpoint (Engine::State::Rupture), and back.
    Engine::State::Rupture save() const { return {log_, energy_}; }
    void load(const Engine::State::Rupture& s) { restore(s.log, s.energy); }

private:
    std::vector<std::int32_t> log_;
    double energy_ = 0.0;
};

}  // namespace brittle::lattice
