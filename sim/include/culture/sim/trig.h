#pragma once
// The trigonometry of the boat step, as plain arithmetic: the step rotates the heading by small
// angles, turns a rudder of at most max_rudder and takes slip angles, and libm's general sin, cos
// and atan2 (argument reduction for any double, correctly rounded paths) were 40% of its time.
// The kernels are Cephes' (S. L. Moshier, the Cephes Math Library 2.8, as in Eigen and SciPy):
// minimax polynomials accurate to about 1e-16 relative on their ranges (trig_test checks them
// against libm). Only +, -, *, / and comparisons, so a build gives the same bits with or without
// optimisation (culture_sim is compiled with -ffp-contract=off: no build fuses a multiply-add),
// written once for a double and for lanes of doubles (lanes.h).

#include "culture/sim/lanes.h"

#include <cmath>
#include <numbers>

namespace culture::sim::trig {

// sin and cos of x for |x| <= pi/4 (Cephes' sin.c / cos.c kernels).
template <class T> T sin_kernel(T x) {
    const T z = x * x;
    const T p = ((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z +
                   2.75573136213857245213e-6) *
                      z -
                  1.98412698295895385996e-4) *
                     z +
                 8.33333333332211858878e-3) *
                    z -
                1.66666666666666307295e-1;
    return x + x * z * p;
}

template <class T> T cos_kernel(T x) {
    const T z = x * x;
    const T p = ((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z -
                   2.75573141792967388112e-7) *
                      z +
                  2.48015872888517045348e-5) *
                     z -
                 1.38888888888730564116e-3) *
                    z +
                4.16666666666665929218e-2;
    return 1.0 - 0.5 * z + z * z * p;
}

// Small angles (a heading's turn in one step, a rudder angle) take the kernels; larger ones
// (never at 20 Hz: a turn of pi/4 per step is 15.7 rad/s) libm's functions.
template <class T> T sin_small(T x) {
    return lanes::where(lanes::abs(x) > std::numbers::pi / 4, x, sin_kernel(x),
                        [](double v) { return std::sin(v); });
}
template <class T> T cos_small(T x) {
    return lanes::where(lanes::abs(x) > std::numbers::pi / 4, x, cos_kernel(x),
                        [](double v) { return std::cos(v); });
}

// atan(r) for |r| <= 0.66 (Cephes' rational approximation), plus `offset + extra` (the
// reduction's; 0 for none).
template <class T> T atan_kernel(T r, T offset, T extra) {
    const T z = r * r;
    const T p = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z -
                  7.500855792314704667340e1) *
                     z -
                 1.228866684490136173410e2) *
                    z -
                6.485021904942025371773e1;
    const T q = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z +
                  4.328810604912902668951e2) *
                     z +
                 4.853903996359136964868e2) *
                    z +
                1.945506571482613964425e2;
    return offset + (r * (z * p / q) + r + extra);
}

// atan(n / d) in [0, pi/2] for n >= 0, d >= 0, not both 0 (Cephes' atan.c with its argument
// reduction done on the fraction: pi/2 - atan(d / n) above tan(3 pi / 8), pi/4 + atan((n - d) /
// (n + d)) above 0.66, then the rational approximation; one division reduces, one approximates).
template <class T> T atan_fraction(T n, T d) {
    constexpr double tan_3pi_8 = 2.41421356237309504880;
    constexpr double more_bits = 6.123233995736765886130e-17; // pi/2 - (double) pi/2
    const auto mid = n > 0.66 * d;
    if (!lanes::any(mid)) {
        // No lane needs the reduction (a slip angle nearly always): the same bits as below,
        // where offset and extra are 0 (the sum is not negative, so adding 0 changes nothing).
        return atan_kernel(T(n / d), T{}, T{});
    }
    const auto big = n > tan_3pi_8 * d;
    const T r = (big ? -d : (mid ? n - d : n)) / (big ? n : (mid ? n + d : d));
    const T offset = big ? std::numbers::pi / 2 : (mid ? std::numbers::pi / 4 : 0.0);
    const T extra = big ? more_bits : (mid ? 0.5 * more_bits : 0.0);
    return atan_kernel(r, offset, extra);
}

// atan(y / x) for x > 0 (a slip angle: the forward speed is floored).
template <class T> T atan_over(T y, T x) {
    const T a = atan_fraction(lanes::abs(y), x);
    return y < 0.0 ? -a : a;
}

// atan2(y, x) in [-pi, pi]: the angle of the vector (x, y); NaN for the zero vector.
template <class T> T atan2(T y, T x) {
    const T a = atan_fraction(lanes::abs(y), lanes::abs(x));
    const T angle = x < 0.0 ? std::numbers::pi - a : a;
    return y < 0.0 ? -angle : angle;
}

} // namespace culture::sim::trig
