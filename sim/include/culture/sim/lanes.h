#pragma once
// Arithmetic written once for one boat (a double) and for a lane vector of boats (Lane, one
// boat per element): the step's kernels (kernel.h, trig.h) are templates over the two. Lane is
// a GCC/Clang vector type: +, -, *, / and comparisons act per element, and `mask ? a : b` is a
// per-element select (for a double, the plain conditional), so a branch of the kernel is a
// select: every lane computes both sides and keeps its own. Each operation is the same IEEE
// operation on a double and on a lane, so a boat gets the same bits alone or in a lane
// (kernel_test checks it). (Eigen 3.4's array select is not vectorised: it runs per element.)

#include <bit>
#include <cmath>
#include <cstring>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
// The wide path (four boats per AVX register, run.cpp) is GCC's on x86-64 when optimising: it
// relies on GCC inlining the kernels' templates into the one function compiled for AVX2 (its
// flatten attribute), since a call between that function and one compiled for any x86-64 passes
// a 256-bit vector another way (the "changes the ABI" warning, off for run.cpp). GCC at -O0
// calls them instead, and clang refuses such calls before inlining: both build the narrow path.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__)
#define CULTURE_SIM_WIDE_PATH 1
#include <immintrin.h>
#else
#define CULTURE_SIM_WIDE_PATH 0
#endif

namespace culture::sim::lanes {

// Two doubles: SSE2's width, which every x86-64 has (and NEON's on arm64). (Four, as two SSE2
// registers, measured slower: GCC lowers their selects element by element.)
inline constexpr int kWidth = 2;
using Lane = double __attribute__((vector_size(kWidth * sizeof(double))));
// Four doubles: one AVX register, for the step's wide path (run.cpp), used only in functions
// compiled for AVX2 on a CPU that has it: the same operations on more boats at once, so the
// same bits.
inline constexpr int kWideWidth = 4;
using Wide = double __attribute__((vector_size(kWideWidth * sizeof(double))));

// The number of lanes of a value (a double is one lane).
template <class T> inline constexpr int kWidthOf = static_cast<int>(sizeof(T) / sizeof(double));

template <class T> T abs(T x) {
    return x < 0.0 ? -x : x;
}
// std::min and std::max, per lane (b a lane or a constant).
template <class T, class U> T min(T a, U b) {
    return b < a ? b : a;
}
template <class T, class U> T max(T a, U b) {
    return a < b ? b : a;
}
// min(max(x, lo), hi): std::clamp for lo <= hi and x not NaN.
template <class T, class U> T clamp(T x, U lo, U hi) {
    return min(max(x, lo), hi);
}
// -1, 0 or 1.
template <class T> T sign(T x) {
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

inline double sqrt(double x) {
    return std::sqrt(x);
}
inline Lane sqrt(Lane x) {
#if defined(__SSE2__)
    static_assert(kWidth == 2, "one SSE2 register per lane vector");
    return _mm_sqrt_pd(x);
#else
    for (int i = 0; i < kWidth; ++i) {
        x[i] = std::sqrt(x[i]);
    }
    return x;
#endif
}
#if CULTURE_SIM_WIDE_PATH
// Only for the wide path's functions, which are compiled for AVX2 (run.cpp).
[[gnu::target("avx2")]] inline Wide sqrt(Wide x) {
    return _mm256_sqrt_pd(x);
}
#endif

// v in every lane.
template <class T> T splat(double v) {
    if constexpr (std::is_same_v<T, double>) {
        return v;
    } else {
        T r;
        for (int i = 0; i < kWidthOf<T>; ++i) {
            r[i] = v;
        }
        return r;
    }
}

// Whether the mask holds in some lane.
inline bool any(bool mask) {
    return mask;
}
template <class M> bool any(M mask) {
    bool some = false;
    for (int i = 0; i < kWidthOf<M>; ++i) {
        some = some || mask[i] != 0;
    }
    return some;
}
#if defined(__SSE2__)
// The masks' sign bits in one instruction (movmskpd) instead of a lane at a time.
using LaneMask = decltype(Lane{} < Lane{});
inline bool any(LaneMask mask) {
    return _mm_movemask_pd(std::bit_cast<__m128d>(mask)) != 0;
}
#endif
#if CULTURE_SIM_WIDE_PATH
using WideMask = decltype(Wide{} < Wide{});
[[gnu::target("avx2")]] inline bool any(WideMask mask) {
    return _mm256_movemask_pd(std::bit_cast<__m256d>(mask)) != 0;
}
#endif

// f(x) per lane where the mask holds, else `otherwise` (a kernel's rare fallback; for a double
// a plain branch).
template <class F> double where(bool mask, double x, double otherwise, F f) {
    return mask ? f(x) : otherwise;
}
template <class M, class V, class F> V where(M mask, V x, V otherwise, F f) {
    if (any(mask)) {
        for (int i = 0; i < kWidthOf<V>; ++i) {
            if (mask[i]) {
                otherwise[i] = f(x[i]);
            }
        }
    }
    return otherwise;
}

// kWidth doubles from memory.
inline Lane load(const double* from) {
    Lane v;
    std::memcpy(&v, from, sizeof v);
    return v;
}

// Lane i of a value (a double is its only lane).
inline double& lane(double& v, int) {
    return v;
}
inline double lane(const double& v, int) {
    return v;
}
inline double& lane(Lane& v, int i) {
    // Through a pointer to the elements: clang binds no non-const reference to a vector
    // element (GCC does); a vector type may alias its element type in both.
    return reinterpret_cast<double*>(&v)[i];
}
inline double lane(const Lane& v, int i) {
    return v[i];
}
inline double& lane(Wide& v, int i) {
    return reinterpret_cast<double*>(&v)[i];
}
inline double lane(const Wide& v, int i) {
    return v[i];
}

} // namespace culture::sim::lanes
