#ifndef fracas_core_constant_strain_h
#define fracas_core_constant_strain_h

namespace fracas::core
{
  /**
   * Strain (xx, yy, engineering xy) of a constant-strain triangle from its 6
   * nodal values (node-major) and shape-function gradients gx, gy. T: a
   * double, or a batch of cells (simd.h).
   */
  template <typename T>
  inline void
  triangle_strain(const T *gx, const T *gy, const T *u, T e[3])
  {
    e[0] = gx[0] * u[0] + gx[1] * u[2] + gx[2] * u[4];
    e[1] = gy[0] * u[1] + gy[1] * u[3] + gy[2] * u[5];
    e[2] = gy[0] * u[0] + gy[1] * u[2] + gy[2] * u[4] + gx[0] * u[1] +
           gx[1] * u[3] + gx[2] * u[5];
  }

  /// Plane-strain isotropic stress (xx, yy, xy) of a strain (xx, yy,
  /// engineering xy).
  template <typename T>
  inline void
  plane_strain_stress(const double lambda,
                      const double mu,
                      const T      e[3],
                      T            s[3])
  {
    s[0] = lambda * (e[0] + e[1]) + 2 * mu * e[0];
    s[1] = lambda * (e[0] + e[1]) + 2 * mu * e[1];
    s[2] = mu * e[2];
  }

  /// Stress (xx, yy, xy) of a strain (xx, yy, engineering xy) for a general
  /// plane-strain stiffness C given by its 6 upper Voigt entries C00 C01 C02
  /// C11 C12 C22 (a cell's own stiffness, see compliance_correction.h).
  template <typename T>
  inline void
  voigt_stress(const T *C, const T e[3], T s[3])
  {
    s[0] = C[0] * e[0] + C[1] * e[1] + C[2] * e[2];
    s[1] = C[1] * e[0] + C[3] * e[1] + C[4] * e[2];
    s[2] = C[2] * e[0] + C[4] * e[1] + C[5] * e[2];
  }
} // namespace fracas::core

#endif
