#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/atomic_file.h>
#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/time_integrator.h>
#include <fracas/interfaces/interface_system.h>
#include <fracas/postprocess/fractures.h>
#include <fracas/postprocess/postprocessor.h>
#include <fracas/postprocess/vtu_writer.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fracas::postprocess
{
  using namespace dealii;

  std::vector<interfaces::FieldNeed>
  fracture_fields()
  {
    using interfaces::Field;
    std::vector<interfaces::FieldNeed> needs;
    for (const Field f : {Field::damage,
                          Field::damage_type,
                          Field::activation_time,
                          Field::slip,
                          Field::opening})
      needs.push_back({core::InterfaceClass::breakable, f});
    return needs;
  }

  std::vector<Fracture>
  collect_fractures(const View &view, const double threshold)
  {
    const auto *law = view.interfaces().law(core::InterfaceClass::breakable);
    require(
      law != nullptr,
      "Postprocessors/List of postprocessors: the fracture output needs Interfaces/"
      "Breakable law (not `none').");
    using interfaces::Field;
    // Declared by the law (checked at --validate: fracture_fields()).
    const auto &damage     = *law->field(Field::damage),
               &type       = *law->field(Field::damage_type),
               &activation = *law->field(Field::activation_time),
               &slip       = *law->field(Field::slip),
               &opening    = *law->field(Field::opening);
    // With energy accounting only.
    const std::vector<double> *mode_one = law->field(Field::mode_one_work),
                              *mode_two = law->field(Field::mode_two_work);
    const core::OfflineData   &data     = view.offline_data();
    const core::Interfaces    &in       = data.interfaces;
    const core::PointGeometry &points =
      data.points[static_cast<unsigned>(core::InterfaceClass::breakable)];
    const unsigned int k =
      static_cast<unsigned>(core::InterfaceClass::breakable);
    const unsigned int    nq = points.n_per_interface;
    std::vector<Fracture> result;
    for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
      {
        if (!(in.owned[i] & 1))
          continue;
        Fracture f;
        f.activation = std::numeric_limits<double>::infinity();
        double d_max = 0;
        for (unsigned int q = 0; q < nq; ++q)
          {
            const std::size_t p =
              points.interface_point[std::size_t(i - in.begin[k]) * nq + q];
            f.damage += damage[p] / nq;
            f.type += type[p] / nq;
            f.slip += std::abs(slip[p]) / nq;
            f.opening += opening[p] / nq;
            d_max = std::max(d_max, damage[p]);
            if (mode_one && mode_two)
              {
                f.mode_one_work += points.weight[p] * (*mode_one)[p];
                f.mode_two_work += points.weight[p] * (*mode_two)[p];
              }
            if (!std::isnan(activation[p]))
              f.activation = std::min(f.activation, activation[p]);
          }
        if (!(d_max > threshold))
          continue;
        if (!std::isfinite(f.activation))
          f.activation = std::numeric_limits<double>::quiet_NaN();
        const double *xm =
          &data.cells.coordinates[6 * std::size_t(in.cell_minus[i])];
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        f.x0                      = xm[2 * nodes[0]];
        f.y0                      = xm[2 * nodes[0] + 1];
        f.x1                      = xm[2 * nodes[1]];
        f.y1                      = xm[2 * nodes[1] + 1];
        f.length                  = in.length[i];
        const double nan          = std::numeric_limits<double>::quiet_NaN();
        f.mode_one_work           = mode_one ? f.mode_one_work / f.length : nan;
        f.mode_two_work           = mode_two ? f.mode_two_work / f.length : nan;
        result.push_back(f);
      }
    return result;
  }

  /**
   * The activated off-fault fractures (breakable interfaces with D above a
   * threshold) at every output step as line cells, fractures.pvd indexing
   * vtu/fractures_NNNNN.pvtu (open it in ParaView next to solution.pvd), and
   * fractures.csv at the end; statistics columns of counts and lengths.
   */
  class FractureOutput : public Postprocessor
  {
  public:
    std::vector<interfaces::FieldNeed>
    required_fields() const override
    {
      return fracture_fields();
    }

    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Damage threshold",
        "0",
        Patterns::Double(0, 1),
        "An interface is listed once the largest damage of its points exceeds "
        "this [-] (0: as soon as its cohesion starts weakening; the paper's "
        "figures use 0.01).");
      prm.declare_entry(
        "Every n output steps",
        "1",
        Patterns::Integer(1),
        "Write the fracture VTU files at every n-th output step [-].");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      threshold = prm.get_double("Damage threshold");
      every     = prm.get_integer("Every n output steps");
    }

    void
    initialize(const View &view) override
    {
      (void)collect_fractures(view, threshold); // checks the law and its fields
      const auto *law = view.interfaces().law(core::InterfaceClass::breakable);
      const auto &in  = view.offline_data().interfaces;
      const unsigned int k =
        static_cast<unsigned>(core::InterfaceClass::breakable);
      double length = 0;
      for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
        if (in.owned[i] & 1)
          length += in.length[i];
      breakable_length = Utilities::MPI::sum(length, view.communicator());
      (void)law;
      if (Utilities::MPI::this_mpi_process(view.communicator()) == 0)
        std::filesystem::create_directories(view.output_directory() + "/vtu");
      MPI_Barrier(view.communicator());
    }

    std::string
    execute(const View &view, Statistics &statistics) override
    {
      const auto     fractures = collect_fractures(view, threshold);
      const MPI_Comm comm      = view.communicator();
      double sums[5] = {0, 0, 0, 0, 0}; // count, length, broken, tensile, shear
      for (const auto &f : fractures)
        {
          sums[0] += 1;
          sums[1] += f.length;
          sums[2] += f.damage >= 0.99 ? f.length : 0;
          sums[3] += f.type >= 0.9 ? f.length : 0;
          sums[4] += f.type <= 0.1 ? f.length : 0;
        }
      for (double &s : sums)
        s = Utilities::MPI::sum(s, comm);
      statistics.add("fractures_activated", sums[0]);
      statistics.add("fracture_length", sums[1]);
      statistics.add("fracture_length_broken", sums[2]);
      statistics.add("breakable_length", breakable_length);
      statistics.add("fraction_tensile", sums[1] > 0 ? sums[3] / sums[1] : 0.0);
      statistics.add("fraction_shear", sums[1] > 0 ? sums[4] / sums[1] : 0.0);
      statistics.add("max_interpenetration", max_interpenetration(view));
      if (n_calls++ % every == 0)
        write_vtu(view, fractures);
      std::ostringstream line;
      line.precision(4);
      line << sums[0] << " fractures, " << sums[1] << " m (" << sums[2]
           << " m broken)";
      return line.str();
    }

    void
    finalize(const View &view) override
    {
      constexpr std::size_t n_columns = 12;
      const auto            fractures = collect_fractures(view, threshold);
      std::vector<double>   rows;
      for (const auto &f : fractures)
        rows.insert(rows.end(),
                    {f.x0,
                     f.y0,
                     f.x1,
                     f.y1,
                     f.length,
                     f.damage,
                     f.type,
                     f.activation,
                     f.slip,
                     f.opening,
                     f.mode_one_work,
                     f.mode_two_work});
      const auto all = Utilities::MPI::gather(view.communicator(), rows, 0);
      if (Utilities::MPI::this_mpi_process(view.communicator()) != 0)
        return;
      std::vector<std::vector<double>> sorted;
      for (const auto &part : all)
        for (std::size_t k = 0; k + n_columns <= part.size(); k += n_columns)
          sorted.emplace_back(part.begin() + k, part.begin() + k + n_columns);
      std::sort(sorted.begin(), sorted.end());
      base::AtomicFile file(view.output_directory() + "/fractures.csv");
      std::ofstream   &out = file.stream();
      out << "x0,y0,x1,y1,length,D,D_T,t_activation,slip,opening,G_I,G_II\n"
          << std::setprecision(10);
      for (const auto &r : sorted)
        for (std::size_t c = 0; c < r.size(); ++c)
          out << r[c] << (c + 1 < r.size() ? "," : "\n");
      file.commit();
    }

  public:
    void
    serialize_state(base::StateArchive &archive) override
    {
      archive.io("records", records);
      archive.io("n_calls", n_calls);
      archive.io("counter", counter);
    }

  private:
    /// The largest overlap of the faces of a fracture (D > 0), -opening [m].
    static double
    max_interpenetration(const View &view)
    {
      const auto *law = view.interfaces().law(core::InterfaceClass::breakable);
      const auto &damage  = *law->field(interfaces::Field::damage);
      const auto &opening = *law->field(interfaces::Field::opening);
      const auto &points =
        view.offline_data()
          .points[static_cast<unsigned>(core::InterfaceClass::breakable)];
      double overlap = 0;
      for (std::size_t p = 0; p < damage.size(); ++p)
        if (points.reported[p] && damage[p] > 0)
          overlap = std::max(overlap, -opening[p]);
      return Utilities::MPI::max(overlap, view.communicator());
    }

    void
    write_vtu(const View &view, const std::vector<Fracture> &fractures)
    {
      const MPI_Comm      comm = view.communicator();
      const unsigned int  rank = Utilities::MPI::this_mpi_process(comm);
      std::vector<double> coordinates;
      std::vector<float>  d, dt, ta, sl, op;
      for (const auto &f : fractures)
        {
          coordinates.insert(coordinates.end(), {f.x0, f.y0, f.x1, f.y1});
          d.push_back(f.damage);
          dt.push_back(f.type);
          ta.push_back(f.activation);
          sl.push_back(f.slip);
          op.push_back(f.opening);
        }
      VtuPiece piece(coordinates, fractures.size(), 2);
      piece.add_cell_scalar("damage", d);
      piece.add_cell_scalar("damage_type", dt);
      piece.add_cell_scalar("activation_time", ta);
      piece.add_cell_scalar("slip", sl);
      piece.add_cell_scalar("opening", op);
      std::ostringstream base;
      base << "fractures_" << std::setw(5) << std::setfill('0') << counter++;
      const std::string dir = view.output_directory() + "/vtu/";
      piece.write(dir + base.str() + "." + std::to_string(rank) + ".vtu",
                  view.time());
      // The .pvtu and the .pvd list a step once every rank's piece is whole.
      MPI_Barrier(comm);
      if (rank != 0)
        return;
      std::vector<std::string> pieces;
      for (unsigned int r = 0; r < Utilities::MPI::n_mpi_processes(comm); ++r)
        pieces.push_back(base.str() + "." + std::to_string(r) + ".vtu");
      write_pvtu(dir + base.str() + ".pvtu", pieces, piece);
      records.emplace_back(view.time(), "vtu/" + base.str() + ".pvtu");
      write_pvd(view.output_directory() + "/fractures.pvd", records);
    }

    double       threshold = 0, breakable_length = 0;
    unsigned int every = 1, n_calls = 0, counter = 0;
    std::vector<std::pair<double, std::string>> records;
  };

  FRACAS_REGISTER_POSTPROCESSOR(
    FractureOutput,
    "fractures",
    "The activated off-fault fractures (needs a Breakable law): vtu/fractures_NNNNN.pvtu "
    "per output step indexed by fractures.pvd (line cells with damage D, type D_T, "
    "activation time [s], slip and opening [m], each the mean over the edge's points), and "
    "fractures.csv at the end (x0,y0,x1,y1,length,D,D_T,t_activation,slip,opening,G_I,G_II: "
    "the mode I and II cohesive work per unit length in J/m^2, NaN without energy accounting); "
    "statistics columns fractures_activated, fracture_length, fracture_length_broken "
    "(D >= 0.99), breakable_length [m], fraction_tensile (D_T >= 0.9) and fraction_shear "
    "(D_T <= 0.1) by length, max_interpenetration (the largest overlap -opening of the "
    "faces of an activated interface) [m].")
} // namespace fracas::postprocess
