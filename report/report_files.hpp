// Writing the report's files into the folder it is built in (a fresh temporary folder the caller
// owns): each file whole, a failed write (disk full) an error, never a short file.
#pragma once

#include <filesystem>
#include <string_view>

namespace gyro::report {

// Throws std::runtime_error naming the file if it cannot be written completely.
void write_file(const std::filesystem::path& path, std::string_view text);

}  // namespace gyro::report
