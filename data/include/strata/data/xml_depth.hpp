#pragma once
/// @file A guard for the XML readers (URDF, SDF): TinyXML and TinyXML2 recurse once per level
/// of nesting, and a file nested 100,000 deep overflowed the stack inside them (SIGSEGV).

#include <cstddef>
#include <string>
#include <string_view>

namespace strata::data {

/// Deepest nesting of elements a robot or world file may have; real ones stay below 20.
inline constexpr int kMaxXmlDepth = 256;

/// The line (from 1) where `xml` first nests elements deeper than `max_depth`, or 0 when it never
/// does. A quick scan, not a parser: it skips comments, CDATA, declarations, processing
/// instructions and quoted attribute values, and leaves malformed XML to the parser.
std::size_t xml_too_deep_at(std::string_view xml, int max_depth = kMaxXmlDepth);

/// @throws ParseError naming `file` and the line where `xml` nests deeper than kMaxXmlDepth.
void check_xml_depth(std::string_view xml, const std::string& file);

}  // namespace strata::data
