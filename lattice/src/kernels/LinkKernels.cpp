// Chooses the link force loops' instruction-set path for this CPU.
#include "LinkKernels.hpp"

#include <string>

#include "brittle/common/Error.hpp"

namespace brittle::lattice::kernels {

bool cpu_supports(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::automatic:
        case KernelIsa::baseline: return true;
#if defined(BRITTLE_KERNELS_X86)
        case KernelIsa::avx2:
            __builtin_cpu_init();
            return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        case KernelIsa::avx512:
            __builtin_cpu_init();
            return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                   __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
                   __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
        case KernelIsa::avx2:
        case KernelIsa::avx512: return false;
#endif
    }
    return false;
}

KernelIsa resolve(KernelIsa requested) {
    if (requested == KernelIsa::automatic) {
        for (KernelIsa isa : {KernelIsa::avx512, KernelIsa::avx2})
            if (cpu_supports(isa)) return isa;
        return KernelIsa::baseline;
    }
    if (!cpu_supports(requested)) {
        std::string runs;
        for (KernelIsa isa : {KernelIsa::avx512, KernelIsa::avx2, KernelIsa::baseline})
            if (cpu_supports(isa)) runs += std::string(runs.empty() ? "" : ", ") + kernel_isa_name(isa);
        throw Error(std::string("lattice: the link force loops' ") + kernel_isa_name(requested) +
                    " path does not run on this CPU (it runs: " + runs + ")");
    }
    return requested;
}

KernelTable table(KernelIsa resolved) {
    switch (resolved) {
#if defined(BRITTLE_KERNELS_X86)
        case KernelIsa::avx512: return table_avx512();
        case KernelIsa::avx2: return table_avx2();
#endif
        default: return table_baseline();
    }
}

}  // namespace brittle::lattice::kernels
