#include <strata/data/parse_error.hpp>
#include <strata/data/xml_depth.hpp>

namespace strata::data {

std::size_t xml_too_deep_at(std::string_view xml, int max_depth) {
  std::size_t line = 1;
  int depth = 0;
  // Moves i past `end`, counting lines; false when the text ends first.
  const auto skip_past = [&](std::size_t& i, std::string_view end) {
    const std::size_t at = xml.find(end, i);
    const std::size_t stop = at == std::string_view::npos ? xml.size() : at + end.size();
    for (; i < stop; ++i) line += xml[i] == '\n';
    return at != std::string_view::npos;
  };
  for (std::size_t i = 0; i < xml.size();) {
    const char c = xml[i];
    if (c != '<') {
      line += c == '\n';
      ++i;
      continue;
    }
    const std::string_view rest = xml.substr(i);
    if (rest.substr(0, 4) == "<!--") {
      if (!skip_past(i, "-->")) return 0;
    } else if (rest.substr(0, 9) == "<![CDATA[") {
      if (!skip_past(i, "]]>")) return 0;
    } else if (rest.substr(0, 2) == "<?") {
      if (!skip_past(i, "?>")) return 0;
    } else if (rest.substr(0, 2) == "<!") {
      if (!skip_past(i, ">")) return 0;
    } else {
      const bool closing = rest.substr(0, 2) == "</";
      // To the tag's end, past quoted values (which may hold '>').
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < xml.size(); ++j) {
        const char d = xml[j];
        line += d == '\n';
        if (quote) {
          if (d == quote) quote = 0;
        } else if (d == '"' || d == '\'') {
          quote = d;
        } else if (d == '>') {
          break;
        }
      }
      if (j >= xml.size()) return 0;
      const bool self_closing = xml[j - 1] == '/';
      if (closing) {
        --depth;
      } else if (!self_closing && ++depth > max_depth) {
        return line;
      }
      i = j + 1;
    }
  }
  return 0;
}

void check_xml_depth(std::string_view xml, const std::string& file) {
  if (const std::size_t line = xml_too_deep_at(xml)) {
    throw ParseError::at_line(
        file, line, "elements nested deeper than " + std::to_string(kMaxXmlDepth) + " levels");
  }
}

}  // namespace strata::data
