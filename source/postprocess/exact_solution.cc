#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/parsed_function.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/time_integrator.h>
#include <fracas/interfaces/interface_system.h>
#include <fracas/postprocess/postprocessor.h>

#include <cmath>
#include <sstream>

namespace fracas::postprocess
{
  using namespace dealii;

  /**
   * Compares the displacement with an exact solution u(x, y, t) inside a
   * region (lumped nodal quadrature): columns l2_error [m^2]^(1/2),
   * relative_l2_error, and centroid_x, the x-centroid of |u|^2 over the part
   * of the region with x > 0 (the position of a right-going pulse) [m].
   */
  class ExactSolution : public Postprocessor
  {
  public:
    ExactSolution()
      : exact(2)
    {}

    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Exact displacement");
      Functions::ParsedFunction<2>::declare_parameters(prm, 2);
      prm.leave_subsection();
      prm.declare_entry(
        "Region",
        "1",
        Patterns::Anything(),
        "muparser expression of x, y: the error is measured where it is > 0.");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      prm.enter_subsection("Exact displacement");
      exact.parse_parameters(prm);
      prm.leave_subsection();
      region_expression = prm.get("Region");
      try
        {
          region.initialize("x,y", region_expression, {});
          (void)region.value(Point<2>());
          (void)exact.value(Point<2>(), 0);
        }
      catch (const ExceptionBase &e)
        {
          throw InputError(
            "Postprocessors/exact solution: an expression does not parse: " +
            describe(e));
        }
    }

    std::string
    execute(const View &view, Statistics &statistics) override
    {
      const core::Cells &cells = view.offline_data().cells;
      const auto        &u     = view.integrator().displacement();
      exact.set_time(view.time());
      double sums[5] = {
        0, 0, 0, 0, 0}; // |e|^2, |u_exact|^2, x |u|^2, |u|^2 (x > 0)
      for (std::uint32_t c = 0; c < cells.n_owned; ++c)
        for (unsigned int i = 0; i < 3; ++i)
          {
            const Point<2> x(cells.coordinates[6 * c + 2 * i],
                             cells.coordinates[6 * c + 2 * i + 1]);
            if (region.value(x) <= 0)
              continue;
            const double w  = cells.area[c] / 3;
            const double ux = u[6 * c + 2 * i], uy = u[6 * c + 2 * i + 1];
            const double ex = exact.value(x, 0), ey = exact.value(x, 1);
            sums[0] += w * ((ux - ex) * (ux - ex) + (uy - ey) * (uy - ey));
            sums[1] += w * (ex * ex + ey * ey);
            if (x[0] > 0)
              {
                sums[2] += w * x[0] * (ux * ux + uy * uy);
                sums[3] += w * (ux * ux + uy * uy);
              }
          }
      Utilities::MPI::sum(ArrayView<const double>(sums, 4),
                          view.communicator(),
                          ArrayView<double>(sums, 4));
      const double error    = std::sqrt(sums[0]);
      const double relative = sums[1] > 0 ? error / std::sqrt(sums[1]) : 0.0;
      const double centroid = sums[3] > 0 ? sums[2] / sums[3] : 0.0;
      statistics.add("l2_error", error);
      statistics.add("relative_l2_error", relative);
      statistics.add("centroid_x", centroid);
      std::ostringstream line;
      line.precision(4);
      line << "relative L2 error " << relative << ", centroid x " << centroid
           << " m";
      return line.str();
    }

  private:
    Functions::ParsedFunction<2> exact;
    FunctionParser<2>            region;
    std::string                  region_expression;
  };

  FRACAS_REGISTER_POSTPROCESSOR(
    ExactSolution,
    "exact solution",
    "Columns l2_error, relative_l2_error of the displacement against an exact "
    "solution u(x, y, t) inside a region, and centroid_x of |u|^2 where x > 0 "
    "(the position of a right-going pulse) [m].")
} // namespace fracas::postprocess
