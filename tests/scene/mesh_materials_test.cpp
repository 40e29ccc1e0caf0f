// Materials that come with meshes (scene/mesh_material.hpp, scene/imported_materials.hpp): an
// OBJ with its MTL, a glTF 2.0 file (.gltf with its buffer and texture beside it, and a .glb
// with its texture inside), and a PLY with vertex colours, all written here. Each is checked by
// the values imported and by the colour C the tracer finds at a pixel; a material named by the
// scene wins over the file's, and a broken texture is an error naming the mesh and material.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "assimp_import.hpp"
#include "core/error.hpp"
#include "core/image.hpp"
#include "render/options.hpp"
#include "scene/build.hpp"
#include "scene/mesh_import.hpp"
#include "scene/sandbox.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"
#include "support/trace_sample.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Texels of 0 and 1 only: the same under any transfer curve, linear or sRGB.
void write_texture(const std::string& path, const std::vector<Color>& row, int height = 1) {
  Image image(static_cast<int>(row.size()), height);
  for (int y = 0; y < height; ++y) {
    for (size_t x = 0; x < row.size(); ++x) image.set(static_cast<int>(x), y, row[x]);
  }
  write_image(path, image);
}

// A camera at (0, 0, 5) looking down -Z at the unit quad [-1, 1]^2 in z = 0: world x maps to
// pixel 160 + 64 x, world y to 120 - 64 y.
SceneDescription scene_with(const std::string& folder, ObjectDescription object) {
  SceneDescription d;
  d.file = folder + "/scene.json";
  d.camera.position = Vec3(0.0, 0.0, 5.0);
  d.camera.direction = Vec3(0.0, 0.0, -1.0);
  d.ambient = Color(0.0);
  MaterialDescription grey;
  grey.material.name = "grey";
  d.materials.push_back(grey);
  d.objects.push_back(std::move(object));
  return d;
}

ObjectDescription mesh_object(const std::string& file, const std::string& material = "") {
  ObjectDescription o;
  o.name = "mesh";
  o.geometry = MeshFile{file};
  o.material = material;
  return o;
}

// C, the surface colour the tracer found at the pixel (x, y), at a stage and filter.
Color color_at(const Scene& scene, double x, double y, Stage stage = Stage::shading,
               TextureFilter filter = TextureFilter::nearest) {
  RenderOptions options;
  options.stage = stage;
  options.texture_filter = filter;
  const RayTree tree = test::trace_sample(scene, options, x, y);
  EXPECT_TRUE(tree.root().surface.has_value()) << "no hit at " << x << ", " << y;
  return tree.root().surface ? tree.root().surface->color : Color(-1.0);
}

const Material* material_named(const Scene& scene, const std::string& name) {
  for (const auto& m : scene.materials) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& part) {
  for (const auto& w : warnings) {
    if (w.find(part) != std::string::npos) return true;
  }
  return false;
}

// ---- OBJ + MTL ------------------------------------------------------------------------------

// The quad, textured, and two triangles out of view for the other materials.
const char* kObj =
    "mtllib m.mtl\n"
    "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
    "v 5 5 -1\nv 6 5 -1\nv 5 6 -1\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "usemtl shiny\nf 5 6 7\n"
    "usemtl glass\nf 7 6 5\n"
    "usemtl painted\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";

const char* kMtl =
    "newmtl shiny\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 50\n"
    "newmtl glass\nKd 0.2 0.4 0.6\nd 0.25\nNi 1.5\nKe 0.1 0 0\n"
    "newmtl painted\nKd 1 1 1\nmap_Kd painted.png\nmap_bump bumps.png\n";

std::string obj_folder(const std::string& name, const std::string& mtl = kMtl) {
  const std::string dir = test::output_dir(name);
  fs::create_directories(dir + "/meshes");
  write_text(dir + "/meshes/m.obj", kObj);
  write_text(dir + "/meshes/m.mtl", mtl);
  write_texture(dir + "/meshes/painted.png", {Color(1, 0, 0), Color(0, 0, 1)});  // red | blue
  return dir;
}

TEST(mesh_materials, obj_and_mtl_values_are_mapped) {
  const std::string dir = obj_folder("mesh_materials_obj_values");
  const ImportedMesh m =
      import_mesh(dir + "/meshes/m.obj", 1000, kImportTimeoutSeconds, MeshSurfaces::imported);
  ASSERT_EQ(m.materials.size(), 3u);  // in the order the faces use them
  ASSERT_EQ(m.mesh.triangle_material, (std::vector<uint32_t>{0, 1, 2, 2}));

  // shiny: C = Kd; (ka, kd, ks) = (0.1, 1, 0.5) / 1.6, nothing passed on; phong = Ns.
  const MeshMaterial& shiny = m.materials[0];
  EXPECT_EQ(shiny.material.name, "shiny");
  EXPECT_EQ(shiny.material.color, Color(1, 0, 0));
  EXPECT_DOUBLE_EQ(shiny.material.ka, 0.1 / 1.6);
  EXPECT_DOUBLE_EQ(shiny.material.kd, 1.0 / 1.6);
  EXPECT_DOUBLE_EQ(shiny.material.ks, 0.5 / 1.6);
  EXPECT_EQ(shiny.material.kt, 0.0);
  EXPECT_EQ(shiny.material.part(), 0.0);
  EXPECT_EQ(shiny.material.phong, 50.0);
  EXPECT_FALSE(shiny.refraction_index);

  // glass: d 0.25 passes on 0.75: Part = kt = 0.75, the local terms share 0.25; Ni is its index.
  const MeshMaterial& glass = m.materials[1];
  EXPECT_NEAR(glass.material.color.b, 0.6, 1e-6);
  EXPECT_NEAR(glass.material.kt, 0.75, 1e-6);
  EXPECT_NEAR(glass.material.part(), 0.75, 1e-6);
  EXPECT_NEAR(glass.material.kd, 0.25 / 1.1, 1e-6);
  EXPECT_EQ(glass.material.kr, 0.0);
  ASSERT_TRUE(glass.refraction_index);
  EXPECT_NEAR(*glass.refraction_index, 1.5, 1e-6);

  const MeshMaterial& painted = m.materials[2];
  EXPECT_EQ(painted.texture, "painted.png");
  EXPECT_EQ(painted.embedded_texture, -1);

  // What raystep cannot show is noted, once per kind.
  EXPECT_TRUE(has_warning(m.unmapped, "emission")) << testing::PrintToString(m.unmapped);
  EXPECT_TRUE(has_warning(m.unmapped, "bump")) << testing::PrintToString(m.unmapped);
  // The same in this process.
  const ImportedMesh here =
      import_mesh_in_process(dir + "/meshes/m.obj", 1000, MeshSurfaces::imported);
  EXPECT_EQ(here.materials.size(), 3u);
  EXPECT_EQ(here.unmapped, m.unmapped);
}

TEST(mesh_materials, obj_texture_is_found_beside_the_mesh_and_shown) {
  const std::string dir = obj_folder("mesh_materials_obj_render");
  std::vector<std::string> warnings;
  const Scene scene = build_scene(scene_with(dir, mesh_object("meshes/m.obj")), &warnings);
  ASSERT_NE(material_named(scene, "m.obj: painted"), nullptr);
  const Material& painted = *material_named(scene, "m.obj: painted");
  ASSERT_GE(painted.texture, 0);
  EXPECT_EQ(scene.textures[painted.texture].path, dir + "/meshes/painted.png");
  // The glass's Ni is the object's index: the scene gave none.
  EXPECT_NEAR(scene.objects[0].refraction_index, 1.5, 1e-6);
  EXPECT_TRUE(has_warning(warnings, "m.obj: not mapped onto raystep's materials"));
  // Red on the left half of the quad, blue on the right; before stage shading, the colour.
  EXPECT_EQ(color_at(scene, 128.5, 120.5), Color(1, 0, 0));
  EXPECT_EQ(color_at(scene, 192.5, 120.5), Color(0, 0, 1));
  EXPECT_EQ(color_at(scene, 192.5, 120.5, Stage::primary), Color(1, 1, 1));
}

TEST(mesh_materials, a_material_named_by_the_scene_wins) {
  const std::string dir = obj_folder("mesh_materials_obj_named");
  std::vector<std::string> warnings;
  const Scene scene = build_scene(scene_with(dir, mesh_object("meshes/m.obj", "grey")), &warnings);
  EXPECT_EQ(scene.materials.size(), 1u);  // the file's are not imported
  EXPECT_TRUE(scene.textures.empty());
  EXPECT_EQ(scene.objects[0].refraction_index, 1.0);
  EXPECT_TRUE(warnings.empty()) << testing::PrintToString(warnings);
  EXPECT_EQ(color_at(scene, 128.5, 120.5), Color(0.8));
}

TEST(mesh_materials, the_scenes_refraction_index_wins_over_the_files) {
  const std::string dir = obj_folder("mesh_materials_obj_index");
  ObjectDescription o = mesh_object("meshes/m.obj");
  o.refraction_index = 1.33;
  const Scene scene = build_scene(scene_with(dir, o));
  EXPECT_EQ(scene.objects[0].refraction_index, 1.33);
}

TEST(mesh_materials, a_missing_texture_names_the_mesh_and_the_material) {
  const std::string dir = obj_folder("mesh_materials_obj_missing");
  fs::remove(dir + "/meshes/painted.png");
  try {
    build_scene(scene_with(dir, mesh_object("meshes/m.obj")));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir + "/scene.json");
    EXPECT_EQ(e.place(), "/objects/0/mesh/file");
    const std::string found = e.found();
    EXPECT_NE(found.find("m.obj"), std::string::npos) << e.what();
    EXPECT_NE(found.find("material 'painted'"), std::string::npos) << e.what();
    EXPECT_NE(found.find("'painted.png'"), std::string::npos) << e.what();
    EXPECT_NE(found.find("no such file"), std::string::npos) << e.what();
  }
}

TEST(mesh_materials, a_texture_that_is_no_image_is_refused) {
  const std::string dir = obj_folder("mesh_materials_obj_broken");
  write_text(dir + "/meshes/painted.png", "not a PNG at all");
  try {
    build_scene(scene_with(dir, mesh_object("meshes/m.obj")));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.found()).find("material 'painted'"), std::string::npos) << e.what();
  }
}

TEST(mesh_materials, a_colour_out_of_range_is_refused_at_its_material) {
  const std::string dir = obj_folder("mesh_materials_obj_range", "newmtl shiny\nKd 1.5 0 0\n");
  try {
    import_mesh(dir + "/meshes/m.obj", 1000, kImportTimeoutSeconds, MeshSurfaces::imported);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "material 'shiny'");
    EXPECT_NE(std::string(e.expected()).find("diffuse colour"), std::string::npos) << e.what();
    EXPECT_EQ(e.found(), "[1.5, 0, 0]");
  }
}

// ---- glTF 2.0 -------------------------------------------------------------------------------

// The quad as glTF buffers: 4 positions (VEC3 float), 4 texture coordinates (VEC2 float; glTF's
// v runs down the image), 6 indices (unsigned short); 48 + 32 + 12 = 92 bytes.
std::string quad_buffer() {
  const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float uvs[] = {0, 1, 1, 1, 1, 0, 0, 0};
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::string b(92, '\0');
  std::memcpy(b.data(), positions, 48);
  std::memcpy(b.data() + 48, uvs, 32);
  std::memcpy(b.data() + 80, indices, 12);
  return b;
}

// The glTF document; `buffer` and `image` are the members that say where the bytes are.
std::string gltf_json(const std::string& buffer, const std::string& image,
                      const std::string& bytes_views) {
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2,
                              "material": 0}]}],
  "materials": [{"name": "paint", "emissiveFactor": [1, 0, 0],
                 "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0,
                                          "baseColorTexture": {"index": 0}}}],
  "textures": [{"source": 0}],
  "images": [)" +
         image + R"(],
  "buffers": [)" +
         buffer + R"(],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                  {"buffer": 0, "byteOffset": 80, "byteLength": 12})" +
         bytes_views + R"(],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [-1, -1, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
}

TEST(mesh_materials, gltf_base_colour_texture_beside_the_file) {
  const std::string dir = test::output_dir("mesh_materials_gltf");
  write_text(dir + "/quad.bin", quad_buffer());
  write_texture(dir + "/base.png", {Color(1, 0, 0), Color(0, 0, 1)});  // red | blue
  write_text(dir + "/quad.gltf",
             gltf_json(R"({"byteLength": 92, "uri": "quad.bin"})", R"({"uri": "base.png"})", ""));
  std::vector<std::string> warnings;
  const Scene scene = build_scene(scene_with(dir, mesh_object("quad.gltf")), &warnings);
  const Material* paint = material_named(scene, "quad.gltf: paint");
  ASSERT_NE(paint, nullptr);
  EXPECT_EQ(paint->color, Color(1.0));
  EXPECT_EQ(paint->kt, 0.0);  // alphaMode OPAQUE (the default): the alpha is not an opacity
  ASSERT_GE(paint->texture, 0);
  EXPECT_EQ(scene.textures[paint->texture].path, dir + "/base.png");
  EXPECT_TRUE(has_warning(warnings, "emission")) << testing::PrintToString(warnings);
  EXPECT_EQ(color_at(scene, 128.5, 120.5), Color(1, 0, 0));
  EXPECT_EQ(color_at(scene, 192.5, 120.5), Color(0, 0, 1));
}

// A .glb: a 12-byte header, a JSON chunk and a binary chunk, each padded to 4 bytes, the PNG
// inside the binary chunk after the quad's 92 bytes (so the image is embedded: "*0").
std::string glb_file(const std::string& png) {
  std::string bin = quad_buffer() + std::string(4, '\0') + png;  // 96: the image 4-aligned
  while (bin.size() % 4) bin += '\0';
  std::string json = gltf_json(
      R"({"byteLength": )" + std::to_string(bin.size()) + "}",
      R"({"bufferView": 3, "mimeType": "image/png"})",
      R"(, {"buffer": 0, "byteOffset": 96, "byteLength": )" + std::to_string(png.size()) + "}");
  while (json.size() % 4) json += ' ';
  std::string out;
  auto u32 = [&](uint32_t x) { out.append(reinterpret_cast<const char*>(&x), 4); };
  out += "glTF";
  u32(2);
  u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(static_cast<uint32_t>(json.size()));
  out += "JSON";
  out += json;
  u32(static_cast<uint32_t>(bin.size()));
  out += std::string("BIN\0", 4);
  out += bin;
  return out;
}

TEST(mesh_materials, glb_embedded_texture_is_decoded_and_sampled) {
  const std::string dir = test::output_dir("mesh_materials_glb");
  write_texture(dir + "/green.png", {Color(0, 1, 0), Color(0, 1, 0)}, 2);
  write_text(dir + "/quad.glb", glb_file(read_bytes(dir + "/green.png")));
  fs::remove(dir + "/green.png");  // the mesh file holds the texture: nothing else is read

  const ImportedMesh m =
      import_mesh(dir + "/quad.glb", 1000, kImportTimeoutSeconds, MeshSurfaces::imported);
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.materials.at(0).embedded_texture, 0);
  EXPECT_EQ(m.textures[0].bytes[1], 'P');  // "\x89PNG"

  const Scene scene = build_scene(scene_with(dir, mesh_object("quad.glb")));
  const Material* paint = material_named(scene, "quad.glb: paint");
  ASSERT_NE(paint, nullptr);
  ASSERT_GE(paint->texture, 0);
  // Decoded from a temporary file, which is gone: the texture is named after the mesh.
  EXPECT_EQ(scene.textures[paint->texture].path, dir + "/quad.glb (embedded texture 0)");
  EXPECT_EQ(color_at(scene, 160.5, 120.5), Color(0, 1, 0));
  const Color mip = color_at(scene, 160.5, 120.5, Stage::shading, TextureFilter::mipmap);
  EXPECT_NEAR(mip.g, 1.0, 1e-3);
  EXPECT_NEAR(mip.r + mip.b, 0.0, 1e-3);
}

// ---- PLY with vertex colours ------------------------------------------------------------------

const char* kColouredPly =
    "ply\nformat ascii 1.0\nelement vertex 4\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
    "-1 -1 0 255 0 0\n1 -1 0 0 0 255\n1 1 0 0 0 255\n-1 1 0 255 0 0\n"
    "3 0 1 2\n3 0 2 3\n";

TEST(mesh_materials, ply_vertex_colours_are_blended_into_the_colour) {
  const std::string dir = test::output_dir("mesh_materials_ply");
  write_text(dir + "/quad.ply", kColouredPly);
  const ImportedMesh m =
      import_mesh(dir + "/quad.ply", 1000, kImportTimeoutSeconds, MeshSurfaces::imported);
  ASSERT_EQ(m.mesh.vertex_colors.size(), m.mesh.vertices.size());
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].material.color, Color(1.0));  // a PLY has no material: white

  // A sphere beside the quad has no colours: it keeps its own, to the bit.
  SceneDescription d = scene_with(dir, mesh_object("quad.ply"));
  ObjectDescription ball;
  ball.geometry = Shape{SphereShape{Vec3(2.0, 0.0, 0.0), 0.5, 2}};
  ball.material = "grey";
  d.objects.push_back(ball);
  const Scene scene = build_scene(d);
  ASSERT_EQ(scene.vertex_colors.size(), scene.vertices.size());
  // Red on the left edge, blue on the right, half and half in the middle; at every stage.
  const Color middle = color_at(scene, 160.5, 120.5, Stage::primary);
  EXPECT_NEAR(middle.r, 0.5, 0.01);
  EXPECT_NEAR(middle.b, 0.5, 0.01);
  EXPECT_EQ(middle.g, 0.0);
  const Color left = color_at(scene, 100.5, 120.5, Stage::shading);
  EXPECT_GT(left.r, 0.9);
  EXPECT_EQ(color_at(scene, 160.5 + 128.0, 120.5, Stage::primary), Color(0.8));

  // Named by the scene, the PLY's colours are not read at all.
  const Scene plain = build_scene(scene_with(dir, mesh_object("quad.ply", "grey")));
  EXPECT_TRUE(plain.vertex_colors.empty());
  EXPECT_EQ(color_at(plain, 160.5, 120.5, Stage::primary), Color(0.8));
}

TEST(mesh_materials, obj_vertex_colours_come_too) {
  const std::string dir = test::output_dir("mesh_materials_obj_colours");
  write_text(dir + "/c.obj", "v -1 -1 0 0 1 0\nv 1 -1 0 0 1 0\nv 0 1 0 0 1 0\nf 1 2 3\n");
  const Scene scene = build_scene(scene_with(dir, mesh_object("c.obj")));
  ASSERT_EQ(scene.vertex_colors.size(), 3u);
  EXPECT_EQ(scene.materials.back().name, "c.obj: DefaultMaterial");
  EXPECT_EQ(scene.materials.back().color, Color(1.0));  // no MTL: the vertex colour is C
  EXPECT_EQ(color_at(scene, 160.5, 120.5, Stage::primary), Color(0, 1, 0));
}

// ---- The scene file ---------------------------------------------------------------------------

TEST(mesh_materials, a_mesh_file_may_go_without_a_material_and_is_saved_so) {
  const std::string text = R"({"format": "raystep-scene", "version": 1,
    "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
    "materials": [{"name": "grey"}],
    "objects": [{"mesh": {"file": "quad.ply"}}, {"mesh": {"file": "quad.ply"}, "material": "grey"}]})";
  const SceneDescription d = parse_scene_description(text, "s.json", nullptr);
  EXPECT_TRUE(d.objects[0].uses_mesh_materials());
  EXPECT_FALSE(d.objects[1].uses_mesh_materials());
  const std::string saved = scene_description_to_json(d);
  const SceneDescription again = parse_scene_description(saved, "s.json", nullptr);
  EXPECT_TRUE(again.objects[0].uses_mesh_materials());
  EXPECT_FALSE(again.objects[0].refraction_index);  // not written as 1: the file's IOR stays
  EXPECT_EQ(again.objects[1].refraction_index, 1.0);
  EXPECT_EQ(scene_description_to_json(again), saved);

  // A shape still needs one.
  const std::string shape = R"({"format": "raystep-scene", "version": 1,
    "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
    "materials": [{"name": "grey"}], "objects": [{"shape": {"type": "sphere"}}]})";
  try {
    parse_scene_description(shape, "s.json", nullptr);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "/objects/0");
    EXPECT_NE(std::string(e.expected()).find("material"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace raystep
