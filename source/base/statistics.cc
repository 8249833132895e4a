#include <fracas/base/atomic_file.h>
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

  void
  Statistics::serialize_state(base::StateArchive &archive)
  {
    base::StateArchive::Scope scope(archive, "statistics");
    archive.io("header", header);
    std::vector<std::string> names;
    std::vector<double>      values;
    for (const auto &entry : last_row)
      {
        names.push_back(entry.first);
        values.push_back(entry.second);
      }
    archive.io("last_row", names);
    archive.io("last_row_values", values);
    if (file.is_open())
      {
        file.flush();
        if (!archive.saving())
          file.close(); // serialize_file rewrites it
      }
    base::serialize_file(archive, "file", name, !name.empty());
    if (archive.saving())
      return;
    last_row.clear();
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
      last_row.emplace_back(names[i], values[i]);
    if (name.empty())
      return;
    if (!header.empty())
      file.open(name, std::ios::app);
  }
} // namespace fracas
