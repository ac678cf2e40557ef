#pragma once
// The x separation of a pair as the force loops take it: as it is, or its minimum image on a
// lattice periodic in x.  In an anonymous namespace on purpose: every translation unit that
// includes it (each kernel path's, and LinkForce.cpp's) gets its own internal copy, so no
// copy compiled for a wide instruction set can be picked by the linker for another.
namespace brittle::lattice::kernels {
namespace {

/// 1.5 · 2^52: adding and subtracting it rounds a double |t| < 2^51 to the nearest integer
/// (IEEE 754 round-to-nearest; no library call, so the loop still vectorizes).
constexpr double kRoundShift = 6755399441055744.0;

/// x separation of a non-periodic lattice: the branch vector as it is.
struct NoImage {
    double operator()(double dx) const { return dx; }
};
/// PB2 (docs/equations/lattice_periodic.md): the minimum image dx − L nint(dx/L) of an x
/// separation on a lattice of period L; exact for |dx/L| < 2^51.
struct MinImage {
    double L, inv_L;
    double operator()(double dx) const {
        const double t = dx * inv_L;  // (t + s) − s is not folded to t without -ffast-math
        return dx - L * ((t + kRoundShift) - kRoundShift);
    }
};

}  // namespace
}  // namespace brittle::lattice::kernels
