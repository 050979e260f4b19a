#include <sstream>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/vtk_reader.hpp>

#include "text_lines.hpp"

namespace strata::data {
namespace {

// The first word of `line` (after leading blanks), for keyword matching.
std::string first_word(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::string w;
  in >> w;
  return w;
}

}  // namespace

std::vector<Eigen::Vector3f> read_vtk_points(const std::string& path) {
  const std::string text = read_file(path);
  enum class State { version, title, encoding, dataset, seek_points, points, done };
  State state = State::version;
  std::size_t expected = 0;  // numbers still to read in the POINTS block
  std::vector<float> values;
  std::size_t last_line = 0;
  detail::for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    last_line = line_no;
    switch (state) {
      case State::version:
        if (line.rfind("# vtk DataFile", 0) != 0) {
          throw ParseError::at_line(path, line_no, "not a legacy VTK file (no '# vtk DataFile')");
        }
        state = State::title;
        return;
      case State::title:  // free text
        state = State::encoding;
        return;
      case State::encoding: {
        const std::string w = first_word(line);
        if (w == "BINARY") {
          throw ParseError::at_line(path, line_no, "BINARY VTK is not supported, only ASCII");
        }
        if (w != "ASCII")
          throw ParseError::at_line(path, line_no, "expected ASCII, got '" + w + "'");
        state = State::dataset;
        return;
      }
      case State::dataset: {
        std::istringstream in{std::string(line)};
        std::string kw, type;
        in >> kw >> type;
        if (kw != "DATASET" || type != "POLYDATA") {
          throw ParseError::at_line(path, line_no, "expected 'DATASET POLYDATA'");
        }
        state = State::seek_points;
        return;
      }
      case State::seek_points: {
        if (detail::is_blank_or_comment(line) || first_word(line) != "POINTS") return;
        std::istringstream in{std::string(line)};
        std::string kw, type;
        long long n = -1;
        in >> kw >> n >> type;
        if (!in || n < 0) throw ParseError::at_line(path, line_no, "expected 'POINTS <n> <type>'");
        if (type != "float" && type != "double") {
          throw ParseError::at_line(path, line_no,
                                    "POINTS type must be float or double, got '" + type + "'");
        }
        // Three numbers of at least two bytes each per point: a count beyond that is a lie, and
        // reserving for it would be an allocation of a size the file chose.
        if (static_cast<unsigned long long>(n) > text.size() / 2) {
          throw ParseError::at_line(path, line_no,
                                    "POINTS " + std::to_string(n) + " is more than the " +
                                        std::to_string(text.size()) + "-byte file can hold");
        }
        expected = static_cast<std::size_t>(n) * 3;
        values.reserve(expected);
        state = expected == 0 ? State::done : State::points;
        return;
      }
      case State::points: {
        for (double v : detail::parse_numbers(line, path, line_no)) {
          if (values.size() == expected) {
            throw ParseError::at_line(path, line_no, "more numbers than POINTS declares");
          }
          values.push_back(static_cast<float>(v));
        }
        if (values.size() == expected) state = State::done;
        return;
      }
      case State::done:
        return;
    }
  });
  if (state == State::seek_points || state < State::seek_points) {
    throw ParseError::at_line(path, last_line, "no POINTS block");
  }
  if (state == State::points) {
    throw ParseError::at_line(path, last_line,
                              "POINTS declares " + std::to_string(expected / 3) +
                                  " points, file ends after " + std::to_string(values.size()) +
                                  " numbers");
  }
  std::vector<Eigen::Vector3f> points(values.size() / 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = Eigen::Vector3f(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
  }
  return points;
}

}  // namespace strata::data
