// What the MD experiments (Taylor, planar impact) share: their [md] table, the engine's MD
// part and their checkpoint sections.
#include "brittle/lattice/experiments/MdExperiment.hpp"

#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Output.hpp"
#include "brittle/lattice/md/Box.hpp"
#include "brittle/lattice/md/Checkpoint.hpp"

namespace brittle::lattice {
namespace {
/// Both tests' time step δt [t0] (scenes/taylor_*.toml, plate_impact_*.toml) and its range.
constexpr double kLjTestDt = 0.005, kLjTestMaxDt = 0.05;
/// Both tests' pair cutoff [r0] and its range: beyond the first neighbours, at most 5 r0.
constexpr double kLjTestCutoff = 1.5, kLjTestMinCutoff = 1.0, kLjTestMaxCutoff = 5.0;
/// The free box's margin around the atoms [r0] (it only orients the cell list).
constexpr double kFreeBoxMargin = 10.0;

/// A big non-periodic box: on a free axis the edge vectors only orient the cell list.
md::Box free_box(const Geometry& g) {
    return md::Box::rectangular(g.xmax - g.xmin + kFreeBoxMargin, g.ymax - g.ymin + kFreeBoxMargin, false, false);
}
}  // namespace

md::MdConfig lj_test_md(md::UnitSystem units) {
    md::MdConfig c;
    c.potential = md::PotentialKind::lennard_jones;
    c.cutoff = kLjTestCutoff;
    c.dt = kLjTestDt;
    c.units = units;
    return c;
}

md::MdKeys lj_test_md_keys() {
    md::MdKeys keys;
    keys.potential = false;
    keys.cutoff = Range::open(kLjTestMinCutoff, kLjTestMaxCutoff);
    keys.dt = Range::open(0.0, kLjTestMaxDt);
    return keys;
}

void describe_lj_test_md(schema::Visitor& v, md::MdConfig& c, double& bond_cutoff) {
    md::describe(v, c, lj_test_md_keys());
    v.number("md.bond_cutoff", bond_cutoff, Range::open(kLjTestMinCutoff, kLjTestMaxCutoff), "r0",
             "fragments and lost bonds: atoms closer than this are bonded");
}

md::MdConfig read_lj_test_md(Scene& s, const md::MdConfig& start, double& bond_cutoff) {
    md::MdConfig c = start;
    schema::SceneReader reader(s);
    describe_lj_test_md(reader, c, bond_cutoff);
    if (bond_cutoff > c.cutoff) throw s.error("md.bond_cutoff", "a bond cutoff <= md.cutoff");
    return c;
}

std::shared_ptr<md::PairTerm> set_up_md(Engine& e, const Geometry& g, const md::MdConfig& c) {
    auto pair = md::attach_pair_term(e, c.pair_potential(), c.cutoff, free_box(g), c.skin);
    e.set_integrator(c.make_integrator());
    e.set_guards(c.guards(e.guards()));
    return pair;
}

void publish_snapshot(const RunControl& control, const Engine& e) {
    if (control.on_snapshot) control.on_snapshot(0, Frame{e.step_count(), e.time(), e, 0.0});
}

void keep_md_run(run::StepLoop& loop, Engine& e, md::PairTerm& pair) {
    run::keep_engine(loop, e);
    loop.keep(
        "pairs", [&pair] { return md::encode_pair_list(pair); },
        [&pair](std::string_view b, const std::string& what) { md::restore_pair_list(pair, b, what); });
    loop.keep(
        "integrator", [&e] { return md::encode_integrator(e); },
        [&e](std::string_view b, const std::string& what) { md::restore_integrator(e.integrator(), b, what); });
}

}  // namespace brittle::lattice
