#include "sim/state_archive.hpp"

#include "sim/error.hpp"

namespace fracture::sim {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void StateReader::raw(void* p, std::size_t n) {
  if (n > bytes_.size() - pos_) fail("it ends early");
  if (n) std::memcpy(p, bytes_.data() + pos_, n);
  pos_ += n;
}

void StateReader::fail(const std::string& what) const {
  throw Error(ErrorKind::Input, source_ + ": not a usable checkpoint: " + what + " (at byte " + std::to_string(pos_) +
                                    " of " + std::to_string(bytes_.size()) + ")");
}

}  // namespace fracture::sim
