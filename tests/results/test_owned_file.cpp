// Files of gyrobench's own folders are never opened through a link (results/owned_file.hpp):
// each way of opening one, against each kind of thing that can sit at its name.
#include "gyrobench/results/owned_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using gyro::OwnedFileError;
using gyro::OwnedOpen;

namespace {

struct Folder {
  fs::path dir;
  Folder() {
    char tmpl[] = "/tmp/gyro-owned-XXXXXX";
    dir = ::mkdtemp(tmpl);
  }
  ~Folder() { fs::remove_all(dir); }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

// A link to a file of the user's, and a dangling one (whose target an O_CREAT would make): every
// way of opening is refused, the target unchanged or still absent.
TEST(OwnedFile, LinksAreRefusedForEveryWayOfOpening) {
  Folder f;
  write(f.dir / "victim", "mine");
  fs::create_symlink(f.dir / "victim", f.dir / "link");
  fs::create_symlink(f.dir / "nowhere", f.dir / "dangling");
  for (const OwnedOpen how : {OwnedOpen::lock, OwnedOpen::append, OwnedOpen::create}) {
    EXPECT_THROW(gyro::open_owned_file(f.dir / "link", how), OwnedFileError);
    EXPECT_THROW(gyro::open_owned_file(f.dir / "dangling", how), OwnedFileError);
  }
  EXPECT_THROW(gyro::write_owned_file(f.dir / "link", "theirs"), OwnedFileError);
  EXPECT_THROW(gyro::write_owned_file(f.dir / "dangling", "theirs"), OwnedFileError);
  EXPECT_EQ(read(f.dir / "victim"), "mine");
  EXPECT_FALSE(fs::exists(f.dir / "nowhere"));
  EXPECT_TRUE(fs::is_symlink(f.dir / "link"));  // refused, not replaced
}

// A pipe (whose open for writing would block without a reader) and a folder: refused by name.
TEST(OwnedFile, WhatIsNotARegularFileIsRefused) {
  Folder f;
  ASSERT_EQ(::mkfifo((f.dir / "pipe").c_str(), 0644), 0);
  fs::create_directory(f.dir / "sub");
  for (const OwnedOpen how : {OwnedOpen::lock, OwnedOpen::append}) {
    try {
      gyro::open_owned_file(f.dir / "pipe", how);
      ADD_FAILURE() << "a pipe was opened";
    } catch (const OwnedFileError& e) {
      EXPECT_NE(std::string(e.what()).find("pipe is a pipe"), std::string::npos) << e.what();
    }
    EXPECT_THROW(gyro::open_owned_file(f.dir / "sub", how), OwnedFileError);
  }
}

// The regular cases: a lock kept, an append at the end, a create that replaces a file left by an
// earlier run, a whole write with no temporary left behind.
TEST(OwnedFile, RegularFilesOpenAsAsked) {
  Folder f;
  write(f.dir / "a", "one\n");
  int fd = gyro::open_owned_file(f.dir / "a", OwnedOpen::append);
  ASSERT_EQ(::write(fd, "two\n", 4), 4);
  ::close(fd);
  EXPECT_EQ(read(f.dir / "a"), "one\ntwo\n");
  fd = gyro::open_owned_file(f.dir / "a", OwnedOpen::lock);
  ::close(fd);
  EXPECT_EQ(read(f.dir / "a"), "one\ntwo\n");
  fd = gyro::open_owned_file(f.dir / "a", OwnedOpen::create);
  ::close(fd);
  EXPECT_EQ(read(f.dir / "a"), "");
  gyro::write_owned_file(f.dir / "b", "whole");
  EXPECT_EQ(read(f.dir / "b"), "whole");
  EXPECT_FALSE(fs::exists(f.dir / ".b.tmp"));
}
