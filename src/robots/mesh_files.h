#pragma once
// The mesh files a robot model's <mesh> elements name: where each URI points,
// and the triangles assimp reads there.
#include <filesystem>
#include <memory>
#include <string>

#include "common/diagnostic.h"
#include "common/result.h"
#include "robots/robot_model.h"

namespace swarmsim::robots {

// The file a mesh URI names: a path relative to the URDF's directory,
// file:///absolute/path, or package://pkg/rest with `pkg` the nearest
// directory of that name beside the URDF's directory or one of its ancestors.
Result<std::filesystem::path> resolveMeshUri(const std::string& uri,
                                             const std::filesystem::path& urdf_dir,
                                             const SourceLocation& where);

// The triangles of the mesh file at `path`, times `scale`. Every model and
// run shares one copy of each file at each scale, read again once the file
// changes (its size, modification time or content): a long-lived process
// that reloads its models sees the meshes as they are now.
Result<std::shared_ptr<const Mesh>> loadMesh(const std::filesystem::path& path, const Vec3& scale,
                                             const SourceLocation& where);

}  // namespace swarmsim::robots
