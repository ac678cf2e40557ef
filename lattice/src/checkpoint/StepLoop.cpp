// Checkpoints of the step-loop runs (the MD Taylor and planar-impact tests among them): CSV
// rows held for a checkpoint, snapshot frames as a section, and StepLoopCheckpoints
// (docs/scenes/lattice_checkpoint.md).  The md sections are md/Checkpoint.hpp's.
#include <type_traits>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Output.hpp"

namespace brittle::lattice {
namespace {
/// Tags of the CsvCell alternatives in a "rows" section (the variant's index).
constexpr std::uint8_t kCellNumber = 0, kCellInteger = 1, kCellText = 2;
}  // namespace

// ---- CsvRows ----------------------------------------------------------------------------
void CsvRows::row(std::vector<CsvCell> cells) {
    if (cells.size() != columns_.size())
        throw Error(fmt::format("CsvRows: row of {} cells for {} columns", cells.size(), columns_.size()));
    rows_.push_back(std::move(cells));
}

void CsvRows::write(const std::filesystem::path& file) const {
    CsvWriter w(file, columns_);
    for (const auto& r : rows_) w.row(r);
    w.commit();
}

std::string CsvRows::save() const {
    ByteWriter w;
    w.u64(columns_.size());
    w.u64(rows_.size());
    for (const auto& r : rows_)
        for (const auto& c : r) {
            w.u8(static_cast<std::uint8_t>(c.index()));
            std::visit([&w](const auto& v) {
                using T = std::decay_t<decltype(v)>;
                if constexpr (std::is_same_v<T, double>) w.f64(v);
                else if constexpr (std::is_same_v<T, std::int64_t>) w.i64(v);
                else w.str(v);
            }, c);
        }
    return std::move(w.bytes());
}

void CsvRows::load(std::string_view bytes, const std::string& what) {
    ByteReader r(bytes, what);
    if (r.u64() != columns_.size()) throw CheckpointError(what + ": another number of columns");
    std::vector<std::vector<CsvCell>> rows(r.u64());
    for (auto& row : rows) {
        row.resize(columns_.size());
        for (auto& c : row) {
            const std::uint8_t tag = r.u8();
            if (tag == kCellNumber) c = r.f64();
            else if (tag == kCellInteger) c = r.i64();
            else if (tag == kCellText) c = r.str();
            else throw CheckpointError(what + ": unknown cell tag " + std::to_string(tag));
        }
    }
    r.expect_done();
    rows_ = std::move(rows);
}

// ---- snapshot frames ----------------------------------------------------------------------
std::string encode_frames(const SnapshotWriter& s) {
    ByteWriter w;
    w.u64(s.frames().size());
    for (const auto& [t, name] : s.frames()) {
        w.f64(t);
        w.str(name);
    }
    return std::move(w.bytes());
}

void restore_frames(SnapshotWriter& s, std::string_view bytes, const std::string& what) {
    ByteReader r(bytes, what + " [frames]");
    std::vector<std::pair<double, std::string>> f(r.u64());
    for (auto& [t, name] : f) {
        t = r.f64();
        name = r.str();
    }
    r.expect_done();
    s.resume_frames(std::move(f));
}

// ---- StepLoopCheckpoints ----------------------------------------------------------------
StepLoopCheckpoints::StepLoopCheckpoints(Engine& engine, const CheckpointPolicy& policy, std::function<bool()> stop_requested,
                                         std::string experiment, const std::function<std::uint64_t()>& hash,
                                         int hash_version, std::function<void(Sections&)> save)
    : e_(engine), files_(policy, hash, hash_version), save_(std::move(save)), experiment_(std::move(experiment)),
      stop_requested_(std::move(stop_requested)) {
    poller_.emplace(files_.policy(), stop_requested_, e_.step_count());
}

bool StepLoopCheckpoints::resume(const std::function<void(const CheckpointData&, const std::string&)>& load) {
    const auto d = files_.resume(experiment_);
    if (!d) return false;
    const std::string what = files_.policy().dir.string();
    e_.import_state(decode_engine_state(d->section("engine"), what));
    load(*d, what);
    finished_before_ = d->meta.value("finished", false);
    resumed_from_step_ = e_.step_count();
    poller_.emplace(files_.policy(), stop_requested_, e_.step_count());
    return true;
}

bool StepLoopCheckpoints::poll(std::string& stop_reason) {
    return poller_->poll(e_.step_count(), stop_reason, [&] { write(false, stop_reason); });
}

void StepLoopCheckpoints::finish(const std::string& stop_reason) {
    if (files_.enabled() && !finished_before_) write(true, stop_reason);
}

void StepLoopCheckpoints::write(bool finished, const std::string& stop_reason) {
    CheckpointData d;
    d.sections["engine"] = encode_engine_state(e_.export_state());
    save_(d.sections);
    nlohmann::json names = nlohmann::json::array();
    for (const auto& s : d.sections) names.push_back(s.first);
    d.meta = {{"experiment", experiment_}, {"realization", 0},         {"step", e_.step_count()},
              {"time", e_.time()},         {"particles", e_.size()},   {"finished", finished},
              {"stop_reason", stop_reason}, {"sections", names}};
    files_.write(std::move(d));
}

}  // namespace brittle::lattice
