#pragma once
/// \file dispatch.hpp
/// Run-time choice between a generic and an AVX2/FMA build of a hot loop (internal).
///
/// A loop body is written once as `TF_KERNEL_INLINE void name_body(params)`; `TF_DISPATCH(name,
/// (params), (args))` then defines `name_avx2` (compiled with AVX2 and FMA enabled) and `name`,
/// which calls `name_avx2` when the CPU reports both features and the generic body otherwise.
/// The results of the two builds differ only by the rounding of fused multiply-adds.

#include <cstddef>

namespace turboflutter::cascade::detail {

/// Four doubles (GCC/Clang vector extension: one AVX register, or two SSE2 registers).
typedef double v4d __attribute__((vector_size(32)));

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define TF_KERNEL_INLINE inline __attribute__((always_inline))
inline bool cpu_has_avx2_fma() {
    static const bool v = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return v;
}
#define TF_DISPATCH(name, params, args)                                                   \
    __attribute__((target("avx2,fma"))) void name##_avx2 params { name##_body args; } \
    void name params {                                                                    \
        if (::turboflutter::cascade::detail::cpu_has_avx2_fma())                         \
            name##_avx2 args;                                                             \
        else                                                                              \
            name##_body args;                                                             \
    }
#else
#define TF_KERNEL_INLINE inline
#define TF_DISPATCH(name, params, args) \
    void name params { name##_body args; }
#endif

}  // namespace turboflutter::cascade::detail
