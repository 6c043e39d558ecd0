// The case-file readers' input (case_file_reader.hpp): regular files only, read once through a
// buffer that digests the bytes and stops at a size cap.
#include "case_file_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gyro::case_file_detail {

InputFile::InputFile(const fs::path& file, const char* what, std::uintmax_t max_bytes, std::string cap_hint)
    : name_(file.string()), what_(what), cap_(max_bytes), cap_hint_(std::move(cap_hint)) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below like a device.
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd_ < 0) throw CaseFileError(fmt::format("{}: cannot be read ({}): {}", name_, what_, std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    const bool folder = S_ISDIR(st.st_mode);
    ::close(fd_);
    fd_ = -1;
    throw CaseFileError(folder ? fmt::format("{}: is a folder, not a {}", name_, what_)
                               : fmt::format("{}: is not a regular file (a device, a pipe or a socket); a {} "
                                             "is read from a file",
                                             name_, what_));
  }
  if (static_cast<std::uintmax_t>(st.st_size) > cap_) throw too_large();
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

CaseFileError InputFile::too_large() const {
  return CaseFileError(fmt::format("{}: larger than {} MiB, the limit for a {}{}", name_, cap_ >> 20, what_,
                                   cap_hint_.empty() ? "" : " (" + cap_hint_ + ")"));
}

InputFile::int_type InputFile::underflow() {
  if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
  ssize_t n = 0;
  do n = ::read(fd_, buf_, sizeof buf_);
  while (n < 0 && errno == EINTR);
  if (n < 0) throw CaseFileError(fmt::format("{}: read error: {}", name_, std::strerror(errno)));
  if (n == 0) return traits_type::eof();
  read_ += static_cast<std::uintmax_t>(n);
  if (read_ > cap_) throw too_large();  // the file grew while it was read
  hash_.add(std::string_view(buf_, static_cast<std::size_t>(n)));
  setg(buf_, buf_, buf_ + n);
  return traits_type::to_int_type(*gptr());
}

std::string read_file(const fs::path& file, const char* what, std::string* digest) {
  InputFile buf(file, what, kCaseFileMaxBytes);
  std::istream in(&buf);
  in.exceptions(std::ios::badbit);  // the buffer's CaseFileError reaches the caller as it is
  std::ostringstream ss;
  ss << in.rdbuf();
  if (digest) *digest = buf.digest();
  return ss.str();
}

}  // namespace gyro::case_file_detail
