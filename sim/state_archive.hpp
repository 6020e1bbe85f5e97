#pragma once
// A flat binary archive of simulation state for checkpoints (app/run/checkpoint.hpp): what a
// class writes with StateWriter it reads back in the same order with StateReader. Plain
// bytes in this machine's layout: a checkpoint is only ever read by the build that wrote
// it (the checkpoint header carries the build's identity), so no byte order or padding
// conversion is needed, and doubles round-trip bit for bit.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace fracture::sim {

// FNV-1a, 64 bit: content hashes of checkpoints, scene files and states (not a
// cryptographic hash: it detects corruption and mix-ups, not tampering).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 14695981039346656037ull);

class StateWriter {
public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    raw(&v, sizeof v);
  }
  // Contiguous arrays of plain values or fixed-size Eigen matrices (bytes as in memory).
  template <class T>
  void array(const std::vector<T>& v) {
    value<std::uint64_t>(v.size());
    raw(v.data(), v.size() * sizeof(T));
  }
  void string(std::string_view s) {
    value<std::uint64_t>(s.size());
    raw(s.data(), s.size());
  }
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

private:
  std::string bytes_;
};

// Reads what StateWriter wrote. Reading past the end, or an array longer than the bytes
// left, throws Error(Input) naming `source` (a truncated or corrupt checkpoint).
class StateReader {
public:
  StateReader(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}
  template <class T>
  T value() {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    T v;
    raw(&v, sizeof v);
    return v;
  }
  template <class T>
  void value(T& v) { v = value<T>(); }
  template <class T>
  void array(std::vector<T>& v) {
    const std::uint64_t n = value<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / (sizeof(T) ? sizeof(T) : 1)) fail("an array runs past the end");
    v.resize(n);
    raw(v.data(), n * sizeof(T));
  }
  std::string string() {
    const std::uint64_t n = value<std::uint64_t>();
    if (n > bytes_.size() - pos_) fail("a string runs past the end");
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  void raw(void* p, std::size_t n);
  // Throws Error(Input) saying `what` unless ok (a count that must match the world's).
  void expect(bool ok, const std::string& what) {
    if (!ok) fail(what);
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  [[noreturn]] void fail(const std::string& what) const;

private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::string source_;
};

}  // namespace fracture::sim
