#pragma once
// Files appear whole or not at all: content goes to a temporary file beside the target,
// which is renamed over it only once complete.
#include <fstream>
#include <string>

namespace kneewalk::io {

class AtomicFile {
 public:
  // Throws std::runtime_error naming the path when it cannot be opened for writing.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // discards the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flush, close, rename; throws std::runtime_error on failure

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `content` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace kneewalk::io
