#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/data/pcd_io.hpp>

#include "text_lines.hpp"

namespace strata::data {
namespace {

// Values per field (COUNT) at most; keeps record sizes far from overflowing.
constexpr std::size_t kMaxCount = std::size_t{1} << 20;

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  // byte offset inside one binary point record
};

struct Header {
  std::vector<Field> fields;
  std::size_t width = 0, height = 1, points = 0;
  bool has_points = false;
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();
  std::string data;
  std::size_t data_offset = 0;  // first byte after the DATA line
  std::size_t data_line = 0;    // line number of the DATA line
};

std::vector<std::string> split_words(std::string_view line) {
  std::vector<std::string> words;
  std::istringstream in{std::string(line)};
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::size_t parse_count(const std::string& word, const std::string& path, std::size_t line_no) {
  std::size_t pos = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(word, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != word.size() || word[0] == '-') {
    throw ParseError::at_line(path, line_no, "not a count: '" + word + "'");
  }
  return static_cast<std::size_t>(v);
}

Header parse_header(const std::string& text, const std::string& path) {
  Header h;
  std::size_t start = 0, line_no = 0;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++line_no;
    const std::string_view line(text.data() + start, end - start);
    // Past the newline, or at the end when the last line has none (a DATA line ending the file
    // put the data one byte past it: binary_compressed then read its sizes beyond the buffer).
    start = std::min(end + 1, text.size());
    if (detail::is_blank_or_comment(line)) continue;
    const std::vector<std::string> w = split_words(line);
    if (w.empty()) continue;  // only whitespace that is_blank_or_comment does not know (\v, \f)
    const std::string& key = w[0];
    auto need = [&](std::size_t n) {
      if (w.size() != n + 1) {
        throw ParseError::at_line(path, line_no, key + " expects " + std::to_string(n) + " values");
      }
    };
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      for (std::size_t i = 1; i < w.size(); ++i) h.fields.push_back({w[i]});
    } else if (key == "SIZE") {
      for (std::size_t i = 1; i < w.size(); ++i) {
        const std::size_t s = parse_count(w[i], path, line_no);
        if (s != 1 && s != 2 && s != 4 && s != 8) {
          throw ParseError::at_line(path, line_no, "field size must be 1, 2, 4 or 8");
        }
        sizes.push_back(static_cast<int>(s));
      }
    } else if (key == "TYPE") {
      for (std::size_t i = 1; i < w.size(); ++i) {
        if (w[i] != "F" && w[i] != "I" && w[i] != "U") {
          throw ParseError::at_line(path, line_no, "field type must be F, I or U");
        }
        types.push_back(w[i][0]);
      }
    } else if (key == "COUNT") {
      for (std::size_t i = 1; i < w.size(); ++i) {
        const std::size_t c = parse_count(w[i], path, line_no);
        if (c > kMaxCount) {
          throw ParseError::at_line(path, line_no,
                                    "COUNT " + w[i] + " is too large (at most " +
                                        std::to_string(kMaxCount) + " values per field)");
        }
        counts.push_back(static_cast<int>(c));
      }
    } else if (key == "WIDTH") {
      need(1);
      h.width = parse_count(w[1], path, line_no);
    } else if (key == "HEIGHT") {
      need(1);
      h.height = parse_count(w[1], path, line_no);
    } else if (key == "POINTS") {
      need(1);
      h.points = parse_count(w[1], path, line_no);
      h.has_points = true;
    } else if (key == "VIEWPOINT") {
      need(7);
      const std::vector<double> v = detail::parse_numbers(line.substr(9), path, line_no);
      const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        throw ParseError::at_line(path, line_no, "VIEWPOINT quaternion is not unit length");
      }
      h.viewpoint = Eigen::Translation3d(v[0], v[1], v[2]) * q.normalized();
    } else if (key == "DATA") {
      need(1);
      h.data = w[1];
      h.data_offset = start;
      h.data_line = line_no;
      break;
    } else {
      throw ParseError::at_line(path, line_no, "unknown header keyword '" + key + "'");
    }
  }
  if (h.data.empty()) throw ParseError::in_file(path, "no DATA line: not a PCD file");
  if (h.fields.empty()) throw ParseError::in_file(path, "no FIELDS line");
  if (counts.empty()) counts.assign(h.fields.size(), 1);
  if (sizes.size() != h.fields.size() || types.size() != h.fields.size() ||
      counts.size() != h.fields.size()) {
    throw ParseError::in_file(path,
                              "FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  }
  std::size_t offset = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    h.fields[i].size = sizes[i];
    h.fields[i].type = types[i];
    h.fields[i].count = counts[i];
    h.fields[i].offset = offset;
    offset += static_cast<std::size_t>(sizes[i]) * static_cast<std::size_t>(counts[i]);
  }
  if (h.height != 0 && h.width > std::numeric_limits<std::size_t>::max() / h.height) {
    throw ParseError::in_file(path, "WIDTH x HEIGHT (" + std::to_string(h.width) + " x " +
                                        std::to_string(h.height) + ") is too large");
  }
  if (!h.has_points) h.points = h.width * h.height;
  if (h.points != h.width * h.height) {
    throw ParseError::in_file(path, "POINTS differs from WIDTH x HEIGHT");
  }
  return h;
}

const Field& xyz_field(const Header& h, const char* name, const std::string& path) {
  for (const Field& f : h.fields) {
    if (f.name == name) {
      if (f.type != 'F' || (f.size != 4 && f.size != 8) || f.count != 1) {
        throw ParseError::in_file(path, std::string("field ") + name + " must be F 4 or F 8");
      }
      return f;
    }
  }
  throw ParseError::in_file(path, std::string("no field ") + name);
}

std::size_t record_size(const Header& h) {
  const Field& last = h.fields.back();
  return last.offset + static_cast<std::size_t>(last.size * last.count);
}

float read_value(const char* p, int size) {
  if (size == 4) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  double d;
  std::memcpy(&d, p, 8);
  return static_cast<float>(d);
}

// LZF's best case: a 3-byte back reference gives 264 bytes.
constexpr std::uint32_t kLzfMaxExpansion = 88;

// LZF decompression (the codec of PCD's binary_compressed): literal runs and back references.
std::string lzf_decompress(const char* in, std::size_t in_size, std::size_t out_size,
                           const std::string& path, std::size_t base_offset) {
  std::string out(out_size, '\0');
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    const unsigned ctrl = static_cast<unsigned char>(in[ip++]);
    if (ctrl < 32) {  // literal run of ctrl + 1 bytes
      const std::size_t len = ctrl + 1;
      if (ip + len > in_size || op + len > out_size) {
        throw ParseError::at_offset(path, base_offset + ip, "corrupt compressed data");
      }
      std::memcpy(&out[op], in + ip, len);
      ip += len;
      op += len;
    } else {  // back reference
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_size)
          throw ParseError::at_offset(path, base_offset + ip, "corrupt compressed data");
        len += static_cast<unsigned char>(in[ip++]);
      }
      len += 2;
      if (ip >= in_size)
        throw ParseError::at_offset(path, base_offset + ip, "corrupt compressed data");
      const std::size_t back = ((ctrl & 0x1f) << 8) + static_cast<unsigned char>(in[ip++]) + 1;
      if (back > op || op + len > out_size) {
        throw ParseError::at_offset(path, base_offset + ip, "corrupt compressed data");
      }
      for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];
    }
  }
  if (op != out_size)
    throw ParseError::at_offset(path, base_offset + ip, "compressed data too short");
  return out;
}

}  // namespace

PcdCloud read_pcd(const std::string& path) {
  const std::string text = read_file(path);
  const Header h = parse_header(text, path);
  const Field& fx = xyz_field(h, "x", path);
  const Field& fy = xyz_field(h, "y", path);
  const Field& fz = xyz_field(h, "z", path);
  PcdCloud cloud;
  cloud.width = h.width;
  cloud.height = h.height;
  cloud.viewpoint = h.viewpoint;
  const std::size_t rec = record_size(h);
  // Every branch checks that POINTS fits the bytes after the header before it allocates them.
  const std::size_t body_bytes = text.size() - h.data_offset;

  if (h.data == "ascii") {
    if (h.points > body_bytes / 2 + 1) {  // a point takes at least a value and a newline
      throw ParseError::in_file(path, "POINTS says " + std::to_string(h.points) + ", more than " +
                                          std::to_string(body_bytes) +
                                          " bytes of ascii data can hold");
    }
    cloud.points.resize(h.points);
    std::size_t point = 0;
    std::size_t line_no = h.data_line;
    const std::string_view body(text.data() + h.data_offset, text.size() - h.data_offset);
    // Column of x, y, z among the ascii values (COUNT > 1 fields take several columns).
    auto column = [&](const Field& f) {
      std::size_t c = 0;
      for (const Field& g : h.fields) {
        if (&g == &f) return c;
        c += static_cast<std::size_t>(g.count);
      }
      return c;
    };
    const std::size_t cx = column(fx), cy = column(fy), cz = column(fz);
    std::size_t columns = 0;
    for (const Field& g : h.fields) columns += static_cast<std::size_t>(g.count);
    detail::for_each_line(body, [&](std::string_view line, std::size_t rel) {
      line_no = h.data_line + rel;
      if (detail::is_blank_or_comment(line)) return;
      if (point >= h.points) throw ParseError::at_line(path, line_no, "more points than POINTS");
      // nan is legal in PCD ascii data; parse with strtof so that it is accepted.
      std::vector<float> v;
      std::istringstream in{std::string(line)};
      for (std::string tok; in >> tok;) {
        char* end = nullptr;
        v.push_back(std::strtof(tok.c_str(), &end));
        if (end != tok.c_str() + tok.size()) {
          throw ParseError::at_line(path, line_no, "not a number: '" + tok + "'");
        }
      }
      if (v.size() != columns) {
        throw ParseError::at_line(path, line_no, "expected " + std::to_string(columns) + " values");
      }
      cloud.points[point++] = Eigen::Vector3f(v[cx], v[cy], v[cz]);
    });
    if (point != h.points) {
      throw ParseError::in_file(path, "ascii data holds " + std::to_string(point) +
                                          " points, POINTS says " + std::to_string(h.points));
    }
  } else if (h.data == "binary") {
    if (h.points > body_bytes / rec) {  // h.points * rec would not fit (and might overflow)
      throw ParseError::at_offset(path, text.size(),
                                  "file ends early: binary data needs " + std::to_string(h.points) +
                                      " x " + std::to_string(rec) + " bytes after offset " +
                                      std::to_string(h.data_offset));
    }
    cloud.points.resize(h.points);
    const char* base = text.data() + h.data_offset;
    for (std::size_t i = 0; i < h.points; ++i) {
      const char* r = base + i * rec;
      cloud.points[i] =
          Eigen::Vector3f(read_value(r + fx.offset, fx.size), read_value(r + fy.offset, fy.size),
                          read_value(r + fz.offset, fz.size));
    }
  } else if (h.data == "binary_compressed") {
    if (text.size() - h.data_offset < 8) {
      throw ParseError::at_offset(path, text.size(), "file ends inside the compressed header");
    }
    std::uint32_t csize = 0, usize = 0;
    std::memcpy(&csize, text.data() + h.data_offset, 4);
    std::memcpy(&usize, text.data() + h.data_offset + 4, 4);
    if (h.points > std::numeric_limits<std::uint32_t>::max() / rec || usize != h.points * rec) {
      throw ParseError::at_offset(path, h.data_offset + 4,
                                  "uncompressed size does not match POINTS");
    }
    if (text.size() - h.data_offset - 8 < csize) {
      throw ParseError::at_offset(path, text.size(), "file ends inside the compressed data");
    }
    if (usize > std::uint64_t{kLzfMaxExpansion} * csize) {  // before allocating usize bytes
      throw ParseError::at_offset(path, h.data_offset + 4,
                                  "uncompressed size " + std::to_string(usize) + " is more than " +
                                      std::to_string(csize) + " compressed bytes can hold");
    }
    cloud.points.resize(h.points);
    const std::string raw =
        lzf_decompress(text.data() + h.data_offset + 8, csize, usize, path, h.data_offset + 8);
    // Compressed PCD stores the fields one after another (all x, then all y, ...).
    auto soa = [&](const Field& f, std::size_t i) {
      return read_value(raw.data() + f.offset * h.points + i * static_cast<std::size_t>(f.size),
                        f.size);
    };
    for (std::size_t i = 0; i < h.points; ++i) {
      cloud.points[i] = Eigen::Vector3f(soa(fx, i), soa(fy, i), soa(fz, i));
    }
  } else {
    throw ParseError::at_line(path, h.data_line, "unknown DATA encoding '" + h.data + "'");
  }
  return cloud;
}

void write_pcd(const std::string& path, const std::vector<Eigen::Vector3f>& points,
               PcdEncoding encoding, const Eigen::Isometry3d& viewpoint) {
  write_file_atomically(path, [&](std::ostream& out) {
    const Eigen::Vector3d t = viewpoint.translation();
    const Eigen::Quaterniond q(viewpoint.rotation());
    out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
        << "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << points.size() << "\nHEIGHT 1\n"
        << std::setprecision(std::numeric_limits<double>::max_digits10) << "VIEWPOINT " << t.x()
        << ' ' << t.y() << ' ' << t.z() << ' ' << q.w() << ' ' << q.x() << ' ' << q.y() << ' '
        << q.z() << "\nPOINTS " << points.size() << "\nDATA "
        << (encoding == PcdEncoding::ascii ? "ascii" : "binary") << '\n';
    if (encoding == PcdEncoding::ascii) {
      out << std::setprecision(std::numeric_limits<float>::max_digits10);
      for (const Eigen::Vector3f& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    } else {
      static_assert(sizeof(Eigen::Vector3f) == 12, "Vector3f must be three packed floats");
      out.write(reinterpret_cast<const char*>(points.data()),
                static_cast<std::streamsize>(points.size() * sizeof(Eigen::Vector3f)));
    }
  });
}

}  // namespace strata::data
