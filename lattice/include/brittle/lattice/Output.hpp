#pragma once
/// \file Output.hpp
/// Files of the cavity experiment: traction.csv, regions.csv, snapshots (LAMMPS dump
/// text + dump local for links, VTU + PVD), and the damage picture (gnuplot).
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "brittle/lattice/Cavity.hpp"

namespace brittle::lattice {

/// `time,delta_a_over_lc,sigma_r_over_K0`
void write_traction_csv(const std::filesystem::path& file, const std::vector<TractionPoint>& t);
/// `time,delta_a_over_lc,sigma_r_over_K0_mean,sigma_r_over_K0_std,realizations`
void write_traction_mean_csv(const std::filesystem::path& file, const TractionStats& s, int realizations);
/// Long format: `time,delta_a_over_lc,region,...` (kRegionTable: one row per region and output time).
void write_regions_csv(const std::filesystem::path& file, const std::vector<RegionSample>& r);
/// `time,rim_radius_over_lc,comminuted_front_over_lc,damage_front_over_lc`
void write_fronts_csv(const std::filesystem::path& file, const std::vector<FrontSample>& f);

/// Writes one snapshot per call into `dir`: dump/particles.<step>.lammpstrj (LAMMPS
/// dump text: id type x y z vx vy damage), dump/links.<step>.local (dump local:
/// index i j state length), vtu/frame.<step>.vtu; finish() writes lattice.pvd.
class SnapshotWriter {
public:
    explicit SnapshotWriter(std::filesystem::path dir);
    void write(const Frame& f);
    void finish();
    /// The frames written so far (time, file) for a checkpoint; resume_frames puts them back
    /// after a resume, so that finish() lists the earlier session's frames too.
    const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }
    void resume_frames(std::vector<std::pair<double, std::string>> f) { frames_ = std::move(f); }
    /// The frames listed in dir/lattice.pvd (an earlier session's), as resume_frames takes them;
    /// none when there is no such file.
    static std::vector<std::pair<double, std::string>> frames_on_disk(const std::filesystem::path& dir);

private:
    std::filesystem::path dir_;
    std::vector<std::pair<double, std::string>> frames_;
};

/// The output folder of a run whose experiment publishes its tables and snapshots through
/// RunControl (on_table, on_snapshot) instead of writing files: realization 0's tables become
/// DIR/NAME.csv, its snapshots DIR/snapshots/ (a resumed run lists the earlier session's frames
/// too).  The physics stays free of paths; the runner owns the folder.
class OutputFolder {
public:
    /// `snapshots`: keep DIR/snapshots/; `resuming`: continue an earlier session's frames.
    OutputFolder(std::filesystem::path dir, bool snapshots, bool resuming);
    /// `control` with on_table and on_snapshot writing here (its other fields as given).
    RunControl attach(RunControl control);
    /// Writes snapshots/lattice.pvd (also after a stop: the frames so far).
    void finish();

private:
    std::filesystem::path dir_;
    std::unique_ptr<SnapshotWriter> snaps_;
};

/// Damage pattern at the end of a run (Fig. 3.31): damage.dat (broken links as
/// segments, intact particles as points) and damage.gp; runs gnuplot (if found) to
/// write damage.png.  Returns true when the PNG was made.
bool write_damage_picture(const std::filesystem::path& dir, const Engine& e, double rim_radius, const std::string& title);

}  // namespace brittle::lattice
