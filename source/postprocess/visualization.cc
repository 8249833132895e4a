#include <deal.II/base/mpi.h>

#include <fracas/core/elastic_operator.h>
#include <fracas/core/time_integrator.h>
#include <fracas/interfaces/interface_system.h>
#include <fracas/postprocess/visualization.h>
#include <fracas/postprocess/vtu_writer.h>

#include <filesystem>
#include <iomanip>
#include <sstream>

namespace fracas::postprocess
{
  using namespace dealii;

  void
  Visualization::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry(
      "Every n output steps",
      "1",
      Patterns::Integer(1),
      "Write the VTU files at every n-th output step (see Output/Interval) [-].");
  }

  void
  Visualization::parse_parameters(ParameterHandler &prm)
  {
    every_n_outputs = prm.get_integer("Every n output steps");
  }

  void
  Visualization::initialize(const View &view)
  {
    if (Utilities::MPI::this_mpi_process(view.communicator()) == 0)
      std::filesystem::create_directories(view.output_directory() + "/vtu");
    MPI_Barrier(view.communicator());
  }

  namespace
  {
    std::string
    numbered(const std::string &base, const unsigned int counter)
    {
      std::ostringstream name;
      name << base << "_" << std::setw(5) << std::setfill('0') << counter;
      return name.str();
    }
  } // namespace

  std::string
  Visualization::execute(const View &view, Statistics &statistics)
  {
    (void)statistics;
    if (n_calls++ % every_n_outputs != 0)
      return "";

    const core::Cells &cells   = view.offline_data().cells;
    const std::size_t  n_cells = cells.n_owned;
    const MPI_Comm     comm    = view.communicator();
    const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
    const auto        &u       = view.integrator().displacement();

    VtuPiece piece(cells.coordinates, n_cells);
    piece.add_point_vector("displacement", u.data());
    piece.add_point_vector("velocity", view.integrator().velocity().data());
    std::vector<float> stress[3] = {std::vector<float>(n_cells),
                                    std::vector<float>(n_cells),
                                    std::vector<float>(n_cells)};
    for (std::uint32_t c = 0; c < n_cells; ++c)
      {
        double sigma[3];
        view.elastic_operator().cell_stress(&u[core::dofs_per_cell * c],
                                            c,
                                            sigma);
        for (unsigned int k = 0; k < 3; ++k)
          stress[k][c] = static_cast<float>(sigma[k]);
      }
    piece.add_cell_scalar("stress_xx", stress[0]);
    piece.add_cell_scalar("stress_yy", stress[1]);
    piece.add_cell_scalar("stress_xy", stress[2]);
    piece.add_cell_scalar("rank",
                          std::vector<float>(n_cells,
                                             static_cast<float>(rank)));

    const std::string base = numbered("solution", counter);
    const std::string dir  = view.output_directory() + "/vtu/";
    piece.write(dir + base + "." + std::to_string(rank) + ".vtu", view.time());
    // The .pvtu and the .pvd list a step once every rank's piece is whole.
    MPI_Barrier(comm);
    if (rank == 0)
      {
        std::vector<std::string> pieces;
        for (unsigned int r = 0; r < Utilities::MPI::n_mpi_processes(comm); ++r)
          pieces.push_back(base + "." + std::to_string(r) + ".vtu");
        write_pvtu(dir + base + ".pvtu", pieces, piece);
        records.emplace_back(view.time(), "vtu/" + base + ".pvtu");
        write_pvd(view.output_directory() + "/solution.pvd", records);
      }
    ++counter;
    return "wrote vtu/" + base + ".pvtu";
  }

  FRACAS_REGISTER_POSTPROCESSOR(
    Visualization,
    "visualization",
    "VTU files per rank and a PVTU per output step in vtu/, and "
    "solution.pvd indexing the whole series, in Output/Directory: "
    "displacement and velocity [m, m/s] at each cell's own nodes, "
    "stress change [Pa] and rank per cell.")
} // namespace fracas::postprocess
