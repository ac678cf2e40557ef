#pragma once
/// \file BrittleStyles.hpp
/// brittle's link law as LAMMPS styles (docs/scenes/lattice_lammps.md, "brittle-lammps"):
/// `bond_style brittle` (every link and every contact_only pair of the lattice, with its
/// own rest length and stiffness) and `pair_style brittle/contact` (contacts between
/// never-linked particles at λ̄).  Both compute the law object lattice::link_law makes,
/// so LAMMPS moves the particles with the engine's own physics.  The law comes on the style
/// command as its name and parameters (LinkLawValues.hpp: what the export writes) and goes
/// into restart files the same way, so any alternative of AnyLinkLaw runs here unchanged.
///
/// Per-link data travel with the atoms: a bond is stored on one atom (newton_bond on),
/// in slot m of its bond list, and the per-atom custom array `d2_brittle` (fix
/// property/atom, read from the data file, migrated and written to restarts with the
/// atom) holds r0 at column 2m and k at column 2m + 1.  The bond type is the link state
/// (BondBrittle::kIntact, kBroken, kContactOnly): one set of types for any lattice, and a
/// rupture (an intact bond's type set to kBroken) travels, restarts and dumps with the
/// bond like any other bond data.
#include "LammpsHeaders.hpp"

#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/LinkLawValues.hpp"
#include "brittle/lattice/LinkLaws.hpp"

namespace brittle::lattice::lammps {

/// The name of the per-atom custom array: `fix ID all property/atom d2_brittle 2S`.
inline constexpr const char* kLinkArray = "brittle";

class BondBrittle : public LAMMPS_NS::Bond {
public:
    /// Bond types: the state of the pair (LinkState of the engine).
    static constexpr int kIntact = 1;       ///< Hookean tension + compression branch; ruptures
    static constexpr int kBroken = 2;       ///< ruptured: compression branch below r0 only
    static constexpr int kContactOnly = 3;  ///< never linked, initially closer than λ̄: as broken
    static constexpr int kTypes = 3;

    explicit BondBrittle(LAMMPS_NS::LAMMPS* lmp);
    ~BondBrittle() override;
    void compute(int eflag, int vflag) override;
    /// bond_style brittle LAW P1 P2 … (the law's kParameters; born_mayer: B EPS_CR BREAKING(yes|no))
    void settings(int narg, char** arg) override;
    /// bond_coeff * (no coefficients: they are per bond, in d2_brittle)
    void coeff(int narg, char** arg) override;
    void init_style() override;
    double equilibrium_distance(int type) override;
    void write_restart(FILE* fp) override;
    void read_restart(FILE* fp) override;
    double single(int type, double rsq, int i, int j, double& fforce) override;

private:
    void allocate();
    template <class Law> void compute_law(const Law& law, bool energy);
    /// The (r0, k) of the bond between local atom i and the atom with tag `partner`,
    /// stored on i; false if i does not store it.
    bool link_data(int i, LAMMPS_NS::tagint partner, double& r0, double& k, int& slot) const;

    AnyLinkLaw law_;
    int array_ = -1;  ///< index of d2_brittle in atom->darray
    int slots_ = 0;   ///< bond slots d2_brittle has room for (columns / 2)
};

class PairBrittleContact : public LAMMPS_NS::Pair {
public:
    explicit PairBrittleContact(LAMMPS_NS::LAMMPS* lmp);
    ~PairBrittleContact() override;
    void compute(int eflag, int vflag) override;
    /// pair_style brittle/contact LAW C1 C2 … LAMBDA K (the law's contact parameters; born_mayer: B)
    void settings(int narg, char** arg) override;
    /// pair_coeff * *
    void coeff(int narg, char** arg) override;
    void init_style() override;
    double init_one(int i, int j) override;
    void write_restart(FILE* fp) override;
    void read_restart(FILE* fp) override;
    void write_restart_settings(FILE* fp) override;
    void read_restart_settings(FILE* fp) override;
    double single(int i, int j, int itype, int jtype, double rsq, double factor_coul, double factor_lj,
                  double& fforce) override;

private:
    void allocate();
    template <class Law> void compute_law(const Law& law, bool energy);
    AnyLinkLaw law_;
    double lambda_ = 0.0;  ///< contact distance λ̄ [l_c]
    double k_ = 0.0;       ///< contact stiffness k̄ [force/length]
};

/// Adds bond_style brittle and pair_style brittle/contact to lmp's style maps (what
/// LAMMPS's plugin loader does), so that the input may name them.
void register_styles(LAMMPS_NS::LAMMPS* lmp);

/// The law of a style command: arg[0] its name, then its parameters (all of them, or with
/// `contact_only` those of the contact branch, the others at their defaults); `used` is set
/// to the number of arguments taken.  Errors (unknown law, too few or bad values) through lmp.
AnyLinkLaw parse_law(LAMMPS_NS::LAMMPS* lmp, const char* style, int narg, char** arg, bool contact_only, int& used);

}  // namespace brittle::lattice::lammps
