#include "turboflutter/rotor/influence.hpp"

#include "rotor/checks.hpp"
#include "rotor/fft.hpp"

namespace turboflutter::rotor {

namespace {

int n_from_stacked(const Eigen::Ref<const Eigen::MatrixXcd>& l, const char* name) {
    if (l.cols() < 1 || l.rows() < l.cols() || l.rows() % l.cols() != 0)
        throw InvalidArgument(std::string(name) +
                              " must be stacked G x G blocks, an (N*G) x G matrix with N >= 1, G >= 1, got " +
                              detail::shape(l.rows(), l.cols()));
    detail::require_finite(l, name);
    const Eigen::Index n = l.rows() / l.cols();
    detail::require_n_blades(static_cast<int>(n), "N = rows / cols");
    return static_cast<int>(n);
}

// Mean of the N blocks on each block-diagonal K of L (block (K + k mod N, k)).
Eigen::MatrixXcd mean_diagonals(const Eigen::Ref<const Eigen::MatrixXcd>& L, int n, Eigen::Index g) {
    Eigen::MatrixXcd m = Eigen::MatrixXcd::Zero(Eigen::Index(n) * g, g);
    for (int k = 0; k < n; ++k)
        for (int K = 0; K < n; ++K)
            m.middleRows(Eigen::Index(K) * g, g) += L.block(Eigen::Index((K + k) % n) * g, Eigen::Index(k) * g, g, g);
    return m / double(n);
}

int check_square(const Eigen::Ref<const Eigen::MatrixXcd>& L, int n_blades) {
    detail::require_square(L, "L");
    const int g = detail::dofs_from_rows(L.rows(), n_blades, "L");
    detail::require_finite(L, "L");
    return g;
}

}  // namespace

Eigen::MatrixXcd influence_blocks(const Eigen::Ref<const Eigen::MatrixXcd>& l) {
    const int n = n_from_stacked(l, "l");
    return detail::dft_blocks(l, n, +1) / double(n);
}

Eigen::MatrixXcd circulant_from_blocks(const Eigen::Ref<const Eigen::MatrixXcd>& blocks) {
    const int n = n_from_stacked(blocks, "blocks");
    const Eigen::Index g = blocks.cols();
    Eigen::MatrixXcd L(Eigen::Index(n) * g, Eigen::Index(n) * g);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            L.block(Eigen::Index(j) * g, Eigen::Index(k) * g, g, g) =
                blocks.middleRows(Eigen::Index((j - k + n) % n) * g, g);
    return L;
}

Eigen::MatrixXcd influence_coefficients(const Eigen::Ref<const Eigen::MatrixXcd>& l) {
    return circulant_from_blocks(influence_blocks(l));
}

Eigen::MatrixXcd travelling_wave_coefficients(const Eigen::Ref<const Eigen::MatrixXcd>& L, int n_blades) {
    const int g = check_square(L, n_blades);
    return detail::dft_blocks(mean_diagonals(L, n_blades, g), n_blades, -1);
}

double circulant_deviation(const Eigen::Ref<const Eigen::MatrixXcd>& L, int n_blades) {
    const int g = check_square(L, n_blades);
    const double norm = L.norm();
    if (norm == 0.0) return 0.0;
    const Eigen::MatrixXcd c = circulant_from_blocks(mean_diagonals(L, n_blades, g));
    return (L - c).norm() / norm;
}

}  // namespace turboflutter::rotor
