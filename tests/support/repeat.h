// `s` written `n` times, for inputs that must be large.
#pragma once
#include <cstddef>
#include <string>

namespace mcl::test {

inline std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

}  // namespace mcl::test
