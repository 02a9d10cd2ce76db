#pragma once
// The one way kneewalk writes a file: outputs appear whole or not at all.
// Content goes to a uniquely named temporary beside the target (O_EXCL, the target's mode),
// is synced, and is renamed over the target only once complete. Only a regular file or an
// absent path is ever replaced: a symlink, device, FIFO or directory is refused before any
// work. Temporaries are removed by their owner's destructor and, on SIGINT/SIGTERM/SIGHUP,
// by a signal handler. Files that belong together (a dataset and its sidecar, a figure's
// PNG/PDF/SVG, a video's MP4 with its dataset and poster) are committed as one FileSet; the
// last one added is renamed last, so a Makefile target that names it is never newer than its
// companions. After the renames the directory is synced, so that they survive a crash.
// Every failure is a std::runtime_error "cannot write PATH: <reason>" (errno text).
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace kneewalk::io {

// Throws std::runtime_error unless `path` is absent or a regular file in an existing directory.
void check_replaceable(const std::string& path);

// A temporary file beside `target`; removed unless committed.
class TempFile {
 public:
  explicit TempFile(std::string target);
  ~TempFile();
  TempFile(TempFile&&) noexcept;
  TempFile& operator=(TempFile&&) = delete;
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return tmp_; }
  const std::string& target() const { return target_; }
  void write(std::string_view bytes);  // appends through the open descriptor
  void close();                        // fsync, then close (idempotent; reopens to sync if closed)
  void commit();                       // close, then rename over the target

 private:
  friend class FileSet;
  void rename_over_target();
  std::string target_, tmp_;
  int fd_ = -1;
  int slot_ = -1;  // signal-cleanup registration
  bool done_ = false;
};

// Files renamed over their targets together, in the order added, under the directory's lock,
// so concurrent writers of the same set never leave one's CSV beside the other's sidecar.
class FileSet {
 public:
  void add(const std::string& target, std::string_view bytes);  // writes the temporary now
  void add(TempFile&& written);                                 // a temporary already written (streamed) joins the set
  void commit();

 private:
  std::vector<TempFile> files_;
};

// A stream written to a temporary and renamed over `path` by commit().
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile() = default;  // an uncommitted temporary is removed by TempFile
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flush, sync, rename; throws std::runtime_error on failure

 private:
  TempFile tmp_;
  std::ofstream out_;
};

void write_file_atomic(const std::string& path, std::string_view content);

// "cannot write PATH: reason" as a std::runtime_error.
[[noreturn]] void fail_write(const std::string& path, const std::string& reason);

}  // namespace kneewalk::io
