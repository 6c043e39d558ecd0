// The committed report is the output of the README's main command on the committed code:
// every file index.md and index.html reference exists, and every case gyrobench knows appears.
// (A case added without regenerating reports/ fails here.)
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/sweeps/work_precision.hpp"
#include "gyrobench/verify/case.hpp"

#include "gyrobench/report/document.hpp"
#include "gyrobench/results/json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kReports = fs::path(GYRO_SOURCE_DIR) / "reports";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void expect_references_exist(const fs::path& doc, const std::regex& re) {
  const std::string text = slurp(doc);
  int n = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) {
    const std::string ref = (*it)[1];
    if (ref.find("://") != std::string::npos) continue;
    if (ref.front() == '#') {  // a link within the page: a heading must carry that anchor
      const std::string id = ref.substr(1);
      bool found = text.find("id=\"" + id + "\"") != std::string::npos;  // HTML
      std::istringstream lines(text);
      for (std::string line; !found && std::getline(lines, line);) {  // Markdown, GitHub's anchors
        const auto hashes = line.find_first_not_of('#');
        if (hashes > 0 && hashes != std::string::npos && line[hashes] == ' ')
          found = gyro::report::anchor_of(line.substr(hashes + 1)) == id;
      }
      EXPECT_TRUE(found) << doc.filename() << " links to a missing anchor " << ref;
      continue;
    }
    EXPECT_TRUE(fs::exists(kReports / ref)) << doc.filename() << " references missing " << ref;
    ++n;
  }
  EXPECT_GT(n, 10) << doc << " has suspiciously few figure references";
}

}  // namespace

TEST(Report, FilesExist) {
  for (const char* f : {"index.md", "index.html", "results.json", "benchmarks.json", "accuracy.csv", "claims.csv",
                        "ladders.csv", "paper_audit.csv", "work_time.csv", "time_to_accuracy.csv"})
    EXPECT_TRUE(fs::exists(kReports / f)) << f;
}

// The committed results are in the schema: the verify document (every case, the environment it
// was made in) and the benchmark rows read back by the schema's own readers.
TEST(Report, StoredResultsAreTheSchema) {
  const gyro::VerifyDocument d = gyro::read_verify_document((kReports / "results.json").string());
  EXPECT_EQ(d.cases.size(), gyro::case_list().size());
  EXPECT_FALSE(d.checks.empty());
  EXPECT_FALSE(d.claims.empty());
  bool commit = false;
  for (const auto& [k, v] : d.environment) commit = commit || (k == "code commit" && !v.empty());
  EXPECT_TRUE(commit) << "results.json records no code commit";
  const gyro::BenchDocument b =
      gyro::parse_bench_document(slurp(kReports / "benchmarks.json"), (kReports / "benchmarks.json").string());
  EXPECT_FALSE(b.rows.empty());
  for (const auto& r : b.rows) EXPECT_GT(r.cpu_time_us, 0) << r.case_id << " " << r.solver << " " << r.rung;
}

// The main command feeds the benchmarks' work–precision data into the report: the section and
// one error-against-time figure per case of the study must be there.
TEST(Report, WorkAgainstTimeFromTheBenchmarks) {
  const std::string md = slurp(kReports / "index.md");
  EXPECT_NE(md.find("## Work against time (benchmarks)"), std::string::npos)
      << "regenerate reports/ with the main command";
  EXPECT_NE(md.find("### Time to accuracy"), std::string::npos);
  for (const auto& wc : gyro::work_cases())
    EXPECT_TRUE(fs::exists(kReports / "figures" / (wc.id + "-work-time.png"))) << wc.id;
}

TEST(Report, MarkdownReferencesExist) {
  expect_references_exist(kReports / "index.md", std::regex(R"(\]\(([^)]+)\))"));
}

TEST(Report, HtmlReferencesExist) {
  expect_references_exist(kReports / "index.html", std::regex(R"((?:src|href)="([^"]+)\")"));
}

TEST(Report, EveryCaseAppears) {
  const std::string md = slurp(kReports / "index.md"), html = slurp(kReports / "index.html");
  for (const auto& c : gyro::case_list()) {
    const std::string heading = "### " + c->info().id + " — ";
    EXPECT_NE(md.find(heading), std::string::npos) << c->info().id << " missing from index.md: regenerate reports/";
    EXPECT_NE(html.find("<h3 id=\"" + c->info().id + "--"), std::string::npos)
        << c->info().id << " missing from index.html";
    EXPECT_NE(html.find("<a href=\"#" + c->info().id + "--"), std::string::npos)
        << c->info().id << " not in the contents";
  }
}

TEST(Report, HtmlIsSelfContained) {
  const std::string html = slurp(kReports / "index.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}
