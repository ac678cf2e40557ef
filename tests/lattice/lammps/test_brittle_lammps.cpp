// brittle-lammps (LAMMPS with bond_style brittle / pair_style brittle/contact) against the
// engine on the same realization.  Each test exits 77 (ctest: skipped) where brittle-lammps
// was not built (no liblammps-dev / MPI); BRITTLE_MPIRUN names another mpirun.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "LammpsFiles.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/LammpsExport.hpp"
#include "brittle/lattice/Tension.hpp"

namespace fs = std::filesystem;
using namespace brittle::lattice;
using namespace brittle::lattice::testing;

namespace {

constexpr int kSkipExitCode = 77;  ///< ctest's "skipped" (SKIP_RETURN_CODE in tests/lattice/lammps.cmake)
/// Steps between the position dumps compared [steps].
constexpr int kDumpEvery = 10;

std::string brittle_lammps_or_skip() {
#ifdef BRITTLE_LAMMPS_EXE
    if (fs::exists(BRITTLE_LAMMPS_EXE)) return BRITTLE_LAMMPS_EXE;
#endif
    WARN("brittle-lammps was not built (needs liblammps-dev and MPI: scripts/deps lammps): skipped");
    std::exit(kSkipExitCode);
}

std::string mpirun_prefix(int ranks) {
    if (ranks == 1) return {};
    std::string mpirun;
    if (const char* e = std::getenv("BRITTLE_MPIRUN")) mpirun = e;
    else if (fs::exists("/usr/bin/mpirun")) mpirun = "/usr/bin/mpirun";
    if (mpirun.empty()) return {};
    return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 '" + mpirun + "' -np " + std::to_string(ranks) +
           " --oversubscribe --mca mpi_yield_when_idle 1 ";
}

fs::path work_dir(const std::string& name) {
    const char* b = std::getenv("BRITTLE_BUILD");
    const fs::path d = fs::path(b ? b : BRITTLE_BUILD_DIR) / "test-brittle-lammps" / name;
    fs::remove_all(d);
    return d;
}

int run_deck(const std::string& prefix, const std::string& exe, const fs::path& dir, const std::string& deck,
             const std::string& log) {
    // under AddressSanitizer: no leak report for what OpenMPI and LAMMPS keep until exit
    const std::string cmd = "cd '" + dir.string() + "' && ASAN_OPTIONS=detect_leaks=0 " + prefix + "'" + exe + "' -in " + deck + " -log " + log +
                            " -screen none -nocite > " + log + ".out 2>&1";
    return std::system(cmd.c_str());
}

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream o(p);
    o << text;
}

/// The small dynamic tension specimen of test_lmp.cpp (13 × 37, the book's lattice and law,
/// homogeneous set-up at 1e7 /s, dt = 5e-5): its peak comes after ~230 steps.
TensionConfig small_tension() {
    TensionConfig c = quick_tension(TensionConfig{});
    c.lattice.nx = 13;
    c.lattice.ny = 37;
    c.steps_per_eps_cr = 200;
    c.samples_per_eps_cr = 20;
    c.max_strain = 3e-3;
    c.gauge_positions = {0.6, 0.3, 0.0};
    return c;
}

/// Positions by atom id at each dumped step (dump custom id x y, sorted by id).
std::map<std::int64_t, std::vector<std::array<double, 2>>> read_positions(const fs::path& p) {
    std::map<std::int64_t, std::vector<std::array<double, 2>>> out;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
        if (line != "ITEM: TIMESTEP") continue;
        std::getline(in, line);
        const std::int64_t step = std::stoll(line);
        std::getline(in, line);  // ITEM: NUMBER OF ATOMS
        std::getline(in, line);
        const auto n = std::stoll(line);
        while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
        auto& v = out[step];
        v.resize(static_cast<std::size_t>(n));
        for (std::int64_t k = 0; k < n; ++k) {
            std::getline(in, line);
            std::istringstream s(line);
            std::int64_t id = 0;
            double x = 0, y = 0;
            s >> id >> x >> y;
            v.at(static_cast<std::size_t>(id - 1)) = {x, y};
        }
    }
    return out;
}

/// step → value of a `fix ave/time ... file` of one column.
std::map<std::int64_t, double> read_series(const fs::path& p) {
    std::map<std::int64_t, double> out;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::int64_t step = 0;
        double v = 0;
        s >> step >> v;
        out[step] = v;
    }
    return out;
}

/// The engine on the exported realization: the data file's velocities, the grips (molecules
/// 1, 2) at constant velocity (inverse mass 0), `steps` velocity-Verlet steps; positions at
/// every kDumpEvery-th step and the broken-link count after every step.
struct EngineRun {
    std::map<std::int64_t, std::vector<std::array<double, 2>>> pos;
    std::vector<std::size_t> broken;  ///< [step]
};
EngineRun run_engine(const TensionConfig& c, const DataFile& d, double dt, int steps) {
    const Geometry g = make_disordered_lattice(c.lattice, c.seed, 0);
    Engine e(g, c.lattice, dt);
    Guards gd = c.guards;
    gd.check_energy = false;  // the grips do work
    e.set_guards(gd);
    for (const auto& a : d.atom) {
        const auto i = static_cast<std::size_t>(a.id - 1);
        REQUIRE(e.x()[i] == a.x);
        REQUIRE(e.y()[i] == a.y);
        e.mutable_vx()[i] = d.velocity.at(a.id)[0];
        e.mutable_vy()[i] = d.velocity.at(a.id)[1];
        if (a.mol == 1 || a.mol == 2) e.inv_mass()[i] = 0.0;
    }
    EngineRun r;
    r.broken.push_back(0);
    auto snap = [&](int s) {
        auto& v = r.pos[s];
        for (std::size_t i = 0; i < e.size(); ++i) v.push_back({e.x()[i], e.y()[i]});
    };
    snap(0);
    for (int s = 1; s <= steps; ++s) {
        e.step();
        r.broken.push_back(e.broken_links().size());
        if (s % kDumpEvery == 0) snap(s);
    }
    return r;
}

double max_difference(const std::vector<std::array<double, 2>>& a, const std::vector<std::array<double, 2>>& b) {
    REQUIRE(a.size() == b.size());
    double m = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        m = std::max({m, std::abs(a[i][0] - b[i][0]), std::abs(a[i][1] - b[i][1])});
    return m;
}

/// The deck the tests run: the exported in.lammps for 0 steps, then dumps and the broken count.
std::string test_deck(int steps) {
    return "include in.lammps\n"
           "dump pos all custom " + std::to_string(kDumpEvery) + " dump.pos id x y\n"
           "dump_modify pos sort id format float %.17g\n"
           "fix nbroken all ave/time 1 1 1 v_nbroken file nbroken.txt\n"
           "run " + std::to_string(steps) + "\n";
}

}  // namespace

TEST_CASE("brittle-lammps: the tension realization moves as in the engine on 1 and 2 ranks (elastic to round-off; same ruptures)") {
    const std::string exe = brittle_lammps_or_skip();
    const TensionConfig cfg = small_tension();
    const fs::path dir = work_dir("tension");
    LammpsExportOptions opt;
    opt.style = LammpsStyle::brittle;
    const LammpsTensionSummary t = export_lammps(cfg, opt, dir);
    REQUIRE(t.lattice.brittle_style);
    const DataFile d = read_data_file(dir / "data.lammps");
    REQUIRE(d.bond_types == 3);
    REQUIRE(static_cast<std::size_t>(d.bonds) == t.lattice.links + t.lattice.contact_only);
    const int steps = 300;  // through the peak (~230 steps) into the failure
    const EngineRun b = run_engine(cfg, d, t.dt, steps);
    std::size_t first_break = 0;
    while (first_break < b.broken.size() && b.broken[first_break] == 0) ++first_break;
    REQUIRE(first_break > static_cast<std::size_t>(kDumpEvery));  // an elastic phase to compare
    REQUIRE(b.broken.back() > 50);                                // and a failure
    write_text(dir / "in.test", test_deck(steps));
    for (int ranks : {1, 2}) {
        const std::string prefix = mpirun_prefix(ranks);
        if (ranks > 1 && prefix.empty()) {
            WARN("mpirun not found: the 2-rank run is not checked");
            continue;
        }
        const std::string log = "log." + std::to_string(ranks) + ".lammps";
        INFO("ranks " << ranks << "\n" << slurp(dir / (log + ".out")));
        REQUIRE(run_deck(prefix, exe, dir, "in.test -var nsteps 0", log) == 0);
        if (ranks == 2) CHECK(slurp(dir / log).find("on 2 procs") != std::string::npos);
        const auto pos = read_positions(dir / "dump.pos");
        const auto nb = read_series(dir / "nbroken.txt");
        // the elastic phase: every dump before the first rupture
        double elastic = 0.0, whole = 0.0;
        REQUIRE(pos.size() == b.pos.size());
        for (const auto& [s, v] : pos) {
            const double dx = max_difference(v, b.pos.at(s));
            whole = std::max(whole, dx);
            if (static_cast<std::size_t>(s) < first_break) elastic = std::max(elastic, dx);
        }
        // the rupture sequence: broken-link counts step by step until they first differ
        std::int64_t agree_to = -1;
        for (int s = 0; s <= steps; ++s) {
            if (!nb.count(s) || nb.at(s) != static_cast<double>(b.broken[static_cast<std::size_t>(s)])) break;
            agree_to = s;
        }
        const std::size_t agreed_breaks = agree_to >= 0 ? b.broken[static_cast<std::size_t>(agree_to)] : 0;
        WARN("brittle-lammps on " << ranks << " rank(s): elastic phase (steps 0.." << first_break - 1
                                  << ") max |dx| = " << elastic << " l_c; broken counts equal through step " << agree_to
                                  << " (" << agreed_breaks << " of " << b.broken.back() << " breaks at step " << steps
                                  << "); max |dx| over all " << pos.size() << " dumps = " << whole << " l_c");
        // round-off: the two sum each particle's forces in different orders (a few ulps of the
        // forces, ~1e-16 relative), growing over the ~100 elastic steps; 1e-12 l_c is ~1e-9 of a
        // displacement at rupture (ε_cr λ̄ = 1e-3) and far above round-off only if the laws differed
        CHECK(elastic < 1e-12);
        // the first rupture step and the next ones agree until round-off flips a near-critical
        // link (observed: through step 300, all 438 breaks, on 1 and 2 ranks); required: the
        // first 20 steps of the failure
        CHECK(agree_to >= static_cast<std::int64_t>(first_break) + 20);
        CHECK(agreed_breaks > 0);
    }
}

TEST_CASE("brittle-lammps: ruptured links survive write_restart / read_restart") {
    const std::string exe = brittle_lammps_or_skip();
    const TensionConfig cfg = small_tension();
    const fs::path dir = work_dir("restart");
    LammpsExportOptions opt;
    opt.style = LammpsStyle::brittle;
    const LammpsTensionSummary t = export_lammps(cfg, opt, dir);
    const int n1 = 250, n2 = 50;  // the restart after the peak, with links broken
    // one run of n1 + n2 steps, and the same as n1 steps + restart + n2 steps
    write_text(dir / "in.whole", test_deck(n1 + n2));
    write_text(dir / "in.first", "include in.lammps\nfix nbroken all ave/time 1 1 1 v_nbroken file nbroken.first.txt\nrun " +
                                     std::to_string(n1) + "\nwrite_restart state.restart\n");
    // what a restart file does not hold: fixes, computes, variables, neighbour and comm settings
    std::string prelude;
    {
        std::istringstream in(slurp(dir / "in.lammps"));
        for (std::string line; std::getline(in, line);)
            for (const char* key : {"neighbor ", "neigh_modify ", "comm_modify ", "compute btype", "compute btsum", "variable nbroken"})
                if (line.rfind(key, 0) == 0) prelude += line + "\n";
    }
    write_text(dir / "in.second", "read_restart state.restart\n"
                                  "fix brittle_links all property/atom d2_brittle " + std::to_string(2 * t.lattice.bond_slots) + "\n" +
                                      prelude +
                                      "fix integrate all nve\nfix grip grips setforce 0.0 0.0 0.0\nfix plane all enforce2d\n"
                                      "thermo_modify lost/bond ignore\n"
                                      "fix nbroken all ave/time 1 1 1 v_nbroken file nbroken.second.txt\n"
                                      "dump pos all custom " + std::to_string(n2) + " dump.second id x y\n"
                                      "dump_modify pos sort id format float %.17g\n"
                                      "run " + std::to_string(n2) + "\n");
    INFO(slurp(dir / "whole.out") << slurp(dir / "first.out") << slurp(dir / "second.out"));
    REQUIRE(run_deck("", exe, dir, "in.whole -var nsteps 0", "whole") == 0);
    REQUIRE(run_deck("", exe, dir, "in.first -var nsteps 0", "first") == 0);
    REQUIRE(run_deck("", exe, dir, "in.second", "second") == 0);
    const auto whole = read_series(dir / "nbroken.txt"), first = read_series(dir / "nbroken.first.txt"),
               second = read_series(dir / "nbroken.second.txt");
    REQUIRE(first.count(n1));
    REQUIRE(second.count(n1));
    REQUIRE(first.at(n1) > 0.0);
    // the restart holds the broken links (their bond type) and their r0, k (d2_brittle)
    CHECK(second.at(n1) == first.at(n1));
    CHECK(whole.at(n1) == first.at(n1));
    const auto pw = read_positions(dir / "dump.pos"), ps = read_positions(dir / "dump.second");
    REQUIRE(ps.count(n1 + n2));
    const double dx = max_difference(pw.at(n1 + n2), ps.at(n1 + n2));
    WARN("restart: broken links " << first.at(n1) << " at step " << n1 << " (read back " << second.at(n1) << "), at step "
                                  << n1 + n2 << " " << second.at(n1 + n2) << " vs " << whole.at(n1 + n2)
                                  << " without restart; max |dx| = " << dx);
    // after the restart LAMMPS sums in another atom order: round-off, which fracture amplifies
    // (a near-critical link may break a step apart); allowed: 1e-3 of a link's rupture opening
    CHECK(dx < 1e-6);
    CHECK(std::abs(second.at(n1 + n2) - whole.at(n1 + n2)) <= 2.0);
}

TEST_CASE("brittle-lammps: the cavity deck reproduces the engine's rim traction on 1 and 2 ranks (tiny cavity)") {
    const std::string exe = brittle_lammps_or_skip();
    // test_lmp.cpp's tiny cavity: the book's lattice and law on 11 × 13 particles, contacts on
    CavityConfig cfg;
    cfg.lattice.nx = 11;
    cfg.lattice.ny = 13;
    cfg.region_count = 2;
    cfg.seed = 3;
    const CavityResult b = run_cavity(cfg, 0);
    const fs::path dir = work_dir("cavity");
    LammpsExportOptions opt;
    opt.style = LammpsStyle::brittle;
    const LammpsExportSummary s = export_lammps(cfg, opt, dir);
    const auto steps = static_cast<int>(s.steps);
    for (int ranks : {1, 2}) {
        const std::string prefix = mpirun_prefix(ranks);
        if (ranks > 1 && prefix.empty()) {
            WARN("mpirun not found: the 2-rank run is not checked");
            continue;
        }
        const std::string log = "log." + std::to_string(ranks) + ".lammps";
        INFO("ranks " << ranks << "\n" << slurp(dir / (log + ".out")));
        REQUIRE(run_deck(prefix, exe, dir, "in.lammps -var nsteps " + std::to_string(steps), log) == 0);
        const auto rows = read_traction(dir / "traction.lammps.txt");
        // LAMMPS's rows at steps out_every, 2 out_every, …; the engine's at the same times
        std::map<std::int64_t, double> engine;
        for (const auto& p : b.traction) engine[std::llround(p.time / cfg.dt)] = p.sigma_r_over_K0;
        double max_diff = 0.0, peak = 0.0;
        std::size_t matched = 0;
        for (const auto& row : rows) {
            const auto it = engine.find(std::llround(row[0]));
            if (it == engine.end()) continue;
            ++matched;
            max_diff = std::max(max_diff, std::abs(row[1] - it->second));
            peak = std::max(peak, std::abs(it->second));
        }
        REQUIRE(matched + 1 >= b.traction.size());
        WARN("cavity on " << ranks << " rank(s), " << matched << " rows to step " << steps
                          << ": max |traction LAMMPS - engine| = " << max_diff << " K0 (peak " << peak << " K0)");
        // the engine drives the rim with its Driver, the deck with fix setforce (velocities landing
        // on adot): the same motion up to the round-off of the two forms (observed 4e-13 K0, 2e-12
        // of the peak, on 1 and 2 ranks; the tables deck: 1e-5 K0); allowed: 1e-9 of the peak
        CHECK(max_diff < 1e-9 * peak);
    }
}
