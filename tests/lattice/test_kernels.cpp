// The link force loops' instruction-set paths (lattice/src/kernels): every path this CPU
// runs against the others, on the stencil, the ELL and the periodic ELL loop.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/Engine.hpp"

using namespace brittle;
using namespace brittle::lattice;

namespace {

constexpr KernelIsa kPaths[] = {KernelIsa::avx512, KernelIsa::avx2, KernelIsa::baseline};

bool runs(KernelIsa isa) {
    try {
        return resolve_kernel(isa) == isa;
    } catch (const Error&) {
        return false;
    }
}

enum class Layout { stencil, ell, periodic };

/// A small disordered lattice with breaking and contacts on, squeezed and shaken so that
/// links break and contacts form (the cases every branch of the law sees), after `steps`
/// velocity-Verlet steps on path `isa`.
Engine run(KernelIsa isa, Layout layout, int steps, int threads = 1) {
    LatticeParams p;
    p.nx = 30;
    p.ny = 34;
    p.breaking = true;
    p.periodic_x = layout == Layout::periodic;
    const Geometry g = make_disordered_lattice(p, 8, 0);
    Engine e(g, p, 0.001, threads);
    REQUIRE(e.set_kernel(isa) == isa);
    REQUIRE(e.set_stencil(layout == Layout::stencil) == (layout == Layout::stencil));
    for (std::size_t i = 0; i < e.size(); ++i) {
        RandomStream rs(6, 0, i);
        e.mutable_x()[i] += rs.normal(0.0, 0.12);
        e.mutable_y()[i] += rs.normal(0.0, 0.12);
        e.mutable_vx()[i] = rs.normal(0.0, 0.5);
        e.mutable_vy()[i] = rs.normal(0.0, 0.5);
    }
    e.remove_particle(400);
    e.compute_forces();
    for (int s = 0; s < steps; ++s) e.step();
    return e;
}

template <class A, class B>
double max_abs_difference(const A& a, const B& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

const char* layout_name(Layout l) { return l == Layout::stencil ? "stencil" : (l == Layout::ell ? "ELL" : "periodic ELL"); }

}  // namespace

TEST_CASE("lattice kernels: automatic resolves to a path this CPU runs; the baseline runs everywhere",
          "[lattice][kernels]") {
    const KernelIsa best = resolve_kernel(KernelIsa::automatic);
    CHECK(best != KernelIsa::automatic);
    CHECK(runs(best));
    CHECK(runs(KernelIsa::baseline));
    // the best path is the widest one the CPU runs
    for (KernelIsa isa : kPaths) {
        if (!runs(isa)) continue;
        CHECK(best == isa);
        break;
    }
    CHECK(std::string(kernel_isa_name(KernelIsa::avx2)) == "avx2");
    // an engine takes the best path unless told otherwise
    LatticeParams p;
    p.nx = 10;
    p.ny = 12;
    Engine e(make_disordered_lattice(p, 1, 0), p, 0.001);
    CHECK(e.kernel() == best);
    for (KernelIsa isa : kPaths) {
        if (runs(isa)) continue;
        INFO(kernel_isa_name(isa) << " is not run by this CPU: requesting it is an error naming the paths it runs");
        CHECK_THROWS_WITH(e.set_kernel(isa), Catch::Contains("does not run on this CPU") && Catch::Contains("baseline"));
        CHECK(e.kernel() == best);
    }
}

TEST_CASE("lattice kernels: the AVX-512 and AVX2 paths give the same bits", "[lattice][kernels]") {
    if (!runs(KernelIsa::avx512) || !runs(KernelIsa::avx2)) {
        WARN("this CPU does not run both AVX-512 and AVX2: nothing to compare");
        return;
    }
    for (Layout layout : {Layout::stencil, Layout::ell, Layout::periodic}) {
        INFO(layout_name(layout));
        const Engine a = run(KernelIsa::avx512, layout, 150);
        const Engine b = run(KernelIsa::avx2, layout, 150);
        CHECK(a.broken_links().size() > 0);
        CHECK(a.x() == b.x());
        CHECK(a.y() == b.y());
        CHECK(a.vx() == b.vx());
        CHECK(a.vy() == b.vy());
        CHECK(a.broken_links() == b.broken_links());
    }
}

TEST_CASE("lattice kernels: the baseline path agrees with the widest one to round-off", "[lattice][kernels]") {
    const KernelIsa wide = resolve_kernel(KernelIsa::automatic);
    if (wide == KernelIsa::baseline) {
        WARN("this CPU runs the baseline path only: nothing to compare");
        return;
    }
    for (Layout layout : {Layout::stencil, Layout::ell, Layout::periodic}) {
        INFO(layout_name(layout));
        // one force evaluation: the paths differ only by FMA contraction, a few ulp of each
        // term; a link force is ~50 operations, so 1e-13 of the largest force bounds it
        const Engine a0 = run(wide, layout, 0);
        const Engine b0 = run(KernelIsa::baseline, layout, 0);
        double fmax = 0.0;
        for (double f : a0.fx()) fmax = std::max(fmax, std::abs(f));
        const double df = std::max(max_abs_difference(a0.fx(), b0.fx()), max_abs_difference(a0.fy(), b0.fy()));
        INFO("max |f| " << fmax << ", max force difference " << df);
        CHECK(fmax > 1.0);
        CHECK(df <= 1e-13 * fmax);  // seen: 8.5e-14 of 158, i.e. 5e-16 of the largest force
        // 150 steps: the difference grows with the dynamics but stays far below the
        // lattice's length scale; the same links break
        const Engine a = run(wide, layout, 150);
        const Engine b = run(KernelIsa::baseline, layout, 150);
        const double dx = std::max(max_abs_difference(a.x(), b.x()), max_abs_difference(a.y(), b.y()));
        INFO("max position difference after 150 steps " << dx);
        CHECK(dx <= 1e-12);  // seen: 7e-15 (2 ulp of a coordinate ~30) on AMD EPYC, AVX-512 against baseline
        CHECK(a.broken_links().size() > 0);
        CHECK(a.broken_links() == b.broken_links());
    }
}

TEST_CASE("lattice kernels: on every path, two threads give the bits of one", "[lattice][kernels]") {
    for (KernelIsa isa : kPaths) {
        if (!runs(isa)) continue;
        for (Layout layout : {Layout::stencil, Layout::ell, Layout::periodic}) {
            INFO(kernel_isa_name(isa) << ", " << layout_name(layout));
            const Engine a = run(isa, layout, 150, 1);
            const Engine b = run(isa, layout, 150, 2);
            CHECK(a.broken_links().size() > 0);
            CHECK(a.x() == b.x());
            CHECK(a.y() == b.y());
            CHECK(a.vx() == b.vx());
            CHECK(a.broken_links() == b.broken_links());
        }
    }
}
