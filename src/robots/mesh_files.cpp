#include "robots/mesh_files.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>

namespace swarmsim::robots {
namespace {

namespace fs = std::filesystem;

Result<std::shared_ptr<const Mesh>> importMesh(const fs::path& path, const Vec3& scale,
                                               const SourceLocation& where) {
  Assimp::Importer importer;
  // Normals dropped so that identical positions join: we keep positions only.
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_DropNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    return Diagnostic{where,
                      "cannot load mesh " + path.string() + ": " + importer.GetErrorString()};
  auto mesh = std::make_shared<Mesh>();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& part = *scene->mMeshes[m];
    const auto first = static_cast<std::uint32_t>(mesh->vertices.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      mesh->vertices.push_back((Vec3(p.x, p.y, p.z).cwiseProduct(scale)).cast<float>());
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f)
      if (part.mFaces[f].mNumIndices == 3)  // lines and points are not surfaces
        for (unsigned i = 0; i < 3; ++i)
          mesh->indices.push_back(first + part.mFaces[f].mIndices[i]);
  }
  if (mesh->indices.empty())
    return Diagnostic{where, "mesh " + path.string() + " has no triangles"};
  return std::shared_ptr<const Mesh>(std::move(mesh));
}

// A mesh file as it is on disk now. The content is compared too: a file
// rewritten within the clock's tick keeps its modification time.
struct FileState {
  std::uintmax_t size;
  fs::file_time_type modified;
  std::size_t content;  // hash of the bytes
  friend bool operator==(const FileState&, const FileState&) = default;
};

// Nothing when the file cannot be read (the import then says why).
std::optional<FileState> stateOf(const fs::path& path) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) return std::nullopt;
  const fs::file_time_type modified = fs::last_write_time(path, error);
  if (error) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return FileState{size, modified, std::hash<std::string>{}(bytes)};
}

}  // namespace

Result<fs::path> resolveMeshUri(const std::string& uri, const fs::path& urdf_dir,
                                const SourceLocation& where) {
  const std::string file_scheme = "file://", package_scheme = "package://";
  if (uri.starts_with(package_scheme)) {
    const std::string rest = uri.substr(package_scheme.size());
    const std::string package = rest.substr(0, rest.find('/'));
    const std::string inside = rest.size() > package.size() ? rest.substr(package.size() + 1) : "";
    for (fs::path dir = urdf_dir;; dir = dir.parent_path()) {
      // error_code: a path the system refuses (too long) is just not there.
      if (std::error_code ignored; fs::is_directory(dir / package, ignored))
        return (dir / package / inside).lexically_normal();
      if (dir == dir.parent_path()) break;
    }
    return Diagnostic{where, "mesh '" + uri + "': no directory '" + package + "' in " +
                                 urdf_dir.string() + " or any directory above it"};
  }
  std::string path = uri;
  if (uri.starts_with(file_scheme))
    path = uri.substr(file_scheme.size());
  else if (uri.find("://") != std::string::npos)
    return Diagnostic{
        where, "mesh '" + uri + "': unsupported URI scheme (use a path, file:// or package://)"};
  return (urdf_dir / path).lexically_normal();  // an absolute path replaces urdf_dir
}

// Shared because assimp's OBJ import alone costs about 40 ms.
Result<std::shared_ptr<const Mesh>> loadMesh(const fs::path& path, const Vec3& scale,
                                             const SourceLocation& where) {
  struct Cached {
    FileState state;  // of the file it was read from
    std::shared_ptr<const Mesh> mesh;
  };
  static std::mutex mutex;
  static std::map<std::tuple<std::string, double, double, double>, Cached> cache;
  const std::lock_guard lock(mutex);
  const auto key = std::make_tuple(path.string(), scale.x(), scale.y(), scale.z());
  // Read before the import: a file that changes while assimp reads it is
  // read again next time.
  const std::optional<FileState> state = stateOf(path);
  const auto it = cache.find(key);
  if (state && it != cache.end() && it->second.state == *state) return it->second.mesh;
  auto mesh = importMesh(path, scale, where);
  if (mesh && state) cache.insert_or_assign(key, Cached{*state, *mesh});
  return mesh;
}

}  // namespace swarmsim::robots
