// An input is a regular file of bounded size, or a message that says what the path names
// instead. FIFOs, sparse files and symlinks are made here, at test time.
#include "core/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

// What InputFile says about `path`, or "" when it opens.
std::string refusal(const std::string& path, int64_t max_bytes = 1 << 20) {
  try {
    InputFile file(path, "a test file", max_bytes);
    return "";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.expected() + " / " + e.found();
  }
}

TEST(input_file, reads_a_regular_file_whole_and_by_its_head) {
  const std::string path = test::output_dir("input_file") + "/a.txt";
  std::ofstream(path) << "hello, file";
  InputFile file(path, "a test file", 100);
  EXPECT_EQ(file.size(), 11);
  EXPECT_EQ(file.read_all(), "hello, file");
  EXPECT_EQ(file.head(5), "hello");
  EXPECT_EQ(file.head(100), "hello, file");
}

TEST(input_file, names_what_the_path_is_instead) {
  const std::string dir = test::output_dir("input_file_kinds");
  EXPECT_NE(refusal(dir + "/none").find("no such file"), std::string::npos);
  EXPECT_NE(refusal(dir).find("a directory"), std::string::npos);
  EXPECT_NE(refusal("/dev/zero").find("a character device"), std::string::npos);
  std::ofstream(dir + "/file") << "x";
  EXPECT_NE(refusal(dir + "/file/below").find("not a folder"), std::string::npos);
  // Two links pointing at each other: ELOOP, which must not read as "no such file".
  fs::create_symlink("loop-b", dir + "/loop-a");
  fs::create_symlink("loop-a", dir + "/loop-b");
  EXPECT_NE(refusal(dir + "/loop-a").find("a symlink loop"), std::string::npos);
  // A link to a regular file is followed.
  fs::create_symlink("file", dir + "/link");
  EXPECT_EQ(refusal(dir + "/link"), "");
}

TEST(input_file, a_fifo_is_refused_at_once_not_waited_for) {
  const std::string fifo = test::output_dir("input_file_fifo") + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(refusal(fifo).find("a FIFO"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(input_file, no_permission_is_named) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may read anything";
  const std::string path = test::output_dir("input_file_perm") + "/secret";
  std::ofstream(path) << "x";
  fs::permissions(path, fs::perms::none);
  EXPECT_NE(refusal(path).find("no permission"), std::string::npos);
}

TEST(input_file, a_file_above_the_limit_is_refused_by_its_size_before_reading) {
  const std::string path = test::output_dir("input_file_size") + "/big";
  std::ofstream(path) << std::string(1001, 'x');
  EXPECT_NE(refusal(path, 1000).find("a file of 1001 bytes"), std::string::npos);
  EXPECT_EQ(refusal(path, 1001), "");
}

// A 2 GB sparse scene is refused by its size at once (it used to be read, twice, to 4 GB).
TEST(input_file, a_sparse_scene_of_2_gb_is_refused_by_its_size) {
  const std::string path = test::output_dir("input_file_sparse") + "/scene.json";
  std::ofstream(path) << "{";
  fs::resize_file(path, int64_t{2} << 30);
  try {
    load_scene_description(path);
    FAIL() << "a 2 GiB scene was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.expected().find("at most 1 GiB"), std::string::npos) << e.what();
  }
}

TEST(input_file, a_fifo_or_device_as_the_scene_is_refused) {
  const std::string fifo = test::output_dir("input_file_scene_fifo") + "/scene.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(load_scene_description(fifo), InputError);
  EXPECT_THROW(load_scene_description("/dev/urandom"), InputError);
}

TEST(input_file, byte_counts_are_written_exactly) {
  EXPECT_EQ(byte_count_words(int64_t{1} << 30), "1 GiB");
  EXPECT_EQ(byte_count_words(int64_t{64} << 20), "64 MiB");
  EXPECT_EQ(byte_count_words(1001), "1001 bytes");
}

}  // namespace
}  // namespace raystep
