#include <deal.II/base/exceptions.h>
#include <deal.II/base/function_parser.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

namespace fracas
{
  std::string
  describe(const dealii::ExceptionBase &exception)
  {
    std::ostringstream out;
    exception.print_info(out);
    // deal.II indents its messages over several lines: make it one line.
    std::string text;
    for (const char c : out.str())
      {
        const bool space = (c == '\n' || c == ' ' || c == '\t');
        if (!space)
          text += c;
        else if (!text.empty() && text.back() != ' ')
          text += ' ';
      }
    while (!text.empty() && text.back() == ' ')
      text.pop_back();
    return text;
  }

  std::unique_ptr<dealii::FunctionParser<2>>
  parse_expression(const std::string &parameter,
                   const std::string &expression,
                   const Constants   &constants)
  {
    auto function = std::make_unique<dealii::FunctionParser<2>>();
    try
      {
        function->initialize("x,y", expression, constants);
        // muparser compiles lazily: evaluate once so that errors show here.
        (void)function->value(dealii::Point<2>());
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::string names;
        for (const auto &c : constants)
          names += (names.empty() ? "" : ", ") + c.first;
        throw InputError(
          parameter + " = <" + expression + "> does not parse: " + describe(e) +
          (names.empty() ? std::string(" (no named constants here)") :
                           " (constants: " + names + ")"));
      }
    return function;
  }

  double
  evaluate_expression(const std::string &parameter,
                      const std::string &expression,
                      const Constants   &constants)
  {
    return parse_expression(parameter, expression, constants)
      ->value(dealii::Point<2>());
  }

  void
  require(const bool condition, const std::string &message)
  {
    if (!condition)
      throw InputError(message);
  }

  std::string
  format_number(const double value)
  {
    std::ostringstream out;
    out.precision(6);
    out << value;
    return out.str();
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
        // An `include' names a file relative to the including file's folder
        // (deal.II resolves it against the working directory): made absolute.
        std::ifstream     file(command_line.parameter_file);
        std::stringstream text;
        const auto        folder =
          std::filesystem::absolute(command_line.parameter_file).parent_path();
        const std::regex include(R"(^(\s*(include|INCLUDE)\s+)(\S.*?)\s*$)");
        for (std::string line; std::getline(file, line);)
          {
            std::smatch match;
            if (std::regex_match(line, match, include) &&
                std::filesystem::path(match[3].str()).is_relative())
              line = match[1].str() + (folder / match[3].str()).string();
            text << line << "\n";
          }
        prm.parse_input(text, command_line.parameter_file, "", false);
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

  namespace
  {
    /// "Section/Sub/key" -> value of a ShortPRM text.
    std::map<std::string, std::string>
    parameter_map(const std::string &text)
    {
      std::map<std::string, std::string> values;
      std::vector<std::string>           sections;
      std::istringstream                 in(text);
      std::string                        line;
      const auto                         trim = [](const std::string &t) {
        const auto b = t.find_first_not_of(" \t");
        const auto e = t.find_last_not_of(" \t");
        return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
      };
      while (std::getline(in, line))
        {
          line = trim(line);
          if (line.rfind("subsection ", 0) == 0)
            sections.push_back(trim(line.substr(11)));
          else if (line == "end" && !sections.empty())
            sections.pop_back();
          else if (line.rfind("set ", 0) == 0)
            {
              const auto  equal = line.find('=');
              std::string path;
              for (const std::string &s : sections)
                path += s + "/";
              path += trim(line.substr(4, equal - 4));
              values[path] =
                equal == std::string::npos ? "" : trim(line.substr(equal + 1));
            }
        }
      return values;
    }

    bool
    may_change_at_restart(const std::string &path)
    {
      return path == "Time/End time" ||
             path == "Time/Maximum number of steps" ||
             path == "Output/Directory" || path.rfind("Checkpoint/", 0) == 0;
    }
  } // namespace

  std::string
  first_parameter_difference(const std::string &checkpoint,
                             const std::string &run)
  {
    const auto a = parameter_map(checkpoint), b = parameter_map(run);
    for (const auto &[path, value] : b)
      {
        if (may_change_at_restart(path))
          continue;
        const auto it = a.find(path);
        if (it == a.end())
          return path + " is not in the checkpoint's parameters (another "
                        "version of fracas)";
        if (it->second != value)
          return "it was written with " + path + " = " + it->second +
                 ", this run has " + value;
      }
    for (const auto &[path, value] : a)
      if (!may_change_at_restart(path) && b.count(path) == 0)
        return path + " of the checkpoint's parameters is unknown here "
                      "(another version of fracas)";
    return "";
  }
} // namespace fracas
