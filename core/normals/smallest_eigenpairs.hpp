#pragma once
/// Smallest eigenpairs of many symmetric 3x3 matrices at once, in double: the fast normals'
/// per-pixel PCA. The closed form of eigen33.hpp (scale, trigonometric cubic, longest cross
/// product of two rows of A − λ0·I), written without branches or library trigonometry so that
/// the loop vectorizes across matrices (AVX-512 / AVX2 / baseline clones, same bits from each).

#include <cstddef>

namespace kinsim::core {

/// Structure of arrays: entry i of each array belongs to matrix i.
struct SymmetricMatrices {
  const double *xx, *xy, *xz, *yy, *yz, *zz;
};

/// Per matrix: the unit eigenvector of the smallest eigenvalue (sign arbitrary) and the
/// curvature λ0 / (λ0 + λ1 + λ2) (0 for the zero matrix). The vector is NaN where the matrix
/// has no distinct smallest eigen-direction to speak of (all cross products vanish: the zero or
/// a multiple of the identity matrix). Matrices are positive semi-definite (covariances).
struct Eigenpairs {
  float *nx, *ny, *nz, *curvature;
};

/// Solves matrices [0, count). Each result depends only on its own matrix, never on the
/// others in the batch nor on the CPU's vector width.
void smallest_eigenpairs(const SymmetricMatrices& in, std::size_t count, const Eigenpairs& out);

}  // namespace kinsim::core
