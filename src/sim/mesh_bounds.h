// The bounding box of a URDF collision mesh, read with assimp: how the simulator collides a link
// that collides only as a mesh (urdf_world.cpp; ODE's trimesh collisions are not used), and what
// check_robot reports for it. No ROS: a package:// name is found through ROS_PACKAGE_PATH, else
// `rospack find` (as src/share_dir.h finds omni_gait).
#pragma once

#include <Eigen/Core>
#include <string>

namespace omni_gait {
namespace sim {

/// An axis-aligned box in a mesh's own frame [m].
struct MeshBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d size() const { return max - min; }            ///< edges [m]
  Eigen::Vector3d centre() const { return 0.5 * (min + max); }  ///< [m]
};

/// The file a URDF mesh file name means: package://PKG/PATH (PKG's folder from ROS_PACKAGE_PATH:
/// an entry that is PKG or holds PKG/package.xml; else `rospack find PKG`), file:///ABSOLUTE, an
/// absolute path, or a path relative to `urdf_dir` (the URDF file's folder; "" when not known, as
/// for robot_description: then a relative name is an error). "" with a one-line `*error` saying why.
std::string resolveMeshFile(const std::string& filename, const std::string& urdf_dir, std::string* error);

/// The folder of a file path, for resolveMeshFile()'s `urdf_dir`: "." for a bare file name.
std::string fileFolder(const std::string& path);

/// Reads the mesh `filename` (a URDF mesh file name, resolveMeshFile()) with assimp, without
/// post-processing, and gives the axis-aligned box of all its vertices in the mesh's own frame:
/// each vertex through its node's transforms in the scene graph, then times `scale` (the URDF's,
/// per axis) [m]. False with a one-line `*error` giving the reason (no such file, not a mesh assimp
/// reads, no vertices, a box thinner than kMinMeshEdge); the caller names the link and the file.
bool meshBounds(const std::string& filename, const Eigen::Vector3d& scale, const std::string& urdf_dir,
                MeshBox* out, std::string* error);

/// A bounding box edge below this is degenerate (a flat or empty mesh) [m].
inline constexpr double kMinMeshEdge = 1e-6;

/// "mesh FILE collides as its bounding box X x Y x Z m": what the simulator makes of a mesh of a
/// link that collides only as meshes (the edges to the millimetre).
std::string meshBoxText(const std::string& filename, const MeshBox& box);

/// What to write in the URDF for a link that collides only as a mesh the simulator cannot read.
inline constexpr const char* kMeshOnlyAdvice =
    "add a <collision> with a <box size=\"x y z\"/> (or a sphere or cylinder) around it to that link in the "
    "URDF (the simulator takes box, sphere and cylinder collisions, and a mesh it can read as its bounding box)";

}  // namespace sim
}  // namespace omni_gait
