// Output files of the lattice module.
#include "brittle/lattice/Output.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "brittle/common/Writers.hpp"

namespace brittle::lattice {

void write_traction_csv(const std::filesystem::path& file, const std::vector<TractionPoint>& t) {
    run::write_rows_csv<TractionPoint>(file, kTractionColumns, t);
}

std::vector<TractionMeanPoint> traction_mean_rows(const TractionStats& s, int realizations) {
    std::vector<TractionMeanPoint> rows;
    for (std::size_t k = 0; k < s.time.size(); ++k)
        rows.push_back({s.time[k], s.delta_a_over_lc[k], s.mean[k], s.std[k], static_cast<std::int64_t>(realizations)});
    return rows;
}

void write_traction_mean_csv(const std::filesystem::path& file, const TractionStats& s, int realizations) {
    run::write_rows_csv<TractionMeanPoint>(file, kTractionMeanColumns, traction_mean_rows(s, realizations));
}

void write_fronts_csv(const std::filesystem::path& file, const std::vector<FrontSample>& f) {
    run::write_rows_csv<FrontSample>(file, kFrontColumns, f);
}

void write_regions_csv(const std::filesystem::path& file, const std::vector<RegionSample>& r) {
    run::write_rows_csv(file, kRegionTable, r);
}

SnapshotWriter::SnapshotWriter(std::filesystem::path dir) : dir_(std::move(dir)) {
    std::filesystem::create_directories(dir_ / "dump");
    std::filesystem::create_directories(dir_ / "vtu");
}

void SnapshotWriter::write(const Frame& f) {
    const Engine& e = f.engine;
    const auto damage = e.particle_damage();
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    std::size_t live = 0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (e.removed(i)) continue;
        ++live;
        xmin = std::min(xmin, e.x()[i]);
        xmax = std::max(xmax, e.x()[i]);
        ymin = std::min(ymin, e.y()[i]);
        ymax = std::max(ymax, e.y()[i]);
    }
    const std::string tag = fmt::format("{:09d}", f.step);
    {   // LAMMPS dump text (OVITO reads it; type 1 free, 2 driven by the rim)
        std::ostringstream o;
        o << "ITEM: TIMESTEP\n" << f.step << "\nITEM: NUMBER OF ATOMS\n" << live << "\nITEM: BOX BOUNDS ff ff pp\n"
          << format_number(xmin) << ' ' << format_number(xmax) << '\n' << format_number(ymin) << ' ' << format_number(ymax)
          << "\n-0.5 0.5\nITEM: ATOMS id type x y z vx vy damage\n";
        for (std::size_t i = 0; i < e.size(); ++i) {
            if (e.removed(i)) continue;
            o << i + 1 << ' ' << (e.inv_mass()[i] == 0.0 ? 2 : 1) << ' ' << format_number(e.x()[i]) << ' '
              << format_number(e.y()[i]) << " 0 " << format_number(e.vx()[i]) << ' ' << format_number(e.vy()[i]) << ' '
              << format_number(damage[i]) << '\n';
        }
        write_file_atomic(dir_ / "dump" / ("particles." + tag + ".lammpstrj"), o.str());
    }
    std::vector<std::size_t> ls;
    for (std::size_t l = 0; l < e.links(); ++l)
        if (e.link_state(l) == LinkState::intact || e.link_state(l) == LinkState::broken) ls.push_back(l);
    {   // LAMMPS dump local: one entry per link, state 0 intact / 1 broken
        std::ostringstream o;
        o << "ITEM: TIMESTEP\n" << f.step << "\nITEM: NUMBER OF ENTRIES\n" << ls.size() << "\nITEM: BOX BOUNDS ff ff pp\n"
          << format_number(xmin) << ' ' << format_number(xmax) << '\n' << format_number(ymin) << ' ' << format_number(ymax)
          << "\n-0.5 0.5\nITEM: ENTRIES index batom1 batom2 state rest_length\n";
        for (std::size_t m = 0; m < ls.size(); ++m) {
            const std::size_t l = ls[m];
            o << m + 1 << ' ' << e.link_i(l) + 1 << ' ' << e.link_j(l) + 1 << ' '
              << (e.link_state(l) == LinkState::broken ? 1 : 0) << ' ' << format_number(e.link_r0(l)) << '\n';
        }
        write_file_atomic(dir_ / "dump" / ("links." + tag + ".local"), o.str());
    }
    {   // VTU: points = particles (all, removed ones flagged), lines = links
        std::ostringstream o;
        o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << e.size() << "\" NumberOfCells=\"" << ls.size() << "\">\n"
          << "<PointData Scalars=\"damage\" Vectors=\"velocity\">\n<DataArray type=\"Float64\" Name=\"damage\" format=\"ascii\">\n";
        for (std::size_t i = 0; i < e.size(); ++i) o << format_number(damage[i]) << '\n';
        o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"driven\" format=\"ascii\">\n";
        for (std::size_t i = 0; i < e.size(); ++i) o << (e.removed(i) ? -1 : (e.inv_mass()[i] == 0.0 ? 1 : 0)) << '\n';
        o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (std::size_t i = 0; i < e.size(); ++i) o << format_number(e.vx()[i]) << ' ' << format_number(e.vy()[i]) << " 0\n";
        o << "</DataArray>\n</PointData>\n<CellData Scalars=\"broken\">\n<DataArray type=\"Int32\" Name=\"broken\" format=\"ascii\">\n";
        for (std::size_t l : ls) o << (e.link_state(l) == LinkState::broken ? 1 : 0) << '\n';
        o << "</DataArray>\n</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
        for (std::size_t i = 0; i < e.size(); ++i) o << format_number(e.x()[i]) << ' ' << format_number(e.y()[i]) << " 0\n";
        o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
        for (std::size_t l : ls) o << e.link_i(l) << ' ' << e.link_j(l) << '\n';
        o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
        for (std::size_t m = 0; m < ls.size(); ++m) o << 2 * (m + 1) << '\n';
        o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
        for (std::size_t m = 0; m < ls.size(); ++m) o << "3\n";  // VTK_LINE
        o << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
        const std::string name = "vtu/frame." + tag + ".vtu";
        write_file_atomic(dir_ / name, o.str());
        frames_.emplace_back(f.time, name);
    }
}

void SnapshotWriter::finish() {
    std::ostringstream o;
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, name] : frames_)
        o << "<DataSet timestep=\"" << format_number(t) << "\" part=\"0\" file=\"" << name << "\"/>\n";
    o << "</Collection>\n</VTKFile>\n";
    write_file_atomic(dir_ / "lattice.pvd", o.str());
}

std::vector<std::pair<double, std::string>> SnapshotWriter::frames_on_disk(const std::filesystem::path& dir) {
    std::vector<std::pair<double, std::string>> f;
    std::ifstream in(dir / "lattice.pvd");
    const std::string ts = "timestep=\"", file = "file=\"";
    for (std::string l; std::getline(in, l);) {
        const auto a = l.find(ts), b = l.find(file);
        if (l.rfind("<DataSet ", 0) != 0 || a == std::string::npos || b == std::string::npos) continue;
        const auto a1 = l.find('"', a + ts.size()), b1 = l.find('"', b + file.size());
        // format_number writes the shortest text that reads back to the same double
        f.emplace_back(std::stod(l.substr(a + ts.size(), a1 - a - ts.size())), l.substr(b + file.size(), b1 - b - file.size()));
    }
    return f;
}

OutputFolder::OutputFolder(std::filesystem::path dir, bool snapshots, bool resuming) : dir_(std::move(dir)) {
    std::filesystem::create_directories(dir_);
    if (!snapshots) return;
    snaps_ = std::make_unique<SnapshotWriter>(dir_ / "snapshots");
    if (resuming) snaps_->resume_frames(SnapshotWriter::frames_on_disk(dir_ / "snapshots"));
}

RunControl OutputFolder::attach(RunControl c) {
    c.on_table = [this](std::uint64_t r, const std::string& name, const CsvRows& rows) {
        if (r == 0) rows.write(dir_ / (name + ".csv"));
    };
    if (snaps_)
        c.on_snapshot = [this](std::uint64_t r, const Frame& f) {
            if (r == 0) snaps_->write(f);
        };
    return c;
}

void OutputFolder::finish() {
    if (snaps_) snaps_->finish();
}

bool write_damage_picture(const std::filesystem::path& dir, const Engine& e, double rim_radius, const std::string& title) {
    std::ostringstream d;
    d << "# broken links as segments: x y dx dy\n";
    for (std::size_t l = 0; l < e.links(); ++l) {
        if (e.link_state(l) != LinkState::broken) continue;
        const auto a = e.link_i(l), b = e.link_j(l);
        d << format_number(e.x()[a]) << ' ' << format_number(e.y()[a]) << ' ' << format_number(e.x()[b] - e.x()[a]) << ' '
          << format_number(e.y()[b] - e.y()[a]) << '\n';
    }
    d << "\n\n# particles: x y (driven by the rim: 1)\n";
    for (std::size_t i = 0; i < e.size(); ++i)
        if (!e.removed(i)) d << format_number(e.x()[i]) << ' ' << format_number(e.y()[i]) << ' ' << (e.inv_mass()[i] == 0.0 ? 1 : 0) << '\n';
    write_file_atomic(dir / "damage.dat", d.str());
    std::ostringstream g;
    g << "# damage pattern (Fig. 3.31): broken links in red, particles grey, rim particles black\n"
      << "set terminal pngcairo size 900,900 noenhanced\nset output 'damage.png'\nset size ratio -1\nunset key\n"
      << "set title '" << title << " (rim radius " << fmt::format("{:.2f}", rim_radius) << " l_c)'\n"
      << "plot 'damage.dat' index 1 using 1:2:($3 > 0 ? 0x000000 : 0xbbbbbb) with dots lc rgb variable, \\\n"
      << "     'damage.dat' index 0 using 1:2:3:4 with vectors nohead lw 1.5 lc rgb '#d62728'\n";
    write_file_atomic(dir / "damage.gp", g.str());
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return false;
    const std::string cmd = "cd '" + dir.string() + "' && gnuplot damage.gp 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) {
        // pngcairo may be missing in gnuplot-nox: fall back to the png terminal
        const std::string alt = "cd '" + dir.string() + "' && sed -i 's/pngcairo/png/' damage.gp && gnuplot damage.gp 2>/dev/null";
        return std::system(alt.c_str()) == 0;
    }
    return true;
}

}  // namespace brittle::lattice
