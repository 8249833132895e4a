#ifndef fracas_base_atomic_file_h
#define fracas_base_atomic_file_h

#include <fracas/base/state_archive.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fracas::base
{
  /**
   * An output file written whole or not at all: the text goes to
   * `<name>.tmp`, which commit() renames onto `<name>` (rename is atomic on
   * POSIX file systems). A run killed while writing leaves the previous
   * version of the file intact and at most a stray `.tmp`; the destructor
   * removes the temporary when commit() was never reached.
   */
  class AtomicFile
  {
  public:
    explicit AtomicFile(const std::string       &name,
                        const std::ios::openmode mode = std::ios::out)
      : name(name)
      , temporary(name + ".tmp")
      , out(temporary, mode | std::ios::trunc)
    {
      if (!out)
        throw std::runtime_error("Cannot write <" + temporary + ">.");
    }

    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &
    operator=(const AtomicFile &) = delete;

    ~AtomicFile()
    {
      if (!committed)
        {
          out.close();
          std::remove(temporary.c_str());
        }
    }

    std::ofstream &
    stream()
    {
      return out;
    }

    /// Closes the temporary and renames it onto the file's name.
    void
    commit()
    {
      out.close();
      if (!out || std::rename(temporary.c_str(), name.c_str()) != 0)
        throw std::runtime_error("Cannot write <" + name + ">.");
      committed = true;
    }

  private:
    std::string   name, temporary;
    std::ofstream out;
    bool          committed = false;
  };

  /// Writes @p text as the whole file @p name (through an AtomicFile).
  inline void
  write_whole_file(const std::string &name, const std::string &text)
  {
    AtomicFile file(name);
    file.stream() << text;
    file.commit();
  }

  /// Appends @p text (whole rows, each ending in '\n') to @p name with one
  /// write, so that a kill leaves whole rows only.
  void
  append_rows(const std::string &name, const std::string &text);

  /// The whole text of file @p name (empty if it does not exist).
  std::string
  read_whole_file(const std::string &name);

  /**
   * A file a postprocessor appends rows to, as part of the run's state: a
   * checkpoint holds its text so far (on the @p writer rank) and a restart
   * writes that text back, so that the rows after the checkpoint are
   * written once, by the restarted run.
   */
  void
  serialize_file(StateArchive      &archive,
                 const std::string &entry,
                 const std::string &name,
                 bool               writer);
} // namespace fracas::base

#endif
