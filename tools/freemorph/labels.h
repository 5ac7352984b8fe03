#pragma once
// Object names drawn on a rendered frame, centred under each visible object's box as the camera
// sees it: the blend grid of clips/blends.yaml labelled with its operators, for example.
#include "core/scene.h"
#include "render_cpu/frame.h"

namespace fm::cli {

// Draws the name of every object, morph and tree of `scene` (the scene the frame was rendered
// from, at the frame's size) into the beauty of `frame`, upper-cased in the built-in font, with
// alpha 1 under the letters. Depth and normals are left as rendered.
void DrawObjectLabels(const SceneData& scene, FrameBuffers& frame);

}  // namespace fm::cli
