#pragma once
// Sparse LU of the mistuned forced-response system (private to src/forced): UMFPACK through
// Eigen's UmfPackSupport when the library is built with SuiteSparse, otherwise unavailable
// (the dense path serves; ForcedOptions::validate rejects solver = Sparse).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <memory>

namespace turboflutter::forced::detail {

using SparseMatrix = Eigen::SparseMatrix<std::complex<double>>;

/// True when this build links UMFPACK.
bool sparse_available();

/// Factorises matrices of one sparsity pattern: the symbolic analysis is done at the first
/// solve and reused while the pattern (sizes and non-zero count) stays the same.
class SparseLu {
public:
    SparseLu();
    ~SparseLu();
    SparseLu(const SparseLu&) = delete;
    SparseLu& operator=(const SparseLu&) = delete;
    /// Solve z q = f; throws std::runtime_error when the factorisation fails (singular z).
    Eigen::VectorXcd solve(const SparseMatrix& z, const Eigen::VectorXcd& f);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace turboflutter::forced::detail
