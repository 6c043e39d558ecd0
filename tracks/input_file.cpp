// Reading a user's file (input_file.hpp).
#include "gyrobench/tracks/input_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gyro::tracks {

InputFile::InputFile(const std::filesystem::path& file, const char* what, std::uintmax_t max_bytes,
                     std::string cap_hint)
    : name_(file.string()), what_(what), cap_(max_bytes), cap_hint_(std::move(cap_hint)) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below like a device.
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd_ < 0) throw TrackError(fmt::format("{}: cannot be read ({}): {}", name_, what_, std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    const bool folder = S_ISDIR(st.st_mode);
    ::close(fd_);
    fd_ = -1;
    throw TrackError(folder ? fmt::format("{}: is a folder, not a {}", name_, what_)
                            : fmt::format("{}: is not a regular file (a device, a pipe or a socket); a {} "
                                          "is read from a file",
                                          name_, what_));
  }
  if (static_cast<std::uintmax_t>(st.st_size) > cap_) {
    ::close(fd_);
    fd_ = -1;
    throw too_large();
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

TrackError InputFile::too_large() const {
  return TrackError(fmt::format("{}: larger than {} MiB, the limit for a {}{}", name_, cap_ >> 20, what_,
                                cap_hint_.empty() ? "" : " (" + cap_hint_ + ")"));
}

std::size_t InputFile::read_some(char* out, std::size_t n) {
  ssize_t got = 0;
  do got = ::read(fd_, out, n);
  while (got < 0 && errno == EINTR);
  if (got < 0) throw TrackError(fmt::format("{}: read error: {}", name_, std::strerror(errno)));
  read_ += static_cast<std::uintmax_t>(got);
  if (read_ > cap_) throw too_large();  // the file grew while it was read
  hash_.add(std::string_view(out, static_cast<std::size_t>(got)));
  return static_cast<std::size_t>(got);
}

InputFile::int_type InputFile::underflow() {
  if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
  const std::size_t n = read_some(buf_, sizeof buf_);
  if (n == 0) return traits_type::eof();
  setg(buf_, buf_, buf_ + n);
  return traits_type::to_int_type(*gptr());
}

}  // namespace gyro::tracks
