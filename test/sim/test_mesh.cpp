// Mesh-only collisions (mesh_bounds.h, PhysicsModel::fromUrdf): a link that collides only as meshes
// collides as their bounding boxes (STL, OBJ, Collada with a node transform; relative, file:// and
// package:// names; scale; the collision's origin), an unreadable mesh (missing, garbage, flat,
// empty, an unknown package, a relative name without a folder) is one line naming the link, the
// file and the reason, a mesh beside a box is ignored, and the project's robots load as before.
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "mesh_bounds.h"
#include "sim_fixture.h"

namespace omni_gait {
namespace sim {
namespace {

namespace rb = omni_gait::robot;

/// x in [-0.05, 0.15], y in [-0.03, 0.03], z in [0, 0.02] [m].
const char* kFootStl =
    "solid foot\n"
    "facet normal 0 0 1\n outer loop\n  vertex -0.05 -0.03 0\n  vertex 0.15 -0.03 0\n  vertex 0.15 0.03 0.02\n"
    " endloop\nendfacet\n"
    "facet normal 0 0 1\n outer loop\n  vertex -0.05 -0.03 0\n  vertex 0.15 0.03 0.02\n  vertex -0.05 0.03 0.02\n"
    " endloop\nendfacet\n"
    "endsolid foot\n";

/// The same corners as kFootStl.
const char* kFootObj =
    "o foot\nv -0.05 -0.03 0\nv 0.15 -0.03 0\nv 0.15 0.03 0.02\nv -0.05 0.03 0.02\nf 1 2 3\nf 1 3 4\n";

/// One triangle spanning [0, 0.1] x [0, 0.04] x [0, 0.02] in a node translated by (1, 2, 3) and a
/// unit of 0.5 m (both node transforms), Z_UP (not turned).
const char* kTriangleDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="half" meter="0.5"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 0.1 0 0 0 0.04 0.02</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="n"><translate>1 2 3</translate><instance_geometry url="#g"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";

/// A fresh temporary folder with meshes/foot.stl, meshes/foot.obj, meshes/tri.dae, and a package
/// meshpkg (package.xml, meshes/foot.stl) for package:// names.
struct MeshDir {
  std::string dir;
  MeshDir() {
    char d[] = "/tmp/omni_gait_mesh_XXXXXX";
    EXPECT_TRUE(mkdtemp(d));
    dir = d;
    mkdir((dir + "/meshes").c_str(), 0755);
    mkdir((dir + "/meshpkg").c_str(), 0755);
    mkdir((dir + "/meshpkg/meshes").c_str(), 0755);
    write("meshes/foot.stl", kFootStl);
    write("meshes/foot.obj", kFootObj);
    write("meshes/tri.dae", kTriangleDae);
    write("meshpkg/package.xml", "<package format=\"3\"><name>meshpkg</name></package>\n");
    write("meshpkg/meshes/foot.stl", kFootStl);
  }
  ~MeshDir() { std::system(("rm -rf '" + dir + "'").c_str()); }
  void write(const std::string& rel, const std::string& text) const { std::ofstream(dir + "/" + rel) << text; }
};

const std::string kLeftFootBox =
    "<collision><origin xyz=\"0 0.015 -0.029\" rpy=\"0 0 0\"/><geometry><box size=\"0.208 0.132 0.02\"/></geometry></collision>";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// The project's URDF with the left foot colliding as `collision` instead of its box.
std::string leftFoot(const std::string& collision) {
  return replaced(readFile(sourcePath("urdf/omni_gait.urdf")), kLeftFootBox, collision);
}

/// A mesh collision at a non-trivial origin (yaw pi/2) with scale (2, 1, 0.5).
std::string meshCollision(const std::string& filename) {
  return "<collision><origin xyz=\"0.01 0.02 -0.03\" rpy=\"0 0 1.5707963267948966\"/><geometry><mesh filename=\"" +
         filename + "\" scale=\"2 1 0.5\"/></geometry></collision>";
}

/// Expects the left foot's one shape to be kFootStl's box through meshCollision(): by hand, the
/// scaled box is x [-0.1, 0.3], y [-0.03, 0.03], z [0, 0.01] (edges 0.4, 0.06, 0.01, centre
/// (0.1, 0, 0.005)); yaw pi/2 takes the centre to (0, 0.1, 0.005), plus the origin (0.01, 0.12, -0.025).
void expectFootBox(const PhysicsModel& m) {
  const Link& foot = m.links[m.linkIndex("left_foot")];
  ASSERT_EQ(m.bodies[foot.body].root_link, m.linkIndex("left_foot"));  // its own body: in_body = identity
  const std::vector<Shape>& shapes = m.bodies[foot.body].shapes;
  ASSERT_EQ(shapes.size(), 1u);
  EXPECT_EQ(shapes[0].type, Shape::kBox);
  const double tol = 1e-7;  // the files' floats
  EXPECT_NEAR(shapes[0].dims.x(), 0.4, tol);
  EXPECT_NEAR(shapes[0].dims.y(), 0.06, tol);
  EXPECT_NEAR(shapes[0].dims.z(), 0.01, tol);
  EXPECT_LT((shapes[0].pose.translation() - Eigen::Vector3d(0.01, 0.12, -0.025)).norm(), tol)
      << shapes[0].pose.translation().transpose();
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((shapes[0].pose.linear() - yaw).norm(), 1e-12);
}

TEST(MeshCollision, MeshOnlyFootCollidesAsItsBoundingBox) {
  MeshDir d;
  PhysicsModel m;
  std::string error;
  ASSERT_TRUE(PhysicsModel::fromUrdf(leftFoot(meshCollision("meshes/foot.stl")), &m, &error, d.dir)) << error;
  expectFootBox(m);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_EQ(m.notes[0], "link left_foot: mesh meshes/foot.stl collides as its bounding box 0.400 x 0.060 x 0.010 m");
  // The other bodies as in the project's robot.
  PhysicsModel plain;
  ASSERT_TRUE(PhysicsModel::fromUrdf(readFile(sourcePath("urdf/omni_gait.urdf")), &plain, &error)) << error;
  ASSERT_EQ(m.bodies.size(), plain.bodies.size());
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    if (m.bodies[b].name == "left_foot") continue;
    EXPECT_EQ(m.bodies[b].shapes.size(), plain.bodies[b].shapes.size()) << m.bodies[b].name;
  }
}

TEST(MeshCollision, FileAndPackageNamesAndObjReadTheSameBox) {
  MeshDir d;
  PhysicsModel m;
  std::string error;
  ASSERT_TRUE(PhysicsModel::fromUrdf(leftFoot(meshCollision("file://" + d.dir + "/meshes/foot.stl")), &m, &error))
      << error;
  expectFootBox(m);
  ASSERT_TRUE(PhysicsModel::fromUrdf(leftFoot(meshCollision(d.dir + "/meshes/foot.obj")), &m, &error)) << error;
  expectFootBox(m);
  // package://: the package through ROS_PACKAGE_PATH (an entry holding it), no ROS.
  const char* old = std::getenv("ROS_PACKAGE_PATH");
  const std::string saved = old ? old : "";
  setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + d.dir).c_str(), 1);
  const bool ok = PhysicsModel::fromUrdf(leftFoot(meshCollision("package://meshpkg/meshes/foot.stl")), &m, &error);
  if (old) setenv("ROS_PACKAGE_PATH", saved.c_str(), 1);
  else unsetenv("ROS_PACKAGE_PATH");
  ASSERT_TRUE(ok) << error;
  expectFootBox(m);
  EXPECT_EQ(m.notes.at(0), "link left_foot: mesh package://meshpkg/meshes/foot.stl collides as its bounding box "
                           "0.400 x 0.060 x 0.010 m");
}

TEST(MeshCollision, ColladaNodeTransformsAndUnitAreApplied) {
  MeshDir d;
  MeshBox box;
  std::string error;
  // Node (1, 2, 3) and unit 0.5 m: x [0.5, 0.55], y [1, 1.02], z [1.5, 1.51]; then scale (2, 1, 1).
  ASSERT_TRUE(meshBounds("meshes/tri.dae", Eigen::Vector3d(2, 1, 1), d.dir, &box, &error)) << error;
  EXPECT_LT((box.min - Eigen::Vector3d(1.0, 1.0, 1.5)).norm(), 1e-6) << box.min.transpose();
  EXPECT_LT((box.max - Eigen::Vector3d(1.1, 1.02, 1.51)).norm(), 1e-6) << box.max.transpose();
}

/// fromUrdf()'s error for the left foot colliding as `collision` (with `urdf_dir`).
std::string footError(const std::string& collision, const std::string& urdf_dir) {
  PhysicsModel m;
  std::string error;
  EXPECT_FALSE(PhysicsModel::fromUrdf(leftFoot(collision), &m, &error, urdf_dir));
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_NE(error.find("; add a <collision> with a <box size=\"x y z\"/>"), std::string::npos) << error;
  return error;
}

TEST(MeshCollision, UnreadableMeshIsOneLineNamingTheLinkTheFileAndTheReason) {
  MeshDir d;
  d.write("meshes/garbage.stl", "this is no mesh at all\n");
  d.write("meshes/flat.stl",
          "solid flat\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 0.1 0 0\n  vertex 0 0.1 0\n"
          " endloop\nendfacet\nendsolid flat\n");
  const std::string head = "link left_foot collides only as a mesh, and its mesh ";
  std::string e = footError(meshCollision("meshes/missing.stl"), d.dir);
  EXPECT_EQ(e.rfind(head + "meshes/missing.stl cannot be read: no such file: " + d.dir + "/meshes/missing.stl;", 0), 0u)
      << e;
  e = footError(meshCollision("meshes/garbage.stl"), d.dir);
  EXPECT_EQ(e.rfind(head + "meshes/garbage.stl cannot be read: assimp cannot read " + d.dir + "/meshes/garbage.stl", 0),
            0u)
      << e;
  e = footError(meshCollision("meshes/flat.stl"), d.dir);
  EXPECT_EQ(e.rfind(head + "meshes/flat.stl cannot be read: the bounding box of " + d.dir +
                        "/meshes/flat.stl is degenerate (0.2 x 0.1 x 0 m with its scale)", 0),
            0u)
      << e;
  d.write("meshes/empty.obj", "# no vertices\no empty\n");
  e = footError(meshCollision("meshes/empty.obj"), d.dir);
  EXPECT_EQ(e.rfind(head + "meshes/empty.obj cannot be read: " + d.dir + "/meshes/empty.obj has no vertices;", 0), 0u)
      << e;
  e = footError(meshCollision("package://no_such_package_here/foot.stl"), d.dir);
  EXPECT_NE(e.find("package://no_such_package_here/foot.stl cannot be read: no package 'no_such_package_here'"),
            std::string::npos)
      << e;
  // robot_description has no folder: a relative name cannot be found.
  e = footError(meshCollision("meshes/foot.stl"), "");
  EXPECT_NE(e.find("meshes/foot.stl cannot be read: a relative name needs the URDF file's folder"), std::string::npos) << e;
}

TEST(MeshCollision, MeshBesideABoxIsIgnored) {
  MeshDir d;
  PhysicsModel m, plain;
  std::string error;
  const std::string both = kLeftFootBox + meshCollision("meshes/foot.stl");
  ASSERT_TRUE(PhysicsModel::fromUrdf(leftFoot(both), &m, &error, d.dir)) << error;
  ASSERT_TRUE(PhysicsModel::fromUrdf(readFile(sourcePath("urdf/omni_gait.urdf")), &plain, &error)) << error;
  EXPECT_TRUE(m.notes.empty());
  const int b = m.links[m.linkIndex("left_foot")].body;
  ASSERT_EQ(m.bodies[b].shapes.size(), 1u);
  EXPECT_EQ(m.bodies[b].shapes[0].dims, plain.bodies[b].shapes[0].dims);
  EXPECT_TRUE(m.bodies[b].shapes[0].pose.isApprox(plain.bodies[b].shapes[0].pose, 0.0));
  // Even an unreadable mesh beside the box is no error: it is not read.
  ASSERT_TRUE(PhysicsModel::fromUrdf(leftFoot(kLeftFootBox + meshCollision("meshes/missing.stl")), &m, &error, d.dir))
      << error;
}

TEST(MeshCollision, ProjectRobotsLoadAsBefore) {
  // No meshes: every shape is the URDF's primitive, to the bit, posed by its link and origin (the
  // robot layer's independent reading of the collisions), and nothing is noted.
  for (const char* urdf : {"urdf/omni_gait.urdf", "urdf/kidsize.urdf"}) {
    const std::string xml = readFile(sourcePath(urdf));
    PhysicsModel m;
    std::string error;
    ASSERT_TRUE(PhysicsModel::fromUrdf(xml, &m, &error, sourcePath("urdf"))) << error;
    EXPECT_TRUE(m.notes.empty()) << urdf;
    const std::vector<rb::CollisionShape> want = rb::collisionShapes(xml, &error);
    std::size_t n = 0;
    for (const Body& b : m.bodies) n += b.shapes.size();
    EXPECT_EQ(n, want.size()) << urdf;
    for (const rb::CollisionShape& c : want) {
      ASSERT_NE(c.kind, rb::CollisionShape::kMesh) << urdf;
      const Link& l = m.links[m.linkIndex(c.link)];
      const Eigen::Isometry3d pose = l.in_body * c.origin;
      bool found = false;
      for (const Shape& s : m.bodies[l.body].shapes)
        found |= static_cast<int>(s.type) == static_cast<int>(c.kind) && s.dims == c.size &&
                 s.pose.matrix() == pose.matrix();
      EXPECT_TRUE(found) << urdf << ": " << c.link;
    }
  }
}

TEST(MeshCollision, RobotWithMeshFeetStands) {
  // Both feet as meshes of their own boxes (0.208 x 0.132 x 0.02 m): the simulator stands on them.
  MeshDir d;
  d.write("meshes/sole.obj",
          "v -0.104 -0.066 -0.01\nv 0.104 -0.066 -0.01\nv 0.104 0.066 -0.01\nv -0.104 0.066 -0.01\n"
          "v -0.104 -0.066 0.01\nv 0.104 -0.066 0.01\nv 0.104 0.066 0.01\nv -0.104 0.066 0.01\n"
          "f 1 2 3\nf 1 3 4\nf 5 6 7\nf 5 7 8\n");
  std::string xml = leftFoot("<collision><origin xyz=\"0 0.015 -0.029\"/><geometry><mesh filename=\"meshes/sole.obj\"/>"
                             "</geometry></collision>");
  xml = replaced(xml,
                 "<collision><origin xyz=\"0 -0.015 -0.029\" rpy=\"0 0 0\"/><geometry><box size=\"0.208 0.132 0.02\"/>"
                 "</geometry></collision>",
                 "<collision><origin xyz=\"0 -0.015 -0.029\"/><geometry><mesh filename=\"meshes/sole.obj\"/></geometry>"
                 "</collision>");
  std::string error;
  auto s = Simulator::create(xml, projectSimConfig(), projectServoConfig(), &error, d.dir);
  ASSERT_TRUE(s) << error;
  ASSERT_EQ(s->model().notes.size(), 2u);
  EXPECT_EQ(s->model().notes[0].find("link left_foot: mesh meshes/sole.obj collides as its bounding box 0.208 x 0.132 x "
                                     "0.020 m"),
            0u)
      << s->model().notes[0];
  for (int j = 0; j < s->numJoints(); ++j) s->setTarget(j, s->startPositions()[j]);
  for (int i = 0; i < static_cast<int>(std::lround(2.0 / s->dt())); ++i) {
    ASSERT_EQ(s->step(), StepResult::kOk);
    ASSERT_FALSE(s->state().fallen) << "fell at t = " << s->state().time;
  }
  EXPECT_GT(s->state().contacts, 0);
}

}  // namespace
}  // namespace sim
}  // namespace omni_gait
