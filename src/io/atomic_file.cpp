#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <ios>

namespace io {
namespace {
std::string reason() { return errno ? std::string(": ") + std::strerror(errno) : std::string(); }
}  // namespace

AtomicFile::AtomicFile(std::string path, bool binary)
    : path_(std::move(path)), out_(path_ + ".part", binary ? std::ios::binary | std::ios::trunc : std::ios::trunc) {
  if (!out_) throw WriteError("cannot write " + path_ + ".part" + reason());
  if (!binary) out_.precision(9);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(path_ + ".part", ignored);
}

void AtomicFile::commit() {
  errno = 0;
  out_.flush();
  out_.close();
  if (!out_) throw WriteError("cannot write " + path_ + reason() + " (the previous " + path_ + ", if any, is kept)");
  std::error_code ec;
  std::filesystem::rename(path_ + ".part", path_, ec);
  if (ec) throw WriteError("cannot rename " + path_ + ".part to " + path_ + ": " + ec.message());
  committed_ = true;
}

void write_text_atomically(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.out() << text;
  f.commit();
}

}  // namespace io
