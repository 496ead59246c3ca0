// Mixed-radix FFT over the blade index (Eigen's unsupported FFT module, kissfft backend).
#include "rotor/fft.hpp"

#include <unsupported/Eigen/FFT>

#include <vector>

namespace turboflutter::rotor::detail {

Eigen::MatrixXcd dft_blocks(const Eigen::Ref<const Eigen::MatrixXcd>& x, int n_blades, int sign) {
    const Eigen::Index n = n_blades;
    const Eigen::Index g_count = x.rows() / n;
    Eigen::MatrixXcd y(x.rows(), x.cols());
    if (n == 1) {
        y = x;
        return y;
    }
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> in(static_cast<std::size_t>(n)), out(static_cast<std::size_t>(n));
    for (Eigen::Index c = 0; c < x.cols(); ++c)
        for (Eigen::Index g = 0; g < g_count; ++g) {
            // exp(+i..) transform as the conjugate of the exp(-i..) transform of the conjugate.
            for (Eigen::Index k = 0; k < n; ++k) {
                const std::complex<double> v = x(k * g_count + g, c);
                in[static_cast<std::size_t>(k)] = sign > 0 ? std::conj(v) : v;
            }
            fft.fwd(out.data(), in.data(), n);
            for (Eigen::Index k = 0; k < n; ++k) {
                const std::complex<double> v = out[static_cast<std::size_t>(k)];
                y(k * g_count + g, c) = sign > 0 ? std::conj(v) : v;
            }
        }
    return y;
}

}  // namespace turboflutter::rotor::detail
