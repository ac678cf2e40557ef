#pragma once
// The contact candidates of a lattice Engine (private to brittle::lattice): for each
// particle, the never-linked particles within the contact distance plus a skin, found with
// a cell list (CSR), and the distance travelled since, which decides when to rebuild.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice {

class LinkForce;

class ContactList {
public:
    /// An empty list for n particles; `on`: contacts are part of the lattice (lattice.contacts),
    /// `skin` the list's skin [l_c], `period_x` the lateral period (0: none).
    ContactList(std::size_t n, bool on, double skin, double period_x);

    bool on() const { return on_; }
    /// Rebuilds the list if contacts are on and a particle may have moved half the skin.
    void update(const ParticleState& s, const LinkForce& links, int threads) {
        if (on_ && 2.0 * travel_ >= skin_) rebuild(s, links, threads);
    }
    /// The candidates of every live particle at the current positions, the linked partners left out.
    void rebuild(const ParticleState& s, const LinkForce& links, int threads);
    /// The fastest particle moved `d` [l_c] since the last rebuild.
    void add_travel(double d) { travel_ += d; }
    /// Forces a rebuild at the next update (a particle was removed).
    void invalidate() { travel_ = std::numeric_limits<double>::infinity(); }

    const std::vector<std::int64_t>& start() const { return start_; }
    const std::vector<std::int32_t>& partners() const { return j_; }
    /// The particles with at least one candidate, ascending (the force loop visits only these).
    const std::vector<std::int32_t>& owners() const { return owners_; }
    double travel() const { return travel_; }
    int rebuilds() const { return rebuilds_; }
    /// Candidates closer than the contact distance, each pair once.
    std::size_t active(const ParticleState& s, const LinkForce& links) const;

    /// Replaces the list by one saved with a checkpoint.
    void restore(std::vector<std::int64_t> start, std::vector<std::int32_t> j, double travel, int rebuilds) {
        start_ = std::move(start);
        j_ = std::move(j);
        travel_ = travel;
        rebuilds_ = rebuilds;
        index_owners();
    }
    /// Its part of a checkpoint (Engine::State::Contacts), and back.
    Engine::State::Contacts save() const { return {start_, j_, travel_, rebuilds_}; }
    void load(const Engine::State::Contacts& s) { restore(s.start, s.j, s.travel, static_cast<int>(s.rebuilds)); }

private:
    void index_owners();  ///< owners_ from start_

    bool on_;
    double skin_;
    double period_x_, inv_period_x_;
    std::vector<std::int64_t> start_;
    std::vector<std::int32_t> j_;
    std::vector<std::int32_t> owners_;
    double travel_ = 0.0;  ///< Σ max|v| δt since the last rebuild
    int rebuilds_ = 0;
};

}  // namespace brittle::lattice
