// The case-file readers' input (reader.hpp): regular files only, read once through a
// buffer that digests the bytes and stops at a size cap.
#include "reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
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

namespace {

// The literal at a node's place: from its column to the next character that ends a TOML value.
// `lines` holds where each line of `text` starts (found once, not per literal).
std::string_view literal_at(std::string_view text, const std::vector<std::size_t>& lines,
                            const toml::source_position& at) {
  if (at.line == 0 || at.line > lines.size()) return {};
  const std::size_t i = lines[at.line - 1] + (at.column > 0 ? at.column - 1 : 0);  // columns: ASCII here
  if (i >= text.size()) return {};
  std::size_t j = i;
  while (j < text.size() && std::string_view(" \t\r\n,]}#").find(text[j]) == std::string_view::npos) ++j;
  return text.substr(i, j - i);
}

void check_floats(const toml::node& n, std::string_view text, const std::vector<std::size_t>& lines,
                  const std::string& name) {
  if (const toml::table* t = n.as_table()) {
    for (auto&& [k, v] : *t) check_floats(v, text, lines, name);
  } else if (const toml::array* a = n.as_array()) {
    for (const toml::node& v : *a) check_floats(v, text, lines, name);
  } else if (const auto* f = n.as_floating_point()) {
    const double x = f->get();
    if (x != 0 && std::isnormal(x)) return;
    std::string lit(literal_at(text, lines, n.source().begin));
    lit.erase(std::remove(lit.begin(), lit.end(), '_'), lit.end());  // TOML's digit separators
    double y = 0;
    const char* b = lit.data() + (!lit.empty() && lit[0] == '+' ? 1 : 0);
    if (std::from_chars(b, lit.data() + lit.size(), y).ec == std::errc::result_out_of_range)
      throw CaseFileError(fmt::format("{}:{}:{}: {} is outside double's range (it would be taken as {})", name,
                                      n.source().begin.line, n.source().begin.column, one_line(lit), x));
  }
}

}  // namespace

void check_float_range(const toml::node& root, std::string_view text, const std::string& name) {
  std::vector<std::size_t> lines = {0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') lines.push_back(i + 1);
  check_floats(root, text, lines, name);
}

}  // namespace gyro::case_file_detail
