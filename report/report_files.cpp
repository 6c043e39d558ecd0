#include "report_files.hpp"
#include "gyrobench/ode/error.hpp"

#include "gyrobench/report/report.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gyro::report {

void write_file(const std::filesystem::path& path, std::string_view text) {
  // stdio rather than a stream: fclose reports the error of the last buffered write (ENOSPC).
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw FailureError("cannot create " + path.string() + ": " + std::strerror(errno));
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !closed)
    throw FailureError("cannot write " + path.string() + ": " + std::strerror(wrote ? errno : write_errno));
}

void check_figure(const Figure& f, const std::string& stem) {
  if (!is_file_name_part(stem))
    throw ReportInputError("figure '" + stem + "': its case id or name cannot be a file name");
  for (const auto& s : f.series)
    if (s.x.size() != s.y.size())
      throw ReportInputError("figure '" + stem + "': series '" + s.label + "' has " + std::to_string(s.x.size()) +
                             " x values and " + std::to_string(s.y.size()) + " y values");
}

}  // namespace gyro::report
