// apply_yaml(): a Visitor that takes each visited field from a YAML node where the node has it.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "yaml_config.hpp"

namespace strata::apps::config {
namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  if (n.IsNull()) return "nothing";
  return "'" + n.Scalar() + "'";
}

class YamlLoader final : public Visitor {
 public:
  YamlLoader(const YAML::Node& root, std::string file, bool check)
      : file_(std::move(file)), check_(check) {
    if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
      fail(root.Mark(), "a configuration is a map of keys, got " + describe(root));
    }
    frames_.push_back({root, "", {}, root.IsMap()});
  }

  /// The keys of the top level that no struct has.
  void finish() { check_unknown(frames_.back(), "the top level"); }

  /// Adds the full paths of the keys the file gave to `keys`.
  void given(KeySet& keys) const {
    for (const auto& kv : lines_) keys.insert(kv.first);
  }

  void value(const char* key, double& v) override { load(key, v, "a number"); }
  void value(const char* key, float& v) override { load(key, v, "a number"); }
  void value(const char* key, int& v) override { load(key, v, "an integer"); }
  void value(const char* key, std::uint32_t& v) override { load(key, v, "a non-negative integer"); }
  void value(const char* key, std::uint64_t& v) override { load(key, v, "a non-negative integer"); }
  void value(const char* key, bool& v) override { load(key, v, "true or false"); }
  void value(const char* key, std::string& v) override {
    const YAML::Node n = child(key);
    if (!n.IsDefined()) return;
    if (n.IsNull()) {
      v.clear();
      return;
    }
    if (!n.IsScalar()) fail(n.Mark(), path(key) + ": expected a string, got " + describe(n));
    v = n.Scalar();
  }
  void value(const char* key, std::vector<double>& v) override {
    const YAML::Node n = child(key);
    if (!n.IsDefined()) return;
    std::vector<double> list;
    bool ok = n.IsSequence();
    for (std::size_t i = 0; ok && i < n.size(); ++i) {
      ok = n[i].IsScalar();
      try {
        if (ok) list.push_back(n[i].as<double>());
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) fail(n.Mark(), path(key) + ": expected a list of numbers, got " + describe(n));
    v = std::move(list);
  }

 protected:
  void choice(const char* key, std::string& v, const std::vector<std::string>& names) override {
    const YAML::Node n = child(key);
    if (!n.IsDefined()) return;
    std::string all;
    for (const std::string& name : names) all += (all.empty() ? "" : ", ") + name;
    if (!n.IsScalar() || std::find(names.begin(), names.end(), n.Scalar()) == names.end()) {
      fail(n.Mark(), path(key) + ": expected one of " + all + ", got " + describe(n));
    }
    v = n.Scalar();
  }

  void begin_section(const char* key) override {
    const YAML::Node n = child(key);
    if (n.IsDefined() && !n.IsNull() && !n.IsMap()) {
      fail(n.Mark(), path(key) + ": expected a map of keys, got " + describe(n));
    }
    frames_.push_back({n, path(key), {}, n.IsDefined() && n.IsMap()});
  }

  void end_section(const std::string& problem) override {
    const Frame& f = frames_.back();
    check_unknown(f, f.path);
    if (check_ && !problem.empty()) {
      fail_at_line(line_of(f, problem), "invalid " + f.path + ": " + problem);
    }
    frames_.pop_back();
  }

 private:
  struct Frame {
    YAML::Node node;
    std::string path;                // "pipeline.loops"; empty at the top
    std::vector<std::string> known;  // keys the struct has, in order
    bool present = false;            // the file has this section
  };

  std::string path(const char* key) const {
    const std::string& p = frames_.back().path;
    return p.empty() ? key : p + "." + key;
  }

  // The node of `key` in the current section (undefined when absent); notes the key as known.
  YAML::Node child(const char* key) {
    Frame& f = frames_.back();
    f.known.emplace_back(key);
    if (!f.present) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& map = f.node;  // const: operator[] must not insert
    const YAML::Node n = map[key];
    if (n.IsDefined()) lines_[path(key)] = n.Mark().line;
    return n;
  }

  template <class T>
  void load(const char* key, T& v, const char* what) {
    const YAML::Node n = child(key);
    if (!n.IsDefined()) return;
    bool ok = n.IsScalar();
    if (ok && std::is_unsigned_v<T> && !std::is_same_v<T, bool>) ok = n.Scalar().rfind('-', 0) != 0;
    if (ok) {
      try {
        v = n.as<T>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) fail(n.Mark(), path(key) + ": expected " + what + ", got " + describe(n));
  }

  void check_unknown(const Frame& f, const std::string& where) {
    if (!f.present) return;
    for (const auto& kv : f.node) {
      const std::string k = kv.first.Scalar();
      if (std::find(f.known.begin(), f.known.end(), k) != f.known.end()) continue;
      std::string known;
      for (const std::string& name : f.known) known += (known.empty() ? "" : ", ") + name;
      const std::string full = f.path.empty() ? k : f.path + "." + k;
      fail(kv.first.Mark(), "unknown key '" + full + "' (" + where + " has: " + known + ")");
    }
  }

  // The line of the key a validate() message names (the longest key of the section that appears
  // in it as a word), else the section's own line.
  int line_of(const Frame& f, const std::string& problem) const {
    int line = f.present ? f.node.Mark().line : -1;
    std::size_t best = 0;
    const std::string prefix = f.path + ".";
    for (const auto& [full, l] : lines_) {
      if (full.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string rel = full.substr(prefix.size());
      for (std::size_t at = problem.find(rel); at != std::string::npos;
           at = problem.find(rel, at + 1)) {
        const auto word = [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
        };
        const bool starts = at == 0 || !word(problem[at - 1]);
        const bool ends =
            at + rel.size() == problem.size() || !word(problem[at + rel.size()]) ||
            (problem[at + rel.size()] == '.' && at + rel.size() + 1 == problem.size());
        if (starts && ends && rel.size() > best) {
          best = rel.size();
          line = l;
        }
      }
    }
    return line;
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    fail_at_line(mark.line, message);
  }
  [[noreturn]] void fail_at_line(int line, const std::string& message) const {
    throw ConfigError(file_ + (line >= 0 ? ":" + std::to_string(line + 1) : "") + ": " + message);
  }

  std::string file_;
  bool check_;
  std::vector<Frame> frames_;
  std::map<std::string, int> lines_;  // full key path -> 0-based line, for keys the file has
};

// yaml-cpp keeps both of two equal keys in a map and every lookup finds the first: the second
// value (a section given twice, a key edited further down) was dropped without a word.
void check_duplicate_keys(const YAML::Node& n, const std::string& file) {
  if (n.IsSequence()) {
    for (const YAML::Node& item : n) check_duplicate_keys(item, file);
    return;
  }
  if (!n.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : n) {
    if (kv.first.IsScalar()) {
      const auto [it, fresh] = first_line.emplace(kv.first.Scalar(), kv.first.Mark().line);
      if (!fresh) {
        throw ConfigError(file + ":" + std::to_string(kv.first.Mark().line + 1) + ": key '" +
                          it->first + "' given twice in its section (first on line " +
                          std::to_string(it->second + 1) + ")");
      }
    }
    check_duplicate_keys(kv.second, file);
  }
}

}  // namespace

void apply_yaml(const std::string& text, const std::string& file, const Walk& walk, bool check,
                KeySet* given) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + (e.mark.line >= 0 ? ":" + std::to_string(e.mark.line + 1) : "") +
                      ": not valid YAML: " + e.msg);
  }
  check_duplicate_keys(root, file);
  YamlLoader loader(root, file, check);
  walk(loader);
  loader.finish();
  if (given) loader.given(*given);
}

void load_yaml_file(const std::string& path, const Walk& walk, KeySet* given) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path, ec) || !in) {
    throw ConfigError(path + ": cannot read the configuration file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read the configuration file");
  apply_yaml(text.str(), path, walk, true, given);
}

}  // namespace strata::apps::config
