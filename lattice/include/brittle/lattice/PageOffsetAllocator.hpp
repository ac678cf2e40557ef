#pragma once
/// \file PageOffsetAllocator.hpp
/// An allocator whose blocks begin at a chosen byte offset within a memory page, for arrays
/// that a hot loop writes at the same index as it reads others.
///
/// Why: large blocks come from the system page by page, so the particle arrays of an engine
/// (ParticleState) all begin at the same offset within a page (glibc maps every block above
/// its mmap threshold, 128 KiB at first, on pages of its own: 16 bytes past a page boundary).  Element i of each then has the same low
/// 12 address bits.  A store to f[j] followed by a load of x[j] for the same j — the pattern
/// of a pair-force loop, where atom i + 1 reads the positions of neighbours whose forces atom
/// i just updated — then looks to the processor like a load from the stored address (4 KiB
/// aliasing), and the load waits.  Starting the force arrays half a page from the positions
/// removes the false dependence: bench/md_throughput (LJ, 100 000 atoms, one thread) gains 11–14 %
/// atom-steps per CPU-second on an AMD EPYC (Zen 5, 2026-12-24) over forces at the positions' offset.
///
/// The offset changes where the bytes sit, never the values: results are bit-identical.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>
#include <vector>

namespace brittle::lattice {

template <class T>
class PageOffsetAllocator {
public:
    using value_type = T;
    /// The page size the offsets refer to [bytes] (x86-64 and AArch64 Linux: 4 KiB base pages).
    static constexpr std::size_t kPage = 4096;
    /// Offsets are multiples of a cache line [bytes], so every block stays 64-byte aligned.
    static constexpr std::size_t kLine = 64;

    PageOffsetAllocator() noexcept = default;
    /// Blocks begin `offset` bytes past a page boundary (rounded down to a cache line, mod kPage).
    explicit PageOffsetAllocator(std::size_t offset) noexcept : offset_(offset % kPage / kLine * kLine) {}
    template <class U>
    PageOffsetAllocator(const PageOffsetAllocator<U>& o) noexcept : offset_(o.offset()) {}

    std::size_t offset() const noexcept { return offset_; }

    /// A block of n elements at the offset: one extra page and the pointer to free sit before it.
    T* allocate(std::size_t n) {
        static_assert(alignof(T) <= kLine, "the block is cache-line aligned");
        if (n > (std::numeric_limits<std::size_t>::max() - kPage - sizeof(void*)) / sizeof(T)) throw std::bad_array_new_length();
        char* raw = static_cast<char*>(::operator new(n * sizeof(T) + kPage + sizeof(void*)));
        const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(raw) + sizeof(void*);
        std::uintptr_t p = (first & ~static_cast<std::uintptr_t>(kPage - 1)) + offset_;
        if (p < first) p += kPage;
        char* block = raw + (p - reinterpret_cast<std::uintptr_t>(raw));
        std::memcpy(block - sizeof(void*), &raw, sizeof(void*));
        return reinterpret_cast<T*>(block);
    }
    void deallocate(T* p, std::size_t) noexcept {
        char* raw;
        std::memcpy(&raw, reinterpret_cast<char*>(p) - sizeof(void*), sizeof(void*));
        ::operator delete(raw);
    }

    // Any instance frees any block; the offset travels with the container, so that a copy
    // or a moved-to array that grows keeps its place.
    using is_always_equal = std::true_type;
    using propagate_on_container_copy_assignment = std::true_type;
    using propagate_on_container_move_assignment = std::true_type;
    using propagate_on_container_swap = std::true_type;
    friend bool operator==(const PageOffsetAllocator&, const PageOffsetAllocator&) noexcept { return true; }

private:
    std::size_t offset_ = kPage / 2;
};

/// The force arrays of a ParticleState (Engine::fx, Engine::fy): doubles whose block begins at
/// a chosen page offset (half a page from the positions', Engine's constructor).
using ForceArray = std::vector<double, PageOffsetAllocator<double>>;

/// The offset of `p` within its page [bytes].
inline std::size_t page_offset(const void* p) noexcept {
    return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(p) % PageOffsetAllocator<double>::kPage);
}

}  // namespace brittle::lattice
