// The N = 4 influence-coefficient matrix of Fig. 2.9 (theory text; its first row is also stored in
// tests/data/linsub_reference.json, "sc1_influence_n4_first_row") from the cascade solver.
#include <catch2/catch.hpp>

#include <turboflutter/cascade/linsub.hpp>
#include <turboflutter/rotor/fourier.hpp>
#include <turboflutter/rotor/influence.hpp>

#include <complex>

namespace tr = turboflutter::rotor;
namespace tc = turboflutter::cascade;
using cd = std::complex<double>;

TEST_CASE("SC1 torsion about midchord, N = 4: L matches Fig. 2.9 within 1e-4", "[rotor][influence][reference]") {
    // Fig. 2.9, printed to 5 significant digits (row 0; rows 1-3 are printed as its circulant shifts).
    const cd row0[4] = {{1.2838, -0.16633}, {0.16981, -0.019188}, {-0.046551, 0.02063}, {-0.69187, 0.08951}};
    // Definition stored with the data: l_n = C_M_theta about midchord at sigma_n = 2 pi n / N
    // = 2 x LINSUB moment-due-to-pitch with pitch and moment about x = 0.5; L = E diag(l) E^*.
    const int n = 4;
    Eigen::VectorXcd l(n);
    for (int w = 0; w < n; ++w) {
        tc::CascadeParams p;
        p.gap_chord = 0.75;
        p.stagger = 55.0 * M_PI / 180.0;
        p.mach = 0.18;
        p.reduced_frequency = 0.244;
        p.pitch_axis = 0.5;
        p.ibpa = tr::ibpa(w, n);
        l(w) = 2.0 * tc::linsub(p).coefficients(1, 1);
    }
    const Eigen::MatrixXcd L = tr::influence_coefficients(l);
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
            const cd expected = row0[(k - j + n) % n];  // Fig. 2.9: row j is row 0 shifted right by j
            INFO("L(" << j << ", " << k << ") = " << L(j, k) << ", Fig. 2.9: " << expected);
            CHECK(std::abs(L(j, k) - expected) < 1e-4);
        }
}
