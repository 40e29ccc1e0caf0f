#include "scene/mesh_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/stat.h>

#include <algorithm>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "scene/limits.hpp"
#include "scene/mesh_file_check.hpp"
#include "scene/sandbox.hpp"

namespace raystep {

namespace {

// ---- Files, as assimp opens them --------------------------------------------------------
// assimp opens the mesh file by name, and any file it names (an OBJ's material library).
// Each goes through InputFile, so a material library that is a FIFO is refused, not waited
// for; and the mesh file itself is the one already opened and checked, by its /dev/fd name.

class FileStream : public Assimp::IOStream {
 public:
  FileStream(FILE* f, int64_t size) : f_(f), size_(size) {}
  ~FileStream() override { std::fclose(f_); }
  size_t Read(void* buffer, size_t size, size_t count) override {
    return std::fread(buffer, size, count, f_);
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const int whence = origin == aiOrigin_SET   ? SEEK_SET
                       : origin == aiOrigin_CUR ? SEEK_CUR
                                                : SEEK_END;
    return ::fseeko(f_, static_cast<off_t>(offset), whence) == 0 ? aiReturn_SUCCESS
                                                                 : aiReturn_FAILURE;
  }
  size_t Tell() const override { return static_cast<size_t>(::ftello(f_)); }
  size_t FileSize() const override { return static_cast<size_t>(size_); }
  void Flush() override {}

 private:
  FILE* f_;
  int64_t size_;
};

class InputFileSystem : public Assimp::IOSystem {
 public:
  explicit InputFileSystem(const InputFile& mesh) : mesh_(mesh) {}
  bool Exists(const char* name) const override {
    struct stat s {};
    return name == mesh_.path() || (::stat(name, &s) == 0 && S_ISREG(s.st_mode));
  }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* name, const char* mode) override {
    if (std::strchr(mode, 'w') != nullptr || std::strchr(mode, 'a') != nullptr) return nullptr;
    if (name == mesh_.path()) return open_stream(mesh_);
    try {
      const InputFile other(name, "a file the mesh names", limits::kMaxMeshFileBytes);
      return open_stream(other);
    } catch (const InputError&) {
      return nullptr;  // as if missing: the importer goes on without it, or says why not
    }
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  // /dev/fd/N opens the same file anew, with a read position of its own.
  static Assimp::IOStream* open_stream(const InputFile& file) {
    FILE* f = std::fopen(file.fd_path().c_str(), "rb");
    return f ? new FileStream(f, file.size()) : nullptr;
  }
  const InputFile& mesh_;
};

// ---- Joining repeated vertices ----------------------------------------------------------
// OBJ and STL importers give every corner of every triangle a vertex of its own. Corners with
// the same position, normal and uv are joined here with a hash table of vertex numbers:
// assimp's aiProcess_JoinIdenticalVertices does the same but, measured on a 5 M-triangle OBJ,
// needs 1.4 GB more and five times as long.

class VertexJoiner {
 public:
  VertexJoiner(const aiMesh& m, bool normals, bool uvs) : m_(m), normals_(normals), uvs_(uvs) {
    size_t slots = 16;
    while (slots < 2 * size_t{m.mNumVertices}) slots *= 2;
    table_.assign(slots, kEmpty);
    joined_.resize(m.mNumVertices);
    for (unsigned v = 0; v < m.mNumVertices; ++v) joined_[v] = insert(v);
  }
  // The joined number of vertex v, and the vertices that come first among equals, in order.
  uint32_t joined(unsigned v) const { return joined_[v]; }
  const std::vector<unsigned>& firsts() const { return firsts_; }

 private:
  static constexpr uint32_t kEmpty = UINT32_MAX;

  template <class T>
  static uint64_t mix(uint64_t h, const T& value) {
    uint32_t bits[sizeof value / 4];
    std::memcpy(bits, &value, sizeof value);
    for (uint32_t b : bits) h = (h ^ b) * 0x100000001b3ull;  // FNV-1a, a word at a time
    return h;
  }
  uint64_t hash(unsigned v) const {
    uint64_t h = mix(0xcbf29ce484222325ull, m_.mVertices[v]);
    if (normals_) h = mix(h, m_.mNormals[v]);
    if (uvs_) h = mix(h, m_.mTextureCoords[0][v]);
    return h ^ (h >> 29);
  }
  bool same(unsigned a, unsigned b) const {
    auto eq = [](const aiVector3D& x, const aiVector3D& y, int n) {
      return std::memcmp(&x, &y, n * sizeof(float)) == 0;
    };
    return eq(m_.mVertices[a], m_.mVertices[b], 3) &&
           (!normals_ || eq(m_.mNormals[a], m_.mNormals[b], 3)) &&
           (!uvs_ || eq(m_.mTextureCoords[0][a], m_.mTextureCoords[0][b], 2));
  }
  uint32_t insert(unsigned v) {
    const size_t mask = table_.size() - 1;
    for (size_t slot = hash(v) & mask;; slot = (slot + 1) & mask) {
      if (table_[slot] == kEmpty) {
        table_[slot] = static_cast<uint32_t>(firsts_.size());
        firsts_.push_back(v);
        return table_[slot];
      }
      if (same(firsts_[table_[slot]], v)) return table_[slot];
    }
  }

  const aiMesh& m_;
  bool normals_, uvs_;
  std::vector<uint32_t> table_;  // joined numbers, by hash
  std::vector<uint32_t> joined_;
  std::vector<unsigned> firsts_;
};

// ---- Checking the values ----------------------------------------------------------------
// As strictly as a scene file's (docs/scene-format.md, "Limits"): positions and normals
// finite and within +-kMaxCoordinate, texture coordinates within +-kMaxTextureCoordinate.

bool within(const aiVector3D& v, int n, double limit) {
  for (int i = 0; i < n; ++i) {
    if (!(std::abs(v[i]) <= limit)) return false;  // NaN fails the comparison too
  }
  return true;
}

void check_vertex(const std::string& path, size_t number, const aiMesh& m, unsigned v, bool normals,
                  bool uvs) {
  const std::string place = "vertex " + std::to_string(number);
  auto words = [](const aiVector3D& p, int n) {
    std::string s = "[";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + std::to_string(p[i]);
    return s + "]";
  };
  if (!within(m.mVertices[v], 3, limits::kMaxCoordinate)) {
    throw InputError(path, place, "a position that is finite and within +-1e+09",
                     words(m.mVertices[v], 3));
  }
  if (normals && !within(m.mNormals[v], 3, limits::kMaxCoordinate)) {
    throw InputError(path, place, "a normal that is finite and within +-1e+09",
                     words(m.mNormals[v], 3));
  }
  if (uvs && !within(m.mTextureCoords[0][v], 2, limits::kMaxTextureCoordinate)) {
    throw InputError(path, place, "a texture coordinate that is finite and within +-1e+06",
                     words(m.mTextureCoords[0][v], 2));
  }
}

Mesh import_opened_mesh(const InputFile& file, int64_t max_triangles) {
  const std::string& path = file.path();
  Assimp::Importer importer;
  importer.SetIOHandler(new InputFileSystem(file));  // the importer owns it
  // Lines and points are dropped; a mesh is triangles only.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    // assimp turns exceptions into messages; running out of memory is reported as such.
    if (std::strstr(importer.GetErrorString(), "bad_alloc") != nullptr) throw std::bad_alloc();
    throw InputError(path, "", "a mesh assimp can read (OBJ, PLY, OFF, 3DS, STL, ...)",
                     importer.GetErrorString());
  }

  int64_t triangles = 0;
  bool all_have_normals = true;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    triangles += scene->mMeshes[i]->mNumFaces;
    all_have_normals = all_have_normals && scene->mMeshes[i]->HasNormals();
  }
  if (triangles == 0) throw InputError(path, "", "a mesh with triangles", "none");
  if (triangles > max_triangles) {
    throw InputError(path, "", "at most " + std::to_string(max_triangles) + " triangles",
                     std::to_string(triangles));
  }

  Mesh mesh;
  mesh.triangles.reserve(static_cast<size_t>(triangles));
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh& m = *scene->mMeshes[i];
    const bool uvs = m.HasTextureCoords(0);
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    const VertexJoiner joiner(m, all_have_normals, uvs);
    mesh.vertices.reserve(mesh.vertices.size() + joiner.firsts().size());
    for (const unsigned v : joiner.firsts()) {
      check_vertex(path, mesh.vertices.size() + 1, m, v, all_have_normals, uvs);
      Vertex vertex;
      vertex.position = {m.mVertices[v].x, m.mVertices[v].y, m.mVertices[v].z};
      if (all_have_normals) vertex.normal = {m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z};
      if (uvs) vertex.uv = {m.mTextureCoords[0][v].x, m.mTextureCoords[0][v].y};
      mesh.vertices.push_back(vertex);
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({base + joiner.joined(face.mIndices[0]),
                                base + joiner.joined(face.mIndices[1]),
                                base + joiner.joined(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw InputError(path, "", "a mesh with triangles", "none");
  mesh.has_normals = all_have_normals;
  if (mesh.has_normals) {
    // A file's normals may be of any length, or zero; zero ones mean "compute them instead".
    bool usable = true;
    for (auto& v : mesh.vertices) {
      const double len = glm::length(v.normal);
      if (!(len > 0.0) || !std::isfinite(len))
        usable = false;
      else
        v.normal /= len;
    }
    mesh.has_normals = usable;
  }
  return mesh;
}

}  // namespace

Mesh import_mesh_in_process(const std::string& path, int64_t max_triangles) {
  const InputFile file(path, "a mesh file", limits::kMaxMeshFileBytes);
  check_mesh_file(file, max_triangles);
  return import_opened_mesh(file, max_triangles);
}

Mesh import_mesh(const std::string& path, int64_t max_triangles, int timeout_seconds) {
  // Opened and checked here, by our own code, before the importer runs in its sandbox.
  const InputFile file(path, "a mesh file", limits::kMaxMeshFileBytes);
  check_mesh_file(file, max_triangles);
  // assimp reads a big OBJ at some 15 MB/s (measured: 20 M triangles, 650 MB, 45 s on a busy
  // machine), so the time allowed grows with the file: an importer is taken for hung only
  // when it is slower than 4 MiB a second. Ctrl-C stops it at any time.
  const int64_t allowed = timeout_seconds + file.size() / (int64_t{4} << 20);
  return run_sandboxed(
      path, [&] { return import_opened_mesh(file, max_triangles); },
      static_cast<int>(std::min<int64_t>(allowed, INT32_MAX)));
}

}  // namespace raystep
