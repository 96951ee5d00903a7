// Bounded reads of user-supplied files: open without blocking, refuse anything but a regular
// file, and never read more than the limit (plus one byte to notice a file that grew).
#include "strata/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace strata {
namespace {

std::string size_text(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string read_bounded_file(const std::filesystem::path& file, std::size_t limit_bytes,
                              const std::string& what) {
  const std::string where = file.string() + ": cannot read the " + what + ": ";
  if (file.empty())
    throw InputFileError("cannot read the " + what + ": empty path (expected a file name)");
  // O_NONBLOCK: opening a FIFO with no writer must not hang before fstat can refuse it.
  const FileDescriptor fd(::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  if (fd.get() < 0) {
    const int error = errno;
    if (error == ENOENT) throw InputFileError(where + "no such file");
    throw InputFileError(where + std::strerror(error));
  }
  struct stat status {};
  if (::fstat(fd.get(), &status) != 0) {
    throw InputFileError(where + "stat failed (" + std::strerror(errno) + ")");
  }
  if (!S_ISREG(status.st_mode)) {
    throw InputFileError(where + "it is " + kind_of(status.st_mode) + ", expected a regular file");
  }
  const auto too_large = [&](const std::string& size) {
    return InputFileError(where + "it is " + size + ", larger than the " + size_text(limit_bytes) +
                          " limit for a " + what);
  };
  if (static_cast<std::uintmax_t>(status.st_size) > limit_bytes) {
    throw too_large(size_text(static_cast<std::size_t>(status.st_size)));
  }
  std::string bytes(static_cast<std::size_t>(status.st_size), '\0');
  std::size_t filled = 0;
  char probe = 0;
  while (true) {
    // Read into the buffer while it has room, then one probe byte to detect growth.
    char* const target = filled < bytes.size() ? bytes.data() + filled : &probe;
    const std::size_t room = filled < bytes.size() ? bytes.size() - filled : 1;
    const ssize_t count = ::read(fd.get(), target, room);
    if (count < 0) {
      if (errno == EINTR) continue;
      throw InputFileError(where + "read failed (" + std::strerror(errno) + ")");
    }
    if (count == 0) break;
    if (target == &probe) {
      if (bytes.size() >= limit_bytes) throw too_large("more than " + size_text(limit_bytes));
      bytes.push_back(probe);
      bytes.resize(std::min(limit_bytes, bytes.size() * 2 + 4096));
      ++filled;
      continue;
    }
    filled += static_cast<std::size_t>(count);
  }
  bytes.resize(filled);
  return bytes;
}

InputFileError::~InputFileError() = default;

}  // namespace strata
