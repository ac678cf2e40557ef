// `brittle-lattice run` for the cavity experiment: outputs, ensembles, checkpoints and
// --resume (issue 10; docs/scenes/lattice_checkpoint.md).
#include "checkpoint/CavityRun.hpp"

#include <algorithm>
#include <csignal>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/common/Signals.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Output.hpp"
#include "brittle/lattice/RunProgress.hpp"
#include "brittle/lattice/Tension.hpp"

namespace fs = std::filesystem;

namespace brittle::lattice {
namespace {

/// The folder of the checkpoints inside a run folder, and the run's own record there.
fs::path checkpoint_root(const fs::path& out) { return out / "checkpoint"; }
fs::path run_record(const fs::path& out) { return checkpoint_root(out) / "run.json"; }
fs::path realization_dir(const fs::path& out, std::uint64_t r) { return checkpoint_root(out) / fmt::format("realization_{:03d}", r); }

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Writes an output through `write(tmp)`; on a resumed run the file's earlier content must
/// be the start of the new one (the outputs are appended to, never rewritten): otherwise
/// the old file is kept, the new one left beside it as FILE.resumed, and an Error thrown.
template <class W>
void publish(const fs::path& target, bool resumed, W&& write) {
    if (!resumed || !fs::exists(target)) {
        write(target);
        return;
    }
    const fs::path fresh = target.string() + ".resumed";
    write(fresh);
    const std::string before = slurp(target), after = slurp(fresh);
    if (after.compare(0, before.size(), before) != 0)
        throw Error(fmt::format("lattice: --resume: {} does not continue the earlier {} (its first {} bytes differ); the earlier "
                                "file is kept, the resumed output is {}",
                                fresh.string(), target.string(), before.size(), fresh.string()));
    fs::rename(fresh, target);
}

/// The DataSet lines of an existing lattice.pvd (frames written before a resume).
std::vector<std::string> pvd_frames(const fs::path& pvd) {
    std::vector<std::string> lines;
    std::ifstream in(pvd);
    for (std::string l; std::getline(in, l);)
        if (l.rfind("<DataSet ", 0) == 0) lines.push_back(l);
    return lines;
}

/// Puts the frames of the earlier sessions in front of lattice.pvd's list.
void merge_pvd(const fs::path& pvd, const std::vector<std::string>& earlier) {
    if (earlier.empty() || !fs::exists(pvd)) return;
    std::ifstream in(pvd);
    std::string out;
    bool inserted = false;
    for (std::string l; std::getline(in, l);) {
        if (!inserted && (l.rfind("<DataSet ", 0) == 0 || l.rfind("</Collection>", 0) == 0)) {
            for (const auto& e : earlier) out += e + '\n';
            inserted = true;
        }
        if (l.rfind("<DataSet ", 0) == 0 && std::find(earlier.begin(), earlier.end(), l) != earlier.end()) continue;
        out += l + '\n';
    }
    write_file_atomic(pvd, out);
}

/// On --resume: the interrupted run's realizations and --quick from DIR/checkpoint/run.json
/// (refusing other values given on the command line and another experiment).
void take_run_record(CavityRunOptions& o, const std::string& experiment) {
    const auto rec = nlohmann::json::parse(slurp(run_record(o.out)));
    const std::string ex = rec.value("experiment", std::string("cavity"));
    if (ex != experiment)
        throw Error("lattice: --resume: DIR/checkpoint/run.json is of experiment '" + ex + "', the scene's is '" + experiment + "'");
    const int n = rec.at("realizations").get<int>();
    const bool q = rec.at("quick").get<bool>();
    if ((o.realizations_given && o.realizations != n) || (o.quick_given && o.quick != q))
        throw Error(fmt::format("lattice: --resume: the run has --realizations {}{}; drop --realizations/--quick", n, q ? " --quick" : ""));
    o.realizations = n;
    o.quick = q;
}

/// A fresh run: no earlier checkpoints in the folder, and the run's record.
void start_run_record(const fs::path& out, const std::string& experiment, int realizations, bool quick,
                      const std::string& hash) {
    fs::create_directories(out);
    fs::remove_all(checkpoint_root(out));  // an earlier run's checkpoints in the same folder
    fs::create_directories(checkpoint_root(out));
    nlohmann::json rec{{"experiment", experiment}, {"realizations", realizations}, {"quick", quick},
                       {"format_version", kCheckpointFormatVersion}};
    if (!hash.empty()) {
        rec["scene_hash"] = hash;
        rec["scene_hash_version"] = schema::kHashVersion;
    }
    write_file_atomic(run_record(out), rec.dump(1));
}

/// Whether the newest readable checkpoint in `dir` is marked finished.
bool finished_checkpoint(const fs::path& dir) {
    std::uint64_t best = 0;
    bool found = false, finished = false;
    for (std::uint64_t slot = 0; slot < 2; ++slot) {
        const fs::path f = checkpoint_file(dir, slot);
        if (!fs::exists(f)) continue;
        try {
            const CheckpointData d = decode_checkpoint(slurp(f), f.string());
            const std::uint64_t g = d.meta.value("generation", std::uint64_t{0});
            if (!found || g > best) {
                best = g;
                finished = d.meta.value("finished", false);
                found = true;
            }
        } catch (const CheckpointError&) {
        }
    }
    return found && finished;
}

std::optional<std::chrono::steady_clock::time_point> deadline_of(double max_walltime_s) {
    if (!(max_walltime_s > 0.0)) return std::nullopt;
    return std::chrono::steady_clock::now() +
           std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(max_walltime_s));
}

}  // namespace

int run_scene_checkpointed(Scene& scene, const CavityRunOptions& o_in, const std::string& experiment,
                           int (*body)(Scene&, const SceneRunOptions&)) {
    CavityRunOptions o = o_in;
    const bool resuming = !o.checkpoint.resume.empty();
    if (resuming) take_run_record(o, experiment);
    else start_run_record(o.out, experiment, o.realizations, o.quick, "");
    StopRequest stop;
    const auto deadline = deadline_of(o.checkpoint.max_walltime_s);
    SceneRunOptions so{o.out, o.realizations, o.threads, o.quick, [&stop, &deadline] {
                           // --max-walltime acts as a stop request at the next sample point
                           return stop.requested() || (deadline && std::chrono::steady_clock::now() >= *deadline);
                       }};
    std::optional<RunProgress> progress;  // one line for the whole run, in realizations
    if (o.progress) {
        // tension runs --realizations N; the others their own count (biaxial: biaxial.realizations,
        // each reported at the start; the book tests: one), which raises the total from 1
        progress.emplace("brittle-lattice " + experiment, experiment == "tension" ? o.realizations : 1);
        so.progress = progress->hook();
    }
    so.checkpoint_for = [&](std::uint64_t r) {
        CheckpointPolicy p;
        p.dir = experiment == "biaxial" ? checkpoint_root(o.out) / "points" : realization_dir(o.out, r);
        p.every_steps = o.checkpoint.every_steps;
        p.every_seconds = o.checkpoint.every_seconds;
        p.resume = resuming;
        return p;
    };
    int rc = body(scene, so);
    if (progress) progress->finish();
    if (rc == static_cast<int>(ExitCode::interrupted)) {
        // a stop request (or the deadline) that came only after the last piece of work: the run is complete
        bool all = true;
        if (experiment == "biaxial") all = finished_checkpoint(checkpoint_root(o.out) / "points");
        else
            for (int r = 0; r < o.realizations && all; ++r) all = finished_checkpoint(realization_dir(o.out, static_cast<std::uint64_t>(r)));
        if (all) rc = 0;
    }
    if (rc == static_cast<int>(ExitCode::interrupted)) {
        fmt::print(stderr, "brittle-lattice: stopped ({}); checkpoints in {}; continue with: brittle-lattice run --resume {}\n",
                   stop.requested() ? "signal" : "--max-walltime", checkpoint_root(o.out).string(), o.out.string());
    } else if (rc == 0 && !o.checkpoint.keep) {
        fs::remove_all(checkpoint_root(o.out));
    }
    return rc;
}

fs::path resume_scene_path(const fs::path& dir, const std::string& scene_arg, const std::vector<std::string>& sets) {
    if (!scene_arg.empty() || !sets.empty())
        throw Error("lattice: --resume DIR continues the run with its own scene (DIR/scene.resolved.toml); drop SCENE and --set");
    const fs::path p = dir / "scene.resolved.toml";
    if (!fs::exists(p)) throw Error("lattice: --resume " + dir.string() + ": no scene.resolved.toml there (not a run folder)");
    if (!fs::exists(run_record(dir)))
        throw Error("lattice: --resume " + dir.string() + ": no checkpoint/run.json there (the run finished and its checkpoints "
                    "were removed, or it was not started by a brittle-lattice with checkpoints)");
    return p;
}

int run_cavity_scene(Scene& scene, const CavityRunOptions& o_in) {
    CavityRunOptions o = o_in;
    const bool resuming = !o.checkpoint.resume.empty();
    CavityConfig cfg = read_cavity_config(scene);
    scene.finish();
    const fs::path out(o.out);
    if (resuming) take_run_record(o, "cavity");
    if (o.quick) cfg = quick_variant(cfg);
    cfg.validate(&scene);
    fs::create_directories(out);
    const int realizations = o.realizations;
    const bool single = realizations == 1;
    if (single) cfg.threads = o.threads;
    const std::uint64_t hash = cavity_config_hash(cfg.resolved());
    if (!resuming) {
        scene.write_resolved(out / "scene.resolved.toml");
        start_run_record(out, "cavity", realizations, o.quick, fmt::format("{:016x}", hash));
    }
    StopRequest stop;
    const CavityConfig built = cfg.resolved();
    const auto deadline = deadline_of(o.checkpoint.max_walltime_s);
    std::unique_ptr<SnapshotWriter> snaps;
    std::vector<std::string> earlier_frames;
    if (cfg.snapshot_every > 0) {
        if (resuming) earlier_frames = pvd_frames(out / "snapshots" / "lattice.pvd");
        snaps = std::make_unique<SnapshotWriter>(out / "snapshots");
    }
    std::optional<RunProgress> progress;  // one line for the whole run, in realizations
    if (o.progress) progress.emplace("brittle-lattice cavity", realizations);
    auto hooks_for = [&](std::uint64_t r) {
        RunHooks h;
        h.stop_requested = [&stop] { return stop.requested(); };
        if (progress) h.progress = progress->hook();
        h.checkpoint.dir = realization_dir(out, r);
        h.checkpoint.every_steps = o.checkpoint.every_steps;
        h.checkpoint.every_seconds = o.checkpoint.every_seconds;
        h.checkpoint.deadline = deadline;
        h.checkpoint.scene_hash = hash;
        h.checkpoint.scene_hash_version = schema::kHashVersion;
        h.checkpoint.resume = resuming;
        if (r == 0) {
            if (snaps) h.on_snapshot = [&](const Frame& f) { snaps->write(f); };
            h.on_finish = [&](const Frame& f) {
                write_damage_picture(out, f.engine, f.rim_radius,
                                     fmt::format("rate {} C_L, realization 0{}", cfg.rate_over_CL, o.quick ? " (quick)" : ""));
            };
            if (o.checkpoint.test_sigterm_at_step > 0) {
                const std::int64_t at = o.checkpoint.test_sigterm_at_step;
                h.after_step = [at](std::int64_t s) {
                    if (s == at) std::raise(SIGTERM);  // the real signal path: handler → flag → checkpoint
                };
            }
        }
        return h;
    };
    EnsembleResult er;
    if (single) {
        er.runs.push_back(run_cavity(cfg, 0, hooks_for(0)));
        er.traction = traction_stats(er.runs);
        er.regions_mean = er.runs[0].regions;
        er.wall_time_s = er.runs[0].wall_time_s;
    } else {
        er = run_cavity_ensemble(cfg, realizations, o.threads, hooks_for);
    }
    if (progress) progress->finish();  // before the summary on stdout (one terminal line)
    if (snaps) {
        snaps->finish();
        merge_pvd(out / "snapshots" / "lattice.pvd", earlier_frames);
    }
    // outputs: on --resume each continues the earlier file (checked byte for byte)
    std::vector<TractionPoint> mean;
    for (std::size_t k = 0; k < er.traction.time.size(); ++k)
        mean.push_back({er.traction.time[k], er.traction.delta_a_over_lc[k], er.traction.mean[k]});
    publish(out / "traction.csv", resuming, [&](const fs::path& f) { write_traction_csv(f, mean); });
    publish(out / "traction_mean.csv", resuming, [&](const fs::path& f) { write_traction_mean_csv(f, er.traction, realizations); });
    publish(out / "regions.csv", resuming, [&](const fs::path& f) { write_regions_csv(f, er.regions_mean); });
    if (!er.runs.empty()) publish(out / "fronts.csv", resuming, [&](const fs::path& f) { write_fronts_csv(f, er.runs[0].fronts); });
    double psteps = 0.0;
    bool stopped = false;
    int ckpt_written = 0, ckpt_failed = 0;
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& r : er.runs) {
        if (!single) {
            const fs::path d = out / fmt::format("realization_{:03d}", r.realization);
            fs::create_directories(d);
            publish(d / "traction.csv", resuming, [&](const fs::path& f) { write_traction_csv(f, r.traction); });
            publish(d / "regions.csv", resuming, [&](const fs::path& f) { write_regions_csv(f, r.regions); });
            publish(d / "fronts.csv", resuming, [&](const fs::path& f) { write_fronts_csv(f, r.fronts); });
        }
        stopped = stopped || r.stop_reason == "interrupted" || r.stop_reason == "max walltime reached";
        ckpt_written += r.checkpoints_written;
        ckpt_failed += r.checkpoint_failures;
        psteps += static_cast<double>(r.steps) * static_cast<double>(r.particles);
        runs.push_back({{"realization", r.realization}, {"seed", cfg.seed}, {"particles", r.particles},
                        {"links", r.links}, {"steps", r.steps}, {"end_time", r.end_time},
                        {"wall_time_s", r.wall_time_s}, {"particle_steps_per_s", r.particle_steps_per_s},
                        {"contact_rebuilds", r.contact_rebuilds}, {"stop_reason", r.stop_reason},
                        {"resumed_from_step", r.resumed_from_step}, {"checkpoints_written", r.checkpoints_written},
                        {"checkpoint_failures", r.checkpoint_failures},
                        {"energy", {{"kinetic", r.final_energies.kinetic}, {"potential", r.final_energies.potential},
                                    {"broken", r.final_energies.broken}, {"damped", r.final_energies.damped},
                                    {"work_in", r.final_energies.work_in}}}});
    }
    RunInfo info;
    info.program = "brittle-lattice";
    info.scene_name = scene.name();
    info.scene_toml = scene.resolved();
    info.seed = cfg.seed;
    info.realization = single ? 0 : -1;
    info.wall_time_s = er.wall_time_s;
    const auto k0 = cfg.constants();
    info.extra = {{"realizations", realizations}, {"threads", o.threads}, {"quick", o.quick},
                  {"lattice_nx", built.lattice.nx}, {"lattice_ny", built.lattice.ny},
                  {"particle_steps_per_s", er.wall_time_s > 0 ? psteps / er.wall_time_s : 0.0},
                  {"constants", {{"C_L", k0.C_L}, {"K0", k0.K0}, {"rho", k0.rho}, {"E0", k0.E0}, {"nu0", k0.nu0}}},
                  {"front_traction_over_K0", k0.front_traction_over_K0(cfg.rate_over_CL)},
                  {"resumed", resuming}, {"stopped_early", stopped},
                  {"runs", runs}};
    write_sidecar(out / "run.json", info);
    fmt::print("brittle-lattice: {} realization(s), {} particles, {} steps, {:.2f} s, {:.3g} particle-steps/s -> {}\n",
               realizations, er.runs.empty() ? 0 : er.runs[0].particles, er.runs.empty() ? 0 : er.runs[0].steps,
               er.wall_time_s, er.wall_time_s > 0 ? psteps / er.wall_time_s : 0.0, out.string());
    if (ckpt_failed > 0)
        fmt::print(stderr, "brittle-lattice: {} checkpoint write(s) failed (the previous checkpoints were kept)\n", ckpt_failed);
    if (stopped) {  // a signal after every realization finished does not count
        fmt::print(stderr, "brittle-lattice: stopped ({}); {} checkpoint(s) in {}; continue with: brittle-lattice run --resume {}\n",
                   stop.requested() ? "signal" : "--max-walltime", ckpt_written, checkpoint_root(out).string(), out.string());
        return static_cast<int>(ExitCode::interrupted);
    }
    if (!o.checkpoint.keep) fs::remove_all(checkpoint_root(out));  // the run is complete: nothing to resume
    return 0;
}

}  // namespace brittle::lattice
