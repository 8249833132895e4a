#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/atomic_file.h>
#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/elastic_operator.h>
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

  namespace
  {
    /**
     * The fault law's points as the output sees them, in its convention: x
     * along the fault, slip = u(+y side) - u(-y side) along +x, shear
     * traction on the -y side along +x, normal traction tension positive;
     * times NaN until reached. Fields are read by name from the law.
     */
    struct FaultPoints
    {
      const std::vector<double> &x, &weight;
      std::vector<unsigned char> reported; ///< 1: this rank reports the point
      const std::vector<double> &slip, &slip_rate, &shear, &normal, &time_peak,
        &time_rate;

      /// The fields read here (declared by the law: checked at --validate).
      static constexpr std::array<interfaces::Field, 6> fields = {
        {interfaces::Field::slip,
         interfaces::Field::slip_rate,
         interfaces::Field::shear_traction,
         interfaces::Field::normal_traction,
         interfaces::Field::time_peak_strength,
         interfaces::Field::time_slip_rate}};

      static const std::vector<double> &
      field(const interfaces::InterfaceLaw &law, const unsigned int k)
      {
        return *law.field(fields[k]);
      }

      explicit FaultPoints(const View &view)
        : x(geometry(view).x)
        , weight(geometry(view).weight)
        , slip(field(law(view), 0))
        , slip_rate(field(law(view), 1))
        , shear(field(law(view), 2))
        , normal(field(law(view), 3))
        , time_peak(field(law(view), 4))
        , time_rate(field(law(view), 5))
      {
        const core::Interfaces &in = view.offline_data().interfaces;
        const auto             &g  = geometry(view);
        const std::uint32_t     begin =
          in.begin[static_cast<unsigned>(core::InterfaceClass::fault)];
        reported.resize(g.n());
        for (std::size_t p = 0; p < g.n(); ++p)
          reported[p] = in.owned[begin + p / g.n_per_interface] & 1;
      }

      static const core::PointGeometry &
      geometry(const View &view)
      {
        return view.offline_data()
          .points[static_cast<unsigned>(core::InterfaceClass::fault)];
      }

      static const interfaces::InterfaceLaw &
      law(const View &view)
      {
        const auto *l = view.interfaces().law(core::InterfaceClass::fault);
        require(
          l != nullptr,
          "Postprocessors/List of postprocessors: `fault' needs Interfaces/Fault law (not `none').");
        return *l;
      }
    };
  } // namespace

  /**
   * The main fault's output (needs Interfaces/Fault law): receivers,
   * slip-rate field, rupture times, final slip, and statistics columns. All
   * in fault/ of the output directory (receivers interpolated linearly
   * between the integration points); slip is u(+y) - u(-y) along +x beyond
   * the elastic-loading spring, tractions total, tension positive.
   */
  class FaultOutput : public Postprocessor
  {
  public:
    std::vector<interfaces::FieldNeed>
    required_fields() const override
    {
      std::vector<interfaces::FieldNeed> needs;
      for (const auto f : FaultPoints::fields)
        needs.push_back({core::InterfaceClass::fault, f});
      return needs;
    }

    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Receivers",
        "3000, 6000, 9000, 12000",
        Patterns::List(Patterns::Double()),
        "x of the fault receivers [m], interpolated linearly between the fault integration points.");
      prm.declare_entry("Every n steps",
                        "1",
                        Patterns::Integer(1),
                        "Receivers record every n-th step [-].");
      prm.declare_entry(
        "Slip rate field interval",
        "0.05",
        Patterns::Anything(),
        "Time between rows of fault/slip_rate_xt.csv [s], an expression that may use "
        "the constants of Time/End time (e.g. `0.05*R0/cs'); 0: none.");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      receiver_x.clear();
      for (const std::string &x :
           Utilities::split_string_list(prm.get("Receivers")))
        receiver_x.push_back(Utilities::string_to_double(x));
      every = prm.get_integer("Every n steps");
      field_interval =
        evaluate_expression(parameter("Slip rate field interval"),
                            prm.get("Slip rate field interval"),
                            constants);
      require(field_interval >= 0,
              parameter("Slip rate field interval") + ": must be >= 0.");
    }

    bool
    needs_every_step() const override
    {
      return true;
    }

    void
    initialize(const View &view) override
    {
      points              = std::make_unique<FaultPoints>(view);
      const auto    &pts  = *points;
      const MPI_Comm comm = view.communicator();
      rank                = Utilities::MPI::this_mpi_process(comm);
      for (double &x : receiver_x)
        x *= view.length_unit();
      mine.clear();
      for (const double xr : receiver_x)
        mine.push_back(locate(pts, xr, comm));
      dir = view.output_directory() + "/fault";
      if (rank == 0)
        {
          std::filesystem::create_directories(dir);
          base::write_whole_file(
            dir + "/receivers.csv",
            "t,x,slip,slip_rate,shear_traction,normal_traction\n");
          if (field_interval > 0)
            base::write_whole_file(dir + "/slip_rate_xt.csv",
                                   "t,x,slip_rate\n");
        }
      next_field = 0;
      after_step(view);
    }

    void
    after_step(const View &view) override
    {
      const auto &pts = *points;
      if (view.step_number() % every == 0)
        for (std::size_t r = 0; r < mine.size(); ++r)
          if (mine[r].left >= 0)
            {
              const Receiver &c   = mine[r];
              const auto      mix = [&](const std::vector<double> &v) {
                return (1 - c.weight) * v[c.left] + c.weight * v[c.right];
              };
              buffer.insert(buffer.end(),
                            {view.time(),
                             receiver_x[r],
                             mix(pts.slip),
                             mix(pts.slip_rate),
                             mix(pts.shear),
                             mix(pts.normal)});
            }
      if (field_interval > 0 &&
          view.time() >= next_field - 1e-6 * view.time_step())
        {
          for (std::size_t p = 0; p < pts.x.size(); ++p)
            if (pts.reported[p])
              field.insert(field.end(),
                           {view.time(), pts.x[p], pts.slip_rate[p]});
          next_field += field_interval;
        }
    }

    std::string
    execute(const View &view, Statistics &statistics) override
    {
      flush(view);
      const auto &pts      = *points;
      double      front[2] = {std::numeric_limits<double>::max(),
                              -std::numeric_limits<double>::max()};
      double      max_rate = 0, moment = 0;
      for (std::size_t p = 0; p < pts.x.size(); ++p)
        if (pts.reported[p])
          {
            if (!std::isnan(pts.time_peak[p]))
              {
                front[0] = std::min(front[0], pts.x[p]);
                front[1] = std::max(front[1], pts.x[p]);
              }
            max_rate = std::max(max_rate, std::abs(pts.slip_rate[p]));
            moment += view.material().mu() * pts.slip[p] * pts.weight[p];
          }
      const MPI_Comm comm = view.communicator();
      front[0]            = Utilities::MPI::min(front[0], comm);
      front[1]            = Utilities::MPI::max(front[1], comm);
      max_rate            = Utilities::MPI::max(max_rate, comm);
      moment              = Utilities::MPI::sum(moment, comm);
      const bool started  = front[0] <= front[1];
      statistics.add("rupture_front_left", started ? front[0] : 0.0);
      statistics.add("rupture_front_right", started ? front[1] : 0.0);
      statistics.add("max_slip_rate", max_rate);
      statistics.add("seismic_moment", moment);
      std::ostringstream line;
      line.precision(4);
      line << "rupture " << (started ? front[0] : 0.0) << " .. "
           << (started ? front[1] : 0.0) << " m, max slip rate " << max_rate
           << " m/s";
      return line.str();
    }

    void
    finalize(const View &view) override
    {
      flush(view);
      const auto &pts = *points;
      const auto &law = FaultPoints::law(view);
      // rupture_time.csv and final_slip.csv, and point_state.csv: x and every
      // per-point field of the law, sorted by x.
      std::vector<std::string> names = {"time_peak_strength", "time_slip_rate"};
      std::vector<const std::vector<double> *> columns = {
        law.field(interfaces::Field::time_peak_strength),
        law.field(interfaces::Field::time_slip_rate)};
      // The others by name (the order of the files before the fields were
      // typed).
      std::vector<std::pair<std::string, const std::vector<double> *>> others;
      for (std::size_t f = 0; f < interfaces::n_fields; ++f)
        {
          const auto field = interfaces::Field(f);
          if (field != interfaces::Field::time_peak_strength &&
              field != interfaces::Field::time_slip_rate && law.field(field))
            others.emplace_back(interfaces::field_name(field),
                                law.field(field));
        }
      std::sort(others.begin(), others.end());
      for (const auto &[name, column] : others)
        {
          names.push_back(name);
          columns.push_back(column);
        }
      const std::size_t   width = 1 + columns.size();
      std::vector<double> rows;
      for (std::size_t p = 0; p < pts.x.size(); ++p)
        if (pts.reported[p])
          {
            rows.push_back(pts.x[p]);
            for (const auto *c : columns)
              rows.push_back((*c)[p]);
          }
      const auto all = Utilities::MPI::gather(view.communicator(), rows, 0);
      if (rank != 0)
        return;
      std::vector<std::vector<double>> sorted;
      for (const auto &part : all)
        for (std::size_t k = 0; k + width <= part.size(); k += width)
          sorted.emplace_back(part.begin() + k, part.begin() + k + width);
      std::sort(sorted.begin(), sorted.end());
      const auto column = [&](const std::string &name) {
        return 1 + std::size_t(std::find(names.begin(), names.end(), name) -
                               names.begin());
      };
      base::AtomicFile times_file(dir + "/rupture_time.csv"),
        slip_file(dir + "/final_slip.csv"),
        state_file(dir + "/point_state.csv");
      std::ofstream &times = times_file.stream(), &slip = slip_file.stream(),
                    &state = state_file.stream();
      times << "x,t_peak_strength,t_slip_rate\n" << std::setprecision(10);
      slip << "x,slip\n" << std::setprecision(10);
      state << "x" << std::setprecision(10);
      for (const std::string &name : names)
        state << "," << name;
      state << "\n";
      for (const auto &r : sorted)
        {
          times << r[0] << "," << r[1] << "," << r[2] << "\n";
          slip << r[0] << "," << r[column("slip")] << "\n";
          for (std::size_t c = 0; c < width; ++c)
            state << r[c] << (c + 1 < width ? "," : "\n");
        }
      times_file.commit();
      slip_file.commit();
      state_file.commit();
    }

    void
    serialize_state(base::StateArchive &archive) override
    {
      archive.io("buffer", buffer);
      archive.io("field", field);
      archive.io("next_field", next_field);
      base::serialize_file(archive,
                           "receivers.csv",
                           dir + "/receivers.csv",
                           rank == 0);
      if (field_interval > 0)
        base::serialize_file(archive,
                             "slip_rate_xt.csv",
                             dir + "/slip_rate_xt.csv",
                             rank == 0);
    }

  private:
    /// Gathers the buffered rows on rank 0 and appends them.
    void
    flush(const View &view)
    {
      append(view, buffer, 6, "/receivers.csv");
      if (field_interval > 0)
        append(view, field, 3, "/slip_rate_xt.csv");
    }

    void
    append(const View          &view,
           std::vector<double> &rows,
           const unsigned int   width,
           const std::string   &name)
    {
      const auto all = Utilities::MPI::gather(view.communicator(), rows, 0);
      rows.clear();
      if (rank != 0)
        return;
      std::vector<std::vector<double>> sorted;
      for (const auto &part : all)
        for (std::size_t k = 0; k + width <= part.size(); k += width)
          sorted.emplace_back(part.begin() + k, part.begin() + k + width);
      std::sort(sorted.begin(), sorted.end());
      std::ostringstream out;
      out << std::setprecision(10);
      for (const auto &r : sorted)
        for (unsigned int c = 0; c < width; ++c)
          out << r[c] << (c + 1 < width ? "," : "\n");
      base::append_rows(dir + name, out.str());
    }


    std::vector<double> receiver_x;
    unsigned int        every          = 1;
    double              field_interval = 0.05, next_field = 0;
    /// A receiver on this rank: linear interpolation between two points.
    struct Receiver
    {
      int    left = -1, right = -1; ///< point indices; -1: on another rank
      double weight = 0;            ///< of the right point
    };

    /**
     * The points that bracket x on this rank (interpolated linearly), else
     * the nearest; the rank that does best takes the receiver (ties to the
     * lowest rank).
     */
    static Receiver
    locate(const FaultPoints &pts, const double x, const MPI_Comm comm)
    {
      int left = -1, right = -1, nearest = -1;
      for (std::size_t p = 0; p < pts.x.size(); ++p)
        if (pts.reported[p])
          {
            if (pts.x[p] <= x && (left < 0 || pts.x[p] > pts.x[left]))
              left = p;
            if (pts.x[p] >= x && (right < 0 || pts.x[p] < pts.x[right]))
              right = p;
            if (nearest < 0 ||
                std::abs(pts.x[p] - x) < std::abs(pts.x[nearest] - x))
              nearest = p;
          }
      Receiver mine;
      double   badness = std::numeric_limits<double>::max();
      if (left >= 0 && right >= 0)
        {
          const double width = pts.x[right] - pts.x[left];
          mine = {left, right, width > 0 ? (x - pts.x[left]) / width : 0.0};
          badness =
            0.5 * width; // any bracket beats a nearest point further than it
        }
      else if (nearest >= 0)
        {
          mine    = {nearest, nearest, 0.0};
          badness = 1e6 + std::abs(pts.x[nearest] - x);
        }
      struct
      {
        double badness;
        int    rank;
      } local{badness, int(Utilities::MPI::this_mpi_process(comm))}, global{};
      MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm);
      return global.rank == local.rank ? mine : Receiver();
    }

    std::vector<Receiver>        mine;
    std::unique_ptr<FaultPoints> points;
    std::vector<double>          buffer, field;
    std::string                  dir;
    unsigned int                 rank = 0;
  };

  FRACAS_REGISTER_POSTPROCESSOR(
    FaultOutput,
    "fault",
    "The main fault: fault/receivers.csv (t,x,slip,slip_rate,shear_traction,"
    "normal_traction), fault/slip_rate_xt.csv, fault/rupture_time.csv "
    "(x,t_peak_strength,t_slip_rate), fault/final_slip.csv, fault/point_state.csv "
    "(x and every per-point field of the fault law at the end, SI units; with the "
    "energy postprocessor also dissipated: the work of the total traction on the jump "
    "[J/m^2], frictional_work, heat [J/m^2], normal_slip_integral int |sigma_n| ds [Pa m], "
    "normal_weakening_integral int |sigma_n| min(s, D_c) ds [Pa m^2]); statistics columns "
    "rupture_front_left/right [m], max_slip_rate [m/s], seismic_moment [N].")
} // namespace fracas::postprocess
