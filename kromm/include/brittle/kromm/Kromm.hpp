#pragma once
/// \file Kromm.hpp
/// Kromm's (1948) elastic solution for a cylindrical cavity of radius a whose wall
/// moves outward at constant velocity a_dot from t = 0 (monograph, Appendix B),
/// solved as the first-kind Volterra convolution equations (B13)/(B17).
///
/// Units (dimensionless, eq. B4): r/a, t C_L/a (t measured from the start of the
/// wall motion; the front reaches r at t = r/a - 1), u C_L/(a a_dot), v/a_dot,
/// stresses in rho C_L a_dot (tension positive).  Note rho C_L a_dot =
/// E_e a_dot / ((1 - nu_e^2) C_L) (Appendix A, A3).
#include <cstddef>
#include <string>
#include <vector>

#include "brittle/kromm/VolterraSolver.hpp"

namespace brittle::kromm {

/// How the 2-D problem is read (Appendix A, A3a/A3b).
enum class Formulation { plane_strain, plane_stress, count };

/// The elastic medium.  Only the 2-D Poisson ratio nu_e enters the
/// dimensionless solution: plane strain nu_e = nu/(1-nu) (A3a), plane stress
/// nu_e = nu (A3b).
struct Medium {
    Formulation formulation = Formulation::plane_strain;
    double nu = 0.25;  ///< Poisson ratio: of the 3-D solid (plane strain) or of the plate (plane stress); in (-1, 1/2)

    /// nu_e; throws brittle::ConfigError (key "nu") if nu is outside (-1, 1/2).
    double nu_2d() const;
    /// A medium given directly by its 2-D ("apparent") Poisson ratio nu_e in (-1, 1)
    /// (e.g. a 2-D lattice with nu_e = 1/3): stored as plane stress with nu = nu_e.
    /// Values of nu_e in [1/2, 1) are represented as plane strain.
    static Medium two_dimensional(double nu_e);
};

/// The four fields of the solution.
enum class Field { displacement, velocity, sigma_r, sigma_theta };

/// Values just behind the wave front at r (the initial-value theorem on
/// (B5)/(B17); kromm_penetration.md "Wave-front jumps"): v = (a/r)^{1/2},
/// sigma_r = -(a/r)^{1/2}, sigma_theta = nu_e sigma_r, u = 0; arrival t = r - 1.
struct FrontJump {
    double t_arrival = 0.0;    ///< t C_L/a
    double u = 0.0;            ///< u C_L/(a a_dot)
    double v = 0.0;            ///< v/a_dot
    double sigma_r = 0.0;      ///< sigma_r/(rho C_L a_dot)
    double sigma_theta = 0.0;  ///< sigma_theta/(rho C_L a_dot)
};
FrontJump front_jump(const Medium& medium, double r_over_a);

struct SolveOptions {
    std::string scheme = "trapezoid";  ///< a name from schemes() (Schemes.hpp)
    double step = 0.01;                ///< time step h in a/C_L, in (0, 1]
    double t_end = 10.0;               ///< last time t C_L/a (from the start of the wall motion)
    Algorithm algorithm = Algorithm::automatic;
    bool allow_inconsistent = false;   ///< admit the pointwise (naive) rules; they then warn
    bool estimate_error = true;        ///< also solve with step 2h and estimate the error (Richardson)
};

/// The solution at one radius on the scheme's node times (t >= r - 1).  Element 0 is
/// the wave front itself, t = r - 1, holding the exact jump values (front_jump); the
/// nodes follow at t = r - 1 + (l - 1 + theta) h, l = 1..N (theta = 1/2 for the
/// midpoint readings, 1 otherwise).
struct Series {
    double r_over_a = 1.0;
    std::vector<double> t;            ///< t C_L/a
    std::vector<double> u;            ///< u C_L/(a a_dot)
    std::vector<double> v;            ///< v/a_dot
    std::vector<double> sigma_r;      ///< sigma_r/(rho C_L a_dot)
    std::vector<double> sigma_theta;  ///< sigma_theta/(rho C_L a_dot)

    const std::vector<double>& field(Field f) const;
    /// Linear interpolation between nodes; 0 before the front arrives (t < r - 1);
    /// throws std::out_of_range past the last node.
    double at(Field f, double t) const;
};

struct Solution {
    std::string scheme;
    double order = 0.0;           ///< declared order of the scheme
    double step = 0.0;
    Algorithm algorithm = Algorithm::direct;  ///< the one actually used
    std::vector<Series> series;   ///< one per requested radius, in the given order
    double error_estimate = -1.0; ///< max over fields/radii of |w_h - w_2h|/(2^p - 1) (stresses in rho C_L a_dot); -1 if not estimated
    std::vector<std::string> warnings;
};

/// Solves (B13) for u and v and (B17) for sigma_r, sigma_theta at every radius
/// (each >= 1).  Bad input throws one brittle::ConfigError (file
/// "brittle::kromm::solve", line 0) naming the key: "r_over_a" (r < 1), "nu",
/// "step" (not in (0, 1]), "t_end" (before a front arrival), "scheme" (unknown name).  A
/// pointwise rule asked for without allow_inconsistent throws
/// brittle::ValidityError; with it, the solution carries a warning.
Solution solve(const Medium& medium, const std::vector<double>& radii, const SolveOptions& options);

/// Right-hand side g(T) of the convolution equation for a field at radius r, as
/// a function of retarded time T = t - (r - 1) >= 0 (B11, B17/B18 and the velocity
/// form).  The matching front value w(0+) = lim g/sqrt(2T) is front_jump().
double rhs(const Medium& medium, Field f, double r_over_a, double T);

}  // namespace brittle::kromm
