#ifndef fracas_core_part_parameters_h
#define fracas_core_part_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/parsed_function.h>

#include <fracas/base/parameters.h>
#include <fracas/core/boundary_conditions.h>
#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>
#include <fracas/core/point_source.h>
#include <fracas/core/time_integrator.h>

#include <map>
#include <string>
#include <vector>

/**
 * The parameter subsections of the core parts, each declared and read next
 * to the part's own data (the parts themselves are plain C++ that the time
 * loop runs without deal.II). Every declare() enters and leaves its own
 * subsection.
 */
namespace fracas::core
{
  /// Material: density and wave speeds.
  struct MaterialParameters
  {
    static void
    declare(dealii::ParameterHandler &prm);
    static Material
    parse(dealii::ParameterHandler &prm);
  };

  /// Boundary conditions: the type of each side, the penalty of fixed sides.
  struct BoundaryParameters
  {
    std::map<unsigned, BoundaryType> types;
    double                           penalty_factor = 100;

    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  /// Damping: Munjiza's viscous fraction and the Kelvin-Voigt time (in
  /// units of the cells' stable step) as functions of x, y.
  struct DampingParameters
  {
    std::string expression              = "0";
    std::string kelvin_voigt_expression = "0";
    Constants   constants;

    static void
    declare(dealii::ParameterHandler &prm);
    /// @p named: the constants the expression may use (R0, ...).
    void
    parse(dealii::ParameterHandler &prm, const Constants &named);
    /// eta / eta_crit at each owned cell's centroid [-].
    std::vector<double>
    fractions(const OfflineData &data) const;
    /// tau / dt_cells at each owned cell's centroid [-].
    std::vector<double>
    kelvin_voigt_fractions(const OfflineData &data) const;
  };

  /// Sources: a point force with a Ricker time function.
  struct SourceParameters
  {
    bool        enabled = false;
    double      x = 0, y = 0;
    PointSource source;

    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  /// Time: end time, CFL number, fixed step, step limit.
  struct TimeSection
  {
    static void
    declare(dealii::ParameterHandler &prm);
    static TimeParameters
    parse(dealii::ParameterHandler &prm, const Constants &constants);
  };

  /// Checkpoint: when the run's state is written for a restart.
  struct CheckpointParameters
  {
    double       interval      = 0; ///< simulated time [s]; 0: none
    double       wall_interval = 0; ///< wall time [s]; 0: none
    bool         on_signal     = true;
    unsigned int keep          = 2;

    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm, const Constants &constants);
  };

  /// Initial conditions: displacement and velocity as functions of x, y.
  class InitialConditions
  {
  public:
    InitialConditions();

    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
    /// Sets u and v at the owned cells' nodes.
    void
    apply(const OfflineData   &data,
          std::vector<double> &u,
          std::vector<double> &v) const;

  private:
    dealii::Functions::ParsedFunction<2> displacement, velocity;
  };
} // namespace fracas::core

#endif
