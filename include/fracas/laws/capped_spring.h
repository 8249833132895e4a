#ifndef fracas_laws_capped_spring_h
#define fracas_laws_capped_spring_h

#include <algorithm>

namespace fracas::laws
{
  /// Normal (tension positive) and shear traction [Pa].
  struct CappedTraction
  {
    double normal = 0;
    double shear  = 0;
  };

  /**
   * The capped spring (interfaces::CappedSpring): the elastic traction
   * (normal, shear) with the tension capped at @p tension_max and the shear
   * magnitude at @p shear_max [Pa]; compression is not capped. No state: the
   * same jump gives the same traction whatever the path.
   */
  inline CappedTraction
  capped_spring_traction(const double elastic_normal,
                         const double elastic_shear,
                         const double tension_max,
                         const double shear_max)
  {
    return {std::min(elastic_normal, tension_max),
            std::clamp(elastic_shear, -shear_max, shear_max)};
  }
} // namespace fracas::laws

#endif
