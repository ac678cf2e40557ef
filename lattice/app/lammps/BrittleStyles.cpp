// bond_style brittle and pair_style brittle/contact: the engine's link law inside LAMMPS
// (BrittleStyles.hpp; docs/scenes/lattice_lammps.md, "brittle-lammps").
#include "BrittleStyles.hpp"

#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>


using namespace LAMMPS_NS;

namespace brittle::lattice::lammps {

namespace {
/// Every law's usage, "born_mayer B EPS_CR BREAKING(yes|no) | hooke …" (its contact
/// parameters only, for the pair style).
std::string law_usage(bool contact_only) {
    std::string out;
    for (const LinkLawValues& d : link_law_defaults()) {
        out += (out.empty() ? "" : " | ") + d.name;
        for (const LawParameter& par : d.parameters) {
            if (contact_only && !par.contact) continue;
            std::string n = par.name;
            for (char& c : n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            out += ' ' + n + (par.flag ? "(yes|no)" : "");
        }
    }
    return out;
}

/// The law as a restart file holds it: its name, then its parameter values (written and read
/// by rank 0, broadcast).
void write_law(const AnyLinkLaw& law, FILE* fp) {
    const LinkLawValues v = link_law_values(law);
    const int len = static_cast<int>(v.name.size()), n = static_cast<int>(v.values.size());
    std::fwrite(&len, sizeof(int), 1, fp);
    std::fwrite(v.name.data(), 1, v.name.size(), fp);
    std::fwrite(&n, sizeof(int), 1, fp);
    std::fwrite(v.values.data(), sizeof(double), v.values.size(), fp);
}
AnyLinkLaw read_law(LAMMPS* lmp, FILE* fp) {
    int len = 0, n = 0;
    LinkLawValues v;
    if (lmp->comm->me == 0) utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, lmp->error);
    MPI_Bcast(&len, 1, MPI_INT, 0, lmp->world);
    v.name.resize(static_cast<std::size_t>(len));
    if (lmp->comm->me == 0) {
        utils::sfread(FLERR, v.name.data(), 1, v.name.size(), fp, nullptr, lmp->error);
        utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, lmp->error);
    }
    MPI_Bcast(v.name.data(), len, MPI_CHAR, 0, lmp->world);
    MPI_Bcast(&n, 1, MPI_INT, 0, lmp->world);
    v.values.resize(static_cast<std::size_t>(n));
    if (lmp->comm->me == 0) utils::sfread(FLERR, v.values.data(), sizeof(double), v.values.size(), fp, nullptr, lmp->error);
    MPI_Bcast(v.values.data(), n, MPI_DOUBLE, 0, lmp->world);
    const std::optional<AnyLinkLaw> law = make_link_law(v);
    if (!law) lmp->error->all(FLERR, "brittle styles: the restart file holds link law " + v.name + " with " + std::to_string(n) +
                                         " parameters, which this brittle-lammps does not know");
    return *law;
}

Bond* make_bond(LAMMPS* lmp) { return new BondBrittle(lmp); }
Pair* make_pair(LAMMPS* lmp) { return new PairBrittleContact(lmp); }
}  // namespace

AnyLinkLaw parse_law(LAMMPS* lmp, const char* style, int narg, char** arg, bool contact_only, int& used) {
    const std::string usage = std::string(style) + " " + law_usage(contact_only) + (contact_only ? " LAMBDA K" : "");
    if (narg < 1) lmp->error->all(FLERR, "Illegal " + std::string(style) + " command: " + usage);
    for (LinkLawValues d : link_law_defaults()) {
        if (d.name != arg[0]) continue;
        used = 1;
        for (std::size_t i = 0; i < d.parameters.size(); ++i) {
            const LawParameter& par = d.parameters[i];
            if (contact_only && !par.contact) continue;  // the contacts do not use it: its default
            if (used >= narg) lmp->error->all(FLERR, "Illegal " + std::string(style) + " command: " + usage);
            const char* a = arg[used++];
            if (!par.flag) d.values[i] = utils::numeric(FLERR, a, false, lmp);
            else if (std::strcmp(a, "yes") == 0) d.values[i] = 1.0;
            else if (std::strcmp(a, "no") == 0) d.values[i] = 0.0;
            else lmp->error->all(FLERR, std::string(style) + ": " + par.name + " must be yes or no");
        }
        return *make_link_law(d);
    }
    lmp->error->all(FLERR, std::string(style) + ": unknown link law " + arg[0] + " (" + usage + ")");
}

void register_styles(LAMMPS* lmp) {
    (*lmp->force->bond_map)["brittle"] = &make_bond;
    (*lmp->force->pair_map)["brittle/contact"] = &make_pair;
}

// ==== bond_style brittle ======================================================================
BondBrittle::BondBrittle(LAMMPS* lmp) : Bond(lmp) {}

BondBrittle::~BondBrittle() {
    if (allocated) memory->destroy(setflag);
}

void BondBrittle::allocate() {
    allocated = 1;
    const int n = atom->nbondtypes;
    memory->create(setflag, n + 1, "bond:setflag");
    for (int i = 1; i <= n; ++i) setflag[i] = 0;
}

void BondBrittle::settings(int narg, char** arg) {
    int used = 0;
    law_ = parse_law(lmp, "bond_style brittle", narg, arg, false, used);
    if (used != narg) error->all(FLERR, "Illegal bond_style brittle command: bond_style brittle " + law_usage(false));
}

void BondBrittle::coeff(int narg, char** arg) {
    if (narg != 1) error->all(FLERR, std::string("Incorrect args for bond coefficients: bond_coeff * (brittle takes none)"));
    if (!allocated) allocate();
    int lo = 0, hi = 0;
    utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, lo, hi, error);
    for (int i = lo; i <= hi; ++i) setflag[i] = 1;
}

void BondBrittle::init_style() {
    if (atom->nbondtypes < kTypes)
        error->all(FLERR, "bond_style brittle needs " + std::to_string(kTypes) + " bond types (intact, broken, contact_only)");
    if (force->newton_bond == 0)
        error->all(FLERR, std::string("bond_style brittle needs newton_bond on (each bond stored once, with its d2_brittle slot)"));
    int flag = -1, cols = -1;
    array_ = atom->find_custom(kLinkArray, flag, cols);
    if (array_ < 0 || flag != 1 || cols < 2 || cols % 2 != 0)
        error->all(FLERR, std::string("bond_style brittle needs the per-atom array d2_brittle with 2 columns per bond slot "
                          "(fix ID all property/atom d2_brittle 2S, before read_data)"));
    slots_ = cols / 2;
}

double BondBrittle::equilibrium_distance(int /*type*/) { return kMeanLinkLength; }

bool BondBrittle::link_data(int i, tagint partner, double& r0, double& k, int& slot) const {
    const int nb = atom->num_bond[i];
    const tagint* ba = atom->bond_atom[i];
    for (int m = 0; m < nb; ++m)
        if (ba[m] == partner) {
            if (m >= slots_) error->one(FLERR, "bond_style brittle: atom " + std::to_string(atom->tag[i]) + " has more bonds than d2_brittle has slots");
            const double* row = atom->darray[array_][i];
            r0 = row[2 * m];
            k = row[2 * m + 1];
            slot = m;
            return true;
        }
    return false;
}

void BondBrittle::compute(int eflag, int vflag) {
    ev_init(eflag, vflag);
    std::visit([&](const auto& law) { compute_law(law, eflag_either != 0); }, law_);
}

template <class Law>
void BondBrittle::compute_law(const Law& law, bool energy) {
    double** x = atom->x;
    double** f = atom->f;
    const tagint* tag = atom->tag;
    int** bondlist = neighbor->bondlist;
    const int nbondlist = neighbor->nbondlist;
    const int nlocal = atom->nlocal;
    const int newton_bond = force->newton_bond;
    const int* num_bond = atom->num_bond;
    const tagint* const* bond_atom = atom->bond_atom;
    const double* const* links = atom->darray[array_];
    for (int n = 0; n < nbondlist; ++n) {
        // with newton_bond on, the first atom of a bond-list entry is the local atom that stores the bond
        const int i1 = bondlist[n][0], i2 = bondlist[n][1], type = bondlist[n][2];
        int slot = 0;
        while (slot < num_bond[i1] && bond_atom[i1][slot] != tag[i2]) ++slot;
        if (slot == num_bond[i1] || slot >= slots_)
            error->one(FLERR, "bond_style brittle: bond " + std::to_string(tag[i1]) + "-" + std::to_string(tag[i2]) +
                                  " not found on its atom, or beyond the slots of d2_brittle");
        const double r0 = links[i1][2 * slot], k = links[i1][2 * slot + 1];
        const double delx = x[i1][0] - x[i2][0], dely = x[i1][1] - x[i2][1], delz = x[i1][2] - x[i2][2];
        const double r = std::sqrt(delx * delx + dely * dely + delz * delz);
        const bool intact = type == kIntact;
        double fmag = 0.0, ebond = 0.0;
        if (type == kContactOnly) {
            fmag = law.contact_force(r, r0, k);  // as the engine's side list of contact_only pairs
            if (energy) ebond = law.contact_energy(r, r0, k);
        } else {
            fmag = law.pair_force(r, r0, 1.0 / r0, k, intact);  // the engine's force-loop primitive
            if (energy) ebond = intact ? law.energy(r, r0, k) : law.contact_energy(r, r0, k);
        }
        // the engine breaks a link after the force evaluation in which it reached the rupture
        // length (this step's force is still the intact one): irreversible, recorded in the type
        if (intact && law.ruptures(r, r0)) {
            bondlist[n][2] = kBroken;
            atom->bond_type[i1][slot] = kBroken;
        }
        const double fbond = fmag / r;  // f_i1 = del fbond: positive fmag pushes the pair apart
        f[i1][0] += delx * fbond;
        f[i1][1] += dely * fbond;
        f[i1][2] += delz * fbond;
        if (newton_bond || i2 < nlocal) {
            f[i2][0] -= delx * fbond;
            f[i2][1] -= dely * fbond;
            f[i2][2] -= delz * fbond;
        }
        if (evflag) ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
    }
}

double BondBrittle::single(int type, double rsq, int i, int j, double& fforce) {
    double r0 = 0.0, k = 0.0;
    int slot = 0;
    if (!link_data(i, atom->tag[j], r0, k, slot) && !link_data(j, atom->tag[i], r0, k, slot)) {
        fforce = 0.0;
        return 0.0;
    }
    const double r = std::sqrt(rsq);
    return std::visit([&](const auto& law) {
        const bool intact = type == kIntact;
        const double fmag = type == kContactOnly ? law.contact_force(r, r0, k) : law.pair_force(r, r0, 1.0 / r0, k, intact);
        fforce = fmag / r;
        return intact ? law.energy(r, r0, k) : law.contact_energy(r, r0, k);
    }, law_);
}

void BondBrittle::write_restart(FILE* fp) { write_law(law_, fp); }

void BondBrittle::read_restart(FILE* fp) {
    law_ = read_law(lmp, fp);
    allocate();
    for (int i = 1; i <= atom->nbondtypes; ++i) setflag[i] = 1;
}

// ==== pair_style brittle/contact ===============================================================
PairBrittleContact::PairBrittleContact(LAMMPS* lmp) : Pair(lmp) {
    single_enable = 1;
    restartinfo = 1;
    one_coeff = 1;
}

PairBrittleContact::~PairBrittleContact() {
    if (allocated) {
        memory->destroy(setflag);
        memory->destroy(cutsq);
    }
}

void PairBrittleContact::allocate() {
    allocated = 1;
    const int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
    for (int i = 1; i <= n; ++i)
        for (int j = i; j <= n; ++j) setflag[i][j] = 0;
}

void PairBrittleContact::settings(int narg, char** arg) {
    int used = 0;
    law_ = parse_law(lmp, "pair_style brittle/contact", narg, arg, true, used);
    if (narg != used + 2)
        error->all(FLERR, "Illegal pair_style brittle/contact command: pair_style brittle/contact " + law_usage(true) + " LAMBDA K");
    lambda_ = utils::numeric(FLERR, arg[used], false, lmp);
    k_ = utils::numeric(FLERR, arg[used + 1], false, lmp);
    if (!(lambda_ > 0.0) || !(k_ >= 0.0)) error->all(FLERR, std::string("pair_style brittle/contact: LAMBDA > 0 and K >= 0 required"));
}

void PairBrittleContact::coeff(int narg, char** arg) {
    if (narg != 2 || std::strcmp(arg[0], "*") != 0 || std::strcmp(arg[1], "*") != 0)
        error->all(FLERR, std::string("Incorrect args for pair coefficients: pair_coeff * * (brittle/contact takes none)"));
    if (!allocated) allocate();
    for (int i = 1; i <= atom->ntypes; ++i)
        for (int j = i; j <= atom->ntypes; ++j) setflag[i][j] = 1;
}

void PairBrittleContact::init_style() {
    // the engine's contacts are between never-linked pairs: every bonded pair (intact, broken or
    // contact_only) is excluded, all others interact in full
    if (force->special_lj[1] != 0.0 || force->special_lj[2] != 1.0 || force->special_lj[3] != 1.0)
        error->all(FLERR, std::string("pair_style brittle/contact needs special_bonds lj 0.0 1.0 1.0"));
    neighbor->request(this, instance_me);
}

double PairBrittleContact::init_one(int /*i*/, int /*j*/) { return lambda_; }

void PairBrittleContact::compute(int eflag, int vflag) {
    ev_init(eflag, vflag);
    std::visit([&](const auto& law) { compute_law(law, eflag_either != 0); }, law_);
}

template <class Law>
void PairBrittleContact::compute_law(const Law& law, bool energy) {
    double** x = atom->x;
    double** f = atom->f;
    const int nlocal = atom->nlocal;
    const int newton_pair = force->newton_pair;
    const double rc2 = lambda_ * lambda_;
    for (int ii = 0; ii < list->inum; ++ii) {
        const int i = list->ilist[ii];
        const int* jlist = list->firstneigh[i];
        for (int jj = 0; jj < list->numneigh[i]; ++jj) {
            int j = jlist[jj];
            if (sbmask(j) == 1) continue;  // a bonded pair (special_lj[1] = 0)
            j &= NEIGHMASK;
            const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
            const double rsq = delx * delx + dely * dely + delz * delz;
            if (rsq >= rc2) continue;
            const double r = std::sqrt(rsq);
            const double fpair = law.contact_force(r, lambda_, k_) / r;  // as the engine's cell-list contacts
            f[i][0] += delx * fpair;
            f[i][1] += dely * fpair;
            f[i][2] += delz * fpair;
            if (newton_pair || j < nlocal) {
                f[j][0] -= delx * fpair;
                f[j][1] -= dely * fpair;
                f[j][2] -= delz * fpair;
            }
            if (evflag) ev_tally(i, j, nlocal, newton_pair, energy ? law.contact_energy(r, lambda_, k_) : 0.0, 0.0, fpair, delx, dely, delz);
        }
    }
    if (vflag_fdotr) virial_fdotr_compute();
}

double PairBrittleContact::single(int /*i*/, int /*j*/, int /*itype*/, int /*jtype*/, double rsq, double /*factor_coul*/,
                                  double /*factor_lj*/, double& fforce) {
    if (rsq >= lambda_ * lambda_) {
        fforce = 0.0;
        return 0.0;
    }
    const double r = std::sqrt(rsq);
    return std::visit([&](const auto& law) {
        fforce = law.contact_force(r, lambda_, k_) / r;
        return law.contact_energy(r, lambda_, k_);
    }, law_);
}

void PairBrittleContact::write_restart(FILE* fp) { write_restart_settings(fp); }

void PairBrittleContact::read_restart(FILE* fp) {
    read_restart_settings(fp);
    allocate();
    for (int i = 1; i <= atom->ntypes; ++i)
        for (int j = i; j <= atom->ntypes; ++j) setflag[i][j] = 1;
}

void PairBrittleContact::write_restart_settings(FILE* fp) {
    write_law(law_, fp);
    std::fwrite(&lambda_, sizeof(double), 1, fp);
    std::fwrite(&k_, sizeof(double), 1, fp);
}

void PairBrittleContact::read_restart_settings(FILE* fp) {
    law_ = read_law(lmp, fp);
    if (comm->me == 0) {
        utils::sfread(FLERR, &lambda_, sizeof(double), 1, fp, nullptr, error);
        utils::sfread(FLERR, &k_, sizeof(double), 1, fp, nullptr, error);
    }
    MPI_Bcast(&lambda_, 1, MPI_DOUBLE, 0, world);
    MPI_Bcast(&k_, 1, MPI_DOUBLE, 0, world);
}

}  // namespace brittle::lattice::lammps
