#include <fracas/base/statistics.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fracas
{
  void
  Statistics::open(const std::string &file_name)
  {
    // Created with its header and first row (end_row), so that no run
    // leaves an empty file; a directory that cannot be written fails here.
    name = file_name;
    if (!name.empty())
      {
        std::ofstream probe(name + ".tmp");
        if (!probe)
          throw std::runtime_error("Cannot write <" + name + ">.");
        probe.close();
        std::remove((name + ".tmp").c_str());
      }
  }

  void
  Statistics::begin_row(const double time, const unsigned long step)
  {
    row.clear();
    add("time", time);
    add("step", static_cast<double>(step));
  }

  void
  Statistics::add(const std::string &column, const double value)
  {
    row.emplace_back(column, value);
  }

  void
  Statistics::end_row()
  {
    if (header.empty())
      {
        for (const auto &entry : row)
          header.push_back(entry.first);
        if (!name.empty())
          {
            file.open(name);
            if (!file)
              throw std::runtime_error("Cannot write <" + name + ">.");
          }
        if (file.is_open())
          for (std::size_t i = 0; i < header.size(); ++i)
            file << header[i] << (i + 1 < header.size() ? "," : "\n");
      }
    if (row.size() != header.size())
      throw std::logic_error(
        "Statistics: a row with other columns than the first one.");
    for (std::size_t i = 0; i < row.size(); ++i)
      if (row[i].first != header[i])
        throw std::logic_error("Statistics: column <" + row[i].first +
                               "> out of order.");
    if (file.is_open())
      {
        // One write per row: a run killed mid-way leaves whole rows.
        std::ostringstream text;
        text << std::setprecision(10);
        for (std::size_t i = 0; i < row.size(); ++i)
          text << row[i].second << (i + 1 < row.size() ? "," : "\n");
        const std::string line = text.str();
        file.write(line.data(), line.size());
        file.flush();
      }
    last_row = row;
  }

  double
  Statistics::last(const std::string &column) const
  {
    for (const auto &entry : last_row)
      if (entry.first == column)
        return entry.second;
    return std::numeric_limits<double>::quiet_NaN();
  }
} // namespace fracas
