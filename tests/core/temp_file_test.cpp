// TempFile: the temporary file is created new (never opened through a planted
// symlink or over someone's file), under a name nobody can predict, in the output's folder, and
// a later TempFile of the same output removes the ones their creators abandoned.
#include "core/temp_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

using test::read_all;

void make_old(const std::string& path) {
  fs::last_write_time(path, fs::file_time_type::clock::now() - std::chrono::minutes(5));
}

TEST(temp_file, is_created_at_once_beside_the_output_and_keeps_the_extension) {
  const std::string dir = test::output_dir("temp_file_created");
  TempFile t(dir + "/image.png");
  const fs::path p(t.path());
  EXPECT_EQ(p.parent_path(), fs::path(dir));
  EXPECT_EQ(p.extension(), ".png");
  EXPECT_EQ(p.filename().string().rfind(".image.partial-", 0), 0u) << p;
  struct stat st {};
  ASSERT_EQ(::lstat(t.path().c_str(), &st), 0) << "created by the constructor";
  EXPECT_TRUE(S_ISREG(st.st_mode));
  // The final file keeps the temporary file's permissions: those of any new file.
  std::ofstream(dir + "/plain") << "x";
  struct stat plain {};
  ASSERT_EQ(::lstat((dir + "/plain").c_str(), &plain), 0);
  EXPECT_EQ(st.st_mode, plain.st_mode);
}

TEST(temp_file, names_are_not_predictable) {
  const std::string dir = test::output_dir("temp_file_names");
  TempFile a(dir + "/t.json"), b(dir + "/t.json");
  EXPECT_NE(a.path(), b.path());
  EXPECT_EQ(a.path().find(std::to_string(::getpid())), std::string::npos)
      << "a name made from the process id can be guessed and planted";
}

TEST(temp_file, commit_renames_and_destructor_removes) {
  const std::string dir = test::output_dir("temp_file_commit");
  std::string kept, dropped;
  {
    TempFile t(dir + "/kept.json");
    kept = t.path();
    std::ofstream(t.path()) << "done";
    t.commit();
  }
  {
    TempFile t(dir + "/dropped.json");
    dropped = t.path();
  }
  EXPECT_EQ(read_all(dir + "/kept.json"), "done");
  EXPECT_FALSE(fs::exists(kept));
  EXPECT_FALSE(fs::exists(dropped));
  EXPECT_FALSE(fs::exists(dir + "/dropped.json"));
}

TEST(temp_file, a_missing_folder_is_an_input_error) {
  const std::string dir = test::output_dir("temp_file_missing");
  EXPECT_THROW(TempFile(dir + "/none/t.json"), InputError);
}

TEST(temp_file, removes_abandoned_partial_files_of_the_same_output_only) {
  const std::string dir = test::output_dir("temp_file_stale");
  // Left by a killed run: nobody holds them.
  const std::string stale = dir + "/.t.partial-AbC123.json";
  std::ofstream(stale) << "half";
  make_old(stale);
  const std::string other_output = dir + "/.u.partial-AbC123.json";
  std::ofstream(other_output) << "half";
  make_old(other_output);
  const std::string not_ours = dir + "/.t.partial-notes.json";  // not the six-letter pattern
  std::ofstream(not_ours) << "mine";
  make_old(not_ours);
  // Held by a live TempFile (this process): in use, must stay.
  TempFile live(dir + "/t.json");
  make_old(live.path());

  TempFile next(dir + "/t.json");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(other_output));
  EXPECT_TRUE(fs::exists(not_ours));
  EXPECT_TRUE(fs::exists(live.path()));
}

TEST(temp_file, a_recent_unlocked_partial_file_is_left_alone) {
  // Its creator may be between creating and locking it.
  const std::string dir = test::output_dir("temp_file_recent");
  const std::string recent = dir + "/.t.partial-AbC123.json";
  std::ofstream(recent) << "half";
  TempFile next(dir + "/t.json");
  EXPECT_TRUE(fs::exists(recent));
}

}  // namespace
}  // namespace raystep
