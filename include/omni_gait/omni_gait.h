// omni_gait: the whole header-only gait engine (Missura and Behnke 2013), one include.
//   Control Interface (20)-(25)  control_interface.h, phase.h
//   Motion Pattern (10)-(19)     motion_pattern.h
//   Leg Interface (1)-(9)        leg_interface.h      Arm Interface  arm_interface.h
//   Configuration (Table I)      config.h, config_validation.h
//   Limits and no-jump bound     joint_limits.h, joint_speed_bound.h
//   Start and stop               start_stop.h (beyond the paper: Cs0-Cs2)
//   The engine: step(dt, input)  engine.h
//   Balance feedback (optional)  feedback.h: fused_angles.h, limit_cycle_reference.h,
//                                feedback_channel.h, feedback_config.h, feedback_correction.h
#pragma once

#include "omni_gait/arm_interface.h"
#include "omni_gait/config.h"
#include "omni_gait/config_validation.h"
#include "omni_gait/control_interface.h"
#include "omni_gait/engine.h"
#include "omni_gait/feedback.h"
#include "omni_gait/feedback_channel.h"
#include "omni_gait/feedback_config.h"
#include "omni_gait/feedback_correction.h"
#include "omni_gait/fused_angles.h"
#include "omni_gait/joint_limits.h"
#include "omni_gait/joint_speed_bound.h"
#include "omni_gait/leg_interface.h"
#include "omni_gait/limit_cycle_reference.h"
#include "omni_gait/motion_pattern.h"
#include "omni_gait/phase.h"
#include "omni_gait/start_stop.h"
