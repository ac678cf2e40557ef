#pragma once
// How the lattice's parallel loops split their items between threads (private to
// brittle::lattice): one contiguous block per thread, the same blocks in every pass, so that
// each thread works on the particles whose cache lines it wrote last.
#include <utility>

namespace brittle::lattice {

/// Items [begin, end) of `count` for thread t of `threads` (static, contiguous blocks).
template <class I>
std::pair<I, I> block_of(I count, int t, int threads) {
    const I T = static_cast<I>(threads);
    return {count * static_cast<I>(t) / T, count * static_cast<I>(t + 1) / T};
}

}  // namespace brittle::lattice
