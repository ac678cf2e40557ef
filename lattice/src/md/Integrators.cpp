// md: the integrators of §2.1 behind the lattice Integrator interface, their checkpointed
// history and the registry a scene selects them from.
#include "brittle/lattice/md/Integrators.hpp"

#include <algorithm>
#include <boost/numeric/odeint/stepper/symplectic_rkn_sb3a_mclachlan.hpp>
#include <boost/numeric/odeint/stepper/velocity_verlet.hpp>
#include <cstring>
#include <functional>
#include <utility>

#include "brittle/common/Error.hpp"
#include "brittle/lattice/Checkpoint.hpp"

namespace brittle::lattice::md {
namespace {

using State = std::vector<double>;

void finish(Engine& e, Driver* driver, double h) {
    e.advance_clock(h);
    if (driver) driver->after_forces(e, e.time());
}
}  // namespace

// ---- HistoryMark ------------------------------------------------------------------------------
bool HistoryMark::current(const Engine& e) {
    const ParticleState& s = e.state();
    if (loaded_) {  // the x, v of the saved step against the state the engine holds (once)
        loaded_ = false;
        const std::size_t n = s.size(), b = n * sizeof(double);
        auto same = [&](const std::vector<double>& a, const std::vector<double>& c) {
            return a.size() == n && std::memcmp(a.data(), c.data(), b) == 0;
        };
        positions_ = same(x_, s.x) && same(y_, s.y);
        all_ = positions_ && same(vx_, s.vx) && same(vy_, s.vy);
        version_ = s.version;
        positions_version_ = s.positions_version;
        x_ = y_ = vx_ = vy_ = {};
    }
    return depends_ == Depends::positions ? positions_ && positions_version_ == s.positions_version
                                          : all_ && version_ == s.version;
}

void HistoryMark::take(const Engine& e) {
    loaded_ = false;
    positions_ = all_ = true;
    version_ = e.state().version;
    positions_version_ = e.state().positions_version;
}

void HistoryMark::save(const ParticleState& s, ByteWriter& w) const {
    static const std::vector<double> kNone;
    if (loaded_) {  // saved again before a step: the mark as it was read
        for (const auto* v : {&x_, &y_, &vx_, &vy_}) w.vec(*v);
        return;
    }
    const bool positions = positions_ && positions_version_ == s.positions_version;
    const bool all = all_ && version_ == s.version;  // nothing written since the step
    w.vec(positions ? s.x : kNone);
    w.vec(positions ? s.y : kNone);
    w.vec(all ? s.vx : kNone);
    w.vec(all ? s.vy : kNone);
}

void HistoryMark::load(ByteReader& r) {
    for (auto* v : {&x_, &y_, &vx_, &vy_}) *v = r.vec<double>();
    loaded_ = true;
    positions_ = all_ = false;
}

namespace {
/// Each vector of `vs`, then the mark.
void save_history(ByteWriter& w, std::initializer_list<const State*> vs, const HistoryMark& left, const ParticleState& s) {
    for (const State* v : vs) w.vec(*v);
    left.save(s, w);
}
void load_history(ByteReader& r, std::initializer_list<State*> vs, HistoryMark& left) {
    for (State* v : vs) *v = r.vec<double>();
    left.load(r);
}
}  // namespace

// ---- position Verlet (2.3) ------------------------------------------------------------------
void PositionVerlet::step(Engine& e, Driver* driver) {
    const std::size_t n = e.size();
    const double h = e.dt(), h2 = h * h;
    const auto& im = e.inv_mass();
    if (!left_.current(e)) {  // (re)start: x_{n−1} from x_n, v_n, a_n (Taylor, O(h³))
        xp_.resize(n);
        yp_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            xp_[i] = e.x()[i] - h * e.vx()[i] + 0.5 * h2 * e.fx()[i] * im[i];
            yp_[i] = e.y()[i] - h * e.vy()[i] + 0.5 * h2 * e.fy()[i] * im[i];
        }
    }
    dx_.resize(n);
    dy_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        dx_[i] = (e.x()[i] - xp_[i]) + h2 * e.fx()[i] * im[i];
        dy_[i] = (e.y()[i] - yp_[i]) + h2 * e.fy()[i] * im[i];
    }
    xp_ = e.x();
    yp_ = e.y();
    e.move_by(dx_, dy_);
    if (driver) driver->apply(e, e.time() + h);
    e.compute_forces();
    for (std::size_t i = 0; i < n; ++i) {
        e.mutable_vx()[i] = dx_[i] / h + 0.5 * h * e.fx()[i] * im[i];
        e.mutable_vy()[i] = dy_[i] / h + 0.5 * h * e.fy()[i] * im[i];
    }
    e.refresh_max_speed();
    finish(e, driver, h);
    left_.take(e);
}

void PositionVerlet::save(const ParticleState& s, ByteWriter& w) const { save_history(w, {&xp_, &yp_}, left_, s); }
void PositionVerlet::load(ByteReader& r) { load_history(r, {&xp_, &yp_}, left_); }

// ---- leap-frog ------------------------------------------------------------------------------
void LeapFrog::step(Engine& e, Driver* driver) {
    const std::size_t n = e.size();
    const double h = e.dt();
    const auto& im = e.inv_mass();
    if (!left_.current(e)) {  // (re)start: v_{n+1/2} = v_n + h a_n/2
        uh_.resize(n);
        wh_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            uh_[i] = e.vx()[i] + 0.5 * h * e.fx()[i] * im[i];
            wh_[i] = e.vy()[i] + 0.5 * h * e.fy()[i] * im[i];
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            uh_[i] += h * e.fx()[i] * im[i];
            wh_[i] += h * e.fy()[i] * im[i];
        }
    }
    e.move_by(uh_, wh_, h);  // drift with the half-step velocities
    if (driver) driver->apply(e, e.time() + h);
    e.compute_forces();
    for (std::size_t i = 0; i < n; ++i) {
        e.mutable_vx()[i] = uh_[i] + 0.5 * h * e.fx()[i] * im[i];
        e.mutable_vy()[i] = wh_[i] + 0.5 * h * e.fy()[i] * im[i];
    }
    e.refresh_max_speed();
    finish(e, driver, h);
    left_.take(e);
}

void LeapFrog::save(const ParticleState& s, ByteWriter& w) const { save_history(w, {&uh_, &wh_}, left_, s); }
void LeapFrog::load(ByteReader& r) { load_history(r, {&uh_, &wh_}, left_); }

// ---- Beeman ---------------------------------------------------------------------------------
void Beeman::step(Engine& e, Driver* driver) {
    const std::size_t n = e.size();
    const double h = e.dt(), h2 = h * h;
    const auto& im = e.inv_mass();
    if (!left_.current(e)) {  // (re)start: a_{n−1} = a_n
        axp_.resize(n);
        ayp_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            axp_[i] = e.fx()[i] * im[i];
            ayp_[i] = e.fy()[i] * im[i];
        }
    }
    dx_.resize(n);
    dy_.resize(n);
    State ax(n), ay(n);
    for (std::size_t i = 0; i < n; ++i) {
        ax[i] = e.fx()[i] * im[i];
        ay[i] = e.fy()[i] * im[i];
        dx_[i] = h * e.vx()[i] + h2 * (4.0 * ax[i] - axp_[i]) / 6.0;
        dy_[i] = h * e.vy()[i] + h2 * (4.0 * ay[i] - ayp_[i]) / 6.0;
    }
    e.move_by(dx_, dy_);
    if (driver) driver->apply(e, e.time() + h);
    e.compute_forces();
    for (std::size_t i = 0; i < n; ++i) {
        e.mutable_vx()[i] += h * (2.0 * e.fx()[i] * im[i] + 5.0 * ax[i] - axp_[i]) / 6.0;
        e.mutable_vy()[i] += h * (2.0 * e.fy()[i] * im[i] + 5.0 * ay[i] - ayp_[i]) / 6.0;
    }
    axp_.swap(ax);
    ayp_.swap(ay);
    e.refresh_max_speed();
    finish(e, driver, h);
    left_.take(e);
}

void Beeman::save(const ParticleState& s, ByteWriter& w) const { save_history(w, {&axp_, &ayp_}, left_, s); }
void Beeman::load(ByteReader& r) { load_history(r, {&axp_, &ayp_}, left_); }

// ---- Gear 5-value predictor–corrector -----------------------------------------------------------
namespace {
/// Corrector coefficients of the 5-value Gear method for x'' = f(x) (Gear 1971; Allen and
/// Tildesley 1987, Table E.1): c0 = 19/120, c1 = 3/4, c2 = 1, c3 = 1/2, c4 = 1/12.
constexpr double kGear5[5] = {19.0 / 120.0, 3.0 / 4.0, 1.0, 1.0 / 2.0, 1.0 / 12.0};
}  // namespace

void Gear5::restart(Engine& e) {
    // x, δt v, δt² a/2 from the engine; the third and fourth scaled derivatives from forces at
    // displaced positions (x3 = J v, x4 = J a + H(v, v), central differences with probes of
    // kProbe): exact starting derivatives keep the method's order (zeros would cost two orders)
    constexpr double kProbe = 1e-5;  // largest probe displacement [length]
    const std::size_t n = e.size();
    const double h = e.dt(), h2 = h * h;
    const auto& im = e.inv_mass();
    // a at x0: after a Gear step the engine's forces are those of the predicted positions, not
    // of the corrected ones it holds (a restart under a decorator would difference stale
    // forces against fresh probes, which blows up within a few steps)
    e.compute_forces();
    const State x0 = e.x(), y0 = e.y();
    State a0x(n), a0y(n);
    for (std::size_t i = 0; i < n; ++i) {
        a0x[i] = e.fx()[i] * im[i];
        a0y[i] = e.fy()[i] * im[i];
    }
    auto accel_at = [&](const State& px, const State& py, double s, State& ax, State& ay) {
        dx_.resize(n);
        dy_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            dx_[i] = x0[i] + s * px[i] - e.x()[i];
            dy_[i] = y0[i] + s * py[i] - e.y()[i];
        }
        e.move_by(dx_, dy_);
        e.compute_forces();
        ax.resize(n);
        ay.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            ax[i] = e.fx()[i] * im[i];
            ay[i] = e.fy()[i] * im[i];
        }
    };
    auto maxabs = [&](const State& u, const State& w) {
        double m = 0;
        for (std::size_t i = 0; i < n; ++i) m = std::max({m, std::abs(u[i]), std::abs(w[i])});
        return m;
    };
    State j3x(n, 0.0), j3y(n, 0.0), j4x(n, 0.0), j4y(n, 0.0), apx, apy, amx, amy;
    const State vx = e.vx(), vy = e.vy();
    const double vmax = maxabs(vx, vy), amax = maxabs(a0x, a0y);
    if (vmax > 0.0) {
        const double s = kProbe / vmax;
        accel_at(vx, vy, s, apx, apy);
        accel_at(vx, vy, -s, amx, amy);
        for (std::size_t i = 0; i < n; ++i) {
            j3x[i] = (apx[i] - amx[i]) / (2 * s);
            j3y[i] = (apy[i] - amy[i]) / (2 * s);
            j4x[i] = (apx[i] - 2 * a0x[i] + amx[i]) / (s * s);
            j4y[i] = (apy[i] - 2 * a0y[i] + amy[i]) / (s * s);
        }
    }
    if (amax > 0.0) {
        const double s = kProbe / amax;
        accel_at(a0x, a0y, s, apx, apy);
        accel_at(a0x, a0y, -s, amx, amy);
        for (std::size_t i = 0; i < n; ++i) {
            j4x[i] += (apx[i] - amx[i]) / (2 * s);
            j4y[i] += (apy[i] - amy[i]) / (2 * s);
        }
    }
    if (vmax > 0.0 || amax > 0.0) {  // back to x0 and its forces
        const State zx(n, 0.0), zy(n, 0.0);
        accel_at(zx, zy, 0.0, apx, apy);
    }
    const State* pos[2] = {&x0, &y0};
    const State* vel[2] = {&vx, &vy};
    const State* acc[2] = {&a0x, &a0y};
    const State* d3[2] = {&j3x, &j3y};
    const State* d4[2] = {&j4x, &j4y};
    for (int c = 0; c < 2; ++c) {
        r_[0][c] = *pos[c];
        for (int k = 1; k < 5; ++k) r_[k][c].resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            r_[1][c][i] = h * (*vel[c])[i];
            r_[2][c][i] = 0.5 * h2 * (*acc[c])[i];
            r_[3][c][i] = h2 * h / 6.0 * (*d3[c])[i];
            r_[4][c][i] = h2 * h2 / 24.0 * (*d4[c])[i];
        }
    }
}

void Gear5::step(Engine& e, Driver* driver) {
    const std::size_t n = e.size();
    const double h = e.dt(), h2 = h * h;
    const auto& im = e.inv_mass();
    const State* pos[2] = {&std::as_const(e).x(), &std::as_const(e).y()};  // reads: the state's version stays
    const ForceArray* frc[2] = {&e.fx(), &e.fy()};
    if (!left_.current(e)) restart(e);
    // predictor (Taylor / Pascal triangle), then move the engine to the predicted positions
    dx_.resize(n);
    dy_.resize(n);
    State* d[2] = {&dx_, &dy_};
    for (int c = 0; c < 2; ++c)
        for (std::size_t i = 0; i < n; ++i) {
            double& r0 = r_[0][c][i];
            double& r1 = r_[1][c][i];
            double& r2 = r_[2][c][i];
            double& r3 = r_[3][c][i];
            const double r4 = r_[4][c][i];
            r0 += r1 + r2 + r3 + r4;
            r1 += 2.0 * r2 + 3.0 * r3 + 4.0 * r4;
            r2 += 3.0 * r3 + 6.0 * r4;
            r3 += 4.0 * r4;
            (*d[c])[i] = r0 - (*pos[c])[i];
        }
    e.move_by(dx_, dy_);
    if (driver) driver->apply(e, e.time() + h);
    e.compute_forces();
    // corrector: Δ = δt² a(x_pred)/2 − r2_pred
    for (int c = 0; c < 2; ++c)
        for (std::size_t i = 0; i < n; ++i) {
            const double delta = 0.5 * h2 * (*frc[c])[i] * im[i] - r_[2][c][i];
            for (int k = 0; k < 5; ++k) r_[k][c][i] += kGear5[k] * delta;
            (*d[c])[i] = r_[0][c][i] - (*pos[c])[i];
        }
    e.move_by(dx_, dy_);
    for (std::size_t i = 0; i < n; ++i) {
        e.mutable_vx()[i] = r_[1][0][i] / h;
        e.mutable_vy()[i] = r_[1][1][i] / h;
    }
    e.refresh_max_speed();
    finish(e, driver, h);
    left_.take(e);
}

void Gear5::save(const ParticleState& s, ByteWriter& w) const {
    for (const auto& k : r_)
        for (const auto& c : k) w.vec(c);
    left_.save(s, w);
}
void Gear5::load(ByteReader& r) {
    for (auto& k : r_)
        for (auto& c : k) c = r.vec<double>();
    left_.load(r);
}

// ---- Boost.Odeint steppers ------------------------------------------------------------------------
namespace {
/// Sets the engine's positions to q = (x…, y…) and computes the forces there.
void forces_at(Engine& e, const State& q, State& dx, State& dy) {
    const std::size_t n = e.size();
    dx.resize(n);
    dy.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        dx[i] = q[i] - e.x()[i];
        dy[i] = q[n + i] - e.y()[i];
    }
    e.move_by(dx, dy);
    e.compute_forces();
}
void pack(const State& a, const State& b, State& out) {
    out.resize(a.size() + b.size());
    std::copy(a.begin(), a.end(), out.begin());
    std::copy(b.begin(), b.end(), out.begin() + static_cast<std::ptrdiff_t>(a.size()));
}
void unpack_velocities(Engine& e, const State& v) {
    const std::size_t n = e.size();
    std::copy(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n), e.mutable_vx().begin());
    std::copy(v.begin() + static_cast<std::ptrdiff_t>(n), v.end(), e.mutable_vy().begin());
}
}  // namespace

struct OdeintVelocityVerlet::Impl {
    boost::numeric::odeint::velocity_verlet<State> stepper;
    State q, v, dx, dy;
    State a;  ///< the stepper's acceleration at the end of the last step (its history; empty before the first)
    HistoryMark left{HistoryMark::Depends::positions};  ///< its history is a function of the positions only
};
OdeintVelocityVerlet::OdeintVelocityVerlet() : impl_(std::make_unique<Impl>()) {}
OdeintVelocityVerlet::~OdeintVelocityVerlet() = default;

void OdeintVelocityVerlet::step(Engine& e, Driver* driver) {
    Impl& m = *impl_;
    const std::size_t n = e.size();
    const double h = e.dt();
    if (!m.left.current(e)) m.stepper.reset();  // its stored acceleration is stale
    if (driver) driver->apply(e, e.time() + h);  // driven particles (inv_mass 0) sit at their end-of-step place
    pack(e.x(), e.y(), m.q);
    pack(e.vx(), e.vy(), m.v);
    const auto& im = e.inv_mass();
    auto system = [&](const State& q, const State&, State& a, double) {
        forces_at(e, q, m.dx, m.dy);
        a.resize(2 * n);
        for (std::size_t i = 0; i < n; ++i) {
            a[i] = e.fx()[i] * im[i];
            a[n + i] = e.fy()[i] * im[i];
        }
    };
    m.stepper.do_step(system, std::make_pair(std::ref(m.q), std::ref(m.v)), e.time(), h);
    // the stepper's last force call was at the end-of-step positions: the engine is there, and
    // its forces give the acceleration the stepper keeps (the same products, so the same bits)
    unpack_velocities(e, m.v);
    m.a.resize(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        m.a[i] = e.fx()[i] * im[i];
        m.a[n + i] = e.fy()[i] * im[i];
    }
    e.refresh_max_speed();
    finish(e, driver, h);
    m.left.take(e);
}

void OdeintVelocityVerlet::save(const ParticleState& s, ByteWriter& w) const { save_history(w, {&impl_->a}, impl_->left, s); }
void OdeintVelocityVerlet::load(ByteReader& r) {
    Impl& m = *impl_;
    load_history(r, {&m.a}, m.left);
    if (m.a.empty()) m.stepper.reset();
    else m.stepper.initialize(m.a);
}

struct OdeintMcLachlan::Impl {
    boost::numeric::odeint::symplectic_rkn_sb3a_mclachlan<State> stepper;
    State q, p, dx, dy;
};
OdeintMcLachlan::OdeintMcLachlan() : impl_(std::make_unique<Impl>()) {}
OdeintMcLachlan::~OdeintMcLachlan() = default;

void OdeintMcLachlan::step(Engine& e, Driver* driver) {
    Impl& m = *impl_;
    const std::size_t n = e.size();
    const double h = e.dt();
    if (driver) driver->apply(e, e.time() + h);
    const auto& im = e.inv_mass();
    pack(e.x(), e.y(), m.q);
    m.p.resize(2 * n);
    for (std::size_t i = 0; i < n; ++i) {  // momenta; driven particles carry none (they stay put)
        m.p[i] = im[i] > 0.0 ? e.vx()[i] / im[i] : 0.0;
        m.p[n + i] = im[i] > 0.0 ? e.vy()[i] / im[i] : 0.0;
    }
    auto coor = [&](const State& p, State& dqdt) {
        dqdt.resize(2 * n);
        for (std::size_t i = 0; i < n; ++i) {
            dqdt[i] = p[i] * im[i];
            dqdt[n + i] = p[n + i] * im[i];
        }
    };
    auto momentum = [&](const State& q, State& dpdt) {
        forces_at(e, q, m.dx, m.dy);
        dpdt.resize(2 * n);
        std::copy(e.fx().begin(), e.fx().end(), dpdt.begin());
        std::copy(e.fy().begin(), e.fy().end(), dpdt.begin() + static_cast<std::ptrdiff_t>(n));
    };
    m.stepper.do_step(std::make_pair(coor, momentum), std::make_pair(std::ref(m.q), std::ref(m.p)), e.time(), h);
    // the last stage's force call was at the end-of-step positions: the engine is there
    for (std::size_t i = 0; i < n; ++i) {
        if (im[i] == 0.0) continue;
        e.mutable_vx()[i] = m.p[i] * im[i];
        e.mutable_vy()[i] = m.p[n + i] * im[i];
    }
    e.refresh_max_speed();
    finish(e, driver, h);
}

// ---- registry ---------------------------------------------------------------------------------------
namespace {
/// One line per selectable integrator, in IntegratorKind order.
struct Entry {
    IntegratorKind kind;
    std::string_view name;
    std::unique_ptr<Integrator> (*make)();
};
template <class T> std::unique_ptr<Integrator> make() { return std::make_unique<T>(); }
constexpr Entry kRegistry[] = {
    {IntegratorKind::velocity_verlet, "velocity_verlet", make<VelocityVerlet>},
    {IntegratorKind::position_verlet, "position_verlet", make<PositionVerlet>},
    {IntegratorKind::leapfrog, "leapfrog", make<LeapFrog>},
    {IntegratorKind::beeman, "beeman", make<Beeman>},
    {IntegratorKind::gear5, "gear5", make<Gear5>},
    {IntegratorKind::odeint_velocity_verlet, "odeint_velocity_verlet", make<OdeintVelocityVerlet>},
    {IntegratorKind::odeint_mclachlan_sb3a, "odeint_mclachlan_sb3a", make<OdeintMcLachlan>},
};
constexpr bool registry_in_kind_order() {
    for (std::size_t k = 0; k < std::size(kRegistry); ++k)
        if (static_cast<std::size_t>(kRegistry[k].kind) != k) return false;
    return true;
}
static_assert(registry_in_kind_order(), "kRegistry lists every IntegratorKind once, in order");
static_assert(static_cast<std::size_t>(IntegratorKind::count) == std::size(kRegistry), "kRegistry lists every IntegratorKind");
constexpr auto kChoices = [] {
    schema::ChoiceTable<IntegratorKind, std::size(kRegistry)> t;
    for (std::size_t k = 0; k < std::size(kRegistry); ++k) t.names[k] = kRegistry[k].name;
    return t;
}();
}  // namespace

const schema::ChoiceTable<IntegratorKind, static_cast<std::size_t>(IntegratorKind::count)>& integrator_choices() { return kChoices; }

std::string_view integrator_name(IntegratorKind kind) { return kRegistry[static_cast<std::size_t>(kind)].name; }

std::vector<std::string> integrator_names() {
    std::vector<std::string> n;
    for (const auto& e : kRegistry) n.emplace_back(e.name);
    return n;
}

IntegratorKind integrator_kind(std::string_view name) {
    for (const auto& e : kRegistry)
        if (e.name == name) return e.kind;
    std::string all;
    for (const auto& s : integrator_names()) all += (all.empty() ? "" : ", ") + s;
    throw Error("md: unknown integrator '" + std::string(name) + "' (expected one of: " + all + ")");
}

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind) { return kRegistry[static_cast<std::size_t>(kind)].make(); }

std::unique_ptr<Integrator> make_integrator(const std::string& name) { return make_integrator(integrator_kind(name)); }

}  // namespace brittle::lattice::md
