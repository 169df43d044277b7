#include "robots/mesh_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

namespace swarmsim::robots {
namespace {

namespace fs = std::filesystem;

// One triangle, (0 0 0) (X 0 0) (0 1 0), as an ASCII STL.
void writeTriangle(const fs::path& path, const std::string& x) {
  std::ofstream(path) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex " << x
                      << " 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
}

class MeshCache : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }

  std::shared_ptr<const Mesh> load() {
    auto mesh = loadMesh(file_, Vec3(1, 1, 1), SourceLocation{"robot.urdf", 3, 5, {}});
    EXPECT_TRUE(mesh.ok()) << formatAll(mesh.errors());
    return mesh.ok() ? *mesh : nullptr;
  }
  static float x(const Mesh& mesh) {
    float out = 0;
    for (const auto& v : mesh.vertices) out = std::max(out, v.x());
    return out;
  }

  const fs::path dir_ =
      fs::temp_directory_path() / ("swarmsim_mesh_cache_" + std::to_string(getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  const fs::path file_ = dir_ / "triangle.stl";
};

TEST_F(MeshCache, AnUnchangedFileIsReadOnce) {
  writeTriangle(file_, "1");
  const auto first = load();
  EXPECT_EQ(load(), first);
}

TEST_F(MeshCache, AFileTouchedIsReadAgain) {
  writeTriangle(file_, "1");
  const auto first = load();
  fs::last_write_time(file_, fs::last_write_time(file_) + std::chrono::seconds(1));
  const auto touched = load();
  ASSERT_NE(touched, nullptr);
  EXPECT_NE(touched, first);
  EXPECT_EQ(x(*touched), 1.0f);
}

TEST_F(MeshCache, AFileOfTheSameSizeAndTimeWithOtherContentIsReadAgain) {
  writeTriangle(file_, "1");
  const fs::file_time_type written = fs::last_write_time(file_);
  const auto first = load();
  writeTriangle(file_, "2");
  fs::last_write_time(file_, written);
  const auto rewritten = load();
  ASSERT_NE(rewritten, nullptr);
  EXPECT_EQ(x(*rewritten), 2.0f);
  EXPECT_EQ(x(*first), 1.0f) << "what was loaded before keeps its mesh";
}

TEST_F(MeshCache, AFileThatCannotBeReadAnyMoreIsAnErrorAtItsElement) {
  writeTriangle(file_, "1");
  ASSERT_NE(load(), nullptr);
  fs::remove(file_);
  const auto gone = loadMesh(file_, Vec3(1, 1, 1), SourceLocation{"robot.urdf", 3, 5, {}});
  ASSERT_FALSE(gone.ok());
  EXPECT_EQ(gone.errors().front().where.line, 3);
  EXPECT_TRUE(gone.errors().front().message.starts_with("cannot load mesh " + file_.string()))
      << gone.errors().front().message;
}

}  // namespace
}  // namespace swarmsim::robots
