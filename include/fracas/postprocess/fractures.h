#ifndef fracas_postprocess_fractures_h
#define fracas_postprocess_fractures_h

#include <fracas/interfaces/fields.h>
#include <fracas/postprocess/view.h>

#include <vector>

namespace fracas::postprocess
{
  /// One activated breakable interface as the outputs see it: its edge, and
  /// the mean over its points of the damage, type, slip and opening.
  struct Fracture
  {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0, length = 0; ///< [m]
    double damage = 0, type = 0;                       ///< D, D_T [-]
    double activation = 0;                             ///< first time D > 0 [s]
    double slip = 0, opening = 0;                      ///< [m]
    /// Mode I and mode II cohesive work per unit length (NaN without energy
    /// accounting) [J/m^2].
    double mode_one_work = 0, mode_two_work = 0;
  };

  /// The fields of the breakable law that collect_fractures() reads.
  std::vector<interfaces::FieldNeed>
  fracture_fields();

  /// The breakable interfaces this rank reports (minus cell owned) whose
  /// largest point damage exceeds @p threshold; throws InputError without a
  /// breakable law.
  std::vector<Fracture>
  collect_fractures(const View &view, double threshold);
} // namespace fracas::postprocess

#endif
