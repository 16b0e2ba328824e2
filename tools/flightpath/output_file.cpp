// Output files written whole or not at all (output_file.hpp).
#include "output_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <ostream>
#include <streambuf>
#include <vector>

namespace flightpath {
namespace {

// The temporary file a signal must remove: a fixed buffer the handler reads without allocating,
// published by setting g_pending last (with the signals blocked around every change).
char g_temporary[PATH_MAX + 1];
volatile std::sig_atomic_t g_pending = 0;

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[sizeof kSignals / sizeof kSignals[0]];
bool g_installed[sizeof kSignals / sizeof kSignals[0]] = {};

// Async-signal-safe: unlink(2), sigaction(2) and raise(3) only. The previous disposition (the
// default: a handler is installed only over SIG_DFL) is restored and the signal raised again, so
// the process still ends by the signal and its parent sees which.
extern "C" void remove_temporary_and_reraise(int signal) {
  if (g_pending) ::unlink(g_temporary);
  g_pending = 0;
  for (size_t k = 0; k < sizeof kSignals / sizeof kSignals[0]; ++k)
    if (kSignals[k] == signal) ::sigaction(signal, &g_previous[k], nullptr);
  ::raise(signal);
}

// Blocks the handled signals for the life of the object (so that registering and unregistering
// the temporary file is atomic with creating and renaming it).
class SignalsBlocked {
 public:
  SignalsBlocked() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kSignals) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalsBlocked() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalsBlocked(const SignalsBlocked&) = delete;
  SignalsBlocked& operator=(const SignalsBlocked&) = delete;

 private:
  sigset_t previous_;
};

void install_handlers() {
  for (size_t k = 0; k < sizeof kSignals / sizeof kSignals[0]; ++k) {
    if (g_installed[k]) continue;
    struct sigaction current;
    if (::sigaction(kSignals[k], nullptr, &current) != 0 || current.sa_handler != SIG_DFL)
      continue;  // Ignored or handled by the embedding program: leave it alone.
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = remove_temporary_and_reraise;
    sigemptyset(&action.sa_mask);
    if (::sigaction(kSignals[k], &action, &g_previous[k]) == 0) g_installed[k] = true;
  }
}

std::string errno_text(int e) { return std::strerror(e); }

// A std::streambuf over a file descriptor, with a 64 KiB buffer; remembers the first write error.
class FdBuf : public std::streambuf {
 public:
  explicit FdBuf(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= static_cast<std::streamsize>(buffer_.size())) {
      if (!drain() || !write_all(s, static_cast<size_t>(n))) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const size_t n = static_cast<size_t>(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return write_all(buffer_.data(), n);
  }
  bool write_all(const char* s, size_t n) {
    if (error_) return false;
    while (n > 0) {
      const ssize_t w = ::write(fd_, s, n);
      if (w < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      s += w;
      n -= static_cast<size_t>(w);
    }
    return true;
  }

  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

// Emits into an open descriptor; the error names `path`.
Result<bool> emit_to(int fd, const std::string& path,
                     const std::function<Result<bool>(std::ostream&)>& emit) {
  FdBuf buf(fd);
  std::ostream os(&buf);
  Result<bool> emitted = emit(os);
  os.flush();
  if (!emitted) return emitted;
  if (buf.error() || !os)
    return Error{ErrorCode::kIo, path,
                 "cannot write: " + errno_text(buf.error() ? buf.error() : EIO)};
  return true;
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Follows symlinks (up to 40, as the kernel does) to the name that is finally written; a link to
// a name that does not exist yet resolves to that name.
Result<std::string> resolve(const std::string& path) {
  std::string at = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (::lstat(at.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return at;
    std::vector<char> target(PATH_MAX + 1);
    const ssize_t n = ::readlink(at.c_str(), target.data(), target.size());
    if (n < 0) return Error{ErrorCode::kIo, path, "cannot read the link: " + errno_text(errno)};
    const std::string link(target.data(), static_cast<size_t>(n));
    at = !link.empty() && link[0] == '/' ? link : folder_of(at) + "/" + link;
  }
  return Error{ErrorCode::kIo, path, "cannot write: " + errno_text(ELOOP)};
}

// The temporary file beside the target: registered for the signal handler while it exists,
// removed by the destructor unless renamed into place.
class Temporary {
 public:
  Temporary() = default;
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  ~Temporary() { discard(); }

  Result<bool> create(const std::string& target, const std::string& shown) {
    const std::string folder = folder_of(target);
    const size_t slash = target.rfind('/');
    const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
    std::string name = folder + "/." + base + ".XXXXXX";
    if (name.size() > PATH_MAX) return Error{ErrorCode::kIo, shown, "the name is too long"};
    std::vector<char> buf(name.begin(), name.end());
    buf.push_back('\0');
    install_handlers();
    SignalsBlocked blocked;
    fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
    if (fd_ < 0)
      return Error{ErrorCode::kIo, shown,
                   "cannot create a temporary file in " + folder + ": " + errno_text(errno)};
    path_.assign(buf.data());
    std::memcpy(g_temporary, path_.c_str(), path_.size() + 1);
    g_pending = 1;
    return true;
  }
  int fd() const { return fd_; }

  // Closes, then renames over `target`.
  Result<bool> commit(const std::string& target, const std::string& shown) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) return Error{ErrorCode::kIo, shown, "cannot write: " + errno_text(errno)};
    SignalsBlocked blocked;
    if (::rename(path_.c_str(), target.c_str()) != 0)
      return Error{ErrorCode::kIo, shown, "cannot replace: " + errno_text(errno)};
    g_pending = 0;
    path_.clear();
    return true;
  }

  void discard() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (path_.empty()) return;
    SignalsBlocked blocked;
    ::unlink(path_.c_str());
    g_pending = 0;
    path_.clear();
  }

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace

Result<bool> write_file_atomically(const std::string& path,
                                   const std::function<Result<bool>(std::ostream&)>& emit) {
  Result<std::string> resolved = resolve(path);
  if (!resolved) return resolved.error();
  const std::string& target = resolved.value();
  struct stat st;
  const bool exists = ::stat(target.c_str(), &st) == 0;
  if (!exists && errno != ENOENT)
    return Error{ErrorCode::kIo, path, "cannot write: " + errno_text(errno)};
  if (exists && S_ISDIR(st.st_mode))
    return Error{ErrorCode::kIo, path, "cannot write: " + errno_text(EISDIR)};
  if (exists && !S_ISREG(st.st_mode)) {
    // A device or a FIFO: written in place (replacing /dev/null with a file would break it).
    const int fd = ::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) return Error{ErrorCode::kIo, path, "cannot open: " + errno_text(errno)};
    Result<bool> written = emit_to(fd, path, emit);
    if (::close(fd) != 0 && written)
      return Error{ErrorCode::kIo, path, "cannot write: " + errno_text(errno)};
    return written;
  }
  mode_t mode;
  if (exists) {
    // Root may rename over anything: the mode bits say whether the file is meant to be written.
    if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(target.c_str(), W_OK) != 0)
      return Error{ErrorCode::kIo, path, "cannot replace a read-only file"};
    mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  Temporary tmp;
  if (Result<bool> made = tmp.create(target, path); !made) return made;
  if (::fchmod(tmp.fd(), mode) != 0)
    return Error{ErrorCode::kIo, path, "cannot set the mode: " + errno_text(errno)};
  if (exists && (st.st_uid != ::geteuid() || st.st_gid != ::getegid()))
    (void)!::fchown(tmp.fd(), st.st_uid, st.st_gid);  // Best effort: only root may give away.
  if (Result<bool> written = emit_to(tmp.fd(), path, emit); !written) return written;
  return tmp.commit(target, path);
}

}  // namespace flightpath
