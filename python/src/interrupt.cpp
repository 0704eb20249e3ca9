#include "interrupt.hpp"

#include <Python.h>
#include <signal.h>

namespace cadmus::python {
namespace {

constexpr int watched[2] = {SIGINT, SIGTERM};
struct sigaction previous[2];
// Lock-free, so a signal handler may store through it.
std::atomic<std::atomic<bool>*> target{nullptr};
static_assert(std::atomic<std::atomic<bool>*>::is_always_lock_free);
static_assert(std::atomic<bool>::is_always_lock_free);
unsigned long main_thread = 0;

void on_signal(int sig, siginfo_t* info, void* context) {
  if (auto* flag = target.load()) flag->store(true);
  const auto& p = previous[sig == SIGINT ? 0 : 1];
  if (p.sa_flags & SA_SIGINFO) {
    p.sa_sigaction(sig, info, context);
  } else if (p.sa_handler != SIG_DFL && p.sa_handler != SIG_IGN) {
    p.sa_handler(sig);  // Python's: it notes the signal for its handler, to run once the call returns
  }
}

bool handled_by_python(const struct sigaction& a) {
  if (a.sa_flags & SA_SIGINFO) return a.sa_sigaction != nullptr;
  return a.sa_handler != SIG_DFL && a.sa_handler != SIG_IGN;
}

}  // namespace

InterruptWatch::InterruptWatch(std::atomic<bool>& flag) noexcept {
  target.store(&flag);
  for (int i = 0; i < 2; ++i) {
    struct sigaction current {};
    if (sigaction(watched[i], nullptr, &current) != 0 || !handled_by_python(current)) continue;
    if ((current.sa_flags & SA_SIGINFO) && current.sa_sigaction == on_signal) continue;  // already ours
    previous[i] = current;
    struct sigaction ours {};
    ours.sa_sigaction = on_signal;
    ours.sa_flags = SA_SIGINFO | SA_RESTART;
    sigemptyset(&ours.sa_mask);
    installed_[i] = sigaction(watched[i], &ours, nullptr) == 0;
  }
}

InterruptWatch::~InterruptWatch() {
  for (int i = 0; i < 2; ++i) {
    if (installed_[i]) sigaction(watched[i], &previous[i], nullptr);
  }
  target.store(nullptr);
}

void remember_main_thread(unsigned long ident) noexcept { main_thread = ident; }
bool in_main_thread() noexcept { return main_thread != 0 && PyThread_get_thread_ident() == main_thread; }

}  // namespace cadmus::python
