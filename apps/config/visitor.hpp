#pragma once
/// @file The one list of a parameter struct's fields, walked alike by loading and printing.
///
/// Each parameter struct of the stack has one function `void visit(Visitor& v, Struct& s)` that
/// names its fields in order: `v.value("key", s.field)` for a number, flag, string or list of
/// numbers,
/// `v.enumeration("key", s.field, {{Enum::a, "a"}, ...})` for an enum (by its string names) and
/// `v.section("key", s.nested)` for a nested struct (found through its own visit function).
/// The defaults stay where they are, in the structs; visiting a default-constructed struct is
/// how a printer sees them, and a loader overrides only the keys a file holds.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace strata::apps::config {

namespace detail {
// validate(const T&) returning the text of the first problem, found by argument-dependent lookup
// in the struct's own namespace, where the stack declares them.
template <class T, class = void>
struct has_validate : std::false_type {};
template <class T>
struct has_validate<T, std::void_t<decltype(validate(std::declval<const T&>()))>> : std::true_type {
};
}  // namespace detail

class Visitor {
 public:
  virtual ~Visitor() = default;

  virtual void value(const char* key, double& v) = 0;
  virtual void value(const char* key, float& v) = 0;
  virtual void value(const char* key, int& v) = 0;
  virtual void value(const char* key, std::uint32_t& v) = 0;
  virtual void value(const char* key, std::uint64_t& v) = 0;
  virtual void value(const char* key, bool& v) = 0;
  virtual void value(const char* key, std::string& v) = 0;
  /// A list of numbers, written on one line as [a, b, c].
  virtual void value(const char* key, std::vector<double>& v) = 0;

  /// An enum field, written and read as one of its names.
  template <class E>
  void enumeration(const char* key, E& e, std::initializer_list<std::pair<E, const char*>> names) {
    static_assert(std::is_enum_v<E>, "enumeration() is for enums");
    std::vector<std::string> all;
    std::string current;
    for (const auto& [value, name] : names) {
      all.emplace_back(name);
      if (value == e) current = name;
    }
    const std::string before = current;
    choice(key, current, all);
    if (current == before) return;
    for (const auto& [value, name] : names) {
      if (current == name) e = value;
    }
  }

  /// A nested struct under `key`, walked by its visit() function; once walked, its validate()
  /// (where the struct has one) is handed to end_section().
  template <class T>
  void section(const char* key, T& s) {
    begin_section(key);
    visit(*this, s);
    if constexpr (detail::has_validate<T>::value) {
      end_section(validate(static_cast<const T&>(s)));
    } else {
      end_section({});
    }
  }

 protected:
  /// `v` is one of `names`; a loader replaces it with the file's value after checking it.
  virtual void choice(const char* key, std::string& v, const std::vector<std::string>& names) = 0;
  virtual void begin_section(const char* key) = 0;
  /// `problem`: what the struct's validate() says about its values now (empty: valid).
  virtual void end_section(const std::string& problem) = 0;
};

}  // namespace strata::apps::config
