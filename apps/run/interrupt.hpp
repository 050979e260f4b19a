#pragma once
/// @file SIGINT and SIGTERM as a request to stop at the next safe point, so that a long run can
/// finish its current step and write what it has. A second signal terminates at once.

namespace strata::apps {

/// Installs the handlers for its lifetime and restores the previous ones after. One at a time.
class InterruptRequest {
 public:
  InterruptRequest();
  ~InterruptRequest();
  InterruptRequest(const InterruptRequest&) = delete;
  InterruptRequest& operator=(const InterruptRequest&) = delete;

  /// A signal arrived since construction.
  static bool requested();
  /// Its number (SIGINT, SIGTERM), 0 while none arrived.
  static int signal_number();
  /// "SIGINT", "SIGTERM".
  static const char* signal_name();
};

}  // namespace strata::apps
