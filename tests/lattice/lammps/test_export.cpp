// brittle-lattice export-lammps: the files the exporter writes — counts against
// the Engine, a round trip of positions and rest lengths, the bond tables (monotonic,
// F = −dE/dr), the stated quantisation error, the refusals.  The runs of the deck by
// `lmp` are in test_lmp.cpp (skipped when lmp is absent).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <map>
#include <set>
#include <sstream>

#include "LammpsFiles.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/lattice/LammpsExport.hpp"

namespace fs = std::filesystem;
using namespace brittle;
using namespace brittle::lattice;
using namespace brittle::lattice::testing;

namespace {

fs::path work_dir(const std::string& name) {
    const char* b = std::getenv("BRITTLE_BUILD");
    const fs::path d = fs::path(b ? b : BRITTLE_BUILD_DIR) / "test-lammps-export" / name;
    fs::remove_all(d);
    return d;
}

/// A 13 × 15 lattice with the book's disorder and law (α_l = 0.01, β_l = 0.6, B = 5, ε_cr = 0.1 %).
CavityConfig tiny_cavity() {
    CavityConfig c;
    c.lattice.nx = 13;
    c.lattice.ny = 15;
    c.region_count = 2;
    c.seed = 7;
    return c;
}

/// Options with short tables (the tests that do not look at the tables write less).
LammpsExportOptions small_tables() {
    LammpsExportOptions o;
    o.table_points = 21;
    return o;
}

/// Index of the particle the cavity nucleation removes (Cavity.cpp: the one nearest the centre).
std::size_t central_particle(const Geometry& g) {
    const double cx = 0.5 * (g.xmin + g.xmax), cy = 0.5 * (g.ymin + g.ymax);
    std::size_t best = 0;
    for (std::size_t i = 1; i < g.size(); ++i)
        if (std::hypot(g.x[i] - cx, g.y[i] - cy) < std::hypot(g.x[best] - cx, g.y[best] - cy)) best = i;
    return best;
}

}  // namespace

TEST_CASE("lammps export: atom, bond and type counts match the Engine", "[lattice][lammps]") {
    const CavityConfig cfg = tiny_cavity();
    const fs::path dir = work_dir("counts");
    LammpsExportOptions opt = small_tables();
    opt.realization = 2;
    opt.r0_resolution = opt.k_resolution = 0.0;  // one class per distinct double
    const LammpsExportSummary s = export_lammps(cfg, opt, dir);
    const Geometry g = make_disordered_lattice(cfg.lattice, cfg.seed, opt.realization);
    Engine e(g, cfg.lattice, cfg.dt);
    e.remove_particle(central_particle(g));
    std::size_t live = 0, intact = 0, contact_only = 0;
    std::set<std::pair<double, double>> distinct_links, distinct_contacts;
    for (std::size_t i = 0; i < e.size(); ++i) live += !e.removed(i);
    for (std::size_t l = 0; l < e.links(); ++l) {
        if (e.link_state(l) == LinkState::intact) {
            ++intact;
            distinct_links.insert({e.link_r0(l), e.link_k(l)});
        } else if (e.link_state(l) == LinkState::contact_only) {
            ++contact_only;
            distinct_contacts.insert({e.link_r0(l), e.link_k(l)});
        }
    }
    const DataFile d = read_data_file(dir / "data.lammps");
    CHECK(d.atoms == static_cast<std::int64_t>(live));
    CHECK(d.atom.size() == live);
    CHECK(s.removed == 1);
    CHECK(s.links == intact);
    CHECK(s.contact_only == contact_only);
    // every link is a tension and a compression bond; a contact_only pair one compression bond
    CHECK(d.bonds == static_cast<std::int64_t>(2 * intact + contact_only));
    CHECK(d.bond.size() == 2 * intact + contact_only);
    // exact mode: one class per distinct (r0, k), two types per link class
    CHECK(d.bond_types == static_cast<std::int64_t>(2 * distinct_links.size() + distinct_contacts.size()));
    CHECK(s.classes.size() == static_cast<std::size_t>(d.bond_types));
    CHECK(d.atom_types == (cfg.lattice.contacts ? 42 : 1));  // lattice-site types for the pair contact
    CHECK(s.max_prestrain == 0.0);
    CHECK(s.max_k_error == 0.0);
    // one fix bond/break per tension type (breaking) and per compression type (release)
    const std::string breaks = slurp(dir / "breaks.lammps");
    const std::regex fix_line("\nfix brk");
    const auto fixes = std::distance(std::sregex_iterator(breaks.begin(), breaks.end(), fix_line), std::sregex_iterator());
    CHECK(fixes == d.bond_types);
    // perimeter particles: molecule 1, moving radially at the rim speed
    std::size_t perim = 0;
    for (const auto& a : d.atom)
        if (a.mol == 1) {
            ++perim;
            const auto v = d.velocity.at(a.id);
            CHECK(std::hypot(v[0], v[1]) == Approx(s.rim_speed).epsilon(1e-12));
            // radial: v ∥ (x − c)
            CHECK(std::abs(v[0] * (a.y - s.center_y) - v[1] * (a.x - s.center_x)) < 1e-12);
        }
    CHECK(perim == s.perimeter);
    CHECK(perim >= 3);
}

TEST_CASE("lammps export: positions and rest lengths round-trip exactly", "[lattice][lammps]") {
    const CavityConfig cfg = tiny_cavity();
    const fs::path dir = work_dir("roundtrip");
    const LammpsExportSummary s = export_lammps(cfg, small_tables(), dir);
    const Geometry g = make_disordered_lattice(cfg.lattice, cfg.seed, 0);
    const std::size_t gone = central_particle(g);
    const DataFile d = read_data_file(dir / "data.lammps");
    // ids 1 … N over the live particles in index order, positions written shortest-exact (%.17g)
    std::vector<std::size_t> index_of_id(1, 0);
    for (std::size_t i = 0; i < g.size(); ++i)
        if (i != gone) index_of_id.push_back(i);
    REQUIRE(d.atom.size() + 1 == index_of_id.size());
    for (const auto& a : d.atom) {
        const std::size_t i = index_of_id.at(static_cast<std::size_t>(a.id));
        CHECK(a.x == g.x[i]);
        CHECK(a.y == g.y[i]);
        CHECK(a.z == 0.0);
    }
    // each bond's class carries the exact rest length and stiffness of its link
    std::map<std::pair<std::int32_t, std::int32_t>, std::size_t> link_of;
    for (std::size_t l = 0; l < g.links(); ++l) link_of[{g.link_i[l], g.link_j[l]}] = l;
    std::size_t tension = 0, compression = 0;
    for (const auto& b : d.bond) {
        const auto i = static_cast<std::int32_t>(index_of_id.at(static_cast<std::size_t>(b.a)));
        const auto j = static_cast<std::int32_t>(index_of_id.at(static_cast<std::size_t>(b.b)));
        const std::size_t l = link_of.at({std::min(i, j), std::max(i, j)});
        const LammpsBondClass& c = s.classes.at(static_cast<std::size_t>(b.type - 1));
        CHECK(c.r0 == g.link_r0[l]);
        CHECK(c.k == g.link_k[l]);
        // the rest length is the initial distance: the data file starts stress-free
        CHECK(std::hypot(g.x[j] - g.x[i], g.y[j] - g.y[i]) == Approx(c.r0).epsilon(1e-14));
        (c.kind == LammpsBondClass::Kind::tension ? tension : compression)++;
        if (c.kind == LammpsBondClass::Kind::tension) CHECK(c.r_break == Approx(c.r0 * (1.0 + cfg.lattice.eps_cr)).epsilon(1e-15));
    }
    CHECK(tension == s.links);
    CHECK(compression == s.links + s.contact_only);
}

TEST_CASE("lammps export: bond tables are monotonic, r0 on a node, F = -dE/dr", "[lattice][lammps]") {
    const CavityConfig cfg = tiny_cavity();
    const fs::path dir = work_dir("tables");
    LammpsExportOptions opt;
    opt.table_points = 201;
    const LammpsExportSummary s = export_lammps(cfg, opt, dir);
    const double B = cfg.lattice.wall_B;
    std::size_t checked = 0;
    for (const auto& entry : fs::directory_iterator(dir / "tables")) {
        for (const TableSection& t : read_tables(entry.path())) {
            const std::size_t type = std::stoul(t.key.substr(1));
            const LammpsBondClass& c = s.classes.at(type - 1);
            REQUIRE(t.r.size() == static_cast<std::size_t>(opt.table_points));
            const double h = (c.r_hi - c.r_lo) / (opt.table_points - 1);
            // the table covers compression to (1 − compression_range) r0 and the breaking/release length
            CHECK(t.r.front() <= c.r0 * (1.0 - opt.compression_range) + 1e-12);
            CHECK(t.r.back() >= (c.r_break > 0 ? c.r_break : c.r0) + 0.99 * opt.tension_margin);
            CHECK(std::count(t.r.begin(), t.r.end(), c.r0) == 1);
            // d²f/dr² = (k B / r0) e^{B(1 − r/r0)} on the Born–Mayer branch (2.16), largest at the
            // table's lower end: the trapezoid bound ΔE/Δr + (f_i + f_{i+1})/2 ≤ h² max|f''| / 12
            const double fpp = c.k * B / c.r0 * std::exp(B * (1.0 - t.r.front() / c.r0));
            double worst_spacing = 0.0, worst_rise = 0.0, worst_dE = 0.0, worst_hooke = 0.0;
            const double dE_bound = h * h * fpp / 12.0 + 1e-12 * c.k;
            for (std::size_t i = 0; i + 1 < t.r.size(); ++i) {
                worst_spacing = std::max(worst_spacing, std::abs(t.r[i + 1] - t.r[i] - h) / h);
                worst_rise = std::max(worst_rise, t.f[i + 1] - t.f[i]);  // force decreases with r (a stable law)
                const double dEdr = (t.e[i + 1] - t.e[i]) / (t.r[i + 1] - t.r[i]);
                worst_dE = std::max(worst_dE, std::abs(dEdr + 0.5 * (t.f[i] + t.f[i + 1])) / dE_bound);
            }
            // the Hookean branch exactly: f = −k (r − r0) above r0 (tension), 0 below; compression: 0 above r0
            for (std::size_t i = 0; i < t.r.size(); ++i) {
                const double want = c.kind == LammpsBondClass::Kind::tension ? (t.r[i] > c.r0 ? -c.k * (t.r[i] - c.r0) : 0.0)
                                                                             : (t.r[i] >= c.r0 ? 0.0 : t.f[i]);
                worst_hooke = std::max(worst_hooke, std::abs(t.f[i] - want) / c.k);
            }
            INFO("type " << type);
            CHECK(worst_spacing < 1e-9);
            CHECK(worst_rise <= 1e-15);
            CHECK(worst_dE <= 1.0);
            CHECK(worst_hooke <= 1e-12);
            ++checked;
        }
    }
    CHECK(checked == s.classes.size());
}

TEST_CASE("lammps export: an ideal lattice is one class (round-off merged)", "[lattice][lammps]") {
    CavityConfig cfg = tiny_cavity();
    cfg.lattice.alpha_l = 1.0;
    cfg.lattice.beta_l = 1.0;
    const LammpsExportSummary s = export_lammps(cfg, small_tables(), work_dir("ideal"));
    REQUIRE(s.classes.size() == 2);  // its tension and its compression bond type
    CHECK(s.classes[0].kind == LammpsBondClass::Kind::tension);
    CHECK(s.classes[1].kind == LammpsBondClass::Kind::compression);
    CHECK(s.classes[0].r0 == Approx(1.0).epsilon(1e-14));
    CHECK(s.classes[0].k == cfg.lattice.k_mean);
    CHECK(s.max_prestrain < 1e-14);
    CHECK(s.max_k_error == 0.0);
}

TEST_CASE("lammps export: the pair contact is off exactly between lattice neighbours", "[lattice][lammps]") {
    CavityConfig cfg = tiny_cavity();
    cfg.lattice.nx = 17;  // wider than the type period (7 columns, 6 rows)
    cfg.lattice.ny = 15;
    const fs::path dir = work_dir("pairs");
    (void)export_lammps(cfg, small_tables(), dir);
    const DataFile d = read_data_file(dir / "data.lammps");
    REQUIRE(d.atom_types == 42);
    // pair_coeffs.lammps: "pair_coeff a b none" or "pair_coeff a b table ..."
    std::map<std::pair<long, long>, bool> on;
    const std::string pc = slurp(dir / "pair_coeffs.lammps");
    const std::regex line("pair_coeff (\\d+) (\\d+) (\\S+)");
    for (auto it = std::sregex_iterator(pc.begin(), pc.end(), line); it != std::sregex_iterator(); ++it)
        on[{std::stol((*it)[1].str()), std::stol((*it)[2].str())}] = (*it)[3].str() == "table";
    CHECK(on.size() == 42u * 43u / 2u);
    auto contact = [&](long a, long b) { return on.at({std::min(a, b), std::max(a, b)}); };
    // the site of every particle from the ideal lattice, linked pairs from the Geometry
    const Geometry g = make_disordered_lattice(cfg.lattice, cfg.seed, 0);
    const std::size_t gone = central_particle(g);
    std::vector<std::size_t> index_of_id(1, 0);
    for (std::size_t i = 0; i < g.size(); ++i)
        if (i != gone) index_of_id.push_back(i);
    std::map<std::size_t, long> type_of;
    for (const auto& a : d.atom) type_of[index_of_id.at(static_cast<std::size_t>(a.id))] = a.type;
    std::set<std::pair<std::size_t, std::size_t>> linked;
    for (std::size_t l = 0; l < g.links(); ++l)
        if (g.link_state[l] == LinkState::intact) linked.insert({g.link_i[l], g.link_j[l]});  // not contact_only
    std::size_t n_linked = 0, n_other = 0;
    const int nx = cfg.lattice.nx;
    for (const auto& [i, ti] : type_of)
        for (const auto& [j, tj] : type_of) {
            if (j <= i) continue;
            const int dr = static_cast<int>(j) / nx - static_cast<int>(i) / nx, dc = static_cast<int>(j) % nx - static_cast<int>(i) % nx;
            if (dr > 2 || dc < -3 || dc > 3) continue;  // the neighbourhood the type period resolves
            if (linked.count({i, j})) {
                ++n_linked;
                CHECK_FALSE(contact(ti, tj));
            } else {
                ++n_other;
                CHECK(contact(ti, tj));
            }
        }
    CHECK(n_linked > 300);
    CHECK(n_other > 1000);
}

TEST_CASE("lammps export: coarser classes state their prestrain and stiffness error", "[lattice][lammps]") {
    CavityConfig cfg = tiny_cavity();
    cfg.lattice.alpha_l = 0.9;  // mild geometric disorder: rest lengths within ±0.1 l_c
    const fs::path dir = work_dir("classes");
    LammpsExportOptions opt = small_tables();
    opt.r0_resolution = 1e-2;
    opt.k_resolution = 0.1;
    const LammpsExportSummary s = export_lammps(cfg, opt, dir);
    const LammpsExportSummary exact = export_lammps(cfg, small_tables(), work_dir("classes_exact"));
    CHECK(s.classes.size() < exact.classes.size() / 2);
    CHECK(s.max_prestrain <= opt.r0_resolution);
    CHECK(s.max_k_error <= opt.k_resolution);
    CHECK(s.max_prestrain > 0.0);
    CHECK(s.rms_prestrain <= s.max_prestrain);
    // recompute the stated errors from the files
    const Geometry g = make_disordered_lattice(cfg.lattice, cfg.seed, 0);
    const std::size_t gone = central_particle(g);
    std::vector<std::size_t> index_of_id(1, 0);
    for (std::size_t i = 0; i < g.size(); ++i)
        if (i != gone) index_of_id.push_back(i);
    double max_pre = 0.0;
    for (const auto& b : read_data_file(dir / "data.lammps").bond) {
        const auto i = index_of_id.at(static_cast<std::size_t>(b.a)), j = index_of_id.at(static_cast<std::size_t>(b.b));
        const double r0 = std::hypot(g.x[j] - g.x[i], g.y[j] - g.y[i]);
        max_pre = std::max(max_pre, std::abs(r0 / s.classes.at(static_cast<std::size_t>(b.type - 1)).r0 - 1.0));
    }
    CHECK(max_pre == Approx(s.max_prestrain).epsilon(1e-9));
}

TEST_CASE("lammps export: what LAMMPS cannot express is refused by name", "[lattice][lammps]") {
    CavityConfig cfg = tiny_cavity();
    cfg.boundary = BoundaryMode::absorbing;
    cfg.absorbing_width = 2.0;
    CHECK_THROWS_AS(export_lammps(cfg, small_tables(), work_dir("absorbing")), ValidityError);
    LammpsExportOptions few = small_tables();
    few.max_types = 10;  // the tiny lattice has ~1000
    CHECK_THROWS_AS(export_lammps(tiny_cavity(), few, work_dir("types")), ValidityError);
    LammpsExportOptions bad;
    bad.break_every = 0;
    CHECK_THROWS_AS(export_lammps(tiny_cavity(), bad, work_dir("bad")), Error);
}

TEST_CASE("lammps export: the deck names only files the export wrote", "[lattice][lammps]") {
    const fs::path dir = work_dir("deck");
    const LammpsExportSummary s = export_lammps(tiny_cavity(), small_tables(), dir);
    const std::string deck = slurp(dir / "in.lammps");
    for (const char* f : {"read_data data.lammps", "include bond_coeffs.lammps", "include breaks.lammps"})
        CHECK(deck.find(f) != std::string::npos);
    CHECK(deck.find("/work") == std::string::npos);
    const std::string coeffs = slurp(dir / "bond_coeffs.lammps");
    const std::regex line("bond_coeff (\\d+) (\\S+) (\\S+)");
    std::size_t n = 0;
    for (auto it = std::sregex_iterator(coeffs.begin(), coeffs.end(), line); it != std::sregex_iterator(); ++it, ++n) {
        CHECK(fs::exists(dir / (*it)[2].str()));
        CHECK(std::stoul((*it)[1].str()) == n + 1);
    }
    CHECK(n == s.classes.size());
    for (const auto& f : s.files) CHECK(fs::exists(dir / f));
}

// ---- the dynamic tension test (docs/scenes/lattice_lammps.md, "Tension") ----------------------

namespace {
/// The --quick tension specimen (21 × 61, the book's lattice and law), to a small strain
/// so that the brittle run that counts its links takes a few samples only.
TensionConfig quick_tension_case(TensionSetup setup) {
    TensionConfig c = quick_tension(TensionConfig{});
    c.setup = setup;
    c.max_strain = 1e-5;
    return c;
}
}  // namespace

TEST_CASE("lammps export: the tension deck's counts and velocities are brittle's initial state", "[lattice][lammps]") {
    for (const TensionSetup setup : {TensionSetup::homogeneous, TensionSetup::natural}) {
        const TensionConfig c = quick_tension_case(setup);
        const bool homogeneous = setup == TensionSetup::homogeneous;
        INFO("set-up: " << (homogeneous ? "homogeneous" : "natural"));
        const fs::path dir = work_dir(homogeneous ? "tension_h" : "tension_n");
        LammpsExportOptions opt;
        opt.table_points = 11;  // table shape is tested above; keep the files small
        const LammpsTensionSummary t = export_lammps(c, opt, dir);
        const Geometry g = make_disordered_lattice(c.lattice, c.seed, 0);
        const DataFile d = read_data_file(dir / "data.lammps");
        // every particle is exported (no cavity), every intact link as two bonds
        REQUIRE(d.atoms == static_cast<std::int64_t>(g.size()));
        REQUIRE(d.atom.size() == g.size());
        std::size_t intact = 0;
        for (std::size_t l = 0; l < g.links(); ++l) intact += g.link_state[l] == LinkState::intact;
        CHECK(t.lattice.links == intact);
        CHECK(d.bonds == static_cast<std::int64_t>(2 * intact + t.lattice.contact_only));
        // brittle's own count of material links (the area T2) and of driven particles
        const TensionResult r = run_tension(c, 0);
        CHECK(t.material_links == static_cast<std::int64_t>(r.links));
        CHECK(t.grips_bottom == static_cast<std::size_t>(c.lattice.nx * c.grip_rows));
        CHECK(t.grips_top == static_cast<std::size_t>(c.lattice.nx * c.grip_rows));
        // the rate from the material preset: 1e7 /s × 1e-8 s (alumina_book) = 0.1
        CHECK(t.rate == Approx(0.1).epsilon(1e-14));
        CHECK(t.dt == c.dt_used());
        // velocities (3.3) about the centre; the natural set-up gives them to the grips only
        const double xc = 0.5 * (g.xmin + g.xmax), yc = 0.5 * (g.ymin + g.ymax);
        std::size_t moving = 0, grips = 0;
        for (const auto& a : d.atom) {
            const auto i = static_cast<std::size_t>(a.id - 1);  // no particle removed: id = index + 1
            REQUIRE(a.x == g.x[i]);
            REQUIRE(a.y == g.y[i]);
            const bool grip = a.mol == 1 || a.mol == 2;
            grips += grip;
            const std::array<double, 3> v = d.velocity.at(a.id);
            const double vx = homogeneous || grip ? -c.nu_eps * t.rate * (g.x[i] - xc) : 0.0;
            const double vy = homogeneous || grip ? t.rate * (g.y[i] - yc) : 0.0;
            // written with 17 significant digits: exact to the last bit after the round trip
            CHECK(v[0] == vx);
            CHECK(v[1] == vy);
            CHECK(v[2] == 0.0);
            moving += v[0] != 0.0 || v[1] != 0.0;
        }
        CHECK(grips == t.grips_bottom + t.grips_top);
        if (homogeneous) CHECK(moving + 1 >= g.size());  // all but a particle exactly at the centre
        else CHECK(moving == grips);
        // the grips' speed is ±ε̇ L/2 (3.4): the mean v_y of the top row minus the bottom row = ε̇ L0
        double vt = 0.0, vb = 0.0;
        for (const auto& a : d.atom) {
            if (a.mol == 1) vb += d.velocity.at(a.id)[1];
            if (a.mol == 2) vt += d.velocity.at(a.id)[1];
        }
        CHECK(vt / static_cast<double>(t.grips_top) - vb / static_cast<double>(t.grips_bottom) == Approx(t.rate * t.L0).epsilon(1e-12));
        const std::string deck = slurp(dir / "in.lammps");
        CHECK(deck.find("fix grip grips setforce 0.0 0.0 0.0") != std::string::npos);
        CHECK(deck.find("variable nsteps index " + std::to_string(t.steps)) != std::string::npos);
        CHECK(t.steps % t.every == 0);
    }
}

TEST_CASE("lammps export: quasi-static tension is refused by name", "[lattice][lammps]") {
    TensionConfig c = quick_tension_case(TensionSetup::homogeneous);
    c.method = TensionMethod::quasi_static;
    const fs::path dir = work_dir("tension_qs");
    try {
        (void)export_lammps(c, LammpsExportOptions{}, dir);
        FAIL("no ValidityError");
    } catch (const ValidityError& e) {
        CHECK(std::string(e.what()).find("quasi_static") != std::string::npos);
        CHECK(std::string(e.what()).find("FIRE") != std::string::npos);
    }
    CHECK(!fs::exists(dir));  // nothing written
}

TEST_CASE("lammps export: --style brittle writes every link once with its state and its own r0 and k per bond slot", "[lattice][lammps]") {
    const CavityConfig cfg = tiny_cavity();
    const fs::path dir = work_dir("brittle_style");
    LammpsExportOptions opt;
    opt.style = LammpsStyle::brittle;
    const LammpsExportSummary s = export_lammps(cfg, opt, dir);
    CHECK(s.brittle_style);
    CHECK(s.classes.empty());
    CHECK_FALSE(fs::exists(dir / "breaks.lammps"));
    CHECK_FALSE(fs::exists(dir / "tables"));
    const DataFile d = read_data_file(dir / "data.lammps");
    CHECK(d.bond_types == 3);
    CHECK(d.atom_types == 1);
    REQUIRE(static_cast<std::size_t>(d.bonds) == s.links + s.contact_only);
    REQUIRE(d.bond.size() == s.links + s.contact_only);
    // the BrittleLinks section: atom id, then r0 k of each bond slot
    std::map<std::int64_t, std::vector<double>> slots;
    {
        std::ifstream in(dir / "data.lammps");
        std::string line;
        while (std::getline(in, line) && line != "BrittleLinks") {}
        while (std::getline(in, line)) {
            if (line.empty()) continue;
            std::istringstream ls(line);
            std::int64_t id = 0;
            ls >> id;
            for (double v; ls >> v;) slots[id].push_back(v);
        }
    }
    REQUIRE(slots.size() == s.atoms);
    for (const auto& [id, v] : slots) REQUIRE(v.size() == 2 * s.bond_slots);
    // the same lattice as the exporter's, the same removed particle: atom id = live index + 1
    const Geometry g = make_disordered_lattice(cfg.lattice, cfg.seed, 0);
    const std::size_t gone = central_particle(g);
    auto atom_id = [&](std::size_t i) { return static_cast<std::int64_t>(i < gone ? i + 1 : i); };
    REQUIRE(s.removed == 1);
    // bond b is stored on its first atom, in the order written: that atom's next slot
    std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> link_of;
    for (std::size_t l = 0; l < g.links(); ++l)
        if (g.link_i[l] != static_cast<std::int32_t>(gone) && g.link_j[l] != static_cast<std::int32_t>(gone))
            link_of[{atom_id(static_cast<std::size_t>(g.link_i[l])), atom_id(static_cast<std::size_t>(g.link_j[l]))}] = l;
    std::map<std::int64_t, std::size_t> next_slot;
    std::size_t contact_only = 0;
    for (const auto& b : d.bond) {
        REQUIRE(b.a < b.b);
        const auto it = link_of.find({b.a, b.b});
        REQUIRE(it != link_of.end());
        const std::size_t l = it->second;
        const int type = g.link_state[l] == LinkState::intact ? 1 : g.link_state[l] == LinkState::broken ? 2 : 3;
        CHECK(b.type == type);
        contact_only += type == 3;
        const std::size_t m = next_slot[b.a]++;
        REQUIRE(m < s.bond_slots);
        CHECK(slots.at(b.a)[2 * m] == g.link_r0[l]);  // 17 digits: the same double
        CHECK(slots.at(b.a)[2 * m + 1] == g.link_k[l]);
    }
    CHECK(contact_only == s.contact_only);
    // the deck runs the styles of brittle-lammps with the scene's law
    const std::string deck = slurp(dir / "in.lammps");
    CHECK(deck.find("fix brittle_links all property/atom d2_brittle " + std::to_string(2 * s.bond_slots)) != std::string::npos);
    CHECK(deck.find("bond_style brittle born_mayer 5 0.001 yes") != std::string::npos);
    CHECK(deck.find("pair_style brittle/contact born_mayer 5 1 50") != std::string::npos);
    CHECK(deck.find("read_data data.lammps fix brittle_links NULL BrittleLinks") != std::string::npos);
    CHECK(deck.find("thermo_modify lost/bond ignore") != std::string::npos);
    CHECK(deck.find("include breaks.lammps") == std::string::npos);
    // another law writes its own parameters (Hookean compression has none of its own), not B
    CavityConfig hooke = cfg;
    hooke.lattice.compression = CompressionKind::hooke;
    export_lammps(hooke, opt, dir);
    const std::string hdeck = slurp(dir / "in.lammps");
    CHECK(hdeck.find("bond_style brittle hooke 0.001 yes   # brittle's link law: compression eps_cr breaking") != std::string::npos);
    CHECK(hdeck.find("pair_style brittle/contact hooke 1 50") != std::string::npos);
}
