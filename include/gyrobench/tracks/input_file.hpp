// A user's file, read once: regular files only (a folder, a device such as /dev/zero, a FIFO,
// which would block, or a socket is refused when it is opened), up to a size cap (a file over
// it is refused before a byte is read, and one that grows past it while read), the bytes
// digested on the way (Fnv1a64Words, results/digest.hpp), so a sweep can name the version it read.
// Every refusal is a one-line TrackError naming the file; give an istream over it
// exceptions(badbit) to have it thrown through the stream as it is.
#pragma once

#include "gyrobench/results/digest.hpp"
#include "gyrobench/tracks/track.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <streambuf>
#include <string>

namespace gyro::tracks {

class InputFile : public std::streambuf {
 public:
  // `what` names the file's role in messages ("track", "case file"); `cap_hint` how to raise the cap.
  InputFile(const std::filesystem::path& file, const char* what, std::uintmax_t max_bytes, std::string cap_hint = {});
  ~InputFile() override;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  std::string digest() const { return hash_.text(); }
  // Up to `n` bytes into `out` (0 at the end), digested: the readers' fast path, no stream.
  std::size_t read_some(char* out, std::size_t n);

 protected:
  int_type underflow() override;

 private:
  TrackError too_large() const;
  int fd_ = -1;
  std::string name_, what_;
  std::uintmax_t cap_ = 0, read_ = 0;
  std::string cap_hint_;
  Fnv1a64Words hash_;
  char buf_[1 << 16];
};

}  // namespace gyro::tracks
