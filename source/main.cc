#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/base/command_line.h>
#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/time_loop.h>

#include <iostream>

namespace
{
  bool
  is_root()
  {
    return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  }

  int
  run(const int argc, char **argv)
  {
    const fracas::CommandLine command_line =
      fracas::parse_command_line(argc, argv);
    dealii::ParameterHandler prm;
    fracas::TimeLoop::declare_parameters(prm);

    switch (command_line.mode)
      {
        case fracas::CommandLine::Mode::help:
          if (is_root())
            std::cout << fracas::usage();
          return 0;
        case fracas::CommandLine::Mode::print_parameters:
          if (is_root())
            prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
          return 0;
        case fracas::CommandLine::Mode::validate:
          {
            fracas::read_parameters(prm, command_line);
            fracas::TimeLoop simulator(MPI_COMM_WORLD);
            simulator.parse_parameters(prm);
            if (is_root())
              std::cout << command_line.parameter_file << ": valid\n";
            return 0;
          }
        case fracas::CommandLine::Mode::run:
          {
            fracas::read_parameters(prm, command_line);
            fracas::TimeLoop simulator(MPI_COMM_WORLD);
            simulator.parse_parameters(prm);
            simulator.set_restart(command_line.restart_file);
            simulator.run();
            // Stopped by a signal: the shell's convention 128 + signal.
            return simulator.stopped_by_signal() ?
                     128 + simulator.stopped_by_signal() :
                     0;
          }
      }
    return 0;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      return run(argc, argv);
    }
  catch (const fracas::InputError &e)
    {
      if (is_root())
        std::cerr << "fracas: error: " << e.what() << std::endl;
      return 1;
    }
  catch (const dealii::ExceptionBase &e)
    {
      std::cerr << "fracas: internal error: " << fracas::describe(e)
                << std::endl;
      return 2;
    }
  catch (const std::exception &e)
    {
      std::cerr << "fracas: error: " << e.what() << std::endl;
      return 2;
    }
}
