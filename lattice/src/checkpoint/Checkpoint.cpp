// Checkpoint files of lattice runs: encoding, checks, two generations.
// Format and guarantees: docs/scenes/lattice_checkpoint.md.
#include "brittle/lattice/Checkpoint.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>

#include "brittle/common/Schema.hpp"
#include "brittle/common/Writers.hpp"

namespace brittle::lattice {

static_assert(std::endian::native == std::endian::little, "checkpoints are written little-endian by memcpy");

namespace {
/// Header: magic (8) + format version (4) + header size (4) + payload size (8) + checksum (8) [bytes].
constexpr std::uint32_t kHeaderSize = 32;
/// FNV-1a 64 prime (Fowler–Noll–Vo, http://www.isthe.com/chongo/tech/comp/fnv/).
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;
}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
    for (unsigned char c : bytes) {
        h ^= c;
        h *= kFnvPrime;
    }
    return h;
}

// ---- bytes ------------------------------------------------------------------------------
void ByteWriter::u32(std::uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    bytes_.append(b, 4);
}
void ByteWriter::u64(std::uint64_t v) {
    char b[8];
    std::memcpy(b, &v, 8);
    bytes_.append(b, 8);
}
void ByteWriter::f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
void ByteWriter::str(std::string_view s) {
    u64(s.size());
    bytes_.append(s.data(), s.size());
}
template <class T>
void ByteWriter::vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    u64(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

void ByteReader::need(std::size_t n) const {
    if (n > b_.size() - p_) throw CheckpointError(what_ + ": truncated (needs " + std::to_string(n) + " more bytes at offset " +
                                                  std::to_string(p_) + " of " + std::to_string(b_.size()) + ")");
}
std::uint8_t ByteReader::u8() {
    need(1);
    return static_cast<std::uint8_t>(b_[p_++]);
}
std::uint32_t ByteReader::u32() {
    need(4);
    std::uint32_t v;
    std::memcpy(&v, b_.data() + p_, 4);
    p_ += 4;
    return v;
}
std::uint64_t ByteReader::u64() {
    need(8);
    std::uint64_t v;
    std::memcpy(&v, b_.data() + p_, 8);
    p_ += 8;
    return v;
}
double ByteReader::f64() { return std::bit_cast<double>(u64()); }
std::string ByteReader::str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s(b_.substr(p_, n));
    p_ += n;
    return s;
}
template <class T>
std::vector<T> ByteReader::vec() {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t n = u64();
    if (n > (b_.size() - p_) / sizeof(T)) need(n * sizeof(T));  // (overflow-safe form of need)
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), b_.data() + p_, n * sizeof(T));
    p_ += n * sizeof(T);
    return v;
}
void ByteReader::expect_done() const {
    if (!done()) throw CheckpointError(what_ + ": " + std::to_string(b_.size() - p_) + " unexpected bytes at the end");
}

// ---- files ------------------------------------------------------------------------------
const std::string& CheckpointData::section(const std::string& name) const {
    const auto it = sections.find(name);
    if (it == sections.end()) throw CheckpointError("checkpoint has no section '" + name + "'");
    return it->second;
}

std::string encode_checkpoint(const CheckpointData& d) {
    ByteWriter payload;
    payload.str("meta");
    payload.str(d.meta.dump(1));
    for (const auto& [name, bytes] : d.sections) {
        payload.str(name);
        payload.str(bytes);
    }
    ByteWriter out;
    out.bytes().append(kCheckpointMagic.data(), kCheckpointMagic.size());
    out.u32(kCheckpointFormatVersion);
    out.u32(kHeaderSize);
    out.u64(payload.bytes().size());
    out.u64(fnv1a64(payload.bytes()));
    out.bytes() += payload.bytes();
    return std::move(out.bytes());
}

CheckpointData decode_checkpoint(std::string_view bytes, const std::string& what) {
    if (bytes.size() < kCheckpointMagic.size() || bytes.substr(0, kCheckpointMagic.size()) != kCheckpointMagic)
        throw CheckpointError(what + ": not a brittle-lattice checkpoint (no " + std::string(kCheckpointMagic) + " magic)");
    ByteReader h(bytes.substr(kCheckpointMagic.size()), what);
    const std::uint32_t version = h.u32();
    if (version != kCheckpointFormatVersion)
        throw CheckpointError(fmt::format("{}: checkpoint format version {} is not the version {} that this brittle-lattice ({}) "
                                          "reads; finish the run with the brittle version that wrote it, or start it again",
                                          what, version, kCheckpointFormatVersion, brittle::version()));
    const std::uint32_t header = h.u32();
    const std::uint64_t size = h.u64(), sum = h.u64();
    if (header != kHeaderSize) throw CheckpointError(what + ": header size " + std::to_string(header) + ", expected 32");
    if (bytes.size() - kHeaderSize != size)
        throw CheckpointError(fmt::format("{}: truncated or extended: payload of {} bytes, header says {}", what,
                                          bytes.size() - kHeaderSize, size));
    const std::string_view payload = bytes.substr(kHeaderSize);
    const std::uint64_t got = fnv1a64(payload);
    if (got != sum)
        throw CheckpointError(fmt::format("{}: checksum mismatch (FNV-1a {:016x}, header says {:016x}): the file is corrupt", what,
                                          got, sum));
    ByteReader r(payload, what);
    CheckpointData d;
    if (r.str() != "meta") throw CheckpointError(what + ": first section is not 'meta'");
    try {
        d.meta = nlohmann::json::parse(r.str());
    } catch (const nlohmann::json::exception& e) {
        throw CheckpointError(what + ": meta section is not JSON (" + e.what() + ")");
    }
    while (!r.done()) {
        std::string name = r.str();
        d.sections[name] = r.str();
    }
    return d;
}

std::filesystem::path checkpoint_file(const std::filesystem::path& dir, std::uint64_t generation) {
    return dir / fmt::format("checkpoint.{}.bin", generation % 2);
}

namespace {
void default_note(const std::string& s) { std::cerr << "brittle-lattice: " << s << '\n'; }
}  // namespace

bool write_checkpoint(const CheckpointPolicy& policy, CheckpointData d, std::uint64_t generation) {
    const auto note = policy.note ? policy.note : std::function<void(const std::string&)>(default_note);
    d.meta["generation"] = generation;
    d.meta["format_version"] = kCheckpointFormatVersion;
    d.meta["brittle_version"] = std::string(brittle::version());
    d.meta["git_revision"] = std::string(brittle::git_revision());
    d.meta["scene_hash"] = fmt::format("{:016x}", policy.scene_hash);
    d.meta["scene_hash_version"] = policy.scene_hash_version;
    const std::filesystem::path file = checkpoint_file(policy.dir, generation);
    try {
        std::filesystem::create_directories(policy.dir);
        const std::string bytes = encode_checkpoint(d);
        if (policy.write) policy.write(file, bytes);
        else write_file_atomic(file, bytes);
    } catch (const std::exception& e) {
        note(fmt::format("checkpoint {} (generation {}) not written: {}; the previous checkpoint is kept", file.string(),
                         generation, e.what()));
        return false;
    }
    return true;
}

std::optional<CheckpointData> load_checkpoint(const CheckpointPolicy& policy) {
    const auto note = policy.note ? policy.note : std::function<void(const std::string&)>(default_note);
    struct Candidate {
        std::uint64_t generation;
        CheckpointData data;
        std::filesystem::path file;
    };
    std::vector<Candidate> good;
    std::vector<std::string> bad;
    for (int slot = 0; slot < 2; ++slot) {
        const std::filesystem::path file = checkpoint_file(policy.dir, static_cast<std::uint64_t>(slot));
        if (!std::filesystem::exists(file)) continue;
        std::ifstream in(file, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        try {
            CheckpointData d = decode_checkpoint(bytes, file.string());
            const int version = d.meta.value("scene_hash_version", kLegacySceneHashVersion);
            if (version != policy.scene_hash_version)
                throw CheckpointError(file.string() + ": " + schema::hash_version_mismatch(version));
            const std::string want = fmt::format("{:016x}", policy.scene_hash);
            const std::string have = d.meta.value("scene_hash", std::string());
            if (have != want)
                throw CheckpointError(fmt::format("{}: written for another scene (scene hash {}, this run's is {}); resume with "
                                                  "the scene and options of the interrupted run",
                                                  file.string(), have, want));
            good.push_back({d.meta.value("generation", std::uint64_t{0}), std::move(d), file});
        } catch (const CheckpointError& e) {
            const std::string msg = e.what();
            // another format version or another scene is never fallen back from silently
            if (msg.find("format version") != std::string::npos || msg.find("another scene") != std::string::npos ||
                msg.find("configuration hash version") != std::string::npos)
                throw;
            bad.push_back(msg);
        }
    }
    if (good.empty()) {
        if (bad.empty()) return std::nullopt;
        std::string all;
        for (const auto& b : bad) all += "\n  " + b;
        throw CheckpointError("no usable checkpoint in " + policy.dir.string() + ":" + all);
    }
    std::sort(good.begin(), good.end(), [](const Candidate& a, const Candidate& b) { return a.generation > b.generation; });
    for (const auto& b : bad) note("checkpoint refused: " + b + "; using " + good.front().file.string() + " (generation " +
                                   std::to_string(good.front().generation) + ")");
    return std::move(good.front().data);
}

// ---- the engine section -------------------------------------------------------------------
// The byte layout of docs/scenes/lattice_checkpoint.md ("engine"): the parts of Engine::State
// field by field in the format's order, which interleaves the parts.
std::string encode_engine_state(const Engine::State& s) {
    ByteWriter w;
    const Engine::State::Particles& p = s.particles;
    w.f64(s.dt);
    w.f64(p.t);
    w.i64(p.steps);
    for (const auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.fx, &p.fy, &p.inv_m}) w.vec(*v);
    w.vec(p.removed);
    w.vec(s.links.i);
    w.vec(s.links.j);
    w.vec(s.links.r0);
    w.vec(s.links.k);
    w.vec(s.links.state);
    w.vec(s.rupture.log);
    w.vec(s.contacts.start);
    w.vec(s.contacts.j);
    w.f64(s.contacts.travel);
    w.i64(s.contacts.rebuilds);
    w.vec(s.damping.i);
    w.vec(s.damping.gamma);
    w.f64(s.rupture.energy);
    w.f64(s.damping.energy);
    w.f64(s.work_in);
    w.f64(s.guard.energy0);
    w.u8(s.guard.set);
    w.f64(s.last_vmax);
    w.u8(s.links.stencil);
    return std::move(w.bytes());
}

Engine::State decode_engine_state(std::string_view bytes, const std::string& what) {
    ByteReader r(bytes, what + " [engine]");
    Engine::State s;
    Engine::State::Particles& p = s.particles;
    s.dt = r.f64();
    p.t = r.f64();
    p.steps = r.i64();
    for (auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.fx, &p.fy, &p.inv_m}) *v = r.vec<double>();
    p.removed = r.vec<std::uint8_t>();
    s.links.i = r.vec<std::int32_t>();
    s.links.j = r.vec<std::int32_t>();
    s.links.r0 = r.vec<double>();
    s.links.k = r.vec<double>();
    s.links.state = r.vec<LinkState>();
    for (LinkState st : s.links.state)
        if (static_cast<std::uint8_t>(st) > static_cast<std::uint8_t>(LinkState::removed))
            throw CheckpointError(what + " [engine]: link state " + std::to_string(static_cast<int>(st)) + " is not a LinkState");
    s.rupture.log = r.vec<std::int32_t>();
    s.contacts.start = r.vec<std::int64_t>();
    s.contacts.j = r.vec<std::int32_t>();
    s.contacts.travel = r.f64();
    s.contacts.rebuilds = r.i64();
    s.damping.i = r.vec<std::int32_t>();
    s.damping.gamma = r.vec<double>();
    s.rupture.energy = r.f64();
    s.damping.energy = r.f64();
    s.work_in = r.f64();
    s.guard.energy0 = r.f64();
    s.guard.set = r.u8() != 0;
    s.last_vmax = r.f64();
    s.links.stencil = r.u8() != 0;
    r.expect_done();
    return s;
}

// the element types the run's sections use
template void ByteWriter::vec(const std::vector<double>&);
template void ByteWriter::vec(const std::vector<std::int32_t>&);
template void ByteWriter::vec(const std::vector<std::int64_t>&);
template void ByteWriter::vec(const std::vector<std::uint8_t>&);
template std::vector<double> ByteReader::vec();
template std::vector<std::int32_t> ByteReader::vec();
template std::vector<std::int64_t> ByteReader::vec();
template std::vector<std::uint8_t> ByteReader::vec();

std::optional<CheckpointData> load_checkpoint_of(const CheckpointPolicy& policy, const std::string& experiment,
                                                 std::optional<std::uint64_t> realization) {
    auto d = load_checkpoint(policy);
    if (!d) return d;
    const std::string ex = d->meta.value("experiment", std::string());
    const std::uint64_t rz = d->meta.value("realization", std::uint64_t{0});
    if (ex == experiment && (!realization || rz == *realization)) return d;
    std::string msg = policy.dir.string() + ": checkpoint of experiment '" + ex + "'";
    if (realization) msg += ", realization " + std::to_string(rz);
    msg += "; expected " + experiment;
    if (realization) msg += " realization " + std::to_string(*realization);
    throw CheckpointError(msg);
}

RunCheckpoints::RunCheckpoints(CheckpointPolicy policy, const std::function<std::uint64_t()>& hash, int hash_version)
    : policy_(std::move(policy)) {
    policy_.scene_hash_version = hash_version;
    if (enabled() && policy_.scene_hash == 0) policy_.scene_hash = hash();
}

std::optional<CheckpointData> RunCheckpoints::resume(const std::string& experiment, std::optional<std::uint64_t> realization) {
    if (!enabled() || !policy_.resume) return std::nullopt;
    auto d = load_checkpoint_of(policy_, experiment, realization);
    if (d) generation_ = d->meta.value("generation", std::uint64_t{0}) + 1;
    return d;
}

bool RunCheckpoints::write(CheckpointData d) {
    if (!write_checkpoint(policy_, std::move(d), generation_)) return false;
    ++generation_;
    return true;
}

}  // namespace brittle::lattice
