/// \file damping.cpp
/// Work per cycle and aerodynamic damping on the flat-plate cascade (solver + work.cpp).

#include "turboflutter/energy/damping.hpp"

#include "core/parallel.hpp"
#include "turboflutter/core/error.hpp"

#include <algorithm>
#include <exception>
#include <string>
#include <thread>
#include <vector>

namespace turboflutter::energy {

namespace {

using detail::require;

void check_threads(int threads) {
    require(threads >= 1 && threads <= 256, "threads", "in [1, 256]", static_cast<double>(threads));
}

/// Run body(i) for i in [0, n) on up to `threads` threads (src/core/parallel.hpp).
template <class Body>
void parallel_for(Eigen::Index n, int threads, Body body) {
    turboflutter::detail::parallel_for(static_cast<std::size_t>(n), threads,
                                       [&](std::size_t i) { body(static_cast<Eigen::Index>(i)); });
}

double pick(const Eigen::ArrayXd& a, Eigen::Index i) { return a.size() == 1 ? a(0) : a(i); }
cdouble pick(const Eigen::Ref<const Eigen::ArrayXcd>& a, Eigen::Index i) { return a.size() == 1 ? a(0) : a(i); }

void check_length(Eigen::Index len, Eigen::Index n, const std::string& name) {
    if (len != n && len != 1) {
        throw InvalidArgument(name + " must have length " + std::to_string(n) + " or 1, got " +
                              std::to_string(len));
    }
}

double damping_from_matrix(const cascade::Coeff5& c, double lambda, Mode mode, double pitch_axis) {
    return aerodynamic_damping(c, lambda, mode, pitch_axis, pitch_axis);
}

}  // namespace

double aerodynamic_damping(const cascade::CascadeParams& params, Mode mode) {
    params.validate();
    const cascade::CascadeResult r = cascade::linsub(params);
    return damping_from_matrix(r.coefficients, params.reduced_frequency, mode, params.pitch_axis);
}

double work_per_cycle(const cascade::CascadeParams& params, cdouble plunge, cdouble pitch) {
    params.validate();
    Motion motion;
    motion.plunge = plunge;
    motion.pitch = pitch;
    motion.pitch_axis = params.pitch_axis;
    motion.validate();
    const cascade::CascadeResult r = cascade::linsub(params);
    return work_per_cycle(r.coefficients, params.reduced_frequency, motion, params.pitch_axis);
}

Eigen::Index CascadeSweep::size() const {
    const Eigen::Index lens[] = {gap_chord.size(), stagger.size(), mach.size(),
                                 reduced_frequency.size(), ibpa.size(), pitch_axis.size()};
    const char* names[] = {"gap_chord", "stagger", "mach", "reduced_frequency", "ibpa", "pitch_axis"};
    Eigen::Index n = 0;
    for (int k = 0; k < 6; ++k) {
        if (lens[k] == 0) throw InvalidArgument(std::string(names[k]) + " must not be empty, got length 0");
        n = std::max(n, lens[k]);
    }
    for (int k = 0; k < 6; ++k) check_length(lens[k], n, names[k]);
    return n;
}

cascade::CascadeParams CascadeSweep::at(Eigen::Index i) const {
    cascade::CascadeParams p;
    p.gap_chord = pick(gap_chord, i);
    p.stagger = pick(stagger, i);
    p.mach = pick(mach, i);
    p.reduced_frequency = pick(reduced_frequency, i);
    p.ibpa = pick(ibpa, i);
    p.pitch_axis = pick(pitch_axis, i);
    p.n_points = n_points;
    p.kernel = kernel;
    return p;
}

void CascadeSweep::validate() const {
    const Eigen::Index n = size();
    for (Eigen::Index i = 0; i < n; ++i) {
        try {
            at(i).validate();
        } catch (const InvalidArgument& e) {
            if (n == 1) throw;
            throw InvalidArgument(e, "", " (at point " + std::to_string(i) + ")");
        }
    }
}

Eigen::ArrayXd aerodynamic_damping(const CascadeSweep& sweep, Mode mode, int threads) {
    check_threads(threads);
    sweep.validate();
    const Eigen::Index n = sweep.size();
    Eigen::ArrayXd out(n);
    if (sweep.gap_chord.size() == 1 && sweep.stagger.size() == 1 && sweep.mach.size() == 1 &&
        sweep.reduced_frequency.size() == 1 && sweep.pitch_axis.size() == 1 && sweep.ibpa.size() == n &&
        static_cast<std::size_t>(n) >= cascade::kSweepTableMin) {
        // a damping curve over IBPA: one cascade sweep (the kernel tails tabulated once)
        const cascade::CascadeParams base = sweep.at(0);
        const std::vector<double> ibpa(sweep.ibpa.data(), sweep.ibpa.data() + n);
        const std::vector<cascade::CascadeResult> res = cascade::linsub_ibpa_sweep(base, ibpa, threads);
        for (Eigen::Index i = 0; i < n; ++i)
            out(i) = damping_from_matrix(res[static_cast<std::size_t>(i)].coefficients, base.reduced_frequency, mode,
                                         base.pitch_axis);
        return out;
    }
    parallel_for(n, threads, [&](Eigen::Index i) {
        const cascade::CascadeParams p = sweep.at(i);
        const cascade::CascadeResult r = cascade::linsub(p);
        out(i) = damping_from_matrix(r.coefficients, p.reduced_frequency, mode, p.pitch_axis);
    });
    return out;
}

Eigen::ArrayXd work_per_cycle(const CascadeSweep& sweep, const Eigen::Ref<const Eigen::ArrayXcd>& plunge,
                              const Eigen::Ref<const Eigen::ArrayXcd>& pitch, int threads) {
    check_threads(threads);
    sweep.validate();
    const Eigen::Index n = sweep.size();
    if (plunge.size() == 0) throw InvalidArgument("plunge must not be empty, got length 0");
    if (pitch.size() == 0) throw InvalidArgument("pitch must not be empty, got length 0");
    check_length(plunge.size(), n, "plunge");
    check_length(pitch.size(), n, "pitch");
    for (Eigen::Index i = 0; i < plunge.size(); ++i) {
        Motion m;
        m.plunge = plunge(i);
        m.validate();
    }
    for (Eigen::Index i = 0; i < pitch.size(); ++i) {
        Motion m;
        m.pitch = pitch(i);
        m.validate();
    }
    Eigen::ArrayXd out(n);
    parallel_for(n, threads, [&](Eigen::Index i) {
        const cascade::CascadeParams p = sweep.at(i);
        Motion m;
        m.plunge = pick(plunge, i);
        m.pitch = pick(pitch, i);
        m.pitch_axis = p.pitch_axis;
        const cdouble y = m.plunge;
        const cdouble th = m.pitch;
        if (y == 0.0 && th == 0.0) {
            out(i) = 0.0;  // no motion, no work: skip the solve
            return;
        }
        const cascade::CascadeResult r = cascade::linsub(p);
        out(i) = work_per_cycle(r.coefficients, p.reduced_frequency, m, p.pitch_axis);
    });
    return out;
}

Eigen::ArrayXd damping_vs_ibpa(const cascade::CascadeParams& base, const Eigen::Ref<const Eigen::ArrayXd>& ibpa,
                               Mode mode, int threads) {
    if (ibpa.size() == 0) throw InvalidArgument("ibpa must not be empty, got length 0");
    CascadeSweep s;
    s.gap_chord = Eigen::ArrayXd::Constant(1, base.gap_chord);
    s.stagger = Eigen::ArrayXd::Constant(1, base.stagger);
    s.mach = Eigen::ArrayXd::Constant(1, base.mach);
    s.reduced_frequency = Eigen::ArrayXd::Constant(1, base.reduced_frequency);
    s.ibpa = ibpa;
    s.pitch_axis = Eigen::ArrayXd::Constant(1, base.pitch_axis);
    s.n_points = base.n_points;
    s.kernel = base.kernel;
    return aerodynamic_damping(s, mode, threads);
}

Eigen::ArrayXd damping_vs_frequency(const cascade::CascadeParams& base,
                                    const Eigen::Ref<const Eigen::ArrayXd>& reduced_frequency, Mode mode,
                                    int threads) {
    if (reduced_frequency.size() == 0) throw InvalidArgument("reduced_frequency must not be empty, got length 0");
    CascadeSweep s;
    s.gap_chord = Eigen::ArrayXd::Constant(1, base.gap_chord);
    s.stagger = Eigen::ArrayXd::Constant(1, base.stagger);
    s.mach = Eigen::ArrayXd::Constant(1, base.mach);
    s.reduced_frequency = reduced_frequency;
    s.ibpa = Eigen::ArrayXd::Constant(1, base.ibpa);
    s.pitch_axis = Eigen::ArrayXd::Constant(1, base.pitch_axis);
    s.n_points = base.n_points;
    s.kernel = base.kernel;
    return aerodynamic_damping(s, mode, threads);
}

Eigen::MatrixXd damping_grid(const cascade::CascadeParams& base, const Eigen::Ref<const Eigen::ArrayXd>& ibpa,
                             const Eigen::Ref<const Eigen::ArrayXd>& reduced_frequency, Mode mode, int threads) {
    check_threads(threads);
    if (ibpa.size() == 0) throw InvalidArgument("ibpa must not be empty, got length 0");
    if (reduced_frequency.size() == 0) throw InvalidArgument("reduced_frequency must not be empty, got length 0");
    const std::vector<double> s(ibpa.data(), ibpa.data() + ibpa.size());
    const std::vector<double> l(reduced_frequency.data(), reduced_frequency.data() + reduced_frequency.size());
    const std::vector<cascade::Coeff5> mats = cascade::linsub_grid(base, s, l, threads);
    const Eigen::Index ns = ibpa.size();
    const Eigen::Index nl = reduced_frequency.size();
    Eigen::MatrixXd out(ns, nl);
    for (Eigen::Index i = 0; i < ns; ++i) {
        for (Eigen::Index j = 0; j < nl; ++j) {
            out(i, j) = damping_from_matrix(mats[static_cast<size_t>(i * nl + j)], l[static_cast<size_t>(j)], mode,
                                            base.pitch_axis);
        }
    }
    return out;
}

}  // namespace turboflutter::energy
