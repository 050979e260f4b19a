#pragma once
// Checks of the numbers in a URDF that urdfdom lets through or drops without a word.

#include <string>

class TiXmlElement;

namespace strata::robot::detail {

/// Every collision box, cylinder and sphere has finite sizes > 0 (urdfdom skips a collision
/// whose size does not parse, so the footprint silently lost it), and every link's collision
/// and every joint's origin is finite and within 1 km of its parent (a robot, not a planet).
/// @throws data::ParseError naming `file`, the line and the element.
void check_urdf_values(const TiXmlElement& robot, const std::string& file);

}  // namespace strata::robot::detail
