// Reading a stored results file whole (the schema's documents, Google Benchmark's JSON): a
// folder, an unreadable file or a read error is a ResultsError naming the file.  Private to
// the results layer.
#pragma once

#include <string>

namespace gyro {

std::string read_results_file(const std::string& path);

}  // namespace gyro
