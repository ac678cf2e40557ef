// Parameter sweeps: table reader, row runner (one child process per row, N at a
// time), markers, collect.  Format and files: docs/scenes/sweeps.md.
#include "brittle/common/Sweep.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "brittle/common/CsvRead.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Progress.hpp"

extern char** environ;

namespace brittle::sweep {
namespace fs = std::filesystem;

namespace {

/// Poll interval of the worker loop [ms]: short against a row (seconds or more),
/// long enough not to spin.
constexpr int kPollMs = 20;
/// Exit status of a row stopped by SIGINT/SIGTERM (ExitCode::interrupted, Error.hpp).
constexpr int kInterruptedExit = static_cast<int>(ExitCode::interrupted);
/// Exit status reported when the row's program could not be started (shell convention).
constexpr int kSpawnFailedExit = 127;
/// Seconds between progress lines when stderr is not a terminal.
constexpr double kProgressIntervalS = 10.0;

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

CsvTable read_raw(const fs::path& file) {
    // common's reader: header, '#' comments, quotes, trimmed cells, unique non-empty
    // column names, as many cells per row as columns — each defect one ConfigError.
    if (!fs::exists(file)) throw ConfigError(file.string(), 0, "", "", "a readable sweep table (CSV)");
    return read_csv(file);
}

std::string last_line(const fs::path& p) {
    std::ifstream in(p);
    std::string line, last;
    while (std::getline(in, line))
        if (!trim(line).empty()) last = trim(line);
    return last;
}

struct Running {
    pid_t pid;
    std::size_t slot;  ///< index into the list of rows to run
    std::chrono::steady_clock::time_point start;
    nlohmann::json args;
};

pid_t spawn_row(const fs::path& exe, const std::vector<std::string>& args, const fs::path& dir) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> all{exe.string()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, all[0].c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) errno = rc;
    return rc == 0 ? pid : -1;
}

void write_marker(const Options& o, const fs::path& dir, const char* name, const Row& r, const nlohmann::json& args,
                  int exit_code, double wall, const std::string& message) {
    nlohmann::json sets = nlohmann::json::object();
    for (const auto& [k, v] : r.sets) sets[k] = v;
    const nlohmann::json j{{"format", o.program + " sweep row"}, {"version", kFormatVersion},
                           {"row", r.index}, {"line", r.line}, {"scene", r.scene}, {"seed", r.seed},
                           {"realizations", r.realizations}, {"description", r.description}, {"sets", sets},
                           {"args", args}, {"exit_code", exit_code}, {"wall_time_s", wall}, {"message", message}};
    write_file_atomic(dir / name, j.dump(2) + "\n");
}

}  // namespace

nlohmann::json read_json_or_null(const fs::path& p) {
    std::ifstream in(p);
    if (!in) return nullptr;
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
        return nullptr;  // a marker that cannot be read counts as absent
    }
}

bool is_reserved_column(const std::string& c) {
    return c == kScene || c == kSeed || c == kRealizations || c == kDescription;
}

Table read_table(const fs::path& file, const fs::path& base_scene) {
    const CsvTable raw = read_raw(file);
    Table t;
    t.file = file;
    t.columns = raw.header;
    for (const auto& c : raw.header)
        if (!is_reserved_column(c)) t.scene_keys.push_back(c);
    const fs::path table_dir = fs::absolute(file).parent_path();
    for (std::size_t k = 0; k < raw.rows.size(); ++k) {
        Row r;
        r.index = static_cast<int>(k);
        r.line = raw.lines[k];
        for (std::size_t c = 0; c < raw.header.size(); ++c) {
            const std::string& name = raw.header[c];
            const std::string& v = raw.rows[k][c];
            if (name == kScene) {
                if (!v.empty())
                    r.scene = fs::absolute(fs::path(v).is_absolute() ? fs::path(v) : table_dir / v).lexically_normal().string();
            } else if (name == kSeed) {
                r.seed = v;
            } else if (name == kRealizations) {
                r.realizations = v;
            } else if (name == kDescription) {
                r.description = v;
            } else if (!v.empty()) {  // an empty cell keeps the scene's value
                r.sets.emplace_back(name, v);
            }
        }
        if (r.scene.empty()) {
            if (base_scene.empty())
                throw ConfigError(file.string(), r.line, kScene, "",
                                  "a scene file in the `scene` column or a base scene (--scene BASE.toml)");
            r.scene = fs::absolute(base_scene).lexically_normal().string();
        }
        t.rows.push_back(std::move(r));
    }
    return t;
}

void require_empty_column(const Table& t, const std::string& column, const std::string& why) {
    for (const Row& r : t.rows) {
        const std::string& v = column == kSeed ? r.seed : column == kRealizations ? r.realizations : std::string{};
        if (!v.empty()) throw ConfigError(t.file.string(), r.line, column, v, "an empty cell (" + why + ")");
    }
}

Table read_deterministic_table(const fs::path& file, const fs::path& base_scene, const std::string& model) {
    Table t = read_table(file, base_scene);
    const std::string why = model + " is deterministic: no seed, no realizations";
    require_empty_column(t, kSeed, why);
    require_empty_column(t, kRealizations, why);
    return t;
}

std::vector<std::string> scene_arguments(const Row& r, const fs::path& row_dir) {
    std::vector<std::string> a{r.scene, "--out", row_dir.string()};
    for (const auto& [k, v] : r.sets) {
        a.push_back("--set");
        a.push_back(k + "=" + v);
    }
    return a;
}

fs::path row_dir(const fs::path& out, int index) { return out / fmt::format("row_{:04d}", index); }

Report run(const Table& table, const Options& o) {
    if (o.row && (*o.row < 0 || *o.row >= static_cast<int>(table.rows.size())))
        throw ConfigError(table.file.string(), 0, "--row", std::to_string(*o.row),
                          fmt::format("a row of the table, 0 to {}", static_cast<int>(table.rows.size()) - 1));
    if (!o.arguments) throw Error("sweep::run: no command line for the rows (Options::arguments)");
    fs::create_directories(o.out);
    {   // the table itself, for collect (same text for every array task)
        std::ifstream in(table.file);
        std::stringstream ss;
        ss << in.rdbuf();
        write_file_atomic(o.out / kTableCopy, ss.str());
    }
    Report rep;
    std::vector<const Row*> todo;
    for (const auto& r : table.rows)
        if (!o.row || r.index == *o.row) todo.push_back(&r);
    rep.rows.resize(todo.size());
    std::optional<Progress> progress;
    if (o.progress) progress.emplace("sweep", static_cast<double>(todo.size()), "rows", stderr, kProgressIntervalS);
    std::size_t finished = 0;
    auto note_finished = [&] {
        ++finished;
        if (progress) progress->update(static_cast<double>(finished));
    };
    auto fail_now = [&](const Row& row, RowResult& res, const fs::path& dir, const nlohmann::json& args) {
        res.status = "failed";
        fs::remove(dir / kDoneMarker);
        write_marker(o, dir, kFailedMarker, row, args, res.exit_code, res.wall_time_s, res.message);
        fmt::print(stderr, "{} sweep: row {} failed (exit {}): {}\n", o.program, row.index, res.exit_code, res.message);
        ++rep.failed;
        note_finished();
    };
    std::vector<Running> running;
    std::size_t next = 0;
    bool stopping = false;
    auto stop_now = [&] { return o.stop_requested && o.stop_requested(); };
    const fs::path out_abs = fs::absolute(o.out);
    while (next < todo.size() || !running.empty()) {
        if (!stopping && stop_now()) {
            stopping = true;
            for (const auto& r : running) kill(r.pid, SIGTERM);  // they write what they have and stop
        }
        // launch
        while (!stopping && next < todo.size() && static_cast<int>(running.size()) < std::max(1, o.workers)) {
            const std::size_t slot = next++;
            const Row& row = *todo[slot];
            RowResult& res = rep.rows[slot];
            res.index = row.index;
            const fs::path dir = row_dir(o.out, row.index);
            fs::create_directories(dir);
            std::vector<std::string> args;
            try {
                args = o.arguments(row, row_dir(out_abs, row.index));
            } catch (const ConfigError& e) {  // the row's scene cannot be read
                res.exit_code = static_cast<int>(ExitCode::config);
                res.message = e.what();
                fail_now(row, res, dir, nlohmann::json(args));
                continue;
            } catch (const NumericalError& e) {
                res.exit_code = static_cast<int>(ExitCode::numerical);
                res.message = e.what();
                fail_now(row, res, dir, nlohmann::json(args));
                continue;
            } catch (const ValidityError& e) {
                res.exit_code = static_cast<int>(ExitCode::validity);
                res.message = e.what();
                fail_now(row, res, dir, nlohmann::json(args));
                continue;
            } catch (const std::exception& e) {
                res.exit_code = static_cast<int>(ExitCode::failure);
                res.message = e.what();
                fail_now(row, res, dir, nlohmann::json(args));
                continue;
            }
            const nlohmann::json jargs(args);
            const nlohmann::json done = read_json_or_null(dir / kDoneMarker);
            if (done.is_object() && done.value("args", nlohmann::json()) == jargs) {
                res.status = "skipped";
                res.wall_time_s = done.value("wall_time_s", 0.0);
                ++rep.skipped;
                note_finished();
                continue;
            }
            // a row stopped by an earlier sweep (no marker) may continue where it stopped
            std::optional<std::vector<std::string>> launch;
            if (o.resume && !fs::exists(dir / kDoneMarker) && !fs::exists(dir / kFailedMarker))
                launch = o.resume(row, row_dir(out_abs, row.index));
            fs::remove(dir / kDoneMarker);
            fs::remove(dir / kFailedMarker);
            const pid_t pid = spawn_row(o.executable, launch ? *launch : args, dir);
            if (pid < 0) {
                res.exit_code = kSpawnFailedExit;
                res.message = fmt::format("cannot start {}: {}", o.executable.string(), std::strerror(errno));
                fail_now(row, res, dir, jargs);
                continue;
            }
            running.push_back({pid, slot, std::chrono::steady_clock::now(), jargs});
        }
        if (running.empty()) {
            if (stopping) break;
            continue;
        }
        // reap
        bool any = false;
        for (auto it = running.begin(); it != running.end();) {
            int status = 0;
            const pid_t w = waitpid(it->pid, &status, WNOHANG);
            if (w == 0 || (w < 0 && errno == EINTR)) {
                ++it;
                continue;
            }
            any = true;
            const Row& row = *todo[it->slot];
            RowResult& res = rep.rows[it->slot];
            const fs::path dir = row_dir(o.out, row.index);
            res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
            res.exit_code = w < 0 ? kSpawnFailedExit
                            : WIFEXITED(status) ? WEXITSTATUS(status)
                                                 : kInterruptedExit;
            if (res.exit_code == 0) {
                res.status = "done";
                // written last: a row is finished only once the run has exited 0
                write_marker(o, dir, kDoneMarker, row, it->args, 0, res.wall_time_s, "");
                ++rep.ran;
                note_finished();
            } else if (stopping && res.exit_code == kInterruptedExit) {
                res.status = "not_run";  // no marker: the next sweep runs it again
                ++rep.not_run;
                note_finished();
            } else {
                res.message = last_line(dir / "stderr.txt");
                if (res.message.empty()) res.message = fmt::format("exit status {}", res.exit_code);
                fail_now(row, res, dir, it->args);
            }
            it = running.erase(it);
        }
        if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs));
    }
    for (std::size_t k = next; k < todo.size(); ++k) {
        rep.rows[k].index = todo[k]->index;
        rep.rows[k].status = "not_run";
        ++rep.not_run;
    }
    if (progress) progress->finish();
    return rep;
}

int report_and_status(const std::string& program, const Report& rep, const fs::path& out, bool interrupted) {
    fmt::print("{} sweep: {} ran, {} skipped (finished before), {} failed, {} not run -> {}\n", program, rep.ran,
               rep.skipped, rep.failed, rep.not_run, out.string());
    for (const auto& r : rep.rows)
        if (r.status == "failed") fmt::print("  row {}: failed (exit {}): {}\n", r.index, r.exit_code, r.message);
    if (interrupted) return static_cast<int>(ExitCode::interrupted);
    return rep.failed > 0 ? static_cast<int>(ExitCode::failure) : 0;
}

std::vector<std::string> summary_columns(const std::vector<std::string>& scene_keys,
                                         const std::vector<std::string>& collector_columns) {
    std::vector<std::string> c{"row", "status", "exit_code", kDescription, kSeed, kRealizations};
    c.insert(c.end(), scene_keys.begin(), scene_keys.end());
    c.insert(c.end(), collector_columns.begin(), collector_columns.end());
    c.emplace_back("wall_time_s");
    c.emplace_back("message");
    return c;
}

fs::path collect(const fs::path& dir, const Collector& col) {
    const fs::path table = dir / kTableCopy;
    if (!fs::exists(table)) throw ConfigError(dir.string(), 0, "DIR", dir.string(), "a sweep folder (with sweep.csv)");
    const CsvTable raw = read_raw(table);
    std::vector<std::string> keys;
    std::map<std::string, std::size_t> index;
    for (std::size_t c = 0; c < raw.header.size(); ++c) {
        index[raw.header[c]] = c;
        if (!is_reserved_column(raw.header[c])) keys.push_back(raw.header[c]);
    }
    auto cell = [&](std::size_t k, const std::string& name) -> std::string {
        const auto it = index.find(name);
        return it == index.end() ? std::string{} : raw.rows[k][it->second];
    };
    CsvWriter w(dir / kSummary, summary_columns(keys, col.columns));
    const std::vector<CsvCell> blank(col.columns.size(), CsvCell{std::string{}});
    for (std::size_t k = 0; k < raw.rows.size(); ++k) {
        const fs::path rd = row_dir(dir, static_cast<int>(k));
        std::string status = "pending", message;
        std::int64_t exit_code = -1;
        double wall = 0.0;
        nlohmann::json m = read_json_or_null(rd / kDoneMarker);
        if (m.is_object()) {
            status = "done";
        } else {
            m = read_json_or_null(rd / kFailedMarker);
            if (m.is_object()) status = "failed";
        }
        if (m.is_object()) {
            exit_code = m.value("exit_code", std::int64_t{-1});
            wall = m.value("wall_time_s", 0.0);
            message = m.value("message", std::string{});
        }
        std::vector<std::vector<CsvCell>> lines;
        if (status != "pending" && col.summarize) lines = col.summarize(rd, status, m);
        if (lines.empty()) lines.push_back(blank);
        for (const auto& extra : lines) {
            if (extra.size() != col.columns.size())
                throw Error(fmt::format("sweep collect: row {}: {} summary cells for {} columns", k, extra.size(),
                                        col.columns.size()));
            std::vector<CsvCell> row{static_cast<std::int64_t>(k), status, exit_code, cell(k, kDescription),
                                     cell(k, kSeed), cell(k, kRealizations)};
            for (const auto& key : keys) row.emplace_back(cell(k, key));
            row.insert(row.end(), extra.begin(), extra.end());
            row.emplace_back(wall);
            row.emplace_back(message);
            w.row(row);
        }
    }
    w.commit();
    return dir / kSummary;
}

}  // namespace brittle::sweep
