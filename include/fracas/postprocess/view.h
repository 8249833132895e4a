#ifndef fracas_postprocess_view_h
#define fracas_postprocess_view_h

#include <fracas/core/initial_stress_field.h>
#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>
#include <fracas/energy/volume.h>

#include <mpi.h>

#include <array>
#include <string>

namespace fracas::core
{
  class ElasticOperator;
  class TimeIntegrator;
} // namespace fracas::core

namespace fracas::interfaces
{
  class InterfaceSystem;
}

namespace fracas::energy
{
  class Ledger;
}

namespace fracas::postprocess
{
  /**
   * What a postprocessor may read of a run, and nothing it may change: the
   * time, the offline data, the material, the state (through the time
   * integrator and the elastic operator), the interface laws (their fields
   * by type), the energy ledger, and where to write. Made once by the time
   * loop after set-up. Only data headers are included here: a
   * postprocessor that calls the parts (integrator(), interfaces(),
   * elastic_operator()) includes their headers itself.
   */
  class View
  {
  public:
    View(MPI_Comm                           communicator,
         const std::string                 &output_directory,
         double                             length_unit,
         const core::OfflineData           &data,
         const core::Material              &material,
         const core::InitialStressField    &initial_stress,
         const core::ElasticOperator       &op,
         const core::TimeIntegrator        &integrator,
         const interfaces::InterfaceSystem &interfaces,
         const energy::Volume              &energy_volume,
         const energy::Ledger              *ledger)
      : comm(communicator)
      , directory(output_directory)
      , unit(length_unit)
      , data(data)
      , medium(material)
      , sigma0(initial_stress)
      , op(op)
      , ti(integrator)
      , system(interfaces)
      , volume(energy_volume)
      , accounts(ledger)
    {}

    double
    time() const;
    unsigned long
    step_number() const;
    double
    time_step() const;
    MPI_Comm
    communicator() const
    {
      return comm;
    }
    const std::string &
    output_directory() const
    {
      return directory;
    }
    /// Metres per length unit of the Mesh and Postprocessors sections (1, or
    /// R_0).
    double
    length_unit() const
    {
      return unit;
    }
    const core::OfflineData &
    offline_data() const
    {
      return data;
    }
    const core::Material &
    material() const
    {
      return medium;
    }
    /// sigma0 [Pa], uniform or a field
    const core::InitialStressField &
    initial_stress() const
    {
      return sigma0;
    }
    const core::ElasticOperator &
    elastic_operator() const
    {
      return op;
    }
    const core::TimeIntegrator &
    integrator() const
    {
      return ti;
    }
    const interfaces::InterfaceSystem &
    interfaces() const
    {
      return system;
    }
    /// The energy ledger (the laws' energy accounts by mechanism, the work
    /// through S_0), or nullptr when no postprocessor needs energies.
    const energy::Ledger *
    ledger() const
    {
      return accounts;
    }
    /// V_0 of the energy budget (inside S_0, or the whole domain).
    const energy::Volume &
    energy_volume() const
    {
      return volume;
    }

  private:
    MPI_Comm                           comm;
    std::string                        directory;
    double                             unit;
    const core::OfflineData           &data;
    const core::Material              &medium;
    const core::InitialStressField    &sigma0;
    const core::ElasticOperator       &op;
    const core::TimeIntegrator        &ti;
    const interfaces::InterfaceSystem &system;
    const energy::Volume              &volume;
    const energy::Ledger              *accounts;
  };
} // namespace fracas::postprocess

#endif
