// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The text output of the mesh writers (Medit, Gmsh, TetGen, CSV).

#ifndef CGAL_MECCANO_3_INTERNAL_TEXT_WRITER_H
#define CGAL_MECCANO_3_INTERNAL_TEXT_WRITER_H

#include <CGAL/number_utils.h>

#include <charconv>
#include <ostream>
#include <string>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

namespace internal {

// Text written in large blocks, numbers formatted by std::to_chars: several times faster than the
// stream's formatting, and a double's text is the shortest that reads back as the same double.
class Text_writer
{
public:
  explicit Text_writer(std::ostream& os) : os_(os) {}
  ~Text_writer() { flush(); }
  template <class Number>
  Text_writer& operator<<(Number x)
  {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, x).ptr;
    buffer_.append(text, end);
    if(buffer_.size() > (1 << 20)) flush();
    return *this;
  }
  Text_writer& operator<<(const char* text)
  {
    buffer_ += text;
    return *this;
  }
  /// A point's three coordinates, separated by spaces.
  template <class Point>
  Text_writer& point(const Point& p)
  {
    return *this << CGAL::to_double(p.x()) << " " << CGAL::to_double(p.y()) << " " << CGAL::to_double(p.z());
  }
  void flush()
  {
    os_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

private:
  std::ostream& os_;
  std::string buffer_;
};

// What `write(out)` puts into a Text_writer `out` on `os`, flushed; true when `os` took it all.
template <class Write>
bool write_text(std::ostream& os, Write write)
{
  {
    Text_writer out(os);
    write(out);
  }
  return bool(os);
}

} // namespace internal

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_INTERNAL_TEXT_WRITER_H
