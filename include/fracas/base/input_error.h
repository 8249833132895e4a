#ifndef fracas_base_input_error_h
#define fracas_base_input_error_h

#include <stdexcept>
#include <string>

namespace fracas
{
  /**
   * An error in what the user gave (parameter file, command line, mesh file).
   * The message names the parameter and the allowed values; main() prints it
   * and exits with a non-zero code, without a stack trace.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace fracas

#endif
