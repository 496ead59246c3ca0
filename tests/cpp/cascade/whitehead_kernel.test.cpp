// Tests of Whitehead's incompressible cascade kernel (theory text eq. 3.10-3.15).
//
// Every expected value is computed here by an independent route, in long double:
// - V: the lattice sum of eq. 3.13 (first line), summed with a smooth cutoff (sigma != 0) or
//   as symmetric partial sums with Richardson extrapolation (sigma = 0); the closed form of
//   eq. 3.13 written directly with sinh; the leading cascade term of the isolated limit.
// - K: the defining integral (3.15) by a plain composite Gauss-Legendre rule on a truncated
//   real axis, principal value by symmetric exclusion; the isolated-airfoil kernel in closed
//   form (Ci, Si); the ODE K' + i lambda K = V' that (3.15) implies.

#include "cascade/whitehead_kernel.hpp"
#include "turboflutter/core/error.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace {

using turboflutter::InvalidArgument;
using turboflutter::cascade::detail::whitehead_kernel;
using turboflutter::cascade::detail::whitehead_log_coefficient;
using turboflutter::cascade::detail::whitehead_v;
using turboflutter::cascade::detail::WhiteheadInputs;

using LD = long double;
using cld = std::complex<LD>;
using cd = std::complex<double>;

const LD kPiL = 3.141592653589793238462643383279502884L;
const double kPi = 3.141592653589793238462643383279502884;

cd to_cd(cld v) { return {double(v.real()), double(v.imag())}; }

double deg(double d) { return d * kPi / 180.0; }

/// sigma reduced to [0, 2 pi)
LD sigma_mod(double sigma) {
    LD s = std::fmod(LD(sigma), 2 * kPiL);
    if (s < 0) s += 2 * kPiL;
    return s;
}

/// One lattice term of eq. 3.13 (first line), without the 1/(2 pi).
cld lattice_term(LD z, LD h, LD th, LD sigma, long m) {
    const LD a = m * h * std::sin(th), b = m * h * std::cos(th);
    const LD x = z - a;
    return std::polar(LD(1), m * sigma) * (x / (x * x + b * b));
}

/// Lattice sum for sigma != 0 (mod 2 pi), smooth cutoff exp(-(m/M)^8).
cld lattice_smooth(LD z, LD h, LD th, LD sigma, long M) {
    const long N = long(2.3 * M);
    cld s = lattice_term(z, h, th, sigma, 0);
    for (long m = 1; m <= N; ++m) {
        const LD w = std::exp(-std::pow(LD(m) / M, 8));
        s += w * (lattice_term(z, h, th, sigma, m) + lattice_term(z, h, th, sigma, -m));
    }
    return s / (2 * kPiL);
}

/// Symmetric lattice sum at sigma = 0: partial sums over |m| <= M with Richardson
/// extrapolation in 1/M (the tail has an expansion in integer powers of 1/M).
LD lattice_sigma0(LD z, LD h, LD th) {
    const int levels = 5;
    std::vector<LD> P(levels);
    long M0 = 2000;
    LD s = lattice_term(z, h, th, 0, 0).real();
    long m = 1;
    for (int k = 0; k < levels; ++k) {
        const long M = M0 << k;
        for (; m <= M; ++m)
            s += lattice_term(z, h, th, 0, m).real() + lattice_term(z, h, th, 0, -m).real();
        P[k] = s;
    }
    for (int j = 1; j < levels; ++j)
        for (int k = levels - 1; k >= j; --k) P[k] = (std::ldexp(P[k], j) - P[k - 1]) / (std::ldexp(LD(1), j) - 1);
    return P[levels - 1] / (2 * kPiL);
}

/// Closed form of eq. 3.13 (second line) written directly with sinh; sigma taken in (0, 2 pi)
/// (at sigma = 0 this is the sigma -> 0+ value, to which eq. 3.14 applies).
cld v_closed(LD z, LD h, LD th, LD sigma) {
    const cld e(std::cos(th), std::sin(th));
    const cld w1 = e * z / h, w2 = std::conj(e) * z / h;
    const cld i(0, 1);
    const cld t1 = std::exp(-(kPiL - sigma) * w1 + i * th) / std::sinh(kPiL * w1);
    const cld t2 = std::exp((kPiL - sigma) * w2 - i * th) / std::sinh(kPiL * w2);
    return (t1 + t2) / (4 * h);
}

/// V used by the brute-force wake integral: eq. 3.13, with eq. 3.14 at sigma = 0.
cld v_ref(LD z, LD h, LD th, double sigma) {
    const LD s = sigma_mod(sigma);
    cld v = v_closed(z, h, th, s);
    if (s == 0) v += cld(std::cos(th), std::sin(th)) / (2 * h);  // minus V(-inf)
    return v;
}

struct GL {
    std::vector<LD> x, w;
};

GL gauss_legendre(int n) {
    GL g;
    g.x.resize(n);
    g.w.resize(n);
    for (int i = 0; i < n; ++i) {
        LD x = std::cos(kPiL * (i + 0.75L) / (n + 0.5L)), dp = 0;
        for (int it = 0; it < 60; ++it) {
            LD p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const LD p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            x -= p1 / dp;
        }
        LD p0 = 1, p1 = x;
        for (int k = 2; k <= n; ++k) {
            const LD p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
            p0 = p1;
            p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1);
        g.x[i] = x;
        g.w[i] = 2 / ((1 - x * x) * dp * dp);
    }
    return g;
}

/// Composite 10-point Gauss-Legendre rule with `panels` equal panels on [a, b].
template <class F>
cld composite(const F& f, LD a, LD b, int panels) {
    static const GL g = gauss_legendre(10);
    const LD hw = (b - a) / (2 * panels);
    cld s = 0;
    for (int p = 0; p < panels; ++p) {
        const LD c = a + (2 * p + 1) * hw;
        for (int i = 0; i < 10; ++i) s += g.w[i] * f(c + hw * g.x[i]);
    }
    return s * hw;
}

/// Brute-force PV int_{-L}^{z} e^{i lambda t} V(t) dt for -1 <= z <= 1, z != 0 (plain
/// composite rules; log variable t = -/+ e^tau next to the pole; symmetric exclusion of
/// [-eps, eps] with the two-point even-part correction eps (f(eps) + f(-eps)), error O(eps^3)).
cld wake_brute(LD z, const WhiteheadInputs& in, LD L, int scale = 1) {
    const LD h = in.gap_chord, th = in.stagger, lam = in.reduced_frequency;
    const double sig = in.ibpa;
    auto f = [&](LD t) { return std::polar(LD(1), lam * t) * v_ref(t, h, th, sig); };
    auto fneg = [&](LD tau) { const LD t = -std::exp(tau); return f(t) * std::exp(tau); };
    auto fpos = [&](LD tau) { const LD t = std::exp(tau); return f(t) * std::exp(tau); };
    const int per_chord = int(60 + 12 * lam) * scale;
    cld total = composite(f, -L, LD(-1), int((L - 1) * per_chord) + 1);
    if (z < 0) {
        total += composite(fneg, std::log(-z), LD(0), 400 * scale);
    } else {
        const LD eps = 1e-5L;
        total += composite(fneg, std::log(eps), LD(0), 400 * scale);
        total += composite(fpos, std::log(eps), std::log(z), 400 * scale);
        total += eps * (f(eps) + f(-eps));
    }
    return total;
}

cd kernel_from_wake(double z, const WhiteheadInputs& in, cld I) {
    const LD lam = in.reduced_frequency;
    const cld v = v_ref(z, in.gap_chord, in.stagger, in.ibpa);
    return to_cd(v - cld(0, lam) * std::polar(LD(1), -lam * LD(z)) * I);
}

/// Series for Si and Ci (x <= 12), long double.
LD Si(LD x) {
    LD s = 0, t = x;
    for (int k = 0; k < 90; ++k) {
        s += t / (2 * k + 1);
        t *= -x * x / ((2 * k + 2) * (2 * k + 3));
    }
    return s;
}
LD Ci(LD x) {
    LD s = 0.577215664901532860606512090082402431L + std::log(x), t = -x * x / 2;
    for (int k = 1; k < 90; ++k) {
        s += t / (2 * k);
        t *= -x * x / ((2 * k + 1) * (2 * k + 2));
    }
    return s;
}
/// Isolated flat-plate kernel: 1/(2 pi z) - (i lambda/2 pi) e^{-i lambda z} PV int_{-inf}^{z}
/// e^{i lambda t}/t dt, the integral being Ci(lambda|z|) + i (pi/2 + sgn(z) Si(lambda |z|)).
cd kernel_isolated(double z, double lambda) {
    const LD x = lambda * std::fabs(LD(z));
    const cld I(Ci(x), kPiL / 2 + (z > 0 ? 1 : -1) * Si(x));
    const cld il(0, lambda);
    return to_cd(1 / (2 * kPiL * z) - il / (2 * kPiL) * std::exp(-il * LD(z)) * I);
}

/// K at the points zs, evaluated inside a batch padded with 400 more points in [-1, 1] (large
/// batches integrate with Chebyshev panels independent of the points; small batches with
/// Gauss-Legendre panels from point to point; both paths are checked).
std::vector<cd> kernel_big_batch(const std::vector<double>& zs, const WhiteheadInputs& in) {
    std::vector<double> all = zs;
    for (int i = 0; i < 400; ++i) all.push_back(-0.99873 + 1.99 * (i + 0.5) / 400.0);
    std::vector<cd> out(all.size());
    whitehead_kernel(all.data(), int(all.size()), in, out.data());
    out.resize(zs.size());
    return out;
}

double rel(cd a, cd b, double scale = 0.0) {
    return std::abs(a - b) / std::max(std::abs(b), scale);
}

}  // namespace

TEST_CASE("whitehead_v equals the smoothed lattice sum of eq. 3.13", "[cascade][whitehead]") {
    struct Case {
        double h, th, sigma;
    };
    const Case cases[] = {{1.0, 0.0, kPi},       {0.5, 0.5, 2.0},   {1.0, -1.2, -1.0},
                          {3.0, 1.4, 0.3},       {0.8, deg(80), -2.9}, {2.0, deg(-60), 0.05},
                          {0.6, 0.9, 4.0},       {1.5, 0.2, -0.02}};
    const double zs[] = {-0.9, -0.3, -0.01, 0.05, 0.4, 0.95};
    for (const Case& c : cases) {
        LD sw = sigma_mod(c.sigma);
        sw = std::min(sw, 2 * kPiL - sw);
        const long M = std::max(4000L, long(100 / sw));
        for (double z : zs) {
            const cd ref = to_cd(lattice_smooth(z, c.h, c.th, sigma_mod(c.sigma), M));
            const cd got = whitehead_v(z, {c.h, c.th, 1.0, c.sigma});
            INFO("h=" << c.h << " th=" << c.th << " sigma=" << c.sigma << " z=" << z << " got=" << got
                      << " ref=" << ref);
            CHECK(rel(got, ref, 0.1 / c.h) < 2e-14);
        }
    }
}

TEST_CASE("smoothed lattice reference is converged (sanity of the test's own reference)",
          "[cascade][whitehead]") {
    const cd a = to_cd(lattice_smooth(0.3L, 1.0L, 0.7L, 1.0L, 4000));
    const cd b = to_cd(lattice_smooth(0.3L, 1.0L, 0.7L, 1.0L, 7000));
    CHECK(std::abs(a - b) < 1e-16);
}

TEST_CASE("whitehead_v at sigma = 0: lattice sum minus its upstream limit, eq. 3.14",
          "[cascade][whitehead]") {
    struct Case {
        double h, th;
    };
    const Case cases[] = {{1.0, 0.5}, {0.5, -1.0}, {2.0, 0.0}, {0.7, deg(80)}};
    const double zs[] = {-6.0, -0.7, -0.02, 0.1, 0.6, 1.0};
    for (const Case& c : cases) {
        for (double z : zs) {
            const cd got = whitehead_v(z, {c.h, c.th, 0.0, 0.0});
            // The symmetric lattice sum tends to -cos(theta)/(2h) far upstream (a row of equal
            // vortices is a vortex sheet of strength 1/s along the row); eq. 3.14 removes it.
            const LD lat = lattice_sigma0(z, c.h, c.th) + std::cos(LD(c.th)) / (2 * LD(c.h));
            // eq. 3.14 literally: analytic formula at sigma = 0 minus its V(-inf).
            const cld lit = v_closed(z, c.h, c.th, 0) + cld(std::cos(LD(c.th)), std::sin(LD(c.th))) / (2 * LD(c.h));
            INFO("h=" << c.h << " th=" << c.th << " z=" << z << " got=" << got);
            CHECK(std::abs(got - cd(double(lat), 0.0)) < 2e-14 * std::max(1.0, std::abs(got)));
            CHECK(std::abs(got.imag()) < 1e-15 * std::max(1.0, std::abs(got)));
            CHECK(rel(got, to_cd(lit), 1.0 / c.h) < 2e-14);
        }
        // far upstream the subtracted V vanishes
        CHECK(std::abs(whitehead_v(-60.0 * c.h, {c.h, c.th, 0.0, 0.0})) < 1e-14);
    }
}

TEST_CASE("whitehead_v: closed form away from sigma = 0 and large arguments",
          "[cascade][whitehead]") {
    // direct sinh form in long double vs the overflow-safe evaluation
    const double zs[] = {-40.0, -3.0, -0.5, 0.2, 2.0, 25.0};
    for (double sigma : {0.7, -2.0, kPi}) {
        for (double z : zs) {
            const WhiteheadInputs in{0.4, 0.3, 1.0, sigma};
            const cd ref = to_cd(v_closed(z, in.gap_chord, in.stagger, sigma_mod(sigma)));
            const cd got = whitehead_v(z, in);
            INFO("sigma=" << sigma << " z=" << z << " got=" << got << " ref=" << ref);
            CHECK(rel(got, ref, 1e-300) < 1e-13);
        }
    }
    // arguments where sinh overflows in double: the value is finite and tiny / bounded
    const cd far_up = whitehead_v(-5000.0, {0.2, 0.0, 1.0, 1.0});
    const cd far_dn = whitehead_v(5000.0, {0.2, 0.0, 1.0, 1.0});
    CHECK(std::isfinite(far_up.real()));
    CHECK(std::abs(far_up) < 1e-300);
    CHECK(std::abs(far_dn) < 1e-300);
    const cd sig0_dn = whitehead_v(5000.0, {0.2, 0.4, 1.0, 0.0});
    CHECK(std::abs(sig0_dn - cd(std::cos(0.4) / 0.2, 0.0)) < 1e-14);  // V^{sigma=0}(+inf) = cos(theta)/h
}

TEST_CASE("whitehead_v: isolated-airfoil limit", "[cascade][whitehead]") {
    // h = 1000, sigma = pi: V - 1/(2 pi z) = -pi z cos(2 theta)/(12 h^2) + O(z^3/h^4), from the
    // pair terms 2 z (b^2 - a^2)/(m^2 h^4) of the lattice sum and sum (-1)^m/m^2 = -pi^2/12.
    const double h = 1000.0;
    for (double th : {0.0, 0.7, deg(-85)}) {
        for (double z : {-1.0, -0.4, 0.001, 0.3, 1.0}) {
            const cd got = whitehead_v(z, {h, th, 0.0, kPi});
            const double lead = -kPi * z * std::cos(2 * th) / (12 * h * h);
            INFO("th=" << th << " z=" << z);
            CHECK(std::abs(got - 1.0 / (2 * kPi * z)) < 1.0 / (h * h));
            CHECK(std::abs(got - 1.0 / (2 * kPi * z) - lead) < 3e-12);  // next term ~ 0.3 z^3/h^4
        }
    }
}

TEST_CASE("whitehead_kernel equals V at lambda = 0", "[cascade][whitehead]") {
    for (double sigma : {0.0, 1e-6, 2.0, -kPi / 2}) {
        for (double z : {-0.8, -1e-3, 0.5}) {
            const WhiteheadInputs in{0.9, 0.6, 0.0, sigma};
            CHECK(whitehead_kernel(z, in) == whitehead_v(z, in));
        }
    }
}

TEST_CASE("whitehead_kernel vs brute-force quadrature of eq. 3.15", "[cascade][whitehead]") {
    struct Case {
        WhiteheadInputs in;
        double L;  // truncation: integrand below ~1e-18 there
    };
    // upstream decay rate of V: min(|sigma|, 2 pi - |sigma|) cos(theta)/h (2 pi cos/h at 0)
    const Case cases[] = {
        {{1.0, 0.3, 1.5, 2.0}, 25.0},          {{0.5, -0.8, 4.0, -2.5}, 14.0},
        {{0.7, 1.2, 0.7, kPi}, 30.0},          {{1.0, 0.3, 10.0, 2.0}, 25.0},
        {{0.5, deg(80), 2.0, kPi}, 40.0},      {{1.2, 0.4, 1.0, 0.0}, 10.0},
        {{0.8, -0.5, 0.05, -1.5}, 25.0},
    };
    const std::vector<double> zs = {-1.0, -0.6, -0.05, -1e-3, 1e-3, 0.05, 0.3, 0.77, 1.0};
    for (const Case& c : cases) {
        std::vector<cd> got(zs.size());
        whitehead_kernel(zs.data(), int(zs.size()), c.in, got.data());
        const std::vector<cd> big = kernel_big_batch(zs, c.in);
        for (std::size_t i = 0; i < zs.size(); ++i) {
            const double z = zs[i];
            const cd ref = kernel_from_wake(z, c.in, wake_brute(z, c.in, c.L));
            const double scale = std::abs(whitehead_v(z, c.in));
            INFO("h=" << c.in.gap_chord << " th=" << c.in.stagger << " lam=" << c.in.reduced_frequency
                      << " sigma=" << c.in.ibpa << " z=" << z << " got=" << got[i] << " big=" << big[i]
                      << " ref=" << ref);
            CHECK(rel(got[i], ref, scale) < 1e-13);
            CHECK(rel(big[i], ref, scale) < 1e-13);
        }
    }
}

TEST_CASE("whitehead_kernel vs brute force where lambda h cos(theta) is large",
          "[cascade][whitehead]") {
    // lambda h cos(theta) ~ 49 and 78: the factor exp(i lambda t) decays by that many e-folds
    // along one period of the row in the complex plane, so the upstream contour is shortened.
    // h = 5: the straight contour segment is cut; h = 8: only its first (vertical) leg is kept.
    for (double h : {5.0, 8.0}) {
        const WhiteheadInputs in{h, 0.2, 10.0, kPi};
        const double L = 13.3 * h;  // exp(-pi L cos(theta)/h) ~ 1e-18
        const std::vector<double> zs = {-0.4, 0.02, 0.85};
        std::vector<cd> got(zs.size());
        whitehead_kernel(zs.data(), int(zs.size()), in, got.data());
        const std::vector<cd> big = kernel_big_batch(zs, in);
        for (std::size_t i = 0; i < zs.size(); ++i) {
            const cd ref = kernel_from_wake(zs[i], in, wake_brute(zs[i], in, L));
            INFO("h=" << h << " z=" << zs[i] << " got=" << got[i] << " big=" << big[i] << " ref=" << ref);
            CHECK(rel(got[i], ref, std::abs(whitehead_v(zs[i], in))) < 1e-13);
            CHECK(rel(big[i], ref, std::abs(whitehead_v(zs[i], in))) < 1e-13);
        }
    }
}

TEST_CASE("brute-force wake reference is converged (sanity of the test's own reference)",
          "[cascade][whitehead]") {
    const WhiteheadInputs in{0.5, deg(80), 2.0, kPi};
    for (double z : {-0.6, 0.3}) {
        const cld a = wake_brute(z, in, 40.0, 1), b = wake_brute(z, in, 40.0, 2);
        CHECK(std::abs(to_cd(a - b)) < 1e-15 * std::abs(to_cd(a)));
    }
}

TEST_CASE("whitehead_kernel: isolated-airfoil limit", "[cascade][whitehead]") {
    // sigma = pi: the cascade interference falls like (c/s)^2
    for (double lam : {0.1, 1.0, 5.0}) {
        for (double th : {0.0, 0.7}) {
            double err[2] = {0.0, 0.0};
            const double hs[2] = {500.0, 1000.0};
            for (int k = 0; k < 2; ++k) {
                for (double z : {-0.9, -0.3, -0.01, 0.01, 0.3, 0.9}) {
                    const cd ref = kernel_isolated(z, lam);
                    err[k] = std::max(err[k], rel(whitehead_kernel(z, {hs[k], th, lam, kPi}), ref));
                }
            }
            INFO("lam=" << lam << " th=" << th << " err(500)=" << err[0] << " err(1000)=" << err[1]);
            CHECK(err[1] < 2e-5);
            CHECK(err[0] / err[1] > 3.8);
            CHECK(err[0] / err[1] < 4.2);
        }
    }
}

TEST_CASE("whitehead_kernel satisfies K' + i lambda K = V' and vanishes far upstream",
          "[cascade][whitehead]") {
    const WhiteheadInputs ins[] = {{1.0, 0.4, 2.0, 2.0},
                                   {0.2, deg(89), 3.0, 0.0},
                                   {1000.0, deg(89), 10.0, 2.5},
                                   {1000.0, deg(-60), 0.3, 1e-6},
                                   {0.3, deg(-75), 7.0, -0.4}};
    for (const WhiteheadInputs& in : ins) {
        for (double z : {-0.73, -0.31, 0.47, 0.91}) {
            const double eta = 2e-4;
            std::vector<double> pts = {z - 2 * eta, z - eta, z, z + eta, z + 2 * eta};
            std::vector<cd> k(5), v(5);
            whitehead_kernel(pts.data(), 5, in, k.data());
            for (int i = 0; i < 5; ++i) v[i] = whitehead_v(pts[i], in);
            auto d = [&](const std::vector<cd>& f) { return (f[0] - 8.0 * f[1] + 8.0 * f[3] - f[4]) / (12 * eta); };
            const cd res = d(k) + cd(0, in.reduced_frequency) * k[2] - d(v);
            const double scale = std::abs(d(v)) + in.reduced_frequency * std::abs(k[2]) + std::abs(k[2]) + 1.0;
            INFO("h=" << in.gap_chord << " th=" << in.stagger << " z=" << z << " residual=" << std::abs(res));
            CHECK(std::abs(res) < 1e-7 * scale);
        }
    }
    // K(z) -> 0 as z -> -inf (the bound vortex and its wake have no net circulation)
    CHECK(std::abs(whitehead_kernel(-40.0, {1.0, 0.4, 2.0, 2.0})) < 1e-14);
    CHECK(std::abs(whitehead_kernel(-30.0, {1.0, 0.4, 2.0, 0.0})) < 1e-14);
}

TEST_CASE("whitehead_kernel does not depend on where the upstream part is split off",
          "[cascade][whitehead]") {
    // A batch whose smallest z is below -1 starts the real-axis integration there, so the
    // upstream contour and the real-axis panels are different.
    const WhiteheadInputs ins[] = {{1.0, 0.4, 2.0, 2.0},          {0.2, deg(89), 10.0, 0.0},
                                   {1000.0, deg(89), 10.0, 2.5},  {1000.0, deg(-89), 0.05, 0.0},
                                   {0.2, deg(-89), 1.0, 1e-6},    {50.0, deg(45), 0.001, -3.0},
                                   {1000.0, 0.0, 0.01, kPi}};
    const std::vector<double> zs = {-1.0, -0.5, -1e-4, 2e-3, 0.3, 1.0};
    for (const WhiteheadInputs& in : ins) {
        std::vector<cd> a(zs.size());
        whitehead_kernel(zs.data(), int(zs.size()), in, a.data());
        for (double zfar : {-1.7, -3.3}) {
            std::vector<double> zb = zs;
            zb.push_back(zfar);
            std::vector<cd> b(zb.size());
            whitehead_kernel(zb.data(), int(zb.size()), in, b.data());
            for (std::size_t i = 0; i < zs.size(); ++i) {
                INFO("h=" << in.gap_chord << " th=" << in.stagger << " lam=" << in.reduced_frequency
                          << " sigma=" << in.ibpa << " z=" << zs[i] << " zfar=" << zfar);
                CHECK(rel(b[i], a[i], std::abs(whitehead_v(zs[i], in))) < 1e-13);
            }
        }
    }
}

TEST_CASE("whitehead_kernel is 2 pi periodic in sigma", "[cascade][whitehead]") {
    for (double sigma : {0.0, 0.8, -2.2, kPi}) {
        for (double z : {-0.7, 0.2}) {
            const WhiteheadInputs in{0.6, 0.5, 1.7, sigma};
            const cd k0 = whitehead_kernel(z, in);
            const cd v0 = whitehead_v(z, in);
            for (double shift : {2 * kPi, -2 * kPi, 4 * kPi}) {
                WhiteheadInputs in2 = in;
                in2.ibpa = sigma + shift;
                CHECK(rel(whitehead_kernel(z, in2), k0, 1.0) < 1e-13);
                CHECK(rel(whitehead_v(z, in2), v0, 1.0) < 1e-13);
            }
        }
    }
}

TEST_CASE("behaviour at sigma -> 0: V jumps by V(-inf), K is continuous for lambda > 0",
          "[cascade][whitehead]") {
    const double h = 1.0, th = 0.6;
    const cd e(std::cos(th), std::sin(th));
    for (double z : {-0.8, -0.1, 0.2, 0.9}) {
        const cd v0 = whitehead_v(z, {h, th, 1.3, 0.0});
        // for fixed z, sigma -> 0+ gives the unsubtracted formula: V^{0}(z) - e^{i th}/(2h);
        // sigma -> 0- gives V^{0}(z) - e^{-i th}/(2h)
        for (double d : {1e-6, 1e-8}) {
            CHECK(std::abs(whitehead_v(z, {h, th, 1.3, d}) - (v0 - e / (2 * h))) < 10 * d);
            CHECK(std::abs(whitehead_v(z, {h, th, 1.3, -d}) - (v0 - std::conj(e) / (2 * h))) < 10 * d);
        }
        for (double lam : {1.3, 0.05}) {
            const cd k0 = whitehead_kernel(z, {h, th, lam, 0.0});
            const double dp6 = std::abs(whitehead_kernel(z, {h, th, lam, 1e-6}) - k0);
            const double dm6 = std::abs(whitehead_kernel(z, {h, th, lam, -1e-6}) - k0);
            const double dp8 = std::abs(whitehead_kernel(z, {h, th, lam, 1e-8}) - k0);
            INFO("z=" << z << " lam=" << lam << " |dK|(1e-6)=" << dp6 << " (-1e-6)=" << dm6 << " (1e-8)=" << dp8);
            // K(sigma) - K(0) = O(sigma/lambda): linear approach
            CHECK(dp6 < 1e-6 * 10 / lam);
            CHECK(dm6 < 1e-6 * 10 / lam);
            CHECK(dp8 < 1e-8 * 10 / lam + 1e-14);
        }
    }
}

TEST_CASE("K(sigma) - K(0) for small sigma: the slow upstream mode", "[cascade][whitehead]") {
    // For 0 < |sigma| << 1 the row's field upstream contains the slowly decaying mode
    // c e^{alpha z}, c = -e^{+/- i theta}/(2h), alpha = |sigma| e^{+/- i theta}/h (sign of sigma).
    // Its kernel is c e^{alpha z} alpha/(i lambda + alpha), versus 0 for the constant c it
    // becomes at sigma = 0; hence K(sigma) - K(0) -> -|sigma| e^{+/- 2 i theta}/(2 i lambda h^2)
    // when |sigma| << lambda h << 1/h-scale effects (lambda small).
    for (double h : {0.2, 1.0, 3.0}) {
        for (double th : {0.6, -1.2}) {
            for (double s : {1e-6, -1e-6}) {
                const double lam = 1e-3;
                const cd pred = -std::abs(s) * std::exp(cd(0, 2 * th * (s > 0 ? 1 : -1))) / (cd(0, 2 * lam) * h * h);
                for (double z : {-0.8, -0.1, 0.2, 0.9}) {
                    const cd d = whitehead_kernel(z, {h, th, lam, s}) - whitehead_kernel(z, {h, th, lam, 0.0});
                    INFO("h=" << h << " th=" << th << " sigma=" << s << " z=" << z << " dK=" << d << " pred=" << pred);
                    CHECK(std::abs(d - pred) < 0.02 * std::abs(pred));
                }
            }
        }
    }
}

TEST_CASE("whitehead_kernel near z = 0: 1/(2 pi z) + D log|z| + smooth", "[cascade][whitehead]") {
    const WhiteheadInputs ins[] = {{1.0, 0.5, 1.0, 1.0}, {0.2, deg(89), 8.0, 0.0},
                                   {1000.0, deg(-40), 3.0, -1e-6}, {0.5, 0.0, 0.3, kPi}};
    for (const WhiteheadInputs& in : ins) {
        const double lam = in.reduced_frequency;
        auto R = [&](double z) {
            return whitehead_kernel(z, in) - 1.0 / (2 * kPi * z) -
                   whitehead_log_coefficient(z, in) * std::log(std::abs(z));
        };
        CHECK(whitehead_log_coefficient(0.3, in) == cd(0, -lam / (2 * kPi)) * std::exp(cd(0, -lam * 0.3)));
        // no jump at 0, and the centred difference converges (R is differentiable at 0)
        double prev_slope = 0.0;
        cd slope_ref;
        for (double e : {1e-2, 1e-3, 1e-4, 1e-5}) {
            const cd slope = (R(e) - R(-e)) / (2 * e);
            INFO("h=" << in.gap_chord << " eps=" << e << " slope=" << slope);
            CHECK(std::abs(R(e) - R(-e)) < 10 * e * (1 + lam));
            if (e == 1e-4) slope_ref = slope;
            if (e == 1e-5) CHECK(std::abs(slope - slope_ref) < 1e-4 * (1 + std::abs(slope)));
            prev_slope = std::abs(slope);
        }
        (void)prev_slope;
        // R converges (linearly) to a finite limit from each side: successive differences over
        // a decade shrink tenfold.  A wrong log coefficient would leave a log|z| divergence
        // (differences constant over each decade) that the symmetric checks above cannot see.
        for (double sgn : {1.0, -1.0}) {
            const cd d1 = R(sgn * 1e-4) - R(sgn * 1e-5), d2 = R(sgn * 1e-5) - R(sgn * 1e-6);
            INFO("h=" << in.gap_chord << " side=" << sgn << " d1=" << d1 << " d2=" << d2);
            CHECK(std::abs(d2) > 0.07 * std::abs(d1));
            CHECK(std::abs(d2) < 0.13 * std::abs(d1));
        }
        // one-sided limits agree with a quadratic through points on both sides
        const cd r1 = R(1e-4), r2 = R(2e-4), m1 = R(-1e-4), m2 = R(-2e-4);
        const cd from_right = 2.0 * r1 - r2, from_left = 2.0 * m1 - m2;  // linear extrapolation to 0
        CHECK(std::abs(from_right - from_left) < 1e-4 * (1 + std::abs(r1)));
    }
}

TEST_CASE("batch equals single-point evaluation, any order and duplicates", "[cascade][whitehead]") {
    const WhiteheadInputs in{0.7, -0.9, 2.5, 1.1};
    const std::vector<double> zs = {0.4, -0.9, 0.4, 1e-5, -1e-5, 0.999, -0.31, 0.4, -1.0, 0.05};
    std::vector<cd> out(zs.size());
    whitehead_kernel(zs.data(), int(zs.size()), in, out.data());
    for (std::size_t i = 0; i < zs.size(); ++i) {
        const cd single = whitehead_kernel(zs[i], in);
        CHECK(rel(out[i], single, std::abs(whitehead_v(zs[i], in))) < 1e-14);
    }
    CHECK(out[0] == out[2]);
    CHECK(out[0] == out[7]);
    whitehead_kernel(zs.data(), 0, in, out.data());  // n = 0 is a no-op
}

TEST_CASE("large batches (Chebyshev panels) equal single-point evaluation (Gauss-Legendre)",
          "[cascade][whitehead]") {
    const WhiteheadInputs ins[] = {{1.0, 0.5, 1.0, 1.0},           {0.2, deg(89), 10.0, 0.0},
                                   {0.2, deg(-89), 0.05, 1e-6},    {1000.0, deg(89), 10.0, 2.5},
                                   {1000.0, 0.0, 0.001, kPi},      {0.5, deg(75), 4.0, -2.0},
                                   {3.0, deg(-30), 7.0, -1e-6}};
    // collocation-like differences x'_i - x_j on the chord, as a solver would request
    std::vector<double> zs;
    const int np = 24;
    for (int i = 0; i < np; ++i)
        for (int j = 0; j < np; ++j)
            zs.push_back(0.5 * (std::cos(kPi * (j + 0.25) / np) - std::cos(kPi * (i + 0.5) / np)));
    for (const WhiteheadInputs& in : ins) {
        std::vector<cd> out(zs.size());
        whitehead_kernel(zs.data(), int(zs.size()), in, out.data());
        double worst = 0.0;
        for (std::size_t i = 0; i < zs.size(); i += 7) {
            const cd single = whitehead_kernel(zs[i], in);
            worst = std::max(worst, rel(out[i], single, std::abs(whitehead_v(zs[i], in))));
        }
        INFO("h=" << in.gap_chord << " th=" << in.stagger << " lam=" << in.reduced_frequency
                  << " sigma=" << in.ibpa << " worst=" << worst);
        CHECK(worst < 1e-13);
    }
}

TEST_CASE("whitehead: invalid inputs throw InvalidArgument", "[cascade][whitehead]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const WhiteheadInputs ok{1.0, 0.3, 1.0, 0.5};
    CHECK_THROWS_AS(whitehead_kernel(0.0, ok), InvalidArgument);
    CHECK_THROWS_AS(whitehead_v(0.0, ok), InvalidArgument);
    CHECK_THROWS_AS(whitehead_v(-0.0, ok), InvalidArgument);
    CHECK_THROWS_AS(whitehead_kernel(nan, ok), InvalidArgument);
    CHECK_THROWS_AS(whitehead_kernel(inf, ok), InvalidArgument);
    CHECK_THROWS_AS(whitehead_v(-inf, ok), InvalidArgument);
    CHECK_THROWS_AS(whitehead_log_coefficient(nan, ok), InvalidArgument);
    CHECK_NOTHROW(whitehead_log_coefficient(0.0, ok));
    auto bad = [&](double h, double th, double lam, double sig) {
        const WhiteheadInputs in{h, th, lam, sig};
        CHECK_THROWS_AS(whitehead_kernel(0.5, in), InvalidArgument);
        CHECK_THROWS_AS(whitehead_v(0.5, in), InvalidArgument);
        CHECK_THROWS_AS(whitehead_log_coefficient(0.5, in), InvalidArgument);
    };
    bad(0.0, 0.3, 1.0, 0.5);
    bad(-1.0, 0.3, 1.0, 0.5);
    bad(nan, 0.3, 1.0, 0.5);
    bad(inf, 0.3, 1.0, 0.5);
    bad(1.0, kPi / 2, 1.0, 0.5);
    bad(1.0, -2.0, 1.0, 0.5);
    bad(1.0, nan, 1.0, 0.5);
    bad(1.0, 0.3, -0.1, 0.5);
    bad(1.0, 0.3, nan, 0.5);
    bad(1.0, 0.3, inf, 0.5);
    bad(1.0, 0.3, 1.0, nan);
    bad(1.0, 0.3, 1.0, inf);
    const double zs[] = {0.1, 0.0, 0.3};
    cd out[3];
    CHECK_THROWS_AS(whitehead_kernel(zs, 3, ok, out), InvalidArgument);
    CHECK_THROWS_AS(whitehead_kernel(zs, -1, ok, out), InvalidArgument);
    CHECK_THROWS_AS(whitehead_kernel(nullptr, 2, ok, out), InvalidArgument);
    CHECK_THROWS_AS(whitehead_kernel(zs, 1, ok, nullptr), InvalidArgument);
    try {
        whitehead_v(0.5, {-1.0, 0.3, 1.0, 0.5});
    } catch (const InvalidArgument& e) {
        CHECK(std::string(e.what()).find("gap_chord") != std::string::npos);
    }
}
