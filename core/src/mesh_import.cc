#include "cfplan/core/mesh_import.h"

#include <map>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "cfplan/core/error.h"

namespace cfplan {

// Stage 1: polygon files only (one polygon per face, no welding tolerance); the full
// triangle-merging import replaces this.
Polyhedron LoadPolyhedron(const std::string& path, const ImportParams& params) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  CFPLAN_THROW_UNLESS(scene != nullptr, path, ": cannot read mesh: ", importer.GetErrorString());
  std::vector<Eigen::Vector3d> points;
  std::map<std::array<double, 3>, int> index_of;
  std::vector<std::vector<std::vector<int>>> faces;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      std::vector<int> loop;
      for (unsigned k = 0; k < mesh->mFaces[f].mNumIndices; ++k) {
        const aiVector3D& v = mesh->mVertices[mesh->mFaces[f].mIndices[k]];
        const std::array<double, 3> key{params.scale * v.x, params.scale * v.y,
                                        params.scale * v.z};
        const auto [it, inserted] = index_of.emplace(key, static_cast<int>(points.size()));
        if (inserted) points.emplace_back(key[0], key[1], key[2]);
        loop.push_back(it->second);
      }
      faces.push_back({loop});
    }
  }
  return Polyhedron::FromPolygons(points, faces, path);
}

}  // namespace cfplan
