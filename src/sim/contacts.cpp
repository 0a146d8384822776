#include "contacts.h"

#include <algorithm>
#include <cmath>

namespace omni_gait_sim {

Contacts::Contacts(dWorldID world, const ContactParams& p)
    : world_(world), group_(dJointGroupCreate(0)), params_(p) {
  params_.max_contacts = std::clamp(params_.max_contacts, 1, 64);
  buffer_.resize(params_.max_contacts);
  anchors_.reserve(kMaxAnchors);
  next_anchors_.reserve(kMaxAnchors);
  for (dContact& c : buffer_) {
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM | (p.bounce > 0 ? dContactBounce : 0);
    c.surface.mu = p.mu;
    c.surface.soft_erp = p.soft_erp;
    c.surface.soft_cfm = p.soft_cfm;
    c.surface.bounce = p.bounce;
    c.surface.bounce_vel = 0.01;
  }
}

Contacts::~Contacts() { dJointGroupDestroy(group_); }

void Contacts::update(dSpaceID space) {
  dJointGroupEmpty(group_);
  count_ = 0;
  next_anchors_.clear();
  dSpaceCollide(space, this, &Contacts::nearCallback);
  anchors_.swap(next_anchors_);
}

void Contacts::anchor(dContact* c, dBodyID rb, bool robot_is_first) {
  const dReal* p = c->geom.pos;
  dVector3 local;
  dBodyGetPosRelPoint(rb, p[0], p[1], p[2], local);
  const Anchor* found = nullptr;
  for (const Anchor& a : anchors_) {
    if (a.body != rb) continue;
    const double d2 = (a.local[0] - local[0]) * (a.local[0] - local[0]) +
                      (a.local[1] - local[1]) * (a.local[1] - local[1]) +
                      (a.local[2] - local[2]) * (a.local[2] - local[2]);
    if (d2 < 1e-4) {  // same body point within 1 cm
      found = &a;
      break;
    }
  }
  Anchor next;
  next.body = rb;
  const dReal* n = c->geom.normal;
  // Tangent basis: t1 from the normal and the world x (or y) axis; ODE takes t2 = n x t1.
  dVector3 t1 = {0, n[2], -n[1], 0};  // n x (1, 0, 0)
  if (t1[1] * t1[1] + t1[2] * t1[2] < 0.1) {  // n nearly along x: use n x (0, 1, 0)
    t1[0] = -n[2];
    t1[1] = 0;
    t1[2] = n[0];
  }
  dNormalize3(t1);
  dVector3 t2;
  dCalcVectorCross3(t2, n, t1);
  if (found) {
    dVector3 now;  // where the anchored body point is now
    dBodyGetRelPointPos(rb, found->local[0], found->local[1], found->local[2], now);
    const double s[3] = {now[0] - found->world[0], now[1] - found->world[1], now[2] - found->world[2]};
    const double s1 = s[0] * t1[0] + s[1] * t1[1] + s[2] * t1[2];
    const double s2 = s[0] * t2[0] + s[1] * t2[1] + s[2] * t2[2];
    if (s1 * s1 + s2 * s2 < 0.005 * 0.005) {  // still sticking: keep the anchor and pull back
      const double k = params_.anchor_erp / params_.dt * (robot_is_first ? -1.0 : 1.0);
      c->surface.mode |= dContactFDir1 | dContactMotion1 | dContactMotion2;
      for (int i = 0; i < 3; ++i) c->fdir1[i] = t1[i];
      c->fdir1[3] = 0;
      c->surface.motion1 = k * s1;
      c->surface.motion2 = k * s2;
      for (int i = 0; i < 3; ++i) {
        next.local[i] = found->local[i];
        next.world[i] = found->world[i];
      }
      if (static_cast<int>(next_anchors_.size()) < kMaxAnchors) next_anchors_.push_back(next);
      return;
    }
  }
  for (int i = 0; i < 3; ++i) {
    next.local[i] = local[i];
    next.world[i] = p[i];
  }
  if (static_cast<int>(next_anchors_.size()) < kMaxAnchors) next_anchors_.push_back(next);
}

void Contacts::nearCallback(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<Contacts*>(data);
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (ba && bb && dAreConnected(ba, bb)) return;  // neighbours in the chain never touch
  const int n = dCollide(a, b, self->params_.max_contacts, &self->buffer_[0].geom, sizeof(dContact));
  const bool with_world = (ba != nullptr) != (bb != nullptr);
  const bool anchored = self->params_.anchor_erp > 0.0 && with_world;
  const unsigned base_mode = self->buffer_[0].surface.mode & ~(dContactFDir1 | dContactMotion1 | dContactMotion2);
  for (int i = 0; i < n; ++i) {
    dContact* ct = &self->buffer_[i];
    ct->surface.mode = base_mode;
    dBodyID b1 = ba, b2 = bb;
    if (with_world && !ba) {  // robot body first: the normal is flipped to match
      for (int k = 0; k < 3; ++k) ct->geom.normal[k] = -ct->geom.normal[k];
      std::swap(ct->geom.g1, ct->geom.g2);
      b1 = bb;
      b2 = nullptr;
    }
    if (anchored) self->anchor(ct, b1, true);
    dJointID c = dJointCreateContact(self->world_, self->group_, ct);
    dJointAttach(c, b1, b2);
  }
  self->count_ += n;
}

}  // namespace omni_gait_sim
