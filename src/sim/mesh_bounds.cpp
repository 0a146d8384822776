#include "mesh_bounds.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace omni_gait {
namespace sim {
namespace {

bool isDir(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool isFile(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/// One line without its full stop: assimp's messages may hold line breaks.
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && (s.back() == ' ' || s.back() == '.')) s.pop_back();  // the line's own end
  return s;
}

/// A ROS package name as catkin allows (letters, digits, '_' and '-'): nothing a shell reads.
bool validPackageName(const std::string& p) {
  if (p.empty()) return false;
  for (char c : p)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

/// The folder of package `pkg`, "" when it is not found.
std::string packageDir(const std::string& pkg) {
  // ROS_PACKAGE_PATH, no ROS: an entry that is the package, or holds it (a workspace's src,
  // Debian's /usr/share).
  if (const char* rpp = std::getenv("ROS_PACKAGE_PATH")) {
    const std::string path = rpp;
    std::size_t from = 0;
    while (from <= path.size()) {
      std::size_t to = path.find(':', from);
      if (to == std::string::npos) to = path.size();
      std::string e = path.substr(from, to - from);
      from = to + 1;
      while (e.size() > 1 && e.back() == '/') e.pop_back();
      if (e.empty()) continue;
      if (e.substr(e.rfind('/') + 1) == pkg && isFile(e + "/package.xml")) return e;
      if (isFile(e + "/" + pkg + "/package.xml")) return e + "/" + pkg;
    }
  }
  // Deeper in ROS_PACKAGE_PATH: rospack (its crawl and cache), as src/share_dir.h.
  std::string out;
  if (FILE* p = popen(("rospack find " + pkg + " 2>/dev/null").c_str(), "r")) {
    char buf[4096];
    std::size_t k;
    while ((k = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
    const int status = pclose(p);
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && isDir(out)) return out;
  }
  return "";
}

void visit(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
           MeshBox* box, std::size_t* vertices) {
  const aiMatrix4x4 T = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    if (node.mMeshes[i] >= scene.mNumMeshes) continue;
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D w = T * mesh.mVertices[v];
      const Eigen::Vector3d p = Eigen::Vector3d(w.x, w.y, w.z).cwiseProduct(scale);
      box->min = box->min.cwiseMin(p);
      box->max = box->max.cwiseMax(p);
      ++*vertices;
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (node.mChildren[c]) visit(scene, *node.mChildren[c], T, scale, box, vertices);
}

}  // namespace

std::string resolveMeshFile(const std::string& filename, const std::string& urdf_dir, std::string* error) {
  const std::string pkg_scheme = "package://", file_scheme = "file://";
  if (filename.empty()) {
    *error = "the mesh has no file name";
    return "";
  }
  if (filename.compare(0, pkg_scheme.size(), pkg_scheme) == 0) {
    const std::string rest = filename.substr(pkg_scheme.size());
    const std::size_t slash = rest.find('/');
    const std::string pkg = rest.substr(0, slash);
    if (slash == std::string::npos || slash + 1 >= rest.size() || !validPackageName(pkg)) {
      *error = "not a package://PACKAGE/PATH name";
      return "";
    }
    const std::string dir = packageDir(pkg);
    if (dir.empty()) {
      *error = "no package '" + pkg + "' (not in ROS_PACKAGE_PATH, and `rospack find " + pkg +
               "` fails: source its workspace's setup.bash)";
      return "";
    }
    return dir + rest.substr(slash);
  }
  if (filename.compare(0, file_scheme.size(), file_scheme) == 0) {
    const std::string path = filename.substr(file_scheme.size());
    if (path.empty() || path[0] != '/') {
      *error = "a file:// name needs an absolute path (file:///PATH)";
      return "";
    }
    return path;
  }
  if (filename.find("://") != std::string::npos) {
    *error = "only package://, file:// and plain paths are read";
    return "";
  }
  if (filename[0] == '/') return filename;
  if (urdf_dir.empty()) {
    *error = "a relative name needs the URDF file's folder, which is not known here (robot_description): "
             "write package://PACKAGE/PATH or file:///ABSOLUTE/PATH";
    return "";
  }
  return urdf_dir + "/" + filename;
}

std::string fileFolder(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

bool meshBounds(const std::string& filename, const Eigen::Vector3d& scale, const std::string& urdf_dir,
                MeshBox* out, std::string* error) {
  const std::string path = resolveMeshFile(filename, urdf_dir, error);
  if (path.empty()) return false;
  if (!isFile(path)) {
    *error = (isDir(path) ? "a folder, not a file: " : "no such file: ") + path;
    return false;
  }
  if (access(path.c_str(), R_OK) != 0) {
    *error = "cannot read " + path + " (permissions)";
    return false;
  }
  if (!(scale.array().isFinite().all())) {
    *error = "its scale is not finite";
    return false;
  }
  Assimp::Importer importer;  // no logger: assimp prints nothing
  // A Collada file's up axis is not turned into assimp's +y: a URDF mesh is drawn in its link's
  // frame as it stands (its unit, <unit meter=...>, is applied: a node transform).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // No post-processing: the vertices as the file has them (a box needs no normals, faces, merging).
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene || !scene->mRootNode) {
    *error = "assimp cannot read " + path + " as a mesh (" + oneLine(importer.GetErrorString()) + ")";
    return false;
  }
  MeshBox box;
  box.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  std::size_t vertices = 0;
  visit(*scene, *scene->mRootNode, aiMatrix4x4(), scale, &box, &vertices);
  if (vertices == 0) {
    *error = path + " has no vertices";
    return false;
  }
  const Eigen::Vector3d e = box.size();
  if (!(box.min.array().isFinite().all() && box.max.array().isFinite().all()) || !(e.minCoeff() >= kMinMeshEdge)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " (%.6g x %.6g x %.6g m with its scale)", e.x(), e.y(), e.z());
    *error = "the bounding box of " + path + " is degenerate" + buf;
    return false;
  }
  *out = box;
  return true;
}

std::string meshBoxText(const std::string& filename, const MeshBox& box) {
  const Eigen::Vector3d e = box.size();
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.3f x %.3f x %.3f m", e.x(), e.y(), e.z());
  return "mesh " + filename + " collides as its bounding box " + buf;
}

}  // namespace sim
}  // namespace omni_gait
