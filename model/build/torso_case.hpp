// The torso in a case: `add_torso` meshes the torso (or finds it in the cache) and adds to the
// case being read, before the case's own parts:
// - one material per tissue, from seed 001 Table 1 (materials_seed_tables.md), unless the case
//   already defines a material of that name (a case overrides a default by defining it);
// - one part per torso part (the groups of the cached mesh, sharing its nodes: bonded);
// - with support = "held", a fix of the held lower spine ("spine_held"); with "free", no fix
//   and the rest of the body as added masses "body_above" and "body_below" on the window's top
//   and bottom cuts (a free body, as the PMHS of the impact tests);
// - a frictionless contact between the liver and each part its boundary touches (seed 001: the
//   liver slides on the organ lumps, the ribs and the soft tissue).
#pragma once

#include "model/anatomy/torso_cache.hpp"
#include "model/data/case.hpp"

namespace blunt {

// The material each torso part takes by default ("rib_R6_cortical" -> "rib_cortical").
std::string torso_material_of(const std::string& part);

// The seed 001 Table 1 materials, by name (rib_cortical, rib_trabecular, costal_cartilage,
// sternum, vertebra, liver, thoracic_organs, abdominal_organs, soft_tissue).
std::vector<MaterialCase> torso_default_materials();

// Throws InputError at t.where for an unknown resolution, missing anatomy files or a cache
// folder that cannot be written.
TorsoCacheEntry add_torso(const TorsoCase& t, Case& c);

} // namespace blunt
