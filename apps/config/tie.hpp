#pragma once
/// @file One parameter struct held in two places of a configuration, kept one after a load.
///
/// The exploration loop keeps one traversability layer, used by the pipeline and the planner
/// alike, and one cost for its Dijkstra and for OMPL; the configuration still has a section for
/// each holder (pipeline.traversability and planner.traversability, exploration.travel.cost and
/// planner.cost), each complete in --print-config. tie() makes the two copies one again after a
/// source (a file, the ROS parameters) gave keys of either: field by field, the copy whose key
/// the source gave passes its value to the other, whatever the value (its default too); a field
/// both keys give with different values is an error naming both.

#include <string>

#include "visitor.hpp"
#include "yaml_config.hpp"

namespace strata::apps::config {

/// Field-by-field merge of two printings (print_yaml) of the same struct, held at `a_key` and
/// `b_key`: a field takes the value of `b` where `given` holds b_key.<field>, else of `a`.
/// Returns the merged printing.
/// @throws ConfigError "<source>: <a_key>.<field> = x and <b_key>.<field> = y differ ..." when
/// `given` holds both keys of a field with different values.
std::string tied_yaml(const std::string& a, const std::string& b, const std::string& a_key,
                      const std::string& b_key, const KeySet& given, const std::string& source);

/// Makes `a` (at `a_key`) and `b` (at `b_key`) equal after a source gave the keys `given`
/// (tied_yaml). @throws ConfigError as tied_yaml.
template <class T>
void tie(T& a, T& b, const std::string& a_key, const std::string& b_key, const KeySet& given,
         const std::string& source) {
  const auto text = [](const T& s) {
    T copy = s;
    return print_yaml([&](Visitor& v) { visit(v, copy); });
  };
  const std::string merged = tied_yaml(text(a), text(b), a_key, b_key, given, source);
  apply_yaml(merged, source, [&](Visitor& v) { visit(v, a); });
  apply_yaml(merged, source, [&](Visitor& v) { visit(v, b); });
}

}  // namespace strata::apps::config
