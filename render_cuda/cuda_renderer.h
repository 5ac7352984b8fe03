#pragma once
// The CUDA renderer: launches core's per-cell pruning and per-pixel kernel on device 0, with the
// CPU renderer's settings and outputs. No CUDA type crosses this header, and a build without the
// CUDA backend provides the same functions, answering every render with NoDevice.
#include <memory>
#include <string>

#include "core/scene.h"
#include "render_cpu/frame.h"
#include "render_cpu/renderer.h"

namespace fm {

// Whether a CUDA device can render here: false in a build without CUDA, without a driver or
// without a GPU. Never throws.
bool CudaAvailable();

// Why CudaAvailable() is false ("no CUDA device: ..."), or the device's name when it is true.
std::string CudaDeviceDescription();

// Renders like RenderFrame, on the device, with the same outputs. `settings.tileSize` does not
// apply (cells are the fixed 32×32 squares of core/cell_scene.h on both backends), and
// `settings.threads` only to the texture pass: a scene with textured objects (SceneData::textured)
// comes back with depth, normal and object ids, and ApplyTextures runs on them on the host (as
// RenderFrame's pass does on its tiles' pixels); then depth, normal and object ids go unless asked
// for, and U, V are kept only when asked for. `control.progress` is called once,
// with (1, 1), when the frame is done. Throws NoDevice when no device can render, CudaError when
// a CUDA call fails, ValueError for settings out of range, Cancelled when `control.cancel` is set
// before the launch, and what ApplyTextures throws.
FrameBuffers RenderFrameCuda(const SceneData& scene, const RenderSettings& settings,
                             const RenderControl& control = {});

// Renders a sequence with the device working on one frame while the host uses the one before:
//
//   CudaSequence seq(settings);
//   seq.Submit(scene(0));
//   for (int f = 0; f < n; ++f) {
//     if (f + 1 < n) seq.Submit(scene(f + 1));  // queued behind frame f on the device
//     Encode(seq.Wait());                       // frame f, while f + 1 renders
//   }
//
// Each of the two slots holds its own stream, device buffers and pinned host buffers, kept
// across frames and grown when a frame needs more; Submit copies the scene and returns once the
// work is queued. Frames come out of Wait in the order they were submitted, textured and trimmed
// as RenderFrameCuda's, the texture pass running in Wait on the calling thread.
class CudaSequence {
 public:
  static constexpr int kInFlight = 2;

  // Throws NoDevice, ValueError for settings out of range.
  explicit CudaSequence(const RenderSettings& settings);
  ~CudaSequence();
  CudaSequence(const CudaSequence&) = delete;
  CudaSequence& operator=(const CudaSequence&) = delete;

  // Queues a frame; ValueError when kInFlight frames already wait to be collected.
  void Submit(const SceneData& scene);
  // The oldest submitted frame, once the device has finished it and its textures are applied;
  // ValueError when none is pending, what ApplyTextures throws for a textured frame (the frame
  // is then collected all the same). `stats`, when given, receives what that frame evaluated;
  // `kernelMs` the device time from the end of the scene's upload to the start of the image's
  // copy back (pruning and pixels).
  FrameBuffers Wait(RenderStats* stats = nullptr, double* kernelMs = nullptr);
  int Pending() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fm
