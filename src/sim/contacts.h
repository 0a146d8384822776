// Contact generation: collides the space and creates ODE contact joints with the configured
// surface (friction pyramid of dContactApprox1, soft ERP/CFM, no bounce by default).
//
// Static friction anchors: ODE's iterative solver leaves a small tangential velocity error at
// sticking contacts, so a standing foot creeps (about 0.5 mm/s at 20 iterations). Real static
// friction holds the point still, and a rubber sole gives elastically by a fraction of a
// millimetre before it slides. So each contact point of a robot body on the world is matched to
// the point where it first touched (its anchor, same body point within 1 cm); the friction rows
// then ask for the tangential velocity v_t = -anchor_erp * slip / dt that removes anchor_erp of
// the slip per step (contact surface motion, dContactMotion1/2). The slip counted is at most
// anchor_max_slip: a contact that really slides drags its anchor along, so after a slide the
// anchor pulls back at most that elastic part and never undoes the slide. The friction force
// stays bounded by mu times the normal force. anchor_erp = 0 turns the anchors off.
// Isotropic friction (Coulomb's cone, not ODE's pyramid on fixed axes): while a contact slides
// (above 1 mm/s) its first friction direction is the sliding velocity with mu and the second gets
// no friction, so the force is mu N against the motion; while it sticks, the first direction is
// the body's total friction force of the last step (the load it holds against), so that it starts
// to slide when that load exceeds mu N, in whatever direction. (A pyramid turned by theta against
// the motion resists with mu N (cos theta + sin theta), and per-contact force directions would
// turn with the internal forces between a body's contacts.)
// Real-time safe: buffers are allocated once; ODE's joint group reuses its arena.
#pragma once

#include <ode/ode.h>

#include <vector>

namespace omni_gait {
namespace sim {

/// Contact surface [see config/sim.yaml].
struct ContactParams {
  double mu = 1.0;           ///< Coulomb friction coefficient [1]
  double soft_erp = 0.2;     ///< contact error reduction [1]
  double soft_cfm = 1e-4;    ///< contact softness [m/N]
  double bounce = 0.0;       ///< restitution [1]
  int max_contacts = 4;      ///< most contact points per geom pair
  double anchor_erp = 0.2;   ///< fraction of a sticking contact's slip removed per step [1]
  double anchor_max_slip = 1e-4;  ///< elastic slip an anchor holds; beyond it the anchor follows [m]
  double dt = 0.001;         ///< physics step [s]
};

class Contacts {
 public:
  Contacts(dWorldID world, const ContactParams& p);
  ~Contacts();
  Contacts(const Contacts&) = delete;
  Contacts& operator=(const Contacts&) = delete;

  /// Removes last step's contact joints, collides `space` and creates this step's.
  void update(dSpaceID space);
  int count() const { return count_; }  ///< contact points of the last update

 private:
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  /// Sets the surface motion of contact c (robot body `rb`, world on the other side) from its anchor.
  void anchor(dContact* c, dBodyID rb, bool robot_is_first);  // robot_is_first: body1 of the joint
  /// Records the force of the contact joint of the anchor added last.
  void watch(dJointID contact);

  struct Anchor {
    dBodyID body;
    dVector3 local;  ///< the touching point in the body's frame [m]
    dVector3 world;  ///< where it touched the world [m]
  };
  struct BodyForce {
    dBodyID body;
    double force[3];  ///< sum of the body's contact forces in the last step, world frame [N]
  };
  std::vector<BodyForce> body_forces_;
  static constexpr int kMaxAnchors = 128;
  static constexpr double kSlideSpeed = 1e-3;  ///< a contact slides above this tangential speed [m/s]
  std::vector<Anchor> anchors_, next_anchors_;
  std::vector<dJointFeedback> feedback_;  ///< forces of the anchored contacts, by anchor index
  dWorldID world_;
  dJointGroupID group_;
  ContactParams params_;
  std::vector<dContact> buffer_;
  int count_ = 0;
};

}  // namespace sim
}  // namespace omni_gait
