// The models shipped with the project (generated/ from models/).
#pragma once

#include "hybridyn_generated_model.hpp"

namespace hybridyn::models {

// The 3PRS-RRP hybrid robot of the paper (models/3prs_rrp.yaml).
const GeneratedModel& prs3_rrp();
// The same robot in the paper's extended formulation (eq. 62): the passive
// joint angles as 12 more coordinates, 18 constraints (models/3prs_rrp_extended.yaml).
const GeneratedModel& prs3_rrp_extended();
// A planar four-bar linkage (models/fourbar.yaml).
const GeneratedModel& fourbar();
// The PUMA 560 serial 6R arm, Armstrong-Khatib-Burdick link data (models/puma560.yaml).
const GeneratedModel& puma560();
// A planar double pendulum, base joint actuated, elbow passive (models/pendulum.yaml).
const GeneratedModel& pendulum();
// A planar five-bar linkage, both base joints actuated (models/fivebar.yaml).
const GeneratedModel& fivebar();
// Clavel's Delta robot, platform translating (models/delta.yaml).
const GeneratedModel& delta();
// A Gough-Stewart 6-UPS platform, legs as U-P chains closed by S joints (models/stewart_ups.yaml).
const GeneratedModel& stewart_ups();
// The same platform with massless legs, each a variable-length distance
// constraint |A_k P_k| = l_k (models/stewart_distances.yaml).
const GeneratedModel& stewart_distances();
// A planar four-bar with a spring-damper to the ground, a crank torque, a coupler
// force and a rocker torque as force elements (models/fourbar_spring.yaml).
const GeneratedModel& fourbar_spring();
// A mass on a linear spring-damper, the damped harmonic oscillator (models/spring_mass.yaml).
const GeneratedModel& spring_mass();

}  // namespace hybridyn::models
