#include "interrupt.hpp"

#include <csignal>
#include <cstring>
#include <stdexcept>

namespace strata::apps {
namespace {

volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_old_int, g_old_term;
bool g_installed = false;

extern "C" void on_signal(int number) { g_signal = number; }

}  // namespace

InterruptRequest::InterruptRequest() {
  if (g_installed) throw std::logic_error("InterruptRequest: one at a time");
  g_signal = 0;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // the second signal gets the default action: terminate
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
  g_installed = true;
}

InterruptRequest::~InterruptRequest() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  g_installed = false;
}

bool InterruptRequest::requested() { return g_signal != 0; }
int InterruptRequest::signal_number() { return g_signal; }
const char* InterruptRequest::signal_name() {
  switch (g_signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return g_signal ? "a signal" : "no signal";
  }
}

}  // namespace strata::apps
