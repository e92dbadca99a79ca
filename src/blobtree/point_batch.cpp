// The batch's loops are written without branches (clamps as selects, "zero outside the
// support" as a mask) so that they vectorise. This file is compiled with -fno-trapping-math
// (CMakeLists.txt), without which GCC keeps floating-point comparisons out of vector code, and
// for AVX-512 and AVX2 beside the baseline, chosen when the process starts (target_clones):
// eight or four points per instruction where the CPU has them.
#include "blobtex/blobtree/point_batch.h"

namespace blobtex {

namespace {

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define BLOBTEX_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define BLOBTEX_VECTOR_CLONES
#endif

BLOBTEX_VECTOR_CLONES
void Transpose(const double* __restrict xyz, size_t n, double* __restrict x, double* __restrict y,
               double* __restrict z) noexcept {
    for (size_t i = 0; i < n; ++i) {
        x[i] = xyz[3 * i];
        y[i] = xyz[3 * i + 1];
        z[i] = xyz[3 * i + 2];
    }
}

BLOBTEX_VECTOR_CLONES
void Range(const double* __restrict v, size_t n, double* lo, double* hi) noexcept {
    double a = v[0], b = v[0];
    for (size_t i = 1; i < n; ++i) {
        a = v[i] < a ? v[i] : a;
        b = v[i] > b ? v[i] : b;
    }
    *lo = a, *hi = b;
}

// c·f of the capsule at each point, added to out[i] or (Assign) written there.
template <bool Assign>
[[gnu::always_inline]] inline void CapsuleValues(const CapsuleTerm& c, const double* __restrict x,
                                                 const double* __restrict y,
                                                 const double* __restrict z, size_t n,
                                                 double* __restrict out) noexcept {
    const double ax = c.a.x, ay = c.a.y, az = c.a.z, bx = c.ab.x, by = c.ab.y, bz = c.ab.z;
    const double inv = c.invAbLengthSq, invRSq = c.invRSq;
    const double k0 = c.k[0], k1 = c.k[1], k2 = c.k[2], k3 = c.k[3];
    for (size_t i = 0; i < n; ++i) {
        const double dx = x[i] - ax, dy = y[i] - ay, dz = z[i] - az;
        double t = (dx * bx + dy * by + dz * bz) * inv;
        t = t > 0.0 ? t : 0.0;
        t = t < 1.0 ? t : 1.0;
        const double ox = dx - t * bx, oy = dy - t * by, oz = dz - t * bz;
        const double s = (ox * ox + oy * oy + oz * oz) * invRSq;
        // Outside (s ≥ 1) the cubic is taken at s = 1, finite however far the point, and masked.
        const double inside = s < 1.0 ? 1.0 : 0.0;
        const double sc = s < 1.0 ? s : 1.0;
        const double v = inside * (k0 + sc * (k1 + sc * (k2 + sc * k3)));
        out[i] = Assign ? v : out[i] + v;
    }
}

BLOBTEX_VECTOR_CLONES
void AddValues(const CapsuleTerm& c, const double* __restrict x, const double* __restrict y,
               const double* __restrict z, size_t n, double* __restrict out) noexcept {
    CapsuleValues<false>(c, x, y, z, n, out);
}

BLOBTEX_VECTOR_CLONES
void SetValues(const CapsuleTerm& c, const double* __restrict x, const double* __restrict y,
               const double* __restrict z, size_t n, double* __restrict out) noexcept {
    CapsuleValues<true>(c, x, y, z, n, out);
}

}  // namespace

void PointBatch::Gather(const double* xyz, size_t n, bool withBox) noexcept {
    size = n;
    box = Box{};
    if (n == 0) return;
    Transpose(xyz, n, x, y, z);
    if (!withBox) return;
    Range(x, n, &box.lo.x, &box.hi.x);
    Range(y, n, &box.lo.y, &box.hi.y);
    Range(z, n, &box.lo.z, &box.hi.z);
}

void AddCapsuleValues(const CapsuleTerm& c, const PointBatch& b, double* out) noexcept {
    AddValues(c, b.x, b.y, b.z, b.size, out);
}

void SetCapsuleValues(const CapsuleTerm& c, const PointBatch& b, double* out) noexcept {
    SetValues(c, b.x, b.y, b.z, b.size, out);
}

}  // namespace blobtex
