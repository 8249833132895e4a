#include <deal.II/base/mpi.h>

#include <fracas/base/checkpoint.h>
#include <fracas/base/input_error.h>

#include <hdf5.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fracas::base
{
  namespace
  {
    constexpr const char *format_name = "fracas checkpoint 1";

    int
    rank_of(MPI_Comm comm)
    {
      return static_cast<int>(dealii::Utilities::MPI::this_mpi_process(comm));
    }

    int
    ranks_of(MPI_Comm comm)
    {
      return static_cast<int>(dealii::Utilities::MPI::n_mpi_processes(comm));
    }

    /// Thrown by the HDF5 helpers on rank 0; turned into one InputError on
    /// every rank.
    struct Hdf5Failure : std::runtime_error
    {
      using std::runtime_error::runtime_error;
    };

    hid_t
    checked(const hid_t id, const std::string &what)
    {
      if (id < 0)
        throw Hdf5Failure(what);
      return id;
    }

    void
    checked_status(const herr_t status, const std::string &what)
    {
      if (status < 0)
        throw Hdf5Failure(what);
    }

    /// Closes an HDF5 handle at the end of its scope.
    class Handle
    {
    public:
      Handle(const hid_t id, herr_t (*close)(hid_t))
        : id(id)
        , close(close)
      {}
      ~Handle()
      {
        if (id >= 0)
          close(id);
      }
      Handle(const Handle &) = delete;
      Handle &
      operator=(const Handle &) = delete;
      operator hid_t() const
      {
        return id;
      }

    private:
      hid_t id;
      herr_t (*close)(hid_t);
    };

    void
    write_dataset(const hid_t        location,
                  const std::string &name,
                  const hid_t        type,
                  const void        *data,
                  const hsize_t      n)
    {
      Handle space(checked(H5Screate_simple(1, &n, nullptr), "dataspace"),
                   H5Sclose);
      Handle set(checked(H5Dcreate2(location,
                                    name.c_str(),
                                    type,
                                    space,
                                    H5P_DEFAULT,
                                    H5P_DEFAULT,
                                    H5P_DEFAULT),
                         "dataset " + name),
                 H5Dclose);
      if (n > 0)
        checked_status(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                       "writing " + name);
    }

    /// A 1-D dataset's values (@p element bytes each).
    std::vector<char>
    read_dataset(const hid_t        location,
                 const std::string &name,
                 const hid_t        type,
                 const std::size_t  element)
    {
      Handle  set(checked(H5Dopen2(location, name.c_str(), H5P_DEFAULT),
                         "dataset " + name),
                 H5Dclose);
      Handle  space(checked(H5Dget_space(set), "dataspace of " + name),
                   H5Sclose);
      hsize_t n = 0;
      if (H5Sget_simple_extent_ndims(space) != 1)
        throw Hdf5Failure("dataset " + name + " is not 1-D");
      H5Sget_simple_extent_dims(space, &n, nullptr);
      std::vector<char> out(n * element);
      if (n > 0)
        checked_status(
          H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
          "reading " + name);
      return out;
    }

    template <typename T>
    void
    write_attribute(const hid_t location, const char *name, const T value)
    {
      const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE :
                         sizeof(T) == 8            ? H5T_NATIVE_UINT64 :
                                                     H5T_NATIVE_UINT32;
      Handle      space(checked(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
      Handle      attribute(
        checked(
          H5Acreate2(location, name, type, space, H5P_DEFAULT, H5P_DEFAULT),
          std::string("attribute ") + name),
        H5Aclose);
      checked_status(H5Awrite(attribute, type, &value),
                     std::string("attribute ") + name);
    }

    template <typename T>
    T
    read_attribute(const hid_t location, const char *name)
    {
      const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE :
                         sizeof(T) == 8            ? H5T_NATIVE_UINT64 :
                                                     H5T_NATIVE_UINT32;
      Handle      attribute(checked(H5Aopen(location, name, H5P_DEFAULT),
                               std::string("attribute ") + name),
                       H5Aclose);
      T           value{};
      checked_status(H5Aread(attribute, type, &value),
                     std::string("attribute ") + name);
      return value;
    }

    void
    write_text(const hid_t location, const char *name, const std::string &s)
    {
      write_dataset(location, name, H5T_NATIVE_CHAR, s.data(), s.size());
    }

    std::string
    read_text(const hid_t location, const char *name)
    {
      const std::vector<char> c =
        read_dataset(location, name, H5T_NATIVE_CHAR, 1);
      return std::string(c.begin(), c.end());
    }

    /// The same on every rank: rank 0's @p message, empty if it had none.
    std::string
    agree_on_error(MPI_Comm comm, std::string message)
    {
      return dealii::Utilities::MPI::broadcast(comm, message, 0);
    }

    int
    as_count(const std::size_t n)
    {
      if (n > static_cast<std::size_t>(INT_MAX))
        throw InputError("A checkpoint entry of " + std::to_string(n) +
                         " bytes on one rank is above MPI's 2 GB limit.");
      return static_cast<int>(n);
    }

    std::string
    file_name(const std::string &directory, const std::uint64_t step)
    {
      std::ostringstream s;
      s << directory << "/checkpoint-" << std::setw(10) << std::setfill('0')
        << step << ".h5";
      return s.str();
    }

    /// Removes all but the newest @p keep checkpoint-*.h5 of @p directory.
    void
    remove_older(const std::string &directory, const unsigned int keep)
    {
      namespace fs = std::filesystem;
      std::vector<fs::path> found;
      for (const auto &entry : fs::directory_iterator(directory))
        {
          const std::string name = entry.path().filename().string();
          if (name.rfind("checkpoint-", 0) == 0 && name.size() > 3 &&
              name.substr(name.size() - 3) == ".h5")
            found.push_back(entry.path());
        }
      std::sort(found.begin(), found.end()); // zero-padded step numbers
      for (std::size_t i = 0; i + keep < found.size(); ++i)
        fs::remove(found[i]);
    }

    /// Rank 0: writes the header of the file.
    void
    write_header(const hid_t file, const CheckpointInfo &info, std::size_t n)
    {
      write_text(file, "format", format_name);
      write_attribute(file, "step", std::uint64_t(info.step));
      write_attribute(file, "time", info.time);
      write_attribute(file, "ranks", std::uint32_t(info.ranks));
      write_attribute(file, "mesh_hash", std::uint64_t(info.mesh_hash));
      write_attribute(file, "cells", std::uint64_t(info.cells));
      write_attribute(file, "entries", std::uint64_t(n));
      write_text(file, "parameters", info.parameters);
    }
  } // namespace

  std::uint64_t
  hash_bytes(const void *data, const std::size_t n, std::uint64_t seed)
  {
    const unsigned char *c = static_cast<const unsigned char *>(data);
    for (std::size_t i = 0; i < n; ++i)
      {
        seed ^= c[i];
        seed *= 1099511628211ull;
      }
    return seed;
  }

  std::string
  write_checkpoint(MPI_Comm              comm,
                   const std::string    &directory,
                   const CheckpointInfo &info,
                   const StateArchive   &archive,
                   const unsigned int    keep)
  {
    const int   rank = rank_of(comm), ranks = ranks_of(comm);
    const auto &entries = archive.entries();
    // Every rank must list the same entries.
    std::uint64_t names = 0;
    for (const auto &e : entries)
      names = hash_bytes(e.name.data(), e.name.size(), names);
    if (dealii::Utilities::MPI::min(names, comm) !=
        dealii::Utilities::MPI::max(names, comm))
      throw std::logic_error("write_checkpoint: the ranks list other entries.");

    const std::string final_name = file_name(directory, info.step);
    const std::string temporary =
      directory + "/.checkpoint-" + std::to_string(info.step) + ".h5.tmp";
    std::string error;
    hid_t       file = -1;
    if (rank == 0)
      try
        {
          std::filesystem::create_directories(directory);
          H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
          file = checked(H5Fcreate(temporary.c_str(),
                                   H5F_ACC_TRUNC,
                                   H5P_DEFAULT,
                                   H5P_DEFAULT),
                         "creating the file");
          write_header(file, info, entries.size());
          checked(H5Gclose(checked(
                    H5Gcreate2(
                      file, "entries", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    "group entries")),
                  "group entries");
        }
      catch (const std::exception &e)
        {
          error = e.what();
        }
    error                             = agree_on_error(comm, error);
    const bool                 opened = error.empty(); // the same on every rank
    std::vector<int>           counts(ranks), displacements(ranks);
    std::vector<char>          gathered;
    std::vector<std::uint64_t> offsets(ranks + 1);
    for (std::size_t k = 0; opened && k < entries.size(); ++k)
      {
        const StateArchive::Entry &e = entries[k];
        const int                  n = as_count(e.bytes.size());
        MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
        if (rank == 0)
          {
            std::size_t total = 0;
            for (int r = 0; r < ranks; ++r)
              {
                displacements[r] = as_count(total);
                offsets[r]       = total;
                total += counts[r];
              }
            offsets[ranks] = total;
            gathered.resize(total);
          }
        MPI_Gatherv(e.bytes.data(),
                    n,
                    MPI_BYTE,
                    gathered.data(),
                    counts.data(),
                    displacements.data(),
                    MPI_BYTE,
                    0,
                    comm);
        if (rank == 0 && error.empty())
          try
            {
              const std::string group_name = "entries/" + std::to_string(k);
              Handle            group(checked(H5Gcreate2(file,
                                              group_name.c_str(),
                                              H5P_DEFAULT,
                                              H5P_DEFAULT,
                                              H5P_DEFAULT),
                                   group_name),
                           H5Gclose);
              write_text(group, "name", e.name);
              write_attribute(group, "element_size", e.element_size);
              write_dataset(group,
                            "offsets",
                            H5T_NATIVE_UINT64,
                            offsets.data(),
                            offsets.size());
              write_dataset(group,
                            "bytes",
                            H5T_NATIVE_UCHAR,
                            gathered.data(),
                            gathered.size());
            }
          catch (const std::exception &x)
            {
              error = x.what();
            }
      }
    if (rank == 0 && file >= 0)
      {
        // Marked complete last: a file without the mark is refused.
        if (error.empty())
          try
            {
              write_attribute(file, "complete", std::uint32_t(1));
              checked_status(H5Fflush(file, H5F_SCOPE_GLOBAL), "flushing");
            }
          catch (const std::exception &x)
            {
              error = x.what();
            }
        if (H5Fclose(file) < 0 && error.empty())
          error = "closing the file";
        if (error.empty())
          try
            {
              std::filesystem::rename(temporary, final_name);
              remove_older(directory, keep);
            }
          catch (const std::exception &x)
            {
              error = x.what();
            }
      }
    error = agree_on_error(comm, error);
    if (!error.empty())
      throw InputError("Cannot write the checkpoint " + final_name + " (" +
                       error + "): check Output/Directory and the free space.");
    return final_name;
  }

  namespace
  {
    /// Rank 0: the whole file, every entry with its ranks' offsets.
    struct FileContents
    {
      CheckpointInfo                          info;
      std::vector<std::string>                names;
      std::vector<std::uint32_t>              element_sizes;
      std::vector<std::vector<std::uint64_t>> offsets;
      std::vector<std::vector<char>>          bytes;
    };

    FileContents
    read_file(const std::string &name)
    {
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
      if (H5Fis_hdf5(name.c_str()) <= 0)
        throw Hdf5Failure("not an HDF5 file (or truncated)");
      Handle file(checked(H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
                          "HDF5 cannot open it (truncated or damaged)"),
                  H5Fclose);
      if (H5Lexists(file, "format", H5P_DEFAULT) <= 0 ||
          read_text(file, "format") != format_name)
        throw Hdf5Failure("not a fracas checkpoint");
      if (H5Aexists(file, "complete") <= 0)
        throw Hdf5Failure("incomplete: its writing was interrupted");
      FileContents c;
      c.info.step           = read_attribute<std::uint64_t>(file, "step");
      c.info.time           = read_attribute<double>(file, "time");
      c.info.ranks          = read_attribute<std::uint32_t>(file, "ranks");
      c.info.mesh_hash      = read_attribute<std::uint64_t>(file, "mesh_hash");
      c.info.cells          = read_attribute<std::uint64_t>(file, "cells");
      c.info.parameters     = read_text(file, "parameters");
      const std::uint64_t n = read_attribute<std::uint64_t>(file, "entries");
      for (std::uint64_t k = 0; k < n; ++k)
        {
          const std::string group_name = "entries/" + std::to_string(k);
          Handle group(checked(H5Gopen2(file, group_name.c_str(), H5P_DEFAULT),
                               group_name),
                       H5Gclose);
          c.names.push_back(read_text(group, "name"));
          c.element_sizes.push_back(
            read_attribute<std::uint32_t>(group, "element_size"));
          const std::vector<char> o =
            read_dataset(group, "offsets", H5T_NATIVE_UINT64, 8);
          std::vector<std::uint64_t> offsets(o.size() / 8);
          std::memcpy(offsets.data(), o.data(), o.size());
          c.bytes.push_back(read_dataset(group, "bytes", H5T_NATIVE_UCHAR, 1));
          if (offsets.size() != c.info.ranks + 1 ||
              offsets.back() != c.bytes.back().size() ||
              !std::is_sorted(offsets.begin(), offsets.end()))
            throw Hdf5Failure("entry " + c.names.back() + " is damaged");
          c.offsets.push_back(std::move(offsets));
        }
      return c;
    }
  } // namespace

  StateArchive
  read_checkpoint(MPI_Comm comm, const std::string &name, CheckpointInfo &info)
  {
    const int    rank = rank_of(comm), ranks = ranks_of(comm);
    FileContents c;
    std::string  error;
    if (rank == 0)
      try
        {
          c = read_file(name);
          if (c.info.ranks != static_cast<std::uint32_t>(ranks))
            error = "written on " + std::to_string(c.info.ranks) +
                    " rank(s), this run has " + std::to_string(ranks) +
                    ": restart on the same rank count";
        }
      catch (const std::exception &e)
        {
          error = e.what();
        }
    error = agree_on_error(comm, error);
    if (!error.empty())
      throw InputError("Cannot restart from " + name + ": " + error + ".");

    // The header and the entries' names and sizes to every rank, then each
    // rank's bytes.
    info.step  = dealii::Utilities::MPI::broadcast(comm, c.info.step, 0);
    info.time  = dealii::Utilities::MPI::broadcast(comm, c.info.time, 0);
    info.ranks = dealii::Utilities::MPI::broadcast(comm, c.info.ranks, 0);
    info.mesh_hash =
      dealii::Utilities::MPI::broadcast(comm, c.info.mesh_hash, 0);
    info.cells = dealii::Utilities::MPI::broadcast(comm, c.info.cells, 0);
    info.parameters =
      dealii::Utilities::MPI::broadcast(comm, c.info.parameters, 0);
    const std::vector<std::string> names =
      dealii::Utilities::MPI::broadcast(comm, c.names, 0);
    const std::vector<std::uint32_t> sizes =
      dealii::Utilities::MPI::broadcast(comm, c.element_sizes, 0);
    StateArchive     archive(StateArchive::Mode::load);
    std::vector<int> counts(ranks), displacements(ranks);
    for (std::size_t k = 0; k < names.size(); ++k)
      {
        if (rank == 0)
          for (int r = 0; r < ranks; ++r)
            {
              displacements[r] = as_count(c.offsets[k][r]);
              counts[r] = as_count(c.offsets[k][r + 1] - c.offsets[k][r]);
            }
        int n = 0;
        MPI_Scatter(counts.data(), 1, MPI_INT, &n, 1, MPI_INT, 0, comm);
        StateArchive::Entry e{names[k], sizes[k], std::vector<char>(n)};
        MPI_Scatterv(rank == 0 ? c.bytes[k].data() : nullptr,
                     counts.data(),
                     displacements.data(),
                     MPI_BYTE,
                     e.bytes.data(),
                     n,
                     MPI_BYTE,
                     0,
                     comm);
        if (rank == 0)
          std::vector<char>().swap(c.bytes[k]);
        archive.add(std::move(e));
      }
    return archive;
  }
} // namespace fracas::base
