#include "scene/mesh_named_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>
#include <functional>
#include <string_view>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"
#include "scene/limits.hpp"

namespace raystep {

namespace fs = std::filesystem;

namespace {

// A material library is a few kilobytes; one larger than this is read only this far.
constexpr int64_t kMaxLibraryBytes = int64_t{64} << 20;
// A line longer than this names no file the system could open (PATH_MAX is 4096).
constexpr size_t kMaxLineBytes = 64 << 10;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    const size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

// `named` as build_scene and the importer resolve it: relative to `folder`, a Windows
// backslash read as a slash (scene/imported_materials.cpp, add_imported_materials).
std::string resolved(const fs::path& folder, std::string_view named) {
  std::string name(named);
  std::replace(name.begin(), name.end(), '\\', '/');
  const fs::path p(name);
  return (p.is_absolute() ? p : (folder / p)).lexically_normal().string();
}

// Calls `on_line` with each line of the file (without its end), reading it a piece at a time
// so that a mesh of gigabytes is never held whole. Lines longer than kMaxLineBytes are skipped.
// Stops at a read error or a Ctrl-C.
void for_each_line(const InputFile& file, int64_t max_bytes,
                   const std::function<void(std::string_view)>& on_line) {
  constexpr size_t kPiece = 1 << 20;
  std::string pending, piece(kPiece, '\0');
  bool skipping = false;  // inside a line already too long
  int64_t offset = 0;
  while (offset < max_bytes && !interrupt_requested()) {
    const ssize_t got = ::pread(file.fd(), piece.data(), kPiece, static_cast<off_t>(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    offset += got;
    std::string_view rest(piece.data(), static_cast<size_t>(got));
    for (size_t end; (end = rest.find('\n')) != std::string_view::npos;) {
      if (!skipping) {
        if (pending.empty()) {
          on_line(rest.substr(0, end));
        } else {
          pending.append(rest.substr(0, end));
          on_line(pending);
          pending.clear();
        }
      }
      skipping = false;
      rest.remove_prefix(end + 1);
    }
    if (!skipping) pending.append(rest);
    if (pending.size() > kMaxLineBytes) pending.clear(), skipping = true;
  }
  if (!skipping && !pending.empty()) on_line(pending);
}

// After `keyword` at the start of a (trimmed) line: the rest, or nothing.
bool after_keyword(std::string_view line, std::string_view keyword, std::string_view* rest) {
  if (line.substr(0, keyword.size()) != keyword) return false;
  if (line.size() > keyword.size() && !is_space(line[keyword.size()])) return false;
  *rest = trimmed(line.substr(keyword.size()));
  return true;
}

// The names a statement may give: each word, and the whole rest (a name with spaces).
void add_names(std::string_view rest, const fs::path& folder, std::vector<std::string>& out) {
  if (rest.empty()) return;
  for (const auto w : words(rest)) {
    if (w.front() != '-') out.push_back(resolved(folder, w));
  }
  out.push_back(resolved(folder, rest));
}

// The statements of an MTL file that name an image: map_Kd and the other map_ ones, and the
// old bump, disp, decal, refl and norm.
bool is_texture_statement(std::string_view keyword) {
  std::string k(keyword);
  for (char& c : k) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return k.rfind("map_", 0) == 0 || k == "bump" || k == "disp" || k == "decal" || k == "refl" ||
         k == "norm";
}

void scan_material_library(const std::string& path, const fs::path& mesh_folder,
                           std::vector<std::string>& out) {
  try {
    const InputFile file(path, "a material library", limits::kMaxMeshFileBytes);
    for_each_line(file, kMaxLibraryBytes, [&](std::string_view line) {
      line = trimmed(line);
      const auto w = words(line.substr(0, 16));
      if (w.empty() || !is_texture_statement(w.front())) return;
      add_names(trimmed(line.substr(w.front().size())), mesh_folder, out);
    });
  } catch (const InputError&) {
    // Not there, or not a file: the importer reads nothing from it.
  }
}

// Every string value of a "uri" member: a glTF's buffers and images (RFC 8259 text; in a .glb,
// the JSON chunk at its start). Data URIs name no file.
void scan_uris(std::string_view line, const fs::path& folder, std::vector<std::string>& out) {
  for (size_t at = 0; (at = line.find("\"uri\"", at)) != std::string_view::npos;) {
    at += 5;
    size_t i = at;
    while (i < line.size() && (is_space(line[i]) || line[i] == ':')) ++i;
    if (i >= line.size() || line[i] != '"') continue;
    const size_t end = line.find('"', i + 1);
    if (end == std::string_view::npos) return;
    const std::string_view uri = line.substr(i + 1, end - i - 1);
    if (uri.substr(0, 5) != "data:" && !uri.empty()) out.push_back(resolved(folder, uri));
    at = end;
  }
}

}  // namespace

std::vector<std::string> files_named_by_mesh(const std::string& mesh_path) {
  std::vector<std::string> out;
  std::string ext = fs::path(mesh_path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ply") return out;  // PLY names no other file (scene/ply_reader.hpp)
  const fs::path folder = fs::path(mesh_path).parent_path();
  std::vector<std::string> libraries;
  try {
    const InputFile file(mesh_path, "a mesh file", limits::kMaxMeshFileBytes);
    for_each_line(file, file.size(), [&](std::string_view line) {
      std::string_view rest;
      if (after_keyword(trimmed(line), "mtllib", &rest)) {
        add_names(rest, folder, libraries);
      } else {
        scan_uris(line, folder, out);
      }
    });
  } catch (const InputError&) {
    return out;  // the import reports it
  }
  for (const auto& library : libraries) {
    out.push_back(library);
    scan_material_library(library, folder, out);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace raystep
