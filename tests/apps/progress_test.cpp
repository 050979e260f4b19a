// Progress on stderr: the status text, plain lines when not on a terminal (the first, then at
// most one a second, and the last), a bar redrawn in place on one.

#include "run/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace strata::apps {
namespace {

std::string captured(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

TEST(Progress, StatusGivesCountRateAndTimeLeft) {
  EXPECT_EQ(Progress::status(0, 100, 0.0, "scans"), "0/100 scans");
  EXPECT_EQ(Progress::status(25, 100, 10.0, "scans"), "25/100 scans, 2.50 scans/s, 0:30 left");
  EXPECT_EQ(Progress::status(1, 5000, 2.0, "scans"), "1/5000 scans, 0.50 scans/s, 2:46:38 left");
}

TEST(Progress, PlainLinesWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Progress p(3, "build-map", "scans", f, false);
  p.update(1, "a first");
  p.update(2, "b registered");  // within a second of the first: no line
  p.message("strata: warning: something");
  p.update(3, "c registered");  // the last: always
  p.finish();
  const std::string s = captured(f);
  EXPECT_EQ(s.find("build-map: 1/3 scans"), 0u) << s;
  EXPECT_NE(s.find("(last: a first)\n"), std::string::npos) << s;
  EXPECT_EQ(s.find("2/3"), std::string::npos) << s;
  EXPECT_NE(s.find("\nstrata: warning: something\n"), std::string::npos) << s;
  EXPECT_NE(s.find("build-map: 3/3 scans"), std::string::npos) << s;
  EXPECT_EQ(s.find('\r'), std::string::npos);
  std::fclose(f);
}

TEST(Progress, BarRedrawnInPlaceOnATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Progress p(4, "build-map", "scans", f, true);
  p.update(2, "x");
  p.message("a warning");
  p.update(4, "y");
  p.finish();
  const std::string s = captured(f);
  EXPECT_NE(s.find("\rbuild-map [===============>              ] 2/4 scans"), std::string::npos)
      << s;
  EXPECT_NE(s.find("\r\033[Ka warning\n"), std::string::npos) << s;  // the bar's line cleared first
  EXPECT_NE(s.find("[==============================] 4/4 scans"), std::string::npos) << s;
  EXPECT_EQ(s.back(), '\n');
  std::fclose(f);
}

}  // namespace
}  // namespace strata::apps
