// A breakable law in one file, the worked example of doc/architecture.md:
// a linear spring whose traction is capped, without history.

#include <deal.II/base/parameter_handler.h>

#include <fracas/interfaces/point_law.h>
#include <fracas/laws/capped_spring.h>

#include <cstdint>
#include <vector>

namespace fracas::interfaces
{
  /**
   * Total traction k [u] + sigma0 . n at every point, k = factor E / h,
   * the tension capped at T_max and the shear's magnitude at S_max; no
   * state, so nothing is dissipated and the law provides only the frame's
   * fields (tractions): a postprocessor that reads damage (fractures,
   * fracture statistics) or the cohesion's works (energy budget) is refused
   * with this law at --validate.
   */
  class CappedSpring : public PointLaw<CappedSpring, BreakableLaw>
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Tensile cap",
                        "8e6",
                        dealii::Patterns::Double(0),
                        "T_max, the largest normal traction in tension [Pa].");
      prm.declare_entry("Shear cap",
                        "8e6",
                        dealii::Patterns::Double(0),
                        "S_max, the largest shear traction magnitude [Pa].");
      prm.declare_entry("Elastic loading factor",
                        "100",
                        dealii::Patterns::Double(1e-3, 1e8),
                        "k h / E, normal and shear [-] (enters the stable "
                        "time step).");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      tensile_cap    = prm.get_double("Tensile cap");
      shear_cap      = prm.get_double("Shear cap");
      loading_factor = prm.get_double("Elastic loading factor");
    }

    std::size_t
    streamed_bytes() const override
    {
      // Per interface: cells, nodes, normal, k; per point: the frame.
      return std::size_t(setup.batch.size()) * (8 + 4 + 2 * 8 + 8) +
             points->n() * 4 * 8;
    }

    // The point-law contract (see PointLaw).
    void
    initialize_points()
    {
      stiffness = spring_stiffness(setup, loading_factor);
    }

    void
    declare_law_fields(FieldSet &) const
    {}

    void
    serialize_law_state(base::StateArchive &)
    {}

    std::array<double, 2>
    initial_stiffness(const std::size_t p) const
    {
      const double k = stiffness[p / points->n_per_interface];
      return {{k, k}};
    }

    void
    begin_step(double)
    {}

    template <bool energy>
    PointTraction
    point(const std::size_t p,
          const std::size_t b,
          const double      opening,
          const double      slip,
          energy::WorkIncrement &) const
    {
      const double k = stiffness[b];
      const auto   t =
        laws::capped_spring_traction(frame.sigma_n0[p] + k * opening,
                                     frame.tau0[p] + k * slip,
                                     tensile_cap,
                                     shear_cap);
      return {t.normal, t.shear};
    }

  private:
    double tensile_cap = 8e6, shear_cap = 8e6, loading_factor = 100;
    std::vector<double> stiffness; ///< k per interface [Pa/m]
  };

  FRACAS_REGISTER_BREAKABLE_LAW(
    CappedSpring,
    "capped spring",
    "A linear spring k = factor E / h whose tension is capped at T_max and whose shear "
    "magnitude at S_max, without history (the worked example of doc/architecture.md: "
    "no damage, no dissipation).")
} // namespace fracas::interfaces
