#include <deal.II/base/mpi.h>

#include <fracas/postprocess/interface.h>
#include <fracas/simulator.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fracas::postprocess
{
  /**
   * The discrete energies of the whole domain at each output step: kinetic,
   * strain (of the displacement change) and the energy stored in the
   * interface springs; and the largest nodal speed. Costs one pass over the
   * cells per output step.
   */
  class Energy : public Interface
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &)
    {}

    std::string
    execute(const Simulator &simulator, Statistics &statistics) override
    {
      const MPI_Comm comm = simulator.communicator();
      const double   kinetic =
        dealii::Utilities::MPI::sum(simulator.integrator().kinetic_energy(),
                                    comm);
      const auto  &u      = simulator.integrator().displacement();
      const double strain = dealii::Utilities::MPI::sum(
        simulator.elastic_operator().cell_strain_energy(u), comm);
      const double interface = dealii::Utilities::MPI::sum(
        simulator.elastic_operator().interface_energy(u), comm);
      const auto       &v         = simulator.integrator().velocity();
      double            max_speed = 0;
      const std::size_t n_nodes =
        3 * std::size_t(simulator.offline_data().cells.n_owned);
      for (std::size_t k = 0; k < n_nodes; ++k)
        max_speed = std::max(max_speed, std::hypot(v[2 * k], v[2 * k + 1]));
      max_speed = dealii::Utilities::MPI::max(max_speed, comm);

      statistics.add("kinetic_energy", kinetic);
      statistics.add("strain_energy", strain);
      statistics.add("interface_energy", interface);
      statistics.add("total_energy", kinetic + strain + interface);
      statistics.add("max_speed", max_speed);
      std::ostringstream line;
      line.precision(6);
      line << "E = " << kinetic + strain + interface << " J/m, max |v| = "
           << max_speed << " m/s";
      return line.str();
    }
  };
  FRACAS_REGISTER_POSTPROCESSOR(
    Energy,
    "energy",
    "Columns kinetic_energy, strain_energy, interface_energy, total_energy "
    "[J/m] and max_speed [m/s] of the whole domain at each output step.")
} // namespace fracas::postprocess
