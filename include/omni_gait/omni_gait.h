// omni_gait: the whole header-only gait engine (Missura and Behnke 2013), one include.
//   Control Interface (20)-(25)  control_interface.h, phase.h
//   Motion Pattern (10)-(19)     motion_pattern.h
//   Leg Interface (1)-(9)        leg_interface.h      Arm Interface  arm_interface.h
//   Configuration (Table I)      config.h, config_validation.h
//   Limits and no-jump bound     joint_limits.h, joint_speed_bound.h
//   The engine: step(dt, input)  engine.h
#pragma once

#include "omni_gait/arm_interface.h"
#include "omni_gait/config.h"
#include "omni_gait/config_validation.h"
#include "omni_gait/control_interface.h"
#include "omni_gait/engine.h"
#include "omni_gait/joint_limits.h"
#include "omni_gait/joint_speed_bound.h"
#include "omni_gait/leg_interface.h"
#include "omni_gait/motion_pattern.h"
#include "omni_gait/phase.h"
