#ifndef fracas_interfaces_fields_h
#define fracas_interfaces_fields_h

#include <fracas/core/offline_data.h>

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>

namespace fracas::interfaces
{
  /**
   * The per-point fields of the point laws (fault, breakable): one value per
   * point of the class's core::PointGeometry. A law declares the fields it
   * provides (declared_fields(), known after its parameters are read), a
   * postprocessor those it needs (required_fields()); --validate checks the
   * one against the other, and the set-up checks that each law registered
   * what it declared. A field a law provides only in some runs (the
   * dashpot's work, a vertex point's share of V_0) is not declared, and its
   * readers allow for its absence.
   */
  enum class Field : std::uint8_t
  {
    // every point law: total and initial tractions [Pa]
    normal_traction,
    shear_traction,
    initial_normal_traction,
    initial_shear_traction,
    // slip [m], slip rate [m/s]; the fault's path, peak strength [Pa] and
    // the times it peaked and the slip rate passed its threshold [s]
    slip,
    slip_rate,
    slip_path,
    peak_strength,
    time_peak_strength,
    time_slip_rate,
    // the breakable points: damage D, its type D_T, activation time [s],
    // opening [m]
    damage,
    damage_type,
    activation_time,
    opening,
    // with energy accounting: per unit length [J/m^2]
    dissipated,
    volume_share,
    dashpot_work,
    mode_one_work,
    mode_two_work,
    frictional_work,
    heat,
    normal_slip_integral,
    normal_weakening_integral,
    n_fields
  };

  constexpr std::size_t n_fields = static_cast<std::size_t>(Field::n_fields);

  constexpr std::size_t
  index(const Field f)
  {
    return static_cast<std::size_t>(f);
  }

  /// The field's name, as the output files write it.
  inline const char *
  field_name(const Field f)
  {
    static constexpr std::array<const char *, n_fields> names = {
      {"normal_traction",
       "shear_traction",
       "initial_normal_traction",
       "initial_shear_traction",
       "slip",
       "slip_rate",
       "slip_path",
       "peak_strength",
       "time_peak_strength",
       "time_slip_rate",
       "damage",
       "damage_type",
       "activation_time",
       "opening",
       "dissipated",
       "volume_share",
       "dashpot_work",
       "mode_one_work",
       "mode_two_work",
       "frictional_work",
       "heat",
       "normal_slip_integral",
       "normal_weakening_integral"}};
    return names[index(f)];
  }

  /// The fields a law provides in every run, and those it adds with energy
  /// accounting.
  struct FieldSet
  {
    std::bitset<n_fields> always;
    std::bitset<n_fields> with_accounting;

    void
    add(const Field f)
    {
      always.set(index(f));
    }

    void
    add_with_accounting(const Field f)
    {
      with_accounting.set(index(f));
    }

    bool
    provides(const Field f, const bool accounting) const
    {
      return always.test(index(f)) ||
             (accounting && with_accounting.test(index(f)));
    }
  };

  /// A field a postprocessor reads from the law of one interface class
  /// (which must have one, unless only if it has one).
  struct FieldNeed
  {
    core::InterfaceClass interface_class;
    Field                field;
    bool                 only_if_law = false;
  };
} // namespace fracas::interfaces

#endif
