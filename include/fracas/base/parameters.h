#ifndef fracas_base_parameters_h
#define fracas_base_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/command_line.h>

#include <map>
#include <memory>
#include <string>

namespace dealii
{
  template <int>
  class FunctionParser;
}

namespace fracas
{
  /// Named constants the expressions of a .prm may use (R0, Dc, Lc, ... of
  /// the depth model) [SI].
  using Constants = std::map<std::string, double>;

  /**
   * A muparser expression of x, y [m] with the @p constants, compiled; a bad
   * expression ends with an InputError naming @p parameter.
   */
  std::unique_ptr<dealii::FunctionParser<2>>
  parse_expression(const std::string &parameter,
                   const std::string &expression,
                   const Constants   &constants);

  /// The value of a constant expression (no x, y) [SI].
  double
  evaluate_expression(const std::string &parameter,
                      const std::string &expression,
                      const Constants   &constants);
  /**
   * Reads the parameter file, then applies the --set overrides and --output,
   * with the same validation. Any error becomes an InputError whose message
   * names the parameter and what it allows.
   */
  void
  read_parameters(dealii::ParameterHandler &prm,
                  const CommandLine        &command_line);

  /// Sets "Section/Sub/key" to value, entering and leaving the subsections.
  void
  set_parameter(dealii::ParameterHandler &prm,
                const std::string        &path,
                const std::string        &value);

  /// The "Additional information" of a deal.II exception, without stack trace.
  std::string
  describe(const dealii::ExceptionBase &exception);

  /// Throws InputError(message) unless @p condition holds.
  void
  require(bool condition, const std::string &message);

  /**
   * Compares two parameter sets printed as deal.II's ShortPRM text (a
   * checkpoint's and this run's): "" if they agree, else the first entry
   * that differs ("Section/key = a in the checkpoint, b in this run").
   * Time/End time, Time/Maximum number of steps, Output/Directory and the
   * Checkpoint section may differ (a restart may run further, elsewhere).
   */
  std::string
  first_parameter_difference(const std::string &checkpoint,
                             const std::string &run);

  /// A number with 6 significant digits, for messages.
  std::string
  format_number(double value);
} // namespace fracas

#endif
