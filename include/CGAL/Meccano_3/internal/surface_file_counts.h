// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether the counts an OFF or PLY file announces fit in the file, checked before CGAL's readers
// allocate by them: they size the point and face arrays by the header's counts, a face by its own
// count and a PLY list by its length, and only then find the file short.

#ifndef CGAL_MECCANO_3_INTERNAL_SURFACE_FILE_COUNTS_H
#define CGAL_MECCANO_3_INTERNAL_SURFACE_FILE_COUNTS_H

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

inline std::string count_text(double n) { return std::to_string(static_cast<long long>(n)); }

// Whether elements of the given counts, each of at least `numbers` numbers (one at least: the
// readers loop over the items of an element of none) of `bytes_per_number` bytes, fit in `bytes`.
inline bool elements_fit(const std::vector<std::pair<std::string, double>>& elements, const std::vector<int>& numbers,
                         double bytes_per_number, std::uintmax_t bytes, std::string& why)
{
  double needed = 0;
  for(std::size_t e = 0; e < elements.size(); ++e) needed += elements[e].second * std::max(numbers[e], 1) * bytes_per_number;
  if(needed <= double(bytes)) return true;
  why = "its header announces";
  for(std::size_t e = 0; e < elements.size(); ++e) why += (e ? ", " : " ") + count_text(elements[e].second) + " " + elements[e].first;
  why += ", more than its " + std::to_string(bytes) + " bytes can hold";
  return false;
}

// Whether the length a face or list announces (`what` n) fits in the `left` bytes of the file,
// each item taking `item_bytes`.
inline bool length_fits(double n, double item_bytes, double left) { return n >= 0 && n * item_bytes <= left; }

// Refuses a length that does not fit (the message is made only then: the checks run per line).
inline bool refuse_length(const std::string& what, double n, double left, std::string& why)
{
  why = what + " announces " + count_text(n) + (n < 0 ? " vertices" : " vertices, more than the file's last " + count_text(left) + " bytes can hold");
  return false;
}

inline double bytes_left(std::istream& in, std::uintmax_t bytes)
{
  const std::streamoff at = in.tellg();
  return at < 0 ? 0. : double(bytes) - double(at);
}

// An integer of `size` bytes (1 to 8) in the file's byte order: binary OFF's big-endian 32-bit
// counts, a binary PLY list's length.
inline bool read_integer(std::istream& in, int size, bool big_endian, bool is_signed, double& value)
{
  unsigned char b[8];
  if(!in.read(reinterpret_cast<char*>(b), size)) return false;
  std::uint64_t u = 0;
  for(int i = 0; i < size; ++i) u |= std::uint64_t(b[big_endian ? size - 1 - i : i]) << (8 * i);
  value = is_signed && (u >> (8 * size - 1)) != 0 ? double(u) - std::ldexp(1., 8 * size) : double(u);
  return true;
}

// The 32-bit integer at `at` in `word`, as a stream's `>> int` reads it: a sign, digits, the rest
// left for the next read; false where the stream fails (no digit, out of range).
inline bool read_int(const std::string& word, std::size_t& at, double& value)
{
  const bool plus = word[at] == '+';
  const char* p = word.data() + at + plus;
  const char* const end = word.data() + word.size();
  if(p == end || !((*p >= '0' && *p <= '9') || (*p == '-' && !plus))) return false;
  int n = 0;
  const std::from_chars_result read = std::from_chars(p, end, n);
  if(read.ec != std::errc()) return false;
  at = std::size_t(read.ptr - word.data());
  value = n;
  return true;
}

// Whether [b, e) is a number that an istream reads whole, as from_chars does: [+-]digits[.digits]
// [(e|E)[+-]digits], with a digit before or after the point.
inline bool is_plain_number(const char* b, const char* e)
{
  auto digits = [&](const char*& p) {
    const char* start = p;
    while(p != e && *p >= '0' && *p <= '9') ++p;
    return p != start;
  };
  const char* p = b + (b != e && (*b == '+' || *b == '-'));
  bool mantissa = digits(p);
  if(p != e && *p == '.') mantissa = digits(++p) || mantissa;
  if(!mantissa) return false;
  if(p != e && (*p == 'e' || *p == 'E')) {
    ++p;
    p += p != e && (*p == '+' || *p == '-');
    if(!digits(p)) return false;
  }
  return p == e;
}

// The numbers of a text OFF line as CGAL's reader takes them: up to a '#', while they read as
// numbers. A line of plain numbers (every line a writer makes) is read without a stream.
inline void off_line_numbers(const std::string& text, std::vector<double>& numbers)
{
  numbers.clear();
  const char* p = text.data();
  const char* const end = p + std::min(text.find('#'), text.size());
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
  for(;;) {
    while(p != end && space(*p)) ++p;
    if(p == end) return;
    const char* q = p;
    while(q != end && !space(*q)) ++q;
    double d = 0;
    if(!is_plain_number(p, q)) break;
    const std::from_chars_result read = std::from_chars(p + (*p == '+'), q, d);
    if(read.ptr != q || read.ec != std::errc()) break; // out of range: as the stream takes it
    numbers.push_back(d);
    p = q;
  }
  numbers.clear();
  std::istringstream fields(text.substr(0, text.find('#')));
  for(double d; fields >> d;) numbers.push_back(d);
}

// CGAL's text OFF reader reads a point's normal and texture coordinates from the numbers of its line
// unchecked, and once a point (a face) of a coloured OFF had a colour, a colour after every point
// (face), unchecked too: so a point's line needs its `needed` numbers, and the colours past them
// (`colours`: whether the keyword has a C) must be as many on every line, 0, 1 (an index into its
// map of 149 colours), 3 or 4. `colour_count` is the lines' count so far, -1 before the first.
inline bool off_line_fits(const std::vector<double>& numbers, double needed, bool colours, const char* what,
                          double index, double& colour_count, std::string& why)
{
  const double n = double(numbers.size());
  if(n < needed) {
    why = what + count_text(index) + " has " + count_text(n) + " numbers, fewer than the " + count_text(needed) +
          " its format needs";
    return false;
  }
  if(!colours) return true;
  const double c = n - needed;
  if(colour_count < 0) colour_count = c;
  if(c != colour_count || (c != 0 && c != 1 && c != 3 && c != 4)) {
    why = what + count_text(index) + " has " + count_text(c) +
          " colour numbers (0, 1, 3 or 4, as many on every line; the first had " + count_text(colour_count) + ")";
    return false;
  }
  const double colour = c == 1 ? numbers[std::size_t(needed)] : 0.;
  if(!(colour >= 0 && colour < 149 && colour == std::floor(colour))) {
    why = what + count_text(index) + "'s colour index is not one of the 149 of the OFF colour map";
    return false;
  }
  return true;
}

// The words after an OFF keyword, as CGAL's reader takes them: on the keyword's line, then on the
// next ones, comments skipped. `from_line` tells where the last one came from.
class Off_words
{
public:
  Off_words(std::istream& in, const std::string& rest_of_line) : in_(in), line_(rest_of_line) {}
  bool next(std::string& token)
  {
    for(;;) {
      if(from_line && !(line_ >> token)) from_line = false;
      if(!from_line && !(in_ >> token)) return false;
      if(token[0] != '#') return true;
      if(from_line) line_.setstate(std::ios::eofbit);
      else std::getline(in_, token);
    }
  }
  bool from_line = true;

private:
  std::istream& in_;
  std::istringstream line_;
};

// The numbers of a point of an OFF file whose keyword has `prefix`: 3 (4 with a 4), twice with an N,
// and 2 (3 with a 4) more with ST.
inline int off_point_numbers(const std::string& prefix)
{
  const int w = prefix.find('4') != std::string::npos;
  return (3 + w) * (prefix.find('N') != std::string::npos ? 2 : 1) + (prefix.compare(0, 2, "ST") == 0 ? 2 + w : 0);
}

// Binary OFF, after its BINARY word: big-endian, the counts, then per point its floats, then per face
// its count and its indices (CGAL's reader reads no colours).
inline bool binary_off_counts_fit(std::istream& in, const std::string& prefix, std::uintmax_t bytes, std::string& why)
{
  if(prefix.find('n') != std::string::npos) return true; // not read by CGAL: it says so
  const int floats = off_point_numbers(prefix);
  auto int32 = [&](double& value) { return read_integer(in, 4, true, true, value); };
  double points = 0, faces = 0, edges = 0;
  if(!int32(points) || !int32(faces) || !int32(edges)) return true; // the reader finds the file short
  if(points < 0 || faces < 0) {
    why = "its header announces " + count_text(points) + " points, " + count_text(faces) + " faces";
    return false;
  }
  if(!elements_fit({{"points", points}, {"faces", faces}}, {floats, 1}, 4., bytes, why)) return false;
  in.ignore(std::streamsize(points) * floats * 4);
  // The bytes left counted from one position, as for text.
  const std::streamoff faces_at = in.tellg();
  double at = double(faces_at);
  for(double f = 0; f < faces; ++f) {
    double n = 0;
    if(!int32(n)) return true;
    at += 4;
    const double left = faces_at < 0 ? bytes_left(in, bytes) : double(bytes) - at;
    if(!length_fits(n, 4., left)) return refuse_length("face " + count_text(f), n, left, why);
    in.ignore(std::streamsize(n) * 4);
    at += n * 4;
  }
  return true;
}

// Text OFF's points and faces, after the rest of the counts' line: each point's line needs its
// numbers, and a face's count cannot exceed half the bytes left.
inline bool text_off_lines_fit(std::istream& in, const std::string& prefix, double points, double faces,
                               std::uintmax_t bytes, std::string& why)
{
  std::string text;
  const bool colours = prefix.find('C') != std::string::npos;
  const double needed = off_point_numbers(prefix);
  const bool dimensioned = prefix.find('n') != std::string::npos; // not read by CGAL: it says so
  double point_colours = -1, face_colours = -1;
  std::vector<double> numbers;
  for(double k = 0; k < points && std::getline(in, text);)
    if(text.find_first_not_of(" \t\r") != std::string::npos && text[text.find_first_not_of(" \t\r")] != '#') {
      if(!dimensioned) {
        off_line_numbers(text, numbers);
        if(!off_line_fits(numbers, needed, colours, "point ", k, point_colours, why)) return false;
      }
      ++k;
    }
  // The bytes left from each face's line on, counted from one position (a tellg per line costs a
  // system call); a stream that cannot tell its position leaves each line only its own length.
  const std::streamoff faces_at = in.tellg();
  double at = double(faces_at);
  for(double f = 0; f < faces && std::getline(in, text);) {
    const double left = faces_at < 0 ? double(text.size()) : double(bytes) - at;
    at += double(text.size()) + 1;
    off_line_numbers(text, numbers);
    if(numbers.empty()) continue; // an empty or comment line
    const double n = numbers[0];
    if(!length_fits(n, 2., left)) return refuse_length("face " + count_text(f), n, left, why);
    // A face short of indices is refused by the reader before its colour.
    if(!dimensioned && double(numbers.size()) >= n + 1 &&
       !off_line_fits(numbers, n + 1, colours, "face ", f, face_colours, why))
      return false;
    ++f;
  }
  return true;
}

// OFF, after its keyword (`prefix` is what comes before "OFF": ST, C, N, 4, n) and the rest of its
// line, `rest_of_line`.
inline bool off_counts_fit(std::istream& in, const std::string& prefix, const std::string& rest_of_line,
                           std::uintmax_t bytes, std::string& why)
{
  Off_words words(in, rest_of_line);
  std::string token;
  if(!words.next(token)) return true;
  // A word that does not start with a digit is a keyword to the reader, up to its first character
  // that is neither a letter nor a digit ("BINARY\x10..." is BINARY); any other than BINARY fails.
  const std::size_t keyword_end = std::size_t(
    std::find_if(token.begin(), token.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }) - token.begin());
  if(keyword_end == 6 && token.compare(0, 6, "BINARY") == 0) {
    if(!words.from_line) std::getline(in, token);
    return binary_off_counts_fit(in, prefix, bytes, why);
  }
  // Text: the counts, read as the reader's `in >> int` reads them (a word may hold two: "1000+4 0"
  // is 1000 points and 4 faces), each element taking at least a digit and a separator per number.
  std::vector<double> counts;
  for(std::size_t at = 0; counts.size() < 2;) {
    if(at == token.size()) {
      if(!words.next(token)) return true;
      at = 0;
    }
    double n = 0;
    if(!read_int(token, at, n) || n < 0) return true; // not counts: the reader says what is wrong
    counts.push_back(n);
  }
  if(!elements_fit({{"points", counts[0]}, {"faces", counts[1]}}, {3, 4}, 2., bytes, why)) return false;
  if(!words.from_line) std::getline(in, token);
  return text_off_lines_fit(in, prefix, counts[0], counts[1], bytes, why);
}

// A PLY header: each element's name, count and properties.
struct Ply_property
{
  int bytes = 0;       // of a scalar, or of a list's items (0: a type the reader refuses)
  int count_bytes = 0; // of a list's length; 0 for a scalar
  bool signed_count = false;
  bool integer_count = false; // a list's length of an integer type
};
struct Ply_header
{
  std::string format;
  std::vector<std::pair<std::string, double>> elements; // for the messages, and the counts
  std::vector<std::string> names;
  std::vector<std::vector<Ply_property>> properties;
  std::vector<int> numbers; // per element, how many numbers a record has at least
};

inline int ply_type_bytes(const std::string& type)
{
  for(const auto& [name, size] : std::vector<std::pair<const char*, int>>{
        {"char", 1}, {"int8", 1}, {"uchar", 1}, {"uint8", 1}, {"short", 2}, {"int16", 2}, {"ushort", 2},
        {"uint16", 2}, {"int", 4}, {"int32", 4}, {"uint", 4}, {"uint32", 4}, {"float", 4}, {"float32", 4},
        {"double", 8}, {"float64", 8}})
    if(type == name) return size;
  return 0;
}

// The PLY header after its first line, read as CGAL's reader does: the second line is the format
// whatever its first word, the header ends at a line whose first word is end_header. False (and
// `why`) for what that reader would take wrongly: a negative count, a property before any element,
// a vertex coordinate not of a floating-point type (it casts them so, unchecked).
inline bool read_ply_header(std::istream& in, Ply_header& h, std::string& why)
{
  std::string line, element;
  for(int number = 2; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string key, name;
    fields >> key;
    if(number == 2) {
      fields >> h.format;
    } else if(key == "end_header") {
      break;
    } else if(key == "element") {
      // The count as the reader reads it, into a std::size_t: "-1" (or "-1e-5") is 2^64 - 1 to it.
      std::size_t count = 0;
      if(fields >> name >> count) {
        if(count > std::numeric_limits<std::size_t>::max() / 2) { // a negative count: it would loop for ever
          why = "its header announces -" + std::to_string(0 - count) + " " + name + " elements";
          return false;
        }
        const double n = double(count);
        element = name;
        h.elements.emplace_back(name + (name == "vertex" ? " records" : " elements"), n);
        h.names.push_back(name);
        h.properties.emplace_back();
        h.numbers.push_back(0);
      }
    } else if(key == "property") {
      if(h.numbers.empty()) { // CGAL's reader would add it to the last element of none
        why = "its header has a property before any element";
        return false;
      }
      ++h.numbers.back(); // a list counts once: its length is at least a number
      std::string type, count_type, item_type;
      fields >> type;
      Ply_property p;
      if(type == "list") {
        fields >> count_type >> item_type;
        p.count_bytes = ply_type_bytes(count_type);
        p.signed_count = count_type.find('u') == std::string::npos;
        p.integer_count = count_type.find("float") == std::string::npos && count_type != "double";
        p.bytes = p.count_bytes ? ply_type_bytes(item_type) : 0;
      } else {
        p.bytes = ply_type_bytes(type);
      }
      h.properties.back().push_back(p);
      fields >> name;
      const bool coordinate = (element == "vertex" || element == "vertices") && (name == "x" || name == "y" || name == "z");
      if(coordinate && type != "float" && type != "float32" && type != "double" && type != "float64") {
        why = "its vertex coordinate " + name + " is of type " + type + ", not float or double";
        return false;
      }
    }
  }
  return true;
}

// The PLY records after the header `h`, walked as the reader reads them: each list's length must
// fit in what is left of the file (checked before the list is skipped).
inline bool ply_records_fit(std::istream& in, const Ply_header& h, std::uintmax_t bytes, std::string& why)
{
  const bool binary = h.format != "ascii", big_endian = h.format == "binary_big_endian";
  std::string token;
  for(std::size_t e = 0; e < h.elements.size(); ++e) {
    const auto& ps = h.properties[e];
    if(std::any_of(ps.begin(), ps.end(), [](const Ply_property& p) { return p.bytes == 0; })) return true; // the reader refuses
    const bool lists = std::any_of(ps.begin(), ps.end(), [](const Ply_property& p) { return p.count_bytes > 0; });
    if(binary && !lists) { // fixed-size records
      std::streamsize record = 0;
      for(const Ply_property& p : ps) record += p.bytes;
      in.ignore(record * std::streamsize(h.elements[e].second));
      continue;
    }
    for(double k = 0; k < h.elements[e].second; ++k)
      for(const Ply_property& p : ps) {
        double n = 1;
        if(binary) {
          if(p.count_bytes && !read_integer(in, p.count_bytes, big_endian, p.signed_count, n))
            return true; // the reader finds the file short
        } else {
          if(!(in >> token)) return true;
          if(p.count_bytes) n = std::strtod(token.c_str(), nullptr);
          // The reader's `>>` of an integer stops at the first character that is not a digit: it
          // reads "368124552e-9" as 368124552, and what follows fails the next reads, whose values
          // it then takes as they were (the fuzzer's: a list of 368 million). So an integer length
          // must be written as one.
          const std::size_t sign = token[0] == '-' || token[0] == '+';
          if(p.integer_count && (token.size() == sign || token.find_first_not_of("0123456789", sign) != std::string::npos)) {
            why = h.names[e] + " " + count_text(k) + "'s list length \"" + token.substr(0, 40) + "\" is not an integer";
            return false;
          }
        }
        if(p.count_bytes == 0) {
          if(binary) in.ignore(p.bytes);
          continue;
        }
        const double left = bytes_left(in, bytes);
        if(!length_fits(n, binary ? p.bytes : 2., left))
          return refuse_length(h.names[e] + " " + count_text(k) + "'s list", n, left, why);
        if(binary) {
          in.ignore(std::streamsize(n) * p.bytes);
        } else {
          for(double i = 0; i < n && in >> token; ++i) {}
        }
      }
  }
  return true;
}

// PLY, after its first line: the header's elements must fit in the file, a vertex's x, y and z must
// be floating-point, and every list's length must fit in what is left of the file.
inline bool ply_counts_fit(std::istream& in, std::uintmax_t bytes, std::string& why)
{
  Ply_header h;
  return read_ply_header(in, h, why) && elements_fit(h.elements, h.numbers, h.format != "ascii" ? 1. : 2., bytes, why) &&
         ply_records_fit(in, h, bytes, why);
}

// Whether an OFF or PLY file announces only what CGAL's readers take safely (see above). Other
// formats have no counts to check.
inline bool counts_fit_file(std::istream& in, std::uintmax_t bytes, std::string& why)
{
  // The keyword as CGAL's OFF reader scans it: after blank space and comment lines, the letters and
  // digits up to the first other character, which it drops.
  char c = 0;
  std::string rest;
  while(in >> c && c == '#') std::getline(in, rest);
  if(!in) return true;
  std::string word(1, c);
  rest.clear();
  while(in.get(c) && std::isalnum(static_cast<unsigned char>(c))) word += c;
  if(in && c != '\n') std::getline(in, rest);
  if(word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0)
    return off_counts_fit(in, word.substr(0, word.size() - 3), rest, bytes, why);
  if(word == "ply") return ply_counts_fit(in, bytes, why);
  return true;
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_INTERNAL_SURFACE_FILE_COUNTS_H
