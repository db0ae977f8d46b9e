// Raw binary fields for checkpoints: scalars and vectors of trivially copyable types, in the
// machine's own byte order (a checkpoint is resumed on the machine, or one like it, that
// wrote it). Reads check lengths against a bound and throw on a short or corrupt file.
#pragma once
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace sph::binary {

template <class T>
void put(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
void put(std::ostream& out, const std::vector<T>& v) {
  put(out, static_cast<std::uint64_t>(v.size()));
  if (!v.empty()) out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}

inline void put(std::ostream& out, const std::string& s) {
  put(out, static_cast<std::uint64_t>(s.size()));
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

template <class T>
void get(std::istream& in, T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (!in.read(reinterpret_cast<char*>(&v), sizeof(T))) throw std::runtime_error("checkpoint is truncated");
}

// max_size: the largest length the caller can accept (a corrupt length is refused, not allocated).
template <class T>
void get(std::istream& in, std::vector<T>& v, std::uint64_t max_size) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > max_size) throw std::runtime_error("checkpoint is corrupt (a field of " + std::to_string(n) + " values)");
  v.resize(n);
  if (n > 0 && !in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))))
    throw std::runtime_error("checkpoint is truncated");
}

// A field that must have exactly `expect` values for this scene; `what` names it in the error.
template <class T>
void get_exactly(std::istream& in, std::vector<T>& v, std::size_t expect, const char* what) {
  get(in, v, expect);
  if (v.size() != expect)
    throw std::runtime_error(std::string("the checkpoint's ") + what + " do not fit this scene (" +
                             std::to_string(v.size()) + " values, the scene builds " + std::to_string(expect) + ")");
}

inline void get(std::istream& in, std::string& s, std::uint64_t max_size) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > max_size) throw std::runtime_error("checkpoint is corrupt (a string of " + std::to_string(n) + " bytes)");
  s.resize(n);
  if (n > 0 && !in.read(s.data(), static_cast<std::streamsize>(n))) throw std::runtime_error("checkpoint is truncated");
}

}  // namespace sph::binary
