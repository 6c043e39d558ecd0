#include "output.hpp"

#include "args.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

namespace gyro::cli {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int e) { return std::strerror(e); }

// ".<name><kind><pid>": the temporary names beside a target (appended piecewise: GCC 12's
// -Wrestrict misfires on a chain of string + in this spot).
std::string hidden_name(const fs::path& target, const char* kind) {
  std::string s = ".";
  s += target.filename().string();
  s += kind;
  s += std::to_string(getpid());
  return s;
}

// Writes all of `data` to `fd`; false (errno set) on a short or failed write.
bool write_all(int fd, std::string_view data) {
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

fs::path parent_of(const fs::path& p) {
  const fs::path parent = p.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

void check_length(const fs::path& p, std::string_view option) {
  if (p.string().size() >= PATH_MAX || p.filename().string().size() > NAME_MAX)
    throw UsageError(std::string(option) + ": the path is too long (" + std::to_string(p.string().size()) +
                     " characters; a name may have " + std::to_string(NAME_MAX) + ")");
}

// ---- interrupt cleanup -------------------------------------------------------------------
// INT, TERM and HUP are blocked in every thread and taken by one watcher thread (sigwait), so
// the cleanup runs in a normal thread, not a signal handler.  Under the mutex: the folder being
// built, if any.  The watcher renames it aside first (new files cannot then land in it), removes
// it and exits with 128 + the signal, as the shell reports a killed command.
std::mutex g_mutex;
fs::path g_building;  // empty: nothing to clean

const sigset_t& watched_signals() {
  static const sigset_t set = [] {
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    sigaddset(&s, SIGHUP);
    return s;
  }();
  return set;
}

void start_watcher() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Blocked before the watcher (and any worker thread) starts: every later thread inherits it.
    pthread_sigmask(SIG_BLOCK, &watched_signals(), nullptr);
    std::thread([] {
      int sig = 0;
      while (sigwait(&watched_signals(), &sig) != 0) {
      }
      std::lock_guard<std::mutex> lock(g_mutex);
      if (!g_building.empty()) {
        std::error_code ec;
        fs::path dying = g_building;
        dying += "-dying";
        fs::rename(g_building, dying, ec);
        if (ec) dying = g_building;
        for (int attempt = 0; attempt < 5 && fs::exists(dying, ec); ++attempt) fs::remove_all(dying, ec);
        const char msg[] = "gyrobench: interrupted; the unfinished report was removed, the previous one is intact\n";
        (void)!::write(2, msg, sizeof msg - 1);
      }
      std::_Exit(128 + sig);
    }).detach();
  });
}

// The marker is the folder's manifest: a first line saying what the folder is, then every file the
// report wrote, one relative path a line.  Regenerating replaces exactly those; anything else in
// the folder is the user's and stops the report.
constexpr const char* kMarkerHeader =
    "This folder was written by gyrobench; gyrobench may replace it. The files it wrote (anything else here "
    "stops gyrobench from replacing it):";

// The files a previous report's manifest lists, or nullopt when its marker is not a manifest (a
// report of an older gyrobench, which listed nothing).
std::optional<std::set<std::string>> manifest_of(const fs::path& dir) {
  std::ifstream in(dir / kReportMarker);
  std::string line;
  if (!std::getline(in, line) || line != kMarkerHeader) return std::nullopt;
  std::set<std::string> files;
  while (std::getline(in, line))
    if (!line.empty()) files.insert(line);
  return files;
}

// Every file under `dir`, as relative paths (folders are not listed; a link is a file).
std::vector<std::string> files_under(const fs::path& dir, std::error_code& ec) {
  std::vector<std::string> out;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e2;
    if (it->is_directory(e2) && !it->is_symlink(e2)) continue;
    out.push_back(it->path().lexically_relative(dir).generic_string());
  }
  std::sort(out.begin(), out.end());  // the manifest the same text for the same files
  return out;
}

// ".<name>.tmp-<pid>…" or ".<name>.old-<pid>…" → pid, else 0.
long temp_folder_pid(const std::string& entry, const std::string& name) {
  for (const char* kind : {".tmp-", ".old-"}) {
    const std::string prefix = "." + name + kind;
    if (entry.rfind(prefix, 0) != 0) continue;
    long pid = 0;
    std::size_t i = prefix.size();
    for (; i < entry.size() && entry[i] >= '0' && entry[i] <= '9' && pid < 100'000'000; ++i)
      pid = pid * 10 + (entry[i] - '0');
    return i > prefix.size() ? pid : 0;
  }
  return 0;
}

// Removes the temporary folders that gyrobench processes which no longer run left beside
// `target` (a report killed by KILL).  Only folders of that naming pattern that carry the marker.
void remove_stale_temporaries(const fs::path& target, const std::string& who) {
  std::error_code ec;
  const std::string name = target.filename().string();
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = temp_folder_pid(it->path().filename().string(), name);
    if (pid <= 0 || pid == static_cast<long>(getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to ask
    std::error_code e2;
    if (!it->is_directory(e2) || it->is_symlink(e2) || !fs::exists(it->path() / kReportMarker, e2)) continue;
    fs::remove_all(it->path(), e2);
    if (!e2)
      std::fprintf(stderr, "%s: removed %s, left by an interrupted run\n", who.c_str(), it->path().string().c_str());
  }
}

}  // namespace

void check_output_file(const std::string& path, std::string_view option) {
  if (path.empty()) throw UsageError(std::string(option) + " needs a file name");
  const fs::path p(path);
  check_length(p, option);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st)) throw UsageError(std::string(option) + ": '" + path + "' is a folder; give a file name");
  if (fs::exists(st) && !fs::is_regular_file(st) && !fs::is_character_file(st) && !fs::is_fifo(st))
    throw UsageError(std::string(option) + ": '" + path + "' is neither a file nor a device");
  if (!fs::exists(st) && !fs::is_directory(parent_of(p), ec))
    throw UsageError(std::string(option) + ": the folder of '" + path + "' does not exist");
}

namespace {

bool same_file(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

}  // namespace

void check_not_an_input(const std::string& path, std::string_view option, const std::vector<std::string>& inputs,
                        bool folder) {
  struct stat out {};
  if (path.empty() || ::stat(path.c_str(), &out) != 0) return;  // nothing there yet: it holds no input
  for (const auto& input : inputs) {
    struct stat in {};
    if (input.empty() || ::stat(input.c_str(), &in) != 0) continue;
    if (same_file(in, out))
      throw UsageError(std::string(option) + ": '" + printable(path) + "' is " + printable(input) +
                       ", which this command reads; give another name");
    if (!folder) continue;
    std::error_code ec;
    for (fs::path p = fs::weakly_canonical(input, ec); !ec && p.has_relative_path();) {
      p = p.parent_path();
      struct stat up {};
      if (::stat(p.c_str(), &up) == 0 && same_file(up, out))
        throw UsageError(std::string(option) + ": " + printable(path) + " holds " + printable(input) +
                         ", which this command reads; the folder would be replaced: give another");
    }
  }
}

void write_output_file(const std::string& path, std::string_view content) {
  fs::path p(path);
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(p, ec))) {
    const fs::path resolved = fs::weakly_canonical(p, ec);
    if (!ec) p = resolved;  // write the file the link names, keep the link
  }
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    // A device or pipe: no rename possible; write in place and report every error.
    const int fd = ::open(p.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw OutputError("cannot open " + path + ": " + errno_text(errno));
    const bool ok = write_all(fd, content);
    const int e = errno;
    if (::close(fd) != 0 || !ok) throw OutputError("cannot write " + path + ": " + errno_text(ok ? errno : e));
    return;
  }
  const fs::path tmp = parent_of(p) / hidden_name(p, ".tmp-");
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError("cannot create " + tmp.string() + ": " + errno_text(errno));
  bool ok = write_all(fd, content);
  int e = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    e = errno;
  }
  if (ok && std::rename(tmp.c_str(), p.c_str()) != 0) {
    ok = false;
    e = errno;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    throw OutputError("cannot write " + path + ": " + errno_text(e));
  }
}

void write_stdout(std::string_view content) {
  std::fflush(stdout);
  if (std::fwrite(content.data(), 1, content.size(), stdout) != content.size() || std::fflush(stdout) != 0)
    throw OutputError(std::string("cannot write to standard output: ") + errno_text(errno));
}

std::string report_target_refusal(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status ls = fs::symlink_status(dir, ec);
  if (!fs::exists(ls)) return {};
  if (fs::is_symlink(ls)) return "is a symbolic link; give the folder itself";
  if (!fs::is_directory(ls)) return "exists and is not a folder; it is not replaced";
  if (fs::is_empty(dir, ec)) return ec ? "cannot be read: " + ec.message() : std::string();
  if (!fs::exists(dir / kReportMarker, ec))
    return std::string("is not empty and is not a gyrobench report (it has no ") + kReportMarker +
           "); give a new or empty folder";
  const auto listed = manifest_of(dir);
  if (!listed)
    return std::string("was written by an older gyrobench, which did not list its files in ") + kReportMarker +
           "; remove it (after saving anything of yours in it) or give a new folder";
  for (const auto& f : files_under(dir, ec))
    if (f != kReportMarker && !listed->count(f))
      return "holds " + printable(f) + ", which the report there did not write; move it away first";
  if (ec) return "cannot be read: " + ec.message();
  return {};
}

ReportTarget::ReportTarget(const std::string& out_dir, std::string command) : command_(std::move(command)) {
  const std::string& who = command_;
  if (out_dir.empty()) throw UsageError(who + ": --out DIR is required");
  fs::path target = fs::absolute(fs::path(out_dir)).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  if (target.filename().empty() || target == target.root_path())
    throw UsageError(who + ": --out " + out_dir + " names no folder that a report can replace");
  check_length(target, who + ": --out");
  target_ = target;
  std::error_code ec;
  if (!fs::is_directory(target.parent_path(), ec))
    throw UsageError(who + ": the parent of --out, " + target.parent_path().string() + ", is not a folder");
  if (const std::string why = report_target_refusal(target); !why.empty())
    throw UsageError(who + ": --out " + out_dir + " " + why);
  remove_stale_temporaries(target, who);
  tmp_ = target.parent_path() / hidden_name(target, ".tmp-");
  check_length(tmp_, who + ": --out");
  start_watcher();
  std::lock_guard<std::mutex> lock(g_mutex);
  fs::remove_all(tmp_, ec);
  if (!fs::create_directories(tmp_ / "figures", ec) || ec)
    throw UsageError(who + ": cannot create " + tmp_.string() + ": " + ec.message());
  g_building = tmp_;
  write_output_file((tmp_ / kReportMarker).string(), std::string(kMarkerHeader) + "\n");
}

ReportTarget::~ReportTarget() {
  if (committed_) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  g_building.clear();
}

void ReportTarget::commit() {
  // The manifest: every file the report wrote.
  std::error_code lec;
  std::string manifest = std::string(kMarkerHeader) + "\n";
  for (const auto& f : files_under(tmp_, lec))
    if (f != kReportMarker) manifest += f + "\n";
  if (lec) throw OutputError(command_ + ": cannot list " + tmp_.string() + ": " + lec.message());
  write_output_file((tmp_ / kReportMarker).string(), manifest);
  // DIR may have changed since the start (the run takes minutes): ask again.
  if (const std::string why = report_target_refusal(target_); !why.empty())
    throw UsageError(command_ + ": " + target_.string() + " " + why + " (it changed during the run)");
  std::lock_guard<std::mutex> lock(g_mutex);
  const fs::path old = target_.parent_path() / hidden_name(target_, ".old-");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target_, ec))) {
    fs::rename(target_, old, ec);
    if (ec) throw OutputError(command_ + ": cannot move the previous report aside: " + ec.message());
  }
  fs::rename(tmp_, target_, ec);
  if (ec) {
    std::error_code e2;
    fs::rename(old, target_, e2);  // put the previous report back
    throw OutputError(command_ + ": cannot move the report into place: " + ec.message());
  }
  committed_ = true;
  g_building.clear();
  fs::remove_all(old, ec);
  if (ec || fs::exists(fs::symlink_status(old, ec)))
    throw OutputError(command_ + ": written to " + target_.string() + ", but the previous one, moved to " +
                      old.string() + ", could not be removed" + (ec ? ": " + ec.message() : std::string()) +
                      "; remove it by hand");
}

}  // namespace gyro::cli
