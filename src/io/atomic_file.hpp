// Files written whole or not at all. The bytes go to "<path>.part", which is flushed, closed
// and checked, then renamed over <path>: a reader never sees half a file, and a write that
// fails (a full disk, a file-size limit, a directory gone) removes the .part, leaves the
// previous <path> as it was and throws WriteError naming the file and the system's reason.
#pragma once
#include <fstream>
#include <stdexcept>
#include <string>

namespace io {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  // Text files get 9 significant digits (the CSVs' precision); binary ones are written raw.
  explicit AtomicFile(std::string path, bool binary = false);
  ~AtomicFile();  // an uncommitted file's .part is removed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& out() { return out_; }
  void commit();  // close, check, rename; WriteError on failure

 private:
  std::string path_;
  std::ofstream out_;
  bool committed_ = false;
};

void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace io
