#include "hybridyn/models.hpp"

#include "3prs_rrp/model.hpp"
#include "3prs_rrp_extended/model.hpp"
#include "delta/model.hpp"
#include "fivebar/model.hpp"
#include "fourbar/model.hpp"
#include "fourbar_spring/model.hpp"
#include "spring_mass/model.hpp"
#include "pendulum/model.hpp"
#include "puma560/model.hpp"
#include "stewart_ups/model.hpp"
#include "stewart_distances/model.hpp"

namespace hybridyn::models {
const GeneratedModel& prs3_rrp() { return hybridyn_3prs_rrp::model; }
const GeneratedModel& prs3_rrp_extended() { return hybridyn_3prs_rrp_extended::model; }
const GeneratedModel& fourbar() { return hybridyn_fourbar::model; }
const GeneratedModel& puma560() { return hybridyn_puma560::model; }
const GeneratedModel& pendulum() { return hybridyn_pendulum::model; }
const GeneratedModel& fivebar() { return hybridyn_fivebar::model; }
const GeneratedModel& delta() { return hybridyn_delta::model; }
const GeneratedModel& stewart_ups() { return hybridyn_stewart_ups::model; }
const GeneratedModel& fourbar_spring() { return hybridyn_fourbar_spring::model; }
const GeneratedModel& spring_mass() { return hybridyn_spring_mass::model; }
const GeneratedModel& stewart_distances() { return hybridyn_stewart_distances::model; }
}  // namespace hybridyn::models
