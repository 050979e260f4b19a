#include "urdf_values.hpp"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <strata/data/parse_error.hpp>
#include <vector>

namespace strata::robot::detail {
namespace {

constexpr double kMaxOffset = 1000.0;  // [m]

[[noreturn]] void fail(const std::string& file, const TiXmlElement& e, const std::string& why) {
  throw data::ParseError::at_line(file, static_cast<std::size_t>(std::max(1, e.Row())), why);
}

// The numbers of attribute `name` of `e`, or nullopt-like empty when it is absent; a value that
// is not a number is an error.
std::vector<double> numbers(const TiXmlElement& e, const char* name, const std::string& file) {
  std::vector<double> v;
  const char* text = e.Attribute(name);
  if (!text) return v;
  std::istringstream in(text);
  for (std::string word; in >> word;) {
    char* end = nullptr;
    const double d = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0' || !std::isfinite(d)) {
      fail(file, e,
           std::string("<") + e.Value() + "> " + name + " '" + text + "' is not finite numbers");
    }
    v.push_back(d);
  }
  return v;
}

void check_origin(const TiXmlElement& parent, const std::string& what, const std::string& file) {
  const TiXmlElement* o = parent.FirstChildElement("origin");
  if (!o) return;
  for (const double d : numbers(*o, "xyz", file)) {
    if (std::abs(d) > kMaxOffset)
      fail(file, *o, "the origin of " + what + " lies more than 1 km from its parent");
  }
  numbers(*o, "rpy", file);
}

void check_size(const TiXmlElement& shape, const char* attribute, const std::string& what,
                const std::string& file) {
  for (const double d : numbers(shape, attribute, file)) {
    if (!(d > 0.0) || d > kMaxOffset) {
      fail(file, shape,
           what + ": <" + shape.Value() + "> " + attribute + " must be in (0, 1000] m");
    }
  }
}

}  // namespace

void check_urdf_values(const TiXmlElement& robot, const std::string& file) {
  for (const TiXmlElement* link = robot.FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const std::string what = std::string("link '") + (name ? name : "") + "'";
    for (const TiXmlElement* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      check_origin(*c, what + " collision", file);
      const TiXmlElement* g = c->FirstChildElement("geometry");
      if (!g) continue;
      if (const TiXmlElement* box = g->FirstChildElement("box"))
        check_size(*box, "size", what, file);
      if (const TiXmlElement* cyl = g->FirstChildElement("cylinder")) {
        check_size(*cyl, "radius", what, file);
        check_size(*cyl, "length", what, file);
      }
      if (const TiXmlElement* sphere = g->FirstChildElement("sphere"))
        check_size(*sphere, "radius", what, file);
    }
  }
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    check_origin(*j, std::string("joint '") + (name ? name : "") + "'", file);
  }
}

}  // namespace strata::robot::detail
