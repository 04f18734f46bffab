// Which instruction set the batched (vector-lane) kernels run in.
//
// The kernels that work on batches of contacts or bodies (sim/BatchedSphereSweep.hpp,
// contact/SupportLanes.hpp, particles/RotationLanes.hpp) are each compiled for any x86-64 (SSE2),
// for AVX2 and for AVX-512; the widest the CPU has is taken at run time. None contracts a
// multiply and an add (the build has -ffp-contract=off), so all forms give the same bits.
#pragma once

namespace dem {

/// Which compiled form the batched kernels take.
enum class BatchIsa { automatic, generic, avx2, avx512 };

/// Forces one form of the batched kernels (tests: all must agree bit for bit); `automatic` (the
/// default) takes the widest the CPU has. Set it between steps, not during one.
inline BatchIsa& batchIsaOverride() {
    static BatchIsa isa = BatchIsa::automatic;
    return isa;
}

/// The widest form of the batched kernels this CPU can run.
inline BatchIsa widestBatchIsa() {
#if defined(__x86_64__) && defined(__GNUC__)
    static const BatchIsa widest = [] {
        if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
            __builtin_cpu_supports("avx512dq"))
            return BatchIsa::avx512;
        return __builtin_cpu_supports("avx2") ? BatchIsa::avx2 : BatchIsa::generic;
    }();
    return widest;
#else
    return BatchIsa::generic;
#endif
}

/// The form the batched kernels run now: the override, or the widest.
inline BatchIsa batchIsa() {
    const BatchIsa isa = batchIsaOverride();
    return isa == BatchIsa::automatic ? widestBatchIsa() : isa;
}

} // namespace dem
