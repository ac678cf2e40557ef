// md: Appendix C — under hydrostatic load the plain Parrinello–Rahman cell picks up a
// net rotation and a spurious shear, the Li–Johnson cell does not.
#include <catch2/catch.hpp>

#include <cmath>

#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"
#include "brittle/lattice/md/Thermostat.hpp"
#include "brittle/lattice/md/VariableCell.hpp"

using namespace brittle::lattice;
using namespace brittle::lattice::md;

namespace {
struct CellRun {
    CellStrain max_strain;  ///< largest |rotation| and shear over the run
    CellStrain end;
};
/// 8 × 8 triangular LJ crystal in its own oblique periodic cell a = (8, 0), b = (4, 4√3)
/// (h not symmetric), at rest or with thermal noise T, under hydrostatic p_e, 4000 steps.
CellRun run(CellDynamics kind, double p_e, double T) {
    const int n = 8;
    Geometry g;
    for (int r = 0; r < n; ++r)
        for (int q = 0; q < n; ++q) {
            g.x.push_back(q + 0.5 * r);
            g.y.push_back(r * 0.5 * std::sqrt(3.0));
        }
    const Box box{static_cast<double>(n), 0.0, 0.5 * n, 0.5 * std::sqrt(3.0) * n, true, true};
    Engine e(g, md_params(), 0.005);
    if (T > 0) thermalize(e, T, 17);
    auto pair = attach_pair_term(e, LennardJones{}, kLammpsLjCutoff, box, 0.3);
    // W: the cell's period under the imbalance should be several t0 (Andersen: ~ L/C_L)
    e.set_integrator(std::make_unique<VariableCell>(pair, kind, 5.0, p_e));
    Guards gd;
    gd.check_energy = false;
    e.set_guards(gd);
    CellRun out;
    for (int s = 0; s < 4000; ++s) {
        e.step();
        const CellStrain c = cell_strain(box, pair->box());
        out.max_strain.rotation = std::max(out.max_strain.rotation, std::abs(c.rotation));
        out.max_strain.shear = std::max(out.max_strain.shear, c.shear);
        out.end = c;
    }
    return out;
}
}  // namespace

TEST_CASE("md variable cell (App. C): hydrostatic load rotates and shears the PR cell, not the Li-Johnson cell", "[md]") {
    const double p_e = 5.0;  // hydrostatic compression [ε/r0²], a few % areal strain
    const CellRun pr = run(CellDynamics::parrinello_rahman, p_e, 0.0);
    const CellRun lj = run(CellDynamics::li_johnson, p_e, 0.0);
    INFO("PR: rotation " << pr.max_strain.rotation << " shear " << pr.max_strain.shear << " areal " << pr.end.areal);
    INFO("LJ: rotation " << lj.max_strain.rotation << " shear " << lj.max_strain.shear << " areal " << lj.end.areal);
    // both compress (the load is felt) ...
    CHECK(pr.end.areal < -0.005);
    CHECK(lj.end.areal < -0.005);
    // ... PR with a spurious shear (its cell force Ω (π − p) h^{−T} is not ∝ h for an oblique
    // cell), Li–Johnson isotropically (roundoff only).  At rest PR keeps skew(ḣ hᵀ) = 0, so no
    // rotation yet (measured 1.5e-15 rad; shear 0.050 vs 2.8e-15)
    CHECK(pr.max_strain.shear > 1e-2);
    CHECK(lj.max_strain.shear < 1e-10);
    CHECK(lj.max_strain.rotation < 1e-10);
    // with thermal noise (T = 0.01) the PR cell picks up a net rotation (measured 6.0e-4 rad
    // within 20 t0), the Li–Johnson cell only second-order wobble (measured 2.7e-6 rad)
    const CellRun prT = run(CellDynamics::parrinello_rahman, p_e, 0.01);
    const CellRun ljT = run(CellDynamics::li_johnson, p_e, 0.01);
    INFO("T = 0.01: PR rotation " << prT.max_strain.rotation << ", LJ rotation " << ljT.max_strain.rotation
                                  << "; shear " << prT.max_strain.shear << " / " << ljT.max_strain.shear);
    CHECK(prT.max_strain.rotation > 1e-4);
    CHECK(ljT.max_strain.rotation < 0.02 * prT.max_strain.rotation);
    CHECK(ljT.max_strain.shear < 0.2 * prT.max_strain.shear);
}
