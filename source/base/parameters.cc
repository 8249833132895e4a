#include <deal.II/base/exceptions.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>

#include <fstream>
#include <sstream>

namespace fracas
{
  std::string
  describe(const dealii::ExceptionBase &exception)
  {
    std::ostringstream out;
    exception.print_info(out);
    std::string text = out.str();
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      text.pop_back();
    while (!text.empty() && (text.front() == '\n' || text.front() == ' '))
      text.erase(0, 1);
    return text;
  }

  void
  require(const bool condition, const std::string &message)
  {
    if (!condition)
      throw InputError(message);
  }

  void
  set_parameter(dealii::ParameterHandler &prm,
                const std::string        &path,
                const std::string        &value)
  {
    std::vector<std::string> parts;
    std::string::size_type   begin = 0, slash;
    while ((slash = path.find('/', begin)) != std::string::npos)
      {
        parts.push_back(path.substr(begin, slash - begin));
        begin = slash + 1;
      }
    const std::string key   = path.substr(begin);
    unsigned int      depth = 0;
    try
      {
        for (const std::string &section : parts)
          {
            prm.enter_subsection(section);
            ++depth;
          }
        prm.set(key, value);
      }
    catch (const dealii::ExceptionBase &e)
      {
        for (; depth > 0; --depth)
          prm.leave_subsection();
        throw InputError("--set " + path + "=" + value + ": " + describe(e));
      }
    for (; depth > 0; --depth)
      prm.leave_subsection();
  }

  void
  read_parameters(dealii::ParameterHandler &prm,
                  const CommandLine        &command_line)
  {
    {
      std::ifstream probe(command_line.parameter_file);
      if (!probe)
        throw InputError("Cannot open the parameter file <" +
                         command_line.parameter_file + ">.");
    }
    try
      {
        prm.parse_input(command_line.parameter_file, "", false, false);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw InputError("In <" + command_line.parameter_file +
                         ">: " + describe(e));
      }
    for (const auto &[path, value] : command_line.overrides)
      set_parameter(prm, path, value);
    if (!command_line.output_directory.empty())
      set_parameter(prm, "Output/Directory", command_line.output_directory);
  }
} // namespace fracas
