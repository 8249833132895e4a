#ifndef fracas_core_material_h
#define fracas_core_material_h

namespace fracas::core
{
  /// A homogeneous, isotropic, linear elastic medium in plane strain.
  struct Material
  {
    double density = 2700; ///< rho [kg/m^3]
    double c_p     = 6000; ///< P-wave speed [m/s]
    double c_s     = 3464; ///< S-wave speed [m/s]

    double
    mu() const
    {
      return density * c_s * c_s;
    } ///< shear modulus [Pa]
    double
    lambda() const
    {
      return density * c_p * c_p - 2 * mu();
    } ///< Lame's first parameter [Pa]
    double
    youngs_modulus() const
    {
      return mu() * (3 * lambda() + 2 * mu()) / (lambda() + mu());
    } ///< E [Pa]
    double
    poisson_ratio() const
    {
      return lambda() / (2 * (lambda() + mu()));
    } ///< nu [-]
  };
} // namespace fracas::core

#endif
