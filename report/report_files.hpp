// Writing the report's files into the folder it is built in (a fresh temporary folder the caller
// owns): each file whole, a failed write (disk full) an error, never a short file.
#pragma once

#include "gyrobench/results/records.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace gyro::report {

// Throws std::runtime_error naming the file if it cannot be written completely.
void write_file(const std::filesystem::path& path, std::string_view text);

// A stored figure the report can draw under `stem`: a file name, every series with as many x as
// y values.  Throws ReportInputError.
void check_figure(const Figure& f, const std::string& stem);

}  // namespace gyro::report
