// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A small streaming JSON writer for the figures the programs report (the command's statistics file,
// the Python module's dictionaries, the benchmarks).

#ifndef MECCANO_3_PROGRAMS_JSON_WRITER_H
#define MECCANO_3_PROGRAMS_JSON_WRITER_H

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// Writes nested objects and arrays with one member per line; numbers keep 17 significant digits,
/// non-finite numbers become `null`.
class Json_writer
{
public:
  explicit Json_writer(std::ostream& os) : os_(os) {}

  Json_writer& begin_object(const char* key = nullptr) { return open(key, '{'); }
  Json_writer& end_object() { return close('}'); }
  Json_writer& begin_array(const char* key = nullptr) { return open(key, '['); }
  Json_writer& end_array() { return close(']'); }

  Json_writer& value(const char* key, double x)
  {
    member(key);
    if(!std::isfinite(x)) {
      os_ << "null";
    } else {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.17g", x);
      os_ << buffer;
    }
    return *this;
  }
  Json_writer& value(const char* key, int x) { return integer(key, static_cast<long long>(x)); }
  Json_writer& value(const char* key, long x) { return integer(key, static_cast<long long>(x)); }
  Json_writer& value(const char* key, long long x) { return integer(key, x); }
  Json_writer& value(const char* key, unsigned x) { return integer(key, static_cast<long long>(x)); }
  Json_writer& value(const char* key, unsigned long x) { return integer(key, static_cast<long long>(x)); }
  Json_writer& value(const char* key, unsigned long long x) { return integer(key, static_cast<long long>(x)); }
  Json_writer& value(const char* key, bool x)
  {
    member(key);
    os_ << (x ? "true" : "false");
    return *this;
  }
  Json_writer& value(const char* key, const std::string& s)
  {
    member(key);
    quoted(s);
    return *this;
  }
  Json_writer& value(const char* key, const char* s) { return value(key, std::string(s)); }
  template <class Range>
  Json_writer& values(const char* key, const Range& range)
  {
    begin_array(key);
    for(const auto& x : range) value(nullptr, x);
    return end_array();
  }

private:
  Json_writer& integer(const char* key, long long x)
  {
    member(key);
    os_ << x;
    return *this;
  }
  Json_writer& open(const char* key, char bracket)
  {
    member(key);
    os_ << bracket;
    first_.push_back(true);
    return *this;
  }
  Json_writer& close(char bracket)
  {
    const bool empty = first_.back();
    first_.pop_back();
    if(!empty) newline();
    os_ << bracket;
    if(first_.empty()) os_ << "\n";
    return *this;
  }
  void member(const char* key)
  {
    if(!first_.empty()) {
      if(!first_.back()) os_ << ",";
      first_.back() = false;
      newline();
    }
    if(key) {
      quoted(key);
      os_ << ": ";
    }
  }
  void newline() { os_ << "\n" << std::string(2 * first_.size(), ' '); }
  void quoted(const std::string& s)
  {
    os_ << '"';
    for(char c : s) {
      if(c == '"' || c == '\\') os_ << '\\' << c;
      else if(c == '\n') os_ << "\\n";
      else if(static_cast<unsigned char>(c) < 0x20) os_ << ' ';
      else os_ << c;
    }
    os_ << '"';
  }

  std::ostream& os_;
  std::vector<bool> first_;
};

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // MECCANO_3_PROGRAMS_JSON_WRITER_H
