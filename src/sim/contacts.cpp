#include "contacts.h"

#include <algorithm>
#include <cmath>

namespace omni_gait {
namespace sim {

Contacts::Contacts(dWorldID world, const ContactParams& p)
    : world_(world), group_(dJointGroupCreate(0)), params_(p) {
  params_.max_contacts = std::clamp(params_.max_contacts, 1, 64);
  buffer_.resize(params_.max_contacts);
  anchors_.reserve(kMaxAnchors);
  next_anchors_.reserve(kMaxAnchors);
  feedback_.resize(kMaxAnchors);
  body_forces_.reserve(kMaxAnchors);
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
  // The last step's contact forces, before their joints go, summed per body.
  body_forces_.clear();
  for (std::size_t k = 0; k < anchors_.size(); ++k) {
    BodyForce* bf = nullptr;
    for (BodyForce& b : body_forces_)
      if (b.body == anchors_[k].body) bf = &b;
    if (!bf) {
      if (body_forces_.size() == body_forces_.capacity()) continue;
      body_forces_.push_back(BodyForce{anchors_[k].body, {0, 0, 0}});
      bf = &body_forces_.back();
    }
    for (int i = 0; i < 3; ++i) bf->force[i] += feedback_[k].f1[i];
  }
  dJointGroupEmpty(group_);
  count_ = 0;
  next_anchors_.clear();
  dSpaceCollide(space, this, &Contacts::nearCallback);
  anchors_.swap(next_anchors_);
}

void Contacts::anchor(dContact* c, dBodyID rb, bool robot_is_first) {
  const dReal* p = c->geom.pos;
  const dReal* n = c->geom.normal;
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
  for (int i = 0; i < 3; ++i) {
    next.local[i] = found ? found->local[i] : local[i];
    next.world[i] = found ? found->world[i] : p[i];
  }
  // Slip of the anchored body point from where it touched, in the contact plane [m].
  dVector3 now;
  dBodyGetRelPointPos(rb, next.local[0], next.local[1], next.local[2], now);
  double s[3] = {now[0] - next.world[0], now[1] - next.world[1], now[2] - next.world[2]};
  const double sn = s[0] * n[0] + s[1] * n[1] + s[2] * n[2];
  for (int i = 0; i < 3; ++i) s[i] -= sn * n[i];
  double slip = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  if (slip > params_.anchor_max_slip) {
    // Real slip: the anchor follows it, keeping only the elastic part (anchor_max_slip).
    const double k = (slip - params_.anchor_max_slip) / slip;
    for (int i = 0; i < 3; ++i) {
      next.world[i] += k * s[i];
      s[i] -= k * s[i];
    }
    slip = params_.anchor_max_slip;
  }
  // Isotropic friction: the first friction direction of ODE's pyramid follows the slip (or the
  // sliding velocity), so that the force opposing the motion is limited by mu N in every
  // direction (with world-fixed axes a diagonal slide would meet sqrt(2) mu N).
  // First friction direction: the sliding velocity while the contact slides; while it sticks,
  // the body's total friction force of the last step (the load it holds against); for a new
  // contact its slip; else any tangent.
  dVector3 t1 = {0, 0, 0, 0};
  dVector3 v;
  dBodyGetPointVel(rb, p[0], p[1], p[2], v);
  const double vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
  for (int i = 0; i < 3; ++i) t1[i] = v[i] - vn * n[i];
  const double vt = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  double ft = 0.0;
  if (!(vt > kSlideSpeed)) {
    for (const BodyForce& bf : body_forces_) {
      if (bf.body != rb) continue;
      const double fn = bf.force[0] * n[0] + bf.force[1] * n[1] + bf.force[2] * n[2];
      for (int i = 0; i < 3; ++i) t1[i] = bf.force[i] - fn * n[i];
      ft = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
      break;
    }
  }
  if (vt > kSlideSpeed) {
    for (int i = 0; i < 3; ++i) t1[i] /= vt;
  } else if (ft > 1e-6) {
    for (int i = 0; i < 3; ++i) t1[i] /= ft;
  } else if (slip > 1e-7) {
    for (int i = 0; i < 3; ++i) t1[i] = s[i] / slip;
  } else {  // any tangent (n x world x, or n x world y)
    t1[0] = 0;
    t1[1] = n[2];
    t1[2] = -n[1];
    if (t1[1] * t1[1] + t1[2] * t1[2] < 0.1) {
      t1[0] = -n[2];
      t1[1] = 0;
      t1[2] = n[0];
    }
    dNormalize3(t1);
  }
  dVector3 t2;
  dCalcVectorCross3(t2, n, t1);
  c->surface.mode |= dContactFDir1;
  for (int i = 0; i < 3; ++i) c->fdir1[i] = t1[i];
  c->fdir1[3] = 0;
  if (vt > kSlideSpeed) {
    // Sliding: Coulomb's friction is mu N against the sliding velocity and nothing across it.
    c->surface.mode |= dContactMu2;
    c->surface.mu2 = 0.0;
  }
  if (params_.anchor_erp > 0.0) {
    // Static friction anchor: ask the friction rows for the velocity that removes anchor_erp of
    // the (at most anchor_max_slip) elastic slip per step, within the friction cone.
    const double k = params_.anchor_erp / params_.dt * (robot_is_first ? -1.0 : 1.0);
    c->surface.mode |= dContactMotion1 | dContactMotion2;
    c->surface.motion1 = k * (s[0] * t1[0] + s[1] * t1[1] + s[2] * t1[2]);
    c->surface.motion2 = k * (s[0] * t2[0] + s[1] * t2[1] + s[2] * t2[2]);
  }
  if (static_cast<int>(next_anchors_.size()) < kMaxAnchors) next_anchors_.push_back(next);
}

void Contacts::watch(dJointID contact) {
  // The anchor just added belongs to this contact joint: its force is read in the next update.
  if (next_anchors_.empty() || next_anchors_.size() > feedback_.size()) return;
  dJointFeedback& f = feedback_[next_anchors_.size() - 1];
  for (int i = 0; i < 3; ++i) f.f1[i] = 0.0;
  dJointSetFeedback(contact, &f);
}

void Contacts::nearCallback(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<Contacts*>(data);
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (ba && bb && dAreConnected(ba, bb)) return;  // neighbours in the chain never touch
  const int n = dCollide(a, b, self->params_.max_contacts, &self->buffer_[0].geom, sizeof(dContact));
  const bool with_world = (ba != nullptr) != (bb != nullptr);
  const bool anchored = with_world;  // anchors and the friction direction: robot on the world
  const unsigned base_mode =
      self->buffer_[0].surface.mode & ~(dContactFDir1 | dContactMotion1 | dContactMotion2 | dContactMu2);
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
    const std::size_t anchors_before = self->next_anchors_.size();
    if (anchored) self->anchor(ct, b1, true);
    dJointID c = dJointCreateContact(self->world_, self->group_, ct);
    dJointAttach(c, b1, b2);
    if (anchored && self->next_anchors_.size() > anchors_before) self->watch(c);
  }
  self->count_ += n;
}

}  // namespace sim
}  // namespace omni_gait
