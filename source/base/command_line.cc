#include <fracas/base/command_line.h>
#include <fracas/base/input_error.h>

namespace fracas
{
  std::string
  usage()
  {
    return "Usage:\n"
           "  fracas FILE.prm [--set \"Section/Sub/key=value\" ...] [--output DIR]\n"
           "         [--restart DIR/checkpoints/checkpoint-STEP.h5]   continue a run\n"
           "  fracas --validate FILE.prm [--set ...]   check a parameter file without running\n"
           "  fracas --print-parameters                print every parameter, default and help\n"
           "  fracas --help\n";
  }

  namespace
  {
    std::pair<std::string, std::string>
    split_override(const std::string &text)
    {
      const auto equal = text.find('=');
      if (equal == std::string::npos || equal == 0)
        throw InputError("--set expects \"Section/Sub/key=value\", got \"" +
                         text + "\".");
      return {text.substr(0, equal), text.substr(equal + 1)};
    }
  } // namespace

  CommandLine
  parse_command_line(const int argc, const char *const *argv)
  {
    CommandLine cl;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg  = argv[i];
        const auto        next = [&](const std::string &option) -> std::string {
          if (i + 1 >= argc)
            throw InputError(option + " needs an argument.\n" + usage());
          return argv[++i];
        };
        if (arg == "--print-parameters")
          cl.mode = CommandLine::Mode::print_parameters;
        else if (arg == "--help" || arg == "-h")
          cl.mode = CommandLine::Mode::help;
        else if (arg == "--validate")
          {
            cl.mode           = CommandLine::Mode::validate;
            cl.parameter_file = next(arg);
          }
        else if (arg == "--set")
          cl.overrides.push_back(split_override(next(arg)));
        else if (arg == "--output")
          cl.output_directory = next(arg);
        else if (arg == "--restart")
          cl.restart_file = next(arg);
        else if (!arg.empty() && arg[0] == '-')
          throw InputError("Unknown option " + arg + ".\n" + usage());
        else if (cl.parameter_file.empty())
          cl.parameter_file = arg;
        else
          throw InputError("More than one parameter file given (" +
                           cl.parameter_file + ", " + arg + ").\n" + usage());
      }
    if ((cl.mode == CommandLine::Mode::run ||
         cl.mode == CommandLine::Mode::validate) &&
        cl.parameter_file.empty())
      throw InputError("No parameter file given.\n" + usage());
    return cl;
  }
} // namespace fracas
