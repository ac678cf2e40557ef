#pragma once
/// \file VolterraSolver.hpp
/// Solvers for the discrete first-kind convolution equations of Schemes.hpp:
/// a dense start for w_1..w_s, then the lower-triangular Toeplitz system
///     Sum_{l=s+1}^{i} omega_{i-l} w_l = b_i ,  i = s+1..N,
/// either by forward substitution (O(N^2)) or by the FFT-blocked divide and
/// conquer of Hairer, Lubich and Schlichte (SIAM J. Sci. Stat. Comput. 6, 1985):
/// solve the first half, subtract its convolution with omega from the second
/// half by one FFT, recurse (O(N log^2 N)).  Several right-hand sides share the
/// weights and are solved together.
#include <cstddef>
#include <vector>

#include "brittle/kromm/Schemes.hpp"

namespace brittle::kromm {

enum class Algorithm {
    automatic,  ///< direct for N <= kFastThreshold, fast above
    direct,     ///< forward substitution, O(N^2)
    fast,       ///< FFT-blocked divide and conquer, O(N log^2 N)
    count
};
inline constexpr std::size_t kFastThreshold = 1024;  ///< steps; crossover measured in bench/kromm (docs/results/kromm.md)

/// Lower-triangular Toeplitz solve in place: on entry columns[c][i] = b_i,
/// i = 0..n-1; on exit the solution of Sum_{j<=i} omega[i-j] x_j = b_i.
/// Throws brittle::NumericalError if omega[0] == 0 or a result is not finite.
void solve_toeplitz_direct(const std::vector<double>& omega, std::vector<std::vector<double>>& columns);
void solve_toeplitz_fast(const std::vector<double>& omega, std::vector<std::vector<double>>& columns);

/// The discrete solution of one equation set on T_i = i h, i = 0..N.
/// g[c][i] = g_c(T_i) for i = 0..N (g[c][0] is not used), front[c] = w_c(0+).
/// Returns w[c][l], l = 0..N: w[c][0] = front value where the rule uses it
/// (else NaN), w[c][l] at T = (l - 1 + theta) h for l >= 1.
std::vector<std::vector<double>> solve_convolution(const Kernel& kernel, const ProductRule& rule, double h,
                                                   std::size_t N, const std::vector<std::vector<double>>& g,
                                                   const std::vector<double>& front, Algorithm algorithm);

}  // namespace brittle::kromm
