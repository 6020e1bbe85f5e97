#pragma once
// The frame outputs a run writes, from its options: PLY surfaces (app/run/ply_writer.hpp)
// and PNG pictures (app/run/frame_renderer.hpp).
#include <memory>
#include <vector>

#include "app/run/frame_output.hpp"
#include "app/run/frame_renderer.hpp"
#include "collide/rigid_contact.hpp"

namespace fracture::app {

// `renderer` null: no pictures (--no-render). `obstacles` are drawn in every picture.
std::vector<std::unique_ptr<FrameOutput>> makeFrameOutputs(bool ply, FrameRenderer* renderer,
                                                           const std::vector<collide::RigidContact*>& obstacles);

}  // namespace fracture::app
