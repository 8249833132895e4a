#include <deal.II/base/mpi.h>

#include <fracas/core/elastic_operator.h>
#include <fracas/core/time_integrator.h>
#include <fracas/energy/ledger.h>
#include <fracas/interfaces/interface_system.h>
#include <fracas/postprocess/postprocessor.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace fracas::postprocess
{
  /**
   * The discrete energy of the whole domain at each output step and its
   * balance: kinetic + strain (of the change) + stored in interfaces and
   * boundary springs, against what the damping dissipated, the dashpots
   * absorbed, the source put in and the friction on the fault did on the
   * cells since t = 0. Asks the integrator to sum those (otherwise not
   * summed).
   */
  class Energy : public Postprocessor
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &)
    {}

    bool
    needs_energy_accounting() const override
    {
      return true;
    }

    void
    serialize_state(base::StateArchive &archive) override
    {
      archive.io("initial_total", initial_total);
    }

    std::string
    execute(const View &view, Statistics &statistics) override
    {
      const MPI_Comm comm = view.communicator();
      const auto    &ti   = view.integrator();
      const auto     sum  = [comm](double value) {
        return dealii::Utilities::MPI::sum(value, comm);
      };
      const double kinetic = sum(ti.kinetic_energy());
      const double strain =
        sum(view.elastic_operator().strain_energy(ti.displacement().data()));
      const double interface = sum(ti.stored_interface_energy());
      const auto   account   = ti.energy_account();
      const double viscous   = sum(account.viscous);
      const double absorbed  = sum(account.absorbed);
      const double source    = sum(account.source_work);
      const double fault     = sum(ti.interface_work());
      const double total     = kinetic + strain + interface;
      if (view.step_number() == 0)
        initial_total = total;
      const double residual =
        total + viscous + absorbed - source - fault - initial_total;
      const double scale =
        std::max({initial_total, source, std::abs(fault), 1e-300});

      statistics.add("kinetic_energy", kinetic);
      statistics.add("strain_energy", strain);
      statistics.add("interface_energy", interface);
      statistics.add("total_energy", total);
      statistics.add("viscous_dissipation", viscous);
      statistics.add("absorbed_energy", absorbed);
      statistics.add("source_work", source);
      statistics.add("interface_work", fault);
      statistics.add("energy_balance_residual", residual / scale);
      // The interface laws' own terms, by name (dissipated by mechanism).
      for (const auto &term : view.ledger()->named_terms())
        statistics.add(term.name, sum(term.value));
      statistics.add("max_speed", max_speed(view));
      std::ostringstream line;
      line.precision(6);
      line << "E = " << total << " J/m, balance residual "
           << std::setprecision(3) << residual / scale;
      return line.str();
    }

  private:
    static double
    max_speed(const View &view)
    {
      const auto       &v = view.integrator().velocity();
      const std::size_t n_nodes =
        3 * std::size_t(view.offline_data().cells.n_owned);
      double result = 0;
      // A non-finite speed is reported as infinite (std::max would drop a
      // NaN, and MPI's max of one is undefined).
      for (std::size_t k = 0; k < n_nodes; ++k)
        {
          const double speed = std::hypot(v[2 * k], v[2 * k + 1]);
          result = std::isfinite(speed) ? std::max(result, speed) : HUGE_VAL;
          if (result == HUGE_VAL)
            break;
        }
      return dealii::Utilities::MPI::max(result, view.communicator());
    }

    double initial_total = 0;
  };

  FRACAS_REGISTER_POSTPROCESSOR(
    Energy,
    "energy",
    "Columns kinetic_energy, strain_energy, interface_energy, total_energy, "
    "viscous_dissipation, absorbed_energy, source_work [J/m], "
    "interface_work (of friction on the cells), "
    "energy_balance_residual (relative to the initial energy or the source "
    "work) and max_speed [m/s], for the whole domain at each output step; and the "
    "energy terms the interface laws name (e.g. fault_work, fault_frictional_work, "
    "fault_heat [J/m]).")
} // namespace fracas::postprocess
