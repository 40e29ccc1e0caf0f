// libFuzzer target: the ray-tree reader (engine/trace/tree_reader.hpp), JSON or CBOR as the
// first byte says, must answer any bytes with a tree or an InputError -- never a crash, a hang
// or a sanitizer report. A ray tree is a file a student may have edited by hand, or one cut
// short by a full disk.
// Seeds: fuzz/seeds/ray-tree/ (small trees written by raystep trace, in both encodings) and a
// deeply nested array.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "trace/tree_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    (void)raystep::parse_tree(bytes, "fuzz.tree");
  } catch (const raystep::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
