#pragma once
/// @file Parameter structs from and to YAML, through their visit() functions (visitor.hpp).
///
/// A file names only the keys it changes, nested as the structs nest:
///
///     pipeline:
///       loops:
///         search_radius: 6.0
///       registration:
///         coarse:
///           method: icp
///
/// Loading overrides exactly those fields and leaves every other at the value it had (the
/// in-class default, unless the caller set it first). An unknown key, a value of the wrong type,
/// an enum name that does not exist, or a value the struct's validate() rejects is a ConfigError
/// whose one-line message names the file, the line and the key with its path
/// (`pipeline.loops.search_radius`).

#include <functional>
#include <set>
#include <stdexcept>
#include <string>

#include "visitor.hpp"

namespace strata::apps::config {

/// A configuration that cannot be used; what() is one line "<file>:<line>: <problem>".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Walks the root struct of a configuration: calls visit(v, root).
using Walk = std::function<void(Visitor& v)>;

/// The full paths of the keys a file gave (`pipeline.loops.search_radius`, sections too).
using KeySet = std::set<std::string>;

/// Overrides the fields named in the YAML `text` (`file` names it in messages). With `check`,
/// every struct with a validate() is validated once loaded. `given`, when not null, receives
/// the paths of the keys the text gave (whatever their values).
/// @throws ConfigError.
void apply_yaml(const std::string& text, const std::string& file, const Walk& walk,
                bool check = true, KeySet* given = nullptr);

/// apply_yaml on the contents of `path`. @throws ConfigError, also when it cannot be read.
void load_yaml_file(const std::string& path, const Walk& walk, KeySet* given = nullptr);

/// Every field the walk visits, as YAML that apply_yaml() reads back to the same values (numbers
/// with the fewest digits that round-trip, enums by name).
std::string print_yaml(const Walk& walk);

}  // namespace strata::apps::config
