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

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fracas::postprocess
{
  using namespace dealii;

  namespace
  {
    constexpr unsigned int n_bins = 18; // 10-degree bins of [0, 180) degrees

    enum Type
    {
      tensile = 0,
      shear   = 1,
      mixed   = 2
    };

    Type
    type_of(const Fracture &f)
    {
      return f.type >= 0.9 ? tensile : (f.type <= 0.1 ? shear : mixed);
    }

    unsigned int
    bin_of(const double x0, const double y0, const double x1, const double y1)
    {
      double angle = std::atan2(y1 - y0, x1 - x0) * 180 / M_PI;
      if (angle < 0)
        angle += 180;
      return std::min(n_bins - 1, static_cast<unsigned int>(angle / 10));
    }
  } // namespace

  /**
   * The paper's fracture statistics (its Figures 6-8 and 14): the fractions
   * of tensile (D_T >= 0.9), shear (<= 0.1) and mixed fractures by length,
   * the share of fracture length on the extensional side of the fault, and
   * the damage-zone width there at given x; at the end the orientation
   * histograms per type (10-degree bins, each normalised by the total
   * fracture length) beside that of all potential failure planes of the
   * mesh. A fracture is an activated breakable interface with D above the
   * threshold. The extensional side of a tip is where the fault-parallel
   * normal stress rises ahead of it: for an initial shear traction tau0 > 0
   * on the fault (the +y side driven along +x), the -y side of the tip that
   * runs to +x and the +y side of the one that runs to -x, i.e. x y tau0 < 0.
   */
  class FractureStatistics : public Postprocessor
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
        "0.01",
        Patterns::Double(0, 1),
        "Fractures are the interfaces whose largest point damage exceeds this "
        "(the paper: D >= 0.01) [-].");
      prm.declare_entry(
        "Profile positions",
        "5*R0, 10*R0, 20*R0",
        Patterns::Anything(),
        "x of the damage-zone width profiles [m], comma-separated expressions "
        "(with the constants of the initial-stress model, e.g. R0).");
      prm.declare_entry(
        "Profile half-width",
        "0.5*R0",
        Patterns::Anything(),
        "Fractures whose midpoint is within this of a profile's x count for its "
        "width [m], an expression.");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      threshold = prm.get_double("Damage threshold");
      positions.clear();
      for (const std::string &x :
           Utilities::split_string_list(prm.get("Profile positions")))
        positions.push_back(
          evaluate_expression(parameter("Profile positions"), x, constants));
      half_width = evaluate_expression(parameter("Profile half-width"),
                                       prm.get("Profile half-width"),
                                       constants);
      r0         = constants.count("R0") ? constants.at("R0") : 0.0;
    }

    void
    initialize(const View &view) override
    {
      (void)collect_fractures(view, threshold); // checks the breakable law
      const auto &sigma = view.initial_stress().reference();
      tau0_sign         = sigma[2] >= 0 ? 1.0 : -1.0;
      // The potential failure planes: every breakable interface.
      const auto        &data = view.offline_data();
      const auto        &in   = data.interfaces;
      const unsigned int k =
        static_cast<unsigned>(core::InterfaceClass::breakable);
      planes.fill(0);
      for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
        if (in.owned[i] & 1)
          {
            const double *xm =
              &data.cells.coordinates[6 * std::size_t(in.cell_minus[i])];
            const std::uint8_t *n = &in.nodes[4 * std::size_t(i)];
            planes[bin_of(xm[2 * n[0]],
                          xm[2 * n[0] + 1],
                          xm[2 * n[1]],
                          xm[2 * n[1] + 1])] += in.length[i];
          }
      MPI_Allreduce(MPI_IN_PLACE,
                    planes.data(),
                    n_bins,
                    MPI_DOUBLE,
                    MPI_SUM,
                    view.communicator());
    }

    std::string
    execute(const View &view, Statistics &statistics) override
    {
      const Summary s     = summarise(view);
      const double  total = s.length[0] + s.length[1] + s.length[2];
      statistics.add("fracture_fraction_tensile",
                     total > 0 ? s.length[tensile] / total : 0.0);
      statistics.add("fracture_fraction_shear",
                     total > 0 ? s.length[shear] / total : 0.0);
      statistics.add("fracture_fraction_mixed",
                     total > 0 ? s.length[mixed] / total : 0.0);
      statistics.add("fracture_extensional_share",
                     total > 0 ? s.extensional / total : 0.0);
      for (std::size_t k = 0; k < positions.size(); ++k)
        statistics.add("damage_zone_width_" + label(k), s.width[k]);
      std::ostringstream line;
      line.precision(3);
      line << "fractures " << total << " m: tensile "
           << (total > 0 ? s.length[tensile] / total : 0) << ", shear "
           << (total > 0 ? s.length[shear] / total : 0) << ", extensional side "
           << (total > 0 ? s.extensional / total : 0);
      return line.str();
    }

    void
    finalize(const View &view) override
    {
      const Summary s = summarise(view);
      if (Utilities::MPI::this_mpi_process(view.communicator()) != 0)
        return;
      const double total      = s.length[0] + s.length[1] + s.length[2];
      double       all_planes = 0;
      for (const double p : planes)
        all_planes += p;
      base::AtomicFile file(view.output_directory() +
                            "/fracture_orientation.csv");
      std::ofstream   &out = file.stream();
      out
        << "angle_min_deg,angle_max_deg,tensile,shear,mixed,all_fractures,potential_planes\n"
        << std::setprecision(8);
      for (unsigned int b = 0; b < n_bins; ++b)
        {
          const double norm = total > 0 ? 1 / total : 0;
          out << 10 * b << "," << 10 * (b + 1) << ","
              << s.bins[tensile][b] * norm << "," << s.bins[shear][b] * norm
              << "," << s.bins[mixed][b] * norm << ","
              << (s.bins[0][b] + s.bins[1][b] + s.bins[2][b]) * norm << ","
              << (all_planes > 0 ? planes[b] / all_planes : 0) << "\n";
        }
      file.commit();
    }

  private:
    struct Summary
    {
      std::array<double, 3>                     length{};
      std::array<std::array<double, n_bins>, 3> bins{};
      double                                    extensional = 0;
      std::vector<double>                       width;
    };

    std::string
    label(const std::size_t k) const
    {
      std::ostringstream name;
      if (r0 > 0)
        name << positions[k] / r0 << "R0";
      else
        name << positions[k] << "m";
      return name.str();
    }

    Summary
    summarise(const View &view) const
    {
      Summary s;
      s.width.assign(positions.size(), 0.0);
      for (const auto &f : collect_fractures(view, threshold))
        {
          const Type   t  = type_of(f);
          const double xm = 0.5 * (f.x0 + f.x1), ym = 0.5 * (f.y0 + f.y1);
          s.length[t] += f.length;
          s.bins[t][bin_of(f.x0, f.y0, f.x1, f.y1)] += f.length;
          const bool extensional = xm * ym * tau0_sign < 0;
          if (extensional)
            {
              s.extensional += f.length;
              for (std::size_t k = 0; k < positions.size(); ++k)
                if (std::abs(std::abs(xm) - positions[k]) <= half_width)
                  s.width[k] = std::max(s.width[k], std::abs(ym));
            }
        }
      const MPI_Comm comm = view.communicator();
      MPI_Allreduce(
        MPI_IN_PLACE, s.length.data(), 3, MPI_DOUBLE, MPI_SUM, comm);
      for (auto &b : s.bins)
        MPI_Allreduce(
          MPI_IN_PLACE, b.data(), n_bins, MPI_DOUBLE, MPI_SUM, comm);
      s.extensional = Utilities::MPI::sum(s.extensional, comm);
      for (auto &w : s.width)
        w = Utilities::MPI::max(w, comm);
      return s;
    }

    double              threshold = 0.01, half_width = 0, r0 = 0, tau0_sign = 1;
    std::vector<double> positions;
    std::array<double, n_bins> planes{};
  };

  FRACAS_REGISTER_POSTPROCESSOR(
    FractureStatistics,
    "fracture statistics",
    "The paper's fracture statistics (needs a Breakable law): statistics columns "
    "fracture_fraction_tensile/shear/mixed (by length; D_T >= 0.9, <= 0.1, between), "
    "fracture_extensional_share (x y tau0 < 0), damage_zone_width_<x> on the extensional "
    "side [m] at the profile positions; fracture_orientation.csv at the end: 10-degree "
    "orientation bins per type, normalised by the total fracture length, beside the "
    "histogram of all potential failure planes.")
} // namespace fracas::postprocess
