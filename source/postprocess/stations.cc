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
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fracas::postprocess
{
  using namespace dealii;

  /**
   * Station receivers: displacement and velocity (and optionally the
   * acceleration F / m) at given points and along lines, every n time steps
   * or at a sampling interval, interpolated linearly in the cell that holds
   * the point. Written to stations/stations.csv (long format
   * t,station,x,y,ux,uy,vx,vy[,ax,ay]), appended at every output step.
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
                        "Station positions `x1, y1; x2, y2; ...' [m, or the "
                        "mesh's length unit].");
      prm.declare_entry(
        "Lines",
        "",
        Patterns::Anything(),
        "Lines of stations `x0, y0, x1, y1, spacing; ...': from (x0, y0) "
        "towards (x1, y1) every spacing, both ends included when the length "
        "is a multiple of it [m, or the mesh's length unit]; numbered after "
        "the Points.");
      prm.declare_entry("Every n steps",
                        "1",
                        Patterns::Integer(1),
                        "Record at every n-th time step (if Sampling "
                        "interval is 0) [-].");
      prm.declare_entry(
        "Sampling interval",
        "0",
        Patterns::Double(0),
        "Record at the first step at or after every multiple of this time "
        "(0: use Every n steps) [s].");
      prm.declare_entry("Record acceleration",
                        "false",
                        Patterns::Bool(),
                        "Also write the acceleration F / m (ax, ay) [m/s^2].");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      points.clear();
      for (const std::string &pair :
           Utilities::split_string_list(prm.get("Points"), ';'))
        {
          const auto xy = numbers(pair, 2, "Points", "`x, y'");
          points.push_back({{xy[0], xy[1]}});
        }
      n_given = points.size();
      for (const std::string &line :
           Utilities::split_string_list(prm.get("Lines"), ';'))
        add_line(numbers(line, 5, "Lines", "`x0, y0, x1, y1, spacing'"));
      every        = prm.get_integer("Every n steps");
      interval     = prm.get_double("Sampling interval");
      acceleration = prm.get_bool("Record acceleration");
      width        = acceleration ? 10 : 8;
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
                  parameter(s < n_given ? "Points" : "Lines") + ": station " +
                    std::to_string(s) + " at (" + format_number(points[s][0]) +
                    ", " + format_number(points[s][1]) +
                    ") m is outside the mesh.");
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
          base::write_whole_file(file_name,
                                 acceleration ?
                                   "t,station,x,y,ux,uy,vx,vy,ax,ay\n" :
                                   "t,station,x,y,ux,uy,vx,vy\n");
        }
      record(view);
    }

    void
    after_step(const View &view) override
    {
      if (records(view))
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
    /// The @p n comma-separated numbers of @p text, or an InputError naming
    /// @p key.
    std::vector<double>
    numbers(const std::string &text,
            const unsigned int n,
            const std::string &key,
            const std::string &form) const
    {
      const auto          words = Utilities::split_string_list(text, ',');
      std::vector<double> values;
      try
        {
          require(words.size() == n, "");
          for (const auto &w : words)
            values.push_back(Utilities::string_to_double(w));
        }
      catch (...)
        {
          throw InputError(parameter(key) + ": <" + text + "> is not " + form +
                           ".");
        }
      return values;
    }

    void
    add_line(const std::vector<double> &l)
    {
      const double length = std::hypot(l[2] - l[0], l[3] - l[1]);
      require(l[4] > 0 && length > 0,
              parameter("Lines") + ": a line needs two distinct ends and a "
                                   "spacing > 0.");
      const std::size_t n = std::size_t(length / l[4] * (1 + 1e-12)) + 1;
      require(n <= 100000,
              parameter("Lines") + ": " + std::to_string(n) +
                " stations on one line (at most 100000).");
      for (std::size_t k = 0; k < n; ++k)
        {
          const double s = k * l[4] / length;
          points.push_back(
            {{l[0] + s * (l[2] - l[0]), l[1] + s * (l[3] - l[1])}});
        }
    }

    /// Whether this step records: every n-th, or the first at or after
    /// each multiple of the sampling interval.
    bool
    records(const View &view) const
    {
      if (interval <= 0)
        return view.step_number() % every == 0;
      const double t = view.time(), dt = view.integrator().time_step();
      const double eps = 1e-9 * dt;
      return std::floor((t + eps) / interval) >
             std::floor((t - dt + eps) / interval);
    }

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
          double v[6], a[6] = {0, 0, 0, 0, 0, 0};
          view.integrator().cell_velocity(l.cell, v);
          if (acceleration)
            view.integrator().cell_acceleration(l.cell, a);
          std::array<double, 10> row = {{view.time(),
                                         double(l.station),
                                         points[l.station][0],
                                         points[l.station][1]}};
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int d = 0; d < 2; ++d)
              {
                row[4 + d] +=
                  l.weight[i] * u[6 * std::size_t(l.cell) + 2 * i + d];
                row[6 + d] += l.weight[i] * v[2 * i + d];
                row[8 + d] += l.weight[i] * a[2 * i + d];
              }
          buffer.insert(buffer.end(), row.begin(), row.begin() + width);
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
        for (std::size_t k = 0; k + width <= part.size(); k += width)
          rows.emplace_back(part.begin() + k, part.begin() + k + width);
      std::sort(rows.begin(), rows.end());
      std::ostringstream out;
      out << std::setprecision(15);
      for (const auto &r : rows)
        {
          out << r[0] << "," << std::size_t(r[1]);
          for (unsigned int k = 2; k < width; ++k)
            out << "," << r[k];
          out << "\n";
        }
      base::append_rows(file_name, out.str());
    }

    std::vector<std::array<double, 2>> points;
    std::size_t                        n_given      = 0; ///< from Points
    unsigned int                       every        = 1;
    double                             interval     = 0;
    bool                               acceleration = false;
    unsigned int                       width        = 8; ///< values per row
    std::vector<Located>               local;
    std::vector<double>                buffer;
    std::string                        file_name;
    bool                               writer = false;
  };

  FRACAS_REGISTER_POSTPROCESSOR(
    Stations,
    "stations",
    "Receivers at given points and along lines: displacement, velocity and "
    "optionally acceleration, every n steps or at a sampling interval, in "
    "stations/stations.csv (t,station,x,y,ux,uy,vx,vy[,ax,ay]) [s, m, m/s, "
    "m/s^2].")
} // namespace fracas::postprocess
