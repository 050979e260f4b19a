#pragma once
/// @file One parameter struct held in two places of a configuration, kept one after a load.
///
/// The exploration loop keeps one traversability layer, used by the pipeline and the planner
/// alike, and one cost for its Dijkstra and for OMPL; the configuration still has a section for
/// each holder (pipeline.traversability and planner.traversability, exploration.travel.cost and
/// planner.cost), each complete in --print-config. tie() makes the two copies one again after a
/// file changed either: field by field, the copy whose value the file changed gives it to the
/// other; a field both changed to different values is an error naming both keys.

#include <string>

#include "visitor.hpp"
#include "yaml_config.hpp"

namespace strata::apps::config {

/// Field-by-field merge of two printings (print_yaml) of the same struct: a field takes the
/// value of the side whose printing differs from its `before`. Returns the merged printing.
/// @throws ConfigError "<source>: <a_key>.<field> = x and <b_key>.<field> = y differ ..." when
/// both sides changed a field to different values.
std::string tied_yaml(const std::string& a, const std::string& a_before, const std::string& b,
                      const std::string& b_before, const std::string& a_key,
                      const std::string& b_key, const std::string& source);

/// Makes `a` and `b` equal after a load changed them from `a_before` and `b_before` (tied_yaml).
/// @throws ConfigError as tied_yaml.
template <class T>
void tie(T& a, const T& a_before, T& b, const T& b_before, const std::string& a_key,
         const std::string& b_key, const std::string& source) {
  const auto text = [](const T& s) {
    T copy = s;
    return print_yaml([&](Visitor& v) { visit(v, copy); });
  };
  const std::string merged =
      tied_yaml(text(a), text(a_before), text(b), text(b_before), a_key, b_key, source);
  apply_yaml(merged, source, [&](Visitor& v) { visit(v, a); });
  apply_yaml(merged, source, [&](Visitor& v) { visit(v, b); });
}

}  // namespace strata::apps::config
