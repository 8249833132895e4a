#include <fracas/base/atomic_file.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace fracas::base
{
  void
  append_rows(const std::string &name, const std::string &text)
  {
    const int fd = ::open(name.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
    if (fd < 0)
      throw std::runtime_error("Cannot write <" + name + ">.");
    std::size_t written = 0;
    while (written < text.size())
      {
        const ssize_t n =
          ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR)
          continue;
        if (n <= 0)
          {
            ::close(fd);
            throw std::runtime_error("Cannot write <" + name + ">.");
          }
        written += std::size_t(n);
      }
    ::close(fd);
  }

  std::string
  read_whole_file(const std::string &name)
  {
    std::ifstream     in(name, std::ios::binary);
    std::stringstream text;
    if (in)
      text << in.rdbuf();
    return text.str();
  }

  void
  serialize_file(StateArchive      &archive,
                 const std::string &entry,
                 const std::string &name,
                 const bool         writer)
  {
    std::string text;
    if (archive.saving() && writer)
      text = read_whole_file(name);
    archive.io(entry, text);
    if (!archive.saving() && writer)
      write_whole_file(name, text);
  }
} // namespace fracas::base
