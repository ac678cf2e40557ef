#pragma once
// Readers of the files brittle-lattice export-lammps writes (tests only): the data
// file's header counts and sections, table sections, the deck's traction output.
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace brittle::lattice::testing {

struct DataFile {
    std::int64_t atoms = 0, bonds = 0, atom_types = 0, bond_types = 0;
    struct Atom {
        std::int64_t id, mol, type;
        double x, y, z;
    };
    struct Bond {
        std::int64_t id, type, a, b;
    };
    std::vector<Atom> atom;
    std::map<std::int64_t, std::array<double, 3>> velocity;
    std::vector<Bond> bond;
};

inline DataFile read_data_file(const std::filesystem::path& p) {
    DataFile d;
    std::ifstream in(p);
    std::string line, section;
    std::getline(in, line);  // title
    while (std::getline(in, line)) {
        if (const auto h = line.find('#'); h != std::string::npos) line = line.substr(0, h);
        std::istringstream s(line);
        std::vector<std::string> w;
        for (std::string t; s >> t;) w.push_back(t);
        if (w.empty()) continue;
        if (w.size() == 1 || (w.size() == 2 && w[0] == "Bond")) {
            section = line.substr(0, line.find_last_not_of(" \t") + 1);
            continue;
        }
        if (section.empty()) {
            if (w.size() == 2 && w[1] == "atoms") d.atoms = std::stoll(w[0]);
            else if (w.size() == 2 && w[1] == "bonds") d.bonds = std::stoll(w[0]);
            else if (w.size() == 3 && w[1] == "atom" && w[2] == "types") d.atom_types = std::stoll(w[0]);
            else if (w.size() == 3 && w[1] == "bond" && w[2] == "types") d.bond_types = std::stoll(w[0]);
            continue;
        }
        if (section.rfind("Atoms", 0) == 0)
            d.atom.push_back({std::stoll(w.at(0)), std::stoll(w.at(1)), std::stoll(w.at(2)), std::stod(w.at(3)),
                              std::stod(w.at(4)), std::stod(w.at(5))});
        else if (section == "Velocities")
            d.velocity[std::stoll(w.at(0))] = {std::stod(w.at(1)), std::stod(w.at(2)), std::stod(w.at(3))};
        else if (section == "Bonds")
            d.bond.push_back({std::stoll(w.at(0)), std::stoll(w.at(1)), std::stoll(w.at(2)), std::stoll(w.at(3))});
    }
    return d;
}

struct TableSection {
    std::string key;
    std::vector<double> r, e, f;
};

/// All sections of a LAMMPS table file (KEY / N n / blank / rows).
inline std::vector<TableSection> read_tables(const std::filesystem::path& p) {
    std::vector<TableSection> out;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::vector<std::string> w;
        for (std::string t; s >> t;) w.push_back(t);
        if (w.empty() || w[0][0] == '#') continue;
        if (w.size() == 1) {
            out.push_back({w[0], {}, {}, {}});
            continue;
        }
        if (w[0] == "N") continue;
        if (w.size() == 4 && !out.empty()) {
            out.back().r.push_back(std::stod(w[1]));
            out.back().e.push_back(std::stod(w[2]));
            out.back().f.push_back(std::stod(w[3]));
        }
    }
    return out;
}

/// Rows of `fix ave/time ... file traction.lammps.txt`: step, traction/K0, R, rim particles.
inline std::vector<std::array<double, 4>> read_traction(const std::filesystem::path& p) {
    std::vector<std::array<double, 4>> out;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::array<double, 4> row{};
        if (s >> row[0] >> row[1] >> row[2] >> row[3]) out.push_back(row);
    }
    return out;
}

/// Rows of the tension deck's `fix ave/time ... file curve.lammps.txt`: step, eps_y, eps_x,
/// sigma_y/E0, sigma_x/E0, sigma_y^grip/E0, bonds.
inline std::vector<std::array<double, 7>> read_tension_curve(const std::filesystem::path& p) {
    std::vector<std::array<double, 7>> out;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::array<double, 7> row{};
        if (s >> row[0] >> row[1] >> row[2] >> row[3] >> row[4] >> row[5] >> row[6]) out.push_back(row);
    }
    return out;
}

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace brittle::lattice::testing
