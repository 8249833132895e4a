#include <fracas/base/stop_signal.h>

#include <csignal>

namespace fracas::base
{
  namespace
  {
    volatile std::sig_atomic_t received = 0;

    extern "C" void
    request_stop(const int signal)
    {
      received = signal;
      // The next one of this kind takes the default action (terminate).
      std::signal(signal, SIG_DFL);
    }
  } // namespace

  void
  install_stop_handlers()
  {
    std::signal(SIGTERM, request_stop);
    std::signal(SIGINT, request_stop);
  }

  int
  stop_signal()
  {
    return received;
  }
} // namespace fracas::base
