// md: Parrinello–Rahman and Li–Johnson variable-cell dynamics (Appendix C, C1–C7).
#include "brittle/lattice/md/VariableCell.hpp"

#include <cmath>

#include "brittle/common/Error.hpp"

namespace brittle::lattice::md {
namespace {

/// 2×2 matrix, row-major: {m00, m01, m10, m11}.
struct M2 {
    double a, b, c, d;
    M2 operator*(const M2& o) const { return {a * o.a + b * o.c, a * o.b + b * o.d, c * o.a + d * o.c, c * o.b + d * o.d}; }
    M2 operator+(const M2& o) const { return {a + o.a, b + o.b, c + o.c, d + o.d}; }
    M2 operator*(double s) const { return {a * s, b * s, c * s, d * s}; }
    M2 t() const { return {a, c, b, d}; }
    double det() const { return a * d - b * c; }
    M2 inv() const {
        const double id = 1.0 / det();
        return {d * id, -b * id, -c * id, a * id};
    }
};
/// h from a Box: columns a, b.
M2 mat(const Box& b) { return {b.ax, b.bx, b.ay, b.by}; }
void to_box(const M2& h, Box& b) {
    b.ax = h.a;
    b.bx = h.b;
    b.ay = h.c;
    b.by = h.d;
}
M2 mat(const std::array<double, 4>& hd) { return {hd[0], hd[2], hd[1], hd[3]}; }
std::array<double, 4> arr(const M2& m) { return {m.a, m.c, m.b, m.d}; }

}  // namespace

CellStrain cell_strain(const Box& h0, const Box& h) {
    const M2 F = mat(h) * mat(h0).inv();
    CellStrain s;
    s.rotation = std::atan2(F.c - F.b, F.a + F.d);
    const double cr = std::cos(s.rotation), sr = std::sin(s.rotation);
    const M2 Rt{cr, sr, -sr, cr};
    const M2 U = Rt * F;
    s.areal = F.det() - 1.0;
    s.shear = std::sqrt(0.25 * (U.a - U.d) * (U.a - U.d) + 0.25 * (U.b + U.c) * (U.b + U.c));
    return s;
}

VariableCell::VariableCell(std::shared_ptr<PairTerm> pair, CellDynamics kind, double W, double p_external)
    : pair_(std::move(pair)), kind_(kind), W_(W), p_(p_external) {
    if (!pair_) throw Error("md: VariableCell needs the engine's pair term");
    if (!(W > 0.0)) throw Error("md: VariableCell needs a cell mass W > 0");
    if (!pair_->box().periodic_a || !pair_->box().periodic_b) throw Error("md: VariableCell needs a cell periodic on both axes");
}

std::array<double, 3> VariableCell::pressure(const Engine& e) const {
    const auto w = pair_->virial(e);
    double kxx = 0, kyy = 0, kxy = 0;
    const auto& im = e.inv_mass();
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (im[i] == 0.0) continue;
        const double m = 1.0 / im[i];
        kxx += m * e.vx()[i] * e.vx()[i];
        kyy += m * e.vy()[i] * e.vy()[i];
        kxy += m * e.vx()[i] * e.vy()[i];
    }
    const double omega = std::abs(pair_->box().area());
    return {(kxx + w[0]) / omega, (kyy + w[1]) / omega, (kxy + w[2]) / omega};
}

void VariableCell::kick_cell(const Engine& e, double dt) {
    const auto pi = pressure(e);
    const M2 h = mat(pair_->box());
    const double omega = std::abs(h.det());
    const M2 imb{pi[0] - p_, pi[2], pi[2], pi[1] - p_};  // π − p_e 1
    if (kind_ == CellDynamics::parrinello_rahman) {
        // (C2): W ḧ = (π − p_e 1) σ, σ = Ω h^{−T}
        const M2 acc = imb * h.inv().t() * (omega / W_);
        hd_ = arr(mat(hd_) + acc * dt);
    } else {
        // Li–Johnson (C6–C7 as reconstructed): W L̇ = (2Ω / tr(h hᵀ)) (π − p_e 1), L symmetric,
        // ḣ = L h.  The factor 2Ω/tr(hhᵀ) (= 1 for a square cell) gives the cell the PR cell's
        // inertia for a square h, without PR's dependence on the cell's shape
        const double q = 2.0 * omega / (h.a * h.a + h.b * h.b + h.c * h.c + h.d * h.d);
        L_[0] += dt * q * imb.a / W_;
        L_[1] += dt * q * imb.d / W_;
        L_[2] += dt * q * imb.b / W_;
        const M2 L{L_[0], L_[2], L_[2], L_[1]};
        hd_ = arr(L * h);
    }
}

void VariableCell::kick_particles(Engine& e, double dt) {
    // (C1): s̈ = h⁻¹ F/m − G⁻¹ Ġ ṡ, G = hᵀh, Ġ = ḣᵀh + hᵀḣ (explicit in ṡ)
    const M2 h = mat(pair_->box()), hd = mat(hd_);
    const M2 hi = h.inv();
    const M2 G = h.t() * h, Gd = hd.t() * h + h.t() * hd;
    const M2 C = G.inv() * Gd;
    const auto& im = e.inv_mass();
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (im[i] == 0.0) continue;
        const double fx = e.fx()[i] * im[i], fy = e.fy()[i] * im[i];
        const double ax = hi.a * fx + hi.b * fy - (C.a * ux_[i] + C.b * uy_[i]);
        const double ay = hi.c * fx + hi.d * fy - (C.c * ux_[i] + C.d * uy_[i]);
        ux_[i] += dt * ax;
        uy_[i] += dt * ay;
    }
}

void VariableCell::step(Engine& e, Driver* driver) {
    const std::size_t n = e.size();
    const double dt = e.dt();
    // scaled coordinates from the engine (r = h s, v = h ṡ): no history to go stale
    Box box = pair_->box();
    M2 h = mat(box);
    M2 hi = h.inv();
    sx_.resize(n);
    sy_.resize(n);
    ux_.resize(n);
    uy_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        sx_[i] = hi.a * e.x()[i] + hi.b * e.y()[i];
        sy_[i] = hi.c * e.x()[i] + hi.d * e.y()[i];
        ux_[i] = hi.a * e.vx()[i] + hi.b * e.vy()[i];
        uy_[i] = hi.c * e.vx()[i] + hi.d * e.vy()[i];
    }
    if (!started_ && kind_ == CellDynamics::li_johnson) hd_ = {0, 0, 0, 0};
    started_ = true;
    kick_cell(e, 0.5 * dt);
    kick_particles(e, 0.5 * dt);
    // drift: s and h
    for (std::size_t i = 0; i < n; ++i) {
        sx_[i] += dt * ux_[i];
        sy_[i] += dt * uy_[i];
    }
    if (kind_ == CellDynamics::parrinello_rahman) {
        h = h + mat(hd_) * dt;
    } else {
        const M2 L{L_[0], L_[2], L_[2], L_[1]};
        const M2 I{1, 0, 0, 1};
        h = (I + L * dt + L * L * (0.5 * dt * dt)) * h;  // exp(L δt) to second order
        hd_ = arr(L * h);
    }
    to_box(h, box);
    pair_->set_box(box);
    dx_.resize(n);
    dy_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        dx_[i] = h.a * sx_[i] + h.b * sy_[i] - e.x()[i];
        dy_[i] = h.c * sx_[i] + h.d * sy_[i] - e.y()[i];
    }
    e.move_by(dx_, dy_);
    if (driver) driver->apply(e, e.time() + dt);
    e.compute_forces();
    kick_particles(e, 0.5 * dt);
    for (std::size_t i = 0; i < n; ++i) {
        e.mutable_vx()[i] = h.a * ux_[i] + h.b * uy_[i];
        e.mutable_vy()[i] = h.c * ux_[i] + h.d * uy_[i];
    }
    kick_cell(e, 0.5 * dt);
    e.refresh_max_speed();
    e.advance_clock(dt);
    if (driver) driver->after_forces(e, e.time());
}

}  // namespace brittle::lattice::md
