#ifndef fracas_base_command_line_h
#define fracas_base_command_line_h

#include <string>
#include <utility>
#include <vector>

namespace fracas
{
  /// What the user asked for on the command line.
  struct CommandLine
  {
    enum class Mode
    {
      run,              ///< fracas FILE.prm
      print_parameters, ///< fracas --print-parameters
      validate,         ///< fracas --validate FILE.prm
      help              ///< fracas --help
    };

    Mode        mode = Mode::run;
    std::string parameter_file;
    /// --set "Section/Sub/key=value", in the order given: (path, value).
    std::vector<std::pair<std::string, std::string>> overrides;
    std::string output_directory; ///< --output DIR
    std::string restart_file;     ///< --restart CHECKPOINT
  };

  /// Parses argv; throws InputError on bad usage.
  CommandLine
  parse_command_line(int argc, const char *const *argv);

  /// The usage text of --help.
  std::string
  usage();
} // namespace fracas

#endif
