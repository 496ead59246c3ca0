// Tuned and alternately mistuned 24-blade torsion rotor (theory, Table 2.1 and Fig. 2.13):
// aerodynamics frozen at the blade's reduced frequency, eigenvalues in the complex plane with their
// centroid and its first-order prediction from the single-blade term L_0 (eq. 2.81-2.86).
//
// Moment per unit span about midchord, consistent LINSUB scaling: m = rho U^2 c^2 C[1,1] alpha, with
// C[1,1] LINSUB's moment-due-to-pitch (pitch and moment about x = 0.5).  See the note in
// shared/reference/README.md: with this normalisation the outcome stated in the theory text for this
// example (tuned rotor flutters, 10 % alternate mistuning stabilises it) is not a reliable check; the
// program prints what this rotor does.
//
// Usage: example_05_mistuned_rotor [output.png | output-directory]   (default: ./05_mistuned_rotor.png)
#include <turboflutter/cascade.hpp>
#include <turboflutter/rotor.hpp>

#include "02_png_plot.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace tr = turboflutter::rotor;
namespace tc = turboflutter::cascade;
using cd = std::complex<double>;

int main(int argc, char** argv) {
    // Table 2.1
    const int n_blades = 24;
    const double mach = 0.7, stagger = 45.0 * M_PI / 180.0, gap_chord = 1.0;
    const double speed = 232.0, rho = 1.0, chord = 0.1, span = 1.0, axis = 0.5;
    const double inertia = 0.01, stiffness = 3364.0;
    const double omega = std::sqrt(stiffness / inertia);  // 580 rad/s
    const double lambda = omega * chord / speed;          // frozen reduced frequency, 0.25

    // Travelling-wave aerodynamic stiffness l(sigma_n) [N m / rad per unit span x span].
    tc::CascadeParams p;
    p.gap_chord = gap_chord;
    p.stagger = stagger;
    p.mach = mach;
    p.reduced_frequency = lambda;
    p.pitch_axis = axis;
    const double q = rho * speed * speed * chord * chord * span;
    Eigen::VectorXcd l(n_blades);
    for (int n = 0; n < n_blades; ++n) {
        p.ibpa = tr::ibpa(n, n_blades);
        l(n) = q * tc::linsub(p).coefficients(1, 1);
    }
    const Eigen::MatrixXcd A = tr::influence_coefficients(l);  // N x N circulant
    const cd L0 = tr::influence_blocks(l)(0, 0);              // single-blade self term

    std::printf("24-blade torsion rotor (Table 2.1): w = %.1f rad/s, lambda = %.4f, rho U^2 c^2 = %.2f N m\n", omega,
                lambda, q);
    std::printf("self term L_0 = %.4f %+.4fi N m/rad: Im L_0 %s 0 -> single blade %s\n", L0.real(), L0.imag(),
                L0.imag() > 0 ? ">" : "<", L0.imag() > 0 ? "self-excited" : "self-damped");
    std::printf("\n%8s %12s %9s %24s %24s\n", "eps", "max Re s", "unstable", "centroid", "predicted (eq. 2.85-86)");

    const double eps_values[] = {0.0, -0.02, -0.05, -0.10};
    const example_png::Rgb colors[] = {{31, 119, 180}, {44, 160, 44}, {255, 127, 14}, {214, 39, 40}};
    struct Case {
        Eigen::VectorXcd s;
        cd centroid, predicted;
    };
    std::vector<Case> cases;
    const Eigen::MatrixXd M = tr::block_diagonal(Eigen::MatrixXd::Constant(1, 1, inertia), n_blades);
    for (double eps : eps_values) {
        const Eigen::VectorXd pattern = tr::alternate_mistuning(n_blades, eps);  // 0, eps, 0, eps, ...
        const Eigen::MatrixXd K = tr::block_diagonal(tr::mistune(Eigen::MatrixXd::Constant(1, 1, stiffness), pattern));
        const tr::FrozenResult r = tr::frozen_eigenvalues(M, K, A);
        const cd centroid = tr::eigenvalue_centroid(r.s, n_blades)(0);
        const tr::CentroidPrediction pred =
            tr::predict_centroid(Eigen::MatrixXd::Constant(1, 1, inertia), Eigen::MatrixXd::Constant(1, 1, stiffness),
                                 Eigen::MatrixXcd::Constant(1, 1, L0), pattern.mean(), tr::MistuningKind::Stiffness);
        const int unstable = static_cast<int>((r.s.real().array() > 0.0).count());
        std::printf("%8.2f %12.4f %6d/%2d   %9.4f %+10.3fi   %9.4f %+10.3fi\n", eps, r.s.real().maxCoeff(), unstable,
                    n_blades, centroid.real(), centroid.imag(), pred.centroid(0).real(), pred.centroid(0).imag());
        cases.push_back({r.s, centroid, pred.centroid(0)});
    }
    std::printf("\ntuned rotor %s; 10 %% alternate mistuning %s\n",
                cases[0].s.real().maxCoeff() > 0 ? "flutters" : "is stable",
                cases[3].s.real().maxCoeff() > 0 ? "still flutters" : "is stable");
    std::printf("(to first order the real part of the centroid stays at Im L_0 / (2 I w) = %.4f 1/s whatever the mistuning)\n",
                L0.imag() / (2.0 * inertia * omega));

    // Plot: Im s against Re s, centroids as crosses (measured) and squares (predicted).
    double x0 = 0, x1 = 0, y0 = 1e300, y1 = -1e300;
    for (const Case& c : cases)
        for (Eigen::Index k = 0; k < c.s.size(); ++k) {
            x0 = std::min(x0, c.s(k).real());
            x1 = std::max(x1, c.s(k).real());
            y0 = std::min(y0, c.s(k).imag());
            y1 = std::max(y1, c.s(k).imag());
        }
    const double px = 0.08 * (x1 - x0), py = 0.08 * (y1 - y0);
    x0 -= px, x1 += px, y0 -= py, y1 += py;
    const int w = 900, h = 620, left = 100, right = w - 30, top = 60, bottom = h - 130;
    example_png::Canvas c(w, h);
    auto X = [&](double v) { return left + (v - x0) / (x1 - x0) * (right - left); };
    auto Y = [&](double v) { return bottom - (v - y0) / (y1 - y0) * (bottom - top); };
    c.fill(static_cast<int>(X(0.0)), top, right, bottom, {250, 230, 230});  // Re s > 0: unstable
    using Plot = example_png::CurvePlot;
    const double xs = Plot::nice_step((x1 - x0) / 6.0), ys = Plot::nice_step((y1 - y0) / 6.0);
    for (double v = std::ceil(x0 / xs) * xs; v <= x1; v += xs) {
        c.line(X(v), top, X(v), bottom, {215, 215, 215});
        const std::string s = Plot::fmt(std::abs(v) < 1e-12 ? 0.0 : v, xs);
        c.text(static_cast<int>(X(v)) - example_png::Canvas::text_width(s, 2) / 2, bottom + 8, s, {0, 0, 0}, 2);
    }
    for (double v = std::ceil(y0 / ys) * ys; v <= y1; v += ys) {
        c.line(left, Y(v), right, Y(v), {215, 215, 215});
        const std::string s = Plot::fmt(v, ys);
        c.text(left - 8 - example_png::Canvas::text_width(s, 2), static_cast<int>(Y(v)) - 7, s, {0, 0, 0}, 2);
    }
    c.line(X(0.0), top, X(0.0), bottom, {0, 0, 0}, 2);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto col = colors[i];
        for (Eigen::Index k = 0; k < cases[i].s.size(); ++k) {
            const int xx = static_cast<int>(X(cases[i].s(k).real())), yy = static_cast<int>(Y(cases[i].s(k).imag()));
            c.fill(xx - 3, yy - 3, xx + 3, yy + 3, col);
        }
        const double cx = X(cases[i].centroid.real()), cy = Y(cases[i].centroid.imag());
        c.line(cx - 10, cy - 10, cx + 10, cy + 10, col, 3);
        c.line(cx - 10, cy + 10, cx + 10, cy - 10, col, 3);
        const double qx = X(cases[i].predicted.real()), qy = Y(cases[i].predicted.imag());
        c.line(qx - 8, qy - 8, qx + 8, qy - 8, col, 2);
        c.line(qx - 8, qy + 8, qx + 8, qy + 8, col, 2);
        c.line(qx - 8, qy - 8, qx - 8, qy + 8, col, 2);
        c.line(qx + 8, qy - 8, qx + 8, qy + 8, col, 2);
        char label[64];
        std::snprintf(label, sizeof label, "EPS = %.2f", eps_values[i]);
        c.fill(left + 10 + 200 * static_cast<int>(i), h - 64, left + 22 + 200 * static_cast<int>(i), h - 52, col);
        c.text(left + 30 + 200 * static_cast<int>(i), h - 64, label, {0, 0, 0}, 2);
    }
    c.line(left, top, right, top, {0, 0, 0});
    c.line(left, bottom, right, bottom, {0, 0, 0});
    c.line(left, top, left, bottom, {0, 0, 0});
    c.line(right, top, right, bottom, {0, 0, 0});
    const std::string title = "24-BLADE ROTOR, ALTERNATE STIFFNESS MISTUNING";
    c.text((w - example_png::Canvas::text_width(title, 2)) / 2, 14, title, {0, 0, 0}, 2);
    c.text((left + right - example_png::Canvas::text_width("RE S [1/S]", 2)) / 2, bottom + 34, "RE S [1/S]", {0, 0, 0}, 2);
    c.text(8, top - 24, "IM S [RAD/S]", {0, 0, 0}, 2);
    c.text(left + 10, h - 34, "X: CENTROID   SQUARE: FIRST-ORDER PREDICTION   SHADED: UNSTABLE", {0, 0, 0}, 2);
    const std::string path = example_png::output_path(argc, argv, "05_mistuned_rotor.png");
    if (!c.write_png(path)) {
        std::fprintf(stderr, "cannot write %s\n", path.c_str());
        return 1;
    }
    std::printf("plot: %s\n", path.c_str());
    return 0;
}
