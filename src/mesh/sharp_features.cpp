#include "blobtex/mesh/sharp_features.h"

#include <array>
#include <cmath>
#include <vector>

namespace blobtex {

namespace {

// Eigenvalues and unit eigenvectors (columns) of a symmetric 3×3 matrix by cyclic Jacobi
// rotations: a handful of sweeps reach double precision for 3×3.
void SymmetricEigen(Mat3 a, Vec3& values, Mat3& vectors) {
    vectors = Mat3(1.0);
    for (int sweep = 0; sweep < 16; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if (off < 1e-30) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::abs(a[p][q]) < 1e-300) continue;
                const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
                const double t =
                    (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
                const double c = 1 / std::sqrt(t * t + 1), s = t * c;
                Mat3 rotation(1.0);  // column-major: rotation[column][row]
                rotation[p][p] = c;
                rotation[q][q] = c;
                rotation[q][p] = s;
                rotation[p][q] = -s;
                a = glm::transpose(rotation) * a * rotation;
                vectors = vectors * rotation;
            }
    }
    values = Vec3(a[0][0], a[1][1], a[2][2]);
}

// Where F − T changes sign on the edge from a to b (fa, fb of opposite signs): bisection to
// 1/4096 of the edge, the field's own precision being far finer than a vertex needs.
Vec3 EdgeCrossing(const CompiledField& field, Vec3 a, Vec3 b, double fa) {
    const double iso = field.Iso();
    for (int i = 0; i < 12; ++i) {
        const Vec3 m = 0.5 * (a + b);
        const double fm = field.Value(m) - iso;
        if ((fm > 0) == (fa > 0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    return 0.5 * (a + b);
}

}  // namespace

std::optional<CreaseVertex> FindCreaseVertex(const CompiledField& field, const Vec3& latticeVertex,
                                             double cell) {
    const Vec3 lo = cell * glm::floor(latticeVertex / cell);
    std::array<Vec3, 8> corner;
    std::array<double, 8> value;
    for (int c = 0; c < 8; ++c) {
        corner[c] = lo + cell * Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        value[c] = field.Value(corner[c]) - field.Iso();
    }
    std::vector<Vec3> points, normals;
    for (int c = 0; c < 8; ++c)
        for (int axis = 0; axis < 3; ++axis) {
            const int d = c | (1 << axis);
            if (d == c || (value[c] > 0) == (value[d] > 0)) continue;
            const Vec3 p = EdgeCrossing(field, corner[c], corner[d], value[c]);
            const Vec3 g = field.Sample(p).gradient;
            const double length = glm::length(g);
            if (!(length > 0) || !std::isfinite(length)) continue;
            points.push_back(p);
            normals.push_back(-g / length);
        }
    if (points.size() < 3) return std::nullopt;
    const double cosCrease = std::cos(CreaseAngleDegrees * Pi / 180);
    bool spread = false;
    for (size_t i = 0; i < normals.size() && !spread; ++i)
        for (size_t j = i + 1; j < normals.size() && !spread; ++j)
            spread = glm::dot(normals[i], normals[j]) < cosCrease;
    if (!spread) return std::nullopt;
    // The QEF Σ (n_i · (x − p_i))² = xᵀAx − 2bᵀx + c about the mass point m.
    Vec3 mass(0), normalSum(0);
    for (const Vec3& p : points) mass += p;
    mass /= static_cast<double>(points.size());
    Mat3 A(0.0);
    Vec3 rhs(0);
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec3& n = normals[i];
        A += glm::outerProduct(n, n);
        rhs += n * glm::dot(n, points[i] - mass);
        normalSum += n;
    }
    Vec3 lambda;
    Mat3 V;
    SymmetricEigen(A, lambda, V);
    const double largest = std::max({lambda.x, lambda.y, lambda.z});
    Vec3 x = mass;
    for (int k = 0; k < 3; ++k)  // directions the planes do not pin stay at the mass point
        if (lambda[k] > 0.1 * largest) x += glm::dot(V[k], rhs) / lambda[k] * V[k];
    const Box cellBox{lo - Vec3(0.5 * cell), lo + Vec3(1.5 * cell)};
    if (!cellBox.Contains(x) || !std::isfinite(x.x + x.y + x.z)) return std::nullopt;
    const double n = glm::length(normalSum);
    return CreaseVertex{x, n > 0 ? normalSum / n : normals[0]};
}

}  // namespace blobtex
