#pragma once
/// @file Progress of a long run on stderr: a bar redrawn in place on a terminal, plain lines
/// (at most one a second, and the last) when stderr goes to a file or a pipe.

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace strata::apps {

class Progress {
 public:
  /// `total` steps of `unit` ("scans"); `out` is checked with isatty(). `label` starts each line.
  Progress(std::size_t total, std::string label, std::string unit, std::FILE* out = stderr);
  /// Forced: true draws a bar, false plain lines, whatever `out` is (for tests).
  Progress(std::size_t total, std::string label, std::string unit, std::FILE* out, bool terminal);

  /// `done` of total steps are done; `note` says what the last one did.
  void update(std::size_t done, const std::string& note = {});
  /// A message of its own line, which the bar does not overwrite.
  void message(const std::string& line);
  /// Ends the bar's line (a terminal) or prints the last plain line.
  void finish();

  bool terminal() const { return terminal_; }
  /// "i/n unit, r unit/s, m:ss left": the text of either form, for `done` after `seconds`.
  static std::string status(std::size_t done, std::size_t total, double seconds,
                            const std::string& unit);

 private:
  void draw(std::size_t done, const std::string& note);

  std::size_t total_;
  std::string label_, unit_;
  std::FILE* out_;
  bool terminal_;
  bool bar_open_ = false;
  std::size_t done_ = 0;
  std::string note_;
  std::chrono::steady_clock::time_point start_, last_line_;
};

}  // namespace strata::apps
