// Sweep folders after a run: each way a folder is damaged between a run and its resume runs the
// damaged blocks again, to the uninterrupted run's summary and samples; one run writes a folder
// at a time.  The ranks are in-process, as in test_sweep.cpp.
#include "sweep_test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using namespace gyro;
using namespace gyro::test;

namespace {

// Every line of every shard of one kind, in file order, with the file's name.
std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

void write_lines(const fs::path& p, const std::vector<std::string>& v) {
  std::ofstream out(p, std::ios::trunc);
  for (const auto& l : v) out << l << '\n';
}

const std::string kSettings = "{\"test\": \"corruption\"}\n";

// A whole sweep of `j` in a new folder on 2 ranks: the folder, its summary and its sample set.
struct Finished {
  fs::path dir;
  std::string summary;
  std::multiset<std::string> samples;
};

Finished finished(const SweepJob& j, const std::string& name, const std::string& settings = kSettings) {
  Finished f{fresh_dir(name), {}, {}};
  const SweepOutput o{f.dir, settings, false};
  const auto lock = prepare_sweep_folder(o);
  f.summary = summary(j, 2, 2, o);
  f.samples = sample_lines(f.dir);
  return f;
}

// The folder resumed on 3 ranks: rank 0's result; the summary and sample set are checked
// against the uninterrupted run's.
SweepResult resume_and_compare(const SweepJob& j, const Finished& ref, const fs::path& dir, const std::string& what) {
  const SweepOutput o{dir, kSettings, true};
  const auto lock = prepare_sweep_folder(o);
  const SweepResult r = run_ranks(j, 3, 1, o);
  SweepDocument d;
  d.sweep = "test";
  d.samples = j.samples;
  d.groups = r.groups;
  EXPECT_EQ(sweep_document_json(d), ref.summary) << what;
  EXPECT_EQ(sample_lines(dir), ref.samples) << what;  // complete, each sample once
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << what << ": left " << e.path();
  return r;
}

fs::path copy_of(const Finished& f, const std::string& name) {
  const fs::path d = fresh_dir(name);
  fs::copy(f.dir, d, fs::copy_options::recursive);
  return d;
}

}  // namespace

// Each way a folder is damaged between a run and its resume: the damaged blocks run again, and
// the summary and the sample set are those of the uninterrupted run.  Before the records carried
// byte ranges and digests, a cut shard was padded with NUL bytes and its samples never re-ran, a
// deleted one counted as done, and an edited record or another sweep's shards gave a wrong
// summary with exit 0.
TEST(Sweep, ResumeChecksEveryRecordAgainstItsShard) {
  const SweepJob j = job(500, 9);  // 56 blocks
  const Finished ref = finished(j, "ref");
  const Finished other = finished(j, "other", "{\"test\": \"another sweep of the same shape\"}\n");
  ASSERT_EQ(ref.samples.size(), 500u);
  const fs::path s0 = "samples-00000.jsonl", b0 = "blocks-00000.jsonl";
  struct Damage {
    const char* what;
    std::function<void(const fs::path&)> apply;
    bool rejects;  // some record no longer checks
    bool reruns;   // some block is no longer done
  };
  const std::vector<Damage> damages = {
      {"a sample shard cut in the middle of a block",
       [&](const fs::path& d) { fs::resize_file(d / s0, fs::file_size(d / s0) / 2 + 17); }, true, true},
      {"a sample shard deleted", [&](const fs::path& d) { fs::remove(d / s0); }, true, true},
      {"one byte of a sample shard flipped",
       [&](const fs::path& d) {
         std::fstream f(d / s0, std::ios::in | std::ios::out | std::ios::binary);
         f.seekp(static_cast<std::streamoff>(fs::file_size(d / s0) / 3));
         const char c = static_cast<char>(f.peek());
         f.put(static_cast<char>(c ^ 0x04));
       },
       true, true},
      {"a block record's count edited",
       [&](const fs::path& d) {
         auto v = lines_of(d / b0);
         const auto at = v[0].find("\"samples\":");
         ASSERT_NE(at, std::string::npos);
         v[0].insert(at + 10, "1");
         write_lines(d / b0, v);
       },
       true, true},
      {"another sweep's shards copied in",
       [&](const fs::path& d) {
         fs::copy_file(other.dir / s0, d / s0, fs::copy_options::overwrite_existing);
         fs::copy_file(other.dir / b0, d / b0, fs::copy_options::overwrite_existing);
       },
       true, true},
      {"a block shard deleted (its samples unrecorded)", [&](const fs::path& d) { fs::remove(d / b0); }, false, true},
      {"a rank's shards copied under another rank's name (every block recorded twice)",
       [&](const fs::path& d) {
         fs::copy_file(d / s0, d / "samples-00007.jsonl");
         fs::copy_file(d / b0, d / "blocks-00007.jsonl");
       },
       true, false},
      {"a sample shard grown by garbage past its last block",
       [&](const fs::path& d) { std::ofstream(d / s0, std::ios::app) << std::string(100, '\0'); }, false, false},
  };
  int n = 0;
  for (const auto& dmg : damages) {
    const fs::path d = copy_of(ref, "damage" + std::to_string(n++));
    ASSERT_TRUE(fs::exists(d / s0) && fs::exists(d / b0)) << "rank 0 ran no block: " << dmg.what;
    dmg.apply(d);
    const SweepResult r = resume_and_compare(j, ref, d, dmg.what);
    EXPECT_EQ(r.rejected_records > 0, dmg.rejects) << dmg.what << ": " << r.first_rejected;
    EXPECT_EQ(r.resumed_blocks < r.blocks, dmg.reruns) << dmg.what;
    // A second resume finds every record good and runs nothing.
    const SweepResult again = resume_and_compare(j, ref, d, std::string(dmg.what) + ", resumed twice");
    EXPECT_EQ(again.rejected_records, 0) << dmg.what << ": " << again.first_rejected;
    EXPECT_EQ(again.resumed_blocks, again.blocks) << dmg.what;
    fs::remove_all(d);
  }
  fs::remove_all(ref.dir);
  fs::remove_all(other.dir);
}

// One writer at a time: while a run holds the folder a second is refused at once and told who
// holds it; ranks an earlier run left running (a killed mpirun's) hold it too.  Before, two
// resumes of one folder both ran, and a third found samples missing.
TEST(Sweep, OneRunWritesAFolderAtATime) {
  const fs::path d = fresh_dir("lock");
  const SweepOutput o{d, kSettings, false}, resume{d, kSettings, true};
  auto refused = [&](const std::string& want) {
    try {
      const auto second = prepare_sweep_folder(resume);
    } catch (const SweepFolderError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "a second run was let in (" << want << ")";
  };
  {
    const auto first = prepare_sweep_folder(o);
    refused("in use by another gyrobench sweep (pid " + std::to_string(getpid()));
  }
  EXPECT_NO_THROW((void)prepare_sweep_folder(resume));  // the first run ended: free
  {
    const sweep_detail::RankLock left_behind(d, 1);  // a rank of a killed run, still writing
    refused("ranks of an earlier run still write to it (rank 1 pid " + std::to_string(getpid()));
  }
  EXPECT_NO_THROW((void)prepare_sweep_folder(resume));
  fs::remove_all(d);
}
