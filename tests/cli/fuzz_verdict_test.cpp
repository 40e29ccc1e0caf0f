// scripts/fuzz.sh, the fuzz step of CI (.ci/run), must fail when a fuzzer finds something, also
// when the finding is written by a forked child (the mesh importer's sandbox) while the fuzzer
// itself exits 0, and pass when nothing was found. Checked with stand-in fuzzers: small scripts
// under the names of the real targets that behave as a clean run, a child's crash or a
// sanitizer's report would. The real fuzzers need the fuzz preset's build (scripts/fuzz.sh).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

const char* const kTargets[] = {"scene-loader",    "mesh-import",  "mesh-readers",
                                "ray-tree-reader", "texture-load", "bvh-build"};

void write_script(const fs::path& path, const std::string& body) {
  std::ofstream(path) << "#!/bin/bash\n" << body;
  fs::permissions(path, fs::perms::owner_all, fs::perm_options::add);
}

// A stand-in fuzzer: writes what libFuzzer would under its -artifact_prefix, exits as told.
std::string fake_fuzzer(const std::string& behaviour) {
  std::string body =
      "for a in \"$@\"; do case \"$a\" in -artifact_prefix=*) p=\"${a#-artifact_prefix=}\";; "
      "esac; done\n"
      "echo 'stat::number_of_executed_units: 10' >&2\n";
  if (behaviour == "child-crash")
    body += "( echo boom > \"${p}crash-0123abcd\" ) &\nwait\nexit 0\n";
  if (behaviour == "sanitizer")
    body += "echo '==1==ERROR: AddressSanitizer: heap-overflow' >&2\nexit 1\n";
  return body + "exit 0\n";
}

// A copy of what fuzz.sh reads, with the builds and installs it would run made harmless, so
// that it writes its findings here and not into the repository.
struct FuzzTree {
  fs::path root;
  explicit FuzzTree(const std::string& name) : root(test::output_dir(name)) {
    for (const char* folder : {"scenes", "lessons", "tests"}) {
      fs::create_directory_symlink(test::source_path(folder), root / folder);
    }
    fs::create_directories(root / "fuzz");
    fs::create_directory_symlink(test::source_path("fuzz/seeds"), root / "fuzz/seeds");
    fs::copy_file(test::source_path("fuzz/make_bvh_seeds.py"), root / "fuzz/make_bvh_seeds.py");
    fs::create_directories(root / "scripts");
    fs::copy_file(test::source_path("scripts/fuzz.sh"), root / "scripts/fuzz.sh");
    write_script(root / "scripts/install-deps.sh", "exit 0\n");
    fs::create_directories(root / "stubs");
    write_script(root / "stubs/cmake", "exit 0\n");     // the fuzz preset's build
    write_script(root / "stubs/oiiotool", "exit 1\n");  // no image seeds
    fs::create_directories(root / "build-fuzz/bin");
    std::ofstream(root / "build-fuzz/build.ninja") << "";
    for (const char* t : kTargets) set(t, "clean");
  }
  void set(const std::string& target, const std::string& behaviour) {
    write_script(root / "build-fuzz/bin" / ("fuzz-" + target), fake_fuzzer(behaviour));
  }
  test::RunResult run() const {
    return test::run_command("cd " + test::shell_quote(root.string()) +
                             " && PATH=" + test::shell_quote((root / "stubs").string()) +
                             ":$PATH ./scripts/fuzz.sh 1");
  }
};

TEST(fuzz_verdict, passes_when_no_fuzzer_finds_anything) {
  const FuzzTree tree("fuzz_verdict_clean");
  const auto r = tree.run();
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fuzz: no findings"), std::string::npos) << r.output;
}

TEST(fuzz_verdict, fails_on_a_crash_file_a_child_wrote_while_the_fuzzer_exited_0) {
  FuzzTree tree("fuzz_verdict_child");
  tree.set("mesh-import", "child-crash");
  const auto r = tree.run();
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("mesh-import: 1 finding(s), exit code 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mesh-import-crash-0123abcd"), std::string::npos) << r.output;
  // Only this run's findings count: the same file left from before fails no later run.
  tree.set("mesh-import", "clean");
  const auto again = tree.run();
  EXPECT_EQ(again.exit_code, 0) << again.output;
}

TEST(fuzz_verdict, fails_when_a_fuzzer_exits_with_an_error) {
  FuzzTree tree("fuzz_verdict_error");
  tree.set("texture-load", "sanitizer");
  const auto r = tree.run();
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("findings in: texture-load"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace raystep
