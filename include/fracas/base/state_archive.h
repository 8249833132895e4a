#ifndef fracas_base_state_archive_h
#define fracas_base_state_archive_h

#include <fracas/base/input_error.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace fracas::base
{
  /**
   * A run's mutable state by name, this rank's share: what a checkpoint
   * holds (base/checkpoint.h writes it to HDF5 and reads it back). Each part
   * of a run lists its state once, in serialize_state(StateArchive &), with
   * io(name, member): the same call saves the member when the archive is
   * saving and restores it when it is loading, so what is saved and what is
   * restored cannot drift apart. Names are scoped ("integrator/u"); every
   * rank must list the same names in the same order (the sizes may differ).
   * Values are stored as bytes with their element size: a checkpoint is
   * restored by the same build on the same rank count.
   */
  class StateArchive
  {
  public:
    enum class Mode
    {
      save,
      load
    };

    struct Entry
    {
      std::string       name;
      std::uint32_t     element_size = 1;
      std::vector<char> bytes;
    };

    explicit StateArchive(const Mode mode)
      : mode(mode)
    {}

    bool
    saving() const
    {
      return mode == Mode::save;
    }

    /// Names given inside a scope get "scope/" in front (RAII).
    class Scope
    {
    public:
      Scope(StateArchive &archive, const std::string &name)
        : archive(archive)
        , previous(archive.prefix)
      {
        archive.prefix += name + "/";
      }
      ~Scope()
      {
        archive.prefix = previous;
      }
      Scope(const Scope &) = delete;
      Scope &
      operator=(const Scope &) = delete;

    private:
      StateArchive &archive;
      std::string   previous;
    };

    /// A vector of trivially copyable values (its size is restored too).
    template <typename T>
    void
    io(const std::string &name, std::vector<T> &values)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      if (saving())
        {
          Entry e{prefix + name, sizeof(T), {}};
          e.bytes.resize(values.size() * sizeof(T));
          if (!values.empty())
            std::memcpy(e.bytes.data(), values.data(), e.bytes.size());
          add(std::move(e));
          return;
        }
      const Entry &e = find(name, sizeof(T));
      if (e.bytes.size() % sizeof(T) != 0)
        throw InputError("Checkpoint entry <" + e.name +
                         "> is damaged (its size is not a whole number of "
                         "values).");
      values.resize(e.bytes.size() / sizeof(T));
      if (!values.empty())
        std::memcpy(values.data(), e.bytes.data(), e.bytes.size());
    }

    /// A vector whose size the run's set-up fixes (state per cell or per
    /// point): restoring one of another size is refused (another mesh,
    /// partition or scene).
    template <typename T>
    void
    io_fixed(const std::string &name, std::vector<T> &values)
    {
      const std::size_t expected = values.size();
      io(name, values);
      if (!saving() && values.size() != expected)
        throw InputError("Checkpoint entry <" + prefix + name + "> has " +
                         std::to_string(values.size()) + " values, this run " +
                         std::to_string(expected) +
                         ": it was written for another mesh, partition or "
                         "scene.");
    }

    /// One trivially copyable value.
    template <typename T>
    std::enable_if_t<std::is_trivially_copyable_v<T>>
    io(const std::string &name, T &value)
    {
      if (saving())
        {
          Entry e{prefix + name, sizeof(T), std::vector<char>(sizeof(T))};
          std::memcpy(e.bytes.data(), &value, sizeof(T));
          add(std::move(e));
          return;
        }
      const Entry &e = find(name, sizeof(T));
      if (e.bytes.size() != sizeof(T))
        throw InputError("Checkpoint entry <" + e.name +
                         "> should hold one value.");
      std::memcpy(&value, e.bytes.data(), sizeof(T));
    }

    /// A string (bytes).
    void
    io(const std::string &name, std::string &text)
    {
      std::vector<char> bytes(text.begin(), text.end());
      io(name, bytes);
      if (!saving())
        text.assign(bytes.begin(), bytes.end());
    }

    /// A list of strings.
    void
    io(const std::string &name, std::vector<std::string> &texts)
    {
      std::vector<std::uint64_t> lengths;
      std::string                joined;
      for (const std::string &t : texts)
        {
          lengths.push_back(t.size());
          joined += t;
        }
      io(name + ".lengths", lengths);
      io(name, joined);
      if (saving())
        return;
      texts.clear();
      std::size_t begin = 0;
      for (const std::uint64_t n : lengths)
        {
          if (begin + n > joined.size())
            throw InputError("Checkpoint entry <" + prefix + name +
                             "> is damaged.");
          texts.push_back(joined.substr(begin, n));
          begin += n;
        }
    }

    /// (time, name) records, as a PVD file's.
    void
    io(const std::string                           &name,
       std::vector<std::pair<double, std::string>> &records)
    {
      std::vector<double>      times;
      std::vector<std::string> names;
      for (const auto &r : records)
        {
          times.push_back(r.first);
          names.push_back(r.second);
        }
      io(name + ".times", times);
      io(name + ".names", names);
      if (saving())
        return;
      if (times.size() != names.size())
        throw InputError("Checkpoint entry <" + prefix + name +
                         "> is damaged.");
      records.clear();
      for (std::size_t i = 0; i < times.size(); ++i)
        records.emplace_back(times[i], names[i]);
    }

    const std::vector<Entry> &
    entries() const
    {
      return list;
    }

    /// For the reader: an entry read from a file.
    void
    add(Entry entry)
    {
      if (!index.emplace(entry.name, list.size()).second)
        throw InputError("Checkpoint entry <" + entry.name +
                         "> is listed twice.");
      list.push_back(std::move(entry));
    }

  private:
    const Entry &
    find(const std::string &name, const std::uint32_t element_size) const
    {
      const auto it = index.find(prefix + name);
      if (it == index.end())
        throw InputError(
          "The checkpoint has no entry <" + prefix + name +
          ">: it was written by another scene (other laws or postprocessors) "
          "or another version of fracas.");
      const Entry &e = list[it->second];
      if (e.element_size != element_size)
        throw InputError("Checkpoint entry <" + e.name + "> holds values of " +
                         std::to_string(e.element_size) + " bytes, this run " +
                         std::to_string(element_size) +
                         ": another version of fracas.");
      return e;
    }

    Mode                               mode;
    std::string                        prefix;
    std::vector<Entry>                 list;
    std::map<std::string, std::size_t> index;
  };
} // namespace fracas::base

#endif
