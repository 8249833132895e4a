#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/atomic_file.h>
#include <fracas/base/input_error.h>
#include <fracas/base/mpi_tools.h>
#include <fracas/base/parameters.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/point_source.h>
#include <fracas/core/time_integrator.h>
#include <fracas/interfaces/interface_system.h>
#include <fracas/postprocess/postprocessor.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fracas::postprocess
{
  using namespace dealii;

  /**
   * Station receivers: displacement and velocity at given points, every n
   * time steps, interpolated linearly in the cell that holds the point.
   * Written to stations/stations.csv (long format
   * t,station,x,y,ux,uy,vx,vy), appended at every output step.
   */
  class Stations : public Postprocessor
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Points",
                        "",
                        Patterns::Anything(),
                        "Station positions `x1, y1; x2, y2; ...' [m].");
      prm.declare_entry("Every n steps",
                        "1",
                        Patterns::Integer(1),
                        "Record at every n-th time step [-].");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      points.clear();
      for (const std::string &pair :
           Utilities::split_string_list(prm.get("Points"), ';'))
        {
          const auto xy = Utilities::split_string_list(pair, ',');
          try
            {
              require(xy.size() == 2, "");
              points.push_back({{Utilities::string_to_double(xy[0]),
                                 Utilities::string_to_double(xy[1])}});
            }
          catch (...)
            {
              throw InputError(parameter("Points") + ": <" + pair +
                               "> is not `x, y'.");
            }
        }
      every = prm.get_integer("Every n steps");
    }

    bool
    needs_every_step() const override
    {
      return true;
    }

    void
    initialize(const View &view) override
    {
      const MPI_Comm comm = view.communicator();
      for (auto &point : points)
        for (double &coordinate : point)
          coordinate *= view.length_unit();
      for (std::size_t s = 0; s < points.size(); ++s)
        {
          core::PointSource   locator; // reuses the barycentric search
          const std::uint64_t mine =
            locator.locate(view.offline_data(), points[s][0], points[s][1]);
          const std::uint64_t best = min_over_ranks(mine, comm);
          require(best != std::numeric_limits<std::uint64_t>::max(),
                  parameter("Points") + ": station " + std::to_string(s) +
                    " at (" + format_number(points[s][0]) + ", " +
                    format_number(points[s][1]) + ") m is outside the mesh.");
          if (mine == best)
            local.push_back(
              {s,
               locator.cell,
               {locator.weight[0], locator.weight[1], locator.weight[2]}});
        }
      file_name = view.output_directory() + "/stations/stations.csv";
      writer    = Utilities::MPI::this_mpi_process(comm) == 0;
      if (writer)
        {
          std::filesystem::create_directories(view.output_directory() +
                                              "/stations");
          base::write_whole_file(file_name, "t,station,x,y,ux,uy,vx,vy\n");
        }
      record(view);
    }

    void
    after_step(const View &view) override
    {
      if (view.step_number() % every == 0)
        record(view);
    }

    std::string
    execute(const View &view, Statistics &) override
    {
      flush(view);
      return "";
    }

    void
    finalize(const View &view) override
    {
      flush(view);
    }

    void
    serialize_state(base::StateArchive &archive) override
    {
      archive.io("buffer", buffer);
      base::serialize_file(archive, "stations.csv", file_name, writer);
    }

  private:
    struct Located
    {
      std::size_t   station;
      std::uint32_t cell;
      double        weight[3];
    };

    void
    record(const View &view)
    {
      const auto &u = view.integrator().displacement();
      for (const Located &l : local)
        {
          double v[6];
          view.integrator().cell_velocity(l.cell, v);
          std::array<double, 8> row = {{view.time(),
                                        double(l.station),
                                        points[l.station][0],
                                        points[l.station][1],
                                        0,
                                        0,
                                        0,
                                        0}};
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int d = 0; d < 2; ++d)
              {
                row[4 + d] +=
                  l.weight[i] * u[6 * std::size_t(l.cell) + 2 * i + d];
                row[6 + d] += l.weight[i] * v[2 * i + d];
              }
          buffer.insert(buffer.end(), row.begin(), row.end());
        }
    }

    /// Gathers the buffered rows on rank 0 and appends them, by time and
    /// station.
    void
    flush(const View &view)
    {
      const auto all = Utilities::MPI::gather(view.communicator(), buffer, 0);
      buffer.clear();
      if (Utilities::MPI::this_mpi_process(view.communicator()) != 0)
        return;
      std::vector<std::vector<double>> rows;
      for (const auto &part : all)
        for (std::size_t k = 0; k + 8 <= part.size(); k += 8)
          rows.emplace_back(part.begin() + k, part.begin() + k + 8);
      std::sort(rows.begin(), rows.end());
      std::ostringstream out;
      out << std::setprecision(15);
      for (const auto &r : rows)
        out << r[0] << "," << std::size_t(r[1]) << "," << r[2] << "," << r[3]
            << "," << r[4] << "," << r[5] << "," << r[6] << "," << r[7] << "\n";
      base::append_rows(file_name, out.str());
    }

    std::vector<std::array<double, 2>> points;
    unsigned int                       every = 1;
    std::vector<Located>               local;
    std::vector<double>                buffer;
    std::string                        file_name;
    bool                               writer = false;
  };

  FRACAS_REGISTER_POSTPROCESSOR(
    Stations,
    "stations",
    "Receivers at given points: displacement and velocity every n steps in "
    "stations/stations.csv (t,station,x,y,ux,uy,vx,vy) [s, m, m/s].")
} // namespace fracas::postprocess
