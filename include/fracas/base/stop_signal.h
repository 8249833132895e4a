#ifndef fracas_base_stop_signal_h
#define fracas_base_stop_signal_h

namespace fracas::base
{
  /**
   * SIGTERM (a batch scheduler's warning before its wall-time limit) and
   * SIGINT (Ctrl-C) ask the run to stop at the next step every rank agrees
   * on, writing the step's output and the end-of-run files, instead of
   * killing it mid-write. A second signal of the same kind kills at once.
   */
  void
  install_stop_handlers();

  /// The signal received (SIGTERM, SIGINT), 0 if none.
  int
  stop_signal();
} // namespace fracas::base

#endif
