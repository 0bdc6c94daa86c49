// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MECCANO_3_INTERNAL_GROWING_ARRAY_H
#define CGAL_MECCANO_3_INTERNAL_GROWING_ARRAY_H

#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// A flat array of trivially copyable values that grows by std::realloc. A large block then grows in
// place or by remapping its pages (glibc), where std::vector copies it into new memory and the
// system has to provide every page again: for the tens of megabytes of a refined mesh, that copy
// and its page faults were a tenth of the refinement's time.
template <class T>
class Growing_array
{
  static_assert(std::is_trivially_copyable<T>::value, "Growing_array moves its values as bytes");

public:
  Growing_array() = default;
  Growing_array(const Growing_array& other) { *this = other; }
  Growing_array(Growing_array&& other) noexcept { swap(other); }
  Growing_array& operator=(const Growing_array& other)
  {
    if(this != &other) {
      size_ = 0;
      reserve(other.size_);
      if(other.size_ > 0) std::memcpy(data_, other.data_, other.size_ * sizeof(T));
      size_ = other.size_;
    }
    return *this;
  }
  Growing_array& operator=(Growing_array&& other) noexcept
  {
    swap(other);
    return *this;
  }
  ~Growing_array() { std::free(data_); }

  void swap(Growing_array& other) noexcept
  {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(capacity_, other.capacity_);
  }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

  void reserve(std::size_t n)
  {
    if(n <= capacity_) return;
    void* grown = std::realloc(data_, n * sizeof(T));
    if(grown == nullptr) throw std::bad_alloc();
    data_ = static_cast<T*>(grown);
    capacity_ = n;
  }

  // Appends a value-initialized T (zeros, as std::vector's emplace_back()).
  T& emplace_back()
  {
    if(size_ == capacity_) reserve(capacity_ < 8 ? 8 : 2 * capacity_);
    return *new(data_ + size_++) T();
  }

  void push_back(const T& value) { emplace_back() = value; }

private:
  T* data_ = nullptr;
  std::size_t size_ = 0, capacity_ = 0;
};

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_INTERNAL_GROWING_ARRAY_H
