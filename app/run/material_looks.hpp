#pragma once
// How a frame draws the materials of each body (issue 17's bodies of several
// materials): one look per (body, material) in RenderSettings::bodyMaterials, in body
// order and, within a body, in its elements' material index order. A look is, first,
// the scene's `render: by_material:` entry for that material's name; else, for the
// body's own material, the body's look (`render: bodies:`, else the outer faces'); else
// a tint of a fixed palette, so a wall of bricks in mortar shows its bricks unasked.
// Crack faces keep the fracture look whatever the material.
#include <string>
#include <vector>

#include "app/scene/render_spec.hpp"
#include "render/render_settings.hpp"
#include "sim/world.hpp"

namespace fracture::app {

// Per body, its materials' names in material index order ([0] the body's own), from the
// world or the render manifest. A body without names has one look.
using BodyMaterialNames = std::vector<std::vector<std::string>>;
BodyMaterialNames materialNames(const sim::World& world);

// The index in RenderSettings::bodyMaterials of body b's material k.
int materialSlot(const BodyMaterialNames& names, std::size_t b, std::size_t k);

// The looks in slot order for `bodies` (names in body order); `outer` is the default look.
std::vector<render::Material> materialLooks(const RenderSpec& spec, const std::vector<std::string>& bodies,
                                            const BodyMaterialNames& names, const render::Material& outer);

// The palette look of a body's k-th material (k >= 1) that has no `by_material` entry.
render::Material paletteLook(std::size_t k, const render::Material& outer);

}  // namespace fracture::app
