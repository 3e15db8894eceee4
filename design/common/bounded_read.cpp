#include "design/common/bounded_read.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "design/common/errors.hpp"

namespace rotorforge {

namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string mib(std::size_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

std::string read_bounded(const std::string& path, std::size_t limit, const std::string& field,
                         const std::string& limit_name) {
  // O_NONBLOCK: opening a FIFO without a writer returns at once (then reads see its end).
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw InputError(path, 0, field, "cannot open the file for reading");
  struct stat st {};
  if (::fstat(f.fd, &st) == 0 && S_ISDIR(st.st_mode)) throw InputError(path, 0, field, "is a folder, not a file");
  if (::fstat(f.fd, &st) == 0 && S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > limit)
    throw InputError(path, 0, field, "the file has " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                                         mib(limit) + " (" + limit_name + ")");
  // Reads block again (a FIFO with a writer delivers what it writes).
  const int flags = ::fcntl(f.fd, F_GETFL);
  if (flags >= 0) ::fcntl(f.fd, F_SETFL, flags & ~O_NONBLOCK);
  std::string out;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) break;  // a FIFO whose writer is not there
      throw InputError(path, 0, field, std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > limit)
      throw InputError(path, 0, field, "the input is longer than the limit of " + mib(limit) + " (" + limit_name + ")");
  }
  return out;
}

}  // namespace rotorforge
