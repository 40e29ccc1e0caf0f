// Mesh files through assimp: OFF, 3DS, STL, glTF, and OBJ with its materials. This code runs
// only in the program raystep-mesh-import (mesh_importer/main.cpp), which the engine starts in
// its sandbox (scene/sandbox.hpp), and in tests; no raystep program links assimp, whose
// libraries would cost every run 3.3 MB of memory and their loading time
// (docs/experiments.md, section 4).
#include "assimp_import.hpp"

#include <assimp/GltfMaterial.h>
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
#include <filesystem>
#include <map>
#include <new>
#include <optional>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "scene/limits.hpp"
#include "scene/mesh_file_check.hpp"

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
// the same position, normal, uv (and colour, when colours are read) are joined here with a
// hash table of vertex numbers:
// assimp's aiProcess_JoinIdenticalVertices does the same but, measured on a 5 M-triangle OBJ,
// needs 1.4 GB more and five times as long.

class VertexJoiner {
 public:
  VertexJoiner(const aiMesh& m, bool normals, bool uvs, bool colors)
      : m_(m), normals_(normals), uvs_(uvs), colors_(colors) {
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
    if (colors_) {
      const aiColor4D& c = m_.mColors[0][v];
      h = mix(h, aiColor3D(c.r, c.g, c.b));  // alpha is not used
    }
    return h ^ (h >> 29);
  }
  bool same(unsigned a, unsigned b) const {
    auto eq = [](const aiVector3D& x, const aiVector3D& y, int n) {
      return std::memcmp(&x, &y, n * sizeof(float)) == 0;
    };
    return eq(m_.mVertices[a], m_.mVertices[b], 3) &&
           (!normals_ || eq(m_.mNormals[a], m_.mNormals[b], 3)) &&
           (!uvs_ || eq(m_.mTextureCoords[0][a], m_.mTextureCoords[0][b], 2)) &&
           (!colors_ || std::memcmp(&m_.mColors[0][a], &m_.mColors[0][b], 3 * sizeof(float)) == 0);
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
  bool normals_, uvs_, colors_;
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

// A vertex colour: three numbers in [0, 1], as a scene file's colours (alpha is not used).
VertexColor checked_color(const std::string& path, size_t number, const aiColor4D& c) {
  for (const float x : {c.r, c.g, c.b}) {
    if (!(x >= 0.0f && x <= 1.0f)) {
      throw InputError(path, "vertex " + std::to_string(number),
                       "a colour of three numbers in [0, 1]",
                       "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " +
                           std::to_string(c.b) + "]");
    }
  }
  return {c.r, c.g, c.b};
}

// ---- Materials, as the file gives them ----------------------------------------------------
// What assimp read is put into a FileMaterial, in the file's terms; map_file_material
// (scene/mesh_material.cpp) makes raystep's material of it. What has no place in raystep's
// model is noted, once per kind, for the warning the scene builder gives.

bool has_texture(const aiMaterial& m, std::initializer_list<aiTextureType> types) {
  for (const aiTextureType t : types) {
    if (m.GetTextureCount(t) > 0) return true;
  }
  return false;
}

std::optional<double> float_of(const aiMaterial& m, const char* key, unsigned type,
                               unsigned index) {
  ai_real x = 0;
  if (m.Get(key, type, index, x) != AI_SUCCESS) return std::nullopt;
  return double(x);
}

std::optional<Color> color_of(const aiMaterial& m, const char* key, unsigned type, unsigned index) {
  aiColor3D c;
  if (m.Get(key, type, index, c) != AI_SUCCESS) return std::nullopt;
  return Color(c.r, c.g, c.b);
}

// Raw texels (a few formats store them so) as a binary PPM, which read_image decodes as it
// decodes any image file; a compressed texture is already such a file.
EmbeddedTexture embedded_texture_of(const aiTexture& t, const std::string& path,
                                    const std::string& place) {
  EmbeddedTexture out;
  const int64_t room = limits::kMaxTextureBytes + (int64_t{64} << 20);
  if (t.mHeight == 0) {
    if (int64_t{t.mWidth} > room) {
      throw InputError(path, place, "an embedded texture of at most " + byte_count_words(room),
                       byte_count_words(t.mWidth));
    }
    out.format_hint = std::string(t.achFormatHint, strnlen(t.achFormatHint, HINTMAXTEXTURELEN));
    const auto* bytes = reinterpret_cast<const unsigned char*>(t.pcData);
    out.bytes.assign(bytes, bytes + t.mWidth);
    return out;
  }
  if (t.mWidth > unsigned(limits::kMaxTextureSide) ||
      t.mHeight > unsigned(limits::kMaxTextureSide)) {
    throw InputError(path, place,
                     "an embedded texture of at most " + std::to_string(limits::kMaxTextureSide) +
                         " texels a side",
                     std::to_string(t.mWidth) + " x " + std::to_string(t.mHeight));
  }
  out.format_hint = "ppm";
  const std::string header =
      "P6\n" + std::to_string(t.mWidth) + " " + std::to_string(t.mHeight) + "\n255\n";
  out.bytes.assign(header.begin(), header.end());
  for (size_t i = 0; i < size_t{t.mWidth} * t.mHeight; ++i) {
    out.bytes.insert(out.bytes.end(), {t.pcData[i].r, t.pcData[i].g, t.pcData[i].b});
  }
  return out;
}

class MaterialReader {
 public:
  MaterialReader(const aiScene& scene, const std::string& path, ImportedMesh& out)
      : scene_(scene), path_(path), out_(out) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    gltf_ = ext == ".gltf" || ext == ".glb";
  }

  // The file's material number `index`, as a FileMaterial.
  FileMaterial read(unsigned index) {
    const aiMaterial& m = *scene_.mMaterials[index];
    FileMaterial f;
    aiString name;
    if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) f.name = name.C_Str();
    // Formats without materials (STL, OFF, PLY; an OBJ without MTL) get one from assimp, named
    // "DefaultMaterial" or nothing. A glTF's are always its own: the spec says what a
    // primitive without one looks like.
    f.given = gltf_ || !(f.name.empty() || f.name == AI_DEFAULT_MATERIAL_NAME);
    if (!f.given) return f;
    const std::string place = file_material_place(f.name, index);

    f.diffuse = color_of(m, AI_MATKEY_COLOR_DIFFUSE);
    f.specular = color_of(m, AI_MATKEY_COLOR_SPECULAR);
    f.shininess = float_of(m, AI_MATKEY_SHININESS);
    f.ior = float_of(m, AI_MATKEY_REFRACTI);
    f.transmission = float_of(m, AI_MATKEY_TRANSMISSION_FACTOR);
    f.opacity = float_of(m, AI_MATKEY_OPACITY);
    if (gltf_) {
      // The base colour's alpha is an opacity only in "BLEND" mode; "OPAQUE" ignores it.
      aiString mode;
      const std::string alpha =
          m.Get(AI_MATKEY_GLTF_ALPHAMODE, mode) == AI_SUCCESS ? mode.C_Str() : "";
      if (alpha != "BLEND") f.opacity.reset();
      if (alpha == "MASK") note("alpha masks (alphaMode MASK)");
      if (const auto metal = float_of(m, AI_MATKEY_METALLIC_FACTOR); metal && *metal > 0.0)
        note("metallic-roughness (metallicFactor above 0)");
      int shading = 0;
      if (m.Get(AI_MATKEY_SHADING_MODEL, shading) == AI_SUCCESS && shading == aiShadingMode_Unlit)
        note("unlit materials (KHR_materials_unlit)");
    }
    read_texture(m, f, place);
    note_the_rest(m);
    return f;
  }

  void note(const std::string& what) {
    if (std::find(out_.unmapped.begin(), out_.unmapped.end(), what) == out_.unmapped.end())
      out_.unmapped.push_back(what);
  }

 private:
  void read_texture(const aiMaterial& m, FileMaterial& f, const std::string& place) {
    if (m.GetTextureCount(aiTextureType_DIFFUSE) == 0) return;
    if (m.GetTextureCount(aiTextureType_DIFFUSE) > 1)
      note("layered diffuse textures (the first is used)");
    aiString file;
    aiTextureMapping mapping = aiTextureMapping_UV;
    unsigned uv_set = 0;
    if (m.GetTexture(aiTextureType_DIFFUSE, 0, &file, &mapping, &uv_set) != AI_SUCCESS) return;
    f.texture = file.C_Str();
    if (f.texture.empty()) return;
    if (mapping != aiTextureMapping_UV)
      note("texture projections other than by texture coordinates");
    if (uv_set != 0) note("textures on a second set of texture coordinates (the first is used)");
    aiUVTransform t;
    if (m.Get(AI_MATKEY_UVTRANSFORM(aiTextureType_DIFFUSE, 0), t) == AI_SUCCESS &&
        (t.mTranslation != aiVector2D(0, 0) || t.mScaling != aiVector2D(1, 1) || t.mRotation != 0))
      note("texture transforms (offset, scale, rotation)");
    if (f.diffuse && *f.diffuse != Color(1.0))
      note("a diffuse colour beside its texture (the texture replaces it)");

    const auto [texture, number] = scene_.GetEmbeddedTextureAndIndex(f.texture.c_str());
    if (texture == nullptr) {
      if (f.texture[0] == '*') {
        throw InputError(
            path_, place,
            "an embedded texture the file holds (" + std::to_string(scene_.mNumTextures) + ")",
            "'" + excerpt(f.texture) + "'");
      }
      return;  // a file beside the mesh, read by the scene builder
    }
    auto [it, added] = embedded_.emplace(number, int(out_.textures.size()));
    if (added) out_.textures.push_back(embedded_texture_of(*texture, path_, place));
    f.embedded_texture = it->second;
  }

  void note_the_rest(const aiMaterial& m) {
    if (const auto e = color_of(m, AI_MATKEY_COLOR_EMISSIVE); e && *e != Color(0.0))
      note("emission (Ke, emissiveFactor)");
    if (has_texture(m, {aiTextureType_EMISSIVE, aiTextureType_EMISSION_COLOR}))
      note("emission maps");
    if (has_texture(m, {aiTextureType_NORMALS, aiTextureType_HEIGHT, aiTextureType_NORMAL_CAMERA,
                        aiTextureType_DISPLACEMENT}))
      note("normal, bump and displacement maps");
    if (has_texture(
            m, {aiTextureType_METALNESS, aiTextureType_DIFFUSE_ROUGHNESS, aiTextureType_UNKNOWN}))
      note("metallic-roughness maps");
    if (has_texture(m, {aiTextureType_SPECULAR, aiTextureType_SHININESS}))
      note("specular and shininess maps");
    if (has_texture(m, {aiTextureType_OPACITY, aiTextureType_TRANSMISSION}))
      note("opacity and transmission maps");
    if (has_texture(
            m, {aiTextureType_LIGHTMAP, aiTextureType_AMBIENT_OCCLUSION, aiTextureType_AMBIENT}))
      note("ambient-occlusion and light maps");
    if (has_texture(m, {aiTextureType_REFLECTION})) note("reflection maps");
    if (has_texture(m, {aiTextureType_SHEEN, aiTextureType_CLEARCOAT}) ||
        float_of(m, AI_MATKEY_CLEARCOAT_FACTOR) || color_of(m, AI_MATKEY_SHEEN_COLOR_FACTOR))
      note("sheen and clearcoat");
  }

  const aiScene& scene_;
  const std::string& path_;
  ImportedMesh& out_;
  bool gltf_ = false;
  std::map<int, int> embedded_;  // the file's texture number -> ImportedMesh::textures
};

}  // namespace

ImportedMesh import_opened_mesh(const InputFile& file, int64_t max_triangles,
                                MeshSurfaces surfaces) {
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

  const bool with_surfaces = surfaces == MeshSurfaces::imported;
  int64_t triangles = 0;
  bool all_have_normals = true, any_has_colors = false;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    triangles += scene->mMeshes[i]->mNumFaces;
    all_have_normals = all_have_normals && scene->mMeshes[i]->HasNormals();
    any_has_colors = any_has_colors || scene->mMeshes[i]->HasVertexColors(0);
  }
  if (triangles == 0) throw InputError(path, "", "a mesh with triangles", "none");
  if (triangles > max_triangles) {
    throw InputError(path, "", "at most " + std::to_string(max_triangles) + " triangles",
                     std::to_string(triangles));
  }
  const bool colors = with_surfaces && any_has_colors;

  ImportedMesh imported;
  Mesh& mesh = imported.mesh;
  MaterialReader materials(*scene, path, imported);
  std::map<unsigned, uint32_t> material_of_file;  // the file's number -> imported.materials
  mesh.triangles.reserve(static_cast<size_t>(triangles));
  if (with_surfaces) mesh.triangle_material.reserve(static_cast<size_t>(triangles));
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh& m = *scene->mMeshes[i];
    const bool uvs = m.HasTextureCoords(0);
    const bool own_colors = colors && m.HasVertexColors(0);
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    const VertexJoiner joiner(m, all_have_normals, uvs, own_colors);
    mesh.vertices.reserve(mesh.vertices.size() + joiner.firsts().size());
    for (const unsigned v : joiner.firsts()) {
      const size_t number = mesh.vertices.size() + 1;
      check_vertex(path, number, m, v, all_have_normals, uvs);
      Vertex vertex;
      vertex.position = {m.mVertices[v].x, m.mVertices[v].y, m.mVertices[v].z};
      if (all_have_normals) vertex.normal = {m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z};
      if (uvs) vertex.uv = {m.mTextureCoords[0][v].x, m.mTextureCoords[0][v].y};
      mesh.vertices.push_back(vertex);
      // A part without colours, beside parts with them, is white: its material's colour shows.
      if (colors)
        mesh.vertex_colors.push_back(own_colors ? checked_color(path, number, m.mColors[0][v])
                                                : VertexColor(1.0f));
    }
    uint32_t material = 0;
    if (with_surfaces) {
      if (m.GetNumUVChannels() > 1)
        materials.note("a second set of texture coordinates (the first is used)");
      if (m.GetNumColorChannels() > 1)
        materials.note("a second set of vertex colours (the first is used)");
      auto [it, added] =
          material_of_file.emplace(m.mMaterialIndex, uint32_t(imported.materials.size()));
      if (added) {
        if (imported.materials.size() == kMaxFileMaterials) {
          throw InputError(path, "",
                           "a mesh of at most " + std::to_string(kMaxFileMaterials) + " materials",
                           "more");
        }
        if (m.mMaterialIndex >= scene->mNumMaterials) {
          throw InputError(path, "", "parts whose material the file holds",
                           "material number " + std::to_string(m.mMaterialIndex) + " of " +
                               std::to_string(scene->mNumMaterials));
        }
        const FileMaterial f = materials.read(m.mMaterialIndex);
        imported.materials.push_back(map_file_material(
            f, colors, path, file_material_place(f.name, m.mMaterialIndex), &imported.unmapped));
      }
      material = it->second;
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({base + joiner.joined(face.mIndices[0]),
                                base + joiner.joined(face.mIndices[1]),
                                base + joiner.joined(face.mIndices[2])});
      if (with_surfaces) mesh.triangle_material.push_back(material);
    }
  }
  if (mesh.triangles.empty()) throw InputError(path, "", "a mesh with triangles", "none");
  mesh.has_normals = all_have_normals;
  normalise_file_normals(mesh);
  // The notes of map_file_material may repeat: one of each kind is enough.
  std::vector<std::string> once;
  for (auto& n : imported.unmapped) {
    if (std::find(once.begin(), once.end(), n) == once.end()) once.push_back(std::move(n));
  }
  imported.unmapped = std::move(once);
  return imported;
}

ImportedMesh import_mesh_with_assimp(const std::string& path, int64_t max_triangles,
                                     MeshSurfaces surfaces) {
  const InputFile file(path, "a mesh file", limits::kMaxMeshFileBytes);
  check_mesh_file(file, max_triangles);
  return import_opened_mesh(file, max_triangles, surfaces);
}

ImportedMesh import_mesh_in_process(const std::string& path, int64_t max_triangles,
                                    MeshSurfaces surfaces) {
  if (own_reader_reads(path, surfaces)) {
    const InputFile file(path, "a mesh file", limits::kMaxMeshFileBytes);
    return read_with_own_reader(file, max_triangles, surfaces);
  }
  return import_mesh_with_assimp(path, max_triangles, surfaces);
}

}  // namespace raystep
