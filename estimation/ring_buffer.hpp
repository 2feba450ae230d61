#pragma once
// Fixed-capacity FIFO that overwrites its oldest element when full. Storage is allocated once, at
// construction, so pushing on the hot path never allocates. Index 0 is the oldest element.
#include <cstddef>
#include <vector>

namespace hero::estimation {

template <typename T>
class RingBuffer {
 public:
  explicit RingBuffer(std::size_t capacity) : data_(capacity == 0 ? 1 : capacity) {}

  void push(const T& v) {
    data_[(head_ + size_) % data_.size()] = v;
    if (size_ < data_.size()) {
      ++size_;
    } else {
      head_ = (head_ + 1) % data_.size();
    }
  }
  void popFront() {
    if (size_ == 0) return;
    head_ = (head_ + 1) % data_.size();
    --size_;
  }
  // Drops the newest elements, keeping the oldest `n`.
  void truncate(std::size_t n) {
    if (n < size_) size_ = n;
  }
  void clear() { head_ = size_ = 0; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return data_.size(); }
  bool empty() const { return size_ == 0; }
  const T& operator[](std::size_t i) const { return data_[(head_ + i) % data_.size()]; }
  T& operator[](std::size_t i) { return data_[(head_ + i) % data_.size()]; }
  const T& front() const { return (*this)[0]; }
  const T& back() const { return (*this)[size_ - 1]; }

 private:
  std::vector<T> data_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace hero::estimation
