#include "hybridyn/models.hpp"

#include <unistd.h>

#include <stdexcept>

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

const std::vector<ShippedModel>& shipped() {
  static const std::vector<ShippedModel> all = {
      {"3prs_rrp", prs3_rrp},       {"3prs_rrp_extended", prs3_rrp_extended},
      {"fourbar", fourbar},         {"fivebar", fivebar},
      {"delta", delta},             {"stewart_ups", stewart_ups},
      {"stewart_distances", stewart_distances},
      {"puma560", puma560},         {"pendulum", pendulum},
      {"fourbar_spring", fourbar_spring}, {"spring_mass", spring_mass},
  };
  return all;
}

const GeneratedModel* find_shipped(std::string_view name) {
  for (const auto& s : shipped())
    if (name == s.name) return &s.get();
  return nullptr;
}

std::string shipped_names() {
  std::string known;
  for (const auto& s : shipped()) known += (known.empty() ? "" : ", ") + std::string(s.name);
  return known;
}

ResolvedModel resolve(const std::string& name, const ModelFileOptions& options) {
  ResolvedModel r;
  if ((r.model = find_shipped(name))) return r;
  auto ends_with = [&](const char* suffix) {
    const std::string_view s(suffix);
    return name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  const bool looks_like_file = name.find('/') != std::string::npos || ends_with(".yaml") || ends_with(".yml") ||
                               ends_with(".urdf");
  if (!looks_like_file && access(name.c_str(), F_OK) != 0)
    throw std::invalid_argument("unknown model '" + name + "' (shipped: " + shipped_names() +
                                "; or the path of a model file)");
  const LoadedModel loaded = load_model_file(name, options);
  r.model = loaded.model;
  r.file = name;
  r.from_cache = loaded.from_cache;
  return r;
}
}  // namespace hybridyn::models
