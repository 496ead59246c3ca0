#include "sparse_solve.hpp"

#include <stdexcept>

#ifdef TURBOFLUTTER_HAVE_SUITESPARSE
#include <Eigen/UmfPackSupport>
#endif

namespace turboflutter::forced::detail {

#ifdef TURBOFLUTTER_HAVE_SUITESPARSE
bool sparse_available() { return true; }

struct SparseLu::Impl {
    Eigen::UmfPackLU<SparseMatrix> lu;
    Eigen::Index rows = -1, nnz = -1;
};

Eigen::VectorXcd SparseLu::solve(const SparseMatrix& z, const Eigen::VectorXcd& f) {
    Impl& s = *impl_;
    if (z.rows() != s.rows || z.nonZeros() != s.nnz) {
        s.lu.analyzePattern(z);
        s.rows = z.rows();
        s.nnz = z.nonZeros();
    }
    s.lu.factorize(z);
    if (s.lu.info() != Eigen::Success) {
        s.rows = -1;
        throw std::runtime_error("forced response: UMFPACK factorisation failed (singular system)");
    }
    Eigen::VectorXcd q = s.lu.solve(f);
    if (s.lu.info() != Eigen::Success) throw std::runtime_error("forced response: UMFPACK solve failed");
    return q;
}
#else
bool sparse_available() { return false; }

struct SparseLu::Impl {};

Eigen::VectorXcd SparseLu::solve(const SparseMatrix&, const Eigen::VectorXcd&) {
    throw std::runtime_error("forced response: built without SuiteSparse, no sparse solver");
}
#endif

SparseLu::SparseLu() : impl_(new Impl) {}
SparseLu::~SparseLu() = default;

}  // namespace turboflutter::forced::detail
