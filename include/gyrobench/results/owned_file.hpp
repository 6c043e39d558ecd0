// Files gyrobench makes inside a folder of its own (a sweep folder's locks, shards, settings and
// summary): never opened through a symbolic link, and only if they are regular files, so that a
// link planted in the folder cannot make a command truncate, append to or create a file elsewhere.
// A file the user names (--json FILE) is not one of these: it may be a link (cli/output.hpp).
#pragma once

#include "gyrobench/ode/error.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace gyro {

// A file of gyrobench's folder that is a link, a folder, a device or a pipe: bad input (exit 2),
// naming the file and what it is.
class OwnedFileError : public InputError {
 public:
  using InputError::InputError;
};

enum class OwnedOpen {
  lock,    // read and write, created if absent, kept as it is (its holder's name is rewritten)
  append,  // write at the end, created if absent
  create   // a new file: one left from an earlier run is removed (the name, never a link's target)
};

// Whether `path` exists, as a regular file; OwnedFileError if it is a symbolic link (even a
// dangling one) or anything else that is not a regular file.
bool check_owned_file(const std::filesystem::path& path);

// The open file descriptor of `path` (close it with ::close), opened with O_NOFOLLOW and
// O_CLOEXEC and checked to be a regular file; OwnedFileError if `path` is a symbolic link (even
// a dangling one) or not a regular file, FailureError if it cannot be opened for another reason.
int open_owned_file(const std::filesystem::path& path, OwnedOpen how);

// `text` as the whole of `path`, written to ".NAME.tmp" beside it (created as OwnedOpen::create)
// and renamed over it: a reader sees the old or the new file, and a link at `path` is refused
// (OwnedFileError), not replaced.  FailureError if the write fails.
void write_owned_file(const std::filesystem::path& path, std::string_view text);

}  // namespace gyro
