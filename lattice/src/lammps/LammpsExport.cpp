// The hand-off to LAMMPS: data file, input deck and tables of one cavity
// realization.  Mapping and inexactness: docs/scenes/lattice_lammps.md.
#include "brittle/lattice/LammpsExport.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/LinkLawValues.hpp"
#include "brittle/lattice/LinkLaws.hpp"
#include "../LatticeGeometry.hpp"

namespace fs = std::filesystem;

namespace brittle::lattice {
namespace {

/// Neighbour-list skin of the deck [l_c] (LAMMPS `neighbor`; in.bond2d uses the same).
constexpr double kNeighborSkin = 0.3;
/// LAMMPS's estimate of the longest bond, as a multiple of the longest rest length
/// (comm.cpp warns when the communication cutoff is shorter) [-].
constexpr double kCommBondFactor = 1.5;
/// Margin of the data file's box around the particles [l_c] (the deck shrink-wraps it).
constexpr double kBoxMargin = 1.0;
/// Table sections per table file: `bond_coeff` scans its file from the top, so
/// T sections in one file cost O(T²) lines read; files of this many keep it linear.
constexpr int kSectionsPerFile = 16;
/// Atom types encode the lattice site modulo (kTypeColumns, kTypeRows): type − 1 =
/// (c mod 7) + 7 (r mod 6).  A type pair then names the index offset (dc, dr) of the two
/// sites modulo (7, 6), unique for |dc| ≤ 3, −2 ≤ dr ≤ 3 (and the row parity, 6 being even),
/// so `pair_coeff` can switch the contact off for the type pairs of linked neighbours and on
/// for all others.  Two particles whose sites are 7 columns or 6 rows apart alias to a
/// nearer offset; they would have to travel ~6 l_c towards each other to meet (not in a cavity run).
constexpr int kTypeColumns = 7;
constexpr int kTypeRows = 6;
/// Half-thickness of the 2D slab (LAMMPS needs a periodic z extent) [l_c].
constexpr double kSlabHalf = 0.5;

std::string num(double x) { return fmt::format("{:.17g}", x); }

int atom_type(int index, int nx) {
    const int r = index / nx, c = index % nx;
    return 1 + c % kTypeColumns + kTypeColumns * (r % kTypeRows);
}

/// Whether sites of atom types a and b can be linked neighbours of the triangular lattice
/// (Geometry.cpp: (r, c)–(r, c ± 1); row r to r + 1 at columns c − 1, c for even r, c, c + 1 for odd r).
bool link_type_pair(int a, int b) {
    const int ca = (a - 1) % kTypeColumns, ra = (a - 1) / kTypeColumns;
    const int cb = (b - 1) % kTypeColumns, rb = (b - 1) / kTypeColumns;
    int dc = ((cb - ca) % kTypeColumns + kTypeColumns) % kTypeColumns, dr = ((rb - ra) % kTypeRows + kTypeRows) % kTypeRows;
    if (dc > kTypeColumns / 2) dc -= kTypeColumns;
    if (dr > kTypeRows / 2) dr -= kTypeRows;
    // row r ± 1: the neighbours sit at columns c − 1, c (even r) or c, c + 1 (odd r) both ways
    const bool even = ra % 2 == 0;
    if (dr == 0) return dc == 1 || dc == -1;
    if (dr == 1 || dr == -1) return even ? (dc == -1 || dc == 0) : (dc == 0 || dc == 1);
    return false;
}

/// Groups `idx` (sorted by value) into classes whose values lie within a relative
/// `res` of the class's first value (res = 0: equal values).  Returns class ranges.
std::vector<std::pair<std::size_t, std::size_t>> cluster(const std::vector<std::size_t>& idx,
                                                         const std::vector<double>& value, double res) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::size_t a = 0;
    while (a < idx.size()) {
        const double v0 = value[idx[a]];
        std::size_t b = a + 1;
        while (b < idx.size() && (res > 0.0 ? value[idx[b]] <= v0 * (1.0 + res) : value[idx[b]] == v0)) ++b;
        out.emplace_back(a, b);
        a = b;
    }
    return out;
}

/// Uniform grid of n points with r0 on a node covering [lo_req, hi_req].
void table_range(LammpsBondClass& c, double lo_req, double hi_req, int n) {
    const double d = (hi_req - lo_req) / (n - 2);
    const double nc = std::ceil((c.r0 - lo_req) / d);
    c.r_lo = c.r0 - nc * d;
    c.r_hi = c.r_lo + (n - 1) * d;
}

void write_table_section(std::ostream& o, const std::string& key, const std::vector<LammpsTableRow>& rows) {
    o << key << "\nN " << rows.size() << "\n\n";
    for (std::size_t i = 0; i < rows.size(); ++i)
        o << (i + 1) << ' ' << num(rows[i].r) << ' ' << num(rows[i].e) << ' ' << num(rows[i].f) << '\n';
    o << '\n';
}

/// The per-atom array of brittle-lammps's bond style (`fix ... property/atom d2_brittle`) and
/// the data-file section that fills it (lattice/app/lammps/BrittleStyles.hpp).
constexpr const char* kBrittleFix = "brittle_links";
constexpr const char* kBrittleArray = "d2_brittle";
constexpr const char* kBrittleSection = "BrittleLinks";
/// Bond types of bond_style brittle: the link state (BrittleStyles.hpp, BondBrittle).
constexpr int kBrittleIntact = 1, kBrittleBroken = 2, kBrittleContactOnly = 3, kBrittleTypes = 3;

/// write_lattice for LammpsStyle::brittle: one bond per link and per contact_only pair, stored
/// on its lower-id atom (newton_bond on) in the order written, so that bond slot m of an atom
/// is its m-th bond in the Bonds section; the BrittleLinks section gives each atom's (r0, k)
/// per slot.  Returns the longest length a bond can carry force at [l_c].
double write_brittle_lattice(const Geometry& g, const LatticeParams& lp, const std::vector<std::uint8_t>& gone,
                             const std::vector<int>& mol, const std::vector<double>& vx, const std::vector<double>& vy,
                             const std::string& header, const LammpsExportOptions& opt, const fs::path& dir,
                             LammpsExportSummary& sum) {
    const std::size_t n = g.size();
    sum.brittle_style = true;
    std::vector<std::int64_t> id(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        if (gone[i]) {
            ++sum.removed;
            continue;
        }
        id[i] = static_cast<std::int64_t>(++sum.atoms);
    }
    std::vector<std::size_t> bonds;  // links (intact, broken) and contact_only pairs, in link order
    std::vector<std::size_t> count(n, 0);
    double max_hi = lp.contacts ? kContactDistance : 0.0;
    const AnyLinkLaw law = link_law(lp);
    for (std::size_t l = 0; l < g.links(); ++l) {
        if (gone[g.link_i[l]] || gone[g.link_j[l]] || g.link_state[l] == LinkState::removed) continue;
        bonds.push_back(l);
        if (g.link_state[l] == LinkState::contact_only) ++sum.contact_only;
        else ++sum.links;
        sum.bond_slots = std::max(sum.bond_slots, ++count[static_cast<std::size_t>(g.link_i[l])]);
        // an intact link carries force up to its rupture length; a broken one or a contact
        // below r0 only (an unbreakable link: as far as the tables of the other style reach)
        const double reach = g.link_state[l] != LinkState::intact ? g.link_r0[l]
                             : lp.breaking ? std::visit([&](const auto& lw) { return lw.rupture_length(g.link_r0[l]); }, law)
                                           : g.link_r0[l] * (1.0 + opt.compression_range);
        max_hi = std::max(max_hi, reach);
    }
    sum.bond_slots = std::max<std::size_t>(sum.bond_slots, 1);
    fs::create_directories(dir);
    AtomicFile f(dir / "data.lammps");
    auto& o = f.stream();
    o << "LAMMPS data file (atom_style bond, for brittle-lammps: bond_style brittle): " << header << "\n\n";
    o << sum.atoms << " atoms\n" << sum.bonds() << " bonds\n1 atom types\n" << kBrittleTypes << " bond types\n\n";
    double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
    for (std::size_t i = 0; i < n; ++i)
        if (!gone[i]) {
            xlo = std::min(xlo, g.x[i]);
            xhi = std::max(xhi, g.x[i]);
            ylo = std::min(ylo, g.y[i]);
            yhi = std::max(yhi, g.y[i]);
        }
    o << num(xlo - kBoxMargin) << ' ' << num(xhi + kBoxMargin) << " xlo xhi\n"
      << num(ylo - kBoxMargin) << ' ' << num(yhi + kBoxMargin) << " ylo yhi\n"
      << num(-kSlabHalf) << ' ' << num(kSlabHalf) << " zlo zhi\n\n";
    o << "Masses\n\n1 " << num(kParticleMass) << "\n\n";
    // columns: atom-ID molecule-ID atom-type x y z (molecule: the driven / observed particles)
    o << "Atoms # bond\n\n";
    for (std::size_t i = 0; i < n; ++i)
        if (!gone[i]) o << id[i] << ' ' << mol[i] << " 1 " << num(g.x[i]) << ' ' << num(g.y[i]) << " 0\n";
    o << "\nVelocities\n\n";
    for (std::size_t i = 0; i < n; ++i)
        if (!gone[i]) o << id[i] << ' ' << num(vx[i]) << ' ' << num(vy[i]) << " 0\n";
    // per atom, its slots' (r0, k) in the order its bonds are listed
    const std::size_t cols = 2 * sum.bond_slots;
    std::vector<double> slot_data(n * cols, 0.0);
    std::fill(count.begin(), count.end(), 0);
    if (!bonds.empty()) {
        // columns: bond-ID type atom1 atom2; type = the link state; atom1 (the lower id) stores it
        o << "\nBonds\n\n";
        std::int64_t b = 0;
        for (std::size_t l : bonds) {
            const auto i = static_cast<std::size_t>(g.link_i[l]);
            const int type = g.link_state[l] == LinkState::intact   ? kBrittleIntact
                             : g.link_state[l] == LinkState::broken ? kBrittleBroken
                                                                    : kBrittleContactOnly;
            o << ++b << ' ' << type << ' ' << id[i] << ' ' << id[g.link_j[l]] << '\n';
            const std::size_t m = count[i]++;
            slot_data[i * cols + 2 * m] = g.link_r0[l];
            slot_data[i * cols + 2 * m + 1] = g.link_k[l];
        }
    }
    // columns: atom-ID, then r0 k of bond slot 0, 1, … (zeros: no bond in that slot)
    o << "\n" << kBrittleSection << "\n\n";
    for (std::size_t i = 0; i < n; ++i) {
        if (gone[i]) continue;
        o << id[i];
        for (std::size_t c = 0; c < cols; ++c) o << ' ' << num(slot_data[i * cols + c]);
        o << '\n';
    }
    f.commit();
    sum.files.push_back("data.lammps");
    return max_hi;
}

/// The lattice part of an export, shared by the cavity and the tension deck: atom ids
/// (the live particles in index order), the bond classes, DIR/data.lammps (molecule
/// `mol[i]`, velocity (vx[i], vy[i])), the tables, DIR/bond_coeffs.lammps,
/// DIR/breaks.lammps and the never-linked contact files.  Fills `sum` (atoms, removed,
/// links, classes, errors, files); returns the outer end of the longest table [l_c].
double write_lattice(const Geometry& g, const LatticeParams& lp, const std::vector<std::uint8_t>& gone,
                     const std::vector<int>& mol, const std::vector<double>& vx_in, const std::vector<double>& vy_in,
                     bool pair_contacts, const std::string& header, const LammpsExportOptions& opt, const fs::path& dir,
                     LammpsExportSummary& sum) {
    if (opt.style == LammpsStyle::brittle) return write_brittle_lattice(g, lp, gone, mol, vx_in, vy_in, header, opt, dir, sum);
    const std::size_t n = g.size();
    const auto& vx = vx_in;
    const auto& vy = vy_in;
    // ---- atom ids: live particles in index order ----------------------------------------------
    std::vector<std::int64_t> id(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        if (gone[i]) {
            ++sum.removed;
            continue;
        }
        id[i] = static_cast<std::int64_t>(++sum.atoms);
    }

    // ---- bond classes ---------------------------------------------------------------------------
    std::vector<std::size_t> links, contact;
    for (std::size_t l = 0; l < g.links(); ++l) {
        if (gone[g.link_i[l]] || gone[g.link_j[l]]) continue;
        if (g.link_state[l] == LinkState::intact) links.push_back(l);
        else if (g.link_state[l] == LinkState::contact_only) contact.push_back(l);
    }
    sum.links = links.size();
    sum.contact_only = contact.size();
    // class of each written link / contact_only pair (index into `groups`)
    struct Group {
        bool contact_only;
        double r0, k;
        std::int64_t members;
    };
    std::vector<Group> groups;
    std::vector<std::size_t> link_group(g.links(), 0);
    double pre2 = 0.0, kerr2 = 0.0;
    auto make_groups = [&](std::vector<std::size_t> list, bool contact_only) {
        std::sort(list.begin(), list.end(), [&](std::size_t a, std::size_t b) {
            return g.link_r0[a] != g.link_r0[b] ? g.link_r0[a] < g.link_r0[b] : a < b;
        });
        for (const auto& [a, b] : cluster(list, g.link_r0, opt.r0_resolution)) {
            std::vector<std::size_t> sub(list.begin() + static_cast<std::ptrdiff_t>(a), list.begin() + static_cast<std::ptrdiff_t>(b));
            std::sort(sub.begin(), sub.end(), [&](std::size_t p, std::size_t q) {
                return g.link_k[p] != g.link_k[q] ? g.link_k[p] < g.link_k[q] : p < q;
            });
            for (const auto& [c0, c1] : cluster(sub, g.link_k, opt.k_resolution)) {
                Group c{contact_only, 0.0, 0.0, static_cast<std::int64_t>(c1 - c0)};
                double r0s = 0.0, ks = 0.0, r0min = g.link_r0[sub[c0]];
                for (std::size_t m = c0; m < c1; ++m) {
                    r0s += g.link_r0[sub[m]];
                    ks += g.link_k[sub[m]];
                    r0min = std::min(r0min, g.link_r0[sub[m]]);
                }
                // links: the members' mean; contact_only: the smallest contact distance of
                // the members, so that none starts compressed (the others engage a little late)
                c.r0 = contact_only ? r0min : r0s / static_cast<double>(c.members);
                c.k = ks / static_cast<double>(c.members);
                if (c1 - c0 == 1) c.r0 = g.link_r0[sub[c0]], c.k = g.link_k[sub[c0]];
                groups.push_back(c);
                for (std::size_t m = c0; m < c1; ++m) {
                    const std::size_t l = sub[m];
                    link_group[l] = groups.size() - 1;
                    const double pe = g.link_r0[l] / c.r0 - 1.0, ke = g.link_k[l] / c.k - 1.0;
                    sum.max_prestrain = std::max(sum.max_prestrain, std::abs(pe));
                    sum.max_k_error = std::max(sum.max_k_error, std::abs(ke));
                    pre2 += pe * pe;
                    kerr2 += ke * ke;
                }
            }
        }
    };
    make_groups(links, false);
    const std::size_t link_groups = groups.size();
    make_groups(contact, true);
    const double nw = static_cast<double>(links.size() + contact.size());
    if (nw > 0) {
        sum.rms_prestrain = std::sqrt(pre2 / nw);
        sum.rms_k_error = std::sqrt(kerr2 / nw);
    }
    // the engine's link law: rupture lengths here, the tables in lammps_bond_table / lammps_pair_table
    const AnyLinkLaw law = link_law(lp);
    // bond types: 1 … G_links the tension bonds of the link classes, then one compression
    // type per class (links first, then contact_only)
    auto tension_type = [&](std::size_t grp) { return static_cast<std::int64_t>(grp + 1); };
    auto compression_type = [&](std::size_t grp) { return static_cast<std::int64_t>(link_groups + grp + 1); };
    double max_hi = kContactDistance;
    const double lo_frac = 1.0 - opt.compression_range;
    std::visit([&](const auto& l) {  // the classes' rupture lengths from the law, inlined
        for (std::size_t grp = 0; grp < link_groups; ++grp) {
            const Group& gr = groups[grp];
            LammpsBondClass c{LammpsBondClass::Kind::tension, false, gr.r0, gr.k, gr.members, 0.0, 0.0, 0.0};
            // without breaking a link may stretch as far as it may compress
            c.r_break = lp.breaking ? l.rupture_length(gr.r0) : 0.0;
            table_range(c, gr.r0 * lo_frac, lp.breaking ? c.r_break + opt.tension_margin : gr.r0 * (1.0 + opt.compression_range),
                        opt.table_points);
            sum.classes.push_back(c);
        }
        for (std::size_t grp = 0; grp < groups.size(); ++grp) {
            const Group& gr = groups[grp];
            LammpsBondClass c{LammpsBondClass::Kind::compression, gr.contact_only, gr.r0, gr.k, gr.members, 0.0, 0.0, 0.0};
            // released once opened by release_margin beyond the breaking length (never, for an
            // unbreakable link)
            const bool release = gr.contact_only || lp.breaking;
            c.r_break = release ? l.rupture_length(gr.r0) + opt.release_margin : 0.0;
            // a contact_only pair is handed to the pair contact (at λ̄) only where that is zero
            if (gr.contact_only && pair_contacts) c.r_break = std::max(c.r_break, kContactDistance);
            table_range(c, gr.r0 * lo_frac, release ? c.r_break + opt.tension_margin : gr.r0 * (1.0 + opt.compression_range),
                        opt.table_points);
            sum.classes.push_back(c);
        }
    }, law);
    for (const auto& c : sum.classes) max_hi = std::max(max_hi, c.r_hi);
    if (sum.classes.size() > opt.max_types)
        throw ValidityError("lattice LAMMPS export",
                            fmt::format("{} bond types ({} links, {} contact_only pairs) exceed the limit of {}: Debian 12's LAMMPS "
                                        "needs one fix bond/break per type and its cost per step grows as types x bonds; "
                                        "coarsen with --r0-resolution / --k-resolution (stated prestrain / stiffness error) or "
                                        "raise --max-types",
                                        sum.classes.size(), links.size(), contact.size(), opt.max_types));

    // ---- files ------------------------------------------------------------------------------------
    fs::create_directories(dir / "tables");
    auto record = [&](const fs::path& rel) { sum.files.push_back(rel); };
    {
        AtomicFile f(dir / "data.lammps");
        auto& o = f.stream();
        o << "LAMMPS data file (atom_style bond): " << header << "\n\n";
        const int ntypes = pair_contacts ? kTypeColumns * kTypeRows : 1;
        o << sum.atoms << " atoms\n" << sum.bonds() << " bonds\n" << ntypes << " atom types\n"
          << std::max<std::size_t>(sum.classes.size(), 1) << " bond types\n\n";
        double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
        for (std::size_t i = 0; i < n; ++i)
            if (!gone[i]) {
                xlo = std::min(xlo, g.x[i]);
                xhi = std::max(xhi, g.x[i]);
                ylo = std::min(ylo, g.y[i]);
                yhi = std::max(yhi, g.y[i]);
            }
        o << num(xlo - kBoxMargin) << ' ' << num(xhi + kBoxMargin) << " xlo xhi\n"
          << num(ylo - kBoxMargin) << ' ' << num(yhi + kBoxMargin) << " ylo yhi\n"
          << num(-kSlabHalf) << ' ' << num(kSlabHalf) << " zlo zhi\n\n";
        o << "Masses\n\n";
        for (int t = 1; t <= ntypes; ++t) o << t << ' ' << num(kParticleMass) << '\n';
        o << '\n';
        o << "Atoms # bond\n\n";
        // columns: atom-ID molecule-ID atom-type x y z; the molecule marks the driven / observed
        // particles (cavity: 1 the rim's perimeter; tension: 1, 2 the grips, 3, 4 the width columns); the type encodes the
        // lattice site (kTypeColumns, kTypeRows) when never-linked contacts are exported
        for (std::size_t i = 0; i < n; ++i)
            if (!gone[i])
                o << id[i] << ' ' << mol[i] << ' ' << (pair_contacts ? atom_type(static_cast<int>(i), lp.nx) : 1) << ' '
                  << num(g.x[i]) << ' ' << num(g.y[i]) << " 0\n";
        o << "\nVelocities\n\n";
        for (std::size_t i = 0; i < n; ++i) {
            if (gone[i]) continue;
            o << id[i] << ' ' << num(vx[i]) << ' ' << num(vy[i]) << " 0\n";
        }
        if (sum.bonds() > 0) {
            // columns: bond-ID type atom1 atom2; a link's tension bond, then its compression bond
            o << "\nBonds\n\n";
            std::int64_t b = 0;
            for (std::size_t l : links) {
                o << ++b << ' ' << tension_type(link_group[l]) << ' ' << id[g.link_i[l]] << ' ' << id[g.link_j[l]] << '\n';
                o << ++b << ' ' << compression_type(link_group[l]) << ' ' << id[g.link_i[l]] << ' ' << id[g.link_j[l]] << '\n';
            }
            for (std::size_t l : contact)
                o << ++b << ' ' << compression_type(link_group[l]) << ' ' << id[g.link_i[l]] << ' ' << id[g.link_j[l]] << '\n';
        }
        f.commit();
        record("data.lammps");
    }
    // tables, kSectionsPerFile sections per file; bond_coeffs.lammps names them
    {
        AtomicFile coeffs(dir / "bond_coeffs.lammps");
        coeffs.stream() << "# bond types of " << header << "\n# type file section: tension bonds (Hookean "
                        << "above r0; breaks at eps_cr) and compression bonds ("
                        << std::visit([](const auto& l) { return std::decay_t<decltype(l)>::kLabel; }, law)
                        << " below r0, of links and of contact_only pairs)\n";
        for (std::size_t f0 = 0; f0 < sum.classes.size(); f0 += kSectionsPerFile) {
            const fs::path rel = fs::path("tables") / fmt::format("bonds_{:05d}.table", f0 / kSectionsPerFile);
            AtomicFile tf(dir / rel);
            auto& o = tf.stream();
            o << "# LAMMPS bond tables (r, E, F = -dE/dr) of " << header << "\n\n";
            for (std::size_t t = f0; t < std::min(sum.classes.size(), f0 + kSectionsPerFile); ++t) {
                const LammpsBondClass& c = sum.classes[t];
                const std::string key = fmt::format("B{}", t + 1);
                o << "# type " << (t + 1) << ": "
                  << (c.kind == LammpsBondClass::Kind::tension ? "tension" : c.contact_only ? "compression (contact_only)" : "compression")
                  << " r0 = " << num(c.r0) << " k = " << num(c.k) << " members = " << c.members << '\n';
                write_table_section(o, key, lammps_bond_table(c, lp, opt.table_points));
                coeffs.stream() << "bond_coeff " << (t + 1) << ' ' << rel.generic_string() << ' ' << key << '\n';
            }
            tf.commit();
            record(rel);
        }
        if (sum.classes.empty()) coeffs.stream() << "bond_coeff 1 NULL\n";
        coeffs.commit();
        record("bond_coeffs.lammps");
    }
    {
        AtomicFile f(dir / "breaks.lammps");
        f.stream() << "# fix bond/break per bond type (LAMMPS 29 Sep 2021 breaks one type per fix): tension bonds at\n"
                      "# r0 (1 + eps_cr) every brk_every steps, compression bonds released once opened by the release margin\n";
        for (std::size_t t = 0; t < sum.classes.size(); ++t) {
            const LammpsBondClass& c = sum.classes[t];
            if (c.r_break <= 0.0) continue;
            f.stream() << "fix brk" << (t + 1) << " all bond/break "
                       << (c.kind == LammpsBondClass::Kind::tension ? "${brk_every} " : "${rel_every} ") << (t + 1) << ' '
                       << num(c.r_break) << '\n';
        }
        f.commit();
        record("breaks.lammps");
    }
    if (pair_contacts) {
        AtomicFile f(dir / "contact.table");
        f.stream() << "# LAMMPS pair table: contact of never-linked pairs, the compression law at lambda = "
                   << num(kContactDistance) << " with k_mean = " << num(lp.k_mean) << "; " << header << "\n\n";
        write_table_section(f.stream(), "CONTACT",
                            lammps_pair_table(lp, kContactDistance * (1.0 - opt.compression_range), opt.pair_table_points));
        f.commit();
        record("contact.table");
        AtomicFile pc(dir / "pair_coeffs.lammps");
        pc.stream() << "# never-linked contacts: the pair contact for type pairs whose sites are not lattice neighbours;\n"
                       "# none between (possible) neighbours: their broken links keep their compression bond\n";
        for (int a = 1; a <= kTypeColumns * kTypeRows; ++a)
            for (int b = a; b <= kTypeColumns * kTypeRows; ++b) {
                if (link_type_pair(a, b)) pc.stream() << "pair_coeff " << a << ' ' << b << " none\n";
                else pc.stream() << "pair_coeff " << a << ' ' << b << " table contact.table CONTACT " << num(kContactDistance) << '\n';
            }
        pc.commit();
        record("pair_coeffs.lammps");
    }
    return max_hi;
}

void check_options(const LammpsExportOptions& opt) {
    if (opt.break_every < 1) throw Error("lattice: LAMMPS export: break_every must be >= 1");
    if (opt.release_every < 1) throw Error("lattice: LAMMPS export: release_every must be >= 1");
    if (opt.table_points < 3) throw Error("lattice: LAMMPS export: tables need >= 3 points");
    if (!(opt.compression_range > 0.0 && opt.compression_range < 1.0))
        throw Error("lattice: LAMMPS export: compression_range must lie in (0, 1)");
    if (!(opt.r0_resolution >= 0.0) || !(opt.k_resolution >= 0.0) || !(opt.tension_margin > 0.0) || !(opt.release_margin > 0.0))
        throw Error("lattice: LAMMPS export: resolutions must be >= 0 and the tension margin > 0");
}

/// The deck from `units` to `timestep`: styles, read_data, coefficients, neighbours.
void write_deck_prelude(std::ostream& o, const LammpsExportOptions& opt, const LatticeParams& lp, const LammpsExportSummary& sum,
                        bool pair_contacts, double comm_cut, double dt) {
    o << "units lj\ndimension 2\natom_style bond\nboundary s s p\n";
    if (opt.style == LammpsStyle::brittle) {
        // the law's name and parameters, as it gives them (brittle-lammps makes the law back from them)
        const LinkLawValues law = link_law_values(link_law(lp));
        std::string bond_args = law.name, pair_args = law.name, names = "compression";
        for (std::size_t i = 0; i < law.values.size(); ++i) {
            const LawParameter& par = law.parameters[i];
            const std::string v = par.flag ? (law.values[i] != 0.0 ? "yes" : "no") : num(law.values[i]);
            bond_args += ' ' + v;
            names += std::string(" ") + par.name;
            if (par.contact) pair_args += ' ' + v;
        }
        o << "newton on   # bond_style brittle: each bond stored once, on its first atom\n";
        o << "fix " << kBrittleFix << " all property/atom " << kBrittleArray << ' ' << 2 * sum.bond_slots
          << "   # r0, k of each atom's bond slots (travels with the atom, restarts with it)\n";
        o << "bond_style brittle " << bond_args << "   # brittle's link law: " << names << "\n";
        if (pair_contacts)
            o << "pair_style brittle/contact " << pair_args << ' ' << num(kContactDistance) << ' ' << num(lp.k_mean)
              << "   # never-linked contacts at lambda with k_mean\n";
        else o << "pair_style none   # no never-linked contacts (lattice.contacts = false)\n";
        o << "read_data data.lammps fix " << kBrittleFix << " NULL " << kBrittleSection << "\n";
        o << "bond_coeff *   # none: r0 and k are per bond (d2_brittle); type 1 intact, 2 broken, 3 contact_only\n";
        if (pair_contacts) o << "pair_coeff * *\n";
        o << "# every bonded pair (intact, broken or contact_only) is excluded from the contact pair style\n"
             "special_bonds lj/coul 0.0 1.0 1.0\n";
        o << "neighbor " << num(kNeighborSkin) << " bin\nneigh_modify every 1 delay 0 check yes\n";
        o << "comm_modify cutoff " << num(comm_cut) << "   # >= the longest length a bond carries force at + skin\n";
        o << "timestep " << num(dt) << "\n";
        // the broken links: bond types summed (intact 1, broken 2, contact_only 3) less the bonds, less 2 per contact_only
        o << "compute btype all property/local btype\ncompute btsum all reduce sum c_btype\n";
        o << "variable nbroken equal c_btsum-bonds-" << 2 * sum.contact_only << "\n";
        return;
    }
    o << "bond_style table linear " << opt.table_points << "\n";
    if (pair_contacts) o << "pair_style hybrid table linear " << opt.pair_table_points << "   # never-linked contacts\n";
    else o << "pair_style none   # no never-linked contacts (lattice.contacts = false)\n";
    o << "read_data data.lammps\n";
    o << "include bond_coeffs.lammps\n";
    if (pair_contacts)
        o << "include pair_coeffs.lammps\n"
             "# linked pairs (and contact_only pairs) have their own bonds: no pair term while bonded\n"
             "special_bonds lj/coul 0.0 1.0 1.0\n";
    o << "neighbor " << num(kNeighborSkin) << " bin\nneigh_modify every 1 delay 0 check yes\n";
    o << "comm_modify cutoff " << num(comm_cut) << "   # >= the longest bond table + skin (bonds across ranks)\n";
    o << "timestep " << num(dt) << "\n";
}

/// The deck header's account of the lattice: counts, and the class errors of the tables deck.
std::string lattice_counts(const LammpsExportSummary& sum) {
    if (sum.brittle_style)
        return fmt::format("{} atoms, {} links + {} contact_only pairs, one bond each (bond_style brittle: its own r0 and k, "
                           "the state as the bond type)",
                           sum.atoms, sum.links, sum.contact_only);
    return fmt::format("{} atoms, {} links (a tension + a compression bond each) + {} contact_only pairs in {} bond types; "
                       "max prestrain {:.3g}, max stiffness error {:.3g}",
                       sum.atoms, sum.links, sum.contact_only, sum.classes.size(), sum.max_prestrain, sum.max_k_error);
}

/// The deck's communication cutoff: LAMMPS warns below 1.5 × the longest rest length
/// (its bond-length estimate); at least the longest table, plus the skin [l_c].
double comm_cutoff(const LammpsExportSummary& sum, double max_hi) {
    double max_r0 = 0.0;
    for (const auto& c : sum.classes) max_r0 = std::max(max_r0, c.r0);
    return std::max(max_hi, kCommBondFactor * max_r0) + kNeighborSkin;
}

/// The first lines of an in.lammps deck: what wrote it, how to run it, what -var overrides,
/// and the page (`doc`) that maps brittle's model onto LAMMPS's commands.
void write_deck_preamble(std::ostream& o, const std::string& header, const LammpsExportOptions& opt, const std::string& doc) {
    o << "# " << header << "\n";
    if (!opt.command_line.empty()) o << "# written by: " << opt.command_line << "\n";
    if (opt.style == LammpsStyle::brittle)
        o << "# Run from this folder: brittle-lammps -in in.lammps   (MPI: mpirun -np 2 brittle-lammps -in in.lammps)\n"
             "# Override with -var: nsteps, out_every, dump_every.  The link law is brittle's own (bond_style brittle):\n"
             "# " << doc << ".  Units: lj = the lattice's reduced units (l_c = 1, m = 1).\n";
    else
        o << "# Run from this folder: lmp -in in.lammps   (MPI: mpirun -np 2 lmp -in in.lammps)\n"
             "# Override with -var: nsteps, out_every, brk_every, rel_every, dump_every.  Mapping and what is not exact:\n"
             "# " << doc << ".  Units: lj = the lattice's reduced units (l_c = 1, m = 1).\n";
}

}  // namespace

std::vector<LammpsTableRow> lammps_bond_table(const LammpsBondClass& c, const LatticeParams& p, int n) {
    if (n < 3) throw Error("lattice: LAMMPS tables need at least 3 points");
    const double d = (c.r_hi - c.r_lo) / (n - 1);
    const auto nc = static_cast<int>(std::lround((c.r0 - c.r_lo) / d));
    std::vector<LammpsTableRow> rows(static_cast<std::size_t>(n));
    // an intact link is a tension bond (the law above r0) plus a compression bond (the
    // broken-link / contact branch, which is the law below r0 and nothing above it)
    std::visit([&](const auto& law) {
        for (int i = 0; i < n; ++i) {
            // r0 exactly on node nc, so the kink of the law sits on the grid
            const double r = i == nc ? c.r0 : c.r0 + (i - nc) * d;
            LammpsTableRow& row = rows[static_cast<std::size_t>(i)];
            row = {r, 0.0, 0.0};
            if (c.kind == LammpsBondClass::Kind::tension && r > c.r0) {
                row.e = law.energy(r, c.r0, c.k);
                row.f = law.force(r, c.r0, c.k);
            } else if (c.kind == LammpsBondClass::Kind::compression && r < c.r0) {
                row.e = law.contact_energy(r, c.r0, c.k);
                row.f = law.contact_force(r, c.r0, c.k);
            }
        }
    }, link_law(p));
    return rows;
}

std::vector<LammpsTableRow> lammps_pair_table(const LatticeParams& p, double r_lo, int n) {
    if (n < 3) throw Error("lattice: LAMMPS tables need at least 3 points");
    std::vector<LammpsTableRow> rows(static_cast<std::size_t>(n));
    std::visit([&](const auto& law) {  // the engine's contact branch at λ̄ with k̄
        for (int i = 0; i < n; ++i) {
            const double r = i + 1 == n ? kContactDistance : r_lo + (kContactDistance - r_lo) * i / (n - 1);
            rows[static_cast<std::size_t>(i)] = {r, law.contact_energy(r, kContactDistance, p.k_mean),
                                                 law.contact_force(r, kContactDistance, p.k_mean)};
        }
    }, link_law(p));
    return rows;
}

LammpsExportSummary export_lammps(const CavityConfig& config_in, const LammpsExportOptions& opt, const fs::path& dir) {
    if (config_in.boundary == BoundaryMode::absorbing)
        throw ValidityError("lattice LAMMPS export",
                            "boundary.mode = \"absorbing\": the graded viscous layer (v ← v exp(−γ(s) δt)) has no "
                            "Debian-12 LAMMPS form; export with \"stop_at_wave\" or \"enlarge\"");
    check_options(opt);
    config_in.validate();
    const CavityConfig cfg = config_in.resolved();
    const LatticeParams& lp = cfg.lattice;
    const bool pair_contacts = lp.contacts && opt.pair_contacts;
    const ReducedConstants k0 = cfg.constants();
    const double rate = cfg.rate_over_CL * k0.C_L;
    const Geometry g = make_disordered_lattice(lp, cfg.seed, opt.realization);
    const std::size_t n = g.size();

    LammpsExportSummary sum;
    // ---- the cavity and its rim: the nucleus the cavity experiment makes ----------------------
    const double cx = 0.5 * (g.xmin + g.xmax), cy = 0.5 * (g.ymin + g.ymax);
    const CavityNucleus nu = nucleate_cavity(g, cx, cy, cfg.a0_over_lc);
    const std::vector<double>& r = nu.r_init;
    const std::vector<std::uint8_t>& gone = nu.gone;
    const std::vector<std::uint8_t>& perim = nu.perim;
    sum.perimeter = nu.perimeter;
    const double R0 = nu.r_mean;
    double t_end = cfg.end_time();
    if (cfg.boundary == BoundaryMode::stop_at_wave && !cfg.delta_a_over_lc)
        t_end = (inscribed_radius(lp.nx, lp.ny) - R0) / k0.C_L;
    sum.steps = static_cast<std::int64_t>(std::floor(t_end / cfg.dt + 1e-9));
    sum.center_x = cx;
    sum.center_y = cy;
    sum.rim_radius0 = R0;
    sum.rim_speed = rate;
    sum.K0 = k0.K0;

    std::vector<int> mol(n, 0);
    std::vector<double> vx(n, 0.0), vy(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        mol[i] = perim[i] ? 1 : 0;
        if (perim[i] && r[i] > 0.0) {
            vx[i] = rate * (g.x[i] - cx) / r[i];
            vy[i] = rate * (g.y[i] - cy) / r[i];
        }
    }
    const std::string header = fmt::format("brittle-lattice export-lammps: scene {}, seed {}, realization {}", opt.scene_name,
                                           cfg.seed, opt.realization);
    const double max_hi = write_lattice(g, lp, gone, mol, vx, vy, pair_contacts, header, opt, dir, sum);
    {
        const double comm_cut = comm_cutoff(sum, max_hi);
        AtomicFile f(dir / "in.lammps");
        auto& o = f.stream();
        write_deck_preamble(o, header, opt, "docs/scenes/lattice_lammps.md");
        o << "# " << lattice_counts(sum) << "\n";
        if (lp.contacts && !pair_contacts)
            o << "# NOT exported: contacts between never-linked particles (lattice.contacts = true in the scene)\n";
        o << "variable nsteps index " << sum.steps << "      # brittle's run: until the wave reaches the edge / the requested expansion\n"
          << "variable out_every index " << cfg.output_every << "    # output.every: traction averaged over this many steps\n"
          << "variable brk_every index " << opt.break_every << "      # fix bond/break interval of tension bonds (brittle: every step)\n"
          << "variable rel_every index " << opt.release_every << "     # release check of compression bonds\n"
          << "variable dump_every index " << opt.dump_every << "     # > 0: dump custom (atoms) and dump local (bonds)\n";
        write_deck_prelude(o, opt, lp, sum, pair_contacts, comm_cut, cfg.dt);
        o << "# ---- the cavity rim (lattice/src/Cavity.cpp): R(t) = R0 + adot t; a particle inside R joins the rim\n"
             "# for good and moves radially at adot (fix setforce makes its next half-kicks land on that velocity)\n";
        o << "variable cx equal " << num(cx) << "\nvariable cy equal " << num(cy) << "\n";
        o << "variable R0 equal " << num(R0) << "\nvariable adot equal " << num(rate) << "\n";
        o << "variable K0 equal " << num(k0.K0) << "   # pristine bulk modulus: traction unit\n";
        o << "variable R equal v_R0+v_adot*time\n";
        o << "group perim molecule 1\n";
        o << "variable dist atom sqrt((x-v_cx)^2+(y-v_cy)^2)\n";
        o << "variable inrim atom \"gmask(perim) || (v_dist < v_R)\"\n";
        o << "group rim dynamic all var inrim every 1\n";
        if (opt.style == LammpsStyle::tables) o << "include breaks.lammps\n";
        o << "fix integrate all nve\n";
        o << "fix rimforce all store/force   # the lattice's forces, before fix rimdrive replaces those of the rim\n";
        o << "variable rimfx atom (v_adot*(x-v_cx)/v_dist-vx)/dt\n";
        o << "variable rimfy atom (v_adot*(y-v_cy)/v_dist-vy)/dt\n";
        o << "fix rimdrive rim setforce v_rimfx v_rimfy 0.0\n";
        o << "fix plane all enforce2d\n";
        o << "# ---- output: sigma_r^c / K0 = sum over the rim of the inward radial force / (2 pi R) / K0\n";
        o << "variable frad atom -(f_rimforce[1]*(x-v_cx)+f_rimforce[2]*(y-v_cy))/v_dist\n";
        o << "compute rimf rim reduce sum v_frad\n";
        o << "variable one atom 1\ncompute rimn rim reduce sum v_one\n";
        o << "variable traction equal c_rimf/(2*PI*v_R)/v_K0\n";
        o << "variable rimcount equal c_rimn\n";
        o << "fix traction all ave/time 1 ${out_every} ${out_every} v_traction v_R v_rimcount file traction.lammps.txt format \" %.12g\"\n";
        o << "if \"${dump_every} > 0\" then &\n"
             "  \"dump atoms all custom ${dump_every} dump.atoms id mol x y vx vy\" &\n"
             "  \"compute bonds all property/local batom1 batom2 btype\" &\n"
             "  \"compute blen all bond/local dist engpot\" &\n"
             "  \"dump bonds all local ${dump_every} dump.bonds index c_bonds[1] c_bonds[2] c_bonds[3] c_blen[1] c_blen[2]\"\n";
        o << "thermo_style custom step time v_R v_traction bonds ke pe\n";
        if (opt.style == LammpsStyle::brittle) o << "thermo_modify lost/bond ignore   # a broken bond whose atoms parted beyond the ghost cutoff carries nothing\n";
        o << "thermo ${out_every}\n";
        o << "run ${nsteps}\n";
        f.commit();
        sum.files.push_back("in.lammps");
    }
    return sum;
}

}  // namespace brittle::lattice

// ---- the dynamic uniaxial tension test (§3.3) ---------------------------------------------------
namespace brittle::lattice {
namespace {
/// Columns at each lateral edge whose mean x measures the width, and the half height of their
/// mid-height band [-, l_c]: the values of Tension.cpp (kEdgeColumns, kWidthBandHalf), T3.
constexpr int kTensionEdgeColumns = 2;
constexpr double kTensionWidthBandHalf = 5.0;
/// Molecule ids of the tension data file: the bottom / top grip rows (3.4), the left / right
/// mid-height edge columns of ε_x (T3); 0 the others.
constexpr int kMolBottom = 1, kMolTop = 2, kMolLeft = 3, kMolRight = 4;
}  // namespace

LammpsTensionSummary export_lammps(const TensionConfig& c, const LammpsExportOptions& opt, const fs::path& dir) {
    if (c.method == TensionMethod::quasi_static)
        throw ValidityError("lattice LAMMPS export",
                            "tension.method = \"quasi_static\": brittle relaxes every load step with FIRE (affine "
                            "step + relax_fire); a LAMMPS deck of displace_atoms + minimize per increment could "
                            "approximate it but is not exported; export method = \"dynamic\"");
    check_options(opt);
    c.validate();
    const LatticeParams& lp = c.lattice;
    const bool pair_contacts = lp.contacts && opt.pair_contacts;
    const ReducedConstants k0 = c.constants();
    const Geometry g = make_disordered_lattice(lp, c.seed, opt.realization);
    const std::size_t n = g.size();
    LammpsTensionSummary ts;
    ts.rate = c.rate_reduced();
    ts.dt = c.dt_used();
    ts.E0 = k0.E0;
    // ---- the specimen as Tension.cpp describe() sees it -------------------------------------------
    ts.xc = 0.5 * (g.xmin + g.xmax);
    ts.yc = 0.5 * (g.ymin + g.ymax);
    std::vector<int> mol(n, 0);
    double yb = 0.0, yt = 0.0, xl = 0.0, xr = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const int row = static_cast<int>(i) / g.nx, col = static_cast<int>(i) % g.nx;
        if (row < c.grip_rows) mol[i] = kMolBottom, yb += g.y[i], ++ts.grips_bottom;
        if (row >= g.ny - c.grip_rows) mol[i] = kMolTop, yt += g.y[i], ++ts.grips_top;
        if (mol[i] == 0 && std::abs(g.y[i] - ts.yc) < kTensionWidthBandHalf) {
            if (col < kTensionEdgeColumns) mol[i] = kMolLeft, xl += g.x[i], ++ts.width_left;
            if (col >= g.nx - kTensionEdgeColumns) mol[i] = kMolRight, xr += g.x[i], ++ts.width_right;
        }
    }
    if (ts.grips_bottom == 0 || ts.grips_top == 0 || ts.width_left == 0 || ts.width_right == 0)
        throw Error("lattice: LAMMPS export: the tension specimen has no grip rows or width columns");
    ts.L0 = yt / static_cast<double>(ts.grips_top) - yb / static_cast<double>(ts.grips_bottom);
    ts.W0 = xr / static_cast<double>(ts.width_right) - xl / static_cast<double>(ts.width_left);
    for (std::size_t l = 0; l < g.links(); ++l)
        ts.material_links += g.link_state[l] == LinkState::intact || g.link_state[l] == LinkState::broken;
    ts.A0 = static_cast<double>(ts.material_links) * area_per_link();  // (T2) at ε = 0
    // initial velocity field (3.3): every particle (homogeneous) or the grips only (natural)
    std::vector<double> vx(n, 0.0), vy(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        if (c.setup == TensionSetup::homogeneous || mol[i] == kMolBottom || mol[i] == kMolTop) {
            vx[i] = -c.nu_eps * ts.rate * (g.x[i] - ts.xc);
            vy[i] = ts.rate * (g.y[i] - ts.yc);
        }
    // brittle's sampling (Tension.cpp run_dynamic): a row every `every` steps, up to max_strain
    const double strain_per_step = ts.rate * ts.dt;
    ts.every = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(lp.eps_cr / (c.samples_per_eps_cr * strain_per_step))));
    const auto rows = static_cast<std::int64_t>(std::ceil(c.max_strain / (strain_per_step * static_cast<double>(ts.every)) - 1e-9));
    ts.steps = std::max<std::int64_t>(1, rows) * ts.every;
    ts.lattice.steps = ts.steps;

    const std::string header = fmt::format("brittle-lattice export-lammps: tension scene {}, seed {}, realization {}",
                                           opt.scene_name, c.seed, opt.realization);
    const std::vector<std::uint8_t> gone(n, 0);
    LammpsExportSummary& sum = ts.lattice;
    const double max_hi = write_lattice(g, lp, gone, mol, vx, vy, pair_contacts, header, opt, dir, sum);
    const double comm_cut = comm_cutoff(sum, max_hi);
    AtomicFile f(dir / "in.lammps");
    auto& o = f.stream();
    write_deck_preamble(o, header, opt, "docs/scenes/lattice_lammps.md (\"Tension\")");
    o << fmt::format("# dynamic uniaxial tension (§3.3), {} set-up: {}\n",
                     c.setup == TensionSetup::homogeneous ? "homogeneous" : "natural", lattice_counts(sum));
    o << fmt::format("# strain rate {} /s x {} s (material preset {}) = {} per reduced time unit\n", c.strain_rate_per_s,
                     c.material.time_unit_s, c.material.name, num(ts.rate));
    if (lp.contacts && !pair_contacts)
        o << "# NOT exported: contacts between never-linked particles (lattice.contacts = true in the scene)\n";
    o << "variable nsteps index " << ts.steps << "      # brittle's run to tension.max_strain = " << num(c.max_strain) << "\n"
      << "variable out_every index " << ts.every << "    # brittle's curve sampling (samples_per_eps_cr)\n"
      << "variable brk_every index " << opt.break_every << "      # fix bond/break interval of tension bonds (brittle: every step)\n"
      << "variable rel_every index " << opt.release_every << "     # release check of compression bonds\n"
      << "variable dump_every index " << opt.dump_every << "     # > 0: dump custom (atoms) and dump local (bonds)\n";
    write_deck_prelude(o, opt, lp, sum, pair_contacts, comm_cut, ts.dt);
    o << "# ---- the grips (3.4): rows at both ends move for ever at the velocity of the initial field (3.3)\n"
         "# (x and y: they contract laterally with nu_eps); fix setforce 0 keeps nve from changing it\n";
    o << "variable rate equal " << num(ts.rate) << "   # strain rate [1/reduced time]\n";
    o << "variable E0 equal " << num(k0.E0) << "   # pristine Young's modulus: stress unit\n";
    o << "variable A0 equal " << num(ts.A0) << "   # (T2) N_links sqrt(3)/6 at zero strain\n";
    o << "variable W0 equal " << num(ts.W0) << "   # mid-height width between the edge columns (T3)\n";
    o << "group bottom molecule " << kMolBottom << "\ngroup top molecule " << kMolTop << "\n";
    o << "group grips molecule " << kMolBottom << ' ' << kMolTop << "\n";
    o << "group left molecule " << kMolLeft << "\ngroup right molecule " << kMolRight << "\n";
    if (opt.style == LammpsStyle::tables) o << "include breaks.lammps\n";
    o << "fix integrate all nve\n";
    o << "fix gripforce all store/force   # the lattice's forces on the grips, before fix grip zeroes them\n";
    o << "fix grip grips setforce 0.0 0.0 0.0\n";
    o << "fix plane all enforce2d\n";
    o << "# ---- output (docs/equations/lattice_tension.md): eps_y = rate t (T3), eps_x from the edge columns,\n"
         "# sigma = -(1/A) sum (f/r) dx dx over bonds and contacts (T1: compute stress/atom, virial only), A (T2),\n"
         "# sigma_y^grip = (-sum_top f_y + sum_bottom f_y)/(2 W)\n";
    o << "compute sa all stress/atom NULL pair bond\n";
    o << "compute ssum all reduce sum c_sa[1] c_sa[2]\n";
    o << "compute ftop top reduce sum f_gripforce[2]\ncompute fbot bottom reduce sum f_gripforce[2]\n";
    o << "variable epsy equal v_rate*time\n";
    o << "variable epsx equal (xcm(right,x)-xcm(left,x))/v_W0-1\n";
    o << "variable area equal v_A0*(1+v_epsx)*(1+v_epsy)\n";
    o << "variable sy equal c_ssum[2]/v_area/v_E0\nvariable sx equal c_ssum[1]/v_area/v_E0\n";
    o << "variable sgrip equal 0.5*(c_fbot-c_ftop)/(v_W0*(1+v_epsx))/v_E0\n";
    // bonds less broken links: the damage numerator bonds(0) - nbonds as in the tables deck
    o << (opt.style == LammpsStyle::brittle ? "variable nbonds equal bonds-v_nbroken\n" : "variable nbonds equal bonds\n");
    o << "fix curve all ave/time 1 1 ${out_every} v_epsy v_epsx v_sy v_sx v_sgrip v_nbonds file curve.lammps.txt "
         "format \" %.12g\"\n";
    o << "if \"${dump_every} > 0\" then &\n"
         "  \"dump atoms all custom ${dump_every} dump.atoms id mol x y vx vy\" &\n"
         "  \"compute bonds all property/local batom1 batom2 btype\" &\n"
         "  \"compute blen all bond/local dist engpot\" &\n"
         "  \"dump bonds all local ${dump_every} dump.bonds index c_bonds[1] c_bonds[2] c_bonds[3] c_blen[1] c_blen[2]\"\n";
    o << "thermo_style custom step time v_epsy v_sy v_sgrip bonds ke pe\n";
    if (opt.style == LammpsStyle::brittle) o << "thermo_modify lost/bond ignore   # a broken bond whose atoms parted beyond the ghost cutoff carries nothing\n";
    o << "thermo ${out_every}\n";
    o << "run ${nsteps}\n";
    f.commit();
    sum.files.push_back("in.lammps");
    return ts;
}

}  // namespace brittle::lattice
