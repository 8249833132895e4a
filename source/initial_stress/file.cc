// sigma0 read from a file of values on a regular grid, interpolated
// bilinearly.

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/initial_stress/model.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace fracas::initial_stress
{
  /**
   * sigma0 on a regular grid from a text file: one line per grid point,
   * `x y sigma_xx sigma_yy sigma_xy' [m, Pa] (spaces or commas, `#' starts a
   * comment), every (x, y) of the grid present once, in any order. Between
   * grid points bilinear; outside the grid the nearest edge's value.
   */
  class File : public Model
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "File name",
        "",
        dealii::Patterns::FileName(),
        "The grid file: lines `x y sigma_xx sigma_yy sigma_xy' [m, Pa] on a "
        "regular grid; a relative path is from the working directory.");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      read(prm.get("File name"));
    }

    std::array<double, 3>
    stress(const double x, const double y) const override
    {
      const auto [i, s] = locate(xs, x);
      const auto [j, t] = locate(ys, y);
      std::array<double, 3> result{};
      for (unsigned int k = 0; k < 3; ++k)
        result[k] = (1 - s) * (1 - t) * value(i, j, k) +
                    s * (1 - t) * value(i + 1, j, k) +
                    (1 - s) * t * value(i, j + 1, k) +
                    s * t * value(i + 1, j + 1, k);
      return result;
    }

    void
    print(std::ostream &out) const override
    {
      Model::print(out);
      out << "Initial stress file: " << name << ", " << xs.size() << " x "
          << ys.size() << " grid on [" << xs.front() << ", " << xs.back()
          << "] x [" << ys.front() << ", " << ys.back() << "] m\n";
    }

  private:
    /// The cell of the grid coordinates @p g holding v and the local
    /// coordinate in it, clamped to [0, 1].
    static std::pair<std::size_t, double>
    locate(const std::vector<double> &g, const double v)
    {
      if (g.size() == 1)
        return {0, 0.0};
      const std::ptrdiff_t above =
        std::upper_bound(g.begin(), g.end(), v) - g.begin();
      const std::size_t i =
        std::clamp<std::ptrdiff_t>(above - 1, 0, std::ptrdiff_t(g.size()) - 2);
      const double s = (v - g[i]) / (g[i + 1] - g[i]);
      return {i, std::clamp(s, 0.0, 1.0)};
    }

    double
    value(const std::size_t i, const std::size_t j, const unsigned int k) const
    {
      const std::size_t ii = std::min(i, xs.size() - 1),
                        jj = std::min(j, ys.size() - 1);
      return values[3 * (jj * xs.size() + ii) + k];
    }

    void
    read(const std::string &file_name)
    {
      name                    = file_name;
      const std::string where = parameter("File name") + " = " + file_name;
      std::ifstream     in(file_name);
      require(in.good(), where + ": cannot be read.");
      std::map<std::pair<double, double>, std::array<double, 3>> rows;
      std::string                                                line;
      for (unsigned int number = 1; std::getline(in, line); ++number)
        {
          line = line.substr(0, line.find('#'));
          std::replace(line.begin(), line.end(), ',', ' ');
          if (line.find_first_not_of(" \t\r") == std::string::npos)
            continue; // blank or comment only
          std::istringstream words(line);
          double             v[5];
          unsigned int       n = 0;
          while (n < 5 && words >> v[n])
            ++n;
          std::string rest;
          require(n == 5 && !(words >> rest) &&
                    std::isfinite(v[0] + v[1] + v[2] + v[3] + v[4]),
                  where + ", line " + std::to_string(number) +
                    ": not `x y sigma_xx sigma_yy sigma_xy' (five numbers).");
          require(rows
                    .emplace(std::make_pair(v[0], v[1]),
                             std::array<double, 3>{{v[2], v[3], v[4]}})
                    .second,
                  where + ", line " + std::to_string(number) + ": (" +
                    format_number(v[0]) + ", " + format_number(v[1]) +
                    ") is given twice.");
        }
      xs.clear();
      ys.clear();
      for (const auto &r : rows)
        {
          xs.push_back(r.first.first);
          ys.push_back(r.first.second);
        }
      for (auto *g : {&xs, &ys})
        {
          std::sort(g->begin(), g->end());
          g->erase(std::unique(g->begin(), g->end()), g->end());
        }
      require(!rows.empty() && rows.size() == xs.size() * ys.size(),
              where + ": " + std::to_string(rows.size()) +
                " points are not a full grid of the " +
                std::to_string(xs.size()) + " x and " +
                std::to_string(ys.size()) + " y values they use.");
      values.assign(3 * rows.size(), 0.0);
      for (const auto &r : rows)
        {
          const std::size_t i =
            std::lower_bound(xs.begin(), xs.end(), r.first.first) - xs.begin();
          const std::size_t j =
            std::lower_bound(ys.begin(), ys.end(), r.first.second) - ys.begin();
          std::copy(r.second.begin(),
                    r.second.end(),
                    values.begin() + 3 * (j * xs.size() + i));
        }
    }

    std::string         name;
    std::vector<double> xs, ys, values;
  };

  FRACAS_REGISTER_INITIAL_STRESS(
    File,
    "file",
    "sigma0 from a text file of values on a regular grid (x y sigma_xx "
    "sigma_yy sigma_xy [m, Pa] per line), bilinear between grid points, the "
    "nearest edge's value outside.")
} // namespace fracas::initial_stress
