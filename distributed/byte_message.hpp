#pragma once
// A message between ranks as plain bytes: values appended in order by ByteWriter and taken
// back in the same order by ByteReader. Both ranks run the same binary on the same kind of
// machine (an MPI job does not mix architectures), so a value travels as its own bytes, and a
// float arrives with the very bits it left with: the image stays bit for bit the same.
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace raystep::distributed {

class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const unsigned char*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  // A vector of plain values: its length, then its elements.
  template <class T>
  void put_all(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(static_cast<uint64_t>(values.size()));
    const auto* p = reinterpret_cast<const unsigned char*>(values.data());
    bytes_.insert(bytes_.end(), p, p + values.size() * sizeof(T));
  }
  template <class T>
  void put_optional(const std::optional<T>& value) {
    put(static_cast<uint8_t>(value.has_value()));
    if (value) put(*value);
  }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::vector<unsigned char>& bytes) : bytes_(bytes) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <class T>
  std::vector<T> get_all() {
    const auto count = get<uint64_t>();
    if (count > (bytes_.size() - at_) / (sizeof(T) == 0 ? 1 : sizeof(T)))
      throw std::runtime_error("a message between ranks is shorter than its contents say");
    std::vector<T> values(count);
    const auto* from = take(count * sizeof(T));
    // An empty vector's data() may be null, and memcpy's pointers must never be, even for 0 bytes.
    if (count > 0) std::memcpy(values.data(), from, count * sizeof(T));
    return values;
  }
  template <class T>
  std::optional<T> get_optional() {
    if (get<uint8_t>() == 0) return std::nullopt;
    return get<T>();
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  const unsigned char* take(size_t n) {
    if (n > bytes_.size() - at_)
      throw std::runtime_error("a message between ranks is shorter than its contents say");
    const unsigned char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  const std::vector<unsigned char>& bytes_;
  size_t at_ = 0;
};

}  // namespace raystep::distributed
