#ifndef fracas_core_compliance_correction_h
#define fracas_core_compliance_correction_h

#include <fracas/core/offline_data.h>

#include <string>
#include <vector>

namespace fracas::core
{
  /**
   * The stiffness of the springs of intact interfaces, per interface: normal
   * and tangential, traction per jump [Pa/m]; 0 where the interface has no
   * spring (a consistent coupling, split nodes, a boundary).
   */
  struct SpringStiffness
  {
    std::vector<double> normal, tangential;
  };

  /**
   * The compliance correction of the penalty springs: a spring of stiffness
   * k on an edge of length L adds the strain (L / A) sym([u] (x) n), [u] =
   * K^-1 sigma n, to an area A under a uniform stress sigma. Each cell takes
   * half of each of its edges' springs, S_add = sum_e L_e / (2 A) P_e, and
   * gets the stiffness C_c = (C^-1 - S_add)^-1: the cell and its share of the
   * springs together have the material's compliance C^-1 (exact for a
   * uniform stress; the residual is second order in the springs' compliance).
   *
   * Returns, per owned cell, the plane-strain stiffness in Voigt form (xx,
   * yy, engineering xy) as its 6 upper entries C00 C01 C02 C11 C12 C22 [Pa],
   * the form core::voigt_stress() reads.
   * Throws fracas::InputError naming @p parameter if a cell's springs are
   * softer than the cell itself (C^-1 - S_add not positive definite), or
   * leave less than @p smallest_fraction of an eigenvalue of C^-1.
   */
  std::vector<double>
  compliance_corrected_stiffness(const OfflineData     &data,
                                 double                 lambda,
                                 double                 mu,
                                 const SpringStiffness &springs,
                                 const std::string     &parameter,
                                 double smallest_fraction = 0.1);
} // namespace fracas::core

#endif
