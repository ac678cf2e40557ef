#pragma once
/// \file md/Temperature.hpp
/// Temperature fields of §2.1.3 (2.13–2.14, Fig. 2.2) and the Maxwell–Boltzmann test (Fig. 3.5).
/// Atom i's averaging area is the disc of radius R_av around it; the velocity of correlative
/// motion is the mean velocity over the disc, v̄ = ⟨v⟩ (2.14), the vibrational velocity
/// v − v̄, and the instantaneous kinetic temperature of the disc (2.13)
///   k_B T_i = Σ_{j in disc} m_j |v_j − v̄|² / (2 N_i)          (2D; k_B = 1 reduced).
/// TemperatureField samples it at chosen steps and averages in time.
#include <cstddef>
#include <vector>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/md/Box.hpp"

namespace brittle::lattice::md {

class TemperatureField {
public:
    /// R_av [r0] > 0.  `box`: minimum image for periodic rectangular cells (an oblique
    /// periodic cell is refused); default: no periodicity.
    explicit TemperatureField(double radius, const Box& box = Box{});
    /// Adds the instantaneous field of the engine's current state (atoms with inv_mass 0 are
    /// left out of every disc and get T = 0).
    void sample(const Engine& e);
    /// The field of the last sample [ε/k_B].
    const std::vector<double>& last() const { return last_; }
    /// Time average over the samples so far [ε/k_B] (empty before the first sample).
    std::vector<double> mean() const;
    int samples() const { return samples_; }
    double radius() const { return R_; }
    void reset();

private:
    double R_;
    Box box_;
    int samples_ = 0;
    std::vector<double> sum_, last_;
};

/// χ² test of the Maxwell–Boltzmann hypothesis for 2D vibrational velocities (Fig. 3.5): the
/// speeds |v − v̄| (v̄ the sample mean) against the 2D Maxwell–Boltzmann (Rayleigh) law
/// F(v) = 1 − exp(−m v²/(2 k_B T)), T estimated from the sample, `bins` cells of equal
/// probability, dof = bins − 2; p-value from GSL (gsl_cdf_chisq_Q).
struct MaxwellBoltzmannTest {
    std::size_t samples = 0;
    double temperature = 0;  ///< estimated k_B T / m·m [ε/k_B] (m = 1)
    double chi2 = 0;
    int dof = 0;
    double p_value = 0;
    bool consistent = false;  ///< p ≥ 1 − level (not rejected at the level)
};
/// Needs at least 5 expected counts per bin (samples ≥ 5·bins); Error otherwise.
MaxwellBoltzmannTest maxwell_boltzmann_test(const std::vector<double>& vx, const std::vector<double>& vy,
                                            int bins = 20, double level = 0.95);

}  // namespace brittle::lattice::md
