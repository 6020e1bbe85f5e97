#pragma once
// The frame outputs a run writes, from its options: PLY and OBJ surfaces
// (app/run/ply_writer.hpp, obj_writer.hpp), the VTU tetrahedral mesh with its fields
// (app/run/vtu_writer.hpp) and PNG pictures (app/run/frame_renderer.hpp).
#include <memory>
#include <vector>

#include "app/run/frame_output.hpp"
#include "app/run/frame_renderer.hpp"
#include "app/scene/output_spec.hpp"
#include "collide/rigid_contact.hpp"

namespace fracture::app {

// The ParaView time series of the VTU frames, beside them.
inline constexpr const char* kPvdFile = "frames.pvd";

// `renderer` null: no pictures (--no-render) whatever formats.png says. `obstacles` are
// drawn in every picture. `frameRate` gives the frames' times in frames.pvd.
std::vector<std::unique_ptr<FrameOutput>> makeFrameOutputs(const OutputSpec& formats, double frameRate,
                                                           FrameRenderer* renderer,
                                                           const std::vector<collide::RigidContact*>& obstacles);

}  // namespace fracture::app
