#include "core/mesh_export.h"

#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <map>
#include <random>
#include <string>

#include "core/error.h"

namespace diffloc {
namespace {

std::string FormatFor(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::map<std::string, std::string> kFormats = {
      {".obj", "obj"}, {".ply", "plyb"}, {".stl", "stlb"}, {".glb", "glb2"}, {".gltf", "gltf2"}};
  auto it = kFormats.find(ext);
  if (it == kFormats.end())
    throw InputError(path.string() + ": cannot export a mesh as '" + ext +
                     "' (use .obj, .ply, .stl, .glb or .gltf)");
  return it->second;
}

// An aiScene owning its arrays (aiScene's destructor frees them with delete[]).
std::unique_ptr<aiScene> ToAssimp(const Mesh& mesh) {
  auto scene = std::make_unique<aiScene>();
  const std::size_t num_materials = std::max<std::size_t>(1, mesh.material_names.size());
  scene->mNumMaterials = static_cast<unsigned>(num_materials);
  scene->mMaterials = new aiMaterial*[num_materials];
  for (std::size_t m = 0; m < num_materials; ++m) {
    scene->mMaterials[m] = new aiMaterial();
    aiString name(m < mesh.material_names.size() ? mesh.material_names[m] : "default");
    scene->mMaterials[m]->AddProperty(&name, AI_MATKEY_NAME);
  }
  std::vector<std::vector<std::size_t>> by_material(num_materials);
  for (std::size_t t = 0; t < mesh.NumTriangles(); ++t)
    by_material[mesh.material.empty() ? 0 : mesh.material[t]].push_back(t);
  std::vector<aiMesh*> meshes;
  for (std::size_t m = 0; m < num_materials; ++m) {
    if (by_material[m].empty()) continue;
    auto* out = new aiMesh();
    out->mMaterialIndex = static_cast<unsigned>(m);
    out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    const auto& tris = by_material[m];
    out->mNumVertices = static_cast<unsigned>(3 * tris.size());
    out->mVertices = new aiVector3D[out->mNumVertices];
    out->mNormals = new aiVector3D[out->mNumVertices];
    out->mNumFaces = static_cast<unsigned>(tris.size());
    out->mFaces = new aiFace[out->mNumFaces];
    for (std::size_t i = 0; i < tris.size(); ++i) {
      aiFace& face = out->mFaces[i];
      face.mNumIndices = 3;
      face.mIndices = new unsigned[3];
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = mesh.Vertex(tris[i], k);
        const Vec3& n = mesh.normals[tris[i]];
        const unsigned index = static_cast<unsigned>(3 * i + k);
        out->mVertices[index] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()),
                                           static_cast<ai_real>(p.z()));
        out->mNormals[index] = aiVector3D(static_cast<ai_real>(n.x()), static_cast<ai_real>(n.y()),
                                          static_cast<ai_real>(n.z()));
        face.mIndices[k] = index;
      }
    }
    meshes.push_back(out);
  }
  scene->mNumMeshes = static_cast<unsigned>(meshes.size());
  scene->mMeshes = new aiMesh*[meshes.size()];
  scene->mRootNode = new aiNode("root");
  scene->mRootNode->mNumMeshes = scene->mNumMeshes;
  scene->mRootNode->mMeshes = new unsigned[meshes.size()];
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    scene->mMeshes[i] = meshes[i];
    scene->mRootNode->mMeshes[i] = static_cast<unsigned>(i);
  }
  return scene;
}

}  // namespace

void ExportMesh(const Mesh& mesh, const std::filesystem::path& path) {
  const std::string format = FormatFor(path);
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  std::random_device device;
  const std::filesystem::path tmp_dir =
      folder / (".diffloc-export-" + std::to_string(device() % 1000000u));
  std::error_code ec;
  // Like every other writer, into an existing folder only: a mistyped path is an error, not a
  // new tree of folders.
  if (!std::filesystem::is_directory(folder, ec))
    throw InputError(path.string() + ": cannot write to " + folder.string() + ": no such folder");
  std::filesystem::create_directory(tmp_dir, ec);
  if (ec)
    throw InputError(path.string() + ": cannot write to " + folder.string() + ": " + ec.message());
  try {
    const std::unique_ptr<aiScene> scene = ToAssimp(mesh);
    Assimp::Exporter exporter;
    const std::filesystem::path tmp_file = tmp_dir / path.filename();
    if (exporter.Export(scene.get(), format, tmp_file.string()) != AI_SUCCESS)
      throw InputError(path.string() + ": export failed: " + exporter.GetErrorString());
    for (const auto& entry : std::filesystem::directory_iterator(tmp_dir)) {
      std::filesystem::rename(entry.path(), folder / entry.path().filename(), ec);
      if (ec)
        throw InputError(path.string() + ": cannot move " + entry.path().filename().string() +
                         " into " + folder.string() + ": " + ec.message());
    }
    std::filesystem::remove_all(tmp_dir, ec);
  } catch (...) {
    std::filesystem::remove_all(tmp_dir, ec);
    throw;
  }
}

}  // namespace diffloc
