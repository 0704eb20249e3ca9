// Ctrl-C during a long call. The call runs with the GIL released, so Python's
// own SIGINT handler cannot run until it returns; while it runs, a handler of
// ours sets the session's interrupt flag (the run then ends cleanly, status
// interrupted, its recording closed) and passes the signal on to Python's,
// which raises KeyboardInterrupt once the call is back (docs/python.md).
#pragma once

#include <atomic>

namespace cadmus::python {

class InterruptWatch {
 public:
  // SIGINT and SIGTERM, each only while Python handles it (not SIG_DFL or SIG_IGN).
  explicit InterruptWatch(std::atomic<bool>& flag) noexcept;
  ~InterruptWatch();  // puts Python's handlers back
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

 private:
  bool installed_[2] = {false, false};
};

// True in the interpreter's main thread, the only one Python runs signal handlers in.
bool in_main_thread() noexcept;
void remember_main_thread(unsigned long ident) noexcept;  // threading.main_thread().ident, at import

}  // namespace cadmus::python
