#include "gyrobench/results/owned_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace gyro {

namespace fs = std::filesystem;

namespace {

std::string what_it_is(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISFIFO(st.st_mode)) return "a pipe";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void refuse(const fs::path& p, const std::string& what) {
  throw OwnedFileError(one_line(p.string()) + " is " + what +
                       ": gyrobench makes this file itself and opens it only as a regular file, never through a "
                       "link; remove it");
}

}  // namespace

bool check_owned_file(const fs::path& path) {
  struct stat ls {};
  if (::lstat(path.c_str(), &ls) != 0) return false;
  if (S_ISLNK(ls.st_mode)) refuse(path, "a symbolic link");
  if (!S_ISREG(ls.st_mode)) refuse(path, what_it_is(ls));
  return true;
}

int open_owned_file(const fs::path& path, OwnedOpen how) {
  if (check_owned_file(path)) {
    if (how == OwnedOpen::create && ::unlink(path.c_str()) != 0)
      throw FailureError("cannot remove " + one_line(path.string()) + ": " + std::strerror(errno));
  }
  // O_NONBLOCK: a pipe put in place after the check must not hang the open; O_NOFOLLOW: nor may
  // a link put there make it open another file.
  int flags = O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK;
  switch (how) {
    case OwnedOpen::lock:
      flags |= O_RDWR | O_CREAT;
      break;
    case OwnedOpen::append:
      flags |= O_WRONLY | O_APPEND | O_CREAT;
      break;
    case OwnedOpen::create:
      flags |= O_WRONLY | O_CREAT | O_EXCL;
      break;
  }
  const int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) {
    if (errno == ELOOP) refuse(path, "a symbolic link");
    throw FailureError("cannot open " + one_line(path.string()) + ": " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    refuse(path, what_it_is(st));
  }
  const int fl = ::fcntl(fd, F_GETFL);
  if (fl >= 0) (void)::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
  return fd;
}

void write_owned_file(const fs::path& path, std::string_view text) {
  check_owned_file(path);
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  const int fd = open_owned_file(tmp, OwnedOpen::create);
  std::size_t done = 0;
  int err = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw FailureError("cannot write " + one_line(path.string()) + ": " + std::strerror(err));
  }
}

}  // namespace gyro
