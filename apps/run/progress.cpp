#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace strata::apps {
namespace {

constexpr int kBarWidth = 30;

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

}  // namespace

Progress::Progress(std::size_t total, std::string label, std::string unit, std::FILE* out)
    : Progress(total, std::move(label), std::move(unit), out, ::isatty(::fileno(out)) == 1) {}

Progress::Progress(std::size_t total, std::string label, std::string unit, std::FILE* out,
                   bool terminal)
    : total_(total),
      label_(std::move(label)),
      unit_(std::move(unit)),
      out_(out),
      terminal_(terminal),
      start_(std::chrono::steady_clock::now()),
      last_line_(start_) {}

std::string Progress::status(std::size_t done, std::size_t total, double seconds,
                             const std::string& unit) {
  std::string s = std::to_string(done) + "/" + std::to_string(total) + " " + unit;
  if (done == 0 || seconds <= 0.0) return s;
  const double rate = static_cast<double>(done) / seconds;
  char buf[96];
  std::snprintf(buf, sizeof buf, ", %.2f %s/s, %s left", rate, unit.c_str(),
                clock_text(static_cast<double>(total - std::min(done, total)) / rate).c_str());
  return s + buf;
}

void Progress::update(std::size_t done, const std::string& note) {
  done_ = done;
  note_ = note;
  const auto now = std::chrono::steady_clock::now();
  if (terminal_) {
    draw(done, note);
  } else if (done >= total_ || done == 1 ||
             std::chrono::duration<double>(now - last_line_).count() >= 1.0) {
    last_line_ = now;
    const double t = std::chrono::duration<double>(now - start_).count();
    std::fprintf(out_, "%s: %s%s%s\n", label_.c_str(), status(done, total_, t, unit_).c_str(),
                 note.empty() ? "" : " (last: ", note.empty() ? "" : (note + ")").c_str());
    std::fflush(out_);
  }
}

void Progress::draw(std::size_t done, const std::string& note) {
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double share = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(std::floor(share * kBarWidth));
  std::string bar(static_cast<std::size_t>(kBarWidth), ' ');
  for (int k = 0; k < filled && k < kBarWidth; ++k) bar[static_cast<std::size_t>(k)] = '=';
  if (filled < kBarWidth) bar[static_cast<std::size_t>(filled)] = '>';
  std::string line = label_ + " [" + bar + "] " + status(done, total_, t, unit_);
  if (!note.empty()) line += "  " + note;
  if (line.size() > 118) line.resize(118);
  // \r and erase-to-end-of-line: redraw in place.
  std::fprintf(out_, "\r%s\033[K", line.c_str());
  std::fflush(out_);
  bar_open_ = true;
}

void Progress::message(const std::string& line) {
  if (terminal_ && bar_open_) std::fprintf(out_, "\r\033[K");
  std::fprintf(out_, "%s\n", line.c_str());
  if (terminal_ && bar_open_) draw(done_, note_);
  std::fflush(out_);
}

void Progress::finish() {
  if (terminal_) {
    if (bar_open_) std::fprintf(out_, "\n");
    bar_open_ = false;
  } else if (done_ < total_ && done_ > 0) {
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(out_, "%s: stopped at %s\n", label_.c_str(),
                 status(done_, total_, t, unit_).c_str());
  }
  std::fflush(out_);
}

}  // namespace strata::apps
