// Bit-level fingerprint of the cascade solver (a refactoring check, not a timing).
//
//   cascade_fingerprint OUT.bin [n_cases=2000] [n_sweeps=16] [skip=I,J,...]
//
// Solves `n_cases` seeded random cascades with the distribution of the random-cascade helper of
// tests/cpp/cascade/linsub.test.cpp (s/c in [0.4, 3], stagger in [-70, 70] deg, M in [0, 0.95],
// lambda in [0, 5], IBPA in [-180, 180] deg, drawn in that order from std::mt19937 seeded 20261220),
// every third case with an explicit n_points in [2, 13] (direct fills) and every fifth with
// series_tol = 1e-9 (loosened tails), then `n_sweeps` IBPA sweeps of kSweepTableMin + 4 IBPAs
// (sweep-table path).  For each case it writes the raw bytes of the 5x5 coefficient matrix,
// series_terms and n_points to OUT.bin (or, for a refused input, the bytes of the
// error message), and prints a 64-bit FNV-1a hash of the file and a `solution` hash of the
// coefficients, n_points and error messages alone (series_terms left out: a work count; records numbered from 0 in the order written, those listed in `skip` left out of
// the solution hash: records a later, documented fix changed on purpose).  Two builds are bit-identical on this sample when their OUT.bin files compare
// equal (cmp).  The ctest `cascade_fingerprint` compares the solution hash with the one of the
// pre-split solver recorded in tests/data/cascade_fingerprint.txt (how it was made: tests/data/README.md).
#include <turboflutter/cascade/linsub.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

namespace tc = turboflutter::cascade;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Writer {
    std::ofstream out;
    std::uint64_t h = 1469598103934665603ull;   // FNV-1a of the file
    std::uint64_t hs = 1469598103934665603ull;  // FNV-1a of the solution bytes only
    std::vector<long> skip;                     // records left out of hs
    long record = 0;
    static void fnv(std::uint64_t& hash, const void* p, std::size_t n) {
        const auto* c = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) hash = (hash ^ c[i]) * 1099511628211ull;
    }
    void bytes(const void* p, std::size_t n, bool solution) {
        out.write(static_cast<const char*>(p), static_cast<std::streamsize>(n));
        fnv(h, p, n);
        if (solution && std::find(skip.begin(), skip.end(), record) == skip.end()) fnv(hs, p, n);
    }
    void result(const tc::CascadeResult& r) {
        bytes(r.coefficients.data(), sizeof(tc::cdouble) * 25, true);
        bytes(&r.series_terms, sizeof r.series_terms, false);
        bytes(&r.n_points, sizeof r.n_points, true);
        ++record;
    }
    void error(const std::exception& e) {
        const std::string m = std::string("error: ") + e.what();
        bytes(m.data(), m.size(), true);
        ++record;
    }
};

// the draws of random_cascade(rng, 70, 0.95, 0, 5) in tests/cpp/cascade/linsub.test.cpp
tc::CascadeParams random_cascade(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    tc::CascadeParams p;
    p.gap_chord = 0.4 + 2.6 * u(rng);
    p.stagger = (-70.0 + 140.0 * u(rng)) * kDeg;
    p.mach = 0.95 * u(rng);
    p.reduced_frequency = 5.0 * u(rng);
    p.ibpa = (-180.0 + 360.0 * u(rng)) * kDeg;
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUT.bin [n_cases=2000] [n_sweeps=16]\n", argv[0]);
        return 2;
    }
    const int n_cases = argc > 2 ? std::atoi(argv[2]) : 2000;
    const int n_sweeps = argc > 3 ? std::atoi(argv[3]) : 16;
    Writer w;
    if (argc > 4)
        for (const char* c = argv[4]; *c != '\0';) {
            char* end = nullptr;
            w.skip.push_back(std::strtol(c, &end, 10));
            c = *end == ',' ? end + 1 : end;
            if (end == c && *c != '\0') break;
        }
    w.out.open(argv[1], std::ios::binary);
    if (!w.out) {
        std::fprintf(stderr, "cannot open %s\n", argv[1]);
        return 2;
    }
    std::mt19937 rng(20261220u);
    int refused = 0;
    for (int i = 0; i < n_cases; ++i) {
        tc::CascadeParams p = random_cascade(rng);
        if (i % 3 == 1) p.n_points = 2 + static_cast<int>(rng() % 12u);
        if (i % 5 == 2) p.series_tol = 1e-9;
        try {
            w.result(tc::linsub(p));
        } catch (const std::exception& e) {
            w.error(e);
            ++refused;
        }
    }
    for (int k = 0; k < n_sweeps; ++k) {
        tc::CascadeParams p = random_cascade(rng);
        std::vector<double> ibpa;
        const std::size_t n = tc::kSweepTableMin + 4;
        for (std::size_t i = 0; i < n; ++i) ibpa.push_back((-179.0 + 358.0 * (i + 0.5) / n) * kDeg);
        try {
            for (const auto& r : tc::linsub_ibpa_sweep(p, ibpa, 1)) w.result(r);
        } catch (const std::exception& e) {
            w.error(e);
            ++refused;
        }
    }
    w.out.close();
    std::printf("cases %d, sweeps %d, refused %d, fnv1a64 %016llx, solution %016llx\n", n_cases, n_sweeps,
                refused, static_cast<unsigned long long>(w.h), static_cast<unsigned long long>(w.hs));
    return 0;
}
