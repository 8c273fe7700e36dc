#include "output.hpp"

#include <cerrno>
#include <climits>
#include <cstring>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "traj/io/error.hpp"

namespace traj::cli {

namespace {

constexpr std::size_t kChunk = 1 << 16;  // bytes per write (at least; in place: up to the next newline)
constexpr int kMaxLinks = 40;            // as the kernel's MAXSYMLINKS

bool same_file(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

// Our stdout or stderr, when `st` is the file one of them is open on; -1 otherwise.
int inherited_stream(const struct stat& st) {
  for (int fd : {1, 2}) {
    struct stat s {};
    if (::fstat(fd, &s) == 0 && same_file(s, st)) return fd;
  }
  return -1;
}

// `path` with every symlink of its last component followed ("out.csv" ->
// "data/out.csv" -> ...), so the temporary goes beside the file the rename
// replaces. A missing last target is returned as is (a new file).
std::string follow_links(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < kMaxLinks; ++hops) {
    struct stat ls {};
    if (::lstat(p.c_str(), &ls) != 0 || !S_ISLNK(ls.st_mode)) return p;
    char buf[PATH_MAX];
    const ssize_t n = ::readlink(p.c_str(), buf, sizeof buf);
    if (n <= 0 || static_cast<std::size_t>(n) == sizeof buf) return p;  // unreadable: the open will say why
    std::string target(buf, static_cast<std::size_t>(n));
    if (target.front() != '/') {
      const std::size_t slash = p.rfind('/');
      if (slash != std::string::npos) target.insert(0, p, 0, slash + 1);
    }
    p = std::move(target);
  }
  throw io::IoError(fmt::format("{}: cannot write: {}", path, std::strerror(ELOOP)));
}

// Writes all of `data` to `fd`; 0, or the errno of the failed write.
int write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

Output::Output(const std::string& path) : path_(path) {
  if (path.empty() || path == "-") {
    path_ = "stdout";
    fd_ = 1;
    return;
  }
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;  // follows symlinks: the type of the final target
  if (!exists && errno != ENOENT) fail("cannot write", errno);
  if (exists) {
    if (const int fd = inherited_stream(st); fd >= 0) {  // -o /dev/stdout: our own stdout, wherever it goes
      fd_ = fd;
      return;
    }
    if (S_ISDIR(st.st_mode)) fail("cannot write", EISDIR);
  }
  if (exists && !S_ISREG(st.st_mode)) {
    // A FIFO or device: a rename would replace the node with a regular file.
    fd_ = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) fail("cannot write", errno);
    own_fd_ = true;
    return;
  }
  final_ = follow_links(path);
  struct stat fst {};
  if (exists && (::stat(final_.c_str(), &fst) != 0 || !same_file(st, fst))) {
    // The link resolves to a file readlink cannot name (a deleted file behind
    // /proc/PID/fd/N): write in place rather than guess.
    fd_ = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) fail("cannot write", errno);
    own_fd_ = true;
    return;
  }
  // The temporary is created and registered for removal with signals held,
  // so no signal can come between the two.
  const BlockSignals block;
  for (int attempt = 0; fd_ < 0; ++attempt) {
    tmp_ = attempt == 0 ? fmt::format("{}.tmp{}", final_, ::getpid())
                        : fmt::format("{}.tmp{}-{}", final_, ::getpid(), attempt);
    guard_.emplace(tmp_);
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      const int err = errno;
      guard_.reset();  // the name is not ours: a signal must not remove it
      if (err != EEXIST || attempt >= 100) {
        tmp_.clear();
        fail("cannot write", err);
      }
    }
  }
  own_fd_ = true;
  if (exists) ::fchmod(fd_, st.st_mode & 07777);  // the replacement keeps the file's permissions
}

Output::~Output() {
  if (done_) return;
  if (own_fd_ && fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void Output::fail(const char* what, int err) {
  if (!tmp_.empty()) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    ::unlink(tmp_.c_str());
    tmp_.clear();
    guard_.reset();
    done_ = true;
  }
  throw io::IoError(fmt::format("{}: {}: {}", path_, what, std::strerror(err)));
}

void Output::write_raw(std::string_view data) {
  if (const int err = write_all(fd_, data)) fail("write error", err);
}

void Output::write_lines(std::string_view data) {
  // Chunks of kChunk bytes extended to the next newline; a signal waits for the end of each.
  while (!data.empty()) {
    std::size_t end = data.find('\n', std::min(data.size(), kChunk) - 1);
    end = end == std::string_view::npos ? data.size() : end + 1;
    const DeferSignals defer;
    write_raw(data.substr(0, end));
    data.remove_prefix(end);
    defer.check();
  }
}

void Output::write(std::string_view data) {
  if (buf_.size() + data.size() < kChunk) {
    buf_.append(data);
    return;
  }
  if (!tmp_.empty()) {  // a temporary: no lines to keep whole
    write_raw(buf_);
    buf_.clear();
    write_raw(data);
    return;
  }
  // In place: the complete lines now, the unfinished last one stays buffered.
  if (data.find('\n') == std::string_view::npos) {
    buf_.append(data);
    return;
  }
  if (!buf_.empty()) {  // the buffer and the rest of its line as one chunk
    const std::size_t first = data.find('\n');
    buf_.append(data.substr(0, first + 1));
    data.remove_prefix(first + 1);
    write_lines(buf_);
    buf_.clear();
  }
  const std::size_t end = data.rfind('\n') + 1;  // 0 when the buffer took the only newline
  write_lines(data.substr(0, end));
  buf_.assign(data.substr(end));
}

void Output::commit() {
  if (done_) return;
  if (tmp_.empty()) {
    write_lines(buf_);
  } else {
    write_raw(buf_);
  }
  buf_.clear();
  if (own_fd_) {
    const int rc = ::close(fd_);
    const int err = errno;
    fd_ = -1;
    if (rc != 0) fail("write error", err);
  }
  if (!tmp_.empty() && ::rename(tmp_.c_str(), final_.c_str()) != 0) fail("cannot write", errno);
  guard_.reset();
  done_ = true;
}

void refuse_overwriting_inputs(const std::string& path, const std::vector<std::string>& inputs,
                               std::string_view option) {
  if (path.empty() || path == "-") return;
  struct stat out {};
  if (::stat(path.c_str(), &out) != 0 || !S_ISREG(out.st_mode)) return;  // no file yet, or written in place
  for (const std::string& in : inputs) {
    struct stat st {};
    if (in.empty() || in == "-" || ::stat(in.c_str(), &st) != 0) continue;
    if (st.st_dev == out.st_dev && st.st_ino == out.st_ino) {
      throw io::InputError(fmt::format("{} {}: is the input {}; writing it would replace it (choose another file)",
                                       option, io::clip(path), io::clip(in)));
    }
  }
}

void write_output(const std::string& path, std::string_view data) {
  Output out(path);
  out.write(data);
  out.commit();
}

Option* add_output_option(Command& app, std::string& path, const std::string& what, const std::string& name) {
  return app
      .add_option(name, path,
                  what + " to FILE ('-': stdout). A regular file is replaced atomically (a temporary beside it, "
                         "renamed when complete); a FIFO or device, or a symlink to one, is written in place")
      ->type_name("FILE");
}

}  // namespace traj::cli
