#pragma once
/// \file Checkpoint.hpp
/// Checkpoints of lattice runs: a versioned, self-describing binary file per
/// realization that holds everything the next step depends on, so that a run stopped by
/// SIGINT/SIGTERM, by `--max-walltime` or by a crash continues bit-identically
/// (`brittle-lattice run --resume DIR`).  File format, what is saved and the guarantees:
/// docs/scenes/lattice_checkpoint.md.
///
/// Layout of a file (little-endian):
///   magic "BRTLCKPT" (8 bytes) · format version u32 · header size u32 (= 32) ·
///   payload size u64 · FNV-1a 64 checksum of the payload u64 · payload.
/// The payload is a sequence of named sections (u32 name length, name, u64 size, bytes);
/// the first is "meta", a JSON text (brittle version, git revision, experiment, scene
/// hash, realization, generation, step, time, sizes) that a person can read with `strings`.
/// Two generations are kept (slot = generation mod 2), each written atomically (temp +
/// fsync + rename): a failed or torn write leaves the newest good one intact, and a
/// corrupt newest file is refused with its reason and the older one used.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "brittle/common/Error.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice {

class SnapshotWriter;

/// Format version of the checkpoint file; bump on any change of a section's layout.
constexpr std::uint32_t kCheckpointFormatVersion = 1;
/// First bytes of every checkpoint file.
constexpr std::string_view kCheckpointMagic = "BRTLCKPT";

/// A checkpoint that cannot be used: wrong magic, another format version, truncated,
/// checksum mismatch, another scene.  what() names the file and the reason.
class CheckpointError : public Error {
public:
    using Error::Error;
};

/// FNV-1a, 64 bit (the payload checksum and the scene hash).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL);

/// Appends little-endian values to a byte string.
class ByteWriter {
public:
    void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
    void u32(std::uint32_t v);
    void u64(std::uint64_t v);
    void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
    void f64(double v);
    void str(std::string_view s);
    template <class T> void vec(const std::vector<T>& v);  ///< u64 count, then the elements
    std::string& bytes() { return bytes_; }

private:
    std::string bytes_;
};

/// Reads what ByteWriter wrote; throws CheckpointError("… truncated") past the end.
class ByteReader {
public:
    ByteReader(std::string_view bytes, std::string what) : b_(bytes), what_(std::move(what)) {}
    std::uint8_t u8();
    std::uint32_t u32();
    std::uint64_t u64();
    std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
    double f64();
    std::string str();
    template <class T> std::vector<T> vec();
    bool done() const { return p_ == b_.size(); }
    void expect_done() const;

private:
    void need(std::size_t n) const;
    std::string_view b_;
    std::size_t p_ = 0;
    std::string what_;
};

/// A checkpoint in memory: the meta JSON and named binary sections.
struct CheckpointData {
    nlohmann::json meta = nlohmann::json::object();
    std::map<std::string, std::string> sections;
    const std::string& section(const std::string& name) const;  ///< throws CheckpointError if absent
};

/// Serialises a checkpoint file's bytes (header + payload).
std::string encode_checkpoint(const CheckpointData& d);
/// Parses and checks a file's bytes: magic, format version (refused by name: the message
/// names the file's version and this build's), sizes, checksum.  `what` names the file.
CheckpointData decode_checkpoint(std::string_view bytes, const std::string& what);

/// The scene hash version of the hand-written per-experiment hashes, which no experiment
/// computes any more: a file without "scene_hash_version" has it, and is refused by name
/// (schema::kHashVersion is the declared schema's).
inline constexpr int kLegacySceneHashVersion = 1;

/// How a run writes checkpoints.  An empty `dir` means none.
struct CheckpointPolicy {
    std::filesystem::path dir;         ///< this realization's folder (two generations inside)
    std::int64_t every_steps = 0;      ///< a checkpoint every N steps (0: off)
    double every_seconds = 0.0;        ///< a checkpoint when T s of wall time passed since the last (0: off)
    /// Stop (after a checkpoint) when this moment has passed; empty: no limit (--max-walltime).
    std::optional<std::chrono::steady_clock::time_point> deadline;
    std::uint64_t scene_hash = 0;      ///< checked on resume
    /// Version of the scene hash (meta "scene_hash_version"; absent in a file: 1, the
    /// hand-written hashes): a checkpoint of another version is refused by name.
    int scene_hash_version = kLegacySceneHashVersion;
    bool resume = false;               ///< continue from the newest valid checkpoint in `dir`
    /// Writes a file (test hook: inject a failing write); default write_file_atomic.
    std::function<void(const std::filesystem::path&, std::string_view)> write;
    /// Where notes go ("checkpoint … refused: …, using the previous one"); default stderr.
    std::function<void(const std::string&)> note;
};

/// The two generation files of a folder: dir/checkpoint.0.bin and dir/checkpoint.1.bin.
std::filesystem::path checkpoint_file(const std::filesystem::path& dir, std::uint64_t generation);

/// Writes `d` as generation meta["generation"] into its slot; returns false (and
/// notes why) when the write failed — the other slot, the newest good one, is untouched.
bool write_checkpoint(const CheckpointPolicy& policy, CheckpointData d, std::uint64_t generation);

/// The newest checkpoint in `dir` that passes every check, or empty when there is none.
/// A newer file that fails is reported through policy.note (file and reason) and the
/// older generation used; a file from another format version or another scene (hash)
/// is refused with a CheckpointError naming both versions / hashes — never skipped silently.
std::optional<CheckpointData> load_checkpoint(const CheckpointPolicy& policy);

/// Engine state section ("engine") to and from bytes.
std::string encode_engine_state(const Engine::State& s);
Engine::State decode_engine_state(std::string_view bytes, const std::string& what);

/// load_checkpoint(policy), checked to be a checkpoint of `experiment` (meta "experiment")
/// and, when given, of `realization` (meta "realization"): another one is a CheckpointError
/// "DIR: checkpoint of experiment 'X'[, realization R]; expected EXPERIMENT[ realization N]".
std::optional<CheckpointData> load_checkpoint_of(const CheckpointPolicy& policy, const std::string& experiment,
                                                 std::optional<std::uint64_t> realization = std::nullopt);

/// One run's checkpoint bookkeeping: the policy with the scene hash filled in (from `hash`,
/// called only when checkpointing and the caller left policy.scene_hash at 0) and the
/// generation of the next write (after a resume: the one after the loaded checkpoint).
class RunCheckpoints {
public:
    /// `hash_version`: the version of the hash `hash` computes (schema::kHashVersion for a
    /// configuration hashed through its declared keys).
    RunCheckpoints(CheckpointPolicy policy, const std::function<std::uint64_t()>& hash,
                   int hash_version = kLegacySceneHashVersion);
    /// True when the policy names a folder.
    bool enabled() const { return !policy_.dir.empty(); }
    const CheckpointPolicy& policy() const { return policy_; }
    /// With policy.resume: load_checkpoint_of(policy, experiment, realization), and the next
    /// write follows it; empty when not resuming or there is none.
    std::optional<CheckpointData> resume(const std::string& experiment, std::optional<std::uint64_t> realization = std::nullopt);
    /// write_checkpoint as the next generation; false (the last good one kept) when it failed.
    bool write(CheckpointData d);

private:
    CheckpointPolicy policy_;
    std::uint64_t generation_ = 0;
};

// ---- what run loops keep in checkpoints besides the engine (run/StepLoop.hpp) ------------

/// Rows of a CSV kept in memory until the run finishes, so that a checkpoint can hold them
/// (a CsvWriter streams into its temporary file, which a stopped run discards).  write()
/// gives the file a CsvWriter would have written from the same rows, byte for byte.
class CsvRows {
public:
    explicit CsvRows(std::vector<std::string> columns) : columns_(std::move(columns)) {}
    void row(std::vector<CsvCell> cells);                 ///< checked against the header
    void row(std::initializer_list<CsvCell> cells) { row(std::vector<CsvCell>(cells)); }
    void row(const std::vector<double>& values) { row(std::vector<CsvCell>(values.begin(), values.end())); }
    std::size_t rows() const { return rows_.size(); }
    const std::vector<std::vector<CsvCell>>& cells() const { return rows_; }  ///< the rows' cells
    void write(const std::filesystem::path& file) const;  ///< atomic (CsvWriter)
    std::string save() const;                             ///< the rows as a checkpoint section
    void load(std::string_view bytes, const std::string& what);  ///< replaces the rows; CheckpointError when malformed

private:
    std::vector<std::string> columns_;
    std::vector<std::vector<CsvCell>> rows_;
};


}  // namespace brittle::lattice
