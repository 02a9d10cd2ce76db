#include "io/atomic_file.hpp"
#include "io/stdout.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <climits>
#include <csignal>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace kneewalk::io {

void fail_write(const std::string& path, const std::string& reason) {
  throw std::runtime_error("cannot write " + path + ": " + reason);
}

namespace {

namespace fs = std::filesystem;

std::string errno_text() { return std::strerror(errno); }

std::string dir_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

// --- temporaries removed on SIGINT / SIGTERM / SIGHUP -------------------------------------
// The handler may only call async-signal-safe functions, so the registry is a fixed table of
// paths with atomic flags; a temporary that finds it full is still removed by its owner.
struct Slot {
  std::atomic<bool> taken{false};
  std::atomic<bool> armed{false};
  char path[PATH_MAX];
};
std::array<Slot, 256> g_slots;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[3];

extern "C" void remove_temporaries(int sig) {
  for (Slot& s : g_slots)
    if (s.armed.load()) ::unlink(s.path);
  for (int i = 0; i < 3; ++i)
    if (kSignals[i] == sig) ::sigaction(sig, &g_previous[i], nullptr);
  ::raise(sig);  // the previous disposition (by default: terminate with this signal)
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int i = 0; i < 3; ++i) {
      struct sigaction now {};
      ::sigaction(kSignals[i], nullptr, &g_previous[i]);
      if (g_previous[i].sa_handler == SIG_IGN) continue;  // e.g. nohup: the signal is not ours
      now.sa_handler = remove_temporaries;
      sigemptyset(&now.sa_mask);
      ::sigaction(kSignals[i], &now, nullptr);
    }
  });
}

int arm(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (std::size_t i = 0; i < g_slots.size(); ++i) {
    bool expected = false;
    if (!g_slots[i].taken.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].armed.store(true);
    return static_cast<int>(i);
  }
  return -1;
}

void disarm(int slot) {
  if (slot < 0) return;
  g_slots[slot].armed.store(false);
  g_slots[slot].taken.store(false);
}

// An exclusive lock on the directory for the duration of a commit.
class DirLock {
 public:
  explicit DirLock(const std::string& dir) : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);  // best effort: a file system without locks still renames
  }
  ~DirLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_;
};

// After the renames: a rename is durable only once its directory is synced, so a crash cannot
// bring back the old set, or half of the new one, after the command said it was written.
void sync_directory(const std::string& dir, const std::string& target) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail_write(target, "directory " + dir + ": " + errno_text());
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file system without sync
  const std::string why = ok ? "" : errno_text();
  ::close(fd);
  if (!ok) fail_write(target, "syncing directory " + dir + ": " + why);
}

const char* kind_of(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The mode a replaced file keeps, or -1 for a new one (then the umask decides).
int existing_mode(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return -1;
    fail_write(path, errno_text());
  }
  if (!S_ISREG(st.st_mode)) fail_write(path, std::string("it is ") + kind_of(st.st_mode) + ", refusing to replace it");
  return static_cast<int>(st.st_mode & 07777);
}

}  // namespace

void check_replaceable(const std::string& path) {
  if (path.empty()) fail_write("''", "empty path");
  existing_mode(path);
  const std::string dir = dir_of(path);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) fail_write(path, "directory " + dir + ": " + errno_text());
  if (!S_ISDIR(st.st_mode)) fail_write(path, dir + " is not a directory");
}

bool is_stdout(const std::string& path) {
  return path == "-" || path == "/dev/stdout" || path == "/dev/fd/1" || path == "/proc/self/fd/1";
}

void write_stdout(std::string_view bytes) {
  if ((!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size()) ||
      std::fflush(stdout) != 0)
    fail_write("standard output", errno_text());
}

// Standard output (is_stdout) is written straight through a duplicate of its descriptor: no
// temporary (tmp_ stays empty), nothing to rename or remove.
TempFile::TempFile(std::string target) : target_(std::move(target)) {
  if (is_stdout(target_)) {
    if (std::fflush(stdout) != 0) fail_write("standard output", errno_text());
    fd_ = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0);
    if (fd_ < 0) fail_write("standard output", errno_text());
    return;
  }
  check_replaceable(target_);
  const int mode = existing_mode(target_);
  static std::atomic<unsigned> counter{0};
  const fs::path dir = dir_of(target_);
  // Hidden and *.tmp, unique per process and call: concurrent writers never share one.
  // The name is armed before the file exists: a signal between open() and arming would
  // otherwise kill the process with the temporary left behind (a loaded machine preempts
  // there). Unlinking a name not yet created is harmless.
  install_handlers();
  while (fd_ < 0) {
    std::string name(1, '.');  // appended piecewise: GCC 12 warns (-Wrestrict) on "." + std::string
    for (const std::string& part :
         {fs::path(target_).filename().string(), std::to_string(::getpid()), std::to_string(counter++)}) {
      name += part;
      name += '.';
    }
    name += "tmp";
    tmp_ = (dir / name).string();
    slot_ = arm(tmp_);
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0) break;
    const bool taken = errno == EEXIST;  // a stale temporary of a dead process with our pid
    const std::string why = errno_text();
    disarm(slot_);  // the name is not ours to remove
    slot_ = -1;
    if (!taken) fail_write(target_, why);
  }
  if (mode >= 0 && ::fchmod(fd_, static_cast<mode_t>(mode)) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    ::unlink(tmp_.c_str());
    disarm(slot_);
    fail_write(target_, why);
  }
}

TempFile::TempFile(TempFile&& o) noexcept
    : target_(std::move(o.target_)), tmp_(std::move(o.tmp_)), fd_(o.fd_), slot_(o.slot_), done_(o.done_) {
  o.fd_ = -1;
  o.slot_ = -1;
  o.done_ = true;
}

TempFile::~TempFile() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!done_ && !tmp_.empty()) ::unlink(tmp_.c_str());
  done_ = true;
  disarm(slot_);
  slot_ = -1;
}

void TempFile::write(std::string_view bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail_write(tmp_.empty() ? "standard output" : target_, n < 0 ? errno_text() : "short write");
    written += static_cast<std::size_t>(n);
  }
}

void TempFile::close() {
  if (tmp_.empty()) {  // standard output: the data is in the stream (no sync: a pipe has none)
    const bool closed = fd_ < 0 || ::close(fd_) == 0 || errno == EINTR;
    fd_ = -1;
    if (!closed) fail_write("standard output", errno_text());
    return;
  }
  if (fd_ < 0) fd_ = ::open(tmp_.c_str(), O_RDONLY | O_CLOEXEC);  // written by someone else (a muxer)
  if (fd_ < 0) fail_write(target_, errno_text());
  // fsync reports the ENOSPC or EIO that delayed allocation would otherwise hide until later.
  const bool ok = ::fsync(fd_) == 0 || errno == EINVAL;  // EINVAL: a file system without sync
  const std::string why = ok ? "" : errno_text();
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!ok) fail_write(target_, why);
  if (!closed) fail_write(target_, errno_text());
}

void TempFile::rename_over_target() {
  if (tmp_.empty()) {
    done_ = true;
    return;
  }
  existing_mode(target_);  // refuse a target that changed kind meanwhile
  if (::rename(tmp_.c_str(), target_.c_str()) != 0) fail_write(target_, errno_text());
  done_ = true;
  disarm(slot_);
  slot_ = -1;
}

void TempFile::commit() {
  close();
  if (tmp_.empty()) return rename_over_target();
  const DirLock lock(dir_of(target_));
  rename_over_target();
  sync_directory(dir_of(target_), target_);
}

void FileSet::add(const std::string& target, std::string_view bytes) {
  TempFile f(target);
  f.write(bytes);
  f.close();
  files_.push_back(std::move(f));
}

void FileSet::add(TempFile&& written) {
  written.close();
  files_.push_back(std::move(written));
}

void FileSet::commit() {
  if (files_.empty()) return;
  const DirLock lock(dir_of(files_.back().target()));
  for (TempFile& f : files_) f.rename_over_target();
  std::vector<std::string> synced;  // each directory once (a set may span several)
  for (const TempFile& f : files_) {
    if (f.path().empty()) continue;  // standard output: no directory entry
    const std::string dir = dir_of(f.target());
    if (std::find(synced.begin(), synced.end(), dir) != synced.end()) continue;
    sync_directory(dir, f.target());
    synced.push_back(dir);
  }
  files_.clear();
}

AtomicFile::AtomicFile(std::string path) : tmp_(std::move(path)) {
  out_.open(tmp_.path(), std::ios::binary | std::ios::trunc);
  if (!out_) fail_write(tmp_.target(), errno_text());
  out_.precision(17);
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) fail_write(tmp_.target(), errno ? errno_text() : "write failed");
  tmp_.commit();
}

void write_file_atomic(const std::string& path, std::string_view content) {
  if (is_stdout(path)) return write_stdout(content);
  FileSet set;
  set.add(path, content);
  set.commit();
}

}  // namespace kneewalk::io
