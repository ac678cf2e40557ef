// The cylindrical cavity-expansion virtual experiment (§3.4).
#include "brittle/lattice/SceneKeys.hpp"
#include "brittle/lattice/Cavity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <variant>

#include <omp.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/run/StepLoop.hpp"
#include "LatticeGeometry.hpp"

namespace brittle::lattice {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Particles whose initial radius is within this of the rim are tested for capture
/// every step [l_c]; a particle farther out cannot reach the rim within one
/// re-scan (the rim advances ≤ 0.1 l_c per step at the guards' limit).
constexpr double kCaptureMargin = 3.0;
/// Extra distance between the wave front and the edge when a lattice is enlarged [l_c].
constexpr double kEnlargeMargin = 3.0;
/// Wall rim (L18): the largest ω_w δt = sqrt(k_w/m) δt allowed for the wall's one-sided
/// spring [-]: a contact with the wall then lasts π/ω_w ≥ 15 steps and Verlet's energy
/// error of it, O((ω_w δt)²/8), stays below 0.5 % (the stability limit is ω δt < 2);
/// the explicit dashpot's c_w δt/m = 2 ζ_w ω_w δt ≤ 0.4 is far inside its limit 2.
constexpr double kWallMaxOmegaDt = 0.2;

/// Estimated initial rim radius before the lattice exists: the perimeter of a
/// one-particle cavity is at λ̄; of a cavity of radius a0 at about a0 + λ̄/2.
double rim_radius_estimate(double a0) { return a0 > 0.0 ? a0 + 0.5 * kMeanLinkLength : kMeanLinkLength; }

/// The cavity nucleated in the engine `e` just built from `g` (nucleate_cavity), its
/// particles removed from the dynamics.
CavityNucleus nucleate(Engine& e, const Geometry& g, double cx, double cy, double a0) {
    CavityNucleus nu = nucleate_cavity(g, cx, cy, a0);
    for (std::size_t i = 0; i < nu.gone.size(); ++i)
        if (nu.gone[i]) e.remove_particle(i);
    return nu;
}

/// The sorted capture / contact candidates: particles in `keep`, by initial radius (then index).
std::vector<std::int32_t> by_initial_radius(const std::vector<double>& r, const std::vector<std::uint8_t>& keep) {
    std::vector<std::int32_t> order;
    for (std::size_t i = 0; i < r.size(); ++i)
        if (keep[i]) order.push_back(static_cast<std::int32_t>(i));
    std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return r[a] != r[b] ? r[a] < r[b] : a < b; });
    return order;
}

bool bad_index(const std::vector<std::int32_t>& v, std::size_t n) {
    return std::any_of(v.begin(), v.end(), [n](std::int32_t i) { return i < 0 || static_cast<std::size_t>(i) >= n; });
}

/// A rim law (RimLaw, docs/equations/lattice.md L17–L18): a Driver that moves the rim
/// r = a(t) = a(0) + ȧ t, loads the particles it reaches, books the work it does and
/// accumulates σ_r^c over each output interval.  Kinematic and wall rims implement it.
class RimDriver : public Driver {
public:
    RimDriver(double cx, double cy, double rate, double r0) : cx_(cx), cy_(cy), rate_(rate), r0_(r0) {}
    double radius(double t) const { return r0_ + rate_ * t; }
    double initial_radius() const { return r0_; }
    /// The power at t = 0 (forces of the initial state).
    void start(Engine& e) { initial(e); traction_sum_ = 0.0; traction_count_ = 0; }
    /// Mean σ_r^c (force per length, compressive positive) since the last call.
    double take_traction() {
        const double v = traction_count_ > 0 ? traction_sum_ / traction_count_ : 0.0;
        traction_sum_ = 0.0;
        traction_count_ = 0;
        return v;
    }
    /// The loading programme's position for a checkpoint (the rest follows from the lattice).
    virtual std::string save() const = 0;
    /// Restores save() into a rim built on the same lattice, after the engine's state was imported.
    virtual void load(std::string_view bytes, const std::string& what, const Engine& e) = 0;

protected:
    virtual void initial(Engine& e) { after_forces(e, 0.0); }
    /// Books the rim's power (trapezoid over the step: the engine's work_in) and adds
    /// `radial` / 2π a(t) to the traction accumulator.
    void record(Engine& e, double power, double radial, double t) {
        if (have_power_) e.add_work(0.5 * (power + last_power_) * e.dt());
        last_power_ = power;
        have_power_ = true;
        traction_sum_ += radial / (2.0 * kPi * radius(t));
        ++traction_count_;
    }
    void save_accumulators(ByteWriter& w) const {
        w.f64(last_power_);
        w.f64(traction_sum_);
        w.u8(have_power_);
        w.i64(traction_count_);
    }
    void load_accumulators(ByteReader& r) {
        last_power_ = r.f64();
        traction_sum_ = r.f64();
        have_power_ = r.u8() != 0;
        traction_count_ = static_cast<int>(r.i64());
    }
    void check_r0(ByteReader& r, const std::string& what) const {
        const double r0 = r.f64();
        if (r0 != r0_) throw CheckpointError(what + ": rim radius r0 " + std::to_string(r0) + " is not this lattice's " + std::to_string(r0_));
    }

    double cx_, cy_, rate_, r0_;

private:
    double last_power_ = 0.0, traction_sum_ = 0.0;
    bool have_power_ = false;
    int traction_count_ = 0;
};

/// cavity.rim = "kinematic": prescribes r = a(t) for the particles the rim has reached
/// (§3.4; infinite mass, carried on their rays at ȧ), records the radial force they
/// receive and the work they do.  a(0) = the mean perimeter radius.
class KinematicRim final : public RimDriver {
public:
    KinematicRim(Engine& e, CavityNucleus nu, double cx, double cy, double rate) : RimDriver(cx, cy, rate, nu.r_mean) {
        const std::size_t n = e.size();
        for (std::size_t i = 0; i < n; ++i)
            if (nu.perim[i]) capture(e, i);
        // capture candidates by initial radius
        std::vector<std::uint8_t> rest(n, 0);
        for (std::size_t i = 0; i < n; ++i) rest[i] = !nu.gone[i] && !nu.perim[i];
        order_ = by_initial_radius(nu.r_init, rest);
        r_init_ = std::move(nu.r_init);
    }

    void apply(Engine& e, double t_new) override {
        const double R = radius(t_new);
        while (next_ < order_.size() && r_init_[order_[next_]] < R + kCaptureMargin) active_.push_back(order_[next_++]);
        const double R2 = R * R;
        std::size_t keep = 0;
        for (std::size_t m = 0; m < active_.size(); ++m) {
            const std::int32_t i = active_[m];
            const double dx = e.x()[i] - cx_, dy = e.y()[i] - cy_;
            if (dx * dx + dy * dy < R2) capture(e, static_cast<std::size_t>(i));
            else active_[keep++] = i;
        }
        active_.resize(keep);
    }

    void after_forces(Engine& e, double t) override {
        double power = 0.0, radial = 0.0;
        for (std::size_t m = 0; m < rim_.size(); ++m) {
            const std::int32_t i = rim_[m];
            const double fx = e.fx()[i], fy = e.fy()[i];
            power -= fx * e.vx()[i] + fy * e.vy()[i];
            radial -= fx * ex_[m] + fy * ey_[m];
        }
        record(e, power, radial, t);
    }

    /// Rim members and their radial directions, the capture scan, the accumulators.
    std::string save() const override {
        ByteWriter w;
        w.f64(r0_);
        w.u64(next_);
        w.vec(active_);
        w.vec(rim_);
        w.vec(ex_);
        w.vec(ey_);
        save_accumulators(w);
        return std::move(w.bytes());
    }
    void load(std::string_view bytes, const std::string& what, const Engine& /*e*/) override {
        ByteReader r(bytes, what + " [rim]");
        check_r0(r, what);
        next_ = r.u64();
        active_ = r.vec<std::int32_t>();
        rim_ = r.vec<std::int32_t>();
        ex_ = r.vec<double>();
        ey_ = r.vec<double>();
        load_accumulators(r);
        r.expect_done();
        const std::size_t n = r_init_.size();
        if (next_ > order_.size() || bad_index(active_, n) || bad_index(rim_, n) || ex_.size() != rim_.size() || ey_.size() != rim_.size())
            throw CheckpointError(what + " [rim]: rim members do not fit this lattice");
    }

private:
    void capture(Engine& e, std::size_t i) {
        const double dx = e.x()[i] - cx_, dy = e.y()[i] - cy_;
        const double r = std::hypot(dx, dy);
        const double ux = r > 0 ? dx / r : 1.0, uy = r > 0 ? dy / r : 0.0;
        const double vx = rate_ * ux, vy = rate_ * uy;
        // the velocity jump is work done by the rim on the particle
        const double k_before = 0.5 * kParticleMass * (e.vx()[i] * e.vx()[i] + e.vy()[i] * e.vy()[i]);
        e.mutable_vx()[i] = vx;
        e.mutable_vy()[i] = vy;
        e.inv_mass()[i] = 0.0;
        e.add_work(0.5 * kParticleMass * (vx * vx + vy * vy) - k_before);
        rim_.push_back(static_cast<std::int32_t>(i));
        ex_.push_back(ux);
        ey_.push_back(uy);
    }

    std::vector<double> r_init_;
    std::vector<std::int32_t> order_, active_, rim_;
    std::vector<double> ex_, ey_;
    std::size_t next_ = 0;
};

/// The wall rim's force (a ForceTerm of the engine, evaluated after links and contacts):
/// a rigid frictionless cylinder r = R moving out at ȧ that only pushes (L18), on each
/// particle inside it (penetration δ_i = R − r_i > 0) the radial force
///     f_i = max(0, k_w δ_i + c_w (ȧ − v_r,i)),   c_w = 2 ζ_w sqrt(k_w m),
/// nothing on particles ahead of it, no tangential force.  The spring is the stiff
/// penalty of the contact (potential ½ k_w δ², in the engine's potential energy);
/// the normal dashpot (ζ_w = 1: critical) makes the contact inelastic, so that a particle
/// the wall reaches moves on with it instead of rebounding at 2ȧ; ζ_w = 0 is the elastic wall.
/// v_r is the half-step velocity the engine holds when it evaluates forces.
///
/// Energy (L18): the wall puts in (i) ȧ Σ k_w δ_i (it moves the penalty's anchor; a
/// trapezoid over the step) and (ii) the work of the non-spring part f_i − k_w δ_i, booked
/// exactly as the kinetic energy its two half kicks give (F · (v_before + v_after)/2 · δt/2).
/// What the dashpot dissipates is then outside the books (the wall's own work ȧ Σ f is larger).
class WallForce final : public ForceTerm {
public:
    WallForce(double cx, double cy, double R, double rate, double k_w, double c_w)
        : cx_(cx), cy_(cy), R_(R), rate_(rate), k_w_(k_w), c_w_(c_w) {}
    const char* name() const override { return "cavity_wall"; }
    void add_forces(const Engine& e, std::span<double> fx, std::span<double> fy) override {
        grow();
        // the first half kick of this step (v_n → v_n+1/2) was made with the previous forces
        double pending = 0.0;
        for (std::size_t m = 0; m < cand_.size(); ++m) {
            const std::int32_t i = cand_[m];
            pending += fdx_[m] * 0.5 * (vxn_[m] + e.vx()[i]) + fdy_[m] * 0.5 * (vyn_[m] + e.vy()[i]);
        }
        pending_ += pending * 0.5 * e.dt();
        double total = 0.0, anchor = 0.0;
        for (std::size_t m = 0; m < cand_.size(); ++m) {
            const std::int32_t i = cand_[m];
            fdx_[m] = fdy_[m] = 0.0;
            vxh_[m] = e.vx()[i];
            vyh_[m] = e.vy()[i];
            const double dx = e.x()[i] - cx_, dy = e.y()[i] - cy_;
            const double r2 = dx * dx + dy * dy;
            if (!(r2 < R_ * R_) || r2 <= 0.0) continue;
            const double r = std::sqrt(r2), ux = dx / r, uy = dy / r;
            const double pen = R_ - r, vr = e.vx()[i] * ux + e.vy()[i] * uy;
            const double f = std::max(0.0, k_w_ * pen + c_w_ * (rate_ - vr));
            fx[i] += f * ux;
            fy[i] += f * uy;
            fdx_[m] = (f - k_w_ * pen) * ux;
            fdy_[m] = (f - k_w_ * pen) * uy;
            total += f;
            anchor += k_w_ * pen * rate_;
        }
        total_ = total;
        anchor_power_ = anchor;
    }
    /// Called after the second half kick (v_n+1/2 → v_n+1): returns the non-spring work of
    /// both half kicks booked since the last call, and remembers v_n+1.
    double take_kick_work(const Engine& e) {
        grow();
        double w = 0.0;
        for (std::size_t m = 0; m < cand_.size(); ++m) {
            const std::int32_t i = cand_[m];
            w += fdx_[m] * 0.5 * (vxh_[m] + e.vx()[i]) + fdy_[m] * 0.5 * (vyh_[m] + e.vy()[i]);
        }
        w = w * 0.5 * e.dt() + pending_;
        pending_ = 0.0;
        remember_velocities(e);
        return w;
    }
    void remember_velocities(const Engine& e) {
        grow();
        for (std::size_t m = 0; m < cand_.size(); ++m) {
            vxn_[m] = e.vx()[cand_[m]];
            vyn_[m] = e.vy()[cand_[m]];
        }
    }
    double energy(const Engine& e) const override {
        double v = 0.0;
        for (const std::int32_t i : cand_) {
            const double pen = R_ - std::hypot(e.x()[i] - cx_, e.y()[i] - cy_);
            if (pen > 0.0) v += 0.5 * k_w_ * pen * pen;
        }
        return v;
    }
    void visit_pairs(const Engine&, const std::function<void(const PairView&)>&) const override {}  // an external load, no pairs
    /// The penalty's k_w on the particles in contact (the dashpot is bounded by kWallMaxOmegaDt).
    void add_frequency_rows(const Engine& e, std::vector<double>& row) const override {
        for (const std::int32_t i : cand_)
            if (std::hypot(e.x()[i] - cx_, e.y()[i] - cy_) < R_) row[i] += k_w_;
    }
    /// Σ f_i of the last force evaluation: the wall's total radial force [force].
    double total() const { return total_; }
    /// ȧ Σ k_w δ_i of the last force evaluation [energy/time].
    double anchor_power() const { return anchor_power_; }
    void set_radius(double R) { R_ = R; }
    void add_candidate(std::int32_t i) { cand_.push_back(i); }
    /// Checkpoint: candidates and the non-spring forces of the last evaluation.
    void save(ByteWriter& w) const {
        w.vec(cand_);
        w.vec(fdx_);
        w.vec(fdy_);
    }
    void load(ByteReader& r, std::size_t particles, const std::string& what, const Engine& e) {
        cand_ = r.vec<std::int32_t>();
        fdx_ = r.vec<double>();
        fdy_ = r.vec<double>();
        if (bad_index(cand_, particles) || fdx_.size() != cand_.size() || fdy_.size() != cand_.size())
            throw CheckpointError(what + " [rim]: wall candidates do not fit this lattice");
        vxh_.assign(cand_.size(), 0.0);
        vyh_.assign(cand_.size(), 0.0);
        vxn_.assign(cand_.size(), 0.0);
        vyn_.assign(cand_.size(), 0.0);
        pending_ = 0.0;
        remember_velocities(e);  // the checkpoint is taken after a complete step: v_n
    }
    std::size_t candidates() const { return cand_.size(); }

private:
    /// New candidates start with no force and the velocity they have.
    void grow() {
        const std::size_t n = cand_.size();
        fdx_.resize(n, 0.0);
        fdy_.resize(n, 0.0);
        vxh_.resize(n, 0.0);
        vyh_.resize(n, 0.0);
        vxn_.resize(n, 0.0);
        vyn_.resize(n, 0.0);
    }
    double cx_, cy_, R_, rate_, k_w_, c_w_;
    double total_ = 0.0, anchor_power_ = 0.0, pending_ = 0.0;
    std::vector<std::int32_t> cand_;
    std::vector<double> fdx_, fdy_, vxh_, vyh_, vxn_, vyn_;
};

/// cavity.rim = "wall": the rigid frictionless wall (WallForce) at r = a(t) =
/// r_min + ȧ t, r_min the smallest perimeter radius (the wall touches the nearest
/// perimeter particle at t = 0 and meets the others as it grows: no start-up impulse).
/// Particles are candidates for contact once their initial radius is within
/// kCaptureMargin of the wall.  σ_r^c = Σ f_i / 2πa.
class WallRim final : public RimDriver {
public:
    WallRim(Engine& e, CavityNucleus nu, double cx, double cy, double rate, double k_w, double c_w)
        : RimDriver(cx, cy, rate, nu.r_min), force_(std::make_shared<WallForce>(cx, cy, nu.r_min, rate, k_w, c_w)) {
        std::vector<std::uint8_t> live(e.size(), 0);
        for (std::size_t i = 0; i < e.size(); ++i) live[i] = !nu.gone[i];
        order_ = by_initial_radius(nu.r_init, live);
        r_init_ = std::move(nu.r_init);
        scan(radius(0.0));
        e.add_force_term(force_);  // evaluates the forces of the initial state with the wall
    }
    void apply(Engine& /*e*/, double t_new) override {
        const double R = radius(t_new);
        force_->set_radius(R);
        scan(R);
    }
    void after_forces(Engine& e, double t) override {
        e.add_work(force_->take_kick_work(e));
        record(e, force_->anchor_power(), force_->total(), t);
    }
    std::string save() const override {
        ByteWriter w;
        w.f64(r0_);
        w.u64(next_);
        force_->save(w);
        save_accumulators(w);
        return std::move(w.bytes());
    }
    void load(std::string_view bytes, const std::string& what, const Engine& e) override {
        ByteReader r(bytes, what + " [rim]");
        check_r0(r, what);
        next_ = r.u64();
        force_->load(r, r_init_.size(), what, e);
        load_accumulators(r);
        r.expect_done();
        if (next_ > order_.size() || force_->candidates() != next_)
            throw CheckpointError(what + " [rim]: wall candidates do not fit this lattice");
        force_->set_radius(radius(e.time()));
    }

protected:
    /// t = 0: no kick has been made yet; the power of the initial state starts the trapezoid.
    void initial(Engine& e) override {
        force_->remember_velocities(e);
        record(e, force_->anchor_power(), force_->total(), 0.0);
    }

private:
    void scan(double R) {
        while (next_ < order_.size() && r_init_[order_[next_]] < R + kCaptureMargin) force_->add_candidate(order_[next_++]);
    }
    std::shared_ptr<WallForce> force_;
    std::vector<double> r_init_;
    std::vector<std::int32_t> order_;
    std::size_t next_ = 0;
};

std::unique_ptr<RimDriver> make_rim(const CavityConfig& c, Engine& e, const Geometry& g, double cx, double cy,
                                    double rate) {
    CavityNucleus nu = nucleate(e, g, cx, cy, c.a0_over_lc);
    if (c.rim == RimLaw::wall) {
        const double k_w = c.wall_stiffness_over_k * c.lattice.k_mean;
        const double c_w = 2.0 * c.wall_damping_ratio * std::sqrt(k_w * kParticleMass);
        return std::make_unique<WallRim>(e, std::move(nu), cx, cy, rate, k_w, c_w);
    }
    return std::make_unique<KinematicRim>(e, std::move(nu), cx, cy, rate);
}

/// Region observables at one instant (§3.4, eqs. 2.10, 2.11, A5–A8).
void sample_regions(const Engine& e, const CavityConfig& c, double cx, double cy, double r_in, double r_out, double t,
                    double delta_a, std::vector<RegionSample>& out) {
    const int nreg = c.region_count;
    const ReducedConstants k0 = c.constants();
    const double w = (r_out - r_in) / nreg;
    struct Acc {
        std::int64_t links = 0, broken = 0, particles = 0;
        double K = 0, P = 0, D = 0, srr = 0, stt = 0, crrrr = 0, ctttt = 0, crrtt = 0;
        Acc& operator+=(const Acc& q) {
            links += q.links;
            broken += q.broken;
            particles += q.particles;
            K += q.K;
            P += q.P;
            D += q.D;
            srr += q.srr;
            stt += q.stt;
            crrrr += q.crrrr;
            ctttt += q.ctttt;
            crrtt += q.crrtt;
            return *this;
        }
    };
    // Sums per part of the particles and of the pairs (Engine::visit_pair_parts), the parts in
    // parallel, added in part order after: the same bits for any thread count.
    const auto regions = static_cast<std::size_t>(nreg);
    std::vector<Acc> acc(Engine::pair_parts() * regions);
    auto region_of = [&](double r) {
        if (r < r_in || r >= r_out) return -1;
        return std::min(nreg - 1, static_cast<int>((r - r_in) / w));
    };
    const int threads = e.threads();
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
    for (std::size_t part = 0; part < Engine::kPairParts; ++part) {
        const auto [lo, hi] = Engine::part_range(e.size(), part, Engine::kPairParts);
        for (std::size_t i = lo; i < hi; ++i) {
            if (e.removed(i)) continue;
            const double px = e.x()[i] - cx, py = e.y()[i] - cy;
            const int g = region_of(std::sqrt(px * px + py * py));
            if (g < 0) continue;
            Acc& a = acc[part * regions + static_cast<std::size_t>(g)];
            a.particles++;
            a.K += 0.5 * kParticleMass * (e.vx()[i] * e.vx()[i] + e.vy()[i] * e.vy()[i]);
        }
    }
    // D: what each broken link has cost, by the engine's law; visited once around the pairs, so that
    // the law is inlined into the sum
    std::visit([&](const auto& law) {
        e.visit_pair_parts([&](std::size_t part, const PairView& p) {
            const double mx = 0.5 * (e.x()[p.i] + e.x()[p.j]) - cx, my = 0.5 * (e.y()[p.i] + e.y()[p.j]) - cy;
            const double rm = std::sqrt(mx * mx + my * my);
            const int g = region_of(rm);
            if (g < 0) return;
            Acc& a = acc[part * regions + static_cast<std::size_t>(g)];
            if (p.link >= 0 && p.state != LinkState::contact_only) {
                a.links++;
                if (p.state == LinkState::broken) {
                    a.broken++;
                    a.D += law.nominal_rupture_energy(p.r0, p.k);
                } else {
                    a.P += -0.5 * p.force * (p.r - p.r0);  // P = Σ F Δλ / 2, F tension positive
                }
            }
            if (p.force == 0.0 && p.state != LinkState::intact) return;  // an open contact carries nothing
            const double dx = e.x()[p.j] - e.x()[p.i], dy = e.y()[p.j] - e.y()[p.i];
            const double er_x = rm > 0 ? mx / rm : 1.0, er_y = rm > 0 ? my / rm : 0.0;
            const double nr = (dx * er_x + dy * er_y) / p.r, nt = (-dx * er_y + dy * er_x) / p.r;
            // (2.10): σ = (1/Ω) Σ f r n n (compressive positive for repulsive f)
            a.srr += p.force * p.r * nr * nr;
            a.stt += p.force * p.r * nt * nt;
            // (2.11): C = (1/Ω) Σ (k_t + f/r) r² n n n n
            const double b = (p.tangent + p.force / p.r) * p.r * p.r;
            a.crrrr += b * nr * nr * nr * nr;
            a.ctttt += b * nt * nt * nt * nt;
            a.crrtt += b * nr * nr * nt * nt;
        });
    }, e.law());
    std::vector<Acc> sum(regions);
    for (std::size_t part = 0; part < Engine::pair_parts(); ++part)
        for (std::size_t g = 0; g < regions; ++g) sum[g] += acc[part * regions + g];
    for (int g = 0; g < nreg; ++g) {
        const Acc& a = sum[static_cast<std::size_t>(g)];
        const double r1 = r_in + g * w, r2 = r1 + w;
        const double area = kPi * (r2 * r2 - r1 * r1);
        RegionSample s{};
        s.time = t;
        s.delta_a_over_lc = delta_a;
        s.region = g;
        s.r_inner = r1;
        s.r_outer = r2;
        s.links = a.links;
        s.broken_fraction = a.links > 0 ? static_cast<double>(a.broken) / a.links : 0.0;
        s.kinetic = a.K;
        s.potential = a.P;
        s.rupture = a.D;
        s.sigma_r_over_K0 = a.srr / area / k0.K0;
        s.sigma_theta_over_K0 = a.stt / area / k0.K0;
        s.p_over_K0 = 0.5 * (s.sigma_r_over_K0 + s.sigma_theta_over_K0);
        s.tau_over_K0 = 0.5 * (s.sigma_r_over_K0 - s.sigma_theta_over_K0);
        const double rho = a.particles * kParticleMass / area;
        s.vol_strain = rho > 0 ? 1.0 - k0.rho / rho : 0.0;
        s.C_rrrr_over_K0 = a.crrrr / area / k0.K0;
        s.C_tttt_over_K0 = a.ctttt / area / k0.K0;
        s.C_rrtt_over_K0 = a.crrtt / area / k0.K0;
        // isotropic reading (A5–A8): C11 = mean of the normal components, C12 = C_rrθθ
        const double c11 = 0.5 * (a.crrrr + a.ctttt) / area, c12 = a.crrtt / area;
        if (c11 > 0) {
            const double nu_eps = c12 / c11;
            const double e_eps = c11 * (1.0 - nu_eps * nu_eps);
            s.nu = nu_eps / (1.0 + nu_eps);
            s.E_over_E0 = e_eps * (1.0 - s.nu * s.nu) / k0.E0;
        }
        out.push_back(s);
    }
}

/// boundary.mode = enlarge: the lattice follows from the request — its inscribed
/// radius holds the rim, the wave path C_L t_end and a margin (docs/scenes/lattice.md).
CavityConfig resolve_size(CavityConfig c) {
    if (c.boundary != BoundaryMode::enlarge || !c.delta_a_over_lc) return c;
    const ReducedConstants k0 = c.constants();
    const double t_end = *c.delta_a_over_lc / (c.rate_over_CL * k0.C_L);
    const double R = rim_radius_estimate(c.a0_over_lc) +
                     std::max(k0.C_L * t_end, c.region_count * c.min_region_width) + kEnlargeMargin;
    c.lattice.nx = static_cast<int>(std::ceil(2.0 * R)) + 1;
    c.lattice.ny = static_cast<int>(std::ceil(2.0 * R / kRowSpacing)) + 1;
    return c;
}

/// Ring width for the front detection [l_c] and the damage threshold on n/N (FrontSample);
/// the comminution threshold is the scene key cavity.comminuted_fraction (default 1/2).
constexpr double kFrontRingWidth = 1.0;
constexpr double kDamagedFraction = 0.02;

FrontSample sample_fronts(const Engine& e, double cx, double cy, double rim, double t, double comminuted_fraction) {
    // link counts per ring, per part of the links in parallel (integers: any order is exact)
    struct Rings {
        std::vector<int> total, broken;
        void count(std::size_t k, bool is_broken) {
            if (k >= total.size()) {
                total.resize(k + 1, 0);
                broken.resize(k + 1, 0);
            }
            ++total[k];
            broken[k] += is_broken;
        }
        void add(const Rings& q) {
            if (q.total.size() > total.size()) {
                total.resize(q.total.size(), 0);
                broken.resize(q.total.size(), 0);
            }
            for (std::size_t k = 0; k < q.total.size(); ++k) {
                total[k] += q.total[k];
                broken[k] += q.broken[k];
            }
        }
    };
    std::vector<Rings> parts(Engine::kPairParts);
    const int threads = e.threads();
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
    for (std::size_t part = 0; part < parts.size(); ++part) {
        const auto [l0, l1] = Engine::part_range(e.links(), part, parts.size());
        for (std::size_t l = l0; l < l1; ++l) {
            const LinkState st = e.link_state(l);
            if (st != LinkState::intact && st != LinkState::broken) continue;
            const auto a = e.link_i(l), b = e.link_j(l);
            const double mx = 0.5 * (e.x()[a] + e.x()[b]) - cx, my = 0.5 * (e.y()[a] + e.y()[b]) - cy;
            const double r = std::sqrt(mx * mx + my * my);
            if (r < rim) continue;
            parts[part].count(static_cast<std::size_t>((r - rim) / kFrontRingWidth), st == LinkState::broken);
        }
    }
    Rings all;
    for (const Rings& q : parts) all.add(q);
    const std::vector<int>& total = all.total;
    const std::vector<int>& broken = all.broken;
    FrontSample f{t, rim, rim, rim};
    std::size_t k = 0;
    while (k < total.size() && total[k] > 0 && broken[k] >= comminuted_fraction * total[k]) ++k;
    f.comminuted_front = rim + k * kFrontRingWidth;
    for (std::size_t m = total.size(); m-- > 0;)
        if (total[m] > 0 && broken[m] >= kDamagedFraction * total[m]) {
            f.damage_front = rim + (m + 1) * kFrontRingWidth;
            break;
        }
    return f;
}

}  // namespace

// ---- configuration helpers ----------------------------------------------------------------
CavityConfig CavityConfig::resolved() const { return resolve_size(*this); }

double CavityConfig::wave_arrival_time() const {
    const ReducedConstants k = constants();
    return (inscribed_radius(lattice.nx, lattice.ny) - rim_radius_estimate(a0_over_lc)) / k.C_L;
}

double CavityConfig::end_time() const {
    const double rate = rate_over_CL * constants().C_L;
    if (delta_a_over_lc) return *delta_a_over_lc / rate;
    return wave_arrival_time();
}

void CavityConfig::validate(const Scene* scene) const {
    if (boundary == BoundaryMode::enlarge && !delta_a_over_lc) {
        if (scene) throw scene->error("boundary.mode", "\"enlarge\" only together with cavity.delta_a_over_lc (the lattice is sized from it)");
        throw Error("lattice: boundary.mode = enlarge needs cavity.delta_a_over_lc");
    }
    if (boundary == BoundaryMode::enlarge) return resolve_size(*this).validate_sized(scene);
    validate_sized(scene);
}

void CavityConfig::validate_sized(const Scene* scene) const {
    auto err = [&](const char* key, const std::string& expected) -> void {
        if (scene) throw scene->error(key, expected);
        throw Error(std::string("lattice: ") + key + ": expected " + expected);
    };
    if (!(dt > 0.0)) err("integrator.dt", "a positive time step");
    if (!(lattice.alpha_l > 0.0 && lattice.alpha_l <= 1.0)) err("lattice.alpha_l", "a number in (0, 1]");
    if (!(lattice.beta_l >= 0.0 && lattice.beta_l <= 1.0)) err("lattice.beta_l", "a number in [0, 1]");
    if (!(lattice.eps_cr > 0.0)) err("lattice.eps_cr", "a positive critical strain");
    const double r_out = region_outer_radius.value_or(inscribed_radius(lattice.nx, lattice.ny) -
                                                      (boundary == BoundaryMode::absorbing ? absorbing_width : 0.0));
    const double width = (r_out - rim_radius_estimate(a0_over_lc)) / region_count;
    if (!(width >= min_region_width))
        err(region_outer_radius ? "regions.outer_radius_over_lc" : "lattice.nx",
            "a lattice large enough for " + std::to_string(region_count) + " averaging regions of at least " +
                std::to_string(min_region_width) + " l_c between the cavity and the outer radius (got width " +
                std::to_string(width) + " l_c)");
    if (region_outer_radius && *region_outer_radius > inscribed_radius(lattice.nx, lattice.ny))
        err("regions.outer_radius_over_lc", "a radius inside the lattice (<= " + std::to_string(inscribed_radius(lattice.nx, lattice.ny)) + ")");
    if (boundary == BoundaryMode::stop_at_wave && delta_a_over_lc) {
        const double max_da = wave_arrival_time() * rate_over_CL * constants().C_L;
        if (*delta_a_over_lc > max_da)
            err("cavity.delta_a_over_lc",
                "at most " + std::to_string(max_da) + " l_c on this lattice before the longitudinal wave reaches its edge; "
                "set boundary.mode = \"enlarge\" (a lattice sized from C_L and delta_a) or \"absorbing\"");
    }
    if (!(comminuted_fraction > 0.0 && comminuted_fraction <= 1.0)) err("cavity.comminuted_fraction", "a fraction n/N in (0, 1]");
    if (rim == RimLaw::wall) {
        const double omega_dt = std::sqrt(wall_stiffness_over_k * lattice.k_mean / kParticleMass) * dt;
        if (!(wall_stiffness_over_k > 0.0) || !(omega_dt <= kWallMaxOmegaDt))
            err("cavity.wall_stiffness_over_k",
                "a positive k_w / k_mean with sqrt(k_w/m) dt <= " + std::to_string(kWallMaxOmegaDt) + " (got " + std::to_string(omega_dt) +
                    "; at dt = " + std::to_string(dt) + " at most " +
                    std::to_string(kWallMaxOmegaDt * kWallMaxOmegaDt / (dt * dt) * kParticleMass / lattice.k_mean) + ")");
    }
    if (!(wall_damping_ratio >= 0.0 && wall_damping_ratio <= 1.0)) err("cavity.wall_damping_ratio", "a damping ratio in [0, 1]");
    if (!(end_time() > 0.0)) err("lattice.nx", "a lattice larger than the cavity (the wave reaches the edge at t <= 0)");
}

CavityConfig quick_variant(CavityConfig c) {
    c.lattice.nx = std::min(c.lattice.nx, 41);
    c.lattice.ny = std::min(c.lattice.ny, 47);
    c.boundary = BoundaryMode::stop_at_wave;
    c.delta_a_over_lc.reset();
    c.region_outer_radius.reset();
    c.a0_over_lc = std::min(c.a0_over_lc, 3.0);
    c.min_region_width = std::min(c.min_region_width, 1.0);
    return c;
}

// ---- checkpoints (docs/scenes/lattice_checkpoint.md) --------------------------------
std::uint64_t cavity_config_hash(const CavityConfig& c) { return experiment_config_hash("cavity", c); }

namespace {
/// The observers' series so far: traction, regions, fronts (their tables, Cavity.hpp).
std::string save_series(const CavityResult& r) {
    ByteWriter w;
    run::save_rows<TractionPoint>(w, kTractionColumns, r.traction);
    run::save_rows(w, kRegionTable, r.regions);
    run::save_rows<FrontSample>(w, kFrontColumns, r.fronts);
    return std::move(w.bytes());
}

void load_series(std::string_view bytes, const std::string& what, CavityResult& r) {
    const std::string section = what + " [series]";
    ByteReader rd(bytes, section);
    r.traction = run::load_rows<TractionPoint>(rd, kTractionColumns, section);
    r.regions = run::load_rows(rd, kRegionTable, section);
    r.fronts = run::load_rows<FrontSample>(rd, kFrontColumns, section);
    rd.expect_done();
}
}  // namespace

// ---- one realization ------------------------------------------------------------------------
CavityResult run_cavity(const CavityConfig& cfg_in, std::uint64_t realization, const RunControl& control) {
    const auto wall0 = std::chrono::steady_clock::now();
    cfg_in.validate();
    const CavityConfig cfg = resolve_size(cfg_in);
    const ReducedConstants k0 = cfg.constants();
    const double rate = cfg.rate_over_CL * k0.C_L;
    const Geometry g = make_disordered_lattice(cfg.lattice, cfg.seed, realization);
    Engine e(g, cfg.lattice, cfg.dt, cfg.threads);
    e.set_kernel(control.kernel);
    e.set_guards(cfg.guards);
    const double cx = 0.5 * (g.xmin + g.xmax), cy = 0.5 * (g.ymin + g.ymax);
    const std::unique_ptr<RimDriver> rim_ptr = make_rim(cfg, e, g, cx, cy, rate);
    RimDriver& rim = *rim_ptr;
    const double r_edge = inscribed_radius(cfg.lattice.nx, cfg.lattice.ny);
    if (cfg.boundary == BoundaryMode::absorbing) {
        // viscous layer: γ(s) = γ_max (s/w)² at depth s into the layer from its inner side
        std::vector<double> gamma(e.size(), 0.0);
        for (std::size_t i = 0; i < e.size(); ++i) {
            const double d = std::min({g.x[i] - g.xmin, g.xmax - g.x[i], g.y[i] - g.ymin, g.ymax - g.y[i]});
            const double s = cfg.absorbing_width - d;
            if (s > 0) gamma[i] = cfg.absorbing_gamma * (s / cfg.absorbing_width) * (s / cfg.absorbing_width);
        }
        e.set_damping(gamma);
    }
    double t_end = cfg.end_time();
    if (cfg.boundary == BoundaryMode::stop_at_wave && !cfg.delta_a_over_lc)
        t_end = (r_edge - rim.initial_radius()) / k0.C_L;
    const std::int64_t nsteps = static_cast<std::int64_t>(std::floor(t_end / cfg.dt + 1e-9));
    const double r_out = cfg.region_outer_radius.value_or(r_edge - (cfg.boundary == BoundaryMode::absorbing ? cfg.absorbing_width : 0.0));

    CavityResult res;
    res.realization = realization;
    res.particles = e.size();
    res.links = e.links();
    rim.start(e);

    // the loop (run/StepLoop.hpp): the stop request is polled every step, so a checkpoint is at
    // the step the signal came; a checkpoint holds the engine, the rim and the series
    run::StepLoop loop("cavity", realization, control, [&] { return cavity_config_hash(cfg); });
    run::keep_engine(loop, e);
    loop.keep(
        "rim", [&] { return rim.save(); }, [&](std::string_view bytes, const std::string& what) { rim.load(bytes, what, e); });
    loop.keep(
        "series", [&] { return save_series(res); },
        [&](std::string_view bytes, const std::string& what) { load_series(bytes, what, res); });
    loop.meta([&] {
        return nlohmann::json{{"time", e.time()},   {"steps_total", nsteps},       {"particles", e.size()},
                              {"links", e.links()}, {"seed", cfg.seed},            {"lattice_nx", cfg.lattice.nx},
                              {"lattice_ny", cfg.lattice.ny}};
    });
    const auto snapshot = [&] {
        if (control.on_snapshot) control.on_snapshot(realization, Frame{e.step_count(), e.time(), e, rim.radius(e.time())});
    };
    loop.advance([&] { e.step(rim_ptr.get()); }, [&] { return e.step_count(); }, nsteps)
        .at_last(cfg.delta_a_over_lc ? run::StopReason::expansion_reached : run::StopReason::wave_reached_edge)
        .on_start([&] {
            if (cfg.snapshot_every > 0) snapshot();
        })
        .observe(run::every_or_last(cfg.output_every, nsteps),
                 [&] {
                     const double t = e.time();
                     res.traction.push_back({t, rate * t, rim.take_traction() / k0.K0});
                     sample_regions(e, cfg, cx, cy, rim.radius(t), r_out, t, rate * t, res.regions);
                     res.fronts.push_back(sample_fronts(e, cx, cy, rim.radius(t), t, cfg.comminuted_fraction));
                 })
        .observe(cfg.snapshot_every > 0 ? run::every_or_last(cfg.snapshot_every, nsteps) : run::every(0), snapshot);
    const auto loop0 = std::chrono::steady_clock::now();
    const run::Outcome outcome = loop.run();
    res.stop_reason = outcome.reason;
    res.resumed_from_step = outcome.resumed_from;
    res.checkpoints_written = outcome.checkpoints_written;
    res.checkpoint_failures = outcome.checkpoint_failures;
    const double wall_before = outcome.earlier_wall_time_s;
    res.loop_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop0).count();
    if (control.on_finish) control.on_finish(realization, Frame{e.step_count(), e.time(), e, rim.radius(e.time())});
    res.steps = e.step_count();
    res.end_time = e.time();
    res.contact_rebuilds = e.contact_rebuilds();
    res.final_energies = e.energies();
    res.wall_time_s = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double loop_steps = static_cast<double>(res.steps - std::max<std::int64_t>(0, res.resumed_from_step));
    res.particle_steps_per_s = res.loop_wall_time_s > 0 ? loop_steps * e.size() / res.loop_wall_time_s : 0.0;
    return res;
}

// ---- ensembles --------------------------------------------------------------------------------
TractionStats traction_stats(const std::vector<CavityResult>& runs) {
    TractionStats st;
    if (runs.empty()) return st;
    std::size_t rows = runs[0].traction.size();
    for (const auto& r : runs) rows = std::min(rows, r.traction.size());
    const double n = static_cast<double>(runs.size());
    for (std::size_t k = 0; k < rows; ++k) {
        double s = 0.0;
        for (const auto& r : runs) s += r.traction[k].sigma_r_over_K0;
        const double mean = s / n;
        double v = 0.0;
        for (const auto& r : runs) v += (r.traction[k].sigma_r_over_K0 - mean) * (r.traction[k].sigma_r_over_K0 - mean);
        st.time.push_back(runs[0].traction[k].time);
        st.delta_a_over_lc.push_back(runs[0].traction[k].delta_a_over_lc);
        st.mean.push_back(mean);
        st.std.push_back(runs.size() > 1 ? std::sqrt(v / (n - 1.0)) : 0.0);
    }
    return st;
}

EnsembleResult run_cavity_ensemble(const CavityConfig& config, int realizations, int threads,
                                   const RunControl& control) {
    const auto wall0 = std::chrono::steady_clock::now();
    EnsembleResult er;
    er.runs.resize(static_cast<std::size_t>(std::max(0, realizations)));
    CavityConfig inner = config;
    inner.threads = 1;  // parallel over realizations; each one serial
    std::vector<std::string> errors(er.runs.size());
    std::vector<std::exception_ptr> failures(er.runs.size());
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 1)
    for (int r = 0; r < realizations; ++r) {
        try {
            er.runs[r] = run_cavity(inner, static_cast<std::uint64_t>(r), control);
        } catch (...) {
            failures[r] = std::current_exception();
        }
    }
    for (auto& f : failures)
        if (f) std::rethrow_exception(f);
    er.traction = traction_stats(er.runs);
    if (!er.runs.empty()) {
        std::size_t rows = er.runs[0].regions.size();
        for (const auto& r : er.runs) rows = std::min(rows, r.regions.size());
        const double n = static_cast<double>(er.runs.size());
        for (std::size_t k = 0; k < rows; ++k) {
            RegionSample m = er.runs[0].regions[k];
            auto avg = [&](double RegionSample::*f) {
                double s = 0.0;
                for (const auto& r : er.runs) s += r.regions[k].*f;
                m.*f = s / n;
            };
            for (auto f : {&RegionSample::broken_fraction, &RegionSample::kinetic, &RegionSample::potential,
                           &RegionSample::rupture, &RegionSample::sigma_r_over_K0, &RegionSample::sigma_theta_over_K0,
                           &RegionSample::p_over_K0, &RegionSample::tau_over_K0, &RegionSample::vol_strain,
                           &RegionSample::C_rrrr_over_K0, &RegionSample::C_tttt_over_K0, &RegionSample::C_rrtt_over_K0,
                           &RegionSample::E_over_E0, &RegionSample::nu})
                avg(f);
            er.regions_mean.push_back(m);
        }
    }
    er.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return er;
}

}  // namespace brittle::lattice
